//! The composite-rigid-body mass matrix and the gravity load against independent values:
//! kinetic energy from finite-differenced body motion, potential energy derivatives, and
//! hand calculations from Tables 3.1 and 3.2.

mod common;

use common::{assert_rel, joint_grid};
use gangway::model::joint_space_dynamics::{gravity_load, mass_matrix, vessel_gravity};
use gangway::studies::inertia_report::inertia_report;
use gangway::{JointPositions, Model};
use nalgebra::{Point3, Vector3};

const G: f64 = 9.81;

/// Kinetic energy at q with joint rates qdot, from body velocities obtained by
/// central differences of the URDF link poses (no motion subspaces involved).
fn kinetic_energy(model: &Model, q: &JointPositions, qdot: &Vector3<f64>) -> f64 {
    let h = 1e-6;
    let m = &model.mechanism;
    let plus = m.link_poses(&JointPositions::from_vector(&(q.as_vector() + h * qdot)));
    let minus = m.link_poses(&JointPositions::from_vector(&(q.as_vector() - h * qdot)));
    let here = m.link_poses(q);
    let mut t = 0.0;
    for (l, link) in m.links.iter().enumerate() {
        let c = |pose: &nalgebra::Isometry3<f64>| (pose * Point3::from(link.com_m)).coords;
        let v = (c(&plus[l]) - c(&minus[l])) / (2.0 * h);
        let omega = (plus[l].rotation * minus[l].rotation.inverse()).scaled_axis() / (2.0 * h);
        let r = here[l].rotation.to_rotation_matrix();
        let inertia = r.matrix() * link.inertia_kgm2 * r.matrix().transpose();
        t += 0.5 * link.mass_kg * v.norm_squared() + 0.5 * omega.dot(&(inertia * omega));
    }
    t
}

