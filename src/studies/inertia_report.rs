//! `gangway inertia`: the multibody mass matrix and gravity load at a pose, beside the
//! spec's hand-written equivalent inertias (the first half of the cross-check).

use serde::Serialize;

use crate::base::error::Result;
use crate::model::equivalent_inertia::{EquivalentInertias, HandModel};
use crate::model::joint_space_dynamics::{
    gravity_load, mass_matrix, vessel_gravity, STANDARD_GRAVITY_M_S2,
};
use crate::model::joints::JointPositions;
use crate::model::Model;

/// The pose, as given.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Pose {
    pub slew_deg: f64,
    pub luff_deg: f64,
    pub telescope_m: f64,
    pub heel_deg: f64,
    pub trim_deg: f64,
}

/// (hand model − mass matrix) / mass matrix, per term.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RelativeDifference {
    /// Against M[slew, slew].
    pub slew_inertia: f64,
    /// Against M[luff, luff].
    pub luff_inertia: f64,
    /// Against M[luff, luff] / (dl/dθ)².
    pub luff_cylinder_mass: f64,
    /// Against M[telescope, telescope].
    pub telescope_mass: f64,
}

/// The whole report.
#[derive(Debug, Clone, Serialize)]
pub struct InertiaReport {
    pub pose: Pose,
    /// Joint-space mass matrix, order slew, luff, telescope (kg·m², kg·m, kg).
    pub mass_matrix: [[f64; 3]; 3],
    /// Joint loads that hold the pose against gravity (N·m, N·m, N).
    pub gravity_load: [f64; 3],
    /// The spec's hand-written model at the same pose (appendix C.4).
    pub equivalent: EquivalentInertias,
    pub relative_difference: RelativeDifference,
}

/// Builds the report at `q` with the vessel heeled and trimmed (radians).
pub fn inertia_report(
    model: &Model,
    q: &JointPositions,
    heel_rad: f64,
    trim_rad: f64,
) -> Result<InertiaReport> {
    let mech = &model.mechanism;
    let m = mass_matrix(mech, q);
    let g = vessel_gravity(heel_rad, trim_rad, STANDARD_GRAVITY_M_S2);
    let tau = gravity_load(mech, q, &g);
    let luff = model.luff_geometry();
    let hand =
        HandModel::from_mechanism(mech)?.at(q, &luff, model.params.telescope_drum_radius_m());
    let rel = |hand: f64, multibody: f64| (hand - multibody) / multibody;
    let cylinder_mass = luff.equivalent_mass(m[(1, 1)], q.luff_angle_rad);
    Ok(InertiaReport {
        pose: Pose {
            slew_deg: q.slew_angle_rad.to_degrees(),
            luff_deg: q.luff_angle_rad.to_degrees(),
            telescope_m: q.telescope_extension_m,
            heel_deg: heel_rad.to_degrees(),
            trim_deg: trim_rad.to_degrees(),
        },
        mass_matrix: m.transpose().into(),
        gravity_load: tau.into(),
        equivalent: hand,
        relative_difference: RelativeDifference {
            slew_inertia: rel(hand.slew_inertia_kgm2, m[(0, 0)]),
            luff_inertia: rel(hand.luff_inertia_kgm2, m[(1, 1)]),
            luff_cylinder_mass: rel(hand.luff_cylinder_mass_kg, cylinder_mass),
            telescope_mass: rel(hand.telescope_mass_kg, m[(2, 2)]),
        },
    })
}
