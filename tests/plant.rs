//! The plant on both backends against independent values: hand calculations from the
//! spec's tables, the URDF-based mass matrix (CRBA), the cosine rule, and the vessel's
//! kinematics by finite differences.

mod common;

use common::{assert_abs, assert_rel};
use gangway::base::axis::{Axis, PerAxis};
use gangway::model::joint_space_dynamics::mass_matrix;
use gangway::params::Params;
use gangway::sim::contact::TurbineContact;
use gangway::sim::plant::multibody::MultibodyPlant;
use gangway::sim::plant::{ActuatorEfforts, Backend, Plant};
use gangway::sim::simulation::{Simulation, Stepping};
use gangway::sim::vessel_motion::{MotionSource, Sinusoid, HEAVE};
use gangway::{JointPositions, Model};
use hydraulics::ActuatorLoad;
use nalgebra::Vector3;

const BAR: f64 = 1e5;

fn no_friction(model: &mut Model) {
    let c = &mut model.params.luffing.cylinder;
    c.pressure_friction_fraction = 0.0;
    c.static_friction_pressure_pa = 0.0;
}

fn sim(model: &Model, backend: Backend, q: JointPositions, motion: MotionSource) -> Simulation {
    Simulation::new(
        model,
        backend,
        &q,
        motion,
        Stepping::from_params(&model.params),
    )
    .unwrap()
}

/// Load pressure p_A − p_B/μ_c (eq. 2.78), in bar.
fn load_pressure_bar(params: &Params, s: &Simulation) -> f64 {
    let c = &params.luffing.cylinder;
    let mu = c.piston_area_m2() / c.annulus_area_m2();
    (s.circuit(Axis::Luff).actuator_a_pressure_pa()
        - s.circuit(Axis::Luff).actuator_b_pressure_pa() / mu)
        / BAR
}

/// Hand value: g Σ m x over boom and telescope (Tables 3.1, 3.2) through eq. 2.29-2.32 on
/// the 250 mm equivalent bore: 717 297.5 N·m / 2.1252 m / 0.049087 m² = 68.76 bar.
fn parked_hand_value_bar() -> f64 {
    let torque = 9.81 * (4114.0 * 9.953 + 2911.0 * (0.2 + 10.852));
    let (a, b) = (2.12695f64, 3.65134f64);
    let alpha =
        std::f64::consts::FRAC_PI_2 - (1060.0f64 / 1844.0).atan() - (215.0f64 / 3645.0).atan();
    let l = (a * a + b * b - 2.0 * a * b * alpha.cos()).sqrt();
    let lever = a * b * alpha.sin() / l;
    torque / lever / (std::f64::consts::FRAC_PI_4 * 0.25 * 0.25) / BAR
}

#[test]
fn parked_luff_pressure_matches_hand_calculation_on_both_backends() {
    let mut model = common::model();
    no_friction(&mut model);
    let hand = parked_hand_value_bar();
    assert!((hand - 68.76).abs() < 0.005, "{hand}"); // the manual's figure, to its rounding
    for backend in [Backend::Multibody, Backend::Equivalent] {
        let mut s = sim(
            &model,
            backend,
            JointPositions::default(),
            MotionSource::fixed(0.0, 0.0),
        );
        let mut worst: f64 = 0.0;
        for _ in 0..3000 {
            s.step(&PerAxis::from_array([0.0; 3])).unwrap();
            worst = worst.max(s.joints().positions.luff_angle_rad.abs());
        }
        let p = load_pressure_bar(&model.params, &s);
        // The hand value's arms a and b are given to six figures (2.12695, 3.65134 m): a
        // relative error of 2e-6 in the lever, which is what both backends show (2.08e-6,
        // the manual's figure); allowed 5e-6.
        assert_rel(&format!("{backend:?} load pressure"), p, hand, 5e-6);
        // The fig. 4.5 start is about 70 bar, as far as a plot can be read (±2 bar).
        assert!((p - 70.0).abs() < 2.0);
        // No friction holds it: the plant's gravity torque is the URDF's to well under 0.1 %.
        assert!(worst < 2e-6, "{backend:?} moved {worst} rad");
    }
}

