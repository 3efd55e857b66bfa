//! The multibody on a rotating vessel: the joint accelerations rapier gives under the
//! moving frame's Euler, centrifugal and Coriolis loads equal M⁻¹ Q, with Q from virtual
//! work over the link poses (finite differences of the URDF chain) and M from the CRBA:
//! a path that shares nothing with the plant's body forces but the formulas' physics.

mod common;

use gangway::model::joint_space_dynamics::mass_matrix;
use gangway::sim::plant::multibody::MultibodyPlant;
use gangway::sim::plant::{ActuatorEfforts, Plant};
use gangway::sim::vessel_motion::VesselState;
use gangway::{JointPositions, Model};
use hydraulics::ActuatorLoad;
use nalgebra::{Matrix3, Point3, UnitQuaternion, Vector3};

/// A vessel at the origin, level, with the given body rates (vessel frame).
fn vessel(w: Vector3<f64>, alpha: Vector3<f64>) -> VesselState {
    VesselState {
        position_m: Vector3::zeros(),
        attitude: UnitQuaternion::identity(),
        velocity_m_s: Vector3::zeros(),
        acceleration_m_s2: Vector3::zeros(),
        angular_velocity_rad_s: w,
        angular_acceleration_rad_s2: alpha,
        dofs: [0.0; 6],
    }
}

fn efforts(telescope_n: f64) -> ActuatorEfforts {
    let load = |effort: f64| ActuatorLoad {
        pressure_effort: effort,
        coulomb_friction: 0.0,
        friction_velocity: 1e-3,
        viscous_friction: 0.0,
    };
    ActuatorEfforts {
        slew: load(0.0),
        luff: load(0.0),
        telescope: load(telescope_n),
    }
}

/// The generalized force of the moving frame's inertial loads on bodies moving at joint
/// rates `qd` relative to the vessel: per body of mass m and inertia I at r moving at v and
/// turning at ω_r, F = m (−α × r − ω × (ω × r) − 2 ω × v) and the torque from Euler's
/// equations for a body turning at ω + ω_r, projected by the finite-differenced Jacobians of
/// the link poses.
fn fictitious_load(
    model: &Model,
    q: &JointPositions,
    qd: &Vector3<f64>,
    w: &Vector3<f64>,
    alpha: &Vector3<f64>,
) -> Vector3<f64> {
    let mech = &model.mechanism;
    let h = 1e-6;
    let shifted = |j: usize, s: f64| {
        let mut v = q.as_vector();
        v[j] += s * h;
        mech.link_poses(&JointPositions::from_vector(&v))
    };
    let here = mech.link_poses(q);
    let ups: Vec<_> = (0..3).map(|j| shifted(j, 1.0)).collect();
    let downs: Vec<_> = (0..3).map(|j| shifted(j, -1.0)).collect();
    let mut load = Vector3::zeros();
    for (l, link) in mech.links.iter().enumerate() {
        if link.mass_kg == 0.0 || !(0..3).any(|j| mech.joint_moves_link(mech.actuated[j], l)) {
            continue;
        }
        let com = |p: &nalgebra::Isometry3<f64>| (p * Point3::from(link.com_m)).coords;
        let jv: [Vector3<f64>; 3] =
            std::array::from_fn(|j| (com(&ups[j][l]) - com(&downs[j][l])) / (2.0 * h));
        let jw: [Vector3<f64>; 3] = std::array::from_fn(|j| {
            (ups[j][l].rotation * downs[j][l].rotation.inverse()).scaled_axis() / (2.0 * h)
        });
        let r = com(&here[l]);
        let v: Vector3<f64> = (0..3).map(|j| jv[j] * qd[j]).sum();
        let wr: Vector3<f64> = (0..3).map(|j| jw[j] * qd[j]).sum();
        let rot = here[l].rotation.to_rotation_matrix();
        let inertia: Matrix3<f64> = rot.matrix() * link.inertia_kgm2 * rot.matrix().transpose();
        let force = link.mass_kg * (-alpha.cross(&r) - w.cross(&w.cross(&r)) - 2.0 * w.cross(&v));
        // The body turns at ω + ω_r: Euler's equations for it, less the relative part
        // −ω_r × I ω_r that the multibody itself carries.
        let torque = -inertia * alpha
            - w.cross(&(inertia * w))
            - inertia * w.cross(&wr)
            - w.cross(&(inertia * wr))
            - wr.cross(&(inertia * w));
        for j in 0..3 {
            load[j] += jv[j].dot(&force) + jw[j].dot(&torque);
        }
    }
    load
}

