//! The model files: the URDF against Tables 3.1, 3.2 and appendix B, read with urdf-rs
//! directly; the TOML's schema and validation; URDF ↔ TOML consistency.

mod common;
mod python_peers;

use std::path::Path;

use gangway::{Error, Model};

const URDF: &str = include_str!("../model/gangway.urdf");
const TOML: &str = include_str!("../model/gangway.toml");

fn link<'a>(robot: &'a urdf_rs::Robot, name: &str) -> &'a urdf_rs::Link {
    robot.links.iter().find(|l| l.name == name).unwrap()
}

fn joint<'a>(robot: &'a urdf_rs::Robot, name: &str) -> &'a urdf_rs::Joint {
    robot.joints.iter().find(|j| j.name == name).unwrap()
}

#[test]
fn urdf_masses_centres_and_inertias_match_table_3_1() {
    let robot = urdf_rs::read_from_string(URDF).unwrap();
    // Table 3.1: mass [kg], centre of mass [m], Ixx, Iyy, Izz [kg m²].
    let table = [
        (
            "king",
            11999.0,
            [0.16, 0.319, 1.354],
            [14728.0, 21407.0, 20405.0],
        ),
        (
            "boom",
            4114.0,
            [9.953, 0.048, 0.089],
            [2365.0, 156321.0, 157457.0],
        ),
        (
            "telescope",
            2911.0,
            [10.852, 0.0, 0.12],
            [1142.0, 105726.0, 106386.0],
        ),
    ];
    for (name, mass, com, inertia) in table {
        let i = &link(&robot, name).inertial;
        assert_eq!(i.mass.value, mass, "{name} mass");
        assert_eq!(i.origin.xyz.0, com, "{name} centre of mass");
        assert_eq!(
            i.origin.rpy.0, [0.0; 3],
            "{name} principal axes are the body axes"
        );
        assert_eq!(
            [i.inertia.ixx, i.inertia.iyy, i.inertia.izz],
            inertia,
            "{name} inertia"
        );
        assert_eq!(
            [i.inertia.ixy, i.inertia.ixz, i.inertia.iyz],
            [0.0; 3],
            "{name} products"
        );
    }
    assert!(
        link(&robot, "vessel").inertial.mass.value > 0.0,
        "the root has an inertial"
    );
}

#[test]
fn urdf_body_placements_match_tables_2_1_and_3_2() {
    let robot = urdf_rs::read_from_string(URDF).unwrap();
    // Table 3.2: boom at (0.04, 0, 2.187) from the slew bearing; telescope at (0.2, 0, 0.29)
    // from the boom. Table 2.1: L3 = 19.96 m from the pivot to the tip.
    assert_eq!(joint(&robot, "slew").parent.link, "tower");
    assert_eq!(joint(&robot, "luff").origin.xyz.0, [0.04, 0.0, 2.187]);
    assert_eq!(joint(&robot, "telescope").origin.xyz.0, [0.2, 0.0, 0.29]);
    let tip = joint(&robot, "tip").origin.xyz.0;
    assert!((0.2 + tip[0] - 19.96).abs() < 1e-12 && tip[1] == 0.0 && tip[2] == 0.0);
    // Appendix B: tower of about 20 m.
    let tower = joint(&robot, "slew").origin.xyz.0[2];
    assert!((18.0..=25.0).contains(&tower), "tower height {tower} m");
}

#[test]
fn urdf_joint_limits_match_appendix_b() {
    let robot = urdf_rs::read_from_string(URDF).unwrap();
    let deg = |x: f64| x.to_degrees();
    let slew = &joint(&robot, "slew").limit;
    assert!((deg(slew.lower) + 100.0).abs() < 1e-9 && (deg(slew.upper) - 100.0).abs() < 1e-9);
    let luff = &joint(&robot, "luff").limit;
    assert!((deg(luff.lower) + 15.0).abs() < 1e-9 && (deg(luff.upper) - 15.0).abs() < 1e-9);
    let tele = &joint(&robot, "telescope").limit;
    assert_eq!((tele.lower, tele.upper), (0.0, 10.0));
    assert!(matches!(
        joint(&robot, "telescope").joint_type,
        urdf_rs::JointType::Prismatic
    ));
    // Positive boom angle lifts the tip: the luff axis is −y of the king frame.
    assert_eq!(joint(&robot, "luff").axis.xyz.0, [0.0, -1.0, 0.0]);
}

/// Bounding box of an OBJ file's vertices.
fn obj_extent(path: &Path) -> ([f64; 3], [f64; 3]) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut faces = 0;
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                for k in 0..3 {
                    let x: f64 = it.next().unwrap().parse().unwrap();
                    lo[k] = lo[k].min(x);
                    hi[k] = hi[k].max(x);
                }
            }
            Some("f") => faces += 1,
            _ => {}
        }
    }
    assert!(faces >= 12, "{} has {faces} faces", path.display());
    (lo, hi)
}