#[test]
fn heel_loads_the_slew_with_weight_times_lever() {
    let mut model = common::model();
    // No Coulomb friction (static or hydraulic-mechanical), only viscous: the slew finds
    // its own equilibrium.
    let m = &mut model.params.slew.motor;
    m.creep_pressure_drop_pa = 0.0;
    m.mechanical_efficiency = 1.0;
    let heel = 5.0f64.to_radians();
    let mut s = sim(
        &model,
        Backend::Multibody,
        JointPositions::default(),
        MotionSource::fixed(heel, 0.0),
    );
    s.circuit_mut(Axis::Slew)
        .set_all_pressures(model.params.fluid.tank_pressure_pa);
    for _ in 0..90_000 {
        s.step(&PerAxis::from_array([0.0; 3])).unwrap();
    }
    // Σ m g sin(heel) x, x from the slew axis (Tables 3.1, 3.2), through gear and motor.
    let torque = 9.81
        * heel.sin()
        * (11999.0 * 0.16 + 4114.0 * (0.04 + 9.953) + 2911.0 * (0.04 + 0.2 + 10.852));
    let d = 200e-6 / (2.0 * std::f64::consts::PI);
    let hand = torque / 624.0 / d / BAR;
    let dp = (s.circuit(Axis::Slew).actuator_a_pressure_pa()
        - s.circuit(Axis::Slew).actuator_b_pressure_pa())
        / BAR;
    // Measured 0.069 % (the motor's smoothing at its creeping standstill); allowed 0.2 %.
    assert_rel("slew dp", dp, hand, 2e-3);
}

#[test]
fn heave_acceleration_changes_the_luff_force_on_the_multibody_only() {
    let mut model = common::model();
    no_friction(&mut model);
    // Heave 3 m at 0.1π rad/s (eq. 4.1): at t = 5 s the vessel accelerates at −Aω² = −0.296 m/s².
    let (a, w) = (3.0, 0.1 * std::f64::consts::PI);
    let motion = MotionSource::Sinusoids {
        offset: [0.0; 6],
        waves: vec![Sinusoid {
            dof: HEAVE,
            amplitude: a,
            frequency_rad_s: w,
            phase_rad: 0.0,
        }],
    };
    let hand = parked_hand_value_bar();
    for backend in [Backend::Multibody, Backend::Equivalent] {
        let mut s = sim(&model, backend, JointPositions::default(), motion.clone());
        while s.time_s() < 5.0 - 1e-9 {
            s.step(&PerAxis::from_array([0.0; 3])).unwrap();
        }
        let p = load_pressure_bar(&model.params, &s);
        match backend {
            // Quasi-static (0.05 Hz against the 3 Hz luff mode): weight scales by (g + a)/g,
            // up to the dynamic amplification (ω/ω_n)² ≈ 3e-4; measured 4.7e-5 (the manual's
            // 5e-5), allowed 1.5e-4.
            Backend::Multibody => {
                assert_rel("heaving", p, hand * (9.81 - a * w * w) / 9.81, 1.5e-4)
            }
            // The spec's model feels gravity's direction only: the heave does not reach it
            // (the hand value's six-figure arms: 2e-6, as parked).
            Backend::Equivalent => assert_rel("heaving, equivalent", p, hand, 5e-6),
        }
    }
}

#[test]
fn rapier_mass_matrix_equals_the_composite_rigid_body_matrix() {
    let model = common::model();
    let zero = ActuatorLoad {
        pressure_effort: 0.0,
        coulomb_friction: 0.0,
        friction_velocity: 1e-3,
        viscous_friction: 0.0,
    };
    let efforts = ActuatorEfforts {
        slew: zero,
        luff: zero,
        telescope: zero,
    };
    let vessel = MotionSource::fixed(0.0, 0.0).state(0.0);
    for q in [
        JointPositions::default(),
        JointPositions::new(0.5, 0.2, 7.0),
        JointPositions::new(-1.2, -0.25, 3.0),
        JointPositions::new(1.7, 0.1, 10.0),
    ] {
        let mut p = MultibodyPlant::new(&model, &q, 1).unwrap();
        p.step(&efforts, &Vector3::zeros(), &vessel, 1e-9);
        let rapier = p.mass_matrix();
        let crba = mass_matrix(&model.mechanism, &q);
        // Two exact computations of one rigid-body model: they agree to round-off (1e-15
        // measured), each term scaled by its diagonal.
        for i in 0..3 {
            for j in 0..3 {
                let scale = (crba[(i, i)] * crba[(j, j)]).sqrt();
                assert!(
                    (rapier[(i, j)] - crba[(i, j)]).abs() <= 1e-12 * scale,
                    "M[{i}][{j}] at {q:?}: {} vs {}",
                    rapier[(i, j)],
                    crba[(i, j)]
                );
            }
        }
    }
}

