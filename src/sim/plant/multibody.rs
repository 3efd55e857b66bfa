//! The multibody backend: king, boom and telescope as a rapier multibody (reduced
//! coordinates), built from our own reading of `model/gangway.urdf`.
//!
//! The vessel's motion (why not a moving root): a kinematic multibody root in rapier 0.36
//! does not carry its accelerations into the links (see `../shared/notes/rapier.md`). So
//! rapier's world is the vessel frame: the vessel is the fixed root, and each body gets
//! gravity and the inertial (fictitious) loads of the moving frame. With ω, α the vessel's
//! angular velocity and acceleration and a_O its origin's acceleration, all in the vessel
//! frame, a body of mass m at r moving at v (relative), with relative angular velocity ω_r
//! and inertia I, gets
//!
//! ```text
//! F = m (g − a_O − α × r − ω × (ω × r) − 2 ω × v)
//! τ = −I α − I (ω × ω_r) − ω × I ω − ω × I ω_r − ω_r × I ω
//! ```
//!
//! (rapier already adds the relative gyroscopic term −ω_r × I ω_r). This is exact, and it
//! has no start-up impulse: the bodies start at rest relative to the vessel.
//!
//! Actuators act as force generators: the slew torque about the slew axis on the king; the
//! luff cylinder force along the line between its anchors, equal and opposite on boom and
//! king; the winch force along the boom, on telescope and boom. Their friction becomes
//! rapier's per-DOF dry friction and damping, which rapier takes implicitly (a stuck slew
//! holds exactly): the tanh of eq. 2.66/2.75 becomes its Coulomb limit.

use nalgebra::{Isometry3, Matrix3, Point3, UnitQuaternion, Vector3};
use rapier3d_f64::prelude::*;

use super::convert::{pose_to_glam, pose_to_na, to_glam};
use super::{ActuatorEfforts, ActuatorMotions, Backend, JointState, Plant, TipState};
use crate::base::error::{Error, Result};
use crate::model::joint_space_dynamics::STANDARD_GRAVITY_M_S2;
use crate::model::joints::JointPositions;
use crate::model::luff_geometry::LuffGeometry;
use crate::model::mechanism::{JointKind, Mechanism};
use crate::model::{Model, BOOM_ANCHOR_LINK, KING_ANCHOR_LINK, TIP_LINK};
use crate::sim::vessel_motion::VesselState;
use hydraulics::ActuatorMotion;

/// A moving body: its rapier handle and its inertia in its own frame.
#[derive(Debug, Clone, Copy)]
struct Body {
    handle: RigidBodyHandle,
    mass_kg: f64,
    com_m: Vector3<f64>,
    inertia_kgm2: Matrix3<f64>,
}

/// The chain's joints at one instant: axes (origin, unit axis, vessel frame) and rates.
struct JointMotion {
    axes: [(Point3<f64>, Vector3<f64>); 3],
    rates: [f64; 3],
    revolute: [bool; 3],
}

impl JointMotion {
    /// Velocity relative to the vessel of a point at `p` on body `i`: Σ Sⱼ q̇ⱼ over the
    /// joints that carry it.
    fn point_velocity(&self, i: usize, p: &Point3<f64>) -> Vector3<f64> {
        let mut v = Vector3::zeros();
        for (j, rate) in self.rates.iter().enumerate().take(i + 1) {
            let (origin, axis) = self.axes[j];
            v += if self.revolute[j] {
                *rate * axis.cross(&(p - origin))
            } else {
                *rate * axis
            };
        }
        v
    }

    /// Angular velocity of body `i` relative to the vessel.
    fn angular_velocity(&self, i: usize) -> Vector3<f64> {
        (0..=i)
            .filter(|&j| self.revolute[j])
            .map(|j| self.rates[j] * self.axes[j].1)
            .sum()
    }
}

/// rapier's world, cloneable: its sets and islands are copied, its pipelines (workspace
/// only, rapier's docs say: "you can create a new one anytime") and CCD solver made anew.
/// `fmu/tests/fmu.rs` checks that a clone steps on bit for bit as the original does (an
/// FMU's rollback).
struct World(PhysicsWorld);

