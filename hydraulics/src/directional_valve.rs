//! 4/3 directional valve (eq. 2.52-2.57): four orifices P→A, P→B, A→T, B→T opened by
//! the spool, with overlap on P-A and P-B and underlap on A-T and B-T.
//!
//! Openings for spool position s and lap λ (1 % in the spec):
//!
//! ```text
//! α_PA = s − λ,   α_PB = −s − λ,   α_AT = −s + λ,   α_BT = s + λ
//! ```
//!
//! Eq. 2.55-2.56 print −0.01 on A-T and B-T, which would be a second overlap; the text says
//! underlap, and it is the underlap that vents both lines (and the counterbalance pilots)
//! to tank when the spool is centred, so we follow the text. Load sense (eq. 2.57): p_A
//! while P-A is open, p_B while P-B is open, else tank.

use crate::error::ParamError;
use crate::orifice::{NominalFlow, Orifice, OrificeFlow};
use crate::spool::{Spool, ValveDynamics};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionalValve {
    /// Each of the four paths, sized by the valve's nominal flow.
    pub orifice: Orifice,
    /// Overlap/underlap λ, as a fraction of the stroke.
    pub lap: f64,
    pub spool: Spool,
}

/// The four path flows, each in its own direction (P→A, P→B, A→T, B→T).
#[derive(Debug, Clone, Copy)]
pub struct ValveFlows {
    pub pa: OrificeFlow,
    pub pb: OrificeFlow,
    pub at: OrificeFlow,
    pub bt: OrificeFlow,
}

/// Which port the load sense reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadSense {
    A,
    B,
    Tank,
}

impl DirectionalValve {
    /// A valve of nominal point `nominal` (errors name `table`) and `dynamics` (errors name
    /// `[directional_valve]`, where every valve's dynamics live).
    pub fn new(
        table: &str,
        nominal: &NominalFlow,
        dynamics: &ValveDynamics,
    ) -> Result<DirectionalValve, ParamError> {
        dynamics.check("directional_valve")?;
        Ok(DirectionalValve {
            orifice: Orifice::from_nominal(table, nominal)?,
            lap: dynamics.lap,
            spool: Spool::new(dynamics.bandwidth_hz, dynamics.damping_ratio),
        })
    }

    /// Path openings (α_PA, α_PB, α_AT, α_BT) at the current spool position.
    #[inline]
    pub fn openings(&self) -> [f64; 4] {
        let (s, l) = (self.spool.position, self.lap);
        [s - l, -s - l, -s + l, s + l].map(|a| a.clamp(0.0, 1.0))
    }

    /// The load-sense port (eq. 2.57).
    #[inline]
    pub fn load_sense(&self) -> LoadSense {
        let [pa, pb, _, _] = self.openings();
        if pa > 0.0 {
            LoadSense::A
        } else if pb > 0.0 {
            LoadSense::B
        } else {
            LoadSense::Tank
        }
    }

    /// Flows for port pressures P, T, A, B.
    #[inline]
    pub fn flows(&self, p: f64, t: f64, a: f64, b: f64) -> ValveFlows {
        let [o_pa, o_pb, o_at, o_bt] = self.openings();
        let f = |o: f64, dp: f64| {
            if o > 0.0 {
                self.orifice.flow(o, dp)
            } else {
                OrificeFlow {
                    flow_m3_s: 0.0,
                    conductance: 0.0,
                    per_opening: 0.0,
                }
            }
        };
        ValveFlows {
            pa: f(o_pa, p - a),
            pb: f(o_pb, p - b),
            at: f(o_at, a - t),
            bt: f(o_bt, b - t),
        }
    }
}
