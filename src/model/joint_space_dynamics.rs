//! Joint-space mass matrix (composite-rigid-body algorithm) and gravity load (the static
//! Newton–Euler force recursion) of the mechanism, from the URDF's inertials alone.
//!
//! Everything is in Plücker coordinates about the root frame's origin, ordered
//! (angular; linear). This code shares nothing with rapier, so it can check it.
//!
//! - A link's spatial inertia about the origin, with centre c and rotational inertia Ī
//!   at the centre: `[[Ī + m c̃ c̃ᵀ, m c̃], [m c̃ᵀ, m 1]]`.
//! - A revolute joint with unit axis a through point p has motion subspace `[a; p × a]`;
//!   a prismatic joint `[0; a]`.
//! - CRBA: with composite inertia Iᶜⱼ of everything joint j carries, Mᵢⱼ = Sᵢᵀ Iᶜⱼ Sⱼ
//!   for i an ancestor of (or equal to) j, symmetric, and zero between unrelated joints.
//! - Gravity: the spatial gravity force on a link is `[c × m g; m g]`; the joint load that
//!   holds the pose is τᵢ = −Sᵢᵀ Σ fₖ over the links joint i carries.

use nalgebra::{Isometry3, Matrix3, Matrix6, Vector3, Vector6};

use crate::model::joints::JointPositions;
use crate::model::mechanism::{JointKind, Mechanism};

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    v.cross_matrix()
}

/// Spatial inertia of link `l` about the root origin, in root axes.
fn spatial_inertia(mech: &Mechanism, l: usize, pose: &Isometry3<f64>) -> Matrix6<f64> {
    let link = &mech.links[l];
    let m = link.mass_kg;
    let rot = pose.rotation.to_rotation_matrix();
    let c = pose * nalgebra::Point3::from(link.com_m);
    let ic = rot.matrix() * link.inertia_kgm2 * rot.matrix().transpose();
    let cx = skew(&c.coords);
    let mut s = Matrix6::zeros();
    s.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(ic + m * cx * cx.transpose()));
    s.fixed_view_mut::<3, 3>(0, 3).copy_from(&(m * cx));
    s.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(m * cx.transpose()));
    s.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(m * Matrix3::identity()));
    s
}

/// Motion subspace of actuated coordinate `i`, in root Plücker coordinates.
fn motion_subspace(mech: &Mechanism, i: usize, poses: &[Isometry3<f64>]) -> Vector6<f64> {
    let j = mech.actuated[i];
    let frame = mech.joint_frame(j, poses);
    let axis = frame.rotation * mech.joints[j].axis.into_inner();
    let point = frame.translation.vector;
    let mut s = Vector6::zeros();
    match mech.joints[j].kind {
        JointKind::Revolute => {
            s.fixed_rows_mut::<3>(0).copy_from(&axis);
            s.fixed_rows_mut::<3>(3).copy_from(&point.cross(&axis));
        }
        JointKind::Prismatic => s.fixed_rows_mut::<3>(3).copy_from(&axis),
        JointKind::Fixed => unreachable!("actuated joints are revolute or prismatic"),
    }
    s
}

/// Composite inertia Iᶜ of each actuated coordinate: everything its joint carries.
fn composite_inertias(mech: &Mechanism, poses: &[Isometry3<f64>]) -> [Matrix6<f64>; 3] {
    let mut composite = [Matrix6::zeros(); 3];
    for (l, pose) in poses.iter().enumerate() {
        if mech.links[l].mass_kg == 0.0 {
            continue;
        }
        let inertia = spatial_inertia(mech, l, pose);
        for (i, c) in composite.iter_mut().enumerate() {
            if mech.joint_moves_link(mech.actuated[i], l) {
                *c += inertia;
            }
        }
    }
    composite
}

/// The 3×3 joint-space mass matrix at `q` (order slew, luff, telescope; kg·m², kg·m, kg).
pub fn mass_matrix(mech: &Mechanism, q: &JointPositions) -> Matrix3<f64> {
    let poses = mech.link_poses(q);
    let composite = composite_inertias(mech, &poses);
    let s: Vec<Vector6<f64>> = (0..3).map(|i| motion_subspace(mech, i, &poses)).collect();
    let mut m = Matrix3::zeros();
    for i in 0..3 {
        for j in i..3 {
            let ancestor = i == j
                || mech.joint_moves_link(mech.actuated[i], mech.joints[mech.actuated[j]].child);
            if ancestor {
                let mij = s[i].dot(&(composite[j] * s[j]));
                m[(i, j)] = mij;
                m[(j, i)] = mij;
            }
        }
    }
    m
}

/// The joint loads that hold pose `q` against gravity `gravity` (m/s², in root axes):
/// N·m for slew and luff, N for the telescope. Positive luff load = lifting the tip.
pub fn gravity_load(mech: &Mechanism, q: &JointPositions, gravity: &Vector3<f64>) -> Vector3<f64> {
    let poses = mech.link_poses(q);
    let mut tau = Vector3::zeros();
    for i in 0..3 {
        let s = motion_subspace(mech, i, &poses);
        let (mut moment, mut force) = (Vector3::zeros(), Vector3::zeros());
        for (l, link) in mech.links.iter().enumerate() {
            if link.mass_kg == 0.0 || !mech.joint_moves_link(mech.actuated[i], l) {
                continue;
            }
            let c = poses[l] * nalgebra::Point3::from(link.com_m);
            let weight = link.mass_kg * gravity;
            moment += c.coords.cross(&weight);
            force += weight;
        }
        let f = Vector6::new(moment.x, moment.y, moment.z, force.x, force.y, force.z);
        tau[i] = -s.dot(&f);
    }
    tau
}

/// Gravity in the vessel frame for a heel (roll about x, positive = starboard, −y, down)
/// and trim (pitch about y, positive = bow down), in m/s². The vessel's attitude is
/// R = Ry(trim)·Rx(heel) (zyx Euler, yaw irrelevant), and g_vessel = Rᵀ·(0, 0, −g).
pub fn vessel_gravity(heel_rad: f64, trim_rad: f64, g_m_s2: f64) -> Vector3<f64> {
    let attitude = nalgebra::Rotation3::from_euler_angles(heel_rad, trim_rad, 0.0);
    attitude.inverse() * Vector3::new(0.0, 0.0, -g_m_s2)
}

/// Standard gravity, in m/s² (the spec uses 9.81).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.81;
