//! The mode from the buttons (manual, AMC, bumper, disconnect, park), and parking.

use nalgebra::Vector3;

use super::Plc;
use crate::base::axis::{Axis, PerAxis};
use crate::control::alarm::bits;
use crate::control::status::Mode;
use crate::control::status::{BUTTON_AMC, BUTTON_BUMPER, BUTTON_DISCONNECT, BUTTON_PARK};
use crate::control::{SensorFrame, Severity};
use crate::model::joints::JointPositions;

impl Plc {
    /// Decides the mode from the buttons; refusals are logged once per reason.
    pub(super) fn update_mode(
        &mut self,
        t: f64,
        f: &SensorFrame,
        r_tip_w: &Vector3<f64>,
        r_tip_g: &Vector3<f64>,
    ) {
        let b = f.operator.buttons;
        let wants_amc = b & (BUTTON_AMC | BUTTON_BUMPER) != 0;
        let wants_bumper = b & BUTTON_BUMPER != 0;
        // Parking, from manual while the button is held (and AMC is not asked for); it
        // ends when parked, or when the button is let go.
        let wants_park = b & BUTTON_PARK != 0;
        if !wants_park {
            self.park_latched = false;
        }
        match self.mode {
            Mode::Manual if wants_park && !wants_amc && !self.park_latched => {
                self.mode = Mode::Park;
                self.parked_since_s = None;
                self.exit_from = None;
                self.log(t, Mode::Park, None);
                return;
            }
            Mode::Park if !wants_park => {
                self.leave_amc(t, Some("park released".into()));
                return;
            }
            Mode::Park => return,
            _ => {}
        }
        // A refusal is logged once per press; a mode that ended on its own waits for the
        // button to be pressed again.
        let refuse = |plc: &mut Plc, reason: String| {
            plc.log(t, plc.mode, Some(reason));
            plc.amc_latched = true;
        };
        match (self.mode, wants_amc) {
            (Mode::Manual, true) if self.amc_latched => {}
            (Mode::Manual, true) => {
                // Eq. 2.33: the tip's world position is the setpoint.
                match self.joint_setpoint(r_tip_g) {
                    Ok(_) => {
                        self.setpoint_w = *r_tip_w;
                        self.amc_since_s = t;
                        self.integral = PerAxis::default();
                        self.mode = Mode::Amc;
                        self.exit_from = None;
                        self.log(t, Mode::Amc, None);
                    }
                    Err(reason) => refuse(self, format!("AMC refused: {reason}")),
                }
            }
            (Mode::Amc | Mode::Bumper, false) => self.leave_amc(t, None),
            _ => {}
        }
        // The emergency disconnect: a press in AMC or bumper mode warns, then retracts; the
        // buttons do not stop it.
        let disconnect = b & BUTTON_DISCONNECT != 0 && self.last_buttons & BUTTON_DISCONNECT == 0;
        if disconnect && matches!(self.mode, Mode::Amc | Mode::Bumper) {
            self.mode = Mode::Disconnect;
            self.disconnect_since_s = t;
            let warn = self.p.safety.pre_warning_s;
            self.alarms.set(
                "disconnect warning",
                bits::DISCONNECT_WARNING,
                t,
                "plc.safety",
                Some((
                    Severity::Warning,
                    format!("emergency disconnect: retraction in {warn:.1} s, stand clear"),
                )),
            );
            self.log(t, Mode::Disconnect, None);
            return;
        }
        if self.mode == Mode::Disconnect {
            return;
        }
        // A held bumper button engages at contact; the refusal is logged once per press.
        if self.mode == Mode::Amc && wants_bumper {
            let min = self.p.bumper.min_contact_force_n;
            if f.bumper_force_n >= min {
                self.mode = Mode::Bumper;
                self.bumper_refused = false;
                self.log(t, Mode::Bumper, None);
            } else if !self.bumper_refused {
                self.bumper_refused = true;
                let reason = format!(
                    "bumper refused: no contact ({:.0} N < {min:.0} N)",
                    f.bumper_force_n
                );
                self.log(t, self.mode, Some(reason));
            }
        } else if self.mode == Mode::Bumper && !wants_bumper {
            self.mode = Mode::Amc;
            self.log(t, Mode::Amc, None);
        }
        if !wants_amc {
            self.amc_latched = false;
        }
        if !wants_bumper {
            self.bumper_refused = false;
        }
    }

    /// The way back to the parked pose: each joint on its position gain, the command
    /// limited; parked once every joint has been within its tolerance for the settling
    /// time.
    pub(super) fn park(&mut self, t: f64, q: &JointPositions) -> PerAxis<f64> {
        let k = self.p.park;
        let home = self.home.unwrap_or(*q).as_vector();
        let q = q.as_vector();
        let gains = PerAxis::new(
            self.p.position.slew_gain_per_rad,
            self.p.position.luff_gain_per_rad,
            self.p.position.telescope_gain_per_m,
        );
        let error = PerAxis::from_fn(|a| home[a.index()] - q[a.index()]);
        let close = Axis::ALL
            .iter()
            .all(|a| error[*a].abs() <= k.tolerance[a.index()]);
        if !close {
            self.parked_since_s = None;
        } else if t - *self.parked_since_s.get_or_insert(t) >= k.settle_s {
            self.park_latched = true;
            self.leave_amc(t, Some("parked".into()));
            return PerAxis::default();
        }
        error.map(|a, e| (gains[a] * e).clamp(-k.max_command, k.max_command))
    }

    pub(super) fn leave_amc(&mut self, t: f64, reason: Option<String>) {
        self.mode = Mode::Manual;
        self.exit_from = Some((self.last_output, t));
        self.log(t, Mode::Manual, reason);
    }
}
