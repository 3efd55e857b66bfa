//! Counterbalance valve with its free-flow check (eq. 2.58-2.59, after Bak [4]).
//!
//! The main stage restricts flow out of the actuator (load port) toward the directional
//! valve. It opens with the load pressure and, through the pilot area ratio ψ, the
//! opposite line's pressure, limited to p_LS,max so that an overrunning load always keeps
//! a holdback force:
//!
//! ```text
//! α = (p_load + ψ · min(p_pilot, p_pilot,max) − p_cr) / k_s
//! ```
//!
//! Eq. 2.59 as printed puts ψ on p₂ and the limit on p_LS; in a counterbalance valve the
//! area ratio multiplies the pilot, and it is the pilot the spec limits, so we read it so.
//! Flow into the actuator passes the check valve in parallel (eq. 2.58). A leakage
//! conductance across the seat (default none) bounds how fast a held load drifts.

use crate::check_valve::CheckValve;
use crate::error::ParamError;
use crate::flow::{spring_opening, PortFlow};
use crate::orifice::Orifice;

crate::parameters! {
    /// `[<circuit>.counterbalance]`: the valve and its free-flow check.
    pub struct CounterbalanceParams {
        /// Flow at the nominal pressure drop, fully open, in m³/s (eq. 2.50).
        nominal_flow_m3_s = "nominal_flow_l_min" in LitrePerMinute, Within(0.001, 100000.0);
        /// Pressure drop at the nominal flow, in Pa.
        nominal_pressure_drop_pa = "nominal_pressure_drop_bar" in Bar, Within(0.001, 1000.0);
        /// Opening pressure p_cr, in Pa.
        cracking_pressure_pa = "cracking_pressure_bar" in Bar, Within(0.001, 1000.0);
        /// Pilot area ratio ψ.
        pilot_area_ratio = "pilot_area_ratio" in Si, Within(0.01, 100.0);
        /// Limit on the pilot pressure, p_LS,max, in Pa.
        pilot_limit_pa = "pilot_pressure_limit_bar" in Bar, Within(0.0, 1000.0);
        /// Spring band k_s, in Pa.
        spring_band_pa = "spring_band_bar" in Bar, Within(0.001, 1000.0);
        /// Opening pressure of the free-flow check, p* (eq. 2.58), in Pa.
        check_cracking_pressure_pa = "check_cracking_pressure_bar" in Bar, Within(0.0, 1000.0);
        /// Spring band of the check, in Pa.
        check_spring_band_pa = "check_spring_band_bar" in Bar, Within(0.001, 1000.0);
        /// Laminar seat leakage, in m³/s per Pa (0: none, as the spec).
        leakage_m3_s_pa = "leakage_l_min_per_bar" in LitrePerMinutePerBar, Within(0.0, 100.0);
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CounterbalanceValve {
    pub orifice: Orifice,
    /// Opening pressure p_cr, in Pa.
    pub cracking_pressure_pa: f64,
    /// Pilot area ratio ψ.
    pub pilot_area_ratio: f64,
    /// Pilot pressure limit p_LS,max, in Pa.
    pub pilot_limit_pa: f64,
    /// Spring band k_s (295 bar in the spec), in Pa.
    pub spring_band_pa: f64,
    /// The free-flow check toward the actuator.
    pub check: CheckValve,
    /// Laminar seat leakage, in m³/s/Pa.
    pub leakage_m3_s_pa: f64,
}

/// Flows of the two paths, both from the load port toward the valve port.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CounterbalanceFlow {
    /// Main stage and leakage, load → valve.
    pub main: PortFlow,
    /// Check valve, valve → load (positive into the actuator).
    pub check: PortFlow,
}

impl CounterbalanceValve {
    /// The valve and its check, both sized by the nominal point.
    pub fn new(table: &str, p: &CounterbalanceParams) -> Result<CounterbalanceValve, ParamError> {
        p.check(table)?;
        let orifice = Orifice::sized(p.nominal_flow_m3_s, p.nominal_pressure_drop_pa);
        Ok(CounterbalanceValve {
            orifice,
            cracking_pressure_pa: p.cracking_pressure_pa,
            pilot_area_ratio: p.pilot_area_ratio,
            pilot_limit_pa: p.pilot_limit_pa,
            spring_band_pa: p.spring_band_pa,
            check: CheckValve::new(
                orifice,
                p.check_cracking_pressure_pa,
                p.check_spring_band_pa,
            ),
            leakage_m3_s_pa: p.leakage_m3_s_pa,
        })
    }

    /// Flows for load-port, valve-port and pilot pressures.
    #[inline]
    pub fn flow(&self, p_load: f64, p_valve: f64, p_pilot: f64) -> CounterbalanceFlow {
        let limited = p_pilot < self.pilot_limit_pa;
        let pilot = if limited {
            p_pilot
        } else {
            self.pilot_limit_pa
        };
        let x = p_load + self.pilot_area_ratio * pilot;
        let (alpha, d_alpha) = spring_opening(x, self.cracking_pressure_pa, self.spring_band_pa);
        let dp = p_load - p_valve;
        let mut main = PortFlow {
            flow_m3_s: self.leakage_m3_s_pa * dp,
            d_from: self.leakage_m3_s_pa,
            d_to: -self.leakage_m3_s_pa,
            d_pilot: 0.0,
            opening: alpha,
        };
        if alpha > 0.0 {
            let f = self.orifice.flow(alpha, dp);
            let per = f.per_opening * d_alpha;
            main.flow_m3_s += f.flow_m3_s;
            main.d_from += f.conductance + per;
            main.d_to -= f.conductance;
            main.d_pilot = if limited {
                per * self.pilot_area_ratio
            } else {
                0.0
            };
        }
        CounterbalanceFlow {
            main,
            check: self.check.flow(p_valve, p_load),
        }
    }
}
