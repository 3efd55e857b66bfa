//! Turbulent orifice with a laminar transition (eq. 2.48-2.50).
//!
//! The spec's `Q = α K_v √Δp` has an infinite slope at Δp = 0, which makes small volumes
//! stiff without bound. We use the smooth form of Simscape's orifice,
//!
//! ```text
//! Q = α K_v Δp / (Δp² + p_cr²)^¼
//! ```
//!
//! which is turbulent (`α K_v sign(Δp) √|Δp|`) for |Δp| ≫ p_cr, laminar
//! (`α K_v Δp / √p_cr`) for |Δp| ≪ p_cr, and has the finite slope α K_v/√p_cr at zero.
//! At the nominal point its error is (1 + p_cr²/Δp²)^(−¼) − 1 ≈ −p_cr²/(4 Δp²).

use crate::error::ParamError;

/// Fraction of the nominal pressure drop below which the orifice turns laminar.
pub const DEFAULT_LAMINAR_FRACTION: f64 = 0.01;

crate::parameters! {
    /// A flow path's nominal point (eq. 2.50): `[<circuit>.directional_valve]`.
    pub struct NominalFlow {
        /// Flow at the nominal pressure drop, fully open, in m³/s.
        nominal_flow_m3_s = "nominal_flow_l_min" in LitrePerMinute, Within(0.001, 100000.0);
        /// Pressure drop at the nominal flow, in Pa.
        nominal_pressure_drop_pa = "nominal_pressure_drop_bar" in Bar, Within(0.001, 1000.0);
    }
}

/// A hole's laminar transition pressure (0.1 bar), in Pa: far below the pressures that
/// drive a burst hose, so the flow is turbulent where it matters.
pub const HOLE_LAMINAR_PRESSURE_PA: f64 = 1.0e4;

/// A flow path sized by its nominal flow at its nominal pressure drop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orifice {
    /// Flow constant K_v (eq. 2.50), in m³/s/√Pa.
    pub flow_constant: f64,
    /// Laminar transition pressure p_cr, in Pa.
    pub laminar_pressure_pa: f64,
}

/// A flow and its slope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrificeFlow {
    /// Flow from the high to the low side, in m³/s (sign of Δp).
    pub flow_m3_s: f64,
    /// ∂Q/∂Δp at constant opening, in m³/s/Pa.
    pub conductance: f64,
    /// ∂Q/∂α at constant Δp, in m³/s.
    pub per_opening: f64,
}

impl Orifice {
    /// K_v = Q_nom / √Δp_nom (eq. 2.50), laminar below 1 % of Δp_nom; `table` names the
    /// parameters in errors.
    pub fn from_nominal(table: &str, nominal: &NominalFlow) -> Result<Orifice, ParamError> {
        nominal.check(table)?;
        Ok(Self::sized(
            nominal.nominal_flow_m3_s,
            nominal.nominal_pressure_drop_pa,
        ))
    }

    /// The same from a nominal point its owner has checked.
    pub(crate) fn sized(nominal_flow_m3_s: f64, nominal_pressure_drop_pa: f64) -> Orifice {
        Orifice {
            flow_constant: nominal_flow_m3_s / nominal_pressure_drop_pa.sqrt(),
            laminar_pressure_pa: DEFAULT_LAMINAR_FRACTION * nominal_pressure_drop_pa,
        }
    }

    /// A sharp-edged hole of diameter `diameter_m` and discharge coefficient `cd` in oil of
    /// density `density_kg_m3`: Q = C_d (π d²/4) √(2 Δp/ρ), so K_v = C_d A √(2/ρ); laminar
    /// below [`HOLE_LAMINAR_PRESSURE_PA`].
    pub fn hole(diameter_m: f64, cd: f64, density_kg_m3: f64) -> Orifice {
        let area = std::f64::consts::PI * diameter_m * diameter_m / 4.0;
        Orifice {
            flow_constant: cd * area * (2.0 / density_kg_m3).sqrt(),
            laminar_pressure_pa: HOLE_LAMINAR_PRESSURE_PA,
        }
    }

    /// Flow at opening `opening` (clamped to [0, 1]) and pressure drop `dp_pa`.
    #[inline]
    pub fn flow(&self, opening: f64, dp_pa: f64) -> OrificeFlow {
        let alpha = opening.clamp(0.0, 1.0);
        let pcr2 = self.laminar_pressure_pa * self.laminar_pressure_pa;
        let s = dp_pa * dp_pa + pcr2;
        let root4 = s.sqrt().sqrt(); // (Δp² + p_cr²)^¼
        let inv = self.flow_constant / (s * root4); // K_v s^-5/4: one division
        let full = dp_pa * s * inv;
        // d/dΔp [Δp s^-¼] = s^-¼ − ½ Δp² s^-5/4 = (½Δp² + p_cr²) / s^5/4
        let slope = (0.5 * dp_pa * dp_pa + pcr2) * inv;
        OrificeFlow {
            flow_m3_s: alpha * full,
            conductance: alpha * slope,
            per_opening: if opening > 0.0 && opening < 1.0 {
                full
            } else {
                0.0
            },
        }
    }
}