#[test]
fn mass_matrix_equals_kinetic_energy_of_finite_differenced_motion() {
    let model = common::model();
    for q in joint_grid(&model, 4) {
        let mm = mass_matrix(&model.mechanism, &q);
        let e = |i: usize| Vector3::ith(i, 1.0);
        for i in 0..3 {
            let ti = kinetic_energy(&model, &q, &e(i));
            // Central differences at h = 1e-6: O(h²) and ε/h round-off, 4e-9 measured.
            assert_rel("M_ii", mm[(i, i)], 2.0 * ti, 1e-6);
            for j in (i + 1)..3 {
                let tij = kinetic_energy(&model, &q, &(e(i) + e(j)));
                let tj = kinetic_energy(&model, &q, &e(j));
                // Polarization: M_ij = T(e_i + e_j) − T(e_i) − T(e_j), scaled to the diagonal.
                let scale = (mm[(i, i)] * mm[(j, j)]).sqrt();
                assert!(
                    (mm[(i, j)] - (tij - ti - tj)).abs() < 1e-6 * scale,
                    "M[{i}][{j}] at {q:?}"
                );
            }
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let model = common::model();
    for q in joint_grid(&model, 5) {
        let mm = mass_matrix(&model.mechanism, &q);
        assert_eq!(mm, mm.transpose());
        assert!(mm.cholesky().is_some(), "{q:?}");
    }
}

#[test]
fn telescope_mass_matrix_term_equals_its_mass() {
    let model = common::model();
    for q in joint_grid(&model, 4) {
        // Table 3.1: m_telescope = 2911 kg, whatever the pose: round-off.
        assert_rel(
            "M_tt",
            mass_matrix(&model.mechanism, &q)[(2, 2)],
            2911.0,
            1e-12,
        );
    }
}

/// Potential energy V = −Σ m g·c at q, from the URDF link poses.
fn potential_energy(model: &Model, q: &JointPositions, g: &Vector3<f64>) -> f64 {
    let m = &model.mechanism;
    let poses = m.link_poses(q);
    m.links
        .iter()
        .enumerate()
        .map(|(l, link)| -link.mass_kg * g.dot(&(poses[l] * Point3::from(link.com_m)).coords))
        .sum()
}

#[test]
fn gravity_load_equals_the_derivative_of_potential_energy() {
    let model = common::model();
    let h = 1e-6;
    for (heel, trim) in [(0.0, 0.0), (5.0f64, 0.0), (-3.0, 2.0f64)] {
        let g = vessel_gravity(heel.to_radians(), trim.to_radians(), G);
        for q in joint_grid(&model, 4) {
            let tau = gravity_load(&model.mechanism, &q, &g);
            for i in 0..3 {
                let mut dq = Vector3::zeros();
                dq[i] = h;
                let vp = potential_energy(
                    &model,
                    &JointPositions::from_vector(&(q.as_vector() + dq)),
                    &g,
                );
                let vm = potential_energy(
                    &model,
                    &JointPositions::from_vector(&(q.as_vector() - dq)),
                    &g,
                );
                // Per component: the central difference's truncation is O(h²) (1e-12
                // relative) and its round-off ε V/h ≈ 2e-16 · 2e6 J / 1e-6 = 4e-4 N or N·m,
                // so 1e-6 of the component plus 0.01 N(·m).
                let fd = (vp - vm) / (2.0 * h);
                assert!(
                    (tau[i] - fd).abs() <= 1e-6 * tau[i].abs() + 0.01,
                    "tau[{i}] at {q:?}: {} vs {fd}",
                    tau[i]
                );
            }
        }
    }
}

#[test]
fn parked_luff_gravity_torque_matches_hand_calculation() {
    let model = common::model();
    let tau = gravity_load(
        &model.mechanism,
        &JointPositions::default(),
        &Vector3::new(0.0, 0.0, -G),
    );
    // g · Σ m x over boom and telescope, levers from the luff pivot (Tables 3.1, 3.2):
    // 9.81 · (4114 · 9.953 + 2911 · (0.2 + 10.852)) = 717 297.5 N·m
    let hand = G * (4114.0 * 9.953 + 2911.0 * (0.2 + 10.852));
    assert_rel("luff torque", tau[1], hand, 1e-12); // the same sum: round-off
    assert_rel("luff torque", tau[1], 717_297.5, 1e-6); // printed to 0.05 N·m: 7e-8
    assert!(tau[0].abs() < 1e-9 && tau[2].abs() < 1e-9);
}

#[test]
fn heel_loads_the_slew_with_weight_times_lever() {
    let model = common::model();
    let heel = 5.0f64.to_radians();
    let tau = gravity_load(
        &model.mechanism,
        &JointPositions::default(),
        &vessel_gravity(heel, 0.0, G),
    );
    // Heel (starboard down) pulls every centre toward −y: slew load g sin(heel) Σ m x, with x
    // from the slew axis: king 0.16, boom 0.04 + 9.953, telescope 0.04 + 0.2 + 10.852 m.
    let hand = G
        * heel.sin()
        * (11999.0 * 0.16 + 4114.0 * (0.04 + 9.953) + 2911.0 * (0.04 + 0.2 + 10.852));
    assert_rel("slew torque", tau[0], hand, 1e-12); // the same sum: round-off
}

#[test]
fn trim_tilts_the_luff_load_by_the_cosine() {
    let model = common::model();
    let q = JointPositions::default();
    let level = gravity_load(&model.mechanism, &q, &vessel_gravity(0.0, 0.0, G));
    // Bow-down trim θ tips the horizontal boom down by θ: the load is g Σ m (x cos θ + z sin θ)
    // with boom-frame (x, z) from the pivot; z: boom 0.089, telescope 0.29 + 0.12.
    let trim = 4.0f64.to_radians();
    let trimmed = gravity_load(&model.mechanism, &q, &vessel_gravity(0.0, trim, G));
    let moment = |x: f64, z: f64, m: f64| m * (x * trim.cos() + z * trim.sin());
    let hand = G * (moment(9.953, 0.089, 4114.0) + moment(0.2 + 10.852, 0.29 + 0.12, 2911.0));
    assert_rel("trimmed luff", trimmed[1], hand, 1e-12); // round-off
                                                         // The level load is the same sum at θ = 0.
    assert_rel(
        "level luff",
        level[1],
        G * (4114.0 * 9.953 + 2911.0 * 11.052),
        1e-12,
    );
}

#[test]
fn hand_model_agrees_with_the_mass_matrix_where_its_assumptions_hold() {
    let model = common::model();
    let r = inertia_report(&model, &JointPositions::default(), 0.0, 0.0).unwrap();
    let d = r.relative_difference;
    assert_eq!(d.telescope_mass, 0.0);
    // The hand model drops the centres' normal offsets (boom 0.089 m, telescope 0.41 m):
    // Σ m z² = 4114·0.089² + 2911·0.41² = 521.9 kg·m² of 1.026e6.
    let dropped = 4114.0 * 0.089f64.powi(2) + 2911.0 * 0.41f64.powi(2);
    // A relative difference times the diagonal: round-off of 1e6 on 522, 1e-12.
    assert_rel("luff", -d.luff_inertia * r.mass_matrix[1][1], dropped, 1e-9);
    // Slew, parked: the hand model keeps each body's own Izz and m x² along the boom, and
    // drops the king's centre offset, the pivot's L2 and the centres' y offsets.
    let (slew_dropped, _) = common::hand_model_dropped_inertias_kgm2(&JointPositions::default());
    assert_rel(
        "slew",
        -d.slew_inertia * r.mass_matrix[0][0],
        slew_dropped,
        1e-9,
    );
}

#[test]
fn hand_model_differs_from_the_mass_matrix_away_from_parked_by_exactly_what_it_drops() {
    // At luff ±15° with the telescope out, where appendix C.4's cos θ against our cos² θ
    // shows: as printed, the principal inertias would add (Izz + Ixx terms)·(c − c²) ≈
    // 9 000 kg·m² at 15°, ten million times this test's tolerance.
    let model = common::model();
    for (theta_deg, d) in [(15.0f64, 10.0), (-15.0, 10.0), (7.0, 4.0)] {
        let q = JointPositions::new(0.3, theta_deg.to_radians(), d);
        let r = inertia_report(&model, &q, 0.0, 0.0).unwrap();
        let (slew, luff) = common::hand_model_dropped_inertias_kgm2(&q);
        let m = r.mass_matrix;
        assert_rel(
            &format!("slew at {theta_deg} deg"),
            m[0][0] - r.equivalent.slew_inertia_kgm2,
            slew,
            1e-9,
        );
        assert_rel(
            &format!("luff at {theta_deg} deg"),
            m[1][1] - r.equivalent.luff_inertia_kgm2,
            luff,
            1e-9,
        );
    }
}
