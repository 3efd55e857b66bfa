//! Pressure compensator (eq. 2.60): keeps the directional valve's Δp (outlet p₂ minus the
//! load-sense pressure) at its setting, so that flow depends on the spool opening only.
//!
//! α = (p_LS − p₂ + p* + k_s)/k_s: fully open while p₂ ≤ p_LS + p*, closed at
//! p₂ ≥ p_LS + p* + k_s.

use crate::error::ParamError;
use crate::flow::{spring_opening, PortFlow};
use crate::orifice::Orifice;

crate::parameters! {
    /// `[<circuit>.pressure_compensator]`.
    pub struct CompensatorParams {
        /// Flow at the nominal pressure drop, fully open, in m³/s (eq. 2.50).
        nominal_flow_m3_s = "nominal_flow_l_min" in LitrePerMinute, Within(0.001, 100000.0);
        /// Pressure drop at the nominal flow, in Pa.
        nominal_pressure_drop_pa = "nominal_pressure_drop_bar" in Bar, Within(0.001, 1000.0);
        /// The directional valve Δp it holds, p*, in Pa.
        setting_pa = "setting_bar" in Bar, Within(0.0, 1000.0);
        /// Spring band k_s: from open to closed, in Pa.
        spring_band_pa = "spring_band_bar" in Bar, Within(0.001, 1000.0);
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureCompensator {
    pub orifice: Orifice,
    /// The Δp it holds over the directional valve, p*, in Pa.
    pub setting_pa: f64,
    /// Spring band k_s (1 bar in the spec), in Pa.
    pub spring_band_pa: f64,
}

impl PressureCompensator {
    pub fn new(table: &str, p: &CompensatorParams) -> Result<PressureCompensator, ParamError> {
        p.check(table)?;
        Ok(PressureCompensator {
            orifice: Orifice::sized(p.nominal_flow_m3_s, p.nominal_pressure_drop_pa),
            setting_pa: p.setting_pa,
            spring_band_pa: p.spring_band_pa,
        })
    }

    /// Flow from the supply (`p_in`) to the outlet `p_out`, with load sense `p_ls`.
    #[inline]
    pub fn flow(&self, p_in: f64, p_out: f64, p_ls: f64) -> PortFlow {
        // α = (p_LS + p* + k_s − p₂)/k_s = spring_opening(p_LS − p₂, −(p* + k_s), k_s)
        let (alpha, d_alpha) = spring_opening(
            p_ls - p_out,
            -(self.setting_pa + self.spring_band_pa),
            self.spring_band_pa,
        );
        if alpha == 0.0 {
            return PortFlow::default();
        }
        let f = self.orifice.flow(alpha, p_in - p_out);
        let per = f.per_opening * d_alpha;
        PortFlow {
            flow_m3_s: f.flow_m3_s,
            d_from: f.conductance,
            d_to: -f.conductance - per,
            d_pilot: per,
            opening: alpha,
        }
    }
}
