//! Double-acting cylinder (eq. 2.67-2.75): two chambers whose volumes follow the stroke,
//! each with a dead volume, pressure-dependent and static friction, and end stops.
//!
//! - Chambers: V_A = A_A x + V₀, V_B = A_B (L − x) + V₀ (eq. 2.70-2.71 plus the dead
//!   volume, so that neither vanishes at the ends). Flows into them: Q_A − A_A ẋ and
//!   Q_B + A_B ẋ (eq. 2.68-2.69).
//! - Force: F = p_A A_A − p_B A_B (eq. 2.72 before friction).
//! - Friction: (k_pf |F| + k_sf A_A) tanh(ẋ/v₀) (eq. 2.73-2.75).

use crate::end_stop::EndStops;
use crate::error::{Check, ParamError};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Piston-side area A_A, in m².
    pub piston_area_m2: f64,
    /// Rod-side (annulus) area A_B, in m².
    pub annulus_area_m2: f64,
    /// Stroke L, in m.
    pub stroke_m: f64,
    /// Dead volume of each chamber, in m³.
    pub dead_volume_m3: f64,
    /// k_pf (eq. 2.73).
    pub pressure_friction_fraction: f64,
    /// k_sf (eq. 2.74), in Pa.
    pub static_friction_pressure_pa: f64,
    /// v₀ of eq. 2.75, in m/s.
    pub friction_velocity_m_s: f64,
    /// Stops at 0 and L.
    pub end_stops: EndStops,
}

/// Cylinder parameters in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CylinderParams {
    pub bore_diameter_m: f64,
    pub rod_diameter_m: f64,
    pub stroke_m: f64,
    pub dead_volume_m3: f64,
    pub pressure_friction_fraction: f64,
    pub static_friction_pressure_pa: f64,
    pub friction_velocity_m_s: f64,
    pub end_stop_stiffness_n_m: f64,
    pub end_stop_damping_n_s_m: f64,
}

impl Cylinder {
    pub fn new(p: &CylinderParams) -> Result<Cylinder, ParamError> {
        let c = Check {
            component: "cylinder",
        };
        let bore = c.positive("bore_diameter_m", p.bore_diameter_m)?;
        let rod = c.positive("rod_diameter_m", p.rod_diameter_m)?;
        c.less(
            "rod_diameter_m",
            rod,
            bore,
            "must be smaller than bore_diameter_m",
        )?;
        let stroke = c.positive("stroke_m", p.stroke_m)?;
        let area = |d: f64| std::f64::consts::FRAC_PI_4 * d * d;
        Ok(Cylinder {
            piston_area_m2: area(bore),
            annulus_area_m2: area(bore) - area(rod),
            stroke_m: stroke,
            dead_volume_m3: c.positive("dead_volume_m3", p.dead_volume_m3)?,
            pressure_friction_fraction: c
                .non_negative("pressure_friction_fraction", p.pressure_friction_fraction)?,
            static_friction_pressure_pa: c
                .non_negative("static_friction_pressure_pa", p.static_friction_pressure_pa)?,
            friction_velocity_m_s: c.positive("friction_velocity_m_s", p.friction_velocity_m_s)?,
            end_stops: EndStops::new(
                "cylinder",
                0.0,
                stroke,
                p.end_stop_stiffness_n_m,
                p.end_stop_damping_n_s_m,
            )?,
        })
    }

    /// Chamber volumes (A, B) at stroke position x, in m³.
    #[inline]
    pub fn volumes(&self, x_m: f64) -> (f64, f64) {
        let x = x_m.clamp(0.0, self.stroke_m);
        (
            self.piston_area_m2 * x + self.dead_volume_m3,
            self.annulus_area_m2 * (self.stroke_m - x) + self.dead_volume_m3,
        )
    }

    /// p_A A_A − p_B A_B, in N.
    #[inline]
    pub fn pressure_force(&self, p_a: f64, p_b: f64) -> f64 {
        p_a * self.piston_area_m2 - p_b * self.annulus_area_m2
    }

    /// Friction force magnitude scale (k_pf |F| + k_sf A_A), in N.
    #[inline]
    pub fn friction_scale(&self, pressure_force_n: f64) -> f64 {
        self.pressure_friction_fraction * pressure_force_n.abs()
            + self.static_friction_pressure_pa * self.piston_area_m2
    }
}
