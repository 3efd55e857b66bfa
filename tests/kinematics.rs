//! Kinematics (eq. 2.2-2.28) against independent values: the DH matrix product, the URDF
//! chain, finite differences, and the analytic determinant.

mod common;

use common::{assert_rel, joint_grid};
use gangway::model::kinematics::{cartesian_to_cylindrical, cylindrical_to_cartesian};
use gangway::JointPositions;
use nalgebra::{Point3, Vector3};

#[test]
fn closed_form_fk_equals_the_dh_matrix_product() {
    let model = common::model();
    let dh = model.dh();
    for q in joint_grid(&model, 9) {
        let t = dh.tip_transform(&q);
        let product = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
        assert!((dh.tip_position(&q) - product).norm() < 1e-12, "{q:?}");
    }
}

#[test]
fn fk_equals_the_urdf_joint_chain() {
    let model = common::model();
    let dh = model.dh();
    let m = &model.mechanism;
    let tip = m.link_index("tip").unwrap();
    for q in joint_grid(&model, 11) {
        let urdf_tip = m.pose_in_gangway_frame(tip, &q) * Point3::origin();
        assert!(
            (dh.tip_position(&q) - urdf_tip.coords).norm() < 1e-12,
            "{q:?}"
        );
        // The tip frame's x is the boom direction in both.
        let t = dh.tip_transform(&q);
        let dh_x = Vector3::new(t[(0, 0)], t[(1, 0)], t[(2, 0)]);
        let urdf_x = m.pose_in_gangway_frame(tip, &q).rotation * Vector3::x();
        assert!((dh_x - urdf_x).norm() < 1e-12);
    }
}

#[test]
fn parked_tip_is_at_the_table_2_1_lengths() {
    let dh = common::model().dh();
    let p = dh.tip_position(&JointPositions::default());
    // (L2 + L3, 0, L1 + L4) = (0.040 + 19.960, 0, 2.187 + 0.290)
    assert!((p - Vector3::new(20.0, 0.0, 2.477)).norm() < 1e-12);
    // A positive boom angle lifts the tip.
    assert!(dh.tip_position(&JointPositions::new(0.0, 0.1, 0.0)).z > p.z);
}

#[test]
fn ik_inverts_fk_over_the_whole_joint_range() {
    let model = common::model();
    let dh = model.dh();
    let mut worst: f64 = 0.0;
    for q in joint_grid(&model, 21) {
        let back = dh.inverse(&dh.tip_position(&q)).unwrap();
        worst = worst.max((back.as_vector() - q.as_vector()).amax());
    }
    // IK by closed forms: round-off near the workspace's edge, 1e-10.
    assert!(worst < 1e-10, "worst joint error {worst:e}");
}

#[test]
fn jacobian_equals_finite_differences_of_fk() {
    let model = common::model();
    let dh = model.dh();
    let h = 1e-6;
    for q in joint_grid(&model, 7) {
        let j = dh.jacobian(&q);
        for k in 0..3 {
            let mut dq = Vector3::zeros();
            dq[k] = h;
            let plus = dh.tip_position(&JointPositions::from_vector(&(q.as_vector() + dq)));
            let minus = dh.tip_position(&JointPositions::from_vector(&(q.as_vector() - dq)));
            // Central difference: truncation O(h²) and round-off ε·20 m/h, both < 1e-7.
            let fd = (plus - minus) / (2.0 * h);
            assert!(
                (fd - j.column(k)).norm() < 1e-7,
                "column {k} at {q:?}: {fd} vs {}",
                j.column(k)
            );
        }
    }
}

#[test]
fn inverse_jacobian_maps_tip_velocity_back_and_its_determinant_is_analytic() {
    let model = common::model();
    let dh = model.dh();
    let xdot = Vector3::new(0.3, -1.2, 0.7);
    for q in joint_grid(&model, 5) {
        let qdot = dh.joint_velocity(&q, &xdot).unwrap();
        assert!((dh.jacobian(&q) * qdot - xdot).norm() < 1e-12);
        // det J = r (L3 + d), r the tip's radius from the slew axis: round-off.
        let r = dh.tip_position(&q).xy().norm();
        assert_rel(
            "det J",
            dh.jacobian(&q).determinant(),
            r * (dh.l3_m + q.telescope_extension_m),
            1e-12,
        );
    }
}

#[test]
fn singular_jacobian_is_refused() {
    let dh = common::model().dh();
    // Telescope retracted back to the pivot: L3 + d = 0.
    let q = JointPositions::new(0.0, 0.0, -dh.l3_m);
    let e = dh.joint_velocity(&q, &Vector3::x()).unwrap_err();
    assert!(e.to_string().contains("singular"), "{e}");
}

#[test]
fn unreachable_points_are_refused_by_ik() {
    let dh = common::model().dh();
    assert!(
        dh.inverse(&Vector3::new(0.0, 0.0, 5.0)).is_err(),
        "on the slew axis"
    );
    assert!(
        dh.inverse(&Vector3::new(dh.l2_m + 0.1, 0.0, dh.l1_m))
            .is_err(),
        "within L4 of the pivot"
    );
}

#[test]
fn cylindrical_coordinates_round_trip_and_match_hand_values() {
    let c = cartesian_to_cylindrical(&Vector3::new(3.0, 4.0, -2.0));
    assert_eq!(c.x, 5.0);
    assert_rel("phi", c.y, (4.0f64).atan2(3.0), 1e-15); // one atan2 either way
    assert_eq!(c.z, -2.0);
    for p in [
        Vector3::new(20.0, -3.0, 2.4),
        Vector3::new(-1.0, -7.0, 0.0),
        Vector3::new(0.5, 9.0, 30.0),
    ] {
        let back = cylindrical_to_cartesian(&cartesian_to_cylindrical(&p));
        assert!((back - p).norm() < 1e-12);
    }
}