#[test]
fn cylinder_length_and_rate_from_link_poses_agree_with_the_cosine_rule() {
    let model = common::model();
    let luff = model.luff_geometry();
    let retracted = model.params.luffing.cylinder.retracted_length_m;
    let mut s = sim(
        &model,
        Backend::Multibody,
        JointPositions::new(0.3, -0.1, 2.0),
        MotionSource::fixed(0.0, 0.0),
    );
    let mut checked = 0;
    for k in 0..3000 {
        s.step(&PerAxis::from_array([
            0.3,
            if k < 1500 { 0.6 } else { -0.6 },
            0.2,
        ]))
        .unwrap();
        let j = s.joints();
        let m = s.outputs().motions;
        let theta = j.positions.luff_angle_rad;
        let length = luff.length(theta);
        // Two exact constructions of the same length and rate: round-off, 1e-9.
        assert!(
            (m.luff.position + retracted - length).abs() < 1e-9 * length,
            "length at {theta}"
        );
        let rate = luff.speed(theta, j.velocities[1]);
        assert!(
            (m.luff.velocity - rate).abs() < 1e-9 * rate.abs().max(1e-3),
            "rate {} vs {rate}",
            m.luff.velocity
        );
        checked += (j.velocities[1].abs() > 1e-3) as usize;
    }
    assert!(checked > 1000, "the boom moved");
}

#[test]
fn contact_spring_gives_penetration_f_over_k_and_friction_opposes_sliding() {
    let model = common::model();
    let (p, axis) = (&model.params, model.turbine_axis_m());
    let contact = TurbineContact::new(&p.turbine, axis, &p.contact);
    let k = p.contact.stiffness_n_per_m;
    // Tip on the x axis, inside the surface by 2 cm.
    let surface_x = axis[0] - p.turbine.radius_m;
    let tip = Vector3::new(surface_x - p.contact.tip_radius_m + 0.02, axis[1], 5.0);
    let still = contact.evaluate(&tip, &Vector3::zeros(), None);
    assert_rel("penetration", still.penetration_m, 0.02, 1e-9);
    assert_rel("spring force", -still.force_n.x, k * 0.02, 1e-9);
    assert!(still.force_n.y.abs() < 1e-9 && still.force_n.z.abs() < 1e-9);
    // Sliding up, then down: friction reverses, bounded by μ F_n.
    for vz in [0.5, -0.5] {
        let f = contact
            .evaluate(&tip, &Vector3::new(0.0, 0.0, vz), None)
            .force_n;
        assert!(f.z * vz < 0.0, "friction opposes sliding at {vz}");
        assert!(f.z.abs() <= p.contact.friction_coefficient * k * 0.02 + 1e-9);
    }
    // Apart: no force.
    let apart = contact.evaluate(
        &(tip - Vector3::new(0.5, 0.0, 0.0)),
        &Vector3::zeros(),
        None,
    );
    assert_eq!(apart.force_n, Vector3::zeros());
    assert!(apart.distance_m > 0.0);
}

#[test]
fn a_static_push_against_the_turbine_settles_at_winch_force_over_stiffness() {
    let model = common::model();
    for backend in [Backend::Multibody, Backend::Equivalent] {
        let mut s = sim(
            &model,
            backend,
            JointPositions::new(0.0, 0.0, 2.5),
            MotionSource::fixed(0.0, 0.0),
        );
        while s.time_s() < 20.0 {
            // Extend gently into the turbine, then hold the valve slightly open.
            let u = if s.time_s() < 8.0 { 0.1 } else { 0.02 };
            s.step(&PerAxis::from_array([0.0, 0.0, u])).unwrap();
        }
        let c = s.outputs().contact;
        assert!(c.penetration_m > 0.0, "{backend:?} reached the turbine");
        // At rest the spring alone carries the push: penetration = F/k (the equivalent
        // model creeps, its tanh friction having no true stiction: 1e-4).
        let k = model.params.contact.stiffness_n_per_m;
        assert_rel(
            &format!("{backend:?} penetration"),
            c.penetration_m,
            c.force_n.norm() / k,
            1e-4,
        );
        // Statics along the boom: the contact force equals the winch's pressure force,
        // give or take the winch's Coulomb friction, which can hold any load up to its
        // limit at rest.
        let winch = s.outputs().efforts.telescope.pressure_effort;
        let friction = s.outputs().efforts.telescope.coulomb_friction;
        let q = s.joints().positions;
        let boom = gangway::model::kinematics::DhChain::from(model.params.kinematics)
            .jacobian(&q)
            .column(2)
            .into_owned();
        let along = c.force_n.dot(&(s.outputs().vessel.attitude * boom)).abs();
        // Level boom: nothing else acts along the telescope (1 N of round-off and creep).
        assert!(
            (along - winch).abs() <= friction + 1.0,
            "{backend:?}: contact along the boom {along} N, winch {winch} N, friction {friction} N"
        );
        assert!(along > 0.5 * winch, "the winch pushes");
    }
}

