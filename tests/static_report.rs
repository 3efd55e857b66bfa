//! `gangway static` across the workspace: the pose that was asked is the pose that is
//! reported, away from every stop, with the luff load pressure of the CRBA gravity load
//! through the cylinder geometry (eq. 2.29-2.32, 2.78); a pose the hydraulics cannot hold is
//! `settled: false` with the stop and its load named.

mod common;

use gangway::model::joint_space_dynamics::{gravity_load, vessel_gravity, STANDARD_GRAVITY_M_S2};
use gangway::sim::plant::Backend;
use gangway::studies::static_report::{
    settle, StaticReport, POSE_TOLERANCE_DEG, POSE_TOLERANCE_M, STOP_LOAD_FLOOR,
};
use gangway::{JointPositions, Model};

fn at(model: &Model, backend: Backend, slew_deg: f64, luff_deg: f64, tele_m: f64) -> StaticReport {
    let q = JointPositions::new(slew_deg.to_radians(), luff_deg.to_radians(), tele_m);
    settle(model, backend, &q, 0.0, 0.0, false).unwrap()
}

/// The luff load pressure p_A − p_B/μ that holds `q` (eq. 2.78): the CRBA gravity torque
/// over the cylinder's lever dl/dθ (eq. 2.30, 2.32) and the piston area, in bar.
fn expected_load_pressure_bar(model: &Model, q: &JointPositions) -> f64 {
    let g = vessel_gravity(0.0, 0.0, STANDARD_GRAVITY_M_S2);
    let torque = gravity_load(&model.mechanism, q, &g)[1];
    let lever = model
        .luff_geometry()
        .length_rate_per_angle(q.luff_angle_rad);
    torque / lever / model.params.luffing.cylinder.piston_area_m2() / 1e5
}

/// Without cylinder friction the settled pressure is the plant's own equilibrium, not the
/// preload's: what holds the boom still is the oil alone.
fn frictionless() -> Model {
    let mut model = common::model();
    let c = &mut model.params.luffing.cylinder;
    c.pressure_friction_fraction = 0.0;
    c.static_friction_pressure_pa = 0.0;
    model
}

fn assert_at_pose(r: &StaticReport) {
    let (p, s) = (&r.pose, &r.settled_pose);
    assert!(
        (s.slew_deg - p.slew_deg).abs() <= POSE_TOLERANCE_DEG
            && (s.luff_deg - p.luff_deg).abs() <= POSE_TOLERANCE_DEG
            && (s.telescope_m - p.telescope_m).abs() <= POSE_TOLERANCE_M,
        "{} {p:?} settled at {s:?}",
        r.backend
    );
    let stops = &r.stop_loads;
    for load in [
        stops.slew_torque_nm,
        stops.luff_torque_nm,
        stops.luff_cylinder_force_n,
        stops.telescope_force_n,
    ] {
        // Touching a stop at its limit is no load: a pose on the limit may sink 1e-20 m in.
        assert!(
            load.abs() <= STOP_LOAD_FLOOR,
            "{p:?}: a stop carries load: {stops:?}"
        );
    }
    assert!(r.settled, "{} {p:?}: {:?}", r.backend, r.reason);
}

#[test]
fn the_settled_pose_is_the_pose_asked_across_the_workspace() {
    let model = common::model();
    for backend in [Backend::Multibody, Backend::Equivalent] {
        for slew in [-90.0, 0.0, 90.0] {
            for luff in [-15.0, -7.5, 0.0, 10.0, 14.0, 15.0] {
                for tele in [0.0, 5.0, 10.0] {
                    assert_at_pose(&at(&model, backend, slew, luff, tele));
                }
            }
        }
    }
}