impl Clone for World {
    fn clone(&self) -> World {
        let w = &self.0;
        World(PhysicsWorld {
            gravity: w.gravity,
            integration_parameters: w.integration_parameters,
            islands: w.islands.clone(),
            broad_phase: w.broad_phase.clone(),
            narrow_phase: w.narrow_phase.clone(),
            bodies: w.bodies.clone(),
            colliders: w.colliders.clone(),
            impulse_joints: w.impulse_joints.clone(),
            multibody_joints: w.multibody_joints.clone(),
            soft_bodies: w.soft_bodies.clone(),
            ..PhysicsWorld::new()
        })
    }
}

impl std::ops::Deref for World {
    type Target = PhysicsWorld;
    fn deref(&self) -> &PhysicsWorld {
        &self.0
    }
}

impl std::ops::DerefMut for World {
    fn deref_mut(&mut self) -> &mut PhysicsWorld {
        &mut self.0
    }
}

/// The rapier multibody of king, boom and telescope on the vessel.
#[derive(Clone)]
pub struct MultibodyPlant {
    world: World,
    /// King, boom, telescope.
    bodies: [Body; 3],
    /// Multibody link ids of the three joints.
    links: [usize; 3],
    multibody: MultibodyIndex,
    /// Joint axes in their child body frames.
    axes: [Vector3<f64>; 3],
    /// Revolute (true) or prismatic joints.
    revolute: [bool; 3],
    king_anchor_m: Vector3<f64>,
    boom_anchor_m: Vector3<f64>,
    tip_m: Vector3<f64>,
    luff: LuffGeometry,
    retracted_length_m: f64,
    gravity_m_s2: f64,
}

/// The rapier body a URDF link belongs to (walking up fixed joints), and the link's pose in
/// that body's frame. Bodies are the root and the children of the actuated joints.
fn owner(mech: &Mechanism, mut link: usize) -> (usize, Isometry3<f64>) {
    let mut pose = Isometry3::identity();
    while let Some(j) = mech.links[link].parent_joint {
        let joint = &mech.joints[j];
        if joint.kind != JointKind::Fixed {
            break;
        }
        pose = joint.origin * pose;
        link = joint.parent;
    }
    (link, pose)
}

/// The principal moments and axes of a (checked: finite, positive definite) inertia
/// tensor, with a bounded number of Jacobi sweeps, the axes made a right-handed rotation
/// (an eigenvector basis may be a reflection) without an iterative projection.
fn principal_frame(tensor: &Matrix3<f64>) -> Option<(Vector3<f64>, UnitQuaternion<f64>)> {
    let eig = tensor.try_symmetric_eigen(f64::EPSILON, 1000)?;
    let mut axes = eig.eigenvectors;
    if axes.determinant() < 0.0 {
        axes.set_column(2, &(-axes.column(2)));
    }
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(axes);
    Some((
        eig.eigenvalues,
        UnitQuaternion::from_rotation_matrix(&rotation),
    ))
}

/// A rotation taking x to `axis`: rapier's unit joints move along or about their frame's x.
fn x_to(axis: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::x(), axis).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
    })
}