#[test]
fn vessel_rates_are_the_derivatives_of_its_attitude() {
    let model = common::model();
    let motion = MotionSource::sea_state(&model.params.sea_states["local"], 0.03, -0.01);
    let h = 1e-4;
    for t in [0.0, 3.7, 12.1, 40.0] {
        let s = motion.state(t);
        // ω from the attitude's change, in the vessel frame.
        let dq = motion.state(t - h).attitude.inverse() * motion.state(t + h).attitude;
        let w_fd = dq.scaled_axis() / (2.0 * h);
        assert!((s.angular_velocity_rad_s - w_fd).norm() < 1e-7, "ω at {t}");
        let a_fd = (motion.state(t + h).angular_velocity_rad_s
            - motion.state(t - h).angular_velocity_rad_s)
            / (2.0 * h);
        assert!(
            (s.angular_acceleration_rad_s2 - a_fd).norm() < 1e-7,
            "α at {t}"
        );
        // Central differences at 1e-4 s of motions at 0.2-0.3 rad/s: truncation (ωh)²/6
        // relative, 1e-10; round-off ε/h, 1e-12.
        let v_fd = (motion.state(t + h).position_m - motion.state(t - h).position_m) / (2.0 * h);
        assert!((s.velocity_m_s - v_fd).norm() < 1e-7);
    }
}

#[test]
fn multi_rate_coupling_has_converged() {
    let model = common::model();
    let run = |mechanics: f64, substeps: usize| {
        let stepping = Stepping {
            mechanics_step_s: mechanics,
            hydraulic_substeps: substeps,
            solver_iterations: 1,
        };
        let mut s = Simulation::new(
            &model,
            Backend::Multibody,
            &JointPositions::default(),
            MotionSource::sea_state(&model.params.sea_states["local"], 0.0, 0.0),
            stepping,
        )
        .unwrap();
        let mut peak: f64 = 0.0;
        while s.time_s() < 6.0 - 1e-9 {
            let u = if s.time_s() < 3.0 { 0.5 } else { 0.0 };
            s.step(&PerAxis::from_array([0.3 * u, u, 0.0])).unwrap();
            peak = peak.max(s.circuit(Axis::Luff).actuator_a_pressure_pa());
        }
        (peak, s.joints().positions)
    };
    let stepping = Stepping::from_params(&model.params);
    let (p1, q1) = run(stepping.mechanics_step_s, stepping.hydraulic_substeps);
    let (p2, q2) = run(stepping.mechanics_step_s / 2.0, stepping.hydraulic_substeps);
    // Measured: peak 0.026 %, slew 0.0004 deg, luff 0.00003 deg, telescope 5e-7 m (the
    // README's figures); each allowed three times that.
    assert_rel("peak luff A pressure", p1, p2, 8e-4);
    let deg = |a: f64, b: f64| (a - b).to_degrees();
    assert_abs(
        "slew",
        deg(q1.slew_angle_rad, q2.slew_angle_rad),
        0.0,
        0.0012,
        "deg",
    );
    assert_abs(
        "luff",
        deg(q1.luff_angle_rad, q2.luff_angle_rad),
        0.0,
        1e-4,
        "deg",
    );
    assert_abs(
        "telescope",
        q1.telescope_extension_m - q2.telescope_extension_m,
        0.0,
        1.5e-6,
        "m",
    );
}

