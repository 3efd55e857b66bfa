//! Safety: the supervisor's findings as alarms and the safe state, the way out of it,
//! the stow advisory, the emergency disconnect's retraction.

use nalgebra::Vector3;

use super::Plc;
use crate::base::axis::PerAxis;
use crate::control::alarm::bits;
use crate::control::channel::Instrument;
use crate::control::status::Mode;
use crate::control::status::{Status, BUTTON_RESET};
use crate::control::supervision::Findings;
use crate::control::CommandFrame;
use crate::control::{SensorFrame, Severity};

impl Plc {
    /// Enters the safe state (valves neutral, brakes applied) for `cause`.
    pub(super) fn enter_safe(&mut self, t: f64, cause: String) {
        if self.mode == Mode::Safe {
            return;
        }
        self.alarms.set(
            "safe state",
            bits::SAFE_STATE,
            t,
            "plc.safety",
            Some((
                Severity::Alarm,
                format!("safe state: valves neutral, brakes applied ({cause})"),
            )),
        );
        self.mode = Mode::Safe;
        self.exit_from = None;
        self.log(t, Mode::Safe, Some(cause));
    }

    /// The supervisor's findings as alarms, and the safe state where they call for it.
    pub(super) fn supervise(&mut self, t: f64, f: &SensorFrame, found: &Findings) {
        let timeout = self.p.supervision.link_timeout_s;
        let lost = found.stale_s >= timeout;
        self.alarms.set(
            "link",
            bits::LINK,
            t,
            "plc.link",
            lost.then(|| {
                (
                    Severity::Alarm,
                    format!(
                        "link lost: no new sensor frame for {:.0} ms",
                        found.stale_s * 1e3
                    ),
                )
            }),
        );
        let any_raised = self.sensor_raised.iter().any(|r| *r);
        for (k, ch) in crate::control::Channel::ALL.into_iter().enumerate() {
            if found.implausible.is_empty() && !any_raised {
                break;
            }
            let why = found.implausible.iter().find(|(c, _)| *c == ch);
            if why.is_some() == self.sensor_raised[k] {
                continue;
            }
            self.sensor_raised[k] = why.is_some();
            self.alarms.set(
                &self.sensor_keys[k],
                bits::SENSOR,
                t,
                "plc.sensor",
                why.map(|(_, w)| (Severity::Alarm, format!("implausible: {w}"))),
            );
        }
        self.alarms.set(
            "supply",
            bits::SUPPLY,
            t,
            "plc.supply",
            found.supply_low.then(|| {
                (
                    Severity::Alarm,
                    format!(
                        "supply lost: {:.0} bar below {:.0} bar",
                        f.supply_pressure_pa / 1e5,
                        self.p.supervision.supply_low_pa / 1e5
                    ),
                )
            }),
        );
        let hovering = matches!(self.mode, Mode::Amc | Mode::Bumper | Mode::Disconnect);
        if lost {
            self.enter_safe(t, "link lost".into());
        } else if found.supply_low {
            self.enter_safe(t, "supply lost".into());
        } else if hovering {
            let needed = found.implausible.iter().find(|(c, _)| {
                matches!(
                    c.instrument(),
                    Instrument::Encoder(_) | Instrument::MotionReference
                )
            });
            if let Some((c, _)) = needed {
                self.enter_safe(t, format!("{} implausible", c.name()));
            } else if self.mode == Mode::Bumper
                && found
                    .implausible
                    .iter()
                    .any(|(c, _)| c.instrument() == Instrument::Force)
            {
                self.mode = Mode::Amc;
                self.log(t, Mode::Amc, Some("bumper force implausible".into()));
            }
        }
    }

    /// The safe state's way out: the reset button, once the cause has cleared.
    pub(super) fn leave_safe(&mut self, t: f64, f: &SensorFrame, found: &Findings) {
        let pressed =
            f.operator.buttons & BUTTON_RESET != 0 && self.last_buttons & BUTTON_RESET == 0;
        let clear = found.stale_s < self.p.supervision.link_timeout_s
            && !found.supply_low
            && found.implausible.is_empty();
        if pressed && clear {
            self.alarms
                .set("safe state", bits::SAFE_STATE, t, "plc.safety", None);
            self.mode = Mode::Manual;
            self.amc_latched = true;
            self.checks.reset_following();
            self.log(t, Mode::Manual, Some("reset".into()));
        }
    }

