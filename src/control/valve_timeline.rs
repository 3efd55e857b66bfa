//! The scripted controller: valve efforts from piecewise-linear timelines, as a scenario's
//! `[commands]` gives them (`control = "valves"`). It reads only the frame's time.

use super::{CommandFrame, Controller, SensorFrame};
use crate::base::axis::PerAxis;
use crate::base::error::Result;

/// Per axis, (time s, effort) points, piecewise linear and held at the ends, sampled once a
/// cycle (a scenario's: once a plant step).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ValveTimeline {
    pub points: PerAxis<Vec<[f64; 2]>>,
    /// How often the efforts are sampled, in s.
    pub cycle_s: f64,
}

/// Piecewise-linear value of `points` at `t`, held at the ends; 0 with no points.
pub fn interpolate(points: &[[f64; 2]], t: f64) -> f64 {
    match points {
        [] => 0.0,
        [p] => p[1],
        _ => {
            if t <= points[0][0] {
                return points[0][1];
            }
            for w in points.windows(2) {
                let ([t0, u0], [t1, u1]) = (w[0], w[1]);
                if t <= t1 {
                    return if t1 > t0 {
                        u0 + (u1 - u0) * (t - t0) / (t1 - t0)
                    } else {
                        u1
                    };
                }
            }
            points[points.len() - 1][1]
        }
    }
}

impl ValveTimeline {
    pub fn new(points: PerAxis<Vec<[f64; 2]>>, cycle_s: f64) -> ValveTimeline {
        ValveTimeline { points, cycle_s }
    }

    /// Valves at rest, sampled every `cycle_s`.
    pub fn neutral(cycle_s: f64) -> ValveTimeline {
        ValveTimeline::new(PerAxis::default(), cycle_s)
    }

    /// The efforts at `t`.
    pub fn at(&self, t: f64) -> PerAxis<f64> {
        self.points.as_ref().map(|_, p| interpolate(p, t))
    }
}

impl Controller for ValveTimeline {
    fn name(&self) -> &str {
        "valves"
    }

    fn cycle_s(&self) -> f64 {
        self.cycle_s
    }

    fn cycle(&mut self, frame: &SensorFrame) -> Result<CommandFrame> {
        Ok(CommandFrame::valves(self.at(frame.time_s)))
    }

    fn boxed_clone(&self) -> Option<Box<dyn Controller>> {
        Some(Box::new(self.clone()))
    }
}
