//! Tip–turbine contact: parry finds penetration, point and normal between a ball at the
//! tip and the turbine, a vertical cylinder (the spec used a sphere, eq. 2.36-2.37); our
//! own law gives the force:
//!
//! - normal: the spring of eq. 2.38, F_n = k δ, plus damping −c v_n, never pulling;
//! - friction: the tanh of eq. 2.40, F_f = −μ F_n tanh(|v_t|/v₀) along the sliding
//!   direction. Eq. 2.40 has no coefficient (μ = 1); `friction_coefficient` is ours.
//!   Applied explicitly, its slope μ F_n/v₀ on the tip's effective mass is unstable at
//!   millisecond steps, so it is capped at the force that stops the sliding within one
//!   step, m_eff |v_t|/dt (m_eff: the tip's effective mass along the sliding direction).

use nalgebra::{UnitQuaternion, Vector3};
use parry3d_f64::math::Pose;
use parry3d_f64::query;
use parry3d_f64::shape::{Ball, Cylinder};

use crate::params::{Contact, Turbine};
use crate::sim::plant::convert::{pose_to_glam, to_na};

/// The tip's effective mass along a world direction (kg), for the friction cap, and the step (s).
pub type Stabiliser<'a> = (&'a dyn Fn(&Vector3<f64>) -> f64, f64);

/// The turbine and the contact law.
#[derive(Debug, Clone)]
pub struct TurbineContact {
    turbine_pose: Pose,
    turbine: Cylinder,
    tip: Ball,
    law: Contact,
}

/// The contact at one instant, in the world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactState {
    /// Force on the tip, in N: the normal force and the friction.
    pub force_n: Vector3<f64>,
    /// The friction's part of it, tangential to the turbine, in N.
    pub friction_n: Vector3<f64>,
    /// What the bumper's load cell reads: the force's component along the telescope's axis,
    /// positive when it pushes the tip back along the boom, in N. The spec's PLC received
    /// this (`adsOutput[13] = -contactForce.x` in the tip frame, appendix C.3); it is set
    /// by whoever knows the tip's frame ([`ContactState::with_load_cell_axis`]).
    pub load_cell_force_n: f64,
    /// Contact point on the turbine surface, in m.
    pub point_m: Vector3<f64>,
    /// Unit normal from the turbine toward the tip.
    pub normal: Vector3<f64>,
    /// Penetration depth (positive in contact), in m.
    pub penetration_m: f64,
    /// Gap between tip and turbine surface (negative in contact), in m.
    pub distance_m: f64,
}

impl TurbineContact {
    /// The turbine standing with its axis at `axis_m` (world x, y, in m: the layout's).
    pub fn new(turbine: &Turbine, axis_m: [f64; 2], law: &Contact) -> TurbineContact {
        let half_height = 0.5 * (turbine.top_z_m - turbine.bottom_z_m);
        let centre = Vector3::new(
            axis_m[0],
            axis_m[1],
            0.5 * (turbine.top_z_m + turbine.bottom_z_m),
        );
        // parry's cylinder stands along its y axis: turn y up to z.
        let up = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
        TurbineContact {
            turbine_pose: pose_to_glam(&nalgebra::Isometry3::from_parts(centre.into(), up)),
            turbine: Cylinder::new(half_height, turbine.radius_m),
            tip: Ball::new(law.tip_radius_m),
            law: *law,
        }
    }

    /// Contact of a tip at `tip_m` moving at `tip_velocity_m_s` (world frame). With
    /// `stabilise` = (effective mass along a direction, step), the friction is capped as the
    /// module docs say; `None` gives eq. 2.40 as it is.
    pub fn evaluate(
        &self,
        tip_m: &Vector3<f64>,
        tip_velocity_m_s: &Vector3<f64>,
        stabilise: Option<Stabiliser>,
    ) -> ContactState {
        // Far from the turbine (more than a metre beyond touching): no query needed.
        let axis = self.turbine_pose.translation;
        let gap =
            (tip_m.x - axis.x).hypot(tip_m.y - axis.y) - self.turbine.radius - self.tip.radius;
        if gap > 1.0 {
            return ContactState {
                distance_m: gap,
                ..ContactState::default()
            };
        }
        let tip_pose = Pose::from_translation(crate::sim::plant::convert::to_glam(tip_m));
        let c = query::contact(&tip_pose, &self.tip, &self.turbine_pose, &self.turbine, 0.0)
            .expect("ball against cylinder is supported");
        let Some(c) = c else {
            return ContactState {
                distance_m: f64::INFINITY,
                ..ContactState::default()
            };
        };
        let normal = to_na(c.normal2); // outward from the turbine, toward the tip
        let mut state = ContactState {
            point_m: to_na(c.point2),
            normal,
            distance_m: c.dist,
            ..ContactState::default()
        };
        if c.dist >= 0.0 {
            return state;
        }
        let depth = -c.dist;
        let vn = tip_velocity_m_s.dot(&normal);
        let fn_ = (self.law.stiffness_n_per_m * depth - self.law.damping_n_s_per_m * vn).max(0.0);
        let vt = tip_velocity_m_s - vn * normal;
        let speed = vt.norm();
        let friction = if speed > 0.0 {
            let dir = vt / speed;
            let mut magnitude = self.law.friction_coefficient
                * fn_
                * (speed / self.law.friction_velocity_m_s).tanh();
            if let Some((mass_along, dt)) = stabilise {
                magnitude = magnitude.min(mass_along(&dir) * speed / dt);
            }
            -magnitude * dir
        } else {
            Vector3::zeros()
        };
        state.penetration_m = depth;
        state.force_n = fn_ * normal + friction;
        state.friction_n = friction;
        state
    }
}

impl ContactState {
    /// With the load cell's reading along `axis`, the telescope's outward unit axis in the
    /// world frame.
    pub fn with_load_cell_axis(mut self, axis: &Vector3<f64>) -> ContactState {
        self.load_cell_force_n = -self.force_n.dot(axis);
        self
    }
}
