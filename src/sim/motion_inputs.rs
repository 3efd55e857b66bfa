//! The vessel's motion set from outside at each communication point: an FMU's inputs (six
//! positions and six rates), held as a first-order hold through the step.
//!
//! Between two settings at t₀ the pose advances by the rates it was given,
//! x(t) = x₀ + ẋ₀ (t − t₀), and the rates stay ẋ₀: the pose then agrees with the rates
//! it is given, where a held pose would move the vessel in steps at zero speed. The
//! accelerations (the multibody's inertial loads need them) are the rates' change over the
//! last interval, (ẋ₀ − ẋ₋₁)/(t₀ − t₋₁): a backward difference, exact for motion with
//! constant acceleration and late by half an interval otherwise; zero at the first setting.

use crate::sim::motion6::Motion6;

/// The last setting, and the one before it for the accelerations.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionInputs {
    /// When the inputs were last set, in s.
    at_s: f64,
    /// Positions (m, rad), rates (m/s, rad/s) and the accelerations derived from them.
    held: Motion6,
    /// The setting has been made at least once.
    set: bool,
}

impl MotionInputs {
    /// At rest at `pose` (m, rad) from `t_s` on: before any setting, the vessel is where the
    /// scenario's static heel and trim put it.
    pub fn at_rest(t_s: f64, pose: [f64; 6]) -> MotionInputs {
        MotionInputs {
            at_s: t_s,
            held: Motion6 {
                value: pose,
                ..Motion6::default()
            },
            set: false,
        }
    }

    /// The inputs at `t_s`: positions (m, rad) and rates (m/s, rad/s), each finite (the
    /// caller checks).
    pub fn set(&mut self, t_s: f64, value: [f64; 6], rate: [f64; 6]) {
        let dt = t_s - self.at_s;
        let acceleration = if self.set && dt > 0.0 {
            std::array::from_fn(|i| (rate[i] - self.held.rate[i]) / dt)
        } else if self.set {
            self.held.acceleration
        } else {
            [0.0; 6]
        };
        self.at_s = t_s;
        self.held = Motion6 {
            value,
            rate,
            acceleration,
        };
        self.set = true;
    }

    /// The motion at `t_s` (not before the last setting).
    pub fn sample(&self, t_s: f64) -> Motion6 {
        let tau = (t_s - self.at_s).max(0.0);
        Motion6 {
            value: std::array::from_fn(|i| self.held.value[i] + self.held.rate[i] * tau),
            ..self.held
        }
    }
}
