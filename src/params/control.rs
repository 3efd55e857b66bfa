//! `model/control.toml`: the control system's parameters and the link between it and the
//! plant (section 3.4, section 4.1.1), each declared once with its file name, unit and
//! range ([`hydraulics::parameters!`]).

use serde::Deserialize;

use crate::base::error::{Error, Result};

hydraulics::parameters! {
    /// `[link]`: the transport between the plant and the control system.
    pub struct LinkParams {
        /// Transport delay of the sensor frame, plant → PLC, in s.
        sensor_delay_s = "sensor_delay_s" in Si, Within(0.0, 1.0);
        /// Transport delay of the command frame, PLC → plant, in s.
        command_delay_s = "command_delay_s" in Si, Within(0.0, 1.0);
        /// Each frame is late by a further uniform [0, jitter_s], in s.
        jitter_s = "jitter_s" in Si, Within(0.0, 1.0);
        /// Seed of the jitter.
        seed = "seed" as u64;
        /// The plant's watchdog: with no command frame for this long (beyond the link's
        /// delays and one cycle) the valves go to neutral and the brakes are applied, in s.
        watchdog_s = "watchdog_s" in Si, Within(0.0, 10.0);
    }
}

hydraulics::parameters! {
    /// `[encoders]`: their resolution.
    pub struct EncoderParams {
        /// The slew encoder's step, in rad: a reading is rounded to it.
        slew_resolution_rad = "slew_resolution_rad" in Si, Positive;
        /// The luff encoder's step, in rad.
        luff_resolution_rad = "luff_resolution_rad" in Si, Positive;
        /// The telescope encoder's step, in m.
        telescope_resolution_m = "telescope_resolution_m" in Si, Positive;
    }
}

hydraulics::parameters! {
    /// `[position]`: the position loops of AMC and what they compensate.
    pub struct PositionParams {
        /// The slew's position gain: valve effort per rad of joint error.
        slew_gain_per_rad = "slew_gain_per_rad" in Si, Within(0.0, 1e4);
        /// The luff's position gain: valve effort per rad of joint error.
        luff_gain_per_rad = "luff_gain_per_rad" in Si, Within(0.0, 1e4);
        /// The telescope's position gain: valve effort per m of joint error.
        telescope_gain_per_m = "telescope_gain_per_m" in Si, Within(0.0, 1e4);
        /// Compensate the vessel's roll, pitch and yaw too (the spec: translations only).
        compensate_rotations = "compensate_rotations" as bool;
        /// Feed the vessel's rates forward (beyond the spec).
        rate_feed_forward = "rate_feed_forward" as bool;
        /// Where the vessel's rates come from: the motion reference unit's own, or its
        /// positions differentiated as the spec's PLC had to (section 2.3.2, fig. 4.4).
        mru_rates = "mru_rates" as MruRates;
        /// The differentiator's timeout: a position that has not changed for this long has
        /// a rate of zero (the link has stopped), in s.
        mru_differentiator_timeout_s = "mru_differentiator_timeout_s" in Si, Within(1e-3, 10.0);
        /// The first-order low-pass on the differentiated rates, in s (0: none; fig. 4.4:
        /// 0.01).
        mru_rate_filter_s = "mru_rate_filter_s" in Si, Within(0.0, 10.0);
    }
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

/// Which control system runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// The spec's structure (section 3.4, eq. 3.2-3.3): P + rate feed-forward per joint, the
    /// force loop on ρ, high-passed pressure feedback, with the gains of this file.
    Spec,
    /// The spec's, with integral action on the joint loops (`[pi]`).
    Pi,
}

impl ControllerKind {
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::Spec => "spec",
            ControllerKind::Pi => "pi",
        }
    }
}

