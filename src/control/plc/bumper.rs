//! Bumper mode's force loop (section 3.4.3).

use super::Plc;
use crate::control::SensorFrame;

impl Plc {
    /// The bumper's force loop (section 3.4.3): the radial setpoint rate that holds the
    /// load cell's force at its setpoint.
    pub(super) fn bumper_radial_rate(&self, f: &SensorFrame) -> f64 {
        let b = &self.p.bumper;
        let error = b.force_setpoint_n - f.bumper_force_n;
        (b.gain_m_s_per_n * error).clamp(-b.max_radial_speed_m_s, b.max_radial_speed_m_s)
    }
}