#[test]
fn a_moving_vessel_gives_no_start_up_impulse() {
    let model = common::model();
    // The C.3 waves start with the vessel already moving (sin at t = 0: velocity, no
    // acceleration): the bodies must not be kicked at the first step.
    let motion = MotionSource::sea_state(&model.params.sea_states["local"], 0.0, 0.0);
    assert!(motion.state(0.0).velocity_m_s.norm() > 0.1);
    let mut s = sim(
        &model,
        Backend::Multibody,
        JointPositions::default(),
        motion,
    );
    s.step(&PerAxis::from_array([0.0; 3])).unwrap();
    let v = s.joints().velocities;
    // One step of the angular acceleration the waves have after dt is all it may gain.
    assert!(v.iter().all(|x| x.abs() < 1e-5), "{v:?}");
}

#[test]
fn a_csv_time_series_moves_the_vessel_as_its_samples() {
    let text = "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n1,0,0,1,2,0,0\n2,0,0,0,0,0,0\n3,0,0,-1,-2,0,0\n";
    let m = MotionSource::parse_csv("waves.csv", text).unwrap();
    let s = m.state(1.0);
    assert!((s.position_m.z - 1.0).abs() < 1e-12);
    assert!((s.dofs[3] - 2.0f64.to_radians()).abs() < 1e-12);
    // Catmull-Rom tangent at a peak: (0 − 0)/2 = 0.
    assert!(s.velocity_m_s.z.abs() < 1e-12);
    let e = MotionSource::parse_csv(
        "waves.csv",
        "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n0,1,0,0,0,0,0\n",
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "waves.csv:3: time_s = 0 does not increase");
    let e = MotionSource::parse_csv("waves.csv", "time_s,surge_m\n").unwrap_err();
    assert!(e.to_string().starts_with("waves.csv:1: header must be"));
    let e = MotionSource::parse_csv(
        "w.csv",
        "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,x,0,0,0\n",
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "w.csv:2: heave_m = \"x\" is not a number");
}

#[test]
fn the_telescope_stops_at_its_end_stop_spring() {
    let model = common::model();
    let stop = model.params.telescope.end_stop.unwrap();
    for backend in [Backend::Multibody, Backend::Equivalent] {
        let mut s = sim(
            &model,
            backend,
            JointPositions::new(0.0, 0.0, 8.0),
            MotionSource::fixed(0.0, 0.0),
        );
        let mut furthest: f64 = 0.0;
        while s.time_s() < 8.0 {
            s.step(&PerAxis::from_array([0.0, 0.0, 1.0])).unwrap();
            furthest = furthest.max(s.joints().positions.telescope_extension_m);
        }
        let d = s.joints().positions.telescope_extension_m;
        // Held against the spring by the winch: the effort on the telescope, winch plus
        // stop spring (the simulation adds the stop to it), balances within the winch's
        // friction, and the spring is compressed by the winch's force over its stiffness.
        let net = s.outputs().efforts.telescope.pressure_effort;
        // The winch's ~2e4 N on the 1e6 N/m spring: about 2 cm in.
        assert!(d > 10.0 && d < 10.1, "{backend:?}: {d}");
        // Within the Coulomb band.
        // The band is the friction at the last plant step's start, the net effort the
        // spring's at its end: measured 0.15 % beyond the band on the multibody at 1, 2, 4
        // and 8 solver iterations alike (not the solver's doing), 4 % inside it on the
        // equivalent backend; allowed 0.45 %.
        let band = s.outputs().efforts.telescope.coulomb_friction;
        assert!(
            net.abs() <= 1.0045 * band,
            "{backend:?}: net {net} N against a {band} N band"
        );
        let winch = net + stop.stiffness_n_per_m * (d - 10.0);
        assert!(winch > 10_000.0, "the winch pushes: {winch} N");
        assert!(furthest < 10.2);
    }
}

/// Kinetic energy ½ q̇ᵀ M q̇ (CRBA) and potential energy −Σ m g·r (link poses), in J.
fn mechanical_energy_j(model: &Model, s: &Simulation) -> f64 {
    let j = s.joints();
    let qd = Vector3::from(j.velocities);
    let kinetic = 0.5 * qd.dot(&(mass_matrix(&model.mechanism, &j.positions) * qd));
    let poses = model.mechanism.link_poses(&j.positions);
    let potential: f64 = model
        .mechanism
        .links
        .iter()
        .enumerate()
        .map(|(l, link)| link.mass_kg * 9.81 * (poses[l] * nalgebra::Point3::from(link.com_m)).z)
        .sum();
    kinetic + potential
}