#[test]
fn every_visual_mesh_exists_with_the_real_proportions() {
    let model = common::model();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("model");
    for l in &model.mechanism.links {
        for (file, _) in &l.meshes {
            obj_extent(&dir.join(file));
        }
    }
    let size = |name: &str| {
        let (lo, hi) = obj_extent(&dir.join("meshes").join(name));
        [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
    };
    let tower = size("tower.obj");
    assert!(
        (19.0..=21.0).contains(&tower[2]),
        "tower height {}",
        tower[2]
    );
    let boom = size("boom.obj");
    assert!((19.9..=20.5).contains(&boom[0]), "boom length {}", boom[0]);
    assert!(
        (1.2..=1.65).contains(&boom[1]),
        "boom walkway width {}",
        boom[1]
    );
    let tele = size("telescope.obj");
    assert!(
        tele[1] < boom[1] && tele[1] >= 1.2 - 1e-9,
        "telescope fits inside the boom"
    );
    let king = size("king.obj");
    assert!(king[2] > 2.187, "king housing reaches the luff pivot");
}

#[test]
fn model_folder_on_disk_is_the_embedded_model() {
    let on_disk = Model::load_dir(&Path::new(env!("CARGO_MANIFEST_DIR")).join("model")).unwrap();
    let embedded = common::model();
    assert_eq!(
        on_disk.mechanism.links.len(),
        embedded.mechanism.links.len()
    );
    assert_eq!(
        format!("{:?}", on_disk.params),
        format!("{:?}", embedded.params)
    );
}

fn load_toml(text: &str) -> Error {
    Model::from_sources("gangway.urdf", URDF, "test.toml", text, None).unwrap_err()
}

fn one_line(e: &Error) -> String {
    let s = e.to_string();
    assert!(!s.contains('\n'), "error is one line: {s}");
    s
}

#[test]
fn unknown_field_is_rejected_with_file_and_line() {
    let text = TOML.replace(
        "bandwidth_hz = 5.0",
        "bandwidth_hz = 5.0\nbandwith_hz = 15.0",
    );
    let line = text
        .lines()
        .position(|l| l.starts_with("bandwith_hz"))
        .unwrap()
        + 1;
    let msg = one_line(&load_toml(&text));
    assert!(msg.starts_with(&format!("test.toml:{line}:")), "{msg}");
    assert!(msg.contains("bandwith_hz"), "{msg}");
}

#[test]
fn wrong_type_is_rejected_with_file_and_line() {
    let text = TOML.replace("gear_ratio = 624.0", "gear_ratio = \"624\"");
    let line = text
        .lines()
        .position(|l| l.starts_with("gear_ratio = \"624\""))
        .unwrap()
        + 1;
    let msg = one_line(&load_toml(&text));
    assert!(msg.starts_with(&format!("test.toml:{line}:")), "{msg}");
}

#[test]
fn out_of_range_values_name_field_and_value() {
    let cases = [
        (
            "rod_diameter_m = 0.175",
            "rod_diameter_m = 0.3",
            "luffing.cylinder.rod_diameter_m = 0.3",
        ),
        (
            "dead_volume_l = 1.0",
            "dead_volume_l = -1.0",
            "luffing.cylinder.dead_volume_l = -1",
        ),
        (
            "bulk_modulus_pa = 875.0e6",
            "bulk_modulus_pa = nan",
            "fluid.bulk_modulus_pa = NaN",
        ),
        (
            "bottom_z_m = -20.0",
            "bottom_z_m = 50.0",
            "turbine.bottom_z_m = 50",
        ),
        (
            "[slew.directional_valve]\nnominal_flow_l_min = 150.0",
            "[slew.directional_valve]\nnominal_flow_l_min = -150.0",
            "slew.directional_valve.nominal_flow_l_min = -150",
        ),
    ];
    for (from, to, expect) in cases {
        assert!(TOML.contains(from), "fixture {from}");
        let msg = one_line(&load_toml(&TOML.replacen(from, to, 1)));
        assert!(msg.starts_with("test.toml: "), "{msg}");
        assert!(msg.contains(expect), "{msg} should name {expect}");
    }
}

#[test]
fn urdf_that_disagrees_with_table_2_1_is_rejected() {
    let urdf = URDF.replace(
        "<origin xyz=\"0.040 0 2.187\"",
        "<origin xyz=\"0.050 0 2.187\"",
    );
    let e = Model::from_sources("bad.urdf", &urdf, "gangway.toml", TOML, None).unwrap_err();
    let msg = one_line(&e);
    assert!(msg.starts_with("bad.urdf: link tip"), "{msg}");
    assert!(msg.contains("disagrees with gangway.toml"), "{msg}");
}

#[test]
fn malformed_urdf_and_missing_joints_are_one_line_errors() {
    let e = Model::from_sources(
        "bad.urdf",
        "<robot name=\"x\"><link",
        "gangway.toml",
        TOML,
        None,
    )
    .unwrap_err();
    assert!(one_line(&e).starts_with("bad.urdf: not a valid URDF"));
    let renamed = URDF.replace("name=\"slew\"", "name=\"slewing\"");
    let e = Model::from_sources("bad.urdf", &renamed, "gangway.toml", TOML, None).unwrap_err();
    assert_eq!(one_line(&e), "bad.urdf: has no joint named \"slew\"");
}

/// A second URDF reader: yourdfpy (PyPI, in the tests' own Python environment,
/// `tests/python_peers`) must load the file unchanged and agree on the parked tip position
/// and the masses.
#[test]
fn urdf_loads_unchanged_in_yourdfpy() {
    let Some(python) = python_peers::python("urdf_loads_unchanged_in_yourdfpy") else {
        return;
    };
    let script = r#"
import sys, yourdfpy
r = yourdfpy.URDF.load(sys.argv[1], load_meshes=True, build_scene_graph=True)
T = r.get_transform("tip", "king")
print(T[0, 3], T[1, 3], T[2, 3], sum(l.inertial.mass for l in r.robot.links if l.inertial))
"#;
    let urdf = Path::new(env!("CARGO_MANIFEST_DIR")).join("model/gangway.urdf");
    let out = std::process::Command::new(python)
        .arg("-c")
        .arg(script)
        .arg(&urdf)
        .output()
        .expect("the peers' Python runs");
    assert!(
        out.status.success(),
        "yourdfpy failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Vec<f64> = String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    // Table 2.1: parked tip at (L2 + L3, 0, L1 + L4) from the slew bearing.
    assert!(
        (v[0] - 20.0).abs() < 1e-9 && v[1].abs() < 1e-9 && (v[2] - 2.477).abs() < 1e-9,
        "{v:?}"
    );
    let total: f64 = common::model()
        .mechanism
        .links
        .iter()
        .map(|l| l.mass_kg)
        .sum();
    assert!((v[3] - total).abs() < 1e-6, "{v:?}");
}

/// `m` applied to the shipped URDF, loaded: the one-line error.
fn urdf_error(from: &str, to: &str) -> String {
    assert!(URDF.contains(from), "fixture {from}");
    let urdf = URDF.replacen(from, to, 1);
    match Model::from_sources("bad.urdf", &urdf, "gangway.toml", TOML, None) {
        Err(e) => one_line(&e),
        Ok(_) => panic!("{to} was accepted"),
    }
}

/// The model's physics, checked where it is read, in the URDF's own terms: an inertia
/// tensor that no body has (indefinite, or breaking the triangle inequalities of its
/// principal moments), numbers beyond physical bounds, origins with absurd angles, axes that
/// are not numbers, and a chain that is not the gangway's.
#[test]
fn a_urdf_that_no_gangway_could_have_is_refused_naming_link_field_and_value() {
    let boom = r#"<inertia ixx="2365" ixy="0" ixz="0" iyy="156321" iyz="0" izz="157457"/>"#;
    let e = urdf_error(
        boom,
        r#"<inertia ixx="2365" ixy="200000" ixz="0" iyy="156321" iyz="0" izz="157457"/>"#,
    );
    // ixy² > ixx iyy: the principal moments are (ixx + iyy)/2 ± √(((ixx − iyy)/2)² + ixy²)
    // and izz: (2365 + 156321)/2 − √(76978² + 200000²) = −134 960.
    assert_eq!(
        e,
        "bad.urdf: link \"boom\" inertia ixy = 200000: makes the tensor indefinite (principal moments -1.34960e5, 1.57457e5, 2.93646e5 kg·m²)"
    );
    let e = urdf_error(
        boom,
        r#"<inertia ixx="400000" ixy="0" ixz="0" iyy="156321" iyz="0" izz="157457"/>"#,
    );
    assert!(
        e.contains("link \"boom\" inertia ixx = 400000: breaks the triangle inequality"),
        "{e}"
    );
    for (to, says) in [
        (
            r#"ixx="2365" ixy="1e20""#,
            "link \"boom\" inertia ixy = 1e20: must be finite and within",
        ),
        (r#"ixx="2365" ixy="nan""#, "link \"boom\" inertia ixy = NaN"),
    ] {
        let e = urdf_error(r#"ixx="2365" ixy="0""#, to);
        assert!(e.starts_with("bad.urdf: ") && e.contains(says), "{e}");
    }
    let e = urdf_error(r#"<mass value="4114"/>"#, r#"<mass value="-1"/>"#);
    assert!(e.contains("link \"boom\" inertial mass = -1"), "{e}");
    let e = urdf_error(
        r#"<origin xyz="9.953 0.048 0.089" rpy="0 0 0"/>"#,
        r#"<origin xyz="9.953 0.048 0.089" rpy="0 -1e308 0"/>"#,
    );
    assert_eq!(
        e,
        "bad.urdf: link \"boom\" inertial origin rpy[1] = -1e308: must be finite and within one turn, ±2π rad"
    );
    let e = urdf_error(
        r#"<origin xyz="0.040 0 2.187" rpy="0 0 0"/>"#,
        r#"<origin xyz="0.040 inf 2.187" rpy="0 0 0"/>"#,
    );
    assert!(e.contains("joint \"luff\" origin xyz[1] = inf"), "{e}");
    let e = urdf_error(r#"<axis xyz="0 -1 0"/>"#, r#"<axis xyz="0 nan 0"/>"#);
    assert!(e.contains("joint \"luff\" axis"), "{e}");
    // The chain: the telescope must hang on the boom, the tip on the telescope.
    let e = urdf_error(
        r#"<parent link="boom"/>
    <child link="telescope"/>"#,
        r#"<parent link="king"/>
    <child link="telescope"/>"#,
    );
    assert!(
        e.contains("joint \"telescope\" must hang on \"boom\""),
        "{e}"
    );
}

/// The two mutations that hung the twin (a huge inertial angle, a tensor that is not
/// positive definite): one clear line each, exit 2, well under a second, from every command
/// that reads the model.
#[test]
fn the_mutations_that_hung_the_twin_are_one_line_in_well_under_a_second() {
    let dir = std::env::temp_dir().join(format!("gangway-hung-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("model");
    for f in ["gangway.toml", "control.toml"] {
        std::fs::copy(root.join(f), dir.join(f)).unwrap();
    }
    for (from, to, says) in [
        (
            r#"<origin xyz="9.953 0.048 0.089" rpy="0 0 0"/>"#,
            r#"<origin xyz="9.953 0.048 0.089" rpy="0 -1e308 0"/>"#,
            "rpy[1] = -1e308",
        ),
        (
            r#"ixx="2365" ixy="0""#,
            r#"ixx="2365" ixy="99999999999999999999""#,
            "ixy = 1e20",
        ),
        (
            r#"ixx="2365" ixy="0""#,
            r#"ixx="2365" ixy="99999""#,
            "makes the tensor indefinite",
        ),
    ] {
        std::fs::write(dir.join("gangway.urdf"), URDF.replacen(from, to, 1)).unwrap();
        for cmd in [
            &[
                "run",
                "--scenario",
                "luff-step",
                "--no-record",
                "--duration",
                "2",
            ][..],
            &[
                "inertia",
                "--slew-deg",
                "0",
                "--luff-deg",
                "0",
                "--tele-m",
                "0",
            ],
            &["static"],
            &["sizing"],
            &["crosscheck", "--scenario", "luff-step"],
        ] {
            let t = std::time::Instant::now();
            let o = std::process::Command::new(env!("CARGO_BIN_EXE_gangway"))
                .arg("--model")
                .arg(&dir)
                .args(cmd)
                .output()
                .unwrap();
            let elapsed = t.elapsed().as_secs_f64();
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{cmd:?}: {err}");
            assert_eq!(err.trim().lines().count(), 1, "{err}");
            assert!(
                err.contains("gangway.urdf: link \"boom\"") && err.contains(says),
                "{err}"
            );
            assert!(elapsed < 1.0, "{cmd:?} took {elapsed} s");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `[plant_alarms]` reads bar and l/min from the file and holds Pa and m³/s inside; an
/// error quotes the file's number in the file's unit.
#[test]
fn plant_alarm_thresholds_are_si_inside_and_the_file_units_at_the_edge() {
    let text = include_str!("../model/gangway.toml");
    let value = |key| common::toml_number(text, key);
    let a = Model::embedded().unwrap().params.plant_alarms;
    assert_eq!(a.cavitation_pa, value("cavitation_bar") * 1e5);
    assert_eq!(a.over_pressure_pa, value("over_pressure_bar") * 1e5);
    assert_eq!(a.relief_flow_m3_s, value("relief_flow_l_min") / 60_000.0);
    let e = load_toml(&text.replace("over_pressure_bar = 280.0", "over_pressure_bar = -280.0"));
    assert!(
        one_line(&e).starts_with("test.toml: plant_alarms.over_pressure_bar = -280:"),
        "{e}"
    );
    let e = load_toml(&text.replace(
        "contact_band_n = [2000.0, 6000.0]",
        "contact_band_n = [7000.0, 6000.0]",
    ));
    assert!(
        one_line(&e).contains(
            "plant_alarms.contact_band_n[0] = 7000: must be smaller than plant_alarms.contact_band_n[1] = 6000"
        ),
        "{e}"
    );
}
