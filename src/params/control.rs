//! `model/control.toml`: the control system's parameters and the link between it and the
//! plant (section 3.4, section 4.1.1).

use serde::Deserialize;

use crate::base::error::{Error, Result};
use crate::params::validate::Checker;

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkParams {
    /// Transport delay of the sensor frame, plant → PLC, in s.
    pub sensor_delay_s: f64,
    /// Transport delay of the command frame, PLC → plant, in s.
    pub command_delay_s: f64,
    /// Each frame is late by a further uniform [0, jitter_s], in s.
    pub jitter_s: f64,
    /// Seed of the jitter.
    pub seed: u64,
    /// The plant's watchdog: with no command frame for this long (beyond the link's
    /// delays and one cycle) the valves go to neutral and the brakes are applied, in s.
    pub watchdog_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EncoderParams {
    pub slew_resolution_rad: f64,
    pub luff_resolution_rad: f64,
    pub telescope_resolution_m: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositionParams {
    pub slew_gain_per_rad: f64,
    pub luff_gain_per_rad: f64,
    pub telescope_gain_per_m: f64,
    /// Compensate the vessel's roll, pitch and yaw too (the spec: translations only).
    pub compensate_rotations: bool,
    /// Feed the vessel's rates forward (beyond the spec).
    pub rate_feed_forward: bool,
    /// Where the vessel's rates come from: the motion reference unit's own, or its
    /// positions differentiated as the spec's PLC had to (section 2.3.2, fig. 4.4).
    pub mru_rates: MruRates,
    /// The differentiator's timeout: a position that has not changed for this long has a
    /// rate of zero (the link has stopped), in s.
    pub mru_differentiator_timeout_s: f64,
    /// The first-order low-pass on the differentiated rates, in s (0: none; fig. 4.4: 0.01).
    pub mru_rate_filter_s: f64,
}

/// Where the PLC takes the vessel's rates from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MruRates {
    /// The motion reference unit's rates, as it reports them.
    Measured,
    /// Its positions and angles differentiated by the differentiator for uncertain sample
    /// times (section 2.3.2), the Euler angles' rates turned into body rates.
    Differentiated,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetpointParams {
    pub radial_speed_m_s: f64,
    pub slew_speed_rad_s: f64,
    pub vertical_speed_m_s: f64,
    /// On entering AMC the compensation ramps in over this time, in s.
    pub entry_ramp_s: f64,
    /// On leaving AMC the output ramps to the joystick's over this time, in s.
    pub exit_ramp_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumperParams {
    pub force_setpoint_n: f64,
    pub gain_m_s_per_n: f64,
    pub max_radial_speed_m_s: f64,
    pub min_contact_force_n: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PressureFeedbackParams {
    pub enabled: bool,
    /// K_pf of eq. 2.79: valve command per bar of high-passed load pressure.
    pub gain_per_bar: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeadbandParams {
    /// The valves' overlap the PLC compensates, as a fraction of the stroke.
    pub overlap: f64,
}

/// `[supervision]`: what the control system checks of its sensors and its axes.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupervisionParams {
    /// Sensor frames whose time stamp has not advanced this long: the link is lost, in s.
    pub link_timeout_s: f64,
    /// Encoder rates beyond these are implausible: slew, luff (rad/s), telescope (m/s).
    pub encoder_rate_limit: [f64; 3],
    /// A pressure changing faster than this is implausible, in bar/s.
    pub pressure_rate_limit_bar_s: f64,
    /// Motion reference unit: a position rate beyond this is implausible, in m/s.
    pub mru_rate_limit_m_s: f64,
    /// And an angle rate, in rad/s.
    pub mru_angle_rate_limit_rad_s: f64,
    /// Its positions must agree with its integrated rates within this, over the window, in m.
    pub mru_consistency_m: f64,
    /// And its angles, in rad.
    pub mru_consistency_rad: f64,
    /// The consistency check's memory (exponential), in s.
    pub mru_window_s: f64,
    /// Following error limits in AMC: slew, luff (rad), telescope (m).
    pub following_error: [f64; 3],
    /// A following error must persist this long, in s.
    pub following_hold_s: f64,
    /// The motion check's window: commanded but not moving, in s.
    pub stall_window_s: f64,
    /// A window whose commands ask for less travel than this command held would is not
    /// judged.
    pub stall_min_command: f64,
    /// The share of the commanded travel (at the no-load speed) the joint must make.
    pub stall_ratio: f64,
    /// Supply pressure below this is a lost supply, in bar.
    pub supply_low_bar: f64,
    /// For this long, in s.
    pub supply_low_s: f64,
}

/// `[safety]`: the emergency disconnect, the stow advisory and the safe state.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SafetyParams {
    /// The warning before an emergency disconnect retracts, in s.
    pub pre_warning_s: f64,
    /// The radius's retraction speed, in m/s.
    pub retract_speed_m_s: f64,
    /// The retraction ends at this telescope extension, in m.
    pub retracted_m: f64,
    /// Stow advised when the hover error (as measured) exceeds this, in m ...
    pub stow_hover_error_m: f64,
    /// ... for this long, in s.
    pub stow_hover_s: f64,
    /// Stow advised when the heave exceeds this share of the heave the luffing can
    /// compensate: the tip's travel from level to the luff's limit with the telescope in,
    /// L3 sin(θ_max) (the gangway's own capacity, [`crate::control::PlcDesign`]).
    pub stow_heave_fraction: f64,
    /// Or the roll or pitch this, in degrees.
    pub stow_angle_deg: f64,
    /// The advisory clears after this long below its limits, in s.
    pub stow_clear_s: f64,
}

/// `[park]`: the return to the parked pose (the pose the control system found at its first
/// cycle, the spec's "initial position" that its operational cycle ends in).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParkParams {
    /// The largest valve command on the way, in [0, 1].
    pub max_command: f64,
    /// Parked when every joint is this close: slew, luff (rad), telescope (m) ...
    pub tolerance: [f64; 3],
    /// ... for this long, in s.
    pub settle_s: f64,
}

/// The whole file.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlParams {
    /// The PLC cycle, in s.
    pub cycle_s: f64,
    pub link: LinkParams,
    pub encoders: EncoderParams,
    pub position: PositionParams,
    pub setpoint: SetpointParams,
    pub bumper: BumperParams,
    pub pressure_feedback: PressureFeedbackParams,
    pub deadband: DeadbandParams,
    pub supervision: SupervisionParams,
    pub safety: SafetyParams,
    pub park: ParkParams,
}

impl ControlParams {
    /// Parses and checks `text`, read from `file`.
    pub fn from_toml(file: &str, text: &str) -> Result<ControlParams> {
        let p: ControlParams = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        p.validate(file)?;
        Ok(p)
    }

    /// Range checks; errors name the file, the field and the value.
    pub fn validate(&self, file: &str) -> Result<()> {
        let c = Checker::new(file);
        c.within("cycle_s", self.cycle_s, 1e-4, 0.1)?;
        let l = c.table("link");
        l.within("sensor_delay_s", self.link.sensor_delay_s, 0.0, 1.0)?;
        l.within("command_delay_s", self.link.command_delay_s, 0.0, 1.0)?;
        l.within("jitter_s", self.link.jitter_s, 0.0, 1.0)?;
        l.within("watchdog_s", self.link.watchdog_s, 0.0, 10.0)?;
        let v = c.table("supervision");
        let sv = &self.supervision;
        v.within("link_timeout_s", sv.link_timeout_s, 1e-4, 10.0)?;
        for (i, r) in sv.encoder_rate_limit.iter().enumerate() {
            v.positive(&format!("encoder_rate_limit[{i}]"), *r)?;
        }
        for (i, r) in sv.following_error.iter().enumerate() {
            v.positive(&format!("following_error[{i}]"), *r)?;
        }
        v.positive("pressure_rate_limit_bar_s", sv.pressure_rate_limit_bar_s)?;
        v.positive("mru_rate_limit_m_s", sv.mru_rate_limit_m_s)?;
        v.positive("mru_angle_rate_limit_rad_s", sv.mru_angle_rate_limit_rad_s)?;
        v.positive("mru_consistency_m", sv.mru_consistency_m)?;
        v.positive("mru_consistency_rad", sv.mru_consistency_rad)?;
        v.within("mru_window_s", sv.mru_window_s, 0.01, 60.0)?;
        v.within("following_hold_s", sv.following_hold_s, 0.0, 10.0)?;
        v.within("stall_window_s", sv.stall_window_s, 1e-3, 10.0)?;
        v.within("stall_min_command", sv.stall_min_command, 0.0, 1.0)?;
        v.within("stall_ratio", sv.stall_ratio, 0.0, 1.0)?;
        v.positive("supply_low_bar", sv.supply_low_bar)?;
        v.within("supply_low_s", sv.supply_low_s, 0.0, 10.0)?;
        let y = c.table("safety");
        let sf = &self.safety;
        y.within("pre_warning_s", sf.pre_warning_s, 0.0, 60.0)?;
        y.positive("retract_speed_m_s", sf.retract_speed_m_s)?;
        y.non_negative("retracted_m", sf.retracted_m)?;
        y.positive("stow_hover_error_m", sf.stow_hover_error_m)?;
        y.within("stow_hover_s", sf.stow_hover_s, 0.0, 60.0)?;
        y.within("stow_heave_fraction", sf.stow_heave_fraction, 0.01, 10.0)?;
        y.within("stow_angle_deg", sf.stow_angle_deg, 0.0, 45.0)?;
        y.within("stow_clear_s", sf.stow_clear_s, 0.0, 600.0)?;
        let e = c.table("encoders");
        e.positive("slew_resolution_rad", self.encoders.slew_resolution_rad)?;
        e.positive("luff_resolution_rad", self.encoders.luff_resolution_rad)?;
        e.positive(
            "telescope_resolution_m",
            self.encoders.telescope_resolution_m,
        )?;
        let p = c.table("position");
        p.within(
            "slew_gain_per_rad",
            self.position.slew_gain_per_rad,
            0.0,
            1e4,
        )?;
        p.within(
            "luff_gain_per_rad",
            self.position.luff_gain_per_rad,
            0.0,
            1e4,
        )?;
        p.within(
            "telescope_gain_per_m",
            self.position.telescope_gain_per_m,
            0.0,
            1e4,
        )?;
        p.within(
            "mru_differentiator_timeout_s",
            self.position.mru_differentiator_timeout_s,
            1e-3,
            10.0,
        )?;
        p.within(
            "mru_rate_filter_s",
            self.position.mru_rate_filter_s,
            0.0,
            10.0,
        )?;
        let k = c.table("park");
        k.within("max_command", self.park.max_command, 0.0, 1.0)?;
        for (i, v) in self.park.tolerance.iter().enumerate() {
            k.positive(&format!("tolerance[{i}]"), *v)?;
        }
        k.within("settle_s", self.park.settle_s, 0.0, 60.0)?;
        let s = c.table("setpoint");
        s.non_negative("radial_speed_m_s", self.setpoint.radial_speed_m_s)?;
        s.non_negative("slew_speed_rad_s", self.setpoint.slew_speed_rad_s)?;
        s.non_negative("vertical_speed_m_s", self.setpoint.vertical_speed_m_s)?;
        s.within("entry_ramp_s", self.setpoint.entry_ramp_s, 0.0, 60.0)?;
        s.within("exit_ramp_s", self.setpoint.exit_ramp_s, 0.0, 60.0)?;
        let b = c.table("bumper");
        b.positive("force_setpoint_n", self.bumper.force_setpoint_n)?;
        b.within("gain_m_s_per_n", self.bumper.gain_m_s_per_n, 0.0, 1e-2)?;
        b.non_negative("max_radial_speed_m_s", self.bumper.max_radial_speed_m_s)?;
        b.non_negative("min_contact_force_n", self.bumper.min_contact_force_n)?;
        c.table("pressure_feedback").within(
            "gain_per_bar",
            self.pressure_feedback.gain_per_bar,
            0.0,
            1.0,
        )?;
        c.table("deadband")
            .within("overlap", self.deadband.overlap, 0.0, 0.2)
    }
}
