//! The spec's equivalent-inertia backend (appendix C.4): three 1-DOF models, driven by
//! the same hydraulics, with the hand-written inertias of [`crate::model::equivalent_inertia`]
//! and gravity rotated into the gangway frame and then into the boom.
//!
//! It feels gravity's direction (heel, trim, roll, pitch) but not the vessel's
//! accelerations (heave, surge, sway, or the rotation rates), as the spec's model does:
//! that difference against the multibody is what the cross-check shows.
//!
//! - Luff: the cylinder stroke x on the equivalent mass of eq. 2.44; gravity's torque
//!   Σ m x g_z (boom frame) through the cylinder lever (eq. 2.32); the boom angle from the
//!   stroke by eq. 2.29.
//! - Slew: the slew inertia; gravity's torque Σ m x cos θ_boom g_y (king frame).
//! - Telescope: its mass; gravity along the boom m g_x.
//! - The tip force enters through the Jacobian transpose (eq. 2.27).
//!
//! Each is integrated by symplectic Euler with its actuator friction implicit.

use nalgebra::{Matrix3, Point3, Rotation3, Vector3};

use super::{ActuatorEfforts, ActuatorMotions, Backend, JointState, Plant, TipState};
use crate::base::error::Result;
use crate::model::equivalent_inertia::HandModel;
use crate::model::joint_space_dynamics::STANDARD_GRAVITY_M_S2;
use crate::model::joints::JointPositions;
use crate::model::kinematics::DhChain;
use crate::model::luff_geometry::LuffGeometry;
use crate::model::Model;
use crate::sim::vessel_motion::VesselState;
use hydraulics::ActuatorMotion;

#[derive(Clone)]
pub struct EquivalentPlant {
    hand: HandModel,
    dh: DhChain,
    luff: LuffGeometry,
    retracted_length_m: f64,
    drum_radius_m: f64,
    /// Gangway frame in the vessel frame (the slew joint's frame).
    gangway_in_vessel: nalgebra::Isometry3<f64>,
    q: JointPositions,
    /// Slew rate (rad/s), cylinder speed (m/s), telescope speed (m/s).
    rates: [f64; 3],
    gravity_m_s2: f64,
    /// The kinematics at `q`, which the step, the tip and the joints all read.
    pose: AtPose,
}

/// The kinematics at one pose, evaluated once per step rather than by each reader.
#[derive(Clone, Copy)]
struct AtPose {
    /// The DH Jacobian (eq. 2.27) and the tip's position in the gangway frame.
    jacobian: Matrix3<f64>,
    tip_position_m: Vector3<f64>,
    /// The cylinder's length and its rate per luff angle (eq. 2.29, 2.32).
    cylinder_length_m: f64,
    length_rate_per_angle_m: f64,
}

impl AtPose {
    fn new(dh: &DhChain, luff: &LuffGeometry, q: &JointPositions) -> AtPose {
        let (tip_position_m, jacobian) = dh.tip_and_jacobian(q);
        AtPose {
            jacobian,
            tip_position_m,
            cylinder_length_m: luff.length(q.luff_angle_rad),
            length_rate_per_angle_m: luff.length_rate_per_angle(q.luff_angle_rad),
        }
    }
}

impl EquivalentPlant {
    pub fn new(model: &Model, q: &JointPositions) -> Result<EquivalentPlant> {
        let mech = &model.mechanism;
        let poses = mech.link_poses(&JointPositions::default());
        let (dh, luff) = (model.dh(), model.luff_geometry());
        Ok(EquivalentPlant {
            hand: HandModel::from_mechanism(mech)?,
            pose: AtPose::new(&dh, &luff, q),
            dh,
            luff,
            retracted_length_m: model.params.luffing.cylinder.retracted_length_m,
            drum_radius_m: model.params.telescope_drum_radius_m(),
            gangway_in_vessel: mech.joint_frame(mech.actuated[0], &poses),
            q: *q,
            rates: [0.0; 3],
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
        })
    }

