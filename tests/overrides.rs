//! One way to change a run: an override is the file's value, checked as the file's is, and
//! an error names the override as the caller gave it.

mod common;

use gangway::scenario::{Overrides, Scenario};

const BASE: &str = r#"
duration_s = 4.0
dynamics = "equivalent"
control = "valves"
[vessel]
sea_state = "normal"
heel_deg = 1.0
"#;

fn parse(text: &str, o: &Overrides) -> gangway::Result<Scenario> {
    Scenario::parse_with(&common::model(), "s", "s.toml", text, None, o)
}

/// An override is the same scenario as the file edited by hand (compared on the vessel's
/// motion, the run's end and the PLC's link).
#[test]
fn an_override_is_the_file_edited_by_hand() {
    let edited = BASE
        .replace("heel_deg = 1.0", "heel_deg = 3.0")
        .replace("duration_s = 4.0", "duration_s = 6.0")
        + "[plc]\njitter_s = 0.002\n";
    let by_hand = parse(&edited, &Overrides::new()).unwrap();
    let mut o = Overrides::new();
    o.heel_deg(3.0).duration_s(6.0).jitter_s(0.002);
    let overridden = parse(BASE, &o).unwrap();
    for t in [0.0, 1.7, 5.3] {
        assert_eq!(
            overridden.motion().sample(t),
            by_hand.motion().sample(t),
            "{t} s"
        );
    }
    assert_eq!(overridden.end_tick(), by_hand.end_tick());
    assert_eq!(overridden.control_params(), by_hand.control_params());
    // And not the file as it was.
    let own = parse(BASE, &Overrides::new()).unwrap();
    assert_ne!(own.motion().sample(1.7), overridden.motion().sample(1.7));
}

#[test]
fn an_override_out_of_range_is_refused_by_the_files_check_in_its_callers_words() {
    let e = |o: &Overrides| parse(BASE, o).unwrap_err().to_string();
    // The library's key …
    assert_eq!(
        e(Overrides::new().heel_deg(90.0)),
        "vessel.heel_deg = 90: must be within [-45, 45] deg"
    );
    // … or the flag and the text it was given.
    assert_eq!(
        e(Overrides::new().heel_deg(90.0).named("--heel-deg", "90")),
        "--heel-deg = 90: must be within [-45, 45] deg"
    );
    let unknown = e(Overrides::new().sea_state("stormy"));
    assert!(
        unknown.starts_with("vessel.sea_state = stormy: unknown; use calm"),
        "{unknown}"
    );
    // A [plc] value goes through control.toml's check, named as the override.
    let slow = e(Overrides::new().jitter_s(5.0));
    assert!(
        slow.starts_with("plc.jitter_s = 5: must be within [0, 1]"),
        "{slow}"
    );
    // A value of the wrong type, and a key the scenario does not have.
    let mut o = Overrides::new();
    o.parse_assignment("vessel.heel_deg=\"steep\"").unwrap();
    let typed = e(&o);
    assert!(
        typed.starts_with("--set vessel.heel_deg = \"steep\":"),
        "{typed}"
    );
    let mut o = Overrides::new();
    o.parse_assignment("vessel.heeel_deg=2").unwrap();
    let typo = e(&o);
    assert!(
        typo.starts_with("--set vessel.heeel_deg = 2:") && typo.contains("heeel_deg"),
        "{typo}"
    );
    assert!(Overrides::new().parse_assignment("no-equals-sign").is_err());
}

/// A CSV time series carries its own attitude: a heel on top of it is refused, from the
/// file or as an override, where it used to be dropped without a word.
#[test]
fn a_heel_on_a_csv_vessel_motion_is_refused() {
    let dir = std::env::temp_dir().join(format!("gangway-overrides-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("m.csv"),
        "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n10,0,0,1,0,0,0\n",
    )
    .unwrap();
    let text = "duration_s = 2.0\ndynamics = \"equivalent\"\ncontrol = \"valves\"\n[vessel]\ncsv = \"m.csv\"\n";
    let model = common::model();
    let parse =
        |o: &Overrides| Scenario::parse_with(&model, "c", "c.toml", text, Some(dir.clone()), o);
    parse(&Overrides::new()).unwrap();
    let e = parse(Overrides::new().heel_deg(2.0))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("vessel.heel_deg = 2") && e.contains("CSV"),
        "{e}"
    );
}

/// The model's values: the overlaid model carries the value, checked by the file's ranges;
/// the original is untouched, and no model entry borrows it.
#[test]
fn a_model_override_is_checked_as_gangway_toml_is() {
    let model = common::model();
    assert!(matches!(
        Overrides::new().duration_s(3.0).model(&model).unwrap(),
        std::borrow::Cow::Borrowed(_)
    ));
    let fast = Overrides::new()
        .valve_bandwidth_hz(15.0)
        .model(&model)
        .unwrap();
    assert_eq!(fast.params.directional_valve.bandwidth_hz, 15.0);
    assert_ne!(model.params.directional_valve.bandwidth_hz, 15.0);
    let e = Overrides::new()
        .valve_bandwidth_hz(0.0)
        .named("--valve-bandwidth-hz", "0")
        .model(&model)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("--valve-bandwidth-hz = 0:") && e.contains("within"),
        "{e}"
    );
    // control.toml through `control.`, with its own checks.
    let mut o = Overrides::new();
    o.set("control.link.watchdog_s", 20.0.into());
    let e = o.model(&model).unwrap_err().to_string();
    assert!(e.starts_with("control.link.watchdog_s = 20:"), "{e}");
    let mut o = Overrides::new();
    o.set("control.link.watchdog_s", 0.5.into());
    assert_eq!(o.model(&model).unwrap().control.link.watchdog_s, 0.5);
    // A length the URDF disagrees with: the model's consistency check, as at load.
    let mut o = Overrides::new();
    o.set("model.kinematics.l3_m", 25.0.into());
    let e = o.model(&model).unwrap_err().to_string();
    assert!(e.contains("disagrees"), "{e}");
}
