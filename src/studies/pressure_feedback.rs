//! Fig. 4.8 as one study: the slow manual lowering of `pressure-feedback`, with and without
//! the PLC's pressure feedback, on the 5 Hz and the 15 Hz valve; per case the luff A
//! pressure's oscillation (its frequency and largest swing from the mean) over 3-8 s, and
//! its logarithmic decrement once the lowering stops (at 9 s in the shipped scenario).

use std::sync::atomic::AtomicBool;

use serde::Serialize;

use crate::base::error::Result;
use crate::model::Model;
use crate::runtime::runner::{Flow, Sink};
use crate::scenario::{Overrides, Scenario};
use crate::sim::simulation::Outputs;
use crate::studies::run::{run, RunOptions};

/// The window the oscillation is measured over, in s: after the start, before the stop.
pub const WINDOW_S: (f64, f64) = (3.0, 8.0);
/// When the ring-down is measured from, in s: the lowering stops at 9 s.
pub const RING_DOWN_FROM_S: f64 = 9.05;
/// Peaks below this, in bar above the final pressure, are the ring-down's end.
const RING_DOWN_FLOOR_BAR: f64 = 2.0;

/// One case's result.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Case {
    pub valve_bandwidth_hz: f64,
    pub pressure_feedback: bool,
    /// Zero crossings of the pressure about its mean, per 2 s.
    pub frequency_hz: f64,
    /// The largest deviation of the luff A pressure from its mean, in bar.
    pub amplitude_bar: f64,
    /// ln(first/last peak)/(peaks − 1) of the ring-down after the stop; None with fewer
    /// than two peaks above the floor (it has rung down within a period).
    pub log_decrement: Option<f64>,
}

/// The mean logarithmic decrement of the peaks of `x − final` (the last 0.4 s's mean).
fn log_decrement(x: &[(f64, f64)]) -> Option<f64> {
    let tail = &x[x.len().saturating_sub(200)..];
    let last = tail.iter().map(|v| v.1).sum::<f64>() / tail.len().max(1) as f64;
    let peaks: Vec<f64> = x
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1)
        .map(|w| w[1].1 - last)
        .take_while(|p| *p > RING_DOWN_FLOOR_BAR * 1e5)
        .collect();
    (peaks.len() >= 2).then(|| (peaks[0] / peaks[peaks.len() - 1]).ln() / (peaks.len() - 1) as f64)
}

/// Luff A pressures over the window and after the stop, one per plant step.
struct LuffPressure {
    samples: Vec<f64>,
    ring_down: Vec<(f64, f64)>,
}

impl Sink for LuffPressure {
    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        let p = out.port_pressures_pa.luff[0];
        if (WINDOW_S.0..WINDOW_S.1).contains(&out.time_s) {
            self.samples.push(p);
        } else if out.time_s >= RING_DOWN_FROM_S {
            self.ring_down.push((out.time_s, p));
        }
        Ok(Flow::Continue)
    }
}

/// Runs the scenario `name_or_file` (normally `pressure-feedback`) with the valve and
/// feedback given.
pub fn case(
    model: &Model,
    name_or_file: &str,
    valve_bandwidth_hz: f64,
    pressure_feedback: bool,
) -> Result<Case> {
    let mut overrides = Overrides::new();
    overrides
        .pressure_feedback(pressure_feedback)
        .valve_bandwidth_hz(valve_bandwidth_hz);
    let model = overrides.model(model)?;
    let scenario = Scenario::load_with(&model, name_or_file, &overrides)?;
    let mut sink = LuffPressure {
        samples: vec![],
        ring_down: vec![],
    };
    let stop = AtomicBool::new(false);
    let opts = RunOptions {
        realtime: false,
        sinks: vec![&mut sink],
        stop: &stop,
        controller: None,
    };
    run(&model, &scenario, opts)?;
    let x = &sink.samples;
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    let crossings = x
        .windows(2)
        .filter(|w| (w[0] - mean) * (w[1] - mean) < 0.0)
        .count();
    Ok(Case {
        valve_bandwidth_hz,
        pressure_feedback,
        frequency_hz: crossings as f64 / 2.0 / (WINDOW_S.1 - WINDOW_S.0),
        amplitude_bar: x.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max) / 1e5,
        log_decrement: log_decrement(&sink.ring_down),
    })
}

/// The spec's four cases: 5 and 15 Hz, each without and with pressure feedback.
pub fn study(model: &Model, name_or_file: &str) -> Result<Vec<Case>> {
    let mut cases = Vec::with_capacity(4);
    for hz in [5.0, 15.0] {
        for pf in [false, true] {
            cases.push(case(model, name_or_file, hz, pf)?);
        }
    }
    Ok(cases)
}
