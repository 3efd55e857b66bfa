//! Double-acting cylinder (eq. 2.67-2.75): two chambers whose volumes follow the stroke,
//! each with a dead volume, pressure-dependent and static friction, and end stops.
//!
//! - Chambers: V_A = A_A x + V₀, V_B = A_B (L − x) + V₀ (eq. 2.70-2.71 plus the dead
//!   volume, so that neither vanishes at the ends). Flows into them: Q_A − A_A ẋ and
//!   Q_B + A_B ẋ (eq. 2.68-2.69).
//! - Force: F = p_A A_A − p_B A_B (eq. 2.72 before friction).
//! - Friction: (k_pf |F| + k_sf A_A) tanh(ẋ/v₀) (eq. 2.73-2.75).

use crate::end_stop::EndStops;
use crate::error::ParamError;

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

crate::parameters! {
    /// `[<circuit>.cylinder]`, eq. 2.67-2.75.
    pub struct CylinderParams where rod_thinner_than_bore {
        /// Bore (piston) diameter, in m.
        bore_diameter_m = "bore_diameter_m" in Si, Within(0.001, 10.0);
        /// Smaller than the bore.
        rod_diameter_m = "rod_diameter_m" in Si, Within(0.001, 10.0);
        /// Stroke, from retracted to extended, in m.
        stroke_m = "stroke_m" in Si, Within(0.001, 100.0);
        /// Anchor-to-anchor length at zero stroke (for the mechanism), in m.
        retracted_length_m = "retracted_length_m" in Si, Within(0.001, 100.0);
        /// Dead (line and end) volume of each chamber, in m³.
        dead_volume_m3 = "dead_volume_l" in Litre, Within(0.001, 10000.0);
        /// k_pf of eq. 2.73: friction as a fraction of the pressure force.
        pressure_friction_fraction = "pressure_friction_fraction" in Si, Below(0.5);
        /// k_sf of eq. 2.74, in Pa.
        static_friction_pressure_pa = "static_friction_pressure_bar" in Bar, Within(0.0, 100.0);
        /// Velocity scale of the tanh in eq. 2.75, in m/s.
        friction_velocity_m_s = "friction_velocity_m_s" in Si, Within(1e-6, 10.0);
        /// End-of-stroke stiffness, in N/m.
        end_stop_stiffness_n_per_m = "end_stop_stiffness_n_per_m" in Si, Within(1.0, 1e12);
        /// End-of-stroke damping, in N·s/m.
        end_stop_damping_n_s_per_m = "end_stop_damping_n_s_per_m" in Si, Within(0.0, 1e10);
    }
}

impl CylinderParams {
    fn rod_thinner_than_bore(&self, table: &str) -> Result<(), ParamError> {
        if self.rod_diameter_m >= self.bore_diameter_m {
            return Err(ParamError::new(
                table,
                "rod_diameter_m",
                self.rod_diameter_m,
                format!(
                    "must be smaller than bore_diameter_m = {}",
                    self.bore_diameter_m
                ),
            ));
        }
        Ok(())
    }

    /// Piston-side area A_A, in m².
    pub fn piston_area_m2(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * self.bore_diameter_m * self.bore_diameter_m
    }

    /// Rod-side (annulus) area A_B, in m².
    pub fn annulus_area_m2(&self) -> f64 {
        self.piston_area_m2()
            - std::f64::consts::FRAC_PI_4 * self.rod_diameter_m * self.rod_diameter_m
    }
}

impl Cylinder {
    /// A cylinder; errors name `table`.
    pub fn new(table: &str, p: &CylinderParams) -> Result<Cylinder, ParamError> {
        p.check(table)?;
        Ok(Cylinder {
            piston_area_m2: p.piston_area_m2(),
            annulus_area_m2: p.annulus_area_m2(),
            stroke_m: p.stroke_m,
            dead_volume_m3: p.dead_volume_m3,
            pressure_friction_fraction: p.pressure_friction_fraction,
            static_friction_pressure_pa: p.static_friction_pressure_pa,
            friction_velocity_m_s: p.friction_velocity_m_s,
            end_stops: EndStops::new(
                0.0,
                p.stroke_m,
                p.end_stop_stiffness_n_per_m,
                p.end_stop_damping_n_s_per_m,
            ),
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
