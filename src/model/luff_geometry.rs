//! The luffing cylinder's kinematics: boom angle ↔ cylinder length, speed and force
//! (eq. 2.29-2.32), and its equivalent mass (eq. 2.44).
//!
//! Reading of fig. 2.7 and Table 2.3 (consistent with the angle of eq. 2.29): from the
//! luff pivot, the king anchor lies l1 outboard and l2 below; the boom anchor lies l4
//! along the boom and l3 below its axis. The angle at the pivot between the two arms is
//! then α = θ_boom + π/2 − atan(l1/l2) − atan(l3/l4).

use std::f64::consts::FRAC_PI_2;

use crate::base::error::{Error, Result};
use crate::params::LuffCylinderAnchors;

/// Arms a (pivot to king anchor) and b (pivot to boom anchor) and the angle offset.
#[derive(Debug, Clone, Copy)]
pub struct LuffGeometry {
    /// Pivot to king anchor, in m.
    pub a_m: f64,
    /// Pivot to boom anchor, in m.
    pub b_m: f64,
    /// α − θ_boom = π/2 − atan(l1/l2) − atan(l3/l4), in rad.
    pub alpha_offset_rad: f64,
}

impl From<LuffCylinderAnchors> for LuffGeometry {
    fn from(g: LuffCylinderAnchors) -> Self {
        LuffGeometry {
            a_m: g.l1_m.hypot(g.l2_m),
            b_m: g.l3_m.hypot(g.l4_m),
            alpha_offset_rad: FRAC_PI_2 - (g.l1_m / g.l2_m).atan() - (g.l3_m / g.l4_m).atan(),
        }
    }
}

impl LuffGeometry {
    /// α of eq. 2.29.
    pub fn alpha(&self, luff_angle_rad: f64) -> f64 {
        luff_angle_rad + self.alpha_offset_rad
    }

    /// Anchor-to-anchor length, eq. 2.29, in m.
    pub fn length(&self, luff_angle_rad: f64) -> f64 {
        let (a, b) = (self.a_m, self.b_m);
        (a * a + b * b - 2.0 * a * b * self.alpha(luff_angle_rad).cos()).sqrt()
    }

    /// dl/dθ = ab sin α / l (eq. 2.30 without θ̇), in m/rad. By the law of sines it is also
    /// b sin β, the lever arm of eq. 2.32.
    pub fn length_rate_per_angle(&self, luff_angle_rad: f64) -> f64 {
        self.a_m * self.b_m * self.alpha(luff_angle_rad).sin() / self.length(luff_angle_rad)
    }

    /// Cylinder speed for a boom angular speed, eq. 2.30, in m/s.
    pub fn speed(&self, luff_angle_rad: f64, luff_rate_rad_s: f64) -> f64 {
        self.length_rate_per_angle(luff_angle_rad) * luff_rate_rad_s
    }

    /// β, the angle at the boom anchor between the cylinder and the boom arm, eq. 2.31.
    pub fn beta(&self, luff_angle_rad: f64) -> f64 {
        let (a, b, l) = (self.a_m, self.b_m, self.length(luff_angle_rad));
        ((b * b + l * l - a * a) / (2.0 * b * l))
            .clamp(-1.0, 1.0)
            .acos()
    }

    /// Cylinder force that balances a boom torque, eq. 2.32: F = T / (b sin β), in N.
    pub fn force_from_torque(&self, torque_nm: f64, luff_angle_rad: f64) -> f64 {
        torque_nm / (self.b_m * self.beta(luff_angle_rad).sin())
    }

    /// Boom torque produced by a cylinder force (the inverse of eq. 2.32), in N·m.
    pub fn torque_from_force(&self, force_n: f64, luff_angle_rad: f64) -> f64 {
        force_n * self.b_m * self.beta(luff_angle_rad).sin()
    }

    /// Boom angle for a cylinder length (eq. 2.29 inverted), in rad.
    pub fn angle_from_length(&self, length_m: f64) -> Result<f64> {
        let (a, b) = (self.a_m, self.b_m);
        let cos_alpha = (a * a + b * b - length_m * length_m) / (2.0 * a * b);
        if !(-1.0..=1.0).contains(&cos_alpha) {
            return Err(Error::Domain(format!(
                "luff cylinder length {length_m} m is outside the reach of the anchors [{}, {}] m",
                (a - b).abs(),
                a + b
            )));
        }
        Ok(cos_alpha.acos() - self.alpha_offset_rad)
    }

    /// Equivalent mass on the cylinder of an inertia J about the pivot, eq. 2.44, in kg.
    pub fn equivalent_mass(&self, inertia_kgm2: f64, luff_angle_rad: f64) -> f64 {
        inertia_kgm2 / self.length_rate_per_angle(luff_angle_rad).powi(2)
    }
}
