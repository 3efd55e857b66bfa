//! Kinematics of the chain slew → luff → telescope, from the DH table (Table 2.2).
//!
//! Frame 0 is the gangway frame: origin at the slew bearing centre, z up, x along the
//! parked boom. The transforms are eq. 2.14-2.16:
//!
//! ```text
//! T¹₀ = Rz(θ_slew) Tz(L1) Tx(L2) Rx(π/2)
//! T²₁ = Rz(θ_boom) Rx(-π/2)
//! T³₂ = Tz(L4) Tx(L3 + d_boom)
//! ```
//!
//! Eq. 2.18 as printed has `L2 cos(θ_boom)` in its first row. Multiplying out eq. 2.17
//! gives `L2 cos(θ_slew)`, which is also what the Jacobian of eq. 2.27 integrates to;
//! [`DhChain::tip_position`] uses the derived form:
//!
//! ```text
//! r = L2 − L4 sin θ_boom + (L3 + d) cos θ_boom
//! x = r cos θ_slew,  y = r sin θ_slew,  z = L1 + L4 cos θ_boom + (L3 + d) sin θ_boom
//! ```

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::base::error::{Error, Result};
use crate::model::joints::JointPositions;
use crate::params::DhLengths;

/// The DH lengths of Table 2.1, in m.
#[derive(Debug, Clone, Copy)]
pub struct DhChain {
    pub l1_m: f64,
    pub l2_m: f64,
    pub l3_m: f64,
    pub l4_m: f64,
}

/// Rotation about x as a homogeneous matrix (eq. 2.10).
pub fn rot_x(t: f64) -> Matrix4<f64> {
    let (s, c) = t.sin_cos();
    Matrix4::new(
        1.0, 0.0, 0.0, 0.0, 0.0, c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0,
    )
}

/// Rotation about z as a homogeneous matrix. Eq. 2.12 as printed has a 1 in row 3,
/// column 1; the rotation has 0 there and 1 on the diagonal.
pub fn rot_z(t: f64) -> Matrix4<f64> {
    let (s, c) = t.sin_cos();
    Matrix4::new(
        c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    )
}

/// Rotation about y (eq. 2.11 corrected: its row 2 is `0 1 0`, not `0 0 1`).
pub fn rot_y(t: f64) -> Matrix4<f64> {
    let (s, c) = t.sin_cos();
    Matrix4::new(
        c, 0.0, s, 0.0, 0.0, 1.0, 0.0, 0.0, -s, 0.0, c, 0.0, 0.0, 0.0, 0.0, 1.0,
    )
}

/// Translation (eq. 2.9).
pub fn translate(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m[(0, 3)] = x;
    m[(1, 3)] = y;
    m[(2, 3)] = z;
    m
}

impl From<DhLengths> for DhChain {
    fn from(d: DhLengths) -> Self {
        DhChain {
            l1_m: d.l1_m,
            l2_m: d.l2_m,
            l3_m: d.l3_m,
            l4_m: d.l4_m,
        }
    }
}

/// The sines and cosines of the slew (1) and luff (2) angles.
#[derive(Clone, Copy)]
struct Trig {
    s1: f64,
    c1: f64,
    s2: f64,
    c2: f64,
}

impl Trig {
    fn of(q: &JointPositions) -> Trig {
        let (s1, c1) = q.slew_angle_rad.sin_cos();
        let (s2, c2) = q.luff_angle_rad.sin_cos();
        Trig { s1, c1, s2, c2 }
    }
}

impl DhChain {
    /// T³₀ by multiplying the DH transforms of eq. 2.14-2.17.
    pub fn tip_transform(&self, q: &JointPositions) -> Matrix4<f64> {
        let t10 = rot_z(q.slew_angle_rad)
            * translate(0.0, 0.0, self.l1_m)
            * translate(self.l2_m, 0.0, 0.0)
            * rot_x(std::f64::consts::FRAC_PI_2);
        let t21 = rot_z(q.luff_angle_rad) * rot_x(-std::f64::consts::FRAC_PI_2);
        let t32 = translate(0.0, 0.0, self.l4_m)
            * translate(self.l3_m + q.telescope_extension_m, 0.0, 0.0);
        t10 * t21 * t32
    }

    /// Radial distance of the tip from the slew axis.
    fn radius(&self, q: &JointPositions, t: &Trig) -> f64 {
        self.l2_m - self.l4_m * t.s2 + (self.l3_m + q.telescope_extension_m) * t.c2
    }

    /// Tip position in the gangway frame: eq. 2.18 with its typo corrected (module docs).
    pub fn tip_position(&self, q: &JointPositions) -> Vector3<f64> {
        self.tip_at(q, &Trig::of(q))
    }

    fn tip_at(&self, q: &JointPositions, t: &Trig) -> Vector3<f64> {
        let r = self.radius(q, t);
        Vector3::new(
            r * t.c1,
            r * t.s1,
            self.l1_m + self.l4_m * t.c2 + (self.l3_m + q.telescope_extension_m) * t.s2,
        )
    }

