//! Pressure relief valve (eq. 2.61): opens as α = (p₁ − p*)/k_s.

use crate::error::ParamError;
use crate::flow::{pressure_opened_flow, PortFlow};
use crate::orifice::Orifice;

crate::parameters! {
    /// `[<circuit>.relief]`.
    pub struct ReliefParams {
        /// Flow at the nominal pressure drop, fully open, in m³/s (eq. 2.50).
        nominal_flow_m3_s = "nominal_flow_l_min" in LitrePerMinute, Within(0.001, 100000.0);
        /// Pressure drop at the nominal flow, in Pa.
        nominal_pressure_drop_pa = "nominal_pressure_drop_bar" in Bar, Within(0.001, 1000.0);
        /// Opening pressure p*, in Pa.
        cracking_pressure_pa = "cracking_pressure_bar" in Bar, Within(0.001, 1000.0);
        /// Spring band k_s, in Pa.
        spring_band_pa = "spring_band_bar" in Bar, Within(0.001, 1000.0);
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReliefValve {
    pub orifice: Orifice,
    /// Opening pressure p*, in Pa (measured against the outlet: Δp = p₁ − p₂).
    pub cracking_pressure_pa: f64,
    /// Spring band k_s (5 bar in the spec), in Pa.
    pub spring_band_pa: f64,
}

impl ReliefValve {
    pub fn new(table: &str, p: &ReliefParams) -> Result<ReliefValve, ParamError> {
        p.check(table)?;
        Ok(ReliefValve {
            orifice: Orifice::sized(p.nominal_flow_m3_s, p.nominal_pressure_drop_pa),
            cracking_pressure_pa: p.cracking_pressure_pa,
            spring_band_pa: p.spring_band_pa,
        })
    }

    /// Flow from the protected port (`p_in`) to the outlet. Eq. 2.61 reads p₁ alone; the
    /// cross-port reliefs of the motor circuits open on the difference p₁ − p₂, as a relief
    /// between two lines does.
    #[inline]
    pub fn flow(&self, p_in: f64, p_out: f64) -> PortFlow {
        pressure_opened_flow(
            &self.orifice,
            p_in - p_out,
            self.cracking_pressure_pa,
            self.spring_band_pa,
        )
    }
}