impl MultibodyPlant {
    /// Builds the multibody at joint positions `q`; `substeps` solver iterations per step.
    pub fn new(model: &Model, q: &JointPositions, substeps: usize) -> Result<MultibodyPlant> {
        let mech = &model.mechanism;
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.num_solver_iterations = substeps.max(1);
        let poses = mech.link_poses(q);

        let root = world.insert_body(RigidBodyBuilder::fixed().can_sleep(false));
        let mut handle_of_link = vec![None; mech.links.len()];
        handle_of_link[mech.root] = Some(root);
        let mut bodies = Vec::new();
        for &j in &mech.actuated {
            let child = mech.joints[j].child;
            let link = &mech.links[child];
            let (moments, frame) =
                principal_frame(&link.inertia_kgm2).ok_or_else(|| Error::Urdf {
                    file: mech.file.clone(),
                    message: format!(
                        "link {:?}: its inertia tensor has no principal frame",
                        link.name
                    ),
                })?;
            let mprops = MassProperties::with_principal_inertia_frame(
                to_glam(&link.com_m),
                link.mass_kg,
                to_glam(&moments),
                super::convert::rot_to_glam(&frame),
            );
            let builder = RigidBodyBuilder::dynamic()
                .pose(pose_to_glam(&poses[child]))
                .additional_mass_properties(mprops)
                .can_sleep(false)
                .linear_damping(0.0)
                .angular_damping(0.0);
            let handle = world.insert_body(builder);
            handle_of_link[child] = Some(handle);
            bodies.push(Body {
                handle,
                mass_kg: link.mass_kg,
                com_m: link.com_m,
                inertia_kgm2: link.inertia_kgm2,
            });
        }

        let mut first = None;
        let mut axes = [Vector3::zeros(); 3];
        for (i, &j) in mech.actuated.iter().enumerate() {
            let joint = &mech.joints[j];
            let (parent_body, parent_in_body) = owner(mech, joint.parent);
            let parent =
                handle_of_link[parent_body].expect("the chain is root, king, boom, telescope");
            let child = handle_of_link[joint.child].expect("actuated children are bodies");
            let align = x_to(&joint.axis);
            axes[i] = joint.axis.into_inner();
            let frame1 =
                parent_in_body * joint.origin * Isometry3::from_parts(Default::default(), align);
            let frame2 = Isometry3::from_parts(Default::default(), align);
            let mask = match joint.kind {
                JointKind::Revolute => JointAxesMask::LOCKED_REVOLUTE_AXES,
                _ => JointAxesMask::LOCKED_PRISMATIC_AXES,
            };
            // No rapier limits: every joint stops at its URDF limits through the
            // simulation's spring end stops, whose load can be read.
            let builder = GenericJointBuilder::new(mask)
                .local_frame1(pose_to_glam(&frame1))
                .local_frame2(pose_to_glam(&frame2));
            let h = world
                .multibody_joints
                .insert(parent, child, builder.build(), true)
                .expect("a chain of three joints forms one multibody");
            first.get_or_insert(h);
        }
        let (multibody, links) = {
            let mut ids = [0; 3];
            for (i, b) in bodies.iter().enumerate() {
                ids[i] = world
                    .multibody_joints
                    .rigid_body_link(b.handle)
                    .expect("linked")
                    .id;
            }
            (
                world
                    .multibody_joints
                    .rigid_body_link(bodies[0].handle)
                    .expect("linked")
                    .multibody,
                ids,
            )
        };
        {
            let mb = world
                .multibody_joints
                .get_multibody_mut(multibody)
                .expect("exists");
            mb.damping_mut().fill(0.0);
            let mut disp = vec![0.0; mb.ndofs()];
            for (i, &l) in links.iter().enumerate() {
                disp[mb.link(l).expect("link").assembly_id()] = q.as_vector()[i];
            }
            mb.apply_displacements(&disp);
            mb.forward_kinematics(&world.bodies, false);
            mb.update_rigid_bodies(&mut world.bodies, true);
        }

        let in_body = |name: &str| -> Result<Vector3<f64>> {
            let (_, pose) = owner(mech, mech.link_index(name)?);
            Ok(pose.translation.vector)
        };
        Ok(MultibodyPlant {
            world: World(world),
            bodies: [bodies[0], bodies[1], bodies[2]],
            links,
            multibody,
            axes,
            revolute: mech
                .actuated
                .map(|j| mech.joints[j].kind == JointKind::Revolute),
            king_anchor_m: in_body(KING_ANCHOR_LINK)?,
            boom_anchor_m: in_body(BOOM_ANCHOR_LINK)?,
            tip_m: in_body(TIP_LINK)?,
            luff: model.luff_geometry(),
            retracted_length_m: model.params.luffing.cylinder.retracted_length_m,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
        })
    }

    fn body(&self, i: usize) -> &RigidBody {
        &self.world.bodies[self.bodies[i].handle]
    }

    fn pose(&self, i: usize) -> Isometry3<f64> {
        pose_to_na(self.body(i).position())
    }

    fn multibody(&self) -> &Multibody {
        self.world
            .multibody_joints
            .get_multibody(self.multibody)
            .expect("exists")
    }

    /// The joints' axes and rates now, read once: every velocity in the chain is built from
    /// them, not from rapier's rigid-body velocities, which lag its multibody's generalized
    /// velocities by one step (they would feed the hydraulics and the Coriolis loads a late
    /// rate).
    fn joint_motion(&self) -> JointMotion {
        let j = self.joints();
        let d = j.positions.as_vector();
        JointMotion {
            axes: std::array::from_fn(|k| self.joint_axis(k, d[k])),
            rates: j.velocities,
            revolute: self.revolute,
        }
    }