#[test]
fn pump_work_is_dissipation_plus_the_change_of_stored_kinetic_and_potential_energy() {
    // Frictionless actuators, so that the mechanics' only losses are the hydraulics' paths.
    let mut model = common::model();
    no_friction(&mut model);
    for m in [
        &mut model.params.slew.motor,
        &mut model.params.telescope.motor,
    ] {
        m.mechanical_efficiency = 1.0;
        m.creep_pressure_drop_pa = 0.0;
        m.max_speed_pressure_drop_pa = 0.0;
    }
    let mut s = sim(
        &model,
        Backend::Multibody,
        JointPositions::new(0.2, 0.0, 3.0),
        MotionSource::fixed(0.0, 0.0),
    )
    .without_turbine();
    let dt = s.stepping().mechanics_step_s;
    let stored = |s: &Simulation| {
        Axis::ALL
            .iter()
            .map(|&a| s.circuit(a).stored_energy_j())
            .sum::<f64>()
    };
    let (e0, h0) = (mechanical_energy_j(&model, &s), stored(&s));
    let (mut pump, mut lost, mut delivered, mut work_on_mechanics) = (0.0, 0.0, 0.0, 0.0);
    while s.time_s() < 8.0 - 1e-9 {
        let t = s.time_s();
        let on = |a: f64, b: f64, u: f64| if (a..b).contains(&t) { u } else { 0.0 };
        let before = s.outputs().motions;
        s.step(&PerAxis::from_array([
            on(1.0, 2.5, 0.3),
            on(1.0, 3.0, 0.4),
            on(1.5, 3.0, 0.3),
        ]))
        .unwrap();
        let after = s.outputs().motions;
        // Work on the mechanics: each actuator's effort, held over the step, times its travel.
        let e = &s.outputs().efforts;
        work_on_mechanics += e.slew.pressure_effort * (after.slew.position - before.slew.position)
            + e.luff.pressure_effort * (after.luff.position - before.luff.position)
            + e.telescope.pressure_effort * (after.telescope.position - before.telescope.position);
        for a in Axis::ALL {
            let p = s.circuit(a).power();
            pump += (p.supply_w - p.tank_w) * dt;
            lost += p.dissipation_w * dt;
            delivered += p.actuator_w * dt;
        }
    }
    let mechanical = mechanical_energy_j(&model, &s) - e0;
    let compressed = stored(&s) - h0;
    assert!(
        s.outputs().stop_loads.iter().all(|(_, f)| *f == 0.0),
        "no end stop touched"
    );
    // Measured: pump 298 kJ = 225 kJ lost + 72 kJ delivered + 2.4 kJ compressed, to 0.27 %
    // (power sampled once a plant step, implicit Euler's own damping); delivered and the
    // mechanics' work agree with ΔKE + ΔPE to 1.2 % (efforts held over a 2 ms step against
    // the 3 Hz luff mode: ωΔt = 0.04). Allowed: 1 %, 3 % and, end to end, 1.5 %.
    assert!(pump > 1e5, "the moves took work: {pump} J");
    assert!(
        (pump - (lost + delivered + compressed)).abs() <= 0.01 * pump,
        "hydraulics: pump {pump} J, lost {lost} J, delivered {delivered} J, stored {compressed} J"
    );
    for (what, w) in [
        ("delivered", delivered),
        ("work on the mechanics", work_on_mechanics),
    ] {
        assert!(
            (w - mechanical).abs() <= 0.03 * mechanical,
            "{what} {w} J vs ΔKE + ΔPE {mechanical} J"
        );
    }
    assert!(
        (pump - (lost + mechanical + compressed)).abs() <= 0.015 * pump,
        "pump {pump} J vs lost {lost} + mechanical {mechanical} + stored {compressed} J"
    );
}

