//! The mechanism read from `model/gangway.urdf` with urdf-rs: links with their inertials,
//! joints with their frames, axes and limits. This is our own reading of the URDF,
//! independent of rapier, so that it can check rapier.

use std::collections::HashMap;

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::base::error::{one_line, Error, Result};
use crate::model::joints::{JointPositions, ACTUATED_JOINTS};
use hydraulics::shown;

/// What a joint allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    Fixed,
    Revolute,
    Prismatic,
}

/// A rigid link.
#[derive(Debug, Clone)]
pub struct Link {
    pub name: String,
    /// Mass, in kg.
    pub mass_kg: f64,
    /// Centre of mass in the link frame, in m.
    pub com_m: Vector3<f64>,
    /// Inertia tensor at the centre of mass, in link-frame axes, in kg·m².
    pub inertia_kgm2: Matrix3<f64>,
    /// The joint that carries this link (None for the root).
    pub parent_joint: Option<usize>,
    /// Visual meshes: file name (relative to the URDF) and pose in the link frame.
    pub meshes: Vec<(String, Isometry3<f64>)>,
}

/// A joint between two links.
#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    pub parent: usize,
    pub child: usize,
    /// Child frame in the parent frame at zero joint position.
    pub origin: Isometry3<f64>,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Lower limit, in rad or m.
    pub lower: f64,
    /// Upper limit, in rad or m.
    pub upper: f64,
}

/// The whole mechanism.
#[derive(Debug, Clone)]
pub struct Mechanism {
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    pub root: usize,
    /// Links ordered so that every parent comes before its children.
    pub order: Vec<usize>,
    /// Indices of the slew, luff and telescope joints.
    pub actuated: [usize; 3],
    /// The file it was read from (for error messages).
    pub file: String,
}

/// What the URDF's numbers may be: beyond these a value is a typo, not a gangway. They keep
/// every later computation finite (and every iteration converging).
pub mod bounds {
    /// A link's mass, in kg.
    pub const MAX_MASS_KG: f64 = 1e9;
    /// Any inertia tensor entry, in kg·m².
    pub const MAX_INERTIA_KGM2: f64 = 1e12;
    /// Any origin coordinate or prismatic limit, in m.
    pub const MAX_COORDINATE_M: f64 = 1e3;
    /// Any origin angle (roll, pitch, yaw) or revolute limit: one turn, in rad. An angle
    /// beyond it is refused rather than reduced: it is a typo, and the sine of a huge angle
    /// has lost all its digits.
    pub const MAX_ANGLE_RAD: f64 = std::f64::consts::TAU;
    /// The triangle inequalities' slack for rounding, relative to the largest moment.
    pub const TRIANGLE_SLACK: f64 = 1e-9;
}

/// Checks an origin's numbers: `what` names it (`joint "luff" origin`).
fn check_pose(file: &str, what: &str, p: &urdf_rs::Pose) -> Result<()> {
    for (k, v) in p.xyz.0.iter().enumerate() {
        if !(v.is_finite() && v.abs() <= bounds::MAX_COORDINATE_M) {
            return Err(Error::invalid(
                file,
                format!("{what} xyz[{k}]"),
                shown(*v),
                format!("must be finite and within ±{} m", bounds::MAX_COORDINATE_M),
            ));
        }
    }
    for (k, v) in p.rpy.0.iter().enumerate() {
        if !(v.is_finite() && v.abs() <= bounds::MAX_ANGLE_RAD) {
            return Err(Error::invalid(
                file,
                format!("{what} rpy[{k}]"),
                shown(*v),
                "must be finite and within one turn, ±2π rad",
            ));
        }
    }
    Ok(())
}

/// The principal moments (eigenvalues, ascending) of a symmetric 3×3 matrix, in closed form
/// (the trigonometric solution of its characteristic cubic): no iteration to run away on.
pub fn principal_moments(m: &Matrix3<f64>) -> [f64; 3] {
    let p1 = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
    let mut e = if p1 == 0.0 {
        [m[(0, 0)], m[(1, 1)], m[(2, 2)]]
    } else {
        let q = m.trace() / 3.0;
        let p2 =
            (m[(0, 0)] - q).powi(2) + (m[(1, 1)] - q).powi(2) + (m[(2, 2)] - q).powi(2) + 2.0 * p1;
        let p = (p2 / 6.0).sqrt();
        let b = (m - Matrix3::identity() * q) / p;
        let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
        let phi = r.acos() / 3.0;
        let largest = q + 2.0 * p * phi.cos();
        let smallest = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
        [smallest, 3.0 * q - largest - smallest, largest]
    };
    e.sort_by(f64::total_cmp);
    e
}

