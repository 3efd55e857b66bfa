//! `[plant_alarms]`: the thresholds and debounce of the twin's own alarms
//! ([`crate::runtime::plant_alarms`]).

use hydraulics::ParamError;

hydraulics::parameters! {
    /// `[plant_alarms]` of `gangway.toml`.
    pub struct PlantAlarmParams where band_ordered {
        /// A relief valve counts as open above this flow, in m³/s.
        relief_flow_m3_s = "relief_flow_l_min" in LitrePerMinute, NonNegative;
        /// Cavitation threshold, absolute, in Pa.
        cavitation_pa = "cavitation_bar" in Bar, NonNegative;
        /// Over-pressure limit, absolute, in Pa.
        over_pressure_pa = "over_pressure_bar" in Bar, Positive;
        /// The bumper force band in bumper mode, in N.
        contact_band_n[2] = "contact_band_n" in Si, NonNegative;
        /// The band applies once bumper mode has held this long, in s.
        contact_settle_s = "contact_settle_s" in Si, Within(0.0, 60.0);
        /// The bumper force that alarms in any mode, in N.
        contact_max_n = "contact_max_n" in Si, Positive;
        /// The hover error limit, in m.
        hover_error_m = "hover_error_m" in Si, Positive;
        /// A condition must hold this long to raise, in s.
        on_delay_s = "on_delay_s" in Si, Within(0.0, 10.0);
        /// And be gone this long to clear, in s.
        off_delay_s = "off_delay_s" in Si, Within(0.0, 60.0);
    }
}

impl PlantAlarmParams {
    fn band_ordered(&self, table: &str) -> Result<(), ParamError> {
        let [lo, hi] = self.contact_band_n;
        crate::params::smaller(table, ("contact_band_n[0]", lo), ("contact_band_n[1]", hi))
    }
}
