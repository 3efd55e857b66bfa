//! End stops: a spring and damper that act only beyond a lower or upper limit
//! (appendix C.7: the telescope's; a cylinder's at the ends of its stroke).

crate::parameters! {
    /// End stops of an actuator's output (the telescope's, appendix C.7): `[<circuit>.end_stop]`.
    pub struct EndStopParams {
        /// Stiffness beyond a limit, in N/m.
        stiffness_n_per_m = "stiffness_n_per_m" in Si, Within(1.0, 1e12);
        /// Damping beyond a limit, in N·s/m.
        damping_n_s_per_m = "damping_n_s_per_m" in Si, Within(0.0, 1e10);
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndStops {
    /// Lower limit, in m or rad.
    pub lower: f64,
    /// Upper limit, in m or rad.
    pub upper: f64,
    /// Stiffness beyond a limit, in N/m (or N·m/rad).
    pub stiffness: f64,
    /// Damping beyond a limit, in N·s/m (or N·m·s/rad).
    pub damping: f64,
}

impl EndStops {
    /// Stops at `lower` < `upper` (its owner's parameters check the values).
    pub fn new(lower: f64, upper: f64, stiffness: f64, damping: f64) -> EndStops {
        debug_assert!(lower < upper && stiffness > 0.0 && damping >= 0.0);
        EndStops {
            lower,
            upper,
            stiffness,
            damping,
        }
    }

    /// The stops' force on the moving part at `position` and `velocity` (positive pushes
    /// toward the upper limit). Zero between the limits; the damper only resists
    /// penetration, so a stop never pulls.
    #[inline]
    pub fn force(&self, position: f64, velocity: f64) -> f64 {
        if position < self.lower {
            (self.stiffness * (self.lower - position) - self.damping * velocity).max(0.0)
        } else if position > self.upper {
            (-self.stiffness * (position - self.upper) - self.damping * velocity).min(0.0)
        } else {
            0.0
        }
    }
}
