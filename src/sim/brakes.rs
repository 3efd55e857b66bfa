//! Holding brakes on the slew drive and the telescope winch, and the winch's jam: what holds
//! an axis when the hydraulics do not (not in the spec; the luffing is held by its
//! counterbalance valve, so it has no brake).
//!
//! A brake is a spring and damper anchored where it engaged, whose load is limited to its
//! capacity: beyond it the brake slips and its anchor follows (a stick-slip friction
//! element). Brakes are spring-applied and released by the control system
//! ([`crate::control::CommandFrame::brakes`]); a failed brake does not engage. A jammed winch
//! is a brake of unlimited capacity that nothing releases.

use crate::base::axis::{Axis, PerAxis};

pub use crate::params::BrakeParams;

/// One stick-slip holding element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Brake {
    /// The largest load it holds, in N·m or N (∞: a jam).
    pub capacity: f64,
    pub stiffness: f64,
    pub damping: f64,
    /// Where its spring is anchored while engaged.
    anchor: Option<f64>,
}

impl Brake {
    pub fn new(capacity: f64, stiffness: f64, damping: f64) -> Brake {
        Brake {
            capacity,
            stiffness,
            damping,
            anchor: None,
        }
    }

    /// Whether it holds now.
    pub fn engaged(&self) -> bool {
        self.anchor.is_some()
    }

    /// Engages at `position` (if it is not engaged already) or releases.
    pub fn set(&mut self, engaged: bool, position: f64) {
        match (engaged, self.anchor) {
            (true, None) => self.anchor = Some(position),
            (false, _) => self.anchor = None,
            _ => {}
        }
    }

    /// Its load at `position` and `velocity` (positive toward the upper limit); a load
    /// beyond the capacity slips, and the anchor follows so the spring holds the capacity.
    pub fn load(&mut self, position: f64, velocity: f64) -> f64 {
        let Some(anchor) = self.anchor else {
            return 0.0;
        };
        let spring = -self.stiffness * (position - anchor);
        if spring.abs() > self.capacity {
            self.anchor = Some(position + spring.signum() * self.capacity / self.stiffness);
        }
        (spring.clamp(-self.capacity, self.capacity) - self.damping * velocity)
            .clamp(-self.capacity, self.capacity)
    }
}

/// What holds each axis besides its actuator: its brake, whether the brake has failed, and
/// a jam.
#[derive(Debug, Clone, Default)]
pub struct Holds {
    brakes: PerAxis<Option<Brake>>,
    failed: PerAxis<bool>,
    jams: PerAxis<Option<Brake>>,
}

impl Holds {
    pub fn from_params(p: &BrakeParams) -> Holds {
        Holds {
            brakes: PerAxis::new(
                Some(Brake::new(
                    p.slew_capacity_n_m,
                    p.slew_stiffness_n_m_per_rad,
                    p.slew_damping_n_m_s_per_rad,
                )),
                None,
                Some(Brake::new(
                    p.telescope_capacity_n,
                    p.telescope_stiffness_n_per_m,
                    p.telescope_damping_n_s_per_m,
                )),
            ),
            ..Holds::default()
        }
    }

    /// Applies (true) or releases the brakes as commanded, at the joints' `positions`; a
    /// failed brake stays released.
    pub fn command(&mut self, applied: &PerAxis<bool>, positions: &PerAxis<f64>) {
        for a in Axis::ALL {
            let failed = self.failed[a];
            if let Some(b) = &mut self.brakes[a] {
                b.set(applied[a] && !failed, positions[a]);
            }
        }
    }

    /// A brake fails (it releases and will not engage) or is mended.
    pub fn set_failed(&mut self, axis: Axis, failed: bool) {
        self.failed[axis] = failed;
        if failed {
            if let Some(b) = &mut self.brakes[axis] {
                b.set(false, 0.0);
            }
        }
    }

    /// Jams the axis where it stands (a locked winch, the stiffness and damping of its
    /// brake) or frees it.
    pub fn set_jammed(&mut self, axis: Axis, jammed: bool, position: f64) {
        self.jams[axis] = match (jammed, self.jams[axis], self.brakes[axis]) {
            (true, Some(j), _) => Some(j),
            (true, None, Some(b)) => {
                let mut j = Brake::new(f64::INFINITY, b.stiffness, b.damping);
                j.set(true, position);
                Some(j)
            }
            (true, None, None) | (false, _, _) => None,
        };
    }

    /// Which brakes hold now.
    pub fn engaged(&self) -> PerAxis<bool> {
        PerAxis::from_fn(|a| self.brakes[a].is_some_and(|b| b.engaged()))
    }

    /// Which axes are jammed.
    pub fn jammed(&self) -> PerAxis<bool> {
        PerAxis::from_fn(|a| self.jams[a].is_some())
    }

    /// The brakes' and jams' loads in joint space (N·m, N·m, N), advancing their slip.
    pub fn loads(&mut self, positions: &PerAxis<f64>, velocities: &PerAxis<f64>) -> PerAxis<f64> {
        PerAxis::from_fn(|a| {
            let (q, v) = (positions[a], velocities[a]);
            self.brakes[a].as_mut().map_or(0.0, |b| b.load(q, v))
                + self.jams[a].as_mut().map_or(0.0, |j| j.load(q, v))
        })
    }
}
