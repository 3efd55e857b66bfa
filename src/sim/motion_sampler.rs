//! The vessel's motion at the plant's steps.
//!
//! An irregular sea moves the vessel by some 200 sinusoids ([`MotionSource::Irregular`]);
//! a sine and a cosine of each at every plant step were a third of an operability case's
//! time. At a fixed step h, each component's phasor e^{i(ωt + φ)} advances by one complex
//! multiplication with e^{iωh}. The sampler evaluates the phasors exactly (`sin_cos`) at
//! every [`ANCHOR_STEPS`]-th plant step and rotates them in between, so that
//!
//! - their rounding error stays within a few hundred ulps (tested against the exact sum);
//! - the motion at a step depends on that step alone, not on the steps asked before it: the
//!   same bits in sequence or out of it (determinism whatever the caller does);
//! - at an anchor step it is the exact sum, bit for bit.
//!
//! Every other source is evaluated exactly at each step, as [`MotionSource::state`] does.

use crate::params::Stepping;
use crate::sim::vessel_motion::{Motion6, MotionSource, VesselState};

/// Plant steps between exact evaluations of an irregular sea's phasors.
pub const ANCHOR_STEPS: u64 = 256;

/// A motion source sampled at the plant's steps.
#[derive(Debug, Clone)]
pub struct MotionSampler {
    source: MotionSource,
    stepping: Stepping,
    /// An irregular sea's phasors; `None` for any other source.
    phasors: Option<Phasors>,
}

/// Each component's sine and cosine: where they are, and one plant step's rotation.
#[derive(Debug, Clone)]
struct Phasors {
    /// (sin ωh, cos ωh), h the plant step.
    rotation: Vec<(f64, f64)>,
    /// (sin θ, cos θ) at plant step `at_step`.
    current: Vec<(f64, f64)>,
    at_step: Option<u64>,
}

impl MotionSampler {
    pub fn new(source: MotionSource, stepping: Stepping) -> MotionSampler {
        let phasors = match &source {
            MotionSource::Irregular { components, .. } => {
                let h = stepping.time_s(stepping.ticks_per_plant_step());
                Some(Phasors {
                    rotation: components
                        .iter()
                        .map(|r| (r.omega_rad_s * h).sin_cos())
                        .collect(),
                    current: vec![(0.0, 1.0); components.len()],
                    at_step: None,
                })
            }
            _ => None,
        };
        MotionSampler {
            source,
            stepping,
            phasors,
        }
    }

    /// The motion source.
    pub fn source(&self) -> &MotionSource {
        &self.source
    }

    /// Sets the motion at `t_s` from outside (positions in m, rad; rates in m/s, rad/s);
    /// false when the source is not [`MotionSource::Inputs`].
    pub fn set_inputs(&mut self, t_s: f64, value: [f64; 6], rate: [f64; 6]) -> bool {
        match &mut self.source {
            MotionSource::Inputs(inputs) => {
                inputs.set(t_s, value, rate);
                true
            }
            _ => false,
        }
    }

    /// The vessel at tick `tick`: by the phasors at a plant step's first tick, exactly at
    /// any other.
    pub fn state(&mut self, tick: u64) -> VesselState {
        VesselState::from_motion(&self.sample(tick))
    }

    /// The six degrees of freedom at tick `tick`.
    pub fn sample(&mut self, tick: u64) -> Motion6 {
        let t_s = self.stepping.time_s(tick);
        let per_step = self.stepping.ticks_per_plant_step();
        let (Some(phasors), MotionSource::Irregular { offset, components }) =
            (&mut self.phasors, &self.source)
        else {
            return self.source.sample(t_s);
        };
        if !tick.is_multiple_of(per_step) {
            return self.source.sample(t_s);
        }
        let step = tick / per_step;
        if phasors.at_step != Some(step) {
            let anchor = step - step % ANCHOR_STEPS;
            let from = match phasors.at_step {
                Some(at) if (anchor..step).contains(&at) => at,
                _ => {
                    let t_anchor = self.stepping.time_s(anchor * per_step);
                    for (p, r) in phasors.current.iter_mut().zip(components) {
                        *p = r.angle_rad(t_anchor).sin_cos();
                    }
                    anchor
                }
            };
            for _ in from..step {
                for (p, &(sr, cr)) in phasors.current.iter_mut().zip(&phasors.rotation) {
                    let (s, c) = *p;
                    *p = (s * cr + c * sr, c * cr - s * sr);
                }
            }
            phasors.at_step = Some(step);
        }
        let mut m = Motion6 {
            value: *offset,
            ..Motion6::default()
        };
        for (r, &(s, c)) in components.iter().zip(&phasors.current) {
            r.add_to(&mut m, s, c);
        }
        m
    }
}
