//! Scenario files: every shipped one loads; mistakes are one-line errors with file, line
//! and field.

mod common;

use gangway::control::valve_timeline::interpolate;
use gangway::scenario::{Overrides, Scenario, EMBEDDED};

const LUFF: &str = include_str!("../model/scenarios/luff-step.toml");

fn error(text: &str) -> String {
    let e = Scenario::parse(&common::model(), "bad", "bad.toml", text, None)
        .unwrap_err()
        .to_string();
    assert!(!e.contains('\n'), "{e}");
    e
}

fn line(text: &str, starts: &str) -> usize {
    text.lines().position(|l| l.starts_with(starts)).unwrap() + 1
}

#[test]
fn every_shipped_scenario_loads() {
    let model = common::model();
    for (name, _) in EMBEDDED {
        let s = Scenario::load(&model, name).unwrap();
        assert!(s.duration_s() > 0.0, "{name}");
    }
    // And from the folder on disk, as a user would pass it.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/model/scenarios/luff-step.toml"
    );
    assert_eq!(
        Scenario::load(&model, path).unwrap().timeline().at(2.0),
        gangway::PerAxis::new(0.0, 0.5, 0.0)
    );
}

#[test]
fn commands_are_piecewise_linear_and_held_at_the_ends() {
    let p = [[1.0, 0.0], [2.0, 0.5], [4.0, 0.5], [5.0, -1.0]];
    assert_eq!(interpolate(&p, 0.0), 0.0);
    assert_eq!(interpolate(&p, 1.5), 0.25);
    assert_eq!(interpolate(&p, 3.0), 0.5);
    assert_eq!(interpolate(&p, 4.5), -0.25);
    assert_eq!(interpolate(&p, 9.0), -1.0);
    assert_eq!(interpolate(&[], 3.0), 0.0);
}

#[test]
fn a_typo_names_the_file_line_and_field() {
    let text = LUFF.replace("duration_s = 10.0", "duraton_s = 10.0");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line(&text, "duraton_s"))),
        "{e}"
    );
    assert!(e.contains("duraton_s"), "{e}");
}

#[test]
fn a_wrong_type_names_the_file_and_line() {
    let text = LUFF.replace("duration_s = 10.0", "duration_s = \"ten\"");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line(&text, "duration_s"))),
        "{e}"
    );
}

#[test]
fn an_effort_out_of_range_names_the_field_and_value() {
    let text = LUFF.replace("[1.05, 0.5]", "[1.05, 1.5]");
    let e = error(&text);
    assert_eq!(
        e,
        format!(
            "bad.toml:{}: commands.luff = [1.05, 1.5]: efforts must be within [-1, 1]",
            line(&text, "luff =")
        )
    );
}

#[test]
fn an_unknown_sea_state_lists_the_known_ones() {
    let text = LUFF.replace("sea_state = \"calm\"", "sea_state = \"stormy\"");
    let e = error(&text);
    assert!(
        e.contains(&format!(
            "bad.toml:{}: vessel.sea_state = \"stormy\"",
            line(&text, "sea_state")
        )),
        "{e}"
    );
    assert!(e.contains("severe") && e.contains("normal"), "{e}");
}

/// The line comes from the TOML parser's spans, so a table written inline or as dotted
/// keys is found where it is (a scan for `[vessel]` would have said line 1).
#[test]
fn an_error_in_an_inline_table_or_a_dotted_key_names_its_own_line() {
    let rest = LUFF.replace("[vessel]\nsea_state = \"calm\"\n", "");
    for vessel in [
        "vessel = { sea_state = \"stormy\" }",
        "vessel.sea_state = \"stormy\"",
    ] {
        let text = format!("# first\n# second\n{vessel}\n{rest}");
        let e = error(&text);
        assert!(
            e.starts_with("bad.toml:3: vessel.sea_state"),
            "{vessel}: {e}"
        );
    }
}

#[test]
fn an_initial_pose_outside_the_limits_is_refused() {
    let text = format!("{LUFF}\n[initial]\nluff_deg = 20.0\n");
    let e = error(&text);
    assert!(
        e.contains(&format!(
            "bad.toml:{}: initial.luff_deg = 20",
            line(&text, "luff_deg")
        )),
        "{e}"
    );
}

#[test]
fn out_of_order_times_and_bad_steps_and_backends_are_refused() {
    let e = error(&LUFF.replace("[1.05, 0.5], [4.0, 0.5]", "[4.0, 0.5], [1.05, 0.5]"));
    assert!(
        e.contains("times must be finite, non-negative and in order"),
        "{e}"
    );
    let e = error(&format!("{LUFF}\n[steps]\nmechanics_step_s = 0.5\n"));
    assert!(e.contains("steps.mechanics_step_s = 0.5"), "{e}");
    let e = error(&LUFF.replace("dynamics = \"multibody\"", "dynamics = \"rigid\""));
    assert!(e.contains("rigid"), "{e}");
    let e = error(&LUFF.replace("duration_s = 10.0", "duration_s = -1.0"));
    assert!(e.contains("duration_s = -1"), "{e}");
}

#[test]
fn the_landing_touches_the_turbine_where_the_geometry_says() {
    // Hand calculation: the tip sits 20 m outboard of the slew axis (Table 2.1 lengths, zero
    // luff), the slew axis 10 m forward of the vessel origin, the turbine's axis at 36 m with
    // a 3 m radius, the bumper 0.3 m: first contact at telescope = 36 - 3 - 0.3 - 30 m.
    let model = common::model();
    let p = &model.params;
    let s = Scenario::load_with(&model, "landing", Overrides::new().sea_state("calm")).unwrap();
    let mut sim = s.simulation(&model, s.backend()).unwrap();
    let expected = model.turbine_axis_m()[0] - p.turbine.radius_m - p.contact.tip_radius_m - 30.0;
    while sim.outputs().contact.force_n.norm() == 0.0 {
        assert!(sim.time_s() < 15.0, "no contact by 15 s");
        sim.step(&s.timeline().at(sim.time_s())).unwrap();
    }
    let at = sim.joints().positions.telescope_extension_m;
    // Seen at the end of the step that crosses it, after the sea has moved the tip by up to
    // its heave and sway within a wave: 2 cm.
    assert!(
        (at - expected).abs() < 0.02,
        "contact at {at} m, expected {expected} m"
    );
    // Held against the tower, it pushes: the force grows well beyond the first touch.
    while sim.time_s() < 20.0 {
        sim.step(&s.timeline().at(sim.time_s())).unwrap();
    }
    assert!(sim.outputs().contact.force_n.norm() > 10_000.0);
}

#[test]
fn a_scenario_that_starts_inside_the_turbine_names_the_field_and_the_penetration() {
    // Contact begins at a telescope of 36 − 3 − 0.3 − 30 = 2.7 m (turbine axis, its radius,
    // the bumper, the retracted tip's reach from the world origin): 6 m is 3.3 m inside.
    let with_pose = |tele: &str| format!("{LUFF}\n[initial]\ntelescope_m = {tele}\n");
    let text = with_pose("6.0");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line(&text, "telescope_m"))),
        "{e}"
    );
    assert!(e.contains("initial.telescope_m = 6"), "{e}");
    assert!(e.contains("3.300 m inside the turbine"), "{e}");
    // Just clear of it is accepted.
    let clear = with_pose("2.69");
    Scenario::parse(&common::model(), "ok", "ok.toml", &clear, None).unwrap();
}
