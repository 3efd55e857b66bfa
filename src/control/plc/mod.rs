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

mod amc;
mod bumper;
mod checks;
mod frame;
mod modes;
mod safety;

use nalgebra::Vector3;

use super::alarm::bits;
use super::design::PlcDesign;
use super::filters::{HighPass, Lead, MruDifferentiator};
use super::status::{CommandParts, Mode, ModeEvent, Status};
use super::supervision::Supervisor;
use super::{Alarm, AlarmBoard, CommandFrame, Controller, SensorFrame, Severity};
use crate::base::axis::{Axis, PerAxis};
use crate::base::error::Result;
use crate::model::joints::JointPositions;
use crate::params::{ControlParams, MruRates};

use amc::Reckoning;
use checks::Checks;

/// The in-process PLC.
#[derive(Clone)]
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
    /// The `pi` controller's lead on the pressure feedback (None: no lead), and its share
    /// of the feedback now (0 to 1).
    pressure_lead: Option<Lead>,
    lead_share: f64,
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
    /// The axes' following and motion checks.
    checks: Checks,
    /// Since when the stow advisory's condition has held (or been gone), in s.
    stow_since_s: Option<f64>,
    stow_clear_since_s: Option<f64>,
    /// The last hover cycle's joint errors q_sp − q (rad, rad, m).
    following_error: PerAxis<f64>,
    /// Each channel's alarm key ("sensor heave_m"), in the order of `Channel::ALL`, and
    /// whether it is raised.
    sensor_keys: Vec<String>,
    sensor_raised: [bool; 23],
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
    /// The `pi` controller's joint-error integrals ∫e dt since AMC began (rad·s, m·s).
    integral: PerAxis<f64>,
    /// The motions (at the valves' nominal joint speeds) of the commands sent over the
    /// Smith predictor's round trip, oldest first, and their sum: what the encoders do not
    /// show yet (rad, rad, m).
    in_flight: std::collections::VecDeque<PerAxis<f64>>,
    moved_in_flight: PerAxis<f64>,
    /// Commands remembered since the sum was last taken afresh.
    sent_since_sum: usize,
}

impl Plc {
    pub fn new(p: ControlParams, design: PlcDesign) -> Plc {
        Plc {
            checks: Checks::new(p.supervision, &design),
            pressure_filter: HighPass::new(1.0 / design.luff_natural_frequency_rad_s),
            pressure_lead: (p.controller == crate::params::ControllerKind::Pi
                && p.pi.pressure_lead_ratio > 1.0)
                .then(|| Lead::new(p.pi.pressure_lead_ratio, p.pi.pressure_lead_frequency_hz)),
            lead_share: 0.0,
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
            stow_since_s: None,
            stow_clear_since_s: None,
            following_error: PerAxis::default(),
            sensor_keys: super::Channel::ALL
                .iter()
                .map(|c| format!("sensor {}", c.name()))
                .collect(),
            sensor_raised: [false; 23],
            home: None,
            parked_since_s: None,
            park_latched: false,
            setpoint_moving: false,
            mru: MruDifferentiator::new(
                p.position.mru_differentiator_timeout_s,
                p.position.mru_rate_filter_s,
            ),
            integral: PerAxis::default(),
            in_flight: std::collections::VecDeque::new(),
            moved_in_flight: PerAxis::default(),
            sent_since_sum: 0,
        }
    }

    pub(super) fn log(&mut self, time_s: f64, mode: Mode, reason: Option<String>) {
        self.events.push(ModeEvent {
            time_s,
            mode,
            reason,
        });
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

    fn boxed_clone(&self) -> Option<Box<dyn Controller>> {
        Some(Box::new(self.clone()))
    }

    fn cycle_s(&self) -> f64 {
        self.p.cycle_s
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
                let now = Reckoning {
                    t,
                    dt,
                    q: &q,
                    r_tip_g: &r_tip_g,
                    r_tip_w: &r_tip_w,
                    frame: &frame,
                };
                match self.hover(f, &now) {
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
        // The pi controller's lead: its share ramps in after AMC entry's transient and out
        // on leaving AMC; the feedback blends the spec's and the lead's.
        let mut feedback = self.p.pressure_feedback.gain_per_bar * hp;
        if let Some(lead) = &mut self.pressure_lead {
            let led = lead.step(hp, dt);
            let pi = &self.p.pi;
            let hovering = matches!(self.mode, Mode::Amc | Mode::Bumper | Mode::Disconnect)
                && t - self.amc_since_s >= pi.pressure_lead_after_entry_s;
            let target = if hovering { 1.0 } else { 0.0 };
            let step = dt / pi.pressure_lead_ramp_s;
            self.lead_share += (target - self.lead_share).clamp(-step, step);
            feedback += self.lead_share * (pi.pressure_lead_gain_per_bar * led - feedback);
        }
        if self.p.pressure_feedback.enabled {
            parts.luff.pressure_feedback = -feedback;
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
        self.remember_sent(&u);
        if matches!(self.mode, Mode::Amc | Mode::Bumper | Mode::Disconnect) {
            self.check_motion(t, dt, &u, &q);
            if self.mode == Mode::Safe {
                return Ok(self.safe_commands(&r_tip_w));
            }
        } else {
            self.checks.reset_motion();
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
