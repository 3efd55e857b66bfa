//! The oil: bulk modulus, optionally softened by entrained air (the main gap the spec
//! names against its Modelica reference, section 4.2), and the cavitation floor.

use crate::error::{Check, ParamError};

/// Absolute pressure below which a node is held (vapour/air release), in Pa.
pub const CAVITATION_FLOOR_PA: f64 = 0.05e5;

/// Atmospheric pressure at which the entrained air fraction is given, in Pa.
pub const ATMOSPHERIC_PA: f64 = 1.0e5;

/// Oil with an optional fraction of entrained air.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fluid {
    /// Bulk modulus of the pure oil β (eq. 2.51), in Pa.
    pub bulk_modulus_pa: f64,
    /// Volume fraction of free air at atmospheric pressure; 0 gives the spec's constant β.
    pub air_fraction_at_atmospheric: f64,
}

impl Fluid {
    /// Oil with a constant bulk modulus (the spec's model).
    pub fn new(bulk_modulus_pa: f64) -> Result<Fluid, ParamError> {
        Self::with_air(bulk_modulus_pa, 0.0)
    }

    pub fn with_air(bulk_modulus_pa: f64, air_fraction: f64) -> Result<Fluid, ParamError> {
        let c = Check { component: "fluid" };
        c.positive("bulk_modulus_pa", bulk_modulus_pa)?;
        c.non_negative("air_fraction_at_atmospheric", air_fraction)?;
        c.less(
            "air_fraction_at_atmospheric",
            air_fraction,
            0.5,
            "must be below 0.5",
        )?;
        Ok(Fluid {
            bulk_modulus_pa,
            air_fraction_at_atmospheric: air_fraction,
        })
    }

    /// Effective bulk modulus at absolute pressure `p_pa`, in Pa. With isothermal air of
    /// volume fraction ε(p): 1/β_e = (1 − ε)/β + ε/p, ε(p) from p·V_air = const.
    #[inline]
    pub fn effective_bulk_modulus(&self, p_pa: f64) -> f64 {
        let e0 = self.air_fraction_at_atmospheric;
        if e0 == 0.0 {
            return self.bulk_modulus_pa;
        }
        let p = p_pa.max(CAVITATION_FLOOR_PA);
        let air = e0 * ATMOSPHERIC_PA / p;
        let eps = air / (1.0 - e0 + air);
        1.0 / ((1.0 - eps) / self.bulk_modulus_pa + eps / p)
    }
}
