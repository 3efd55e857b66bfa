//! The gangway's control system, as the spec's PLC runs it (section 3.4, figs. 3.6-3.8),
//! one cycle at a time on the sensor frame alone.
//!
//! ```text
//! encoders ─ FK ─ r_tip,g ─┐                          (eq. 2.33)  r_tip,w = r_o + R r_tip,g
//! MRU ─ r_o, R, rates ─────┤
//! buttons ─ mode ──────────┤  AMC:  r_sp,w moved by the joystick (ρ, φ, z) or, in bumper
//!                          │        mode, by the force loop on ρ;
//!                          │        r_err,w = r_sp,w − r_tip,w                 (eq. 2.34)
//!                          │        r_sp,g  = r_tip,g + Rᵀ r_err,w             (eq. 2.35)
//!                          │        q_sp = IK(r_sp,g), q̇_sp = J⁻¹ ṙ_sp,g
//!                          │        u = K_p (q_sp − q) + q̇_sp / q̇_max          (eq. 3.2-3.3)
//!                          │  manual: u = joystick
//! pressures ─ p_L ─ HP ────┴─ u_luff −= K_pf HP(p_L)                           (eq. 2.78-2.80)
//!                              u → deadband/span compensation → valves
//! ```
//!
//! R is the vessel's attitude (world ← gangway); with `compensate_rotations = false` it is
//! the identity, as in the spec's TwinCAT program ("rotation of vectors has not been
//! implemented"). The spec writes R_g^w for world → gangway, so its R_g^{w −1} is our R.

use nalgebra::{Isometry3, Rotation3, Vector3};

use super::alarm::bits;
use super::channel::Instrument;
use super::design::PlcDesign;
use super::filters::{HighPass, MruDifferentiator};
use super::status::{
    CommandParts, Mode, ModeEvent, Status, BUTTON_AMC, BUTTON_BUMPER, BUTTON_DISCONNECT,
    BUTTON_PARK, BUTTON_RESET,
};
use super::supervision::{Findings, Supervisor};
use super::{Alarm, AlarmBoard, CommandFrame, Controller, SensorFrame, Severity};
use crate::base::axis::{Axis, PerAxis};
use crate::base::error::Result;
use crate::model::joints::JointPositions;
use crate::model::kinematics::{cartesian_to_cylindrical, cylindrical_to_cartesian};
use crate::params::{ControlParams, MruRates};

/// The vessel's pose as the PLC reckons it, and the gangway's mounting on it.
struct VesselFrame {
    /// World ← vessel (the spec's R_g^{w −1}).
    rotation: Rotation3<f64>,
    origin: Vector3<f64>,
    /// Vessel ← gangway.
    mounting: Isometry3<f64>,
}

impl VesselFrame {
    /// A gangway-frame point in the world (eq. 2.33).
    fn to_world(&self, p_g: &Vector3<f64>) -> Vector3<f64> {
        self.origin + self.rotation * (self.mounting * nalgebra::Point3::from(*p_g)).coords
    }

    /// A world point in the gangway frame.
    fn to_gangway(&self, p_w: &Vector3<f64>) -> Vector3<f64> {
        let p_v = self.rotation.inverse() * (p_w - self.origin);
        (self.mounting.inverse() * nalgebra::Point3::from(p_v)).coords
    }

    /// A world vector in the gangway frame.
    fn vector_to_gangway(&self, v_w: &Vector3<f64>) -> Vector3<f64> {
        self.mounting.rotation.inverse() * (self.rotation.inverse() * v_w)
    }
}

