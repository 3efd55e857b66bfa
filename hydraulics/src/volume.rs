//! Hydraulic capacitance: the pressure of a node from its flow balance (eq. 2.51),
//! `ṗ = β/V (Q_in − Q_out − V̇)`.

use crate::fluid::Fluid;

/// A fixed volume (a line or a valve block).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Volume {
    /// Volume, in m³.
    pub volume_m3: f64,
}

impl Volume {
    /// A volume of `volume_m3` (> 0: its owner's parameters check it).
    pub fn new(volume_m3: f64) -> Volume {
        debug_assert!(volume_m3 > 0.0);
        Volume { volume_m3 }
    }

    /// Capacitance V/β at pressure `p_pa`, in m³/Pa.
    #[inline]
    pub fn capacitance(&self, fluid: &Fluid, p_pa: f64) -> f64 {
        self.volume_m3 / fluid.effective_bulk_modulus(p_pa)
    }
}
