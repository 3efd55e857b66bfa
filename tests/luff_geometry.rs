//! The luff cylinder (eq. 2.29-2.32, 2.44) against the hand values of section 2.1.1,
//! the URDF's anchor frames, and virtual work.

mod common;

use common::assert_rel;
use gangway::JointPositions;
use nalgebra::Point3;

/// Anchor-to-anchor distance from the URDF's two anchor frames: a path independent of
/// eq. 2.29.
fn urdf_cylinder_length(model: &gangway::Model, luff_rad: f64) -> f64 {
    let m = &model.mechanism;
    let q = JointPositions::new(0.0, luff_rad, 0.0);
    let poses = m.link_poses(&q);
    let king = poses[m.link_index("luff_cylinder_king_anchor").unwrap()] * Point3::origin();
    let boom = poses[m.link_index("luff_cylinder_boom_anchor").unwrap()] * Point3::origin();
    (boom - king).norm()
}

#[test]
fn arms_and_parked_length_match_the_cosine_rule_hand_value() {
    let luff = common::model().luff_geometry();
    // Section 2.1.1: a = 2126.95 mm, b = 3651.34 mm, to 0.005 mm: 5e-6 relative at most.
    assert_rel("a", luff.a_m, 2.12695, 5e-6);
    assert_rel("b", luff.b_m, 3.65134, 5e-6);
    let (a, b) = (2.12695, 3.65134);
    let alpha =
        std::f64::consts::FRAC_PI_2 - (1060.0f64 / 1844.0).atan() - (215.0f64 / 3645.0).atan();
    let hand = (a * a + b * b - 2.0 * a * b * alpha.cos()).sqrt();
    // From a and b to six figures: 1e-5.
    assert_rel("l_cyl(0)", luff.length(0.0), hand, 1e-5);
}

#[test]
fn cylinder_length_equals_the_urdf_anchor_distance_over_the_luff_range() {
    let model = common::model();
    let luff = model.luff_geometry();
    // Two exact constructions of one length: round-off.
    for k in -15..=15 {
        let theta = (k as f64).to_radians();
        assert_rel(
            "length",
            luff.length(theta),
            urdf_cylinder_length(&model, theta),
            1e-12,
        );
    }
}

#[test]
fn cylinder_speed_equals_the_derivative_of_its_length() {
    let model = common::model();
    let luff = model.luff_geometry();
    let h = 1e-6;
    for k in -15..=15 {
        let theta = (k as f64).to_radians();
        let fd = (urdf_cylinder_length(&model, theta + h)
            - urdf_cylinder_length(&model, theta - h))
            / (2.0 * h);
        // eq. 2.30 at θ̇ = 0.1 rad/s; central difference at h = 1e-6 rad: round-off
        // ε l / h ≈ 1e-9 relative, truncation h² ≈ 1e-12; 1e-7 leaves room for both.
        assert_rel("v_cyl", luff.speed(theta, 0.1), 0.1 * fd, 1e-7);
    }
}

#[test]
fn force_torque_relation_equals_virtual_work() {
    let model = common::model();
    let luff = model.luff_geometry();
    let h = 1e-6;
    for k in -15..=15 {
        let theta = (k as f64).to_radians();
        let dl_dtheta = (urdf_cylinder_length(&model, theta + h)
            - urdf_cylinder_length(&model, theta - h))
            / (2.0 * h);
        let force = 337_000.0;
        // Virtual work: T δθ = F δl, δl by the central difference above (1e-7).
        assert_rel(
            "torque",
            luff.torque_from_force(force, theta),
            force * dl_dtheta,
            1e-7,
        );
        assert_rel(
            "force",
            luff.force_from_torque(force * dl_dtheta, theta),
            force,
            1e-7,
        );
    }
}

#[test]
fn angle_from_length_inverts_eq_2_29() {
    let luff = common::model().luff_geometry();
    for k in -15..=15 {
        let theta = (k as f64).to_radians();
        // Inverse of the cosine rule: round-off (exact at θ = 0).
        assert_rel(
            "theta",
            luff.angle_from_length(luff.length(theta)).unwrap(),
            theta,
            1e-12,
        );
    }
    assert!(luff.angle_from_length(10.0).is_err());
}

#[test]
fn equivalent_mass_conserves_kinetic_energy() {
    let model = common::model();
    let luff = model.luff_geometry();
    let (j, omega, h) = (1.9e6, 0.05, 1e-6);
    for k in [-15, -5, 0, 7, 15] {
        let theta = (k as f64).to_radians();
        let v = omega
            * (urdf_cylinder_length(&model, theta + h) - urdf_cylinder_length(&model, theta - h))
            / (2.0 * h);
        // v by the central difference (1e-7, as above).
        // eq. 2.42: ½ M v² = ½ J ω²
        assert_rel(
            "M_eq",
            luff.equivalent_mass(j, theta),
            j * omega * omega / (v * v),
            1e-7,
        );
    }
}

#[test]
fn cylinder_stays_within_its_stroke_over_the_luff_range() {
    let model = common::model();
    let luff = model.luff_geometry();
    let cyl = &model.params.luffing.cylinder;
    for k in -15..=15 {
        let stroke = luff.length((k as f64).to_radians()) - cyl.retracted_length_m;
        assert!(
            stroke > 0.0 && stroke < cyl.stroke_m,
            "{k} deg: stroke {stroke} m"
        );
    }
}
