//! Pressure relief valve (eq. 2.61): opens as α = (p₁ − p*)/k_s.

use crate::error::{Check, ParamError};
use crate::flow::{pressure_opened_flow, PortFlow};
use crate::orifice::Orifice;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReliefValve {
    pub orifice: Orifice,
    /// Opening pressure p*, in Pa (measured against the outlet: Δp = p₁ − p₂).
    pub cracking_pressure_pa: f64,
    /// Spring band k_s (5 bar in the spec), in Pa.
    pub spring_band_pa: f64,
}

impl ReliefValve {
    pub fn new(
        component: &str,
        orifice: Orifice,
        cracking_pressure_pa: f64,
        spring_band_pa: f64,
    ) -> Result<ReliefValve, ParamError> {
        let c = Check { component };
        c.positive("cracking_pressure_pa", cracking_pressure_pa)?;
        c.positive("spring_band_pa", spring_band_pa)?;
        Ok(ReliefValve {
            orifice,
            cracking_pressure_pa,
            spring_band_pa,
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