/// The in-process PLC.
pub struct Plc {
    p: ControlParams,
    design: PlcDesign,
    mode: Mode,
    setpoint_w: Vector3<f64>,
    /// Cycles run: the PLC's own clock.
    cycles: u64,
    /// When AMC began, on the PLC's clock, in s.
    amc_since_s: f64,
    /// The command when AMC was left, and when: the output ramps from it.
    exit_from: Option<(PerAxis<f64>, f64)>,
    pressure_filter: HighPass,
    /// A valve was saturated last cycle: the setpoint integrators stop (anti-windup).
    saturated: bool,
    last_output: PerAxis<f64>,
    /// AMC was refused or ended on its own: it waits for the button's release.
    amc_latched: bool,
    /// The bumper's refusal was logged for this press.
    bumper_refused: bool,
    events: Vec<ModeEvent>,
    supervisor: Supervisor,
    alarms: AlarmBoard,
    /// When the emergency disconnect began, on the PLC's clock, in s.
    disconnect_since_s: f64,
    /// The last cycle's buttons, for presses.
    last_buttons: u32,
    /// Since when each axis's following error has been beyond its limit, in s.
    following_since_s: PerAxis<Option<f64>>,
    /// Since when the stow advisory's condition has held (or been gone), in s.
    stow_since_s: Option<f64>,
    stow_clear_since_s: Option<f64>,
    /// The last hover cycle's joint errors q_sp − q (rad, rad, m).
    following_error: PerAxis<f64>,
    /// Each channel's alarm key ("sensor heave_m"), in the order of `Channel::ALL`, and
    /// whether it is raised.
    sensor_keys: Vec<String>,
    sensor_raised: [bool; 23],
    /// Per axis, the motion check's window: (start s, position, the travel its commands
    /// ask for).
    motion_check: PerAxis<Option<(f64, f64, f64)>>,
    /// The parked pose: the encoders at the first cycle.
    home: Option<JointPositions>,
    /// Since when every joint has been within its parking tolerance, in s.
    parked_since_s: Option<f64>,
    /// Parking ended (parked, or stopped): it waits for the button's release.
    park_latched: bool,
    /// The vessel's rates from the MRU's positions (`mru_rates = "differentiated"`).
    mru: MruDifferentiator,
    /// The hover setpoint moved in the last cycle.
    setpoint_moving: bool,
}

impl Plc {
    pub fn new(p: ControlParams, design: PlcDesign) -> Plc {
        Plc {
            pressure_filter: HighPass::new(1.0 / design.luff_natural_frequency_rad_s),
            p,
            design,
            mode: Mode::Manual,
            setpoint_w: Vector3::zeros(),
            cycles: 0,
            amc_since_s: 0.0,
            exit_from: None,
            saturated: false,
            last_output: PerAxis::default(),
            amc_latched: false,
            bumper_refused: false,
            events: Vec::new(),
            supervisor: Supervisor::new(p.supervision),
            alarms: AlarmBoard::default(),
            disconnect_since_s: 0.0,
            last_buttons: 0,
            following_since_s: PerAxis::default(),
            stow_since_s: None,
            stow_clear_since_s: None,
            following_error: PerAxis::default(),
            sensor_keys: super::Channel::ALL
                .iter()
                .map(|c| format!("sensor {}", c.name()))
                .collect(),
            motion_check: PerAxis::default(),
            sensor_raised: [false; 23],
            home: None,
            parked_since_s: None,
            park_latched: false,
            setpoint_moving: false,
            mru: MruDifferentiator::new(
                p.position.mru_differentiator_timeout_s,
                p.position.mru_rate_filter_s,
            ),
        }
    }