/// Joint-velocity change over one step of `dt` on a vessel turning at (w, α), less that of
/// the same step on a still vessel: the moving frame's share, per second.
fn rapier_acceleration(
    model: &Model,
    q: &JointPositions,
    telescope_speed_m_s: f64,
    w: Vector3<f64>,
    alpha: Vector3<f64>,
) -> (Vector3<f64>, gangway::sim::plant::JointState) {
    let still = vessel(Vector3::zeros(), Vector3::zeros());
    let run = |turning: &VesselState| {
        let mut p = MultibodyPlant::new(model, q, 1).unwrap();
        // Mass properties settle in rapier's first step.
        p.step(&efforts(0.0), &Vector3::zeros(), &still, 1e-9);
        // Set the telescope going along the boom, then coast, so that rapier's rigid-body
        // velocities (one step behind its joint velocities) have caught up.
        if telescope_speed_m_s != 0.0 {
            let m = 2911.0 + 1e-9; // Table 3.1; gravity along a level boom is zero
            let steps = 100;
            let force = m * telescope_speed_m_s / (steps as f64 * 1e-3);
            for _ in 0..steps {
                p.step(&efforts(force), &Vector3::zeros(), &still, 1e-3);
            }
            for _ in 0..5 {
                p.step(&efforts(0.0), &Vector3::zeros(), &still, 1e-3);
            }
        }
        let before = p.joints();
        let dt = 1e-4;
        p.step(&efforts(0.0), &Vector3::zeros(), turning, dt);
        let after = p.joints().velocities;
        (
            (Vector3::from(after) - Vector3::from(before.velocities)) / dt,
            before,
        )
    };
    let (turning, state) = run(&vessel(w, alpha));
    let (level, _) = run(&still);
    (turning - level, state)
}

fn check(model: &Model, q: JointPositions, telescope_speed: f64, w: Vector3<f64>, a: Vector3<f64>) {
    let (rapier, state) = rapier_acceleration(model, &q, telescope_speed, w, a);
    let (q, qd) = (state.positions, Vector3::from(state.velocities));
    let load = fictitious_load(model, &q, &qd, &w, &a);
    let expected = mass_matrix(&model.mechanism, &q).try_inverse().unwrap() * load;
    // Equal to the finite differences' 1e-9 and the step's own change of the loads (the
    // bodies move by q̇·dt within it): 1e-5 of the largest component.
    let scale = expected.amax();
    assert!(scale > 0.0);
    for j in 0..3 {
        assert!(
            (rapier[j] - expected[j]).abs() <= 1e-5 * scale,
            "ω {w:?} α {a:?} at {q:?}, joint {j}: rapier {rapier:?} vs {expected:?}"
        );
    }
}

#[test]
fn yaw_acceleration_loads_the_slew_with_the_hand_euler_torque() {
    // The closed form the test's machinery must reproduce first: parked, a yaw acceleration
    // α about the vessel's z axis pushes each centre (X, Y) with −m α ẑ × r; about the slew
    // axis at x = 10 m that is −α [Σ m ((X − 10) X + Y²) + Σ Izz] (Tables 3.1, 3.2; the
    // URDF's mount at x = 10 m, the slew at 24 m up).
    let model = common::model();
    let q = JointPositions::default();
    let alpha = 0.01;
    let bodies = [
        (11999.0, 10.16, 0.319, 20405.0),
        (4114.0, 10.0 + 0.04 + 9.953, 0.048, 157457.0),
        (2911.0, 10.0 + 0.04 + 0.2 + 10.852, 0.0, 106386.0),
    ];
    let hand: f64 = -alpha
        * bodies
            .iter()
            .map(|&(m, x, y, izz)| m * ((x - 10.0) * x + y * y) + izz)
            .sum::<f64>();
    let load = fictitious_load(
        &model,
        &q,
        &Vector3::zeros(),
        &Vector3::zeros(),
        &Vector3::new(0.0, 0.0, alpha),
    );
    assert!(
        (load[0] - hand).abs() <= 1e-6 * hand.abs(),
        "{} vs {hand}",
        load[0]
    );
    check(
        &model,
        q,
        0.0,
        Vector3::zeros(),
        Vector3::new(0.0, 0.0, alpha),
    );
}