    /// A point fixed in body `i` (given in its frame): position and velocity in the vessel
    /// frame.
    fn point(
        &self,
        m: &JointMotion,
        i: usize,
        local: &Vector3<f64>,
    ) -> (Point3<f64>, Vector3<f64>) {
        let p = self.pose(i) * Point3::from(*local);
        (p, m.point_velocity(i, &p))
    }

    /// Origin and unit axis of joint `j`, at displacement `d`, in the vessel frame, from its
    /// child's pose.
    fn joint_axis(&self, j: usize, d: f64) -> (Point3<f64>, Vector3<f64>) {
        let pose = self.pose(j);
        // The child frame moved along/about the axis by d from the joint frame.
        let axis = pose.rotation * self.axes[j];
        let origin = if self.revolute[j] {
            pose * Point3::origin()
        } else {
            pose * Point3::origin() - d * axis
        };
        (origin, axis)
    }

    /// The luff cylinder's anchors in the vessel frame, and their velocities.
    fn anchors(&self, m: &JointMotion) -> [(Point3<f64>, Vector3<f64>); 2] {
        [
            self.point(m, 0, &self.king_anchor_m),
            self.point(m, 1, &self.boom_anchor_m),
        ]
    }

    /// The joint-space mass matrix rapier uses (from its augmented mass, with zero damping
    /// and armature), order slew, luff, telescope.
    pub fn mass_matrix(&self) -> Matrix3<f64> {
        let mb = self.multibody();
        let lu = mb.inv_augmented_mass();
        let n = mb.ndofs();
        let dof: Vec<usize> = self
            .links
            .iter()
            .map(|&l| mb.link(l).expect("link").assembly_id())
            .collect();
        let mut inv = Matrix3::zeros();
        for (c, &dc) in dof.iter().enumerate() {
            let mut e = rapier3d_f64::na::DVector::zeros(n);
            e[dc] = 1.0;
            let col = lu.solve(&e).expect("the augmented mass is invertible");
            for (r, &dr) in dof.iter().enumerate() {
                inv[(r, c)] = col[dr];
            }
        }
        inv.try_inverse().expect("the mass matrix is invertible")
    }
}

impl Plant for MultibodyPlant {
    fn boxed_clone(&self) -> Box<dyn Plant> {
        Box::new(self.clone())
    }

    fn backend(&self) -> Backend {
        Backend::Multibody
    }

    fn joints(&self) -> JointState {
        let mb = self.multibody();
        let mut q = [0.0; 3];
        let mut v = [0.0; 3];
        for (i, &l) in self.links.iter().enumerate() {
            let link = mb.link(l).expect("link");
            let axis = if i == 2 { 0 } else { 3 }; // LinX or AngX
            q[i] = link.joint().coords()[axis];
            v[i] = mb.joint_velocity(link)[0];
        }
        JointState {
            positions: JointPositions::new(q[0], q[1], q[2]),
            velocities: v,
        }
    }

    fn actuator_motions(&self) -> ActuatorMotions {
        let j = self.joints();
        let [(pk, vk), (pb, vb)] = self.anchors(&self.joint_motion());
        let d = pb - pk;
        let length = d.norm();
        ActuatorMotions {
            slew: ActuatorMotion {
                position: j.positions.slew_angle_rad,
                velocity: j.velocities[0],
            },
            luff: ActuatorMotion {
                position: length - self.retracted_length_m,
                velocity: (vb - vk).dot(&d) / length,
            },
            telescope: ActuatorMotion {
                position: j.positions.telescope_extension_m,
                velocity: j.velocities[2],
            },
        }
    }

    fn tip(&self) -> TipState {
        let (p, v) = self.point(&self.joint_motion(), 2, &self.tip_m);
        TipState {
            position_m: p.coords,
            velocity_m_s: v,
        }
    }