    fn luff_rate(&self) -> f64 {
        self.rates[1] / self.pose.length_rate_per_angle_m
    }
}

impl Plant for EquivalentPlant {
    fn boxed_clone(&self) -> Box<dyn Plant> {
        Box::new(self.clone())
    }

    fn backend(&self) -> Backend {
        Backend::Equivalent
    }

    fn joints(&self) -> JointState {
        JointState {
            positions: self.q,
            velocities: [self.rates[0], self.luff_rate(), self.rates[2]],
        }
    }

    fn actuator_motions(&self) -> ActuatorMotions {
        ActuatorMotions {
            slew: ActuatorMotion {
                position: self.q.slew_angle_rad,
                velocity: self.rates[0],
            },
            luff: ActuatorMotion {
                position: self.pose.cylinder_length_m - self.retracted_length_m,
                velocity: self.rates[1],
            },
            telescope: ActuatorMotion {
                position: self.q.telescope_extension_m,
                velocity: self.rates[2],
            },
        }
    }

    fn tip(&self) -> TipState {
        let qd = Vector3::new(self.rates[0], self.luff_rate(), self.rates[2]);
        let p = self.gangway_in_vessel * Point3::from(self.pose.tip_position_m);
        TipState {
            position_m: p.coords,
            velocity_m_s: self.gangway_in_vessel.rotation * (self.pose.jacobian * qd),
        }
    }

    fn step(
        &mut self,
        efforts: &ActuatorEfforts,
        tip_force_n: &Vector3<f64>,
        vessel: &VesselState,
        dt: f64,
    ) {
        let q = self.q;
        let eq = self.hand.at(&q, &self.luff, self.drum_radius_m);
        // Gravity's direction only (appendix C.4): vessel → gangway → king → boom.
        let g_gangway =
            self.gangway_in_vessel.rotation.inverse() * vessel.gravity_in_vessel(self.gravity_m_s2);
        let g_king = Rotation3::from_axis_angle(&Vector3::z_axis(), -q.slew_angle_rad) * g_gangway;
        let g_boom = Rotation3::from_axis_angle(&Vector3::y_axis(), q.luff_angle_rad) * g_king;
        let (b, t) = (&self.hand.boom, &self.hand.telescope);
        let moment = b.mass_kg * b.lever_m + t.mass_kg * (t.lever_m + q.telescope_extension_m);
        let tip_load = self.pose.jacobian.transpose()
            * (self.gangway_in_vessel.rotation.inverse() * tip_force_n);
        let slew_load = moment * q.luff_angle_rad.cos() * g_king.y + tip_load[0];
        let luff_load = moment * g_boom.z + tip_load[1];
        let tele_load = t.mass_kg * g_boom.x + tip_load[2];

        let lever = self.pose.length_rate_per_angle_m;
        let v = [
            efforts
                .slew
                .implicit_velocity(eq.slew_inertia_kgm2, self.rates[0], slew_load, dt),
            efforts.luff.implicit_velocity(
                eq.luff_cylinder_mass_kg,
                self.rates[1],
                luff_load / lever,
                dt,
            ),
            efforts
                .telescope
                .implicit_velocity(eq.telescope_mass_kg, self.rates[2], tele_load, dt),
        ];
        // The joints stop at the URDF limits through the simulation's end stops.
        let slew = q.slew_angle_rad + v[0] * dt;
        let length = self.pose.cylinder_length_m + v[1] * dt;
        let tele = q.telescope_extension_m + v[2] * dt;
        self.rates = v;
        let luff = self
            .luff
            .angle_from_length(length)
            .unwrap_or(q.luff_angle_rad);
        self.q = JointPositions::new(slew, luff, tele);
        self.pose = AtPose::new(&self.dh, &self.luff, &self.q);
    }
}