#[test]
fn roll_pitch_and_yaw_rates_and_accelerations_give_the_moving_frame_loads() {
    let model = common::model();
    let poses = [
        JointPositions::new(0.4, 0.12, 6.0),
        JointPositions::new(-1.1, -0.2, 2.0),
    ];
    for q in poses {
        for axis in [Vector3::x(), Vector3::y(), Vector3::z()] {
            // Euler alone (at rest, accelerating), centrifugal alone (steady rate), both.
            check(&model, q, 0.0, Vector3::zeros(), 0.02 * axis);
            check(&model, q, 0.0, 0.05 * axis, Vector3::zeros());
            check(&model, q, 0.0, 0.05 * axis, -0.03 * axis);
        }
        check(
            &model,
            q,
            0.0,
            Vector3::new(0.02, -0.03, 0.04),
            Vector3::new(-0.01, 0.02, 0.015),
        );
    }
}

#[test]
fn a_telescope_running_out_on_a_yawing_vessel_feels_the_coriolis_force() {
    // Telescope at 1 m/s along the parked boom, vessel yawing at 0.05 rad/s: the Coriolis
    // force −2 m Ω × v is 2 · 2911 · 0.05 · 1 = 291 N sideways, 11.1 m from the slew axis
    // (3.2 kN·m on the slew), beside the centrifugal pull along the boom.
    let model = common::model();
    let start = JointPositions::new(0.0, 0.0, 3.0);
    let w = Vector3::new(0.0, 0.0, 0.05);
    let (rapier, state) = rapier_acceleration(&model, &start, 1.0, w, Vector3::zeros());
    // Where the push and 0.1 s of falling (nothing holds the boom) left it.
    let (q, qd) = (state.positions, Vector3::from(state.velocities));
    // About 1 m/s: part of the push goes into the falling boom (their coupling M_lt).
    assert!((qd[2] - 1.0).abs() < 0.05, "telescope speed {}", qd[2]);
    let load = fictitious_load(&model, &q, &qd, &w, &Vector3::zeros());
    let centrifugal = fictitious_load(&model, &q, &Vector3::zeros(), &w, &Vector3::zeros());
    let coriolis = load[0] - centrifugal[0];
    // The boom is falling meanwhile (θ, θ̇ of the luff): a centre at (x, z) in the boom
    // frame is x cos θ − z sin θ out from the pivot and moves out at −θ̇ (x sin θ + z cos θ)
    // (boom (9.953, 0.089) m, telescope (0.2 + 10.852 + d, 0.29 + 0.12) m, pivot 0.04 m
    // out from the slew axis); the telescope adds ḋ cos θ.
    let (s, c) = q.luff_angle_rad.sin_cos();
    let d = q.telescope_extension_m;
    let arm = |x: f64, z: f64| 0.04 + x * c - z * s;
    let out = |x: f64, z: f64| -qd[1] * (x * s + z * c);
    let (tx, tz) = (0.2 + 10.852 + d, 0.41);
    let hand = -2.0
        * w.z
        * (2911.0 * (qd[2] * c + out(tx, tz)) * arm(tx, tz)
            + 4114.0 * out(9.953, 0.089) * arm(9.953, 0.089));
    // The hand value is the centres' translation only: the bodies' rotational cross terms
    // (θ̇ Ω (I_zz − I_xx) sin θ, the boom tilted by its fall) are a few N·m of it.
    assert!(
        (coriolis - hand).abs() <= 5e-3 * hand.abs(),
        "{coriolis} vs {hand}"
    );
    let expected = mass_matrix(&model.mechanism, &q).try_inverse().unwrap() * load;
    for j in 0..3 {
        assert!(
            (rapier[j] - expected[j]).abs() <= 1e-4 * expected.amax(),
            "joint {j}: rapier {rapier:?} vs {expected:?}"
        );
    }
    // Without its Coriolis term the slew would see only the centrifugal share: the two
    // differ by the hand torque over the slew inertia, far beyond the tolerance above.
    let without = mass_matrix(&model.mechanism, &q).try_inverse().unwrap() * centrifugal;
    assert!((expected[0] - without[0]).abs() > 100.0 * 1e-4 * expected.amax());
}