/// Checks a link's inertial: mass and tensor finite and within bounds; a massive link's
/// tensor positive definite with principal moments that satisfy the triangle inequalities
/// (I₁ + I₂ ≥ I₃ and its permutations, as every real body's do); a massless link without
/// inertia.
fn check_inertial(file: &str, link: &str, inertial: &urdf_rs::Inertial) -> Result<()> {
    let what = format!("link {link:?} inertial");
    check_pose(file, &format!("{what} origin"), &inertial.origin)?;
    let mass = inertial.mass.value;
    if !(mass.is_finite() && (0.0..=bounds::MAX_MASS_KG).contains(&mass)) {
        return Err(Error::invalid(
            file,
            format!("{what} mass"),
            shown(mass),
            format!(
                "must be a finite mass within [0, {}] kg",
                shown(bounds::MAX_MASS_KG)
            ),
        ));
    }
    let i = &inertial.inertia;
    let entries = [
        ("ixx", i.ixx),
        ("ixy", i.ixy),
        ("ixz", i.ixz),
        ("iyy", i.iyy),
        ("iyz", i.iyz),
        ("izz", i.izz),
    ];
    for (field, v) in entries {
        if !(v.is_finite() && v.abs() <= bounds::MAX_INERTIA_KGM2) {
            return Err(Error::invalid(
                file,
                format!("link {link:?} inertia {field}"),
                shown(v),
                format!(
                    "must be finite and within ±{} kg·m²",
                    shown(bounds::MAX_INERTIA_KGM2)
                ),
            ));
        }
    }
    let tensor = Matrix3::new(
        i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
    );
    if mass == 0.0 {
        if let Some((field, v)) = entries.iter().find(|(_, v)| *v != 0.0) {
            return Err(Error::invalid(
                file,
                format!("link {link:?} inertia {field}"),
                shown(*v),
                "a massless link has no inertia",
            ));
        }
        return Ok(());
    }
    let [a, b, c] = principal_moments(&tensor);
    let moments = format!("principal moments {a:.5e}, {b:.5e}, {c:.5e} kg·m²");
    // The entry to blame: the largest off-diagonal if any, else the smallest diagonal.
    let blame = entries
        .iter()
        .filter(|(f, _)| matches!(*f, "ixy" | "ixz" | "iyz"))
        .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
        .filter(|(_, v)| *v != 0.0)
        .or_else(|| {
            entries
                .iter()
                .filter(|(f, _)| matches!(*f, "ixx" | "iyy" | "izz"))
                .min_by(|x, y| x.1.total_cmp(&y.1))
        })
        .copied()
        .expect("six entries");
    if a <= 0.0 {
        return Err(Error::invalid(
            file,
            format!("link {link:?} inertia {}", blame.0),
            shown(blame.1),
            format!(
                "makes the tensor {} ({moments})",
                if a < 0.0 { "indefinite" } else { "singular" }
            ),
        ));
    }
    if a + b < c * (1.0 - bounds::TRIANGLE_SLACK) {
        let largest = entries
            .iter()
            .filter(|(f, _)| matches!(*f, "ixx" | "iyy" | "izz"))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .copied()
            .expect("three diagonals");
        return Err(Error::invalid(
            file,
            format!("link {link:?} inertia {}", largest.0),
            shown(largest.1),
            format!(
                "breaks the triangle inequality I1 + I2 >= I3 that every body's principal moments meet ({moments})"
            ),
        ));
    }
    Ok(())
}

fn pose_to_isometry(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, yw] = p.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, pi, yw),
    )
}