    /// The tip's position and the Jacobian at one pose, its sines and cosines taken once:
    /// the same values as [`DhChain::tip_position`] and [`DhChain::jacobian`].
    pub fn tip_and_jacobian(&self, q: &JointPositions) -> (Vector3<f64>, Matrix3<f64>) {
        let t = Trig::of(q);
        (self.tip_at(q, &t), self.jacobian_at(q, &t))
    }

    /// Analytic inverse kinematics, eq. 2.19-2.24. Fails where no pose reaches `p`
    /// (closer to the luff pivot than L4, or on the slew axis).
    pub fn inverse(&self, p: &Vector3<f64>) -> Result<JointPositions> {
        let r_xy = (p.x * p.x + p.y * p.y).sqrt(); // eq. 2.20
        if r_xy < 1e-9 {
            return Err(Error::Domain(format!(
                "inverse kinematics: point ({:.3}, {:.3}, {:.3}) m is on the slew axis",
                p.x, p.y, p.z
            )));
        }
        let slew = p.y.atan2(p.x); // eq. 2.19
        let dr = r_xy - self.l2_m;
        let dz = p.z - self.l1_m;
        let r_boom2 = dr * dr + dz * dz; // eq. 2.21, squared
        let along2 = r_boom2 - self.l4_m * self.l4_m; // eq. 2.22
        if along2 <= 0.0 {
            return Err(Error::Domain(format!(
                "inverse kinematics: point ({:.3}, {:.3}, {:.3}) m is within L4 of the luff pivot",
                p.x, p.y, p.z
            )));
        }
        let along = along2.sqrt();
        let d = along - self.l3_m; // eq. 2.23
        let luff = dz.atan2(dr) - (self.l4_m / along).atan(); // eq. 2.24
        Ok(JointPositions::new(slew, luff, d))
    }

    /// The Jacobian ∂(x, y, z)/∂(θ_slew, θ_boom, d_boom), eq. 2.27.
    pub fn jacobian(&self, q: &JointPositions) -> Matrix3<f64> {
        self.jacobian_at(q, &Trig::of(q))
    }

    fn jacobian_at(&self, q: &JointPositions, t: &Trig) -> Matrix3<f64> {
        let Trig { s1, c1, s2, c2 } = *t;
        let l3q = self.l3_m + q.telescope_extension_m;
        let r = self.radius(q, t);
        let h = self.l4_m * c2 + l3q * s2;
        Matrix3::new(
            -r * s1,
            -h * c1,
            c2 * c1,
            r * c1,
            -h * s1,
            c2 * s1,
            0.0,
            -self.l4_m * s2 + l3q * c2,
            s2,
        )
    }

    /// Joint velocities for a tip velocity, eq. 2.28, J⁻¹ in closed form. The Jacobian's
    /// determinant is r·(L3 + d): it is singular only with the tip on the slew axis or the
    /// telescope retracted past the pivot; the guard refuses |det| below `1e-9` of its
    /// scale.
    ///
    /// In the slew's cylindrical frame the tip velocity is (ρ̇, r θ̇₁, ż) with
    /// ρ̇ = c₁ẋ + s₁ẏ and r θ̇₁ = −s₁ẋ + c₁ẏ; the luff and telescope then solve the 2×2
    /// block of eq. 2.27, [−h c₂; L3q c₂ − L4 s₂ s₂] (θ̇₂, ḋ) = (ρ̇, ż), whose determinant
    /// is −(L3 + d).
    pub fn joint_velocity(
        &self,
        q: &JointPositions,
        tip_velocity: &Vector3<f64>,
    ) -> Result<Vector3<f64>> {
        let t = Trig::of(q);
        let Trig { s1, c1, s2, c2 } = t;
        let l3q = self.l3_m + q.telescope_extension_m;
        let r = self.radius(q, &t);
        let scale = (self.l2_m + self.l3_m + q.telescope_extension_m.abs() + self.l4_m).powi(2);
        if (r * l3q).abs() < 1e-9 * scale {
            return Err(Error::Domain(format!(
                "Jacobian is singular at slew {:.4} rad, luff {:.4} rad, telescope {:.4} m",
                q.slew_angle_rad, q.luff_angle_rad, q.telescope_extension_m
            )));
        }
        let v = tip_velocity;
        let rho_dot = c1 * v.x + s1 * v.y;
        let tangential = -s1 * v.x + c1 * v.y;
        let h = self.l4_m * c2 + l3q * s2;
        let luff = (c2 * v.z - s2 * rho_dot) / l3q;
        let telescope = (h * v.z + (l3q * c2 - self.l4_m * s2) * rho_dot) / l3q;
        Ok(Vector3::new(tangential / r, luff, telescope))
    }
}

/// Cylindrical coordinates (ρ, φ, z) of a cartesian point, eq. 2.2-2.4.
pub fn cartesian_to_cylindrical(p: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new((p.x * p.x + p.y * p.y).sqrt(), p.y.atan2(p.x), p.z)
}

/// Cartesian coordinates of a cylindrical point (ρ, φ, z), eq. 2.5-2.7.
pub fn cylindrical_to_cartesian(c: &Vector3<f64>) -> Vector3<f64> {
    let (s, co) = c.y.sin_cos();
    Vector3::new(c.x * co, c.x * s, c.z)
}