#[test]
fn the_telescope_holds_against_gravity_from_tank_pressure() {
    // Luffed up 15° with the telescope out, its circuit at tank pressure: gravity along the
    // boom, m g sin 15° = 2911 · 9.81 · 0.2588 = 7391 N, pulls it in until the port behind
    // the counterbalance has built the pressure to hold it: Δp D · gear/drum = F, give or
    // take the motor's Coulomb band (1 − η_mh)|Δp| D + Δp_creep D at rest.
    let model = common::model();
    let q = JointPositions::new(0.0, 15f64.to_radians(), 10.0);
    let mut s = sim(&model, Backend::Multibody, q, MotionSource::fixed(0.0, 0.0)).without_turbine();
    let tank = model.params.fluid.tank_pressure_pa;
    s.circuit_mut(Axis::Telescope).set_all_pressures(tank);
    while s.time_s() < 10.0 {
        s.step(&PerAxis::from_array([0.0; 3])).unwrap();
    }
    let j = s.joints();
    let slid = 10.0 - j.positions.telescope_extension_m;
    // The oil it took to build ~53 bar in the port node (1 l + the motor's side: 2 l/β·Δp
    // ≈ 1.2e-5 m³), through 100 cm³/rev, 13.6:1 and a 0.155 m drum: about 9 mm, plus what the
    // motor's volumetric loss let by meanwhile.
    assert!(slid > 1e-3 && slid < 0.03, "slid {slid} m");
    assert_abs("telescope speed", j.velocities[2], 0.0, 1e-5, "m/s");
    let m = &model.params.telescope.motor;
    let d = m.displacement_m3_rad;
    let ratio = model.params.telescope.gear_ratio / model.params.telescope_drum_radius_m();
    let force = 2911.0 * 9.81 * 15f64.to_radians().sin();
    let dp = s.circuit(Axis::Telescope).actuator_a_pressure_pa()
        - s.circuit(Axis::Telescope).actuator_b_pressure_pa();
    let band = (1.0 - m.mechanical_efficiency) * dp.abs() * d + m.creep_pressure_drop_pa * d;
    assert!(
        (dp * d * ratio - force).abs() <= band * ratio + 1.0,
        "Δp {} bar holds {} N of {force} N (band {} N)",
        dp / BAR,
        dp * d * ratio,
        band * ratio
    );
    assert!(
        dp > 30.0 * BAR,
        "the port built up its holding pressure: {} bar",
        dp / BAR
    );
}

/// One step of the equivalent backend from rest with only `efforts` (no friction) and the
/// level, still vessel: the change of the actuator velocities, per second.
fn equivalent_response(
    model: &Model,
    q: &JointPositions,
    efforts: &ActuatorEfforts,
) -> Vector3<f64> {
    let vessel = MotionSource::fixed(0.0, 0.0).state(0.0);
    let mut p = gangway::sim::plant::equivalent::EquivalentPlant::new(model, q).unwrap();
    let zero = ActuatorEfforts {
        slew: free(0.0),
        luff: free(0.0),
        telescope: free(0.0),
    };
    p.step(&zero, &Vector3::zeros(), &vessel, 1e-9);
    let v0 = p.actuator_motions();
    let dt = 1e-4;
    p.step(efforts, &Vector3::zeros(), &vessel, dt);
    let v1 = p.actuator_motions();
    Vector3::new(
        v1.slew.velocity - v0.slew.velocity,
        v1.luff.velocity - v0.luff.velocity,
        v1.telescope.velocity - v0.telescope.velocity,
    ) / dt
}

fn free(effort: f64) -> ActuatorLoad {
    ActuatorLoad {
        pressure_effort: effort,
        coulomb_friction: 0.0,
        friction_velocity: 1e-3,
        viscous_friction: 0.0,
    }
}

#[test]
fn the_equivalent_backend_moves_with_the_hand_inertias_away_from_parked() {
    // Its slew and luff inertias are the mass matrix's less exactly what appendix C.4 drops
    // (tests/common.rs), at luff ±15° with the telescope out; its telescope mass is 2911 kg.
    // The response to an effort is the difference of two steps, with and without it, so
    // that gravity's share cancels.
    let model = common::model();
    let luff = model.luff_geometry();
    for theta in [15f64, -15.0, 6.0] {
        let q = JointPositions::new(0.4, theta.to_radians(), 10.0);
        let m = mass_matrix(&model.mechanism, &q);
        let (slew_dropped, luff_dropped) = common::hand_model_dropped_inertias_kgm2(&q);
        let lever = luff.length_rate_per_angle(q.luff_angle_rad);
        let none = ActuatorEfforts {
            slew: free(0.0),
            luff: free(0.0),
            telescope: free(0.0),
        };
        let pushed = ActuatorEfforts {
            slew: free(1e5),
            luff: free(2e5),
            telescope: free(5e3),
        };
        let a = equivalent_response(&model, &q, &pushed) - equivalent_response(&model, &q, &none);
        assert_rel("slew", a[0], 1e5 / (m[(0, 0)] - slew_dropped), 1e-9);
        // The cylinder's equivalent mass of eq. 2.44: J / (dl/dθ)².
        assert_rel(
            "luff",
            a[1],
            2e5 * lever * lever / (m[(1, 1)] - luff_dropped),
            1e-6,
        );
        assert_rel("telescope", a[2], 5e3 / 2911.0, 1e-9);
    }
}