impl Mechanism {
    /// Reads a URDF document; `file` names it in errors.
    pub fn from_urdf(file: &str, text: &str) -> Result<Mechanism> {
        let urdf_error = |message: String| Error::Urdf {
            file: file.to_string(),
            message,
        };
        let robot = urdf_rs::read_from_string(text)
            .map_err(|e| urdf_error(format!("not a valid URDF: {}", one_line(&e.to_string()))))?;

        let mut index = HashMap::new();
        let mut links = Vec::with_capacity(robot.links.len());
        for l in &robot.links {
            if index.insert(l.name.clone(), links.len()).is_some() {
                return Err(urdf_error(format!("link {:?} is defined twice", l.name)));
            }
            let inertial = &l.inertial;
            check_inertial(file, &l.name, inertial)?;
            let i = &inertial.inertia;
            let tensor = Matrix3::new(
                i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
            );
            let frame = pose_to_isometry(&inertial.origin);
            let rot = frame.rotation.to_rotation_matrix();
            let mass = inertial.mass.value;
            for v in &l.visual {
                check_pose(file, &format!("link {:?} visual origin", l.name), &v.origin)?;
            }
            let meshes = l
                .visual
                .iter()
                .filter_map(|v| match &v.geometry {
                    urdf_rs::Geometry::Mesh { filename, .. } => {
                        Some((filename.clone(), pose_to_isometry(&v.origin)))
                    }
                    _ => None,
                })
                .collect();
            links.push(Link {
                name: l.name.clone(),
                mass_kg: mass,
                com_m: frame.translation.vector,
                inertia_kgm2: rot.matrix() * tensor * rot.matrix().transpose(),
                parent_joint: None,
                meshes,
            });
        }

        let mut joints = Vec::with_capacity(robot.joints.len());
        for j in &robot.joints {
            let find = |name: &str| {
                index.get(name).copied().ok_or_else(|| {
                    urdf_error(format!("joint {:?} names unknown link {name:?}", j.name))
                })
            };
            let parent = find(&j.parent.link)?;
            let child = find(&j.child.link)?;
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => JointKind::Fixed,
                urdf_rs::JointType::Revolute => JointKind::Revolute,
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                ref other => {
                    return Err(urdf_error(format!(
                        "joint {:?} has type {other:?}; the gangway uses fixed, revolute and prismatic joints",
                        j.name
                    )))
                }
            };
            check_pose(file, &format!("joint {:?} origin", j.name), &j.origin)?;
            let axis = Vector3::from(j.axis.xyz.0);
            if axis.iter().any(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    file,
                    format!("joint {:?} axis", j.name),
                    format!("{:?}", j.axis.xyz.0),
                    "must be finite",
                ));
            }
            let axis = Unit::try_new(axis, 1e-12)
                .ok_or_else(|| urdf_error(format!("joint {:?} has a zero axis", j.name)))?;
            let (lower, upper) = (j.limit.lower, j.limit.upper);
            let reach = match kind {
                JointKind::Prismatic => bounds::MAX_COORDINATE_M,
                _ => bounds::MAX_ANGLE_RAD,
            };
            if kind != JointKind::Fixed
                && !(lower.is_finite()
                    && upper.is_finite()
                    && lower < upper
                    && lower.abs() <= reach
                    && upper.abs() <= reach)
            {
                return Err(Error::invalid(
                    file,
                    format!("joint {} limit", j.name),
                    format!("[{lower}, {upper}]"),
                    format!("lower must be below upper, both finite and within ±{reach}"),
                ));
            }
            if links[child].parent_joint.is_some() {
                return Err(urdf_error(format!(
                    "link {:?} has two parents",
                    j.child.link
                )));
            }
            links[child].parent_joint = Some(joints.len());
            joints.push(Joint {
                name: j.name.clone(),
                kind,
                parent,
                child,
                origin: pose_to_isometry(&j.origin),
                axis,
                lower,
                upper,
            });
        }

        let roots: Vec<usize> = (0..links.len())
            .filter(|&i| links[i].parent_joint.is_none())
            .collect();
        let root = match roots.as_slice() {
            [r] => *r,
            _ => {
                return Err(urdf_error(format!(
                    "needs exactly one root link, found {}",
                    roots.len()
                )))
            }
        };
        if links[root].mass_kg <= 0.0 {
            return Err(urdf_error(format!(
                "root link {:?} needs an <inertial> with a positive mass",
                links[root].name
            )));
        }
        let mut order = vec![root];
        let mut k = 0;
        while k < order.len() {
            let parent = order[k];
            order.extend(
                joints
                    .iter()
                    .filter(|j| j.parent == parent)
                    .map(|j| j.child),
            );
            k += 1;
        }
        if order.len() != links.len() {
            return Err(urdf_error("the links do not form one tree".to_string()));
        }

        let mut actuated = [0; 3];
        for (slot, (name, kind)) in actuated.iter_mut().zip(ACTUATED_JOINTS.iter().zip([
            JointKind::Revolute,
            JointKind::Revolute,
            JointKind::Prismatic,
        ])) {
            let j = joints
                .iter()
                .position(|j| j.name == *name)
                .ok_or_else(|| urdf_error(format!("has no joint named {name:?}")))?;
            if joints[j].kind != kind {
                return Err(urdf_error(format!("joint {name:?} must be {kind:?}")));
            }
            *slot = j;
        }
        // The chain the gangway is: slew, then luff on what the slew turns, then the
        // telescope on the boom; each carries a body with mass.
        for pair in actuated.windows(2) {
            let (outer, inner) = (&joints[pair[0]], &joints[pair[1]]);
            if inner.parent != outer.child {
                return Err(urdf_error(format!(
                    "joint {:?} must hang on {:?}, the link joint {:?} moves (it hangs on {:?})",
                    inner.name, links[outer.child].name, outer.name, links[inner.parent].name
                )));
            }
        }
        for &j in &actuated {
            let body = &links[joints[j].child];
            if body.mass_kg <= 0.0 {
                return Err(Error::invalid(
                    file,
                    format!("link {:?} inertial mass", body.name),
                    body.mass_kg,
                    format!(
                        "joint {:?} moves it: it needs a positive mass",
                        joints[j].name
                    ),
                ));
            }
        }

        Ok(Mechanism {
            links,
            joints,
            root,
            order,
            actuated,
            file: file.to_string(),
        })
    }

    pub fn link_index(&self, name: &str) -> Result<usize> {
        self.links
            .iter()
            .position(|l| l.name == name)
            .ok_or_else(|| Error::Urdf {
                file: self.file.clone(),
                message: format!("has no link named {name:?}"),
            })
    }

    /// The actuated joint for coordinate `i` (0 slew, 1 luff, 2 telescope).
    pub fn actuated_joint(&self, i: usize) -> &Joint {
        &self.joints[self.actuated[i]]
    }

    /// Position of joint `j` in `q` (0 for fixed joints).
    fn joint_value(&self, j: usize, q: &JointPositions) -> f64 {
        let q = q.as_vector();
        self.actuated
            .iter()
            .position(|&a| a == j)
            .map_or(0.0, |i| q[i])
    }

    /// The motion a joint adds on top of its origin at position `value`.
    fn joint_motion(joint: &Joint, value: f64) -> Isometry3<f64> {
        match joint.kind {
            JointKind::Fixed => Isometry3::identity(),
            JointKind::Revolute => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&joint.axis, value),
            ),
            JointKind::Prismatic => Isometry3::from_parts(
                Translation3::from(joint.axis.into_inner() * value),
                UnitQuaternion::identity(),
            ),
        }
    }

    /// Every link's frame in the root frame at joint positions `q`.
    pub fn link_poses(&self, q: &JointPositions) -> Vec<Isometry3<f64>> {
        let mut poses = vec![Isometry3::identity(); self.links.len()];
        for &l in &self.order[1..] {
            let j = self.links[l]
                .parent_joint
                .expect("non-root links have a parent joint");
            let joint = &self.joints[j];
            poses[l] = poses[joint.parent]
                * joint.origin
                * Self::joint_motion(joint, self.joint_value(j, q));
        }
        poses
    }

    /// Frame of joint `j` (before its own motion) in the root frame, given the link poses.
    pub fn joint_frame(&self, j: usize, poses: &[Isometry3<f64>]) -> Isometry3<f64> {
        poses[self.joints[j].parent] * self.joints[j].origin
    }

    /// Is joint `j` on the path from the root to link `l`?
    pub fn joint_moves_link(&self, j: usize, mut l: usize) -> bool {
        while let Some(pj) = self.links[l].parent_joint {
            if pj == j {
                return true;
            }
            l = self.joints[pj].parent;
        }
        false
    }

    /// Pose of `link` in the gangway frame (DH frame 0: the slew joint's frame before its
    /// motion, at the slew bearing centre, fixed to the tower) at joint positions `q`.
    pub fn pose_in_gangway_frame(&self, link: usize, q: &JointPositions) -> Isometry3<f64> {
        let poses = self.link_poses(q);
        self.joint_frame(self.actuated[0], &poses).inverse() * poses[link]
    }

    /// Checks that `q` is within the URDF limits. `arguments` names each coordinate as the
    /// user gave it, with the factor from SI to the user's unit, so errors speak the user's
    /// language: `--luff-deg = 20: outside the luff joint's limits [-15, 15]`.
    pub fn check_limits(&self, q: &JointPositions, arguments: [(&str, f64); 3]) -> Result<()> {
        let values = q.as_vector();
        for (i, (arg, per_si)) in arguments.iter().enumerate() {
            let joint = self.actuated_joint(i);
            let shown = values[i] * per_si;
            if !values[i].is_finite() {
                return Err(Error::argument(*arg, shown, "must be a finite number"));
            }
            if values[i] < joint.lower - 1e-12 || values[i] > joint.upper + 1e-12 {
                return Err(Error::argument(
                    *arg,
                    round6(shown),
                    format!(
                        "outside the {} joint's limits [{}, {}] ({})",
                        joint.name,
                        round6(joint.lower * per_si),
                        round6(joint.upper * per_si),
                        self.file
                    ),
                ));
            }
        }
        Ok(())
    }
}

fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}
