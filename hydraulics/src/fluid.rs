//! The oil: bulk modulus, optionally softened by entrained air (the main gap the spec
//! names against its Modelica reference, section 4.2), and the cavitation floor.

use crate::error::ParamError;
use crate::parameters::Unit;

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

crate::parameters! {
    /// `[fluid]`: the oil and the power unit (section 2.2.1, appendix C.4).
    pub struct FluidParams where tank_below_supply {
        /// Bulk modulus of the pure oil β (eq. 2.51), in Pa.
        bulk_modulus_pa = "bulk_modulus_pa" in Si, Within(1e7, 1e10);
        /// Supply (HPU) pressure, absolute, in Pa.
        supply_pressure_pa = "supply_pressure_bar" in Bar, Within(1.0, 1000.0);
        /// Tank pressure, absolute, in Pa.
        tank_pressure_pa = "tank_pressure_bar" in Bar, Within(0.0, 100.0);
        /// Volume fraction of free air at atmospheric pressure; 0 is the spec's constant β.
        entrained_air_fraction = "entrained_air_fraction" in Si, Below(0.5);
        /// The oil's density, for orifices sized by their geometry (a burst hose), in kg/m³.
        density_kg_m3 = "density_kg_m3" in Si, Within(500.0, 1500.0);
    }
}

impl FluidParams {
    fn tank_below_supply(&self, table: &str) -> Result<(), ParamError> {
        if self.tank_pressure_pa < self.supply_pressure_pa {
            Ok(())
        } else {
            Err(ParamError::new(
                table,
                "tank_pressure_bar",
                Unit::Bar.from_si(self.tank_pressure_pa),
                format!(
                    "must be below supply_pressure_bar = {}",
                    Unit::Bar.from_si(self.supply_pressure_pa)
                ),
            ))
        }
    }

    /// The oil.
    pub fn fluid(&self) -> Fluid {
        Fluid::with_air(self.bulk_modulus_pa, self.entrained_air_fraction)
    }
}

impl Fluid {
    /// Oil with a constant bulk modulus (the spec's model).
    pub fn new(bulk_modulus_pa: f64) -> Fluid {
        Self::with_air(bulk_modulus_pa, 0.0)
    }

    /// Oil with entrained air (β > 0, 0 ≤ air < 0.5: see [`FluidParams`]).
    pub fn with_air(bulk_modulus_pa: f64, air_fraction: f64) -> Fluid {
        debug_assert!(bulk_modulus_pa > 0.0 && (0.0..0.5).contains(&air_fraction));
        Fluid {
            bulk_modulus_pa,
            air_fraction_at_atmospheric: air_fraction,
        }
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