#[test]
fn the_equivalent_backend_feels_heel_and_the_telescope_weight_as_its_hand_model_says() {
    // Gravity's direction only (appendix C.4): heeled 5° parked, the slew carries
    // g sin 5° (m_b x_b + m_t x_t) with levers along the boom from the luff pivot (no king,
    // no L2); luffed up 10° with the telescope at 4 m, the telescope carries m_t g sin 10°.
    // Both from one step's acceleration with no actuator at all.
    let model = common::model();
    let none = ActuatorEfforts {
        slew: free(0.0),
        luff: free(0.0),
        telescope: free(0.0),
    };
    let step = |q: &JointPositions, heel: f64| {
        let vessel = MotionSource::fixed(heel, 0.0).state(0.0);
        let mut p = gangway::sim::plant::equivalent::EquivalentPlant::new(&model, q).unwrap();
        let dt = 1e-4;
        p.step(&none, &Vector3::zeros(), &vessel, dt);
        Vector3::from(p.joints().velocities) / dt
    };
    let q = JointPositions::default();
    let heel = 5f64.to_radians();
    let a = step(&q, heel);
    let torque = 9.81 * heel.sin() * (4114.0 * 9.953 + 2911.0 * (0.2 + 10.852));
    let inertia =
        mass_matrix(&model.mechanism, &q)[(0, 0)] - common::hand_model_dropped_inertias_kgm2(&q).0;
    // The sign: heel to starboard swings the boom toward starboard, a negative slew.
    assert_rel("slew from heel", -a[0], torque / inertia, 1e-9);
    let q = JointPositions::new(0.0, 10f64.to_radians(), 4.0);
    let a = step(&q, 0.0);
    assert_rel(
        "telescope from gravity",
        -a[2],
        9.81 * 10f64.to_radians().sin(),
        1e-9,
    );
}

#[test]
fn contact_damping_and_friction_have_their_magnitudes() {
    let model = common::model();
    let (p, axis) = (&model.params, model.turbine_axis_m());
    let c = &p.contact;
    let contact = TurbineContact::new(&p.turbine, axis, c);
    let surface_x = axis[0] - p.turbine.radius_m;
    let depth = 0.02;
    let tip = Vector3::new(surface_x - c.tip_radius_m + depth, 0.0, 5.0);
    // Pressing in at 0.1 m/s: F_n = k δ + c v = 1e5 · 0.02 + 1e4 · 0.1 = 3000 N.
    let f = contact
        .evaluate(&tip, &Vector3::new(0.1, 0.0, 0.0), None)
        .force_n;
    assert_rel(
        "pressing",
        -f.x,
        c.stiffness_n_per_m * depth + c.damping_n_s_per_m * 0.1,
        1e-12,
    );
    // Backing out faster than the spring: never pulls.
    let f = contact
        .evaluate(&tip, &Vector3::new(-0.5, 0.0, 0.0), None)
        .force_n;
    assert_eq!(f, Vector3::zeros());
    // Sliding down at 5 mm/s (half of v₀): eq. 2.40's μ F_n tanh(v/v₀), here 0.6 · 2000 N
    // · tanh(0.5) = 554.7 N upward.
    let f = contact
        .evaluate(&tip, &Vector3::new(0.0, 0.0, -0.005), None)
        .force_n;
    let fn_ = c.stiffness_n_per_m * depth;
    assert_rel(
        "friction",
        f.z,
        c.friction_coefficient * fn_ * 0.5f64.tanh(),
        1e-12,
    );
    // Capped at what stops the sliding in one step: 0.2 m/s on 2 kg in 1 ms is 400 N,
    // below μ F_n = 1200 N.
    let mass = |_: &Vector3<f64>| 2.0;
    let f = contact
        .evaluate(&tip, &Vector3::new(0.0, 0.0, -0.2), Some((&mass, 1e-3)))
        .force_n;
    assert_rel("capped friction", f.z, 400.0, 1e-12);
}
