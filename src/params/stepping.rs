//! How a simulation steps: the plant step, the hydraulic steps (ticks) within it, rapier's
//! solver iterations; and time as a whole number of ticks.

/// How to step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepping {
    /// Plant step, in s.
    pub mechanics_step_s: f64,
    /// Hydraulic steps (ticks) per plant step.
    pub hydraulic_substeps: usize,
    /// rapier solver iterations per plant step.
    pub solver_iterations: usize,
}

/// A field of [`Stepping`] out of its range: field name, value, reason.
pub type SteppingError = (&'static str, f64, String);

impl Stepping {
    /// The plant step's range, in s.
    pub const MECHANICS_STEP_RANGE_S: (f64, f64) = (1e-5, 0.02);
    /// Hydraulic steps per plant step: at least one (none would freeze the hydraulics).
    pub const SUBSTEPS_RANGE: (usize, usize) = (1, 1000);
    pub const SOLVER_ITERATIONS_RANGE: (usize, usize) = (1, 50);

    /// The one range check of the stepping, wherever it was read from.
    pub fn check(&self) -> std::result::Result<(), SteppingError> {
        let (lo, hi) = Self::MECHANICS_STEP_RANGE_S;
        let dt = self.mechanics_step_s;
        if !(dt.is_finite() && (lo..=hi).contains(&dt)) {
            return Err((
                "mechanics_step_s",
                dt,
                format!("must be within [{lo}, {hi}] s"),
            ));
        }
        for (field, n, (lo, hi)) in [
            (
                "hydraulic_substeps",
                self.hydraulic_substeps,
                Self::SUBSTEPS_RANGE,
            ),
            (
                "solver_iterations",
                self.solver_iterations,
                Self::SOLVER_ITERATIONS_RANGE,
            ),
        ] {
            if !(lo..=hi).contains(&n) {
                return Err((field, n as f64, format!("must be within [{lo}, {hi}]")));
            }
        }
        Ok(())
    }

    /// The stepping of `gangway.toml`'s `[simulation]`.
    pub fn from_params(params: &crate::params::Params) -> Stepping {
        let s = &params.simulation;
        Stepping {
            mechanics_step_s: s.mechanics_step_s,
            hydraulic_substeps: s.hydraulic_substeps,
            solver_iterations: s.solver_iterations,
        }
    }

    /// The tick: one hydraulic step, in s.
    pub fn hydraulic_step_s(&self) -> f64 {
        self.mechanics_step_s / self.hydraulic_substeps as f64
    }

    /// Ticks per plant step.
    pub fn ticks_per_plant_step(&self) -> u64 {
        self.hydraulic_substeps as u64
    }

    /// A duration as a whole number of ticks, or why it is not one.
    pub fn whole_ticks(&self, s: f64) -> std::result::Result<u64, String> {
        let tick_s = self.hydraulic_step_s();
        let n = (s / tick_s).round();
        if !(s.is_finite() && s >= 0.0) || (n * tick_s - s).abs() > 1e-9 * s.max(1.0) {
            return Err(format!(
                "must be a whole number of hydraulic steps ({tick_s} s)"
            ));
        }
        Ok(n as u64)
    }

    /// The whole number of ticks nearest to `time_s`.
    pub fn ticks(&self, time_s: f64) -> u64 {
        (time_s / self.hydraulic_step_s()).round().max(0.0) as u64
    }

    /// The time of tick `tick`, in s.
    pub fn time_s(&self, tick: u64) -> f64 {
        tick as f64 * self.hydraulic_step_s()
    }
}