#[test]
fn the_luff_load_pressure_is_the_gravity_load_through_the_cylinder_at_every_pose() {
    let model = frictionless();
    // The two poses where the turbine used to push the telescope back (82.5 and 96 bar by an
    // independent rigid-body calculation), and the corners of the luff range.
    let poses = [
        (0.0, 10.0, 5.0, Some(82.5)),
        (0.0, 14.0, 10.0, Some(96.0)),
        (0.0, 0.0, 0.0, Some(68.76)),
        (45.0, -15.0, 10.0, None),
        (-90.0, 15.0, 0.0, None),
        (90.0, -15.0, 0.0, None),
        (30.0, 15.0, 10.0, None),
    ];
    // The multibody, frictionless, holds the URDF's own load to round-off. (The equivalent
    // backend's gravity reading is checked in tests/plant.rs; frictionless, its closed
    // luff chamber rings too long to pass this settling criterion.)
    for backend in [Backend::Multibody] {
        for (slew, luff, tele, hand) in poses {
            let r = at(&model, backend, slew, luff, tele);
            assert_at_pose(&r);
            let q = JointPositions::new(slew.to_radians(), luff.to_radians(), tele);
            let expected = expected_load_pressure_bar(&model, &q);
            let got = r.luff.load_pressure_bar;
            assert!(
                (got - expected).abs() <= 1e-6 * expected.abs(),
                "{backend:?} at ({slew}, {luff}, {tele}): {got} bar vs {expected} bar"
            );
            if let Some(hand) = hand {
                // The hand values are given to three or four figures.
                assert!(
                    (expected - hand).abs() <= 0.01 * hand,
                    "({slew}, {luff}, {tele}): CRBA {expected} bar vs hand {hand} bar"
                );
            }
        }
    }
}

#[test]
fn a_pose_the_slew_cannot_hold_rests_on_its_stop_and_says_so() {
    // Trimmed 40 deg stern down with the boom slewed to port and the telescope out, gravity
    // turns the slew aft with g sin 40° Σ m x = 9.81 · 0.643 · (4114 · 9.993 + 2911 · 21.092)
    // = 646 kN·m. The motor holds at most its relief's 255 bar (setting plus band) times
    // 200 cm³/2π · 624 = 506 kN·m, and its friction (η_mh = 0.9) a ninth of that again:
    // 562 kN·m. So it slews to the stop at 100 deg, which carries the rest.
    let model = common::model();
    let q = JointPositions::new(90f64.to_radians(), 0.0, 10.0);
    let trim = (-40f64).to_radians();
    let r = settle(&model, Backend::Multibody, &q, 0.0, trim, false).unwrap();
    assert!(!r.settled, "{r:?}");
    let reason = r.reason.as_deref().unwrap();
    assert!(reason.contains("slew drifted 90.000 →"), "{reason}");
    assert!(
        reason.contains("rests on the slew upper stop (100.000 deg)"),
        "{reason}"
    );
    // The stop takes at least the shortfall, 646 sin 100° − 562 kN·m, pushing back.
    let shortfall = 646e3 * 100f64.to_radians().sin() - 562e3;
    assert!(
        -r.stop_loads.slew_torque_nm >= shortfall,
        "{:?}",
        r.stop_loads
    );
}

#[test]
fn with_the_turbine_in_a_long_telescope_is_pushed_back_and_the_report_says_so() {
    let model = common::model();
    let q = JointPositions::new(0.0, 10f64.to_radians(), 5.0);
    let r = settle(&model, Backend::Multibody, &q, 0.0, 0.0, true).unwrap();
    assert!(!r.settled);
    let reason = r.reason.as_deref().unwrap();
    assert!(reason.contains("telescope drifted 5.000 →"), "{reason}");
    // Pushed back past the first touch, the tip may rest clear of the turbine at the end;
    // the force reported is the contact law's at the pose reported (the tip from the
    // mechanism's forward kinematics at that pose, the turbine's surface at 33 m, the
    // bumper's ball 0.3 m): k δ in contact, nothing clear of it.
    assert!(r.settled_pose.telescope_m < 2.7, "{r:?}");
    let sp = &r.settled_pose;
    let settled = JointPositions::new(
        sp.slew_deg.to_radians(),
        sp.luff_deg.to_radians(),
        sp.telescope_m,
    );
    let tip = model.mechanism.link_poses(&settled)[model.mechanism.link_index("tip").unwrap()];
    let depth = tip.translation.x + model.params.contact.tip_radius_m - 33.0;
    let f = r.contact_force_n.expect("a force with the turbine");
    let k = model.params.contact.stiffness_n_per_m;
    if depth < 0.0 {
        assert_eq!(f, 0.0, "clear by {} m: {r:?}", -depth);
    } else {
        assert!(
            (f - k * depth).abs() <= 0.1 * k * depth,
            "{f} N at {depth} m"
        );
    }
    // Alone, the same pose has no contact force in its report.
    let alone = settle(&model, Backend::Multibody, &q, 0.0, 0.0, false).unwrap();
    assert!(alone.contact_force_n.is_none() && alone.settled);
}