hydraulics::parameters! {
    /// `[pi]`: the `pi` controller's integral action, u = K_p (e + ∫e dt / T_i) + K_ff q̇_sp
    /// per joint.
    pub struct PiParams {
        /// The integral time T_i per axis (slew, luff, telescope), in s (0: none, the spec's
        /// P loop on that axis).
        integral_time_s[3] = "integral_time_s" in Si, Within(0.0, 1e3);
        /// Its position gains K_p per axis: slew and luff per rad, telescope per m (the
        /// spec's are `[position]`'s; `gangway tune` searches these).
        position_gains[3] = "position_gains" in Si, Within(0.0, 1e4);
        /// A lead on its pressure feedback in AMC, (1 + s a T)/(1 + s T): the ratio a (1:
        /// none, the spec's feedback in every mode).
        pressure_lead_ratio = "pressure_lead_ratio" in Si, Within(1.0, 100.0);
        /// Where the lead's phase advance is largest, 1/(2π T √a), in Hz.
        pressure_lead_frequency_hz = "pressure_lead_frequency_hz" in Si, Within(0.1, 500.0);
        /// The pressure feedback's gain while the lead acts, valve command per bar.
        pressure_lead_gain_per_bar = "pressure_lead_gain_per_bar" in Si, Within(0.0, 1.0);
        /// The lead waits this long after AMC entry (the entry's transient), in s.
        pressure_lead_after_entry_s = "pressure_lead_after_entry_s" in Si, Within(0.0, 600.0);
        /// Its share moves between none and all over this time, in and out, in s.
        pressure_lead_ramp_s = "pressure_lead_ramp_s" in Si, Within(0.001, 600.0);
        /// The round trip the joint loops' Smith predictor removes, in s (0: none). The
        /// joints' motion over it is predicted from the commands sent in it, each at its
        /// valve's nominal joint speed, and the setpoint moved ahead by its rate.
        predictor_delay_s = "predictor_delay_s" in Si, Within(0.0, 1.0);
    }
}

hydraulics::parameters! {
    /// `[setpoint]`: how fast the operator moves the hover setpoint, and the AMC ramps.
    pub struct SetpointParams {
        /// The setpoint's radial speed at full joystick, in m/s.
        radial_speed_m_s = "radial_speed_m_s" in Si, NonNegative;
        /// The setpoint's slew speed at full joystick, in rad/s.
        slew_speed_rad_s = "slew_speed_rad_s" in Si, NonNegative;
        /// The setpoint's vertical speed at full joystick, in m/s.
        vertical_speed_m_s = "vertical_speed_m_s" in Si, NonNegative;
        /// On entering AMC the compensation ramps in over this time, in s.
        entry_ramp_s = "entry_ramp_s" in Si, Within(0.0, 60.0);
        /// On leaving AMC the output ramps to the joystick's over this time, in s.
        exit_ramp_s = "exit_ramp_s" in Si, Within(0.0, 60.0);
    }
}

hydraulics::parameters! {
    /// `[bumper]`: the bumper's force loop (section 3.4.3).
    pub struct BumperParams {
        /// The contact force held, in N.
        force_setpoint_n = "force_setpoint_n" in Si, Positive;
        /// Radial speed per newton of force error, in m/s per N.
        gain_m_s_per_n = "gain_m_s_per_n" in Si, Within(0.0, 1e-2);
        /// The force loop's largest radial speed, in m/s.
        max_radial_speed_m_s = "max_radial_speed_m_s" in Si, NonNegative;
        /// Below this force the bumper is not in contact, in N.
        min_contact_force_n = "min_contact_force_n" in Si, NonNegative;
    }
}

hydraulics::parameters! {
    /// `[pressure_feedback]`: eq. 2.79.
    pub struct PressureFeedbackParams {
        /// Pressure feedback on (eq. 2.79).
        enabled = "enabled" as bool;
        /// K_pf of eq. 2.79: valve command per bar of high-passed load pressure. The spec's
        /// PLC filters the load pressure in bar, and so does ours: the gain stays per bar.
        gain_per_bar = "gain_per_bar" in Si, Within(0.0, 1.0);
    }
}

hydraulics::parameters! {
    /// `[deadband]`: the valves' overlap.
    pub struct DeadbandParams {
        /// The valves' overlap the PLC compensates, as a fraction of the stroke.
        overlap = "overlap" in Si, Within(0.0, 0.2);
    }
}

