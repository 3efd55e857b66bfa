//! Check valve (eq. 2.58): a variable orifice opening as α = (Δp − p*)/k_s.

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
    /// A check valve (p* ≥ 0, k_s > 0: checked by its owner's parameters, as the
    /// counterbalance's).
    pub fn new(orifice: Orifice, cracking_pressure_pa: f64, spring_band_pa: f64) -> CheckValve {
        debug_assert!(cracking_pressure_pa >= 0.0 && spring_band_pa > 0.0);
        CheckValve {
            orifice,
            cracking_pressure_pa,
            spring_band_pa,
        }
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