    /// The stow advisory: the hover error as measured, or the sea beyond its limits.
    pub(super) fn stow_advisory(&mut self, t: f64, f: &SensorFrame, r_tip_w: &Vector3<f64>) {
        let s = self.p.safety;
        let d = f.motion_reference.pose;
        let heave_limit_m = s.stow_heave_fraction * self.design.heave_capacity_m;
        let heave = d[2].abs() > heave_limit_m;
        let tilt = d[3].abs().max(d[4].abs()) > s.stow_angle_deg.to_radians();
        let hovering = matches!(self.mode, Mode::Amc | Mode::Bumper);
        let error = (self.setpoint_w - r_tip_w).norm();
        let hover_now = hovering && error > s.stow_hover_error_m;
        let hover = hover_now && {
            let since = *self.stow_since_s.get_or_insert(t);
            t - since >= s.stow_hover_s
        };
        if !hover_now {
            self.stow_since_s = None;
        }
        let raised = self.alarms.is_raised("stow advisory");
        if heave || tilt || hover {
            self.stow_clear_since_s = None;
            if !raised {
                // The message is written once, when the advisory is raised.
                let cause = if heave {
                    format!(
                        "heave {:.2} m beyond {heave_limit_m:.2} m ({:.0} % of the {:.2} m the luffing can compensate)",
                        d[2],
                        s.stow_heave_fraction * 100.0,
                        self.design.heave_capacity_m
                    )
                } else if tilt {
                    format!(
                        "roll {:.1} deg / pitch {:.1} deg beyond {:.1} deg",
                        d[3].to_degrees(),
                        d[4].to_degrees(),
                        s.stow_angle_deg
                    )
                } else {
                    format!(
                        "hover error {:.0} mm beyond {:.0} mm",
                        error * 1e3,
                        s.stow_hover_error_m * 1e3
                    )
                };
                self.alarms.set(
                    "stow advisory",
                    bits::STOW_ADVISORY,
                    t,
                    "plc.safety",
                    Some((Severity::Warning, format!("stow advised: {cause}"))),
                );
            }
        } else if raised {
            let since = *self.stow_clear_since_s.get_or_insert(t);
            if t - since >= s.stow_clear_s {
                self.alarms
                    .set("stow advisory", bits::STOW_ADVISORY, t, "plc.safety", None);
            }
        }
    }

    /// The safe state's commands: valves neutral, brakes applied.
    pub(super) fn safe_commands(&mut self, r_tip_w: &Vector3<f64>) -> CommandFrame {
        self.last_output = PerAxis::default();
        CommandFrame {
            valves: PerAxis::default(),
            brakes: PerAxis::new(true, true, true),
            alarms: self.alarms.word(),
            status: Some(Status {
                mode: Mode::Safe,
                setpoint_w: None,
                setpoint_moving: false,
                tip_w: (*r_tip_w).into(),
                force_setpoint_n: None,
                parts: PerAxis::default(),
            }),
        }
    }

    /// The emergency disconnect's setpoint rates: the warning holds the tip where it is,
    /// then the radius retracts.
    pub(super) fn disconnect_rates(&mut self, t: f64) -> Vector3<f64> {
        let sf = self.p.safety;
        let mut rates = Vector3::zeros();
        if t - self.disconnect_since_s >= sf.pre_warning_s {
            rates.x = -sf.retract_speed_m_s;
            if !self.alarms.is_raised("retracting") {
                self.alarms.set(
                    "disconnect warning",
                    bits::DISCONNECT_WARNING,
                    t,
                    "plc.safety",
                    None,
                );
                self.alarms.set(
                    "retracting",
                    bits::RETRACTING,
                    t,
                    "plc.safety",
                    Some((Severity::Alarm, "emergency disconnect: retracting".into())),
                );
            }
        }
        rates
    }
}