    fn step(
        &mut self,
        efforts: &ActuatorEfforts,
        tip_force_n: &Vector3<f64>,
        vessel: &VesselState,
        dt: f64,
    ) {
        let g = vessel.gravity_in_vessel(self.gravity_m_s2);
        let a_o = vessel.acceleration_in_vessel();
        let (w, alpha) = (
            vessel.angular_velocity_rad_s,
            vessel.angular_acceleration_rad_s2,
        );
        let poses = [self.pose(0), self.pose(1), self.pose(2)];
        let motion = self.joint_motion();
        let [(pk, _), (pb, _)] = self.anchors(&motion);
        let u = (pb - pk).normalize();
        let theta = self.joints().positions.luff_angle_rad;
        let lever = self.luff.length_rate_per_angle(theta);
        let slew_axis = poses[0].rotation * self.axes[0];
        let tele_axis = poses[2].rotation * self.axes[2];
        let tele_com = poses[2] * Point3::from(self.bodies[2].com_m);
        let tip = poses[2] * Point3::from(self.tip_m);

        // Each centre's velocity and each body's rate relative to the vessel.
        let relative: [(Vector3<f64>, Vector3<f64>); 3] = std::array::from_fn(|i| {
            let v = self.point(&motion, i, &self.bodies[i].com_m).1;
            (v, motion.angular_velocity(i))
        });
        for (i, b) in self.bodies.iter().enumerate() {
            let rb = &mut self.world.bodies[b.handle];
            rb.reset_forces(false);
            rb.reset_torques(false);
            let r = (poses[i] * Point3::from(b.com_m)).coords;
            let (v, wr) = relative[i];
            let rot = poses[i].rotation.to_rotation_matrix();
            let inertia = rot.matrix() * b.inertia_kgm2 * rot.matrix().transpose();
            let force =
                b.mass_kg * (g - a_o - alpha.cross(&r) - w.cross(&w.cross(&r)) - 2.0 * w.cross(&v));
            let torque = -inertia * alpha
                - inertia * w.cross(&wr)
                - w.cross(&(inertia * w))
                - w.cross(&(inertia * wr))
                - wr.cross(&(inertia * w));
            rb.add_force(to_glam(&force), false);
            rb.add_torque(to_glam(&torque), false);
        }
        let bodies = self.bodies;
        // A force at a point, as force plus moment about the centre of mass computed from
        // the pose: rapier's add_force_at_point uses its cached centre of mass, which is
        // not set before the first step (a start-up impulse).
        let coms: [Vector3<f64>; 3] =
            std::array::from_fn(|i| (poses[i] * Point3::from(bodies[i].com_m)).coords);
        let at = |world: &mut PhysicsWorld, i: usize, f: Vector3<f64>, p: &Point3<f64>| {
            let rb = &mut world.bodies[bodies[i].handle];
            rb.add_force(to_glam(&f), false);
            rb.add_torque(to_glam(&(p.coords - coms[i]).cross(&f)), false);
        };
        // Slew motor through its gear: a torque about the slew axis on the king.
        self.world.bodies[bodies[0].handle]
            .add_torque(to_glam(&(efforts.slew.pressure_effort * slew_axis)), false);
        // Luff cylinder: a distance element between its anchors.
        let f_cyl = efforts.luff.pressure_effort;
        at(&mut self.world, 1, f_cyl * u, &pb);
        at(&mut self.world, 0, -f_cyl * u, &pk);
        // Telescope winch: along the boom, on telescope and boom.
        let f_tel = efforts.telescope.pressure_effort;
        at(&mut self.world, 2, f_tel * tele_axis, &tele_com);
        at(&mut self.world, 1, -f_tel * tele_axis, &tele_com);
        // Contact at the tip.
        at(&mut self.world, 2, *tip_force_n, &tip);

        let links = self.links;
        let mb = self
            .world
            .multibody_joints
            .get_multibody_mut(self.multibody)
            .expect("exists");
        let dofs: Vec<usize> = links
            .iter()
            .map(|&l| mb.link(l).expect("link").assembly_id())
            .collect();
        let friction = [
            (efforts.slew.coulomb_friction, efforts.slew.viscous_friction),
            (
                efforts.luff.coulomb_friction * lever,
                efforts.luff.viscous_friction * lever * lever,
            ),
            (
                efforts.telescope.coulomb_friction,
                efforts.telescope.viscous_friction,
            ),
        ];
        for (k, (coulomb, viscous)) in friction.iter().enumerate() {
            mb.frictions_mut()[dofs[k]] = *coulomb;
            mb.damping_mut()[dofs[k]] = *viscous;
        }
        self.world.integration_parameters.dt = dt;
        self.world.step();
    }
}
