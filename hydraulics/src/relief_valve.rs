//! Pressure relief valve (eq. 2.61): opens as α = (p₁ − p*)/k_s.

use crate::error::{Check, ParamError};
use crate::flow::{spring_opening, PortFlow};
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
        let dp = p_in - p_out;
        let (alpha, d_alpha) = spring_opening(dp, self.cracking_pressure_pa, self.spring_band_pa);
        if alpha == 0.0 {
            return PortFlow::default();
        }
        let f = self.orifice.flow(alpha, dp);
        let d = f.conductance + f.per_opening * d_alpha;
        PortFlow {
            flow_m3_s: f.flow_m3_s,
            d_from: d,
            d_to: -d,
            d_pilot: 0.0,
            opening: alpha,
        }
    }
}
