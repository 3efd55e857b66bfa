//! `[plant_alarms]`: the thresholds and debounce of the twin's own alarms
//! ([`crate::runtime::plant_alarms`]).

use serde::Deserialize;

/// `[plant_alarms]` of `gangway.toml`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantAlarmParams {
    /// A relief valve counts as open above this flow, in l/min.
    pub relief_flow_l_min: f64,
    /// Cavitation threshold, absolute, in bar.
    pub cavitation_bar: f64,
    /// Over-pressure limit, absolute, in bar.
    pub over_pressure_bar: f64,
    /// The bumper force band in bumper mode, in N.
    pub contact_band_n: [f64; 2],
    /// The band applies once bumper mode has held this long, in s.
    pub contact_settle_s: f64,
    /// The bumper force that alarms in any mode, in N.
    pub contact_max_n: f64,
    /// The hover error limit, in m.
    pub hover_error_m: f64,
    /// A condition must hold this long to raise, in s.
    pub on_delay_s: f64,
    /// And be gone this long to clear, in s.
    pub off_delay_s: f64,
}
