//! Check valve (eq. 2.58): a variable orifice opening as α = (Δp − p*)/k_s.

use crate::error::{Check, ParamError};
use crate::flow::{pressure_opened_flow, PortFlow};
use crate::orifice::Orifice;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckValve {
    pub orifice: Orifice,
    /// Opening pressure p*, in Pa.
    pub cracking_pressure_pa: f64,
    /// Spring band k_s (1 bar in the spec), in Pa.
    pub spring_band_pa: f64,
}

impl CheckValve {
    pub fn new(
        component: &str,
        orifice: Orifice,
        cracking_pressure_pa: f64,
        spring_band_pa: f64,
    ) -> Result<CheckValve, ParamError> {
        let c = Check { component };
        c.non_negative("check_cracking_pressure_pa", cracking_pressure_pa)?;
        c.positive("check_spring_band_pa", spring_band_pa)?;
        Ok(CheckValve {
            orifice,
            cracking_pressure_pa,
            spring_band_pa,
        })
    }

    /// Flow from inlet (`p_in`) to outlet; none backwards.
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
