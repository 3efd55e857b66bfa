//! The sensor frame's measured channels by name: what a sensor fault acts on and what the
//! controller's plausibility checks watch. Names carry the unit of the edge (bar for
//! pressures), as in the HIL layout; values inside are SI.

use serde::Deserialize;

use super::SensorFrame;
use crate::base::axis::Axis;

/// One measured channel of a [`SensorFrame`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    SlewAngleRad,
    LuffAngleRad,
    TelescopeExtensionM,
    SlewAPressureBar,
    SlewBPressureBar,
    LuffAPressureBar,
    LuffBPressureBar,
    TelescopeAPressureBar,
    TelescopeBPressureBar,
    SupplyPressureBar,
    BumperForceN,
    SurgeM,
    SwayM,
    HeaveM,
    RollRad,
    PitchRad,
    YawRad,
    SurgeRateMS,
    SwayRateMS,
    HeaveRateMS,
    RollRateRadS,
    PitchRateRadS,
    YawRateRadS,
}

/// What kind of instrument a channel is, for its plausibility limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Instrument {
    Encoder(Axis),
    Pressure,
    Force,
    MotionReference,
}

impl Channel {
    pub const ALL: [Channel; 23] = [
        Channel::SlewAngleRad,
        Channel::LuffAngleRad,
        Channel::TelescopeExtensionM,
        Channel::SlewAPressureBar,
        Channel::SlewBPressureBar,
        Channel::LuffAPressureBar,
        Channel::LuffBPressureBar,
        Channel::TelescopeAPressureBar,
        Channel::TelescopeBPressureBar,
        Channel::SupplyPressureBar,
        Channel::BumperForceN,
        Channel::SurgeM,
        Channel::SwayM,
        Channel::HeaveM,
        Channel::RollRad,
        Channel::PitchRad,
        Channel::YawRad,
        Channel::SurgeRateMS,
        Channel::SwayRateMS,
        Channel::HeaveRateMS,
        Channel::RollRateRadS,
        Channel::PitchRateRadS,
        Channel::YawRateRadS,
    ];

    /// Its name in files and messages.
    pub fn name(self) -> &'static str {
        use Channel::*;
        match self {
            SlewAngleRad => "slew_angle_rad",
            LuffAngleRad => "luff_angle_rad",
            TelescopeExtensionM => "telescope_extension_m",
            SlewAPressureBar => "slew_a_pressure_bar",
            SlewBPressureBar => "slew_b_pressure_bar",
            LuffAPressureBar => "luff_a_pressure_bar",
            LuffBPressureBar => "luff_b_pressure_bar",
            TelescopeAPressureBar => "telescope_a_pressure_bar",
            TelescopeBPressureBar => "telescope_b_pressure_bar",
            SupplyPressureBar => "supply_pressure_bar",
            BumperForceN => "bumper_force_n",
            SurgeM => "surge_m",
            SwayM => "sway_m",
            HeaveM => "heave_m",
            RollRad => "roll_rad",
            PitchRad => "pitch_rad",
            YawRad => "yaw_rad",
            SurgeRateMS => "surge_rate_m_s",
            SwayRateMS => "sway_rate_m_s",
            HeaveRateMS => "heave_rate_m_s",
            RollRateRadS => "roll_rate_rad_s",
            PitchRateRadS => "pitch_rate_rad_s",
            YawRateRadS => "yaw_rate_rad_s",
        }
    }

    /// SI per unit of its name (1e5 Pa per bar; 1 otherwise).
    pub fn si_per_unit(self) -> f64 {
        match self.instrument() {
            Instrument::Pressure => 1e5,
            _ => 1.0,
        }
    }

    pub fn instrument(self) -> Instrument {
        use Channel::*;
        match self {
            SlewAngleRad => Instrument::Encoder(Axis::Slew),
            LuffAngleRad => Instrument::Encoder(Axis::Luff),
            TelescopeExtensionM => Instrument::Encoder(Axis::Telescope),
            SlewAPressureBar
            | SlewBPressureBar
            | LuffAPressureBar
            | LuffBPressureBar
            | TelescopeAPressureBar
            | TelescopeBPressureBar
            | SupplyPressureBar => Instrument::Pressure,
            BumperForceN => Instrument::Force,
            _ => Instrument::MotionReference,
        }
    }

    /// Its value in the frame, SI.
    pub fn get(self, f: &SensorFrame) -> f64 {
        Channel::values(f)[self as usize]
    }

    /// Every channel's value in the frame, SI, in the order of [`Channel::ALL`] (read
    /// field by field: the supervisor reads them all every cycle).
    pub fn values(f: &SensorFrame) -> [f64; 23] {
        let (e, p, m) = (&f.encoders, &f.pressures_pa, &f.motion_reference);
        let (d, r) = (&m.pose, &m.rates);
        [
            e.slew,
            e.luff,
            e.telescope,
            p.slew[0],
            p.slew[1],
            p.luff[0],
            p.luff[1],
            p.telescope[0],
            p.telescope[1],
            f.supply_pressure_pa,
            f.bumper_force_n,
            d[0],
            d[1],
            d[2],
            d[3],
            d[4],
            d[5],
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
        ]
    }

    /// Its place in the frame, SI.
    pub fn get_mut(self, f: &mut SensorFrame) -> &mut f64 {
        use Channel::*;
        let m = &mut f.motion_reference;
        match self {
            SlewAngleRad => &mut f.encoders.slew,
            LuffAngleRad => &mut f.encoders.luff,
            TelescopeExtensionM => &mut f.encoders.telescope,
            SlewAPressureBar => &mut f.pressures_pa.slew[0],
            SlewBPressureBar => &mut f.pressures_pa.slew[1],
            LuffAPressureBar => &mut f.pressures_pa.luff[0],
            LuffBPressureBar => &mut f.pressures_pa.luff[1],
            TelescopeAPressureBar => &mut f.pressures_pa.telescope[0],
            TelescopeBPressureBar => &mut f.pressures_pa.telescope[1],
            SupplyPressureBar => &mut f.supply_pressure_pa,
            BumperForceN => &mut f.bumper_force_n,
            SurgeM => &mut m.pose[0],
            SwayM => &mut m.pose[1],
            HeaveM => &mut m.pose[2],
            RollRad => &mut m.pose[3],
            PitchRad => &mut m.pose[4],
            YawRad => &mut m.pose[5],
            SurgeRateMS => &mut m.rates[0],
            SwayRateMS => &mut m.rates[1],
            HeaveRateMS => &mut m.rates[2],
            RollRateRadS => &mut m.rates[3],
            PitchRateRadS => &mut m.rates[4],
            YawRateRadS => &mut m.rates[5],
        }
    }
}