    /// Enters the safe state (valves neutral, brakes applied) for `cause`.
    fn enter_safe(&mut self, t: f64, cause: String) {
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
    fn supervise(&mut self, t: f64, f: &SensorFrame, found: &Findings) {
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
        for (k, ch) in super::Channel::ALL.into_iter().enumerate() {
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
                        self.p.supervision.supply_low_bar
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
    fn leave_safe(&mut self, t: f64, f: &SensorFrame, found: &Findings) {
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
            self.following_since_s = PerAxis::default();
            self.log(t, Mode::Manual, Some("reset".into()));
        }
    }

    /// The stow advisory: the hover error as measured, or the sea beyond its limits.
    fn stow_advisory(&mut self, t: f64, f: &SensorFrame, r_tip_w: &Vector3<f64>) {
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

    /// The following error of each axis in AMC: beyond its limit for the hold time, the
    /// axis is not following its command (a jam, a burst hose, a stuck valve).
    /// Commanded but not moving, on the valve commands as sent (`u`, after the pressure
    /// feedback and the clamp): over each window the joint must travel, in the commanded
    /// direction, a share of what the commands would move it at the valves' no-load speed
    /// (pressure-compensated: flow by opening). A jam stops it, a burst chamber moves it the
    /// wrong way; commands too small to tell are not judged. The motor-driven axes only:
    /// the luffing cylinder drives a boom that rings at 3 Hz against its oil (eq. 2.76), so
    /// a window's travel lags its commands; it is judged by its following error alone.
    fn check_motion(&mut self, t: f64, dt: f64, u: &PerAxis<f64>, q: &JointPositions) {
        let sv = self.p.supervision;
        let q = q.as_vector();
        for a in [Axis::Slew, Axis::Telescope] {
            let k = a.index();
            let w = &mut self.motion_check[a];
            let start = *w.get_or_insert((t, q[k], 0.0));
            let speed = if u[a] >= 0.0 {
                self.design.max_joint_speed[a]
            } else {
                self.design.max_joint_speed_negative[a]
            };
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
                    self.mode.name(),
                    (q[k] - q0),
                    expected,
                    sv.stall_window_s
                );
                self.not_following(t, a, message);
                return;
            }
        }
    }

    /// An axis does not follow: its alarm, and the safe state.
    fn not_following(&mut self, t: f64, a: Axis, message: String) {
        self.alarms.set(
            &format!("{} following", a.name()),
            bits::FOLLOWING,
            t,
            "plc.following",
            Some((Severity::Alarm, message)),
        );
        self.enter_safe(t, format!("{} not following", a.name()));
    }

    fn check_following(&mut self, t: f64, error: &PerAxis<f64>, u: &PerAxis<f64>) {
        let sv = self.p.supervision;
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
                    self.mode.name(),
                    error[a],
                    t - since,
                    u[a]
                );
                self.not_following(t, a, message);
                return;
            }
        }
    }

    fn log(&mut self, time_s: f64, mode: Mode, reason: Option<String>) {
        self.events.push(ModeEvent {
            time_s,
            mode,
            reason,
        });
    }

    /// World ← vessel rotation and the vessel origin in the world, from the MRU.
    fn vessel_frame(&self, f: &SensorFrame) -> VesselFrame {
        let d = f.motion_reference.pose;
        let r = if self.p.position.compensate_rotations {
            Rotation3::from_euler_angles(d[3], d[4], d[5])
        } else {
            Rotation3::identity()
        };
        VesselFrame {
            rotation: r,
            origin: Vector3::new(d[0], d[1], d[2]),
            mounting: self.design.mounting,
        }
    }

    /// The joint setpoint for a local setpoint, or why there is none.
    fn joint_setpoint(&self, r_sp_g: &Vector3<f64>) -> std::result::Result<JointPositions, String> {
        let q = self
            .design
            .dh
            .inverse(r_sp_g)
            .map_err(|e| format!("setpoint outside the workspace ({e})"))?;
        for a in Axis::ALL {
            let (lo, hi) = self.design.joint_limits[a];
            let v = q.as_vector()[a.index()];
            if !(lo..=hi).contains(&v) {
                return Err(format!(
                    "setpoint outside the workspace: {} {v:.4} beyond [{lo:.4}, {hi:.4}]",
                    a.name()
                ));
            }
        }
        Ok(q)
    }

    /// Decides the mode from the buttons; refusals are logged once per reason.
    fn update_mode(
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
    fn park(&mut self, t: f64, q: &JointPositions) -> PerAxis<f64> {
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

    fn leave_amc(&mut self, t: f64, reason: Option<String>) {
        self.mode = Mode::Manual;
        self.exit_from = Some((self.last_output, t));
        self.log(t, Mode::Manual, reason);
    }

    /// The hover loop: the valve commands and their parts, or why AMC must end.
    /// The share of the hover compensation at PLC time `t`: 0 at AMC entry, 1 after the
    /// entry ramp.
    fn entry_weight(&self, t: f64) -> f64 {
        let ramp = self.p.setpoint.entry_ramp_s;
        if ramp > 0.0 {
            ((t - self.amc_since_s) / ramp).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn hover(
        &mut self,
        t: f64,
        f: &SensorFrame,
        frame: &VesselFrame,
        dt: f64,
        q: &JointPositions,
        r_tip_g: &Vector3<f64>,
        r_tip_w: &Vector3<f64>,
    ) -> std::result::Result<(PerAxis<f64>, PerAxis<CommandParts>), String> {
        let j = f.operator.joystick;
        let s = &self.p.setpoint;
        // Setpoint generation (section 3.4.1, fig. 3.6): the joystick's rates in (ρ, φ, z)
        // about the slew axis; in bumper mode the force loop sets ρ̇ (section 3.4.3).
        let mut rates = Vector3::new(
            j[0] * s.radial_speed_m_s,
            j[1] * s.slew_speed_rad_s,
            j[2] * s.vertical_speed_m_s,
        );
        if self.mode == Mode::Disconnect {
            // The warning holds the tip where it is; then the radius retracts.
            let sf = self.p.safety;
            rates = Vector3::zeros();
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
        }
        if self.mode == Mode::Bumper {
            let b = &self.p.bumper;
            let error = b.force_setpoint_n - f.bumper_force_n;
            rates.x =
                (b.gain_m_s_per_n * error).clamp(-b.max_radial_speed_m_s, b.max_radial_speed_m_s);
        }
        let mut local_sp = frame.to_gangway(&self.setpoint_w);
        // A world-fixed point seen from the moving vessel moves at ṙ_v = −Rᵀ v_o − ω × r_v
        // (ω in the vessel frame); here in the gangway frame, at the setpoint.
        let m = &f.motion_reference;
        let v_o = Vector3::new(m.rates[0], m.rates[1], m.rates[2]);
        let omega = if self.p.position.compensate_rotations {
            Vector3::new(m.rates[3], m.rates[4], m.rates[5])
        } else {
            Vector3::zeros()
        };
        let r_sp_v = (frame.mounting * nalgebra::Point3::from(local_sp)).coords;
        let world_fixed_g = frame.mounting.rotation.inverse()
            * (-(frame.rotation.inverse() * v_o) - omega.cross(&r_sp_v));
        // Bumpless entry: over the entry ramp the setpoint is carried along with the vessel
        // by the fraction (1 − w) of its motion, so that the command grows from zero with w
        // instead of jumping to the whole compensation.
        let w = self.entry_weight(t);
        let mut sp_rate_g = Vector3::zeros();
        self.setpoint_moving = w < 1.0 || (!self.saturated && rates.norm() > 0.0);
        if w < 1.0 {
            local_sp -= (1.0 - w) * world_fixed_g * dt;
            self.setpoint_w = frame.to_world(&local_sp);
        }
        if !self.saturated && rates.norm() > 0.0 {
            let mut cyl = cartesian_to_cylindrical(&local_sp);
            cyl += rates * dt;
            let moved = cylindrical_to_cartesian(&cyl);
            sp_rate_g = (moved - local_sp) / dt;
            self.setpoint_w = frame.to_world(&moved);
        }
        // Eq. 2.33-2.35: r_sp,g = r_tip,g + Rᵀ r_err,w.
        let r_err_w = self.setpoint_w - r_tip_w;
        let r_sp_g = r_tip_g + frame.vector_to_gangway(&r_err_w);
        let q_sp = self.joint_setpoint(&r_sp_g)?;
        // The setpoint's velocity in the gangway frame: the joystick's, and the world-fixed
        // point's (its share w during the entry ramp) from the motion reference unit's rates.
        let mut v_sp_g = sp_rate_g;
        if self.p.position.rate_feed_forward {
            v_sp_g += w * world_fixed_g;
        }
        let q_dot_sp = self
            .design
            .dh
            .joint_velocity(&q_sp, &v_sp_g)
            .unwrap_or_else(|_| Vector3::zeros());
        let gains = PerAxis::new(
            self.p.position.slew_gain_per_rad,
            self.p.position.luff_gain_per_rad,
            self.p.position.telescope_gain_per_m,
        );
        let mut parts = PerAxis::<CommandParts>::default();
        let mut u = PerAxis::default();
        for a in Axis::ALL {
            let k = a.index();
            let mut e = q_sp.as_vector()[k] - q.as_vector()[k];
            if a == Axis::Slew {
                e = (e + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
            }
            self.following_error[a] = e;
            let part = &mut parts[a];
            part.proportional = gains[a] * e;
            let q_dot_max = if q_dot_sp[k] >= 0.0 {
                self.design.max_joint_speed[a]
            } else {
                self.design.max_joint_speed_negative[a]
            };
            part.feed_forward = q_dot_sp[k] / q_dot_max;
            u[a] = part.proportional + part.feed_forward;
        }
        Ok((u, parts))
    }
}

impl Plc {
    /// The safe state's commands: valves neutral, brakes applied.
    fn safe_commands(&mut self, r_tip_w: &Vector3<f64>) -> CommandFrame {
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
}

/// The valves' overlap compensated: a command past zero opens beyond the overlap at once,
/// the rest of the stroke scaled to fit (section 3.4.2).
pub fn deadband_compensation(u: f64, overlap: f64) -> f64 {
    if u.abs() < 1e-6 {
        0.0
    } else {
        u.signum() * (overlap + (1.0 - overlap) * u.abs().min(1.0))
    }
}

/// Eq. 2.78: the load pressure p_L = p_A − p_B/μ_c, in Pa.
pub fn load_pressure_pa(p_a_pa: f64, p_b_pa: f64, area_ratio: f64) -> f64 {
    p_a_pa - p_b_pa / area_ratio
}

impl Controller for Plc {
    fn name(&self) -> &str {
        "plc"
    }

    fn cycle(&mut self, f: &SensorFrame) -> Result<CommandFrame> {
        // The PLC's own clock: the frame's time stamp may be late or repeated over the link.
        let dt = self.p.cycle_s;
        let t = self.cycles as f64 * dt;
        self.cycles += 1;
        let enc = f.encoders;
        let q = JointPositions::new(enc.slew, enc.luff, enc.telescope);
        if self.home.is_none() && q.as_vector().iter().all(|v| v.is_finite()) {
            self.home = Some(q);
        }
        // The vessel's rates as configured: the MRU's own, or its positions differentiated
        // (every cycle, so that the differentiator sees each new sample when it arrives);
        // the supervisor judges the frame as it came.
        let differentiated = (self.p.position.mru_rates == MruRates::Differentiated).then(|| {
            let mut g = *f;
            g.motion_reference.rates = self.mru.rates(&f.motion_reference.pose, t);
            g
        });
        let r_tip_g = self.design.dh.tip_position(&q);
        let frame = self.vessel_frame(f);
        let r_tip_w = frame.to_world(&r_tip_g);
        let found = self.supervisor.check(t, f);
        self.supervise(t, f, &found);
        if self.mode == Mode::Safe {
            self.leave_safe(t, f, &found);
        }
        if self.mode == Mode::Safe {
            self.last_buttons = f.operator.buttons;
            return Ok(self.safe_commands(&r_tip_w));
        }
        let f = differentiated.as_ref().unwrap_or(f);
        self.update_mode(t, f, &r_tip_w, &r_tip_g);
        self.last_buttons = f.operator.buttons;
        if r_tip_w.iter().all(|v| v.is_finite()) {
            self.stow_advisory(t, f, &r_tip_w);
        }

        let j = f.operator.joystick;
        let manual = PerAxis::new(j[1], j[2], j[0]);
        self.setpoint_moving = false;
        let mut parts = PerAxis::<CommandParts>::default();
        let mut u = match self.mode {
            Mode::Manual => manual,
            Mode::Park => self.park(t, &q),
            Mode::Safe => PerAxis::default(),
            Mode::Amc | Mode::Bumper | Mode::Disconnect => {
                match self.hover(t, f, &frame, dt, &q, &r_tip_g, &r_tip_w) {
                    Ok((u, p)) => {
                        parts = p;
                        let error = self.following_error;
                        self.check_following(t, &error, &u);
                        if self.mode == Mode::Disconnect
                            && f.encoders.telescope <= self.p.safety.retracted_m
                        {
                            self.alarms
                                .set("retracting", bits::RETRACTING, t, "plc.safety", None);
                            self.alarms.event(
                                t,
                                Severity::Info,
                                "plc.safety",
                                "emergency disconnect: retracted, the tip hovers clear".into(),
                            );
                            self.mode = Mode::Amc;
                            self.log(t, Mode::Amc, Some("disconnected".into()));
                        }
                        if self.mode == Mode::Safe {
                            return Ok(self.safe_commands(&r_tip_w));
                        }
                        u
                    }
                    Err(reason) => {
                        self.leave_amc(t, Some(format!("AMC ended: {reason}")));
                        self.amc_latched = true;
                        manual
                    }
                }
            }
        };
        // Bumpless exit: ramp from the last AMC command to the joystick's.
        if let (Mode::Manual, Some((from, since))) = (self.mode, self.exit_from) {
            let ramp = self.p.setpoint.exit_ramp_s;
            let w = if ramp > 0.0 {
                ((t - since) / ramp).clamp(0.0, 1.0)
            } else {
                1.0
            };
            if w >= 1.0 {
                self.exit_from = None;
            }
            u = PerAxis::from_fn(|a| (1.0 - w) * from[a] + w * u[a]);
        }
        // Pressure feedback on the luffing (eq. 2.78-2.80), in every mode.
        let [p_a, p_b] = f.pressures_pa.luff;
        let p_l_bar = load_pressure_pa(p_a, p_b, self.design.luff_area_ratio) / 1e5;
        // An implausible transmitter (NaN) does not reach the filter: the feedback pauses.
        let plausible = p_l_bar.is_finite()
            && !found.implausible.iter().any(|(c, _)| {
                matches!(
                    c,
                    super::Channel::LuffAPressureBar | super::Channel::LuffBPressureBar
                )
            });
        let hp = if plausible {
            self.pressure_filter.step(p_l_bar, dt)
        } else {
            0.0
        };
        if self.p.pressure_feedback.enabled {
            parts.luff.pressure_feedback = -self.p.pressure_feedback.gain_per_bar * hp;
            u.luff += parts.luff.pressure_feedback;
        }
        // Nothing that is not a number reaches a valve.
        if let Some(a) = Axis::ALL.iter().find(|&&a| !u[a].is_finite()) {
            let a = *a;
            self.enter_safe(t, format!("{} command not finite", a.name()));
            return Ok(self.safe_commands(&r_tip_w));
        }
        self.saturated = Axis::ALL.iter().any(|&a| u[a].abs() >= 1.0);
        let u = u.map(|_, v| v.clamp(-1.0, 1.0));
        self.last_output = u;
        if matches!(self.mode, Mode::Amc | Mode::Bumper | Mode::Disconnect) {
            self.check_motion(t, dt, &u, &q);
            if self.mode == Mode::Safe {
                return Ok(self.safe_commands(&r_tip_w));
            }
        } else {
            self.motion_check = PerAxis::default();
        }
        let overlap = self.p.deadband.overlap;
        let valves = u.map(|a, v| {
            let out = deadband_compensation(v, overlap);
            parts[a].deadband = out - v;
            out
        });
        let status = Status {
            mode: self.mode,
            setpoint_w: matches!(self.mode, Mode::Amc | Mode::Bumper | Mode::Disconnect)
                .then(|| self.setpoint_w.into()),
            setpoint_moving: self.setpoint_moving,
            tip_w: r_tip_w.into(),
            force_setpoint_n: (self.mode == Mode::Bumper).then_some(self.p.bumper.force_setpoint_n),
            parts,
        };
        Ok(CommandFrame {
            valves,
            status: Some(status),
            alarms: self.alarms.word(),
            ..CommandFrame::default()
        })
    }

    fn events(&mut self) -> Vec<ModeEvent> {
        std::mem::take(&mut self.events)
    }

    fn alarms(&mut self) -> Vec<Alarm> {
        self.alarms.take()
    }
}