hydraulics::parameters! {
    /// `[supervision]`: what the control system checks of its sensors and its axes.
    pub struct SupervisionParams {
        /// Sensor frames whose time stamp has not advanced this long: the link is lost, in s.
        link_timeout_s = "link_timeout_s" in Si, Within(1e-4, 10.0);
        /// Encoder rates beyond these are implausible: slew, luff (rad/s), telescope (m/s).
        encoder_rate_limit[3] = "encoder_rate_limit" in Si, Positive;
        /// A pressure changing faster than this is implausible, in Pa/s.
        pressure_rate_limit_pa_s = "pressure_rate_limit_bar_s" in Bar, Positive;
        /// Motion reference unit: a position rate beyond this is implausible, in m/s.
        mru_rate_limit_m_s = "mru_rate_limit_m_s" in Si, Positive;
        /// And an angle rate, in rad/s.
        mru_angle_rate_limit_rad_s = "mru_angle_rate_limit_rad_s" in Si, Positive;
        /// Its positions must agree with its integrated rates within this, over the
        /// window, in m.
        mru_consistency_m = "mru_consistency_m" in Si, Positive;
        /// And its angles, in rad.
        mru_consistency_rad = "mru_consistency_rad" in Si, Positive;
        /// The consistency check's memory (exponential), in s.
        mru_window_s = "mru_window_s" in Si, Within(0.01, 60.0);
        /// Following error limits in AMC: slew, luff (rad), telescope (m).
        following_error[3] = "following_error" in Si, Positive;
        /// A following error must persist this long, in s.
        following_hold_s = "following_hold_s" in Si, Within(0.0, 10.0);
        /// The motion check's window: commanded but not moving, in s.
        stall_window_s = "stall_window_s" in Si, Within(1e-3, 10.0);
        /// A window whose commands ask for less travel than this command held would is
        /// not judged.
        stall_min_command = "stall_min_command" in Si, Within(0.0, 1.0);
        /// The share of the commanded travel (at the no-load speed) the joint must make.
        stall_ratio = "stall_ratio" in Si, Within(0.0, 1.0);
        /// Supply pressure below this is a lost supply, in Pa.
        supply_low_pa = "supply_low_bar" in Bar, Positive;
        /// For this long, in s.
        supply_low_s = "supply_low_s" in Si, Within(0.0, 10.0);
    }
}

hydraulics::parameters! {
    /// `[safety]`: the emergency disconnect, the stow advisory and the safe state.
    pub struct SafetyParams {
        /// The warning before an emergency disconnect retracts, in s.
        pre_warning_s = "pre_warning_s" in Si, Within(0.0, 60.0);
        /// The radius's retraction speed, in m/s.
        retract_speed_m_s = "retract_speed_m_s" in Si, Positive;
        /// The retraction ends at this telescope extension, in m.
        retracted_m = "retracted_m" in Si, NonNegative;
        /// Stow advised when the hover error (as measured) exceeds this, in m ...
        stow_hover_error_m = "stow_hover_error_m" in Si, Positive;
        /// ... for this long, in s.
        stow_hover_s = "stow_hover_s" in Si, Within(0.0, 60.0);
        /// Stow advised when the heave exceeds this share of the heave the luffing can
        /// compensate: the tip's travel from level to the luff's limit with the telescope
        /// in, L3 sin(θ_max) (the gangway's own capacity, [`crate::control::PlcDesign`]).
        stow_heave_fraction = "stow_heave_fraction" in Si, Within(0.01, 10.0);
        /// Or the roll or pitch this, in degrees.
        stow_angle_deg = "stow_angle_deg" in Si, Within(0.0, 45.0);
        /// The advisory clears after this long below its limits, in s.
        stow_clear_s = "stow_clear_s" in Si, Within(0.0, 600.0);
    }
}

hydraulics::parameters! {
    /// `[park]`: the return to the parked pose (the pose the control system found at its
    /// first cycle, the spec's "initial position" that its operational cycle ends in).
    pub struct ParkParams {
        /// The largest valve command on the way, in [0, 1].
        max_command = "max_command" in Si, Within(0.0, 1.0);
        /// Parked when every joint is this close: slew, luff (rad), telescope (m) ...
        tolerance[3] = "tolerance" in Si, Positive;
        /// ... for this long, in s.
        settle_s = "settle_s" in Si, Within(0.0, 60.0);
    }
}

hydraulics::parameters! {
    /// The whole file.
    pub struct ControlParams {
        /// The PLC cycle, in s.
        cycle_s = "cycle_s" in Si, Within(1e-4, 0.1);
        /// Which control system runs: the spec's, or the spec's with integral action.
        controller = "controller" as ControllerKind;
        pi: PiParams = "pi";
        link: LinkParams = "link";
        encoders: EncoderParams = "encoders";
        position: PositionParams = "position";
        setpoint: SetpointParams = "setpoint";
        bumper: BumperParams = "bumper";
        pressure_feedback: PressureFeedbackParams = "pressure_feedback";
        deadband: DeadbandParams = "deadband";
        supervision: SupervisionParams = "supervision";
        safety: SafetyParams = "safety";
        park: ParkParams = "park";
    }
}

impl ControlParams {
    /// Parses and checks `text`, read from `file`.
    pub fn from_toml(file: &str, text: &str) -> Result<ControlParams> {
        let p: ControlParams = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        p.validate(file)?;
        Ok(p)
    }

    /// Range checks; errors name the file, the field and the value in the file's unit.
    pub fn validate(&self, file: &str) -> Result<()> {
        self.check("").map_err(|e| Error::parameter(file, e))
    }
}
