//! The axes' checks in AMC: the following error (each axis within its limit of its joint
//! setpoint) and the motion check (commanded axes move as their commands ask). Each finds
//! the first axis that is not following; the PLC raises its alarm and goes safe.

use super::Plc;
use crate::base::axis::{Axis, PerAxis};
use crate::control::alarm::bits;
use crate::control::design::PlcDesign;
use crate::control::status::Mode;
use crate::control::Severity;
use crate::model::joints::JointPositions;
use crate::params::SupervisionParams;

/// The checks' limits and their state.
#[derive(Clone)]
pub(super) struct Checks {
    sv: SupervisionParams,
    /// The design, for the valves' no-load joint speeds by the command's sign.
    design: PlcDesign,
    /// Since when each axis's following error has been beyond its limit, in s.
    following_since_s: PerAxis<Option<f64>>,
    /// Per axis, the motion check's window: (start s, position, the travel its commands
    /// ask for).
    motion_check: PerAxis<Option<(f64, f64, f64)>>,
}

impl Checks {
    pub fn new(sv: SupervisionParams, design: &PlcDesign) -> Checks {
        Checks {
            sv,
            design: *design,
            following_since_s: PerAxis::default(),
            motion_check: PerAxis::default(),
        }
    }

    /// The following errors start afresh (after a reset).
    pub fn reset_following(&mut self) {
        self.following_since_s = PerAxis::default();
    }

    /// The motion windows start afresh (outside AMC).
    pub fn reset_motion(&mut self) {
        self.motion_check = PerAxis::default();
    }

    /// Beyond its limit for the hold time, an axis is not following its command.
    pub fn following(
        &mut self,
        t: f64,
        error: &PerAxis<f64>,
        u: &PerAxis<f64>,
        mode: Mode,
    ) -> Option<(Axis, String)> {
        let sv = self.sv;
        for a in Axis::ALL {
            let limit = sv.following_error[a.index()];
            if error[a].abs() <= limit {
                self.following_since_s[a] = None;
                continue;
            }
            let since = *self.following_since_s[a].get_or_insert(t);
            if t - since >= sv.following_hold_s {
                let unit = if a == Axis::Telescope { "m" } else { "rad" };
                let message = format!(
                    "{} not following in {} mode: error {:.3} {unit} beyond {limit} {unit} for {:.2} s (command {:.2})",
                    a.name(),
                    mode.name(),
                    error[a],
                    t - since,
                    u[a]
                );
                return Some((a, message));
            }
        }
        None
    }

    /// The following error of each axis in AMC: beyond its limit for the hold time, the
    /// axis is not following its command (a jam, a burst hose, a stuck valve).
    /// Commanded but not moving, on the valve commands as sent (`u`, after the pressure
    /// feedback and the clamp): over each window the joint must travel, in the commanded
    /// direction, a share of what the commands would move it at the valves' no-load speed
    /// (pressure-compensated: flow by opening). A jam stops it, a burst chamber moves it the
    /// wrong way; commands too small to tell are not judged. The motor-driven axes only:
    /// the luffing cylinder drives a boom that rings at 3 Hz against its oil (eq. 2.76), so
    /// a window's travel lags its commands; it is judged by its following error alone.
    pub fn motion(
        &mut self,
        t: f64,
        dt: f64,
        u: &PerAxis<f64>,
        q: &JointPositions,
        mode: Mode,
    ) -> Option<(Axis, String)> {
        let sv = self.sv;
        let q = q.as_vector();
        for a in [Axis::Slew, Axis::Telescope] {
            let k = a.index();
            let w = &mut self.motion_check[a];
            let start = *w.get_or_insert((t, q[k], 0.0));
            let speed = self.design.joint_speed(a, u[a]);
            let (t0, q0, expected) = (start.0, start.1, start.2 + u[a] * speed * dt);
            *w = Some((t0, q0, expected));
            if t - t0 + 1e-12 < sv.stall_window_s {
                continue;
            }
            *w = None;
            let moved = (q[k] - q0) * expected.signum();
            // Judged when the net commanded travel is at least that of the smallest
            // command held over the window (commands that cancel out ask for nothing).
            let judged = expected.abs()
                >= sv.stall_min_command * self.design.max_joint_speed[a] * sv.stall_window_s;
            if judged && moved < sv.stall_ratio * expected.abs() {
                let unit = if a == Axis::Telescope { "m" } else { "rad" };
                let message = format!(
                    "{} not following in {} mode: moved {:.4} {unit} of the {:.4} {unit} commanded in {:.2} s",
                    a.name(),
                    mode.name(),
                    (q[k] - q0),
                    expected,
                    sv.stall_window_s
                );
                return Some((a, message));
            }
        }
        None
    }
}

impl Plc {
    /// The following check on the last hover cycle's errors.
    pub(super) fn check_following(&mut self, t: f64, error: &PerAxis<f64>, u: &PerAxis<f64>) {
        if let Some((a, message)) = self.checks.following(t, error, u, self.mode) {
            self.not_following(t, a, message);
        }
    }

    /// The motion check on the commands as sent.
    pub(super) fn check_motion(&mut self, t: f64, dt: f64, u: &PerAxis<f64>, q: &JointPositions) {
        if let Some((a, message)) = self.checks.motion(t, dt, u, q, self.mode) {
            self.not_following(t, a, message);
        }
    }

    /// An axis does not follow: its alarm, and the safe state.
    pub(super) fn not_following(&mut self, t: f64, a: Axis, message: String) {
        self.alarms.set(
            &format!("{} following", a.name()),
            bits::FOLLOWING,
            t,
            "plc.following",
            Some((Severity::Alarm, message)),
        );
        self.enter_safe(t, format!("{} not following", a.name()));
    }
}
