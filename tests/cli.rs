//! The `gangway` binary: JSON forms, and bad input as one line on stderr with exit code 2.

mod common;

use common::{assert_abs, assert_rel};
use gangway::base::axis::Axis;
use gangway::sim::plant::Backend;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn gangway(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(args)
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = gangway(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Exit code 2, no panic, and exactly one line on stderr, which is returned.
fn refused(args: &[&str]) -> String {
    let out = gangway(args);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "one line: {stderr}");
    stderr
}

#[test]
fn sizing_json_has_the_documented_keys() {
    let v = json(&["sizing", "--json"]);
    for axis in ["slew", "luffing"] {
        for key in ["delta_p_bar", "angular_speed_rad_s", "linear_speed_m_s"] {
            assert!(v[axis][key].is_f64(), "{axis}.{key}");
        }
    }
    assert!(v["telescope"]["delta_p_bar"].is_f64() && v["telescope"]["linear_speed_m_s"].is_f64());
    assert!(v["assumptions"]["heel_deg"].is_f64());
    // Table 3.4 within the manual's 1 % (tests/sizing.rs checks every axis).
    assert!((v["luffing"]["delta_p_bar"].as_f64().unwrap() - 235.0).abs() < 2.35);
}

#[test]
fn inertia_json_has_the_documented_keys() {
    let v = json(&[
        "inertia",
        "--slew-deg",
        "30",
        "--luff-deg",
        "-10",
        "--tele-m",
        "5",
        "--heel-deg",
        "3",
        "--json",
    ]);
    assert_eq!(v["pose"]["luff_deg"].as_f64().unwrap(), -10.0);
    let m = v["mass_matrix"].as_array().unwrap();
    assert_eq!(m.len(), 3);
    assert!((m[2][2].as_f64().unwrap() - 2911.0).abs() < 1e-6);
    assert_eq!(m[0][1], m[1][0]);
    assert_eq!(v["gravity_load"].as_array().unwrap().len(), 3);
    for key in [
        "slew_inertia_kgm2",
        "luff_inertia_kgm2",
        "luff_cylinder_mass_kg",
        "telescope_mass_kg",
    ] {
        assert!(v["equivalent"][key].is_f64(), "{key}");
    }
    for key in [
        "slew_inertia",
        "luff_inertia",
        "luff_cylinder_mass",
        "telescope_mass",
    ] {
        assert!(v["relative_difference"][key].is_f64(), "{key}");
    }
}

#[test]
fn pose_outside_the_limits_is_refused() {
    let e = refused(&[
        "inertia",
        "--slew-deg",
        "0",
        "--luff-deg",
        "20",
        "--tele-m",
        "0",
    ]);
    assert!(
        e.contains("--luff-deg = 20") && e.contains("[-15, 15]"),
        "{e}"
    );
    let e = refused(&[
        "inertia",
        "--slew-deg",
        "0",
        "--luff-deg",
        "0",
        "--tele-m",
        "10.5",
    ]);
    assert!(
        e.contains("--tele-m = 10.5") && e.contains("[0, 10]"),
        "{e}"
    );
    let e = refused(&[
        "inertia",
        "--slew-deg",
        "NaN",
        "--luff-deg",
        "0",
        "--tele-m",
        "0",
    ]);
    assert!(e.contains("--slew-deg = NaN"), "{e}");
    let e = refused(&[
        "inertia",
        "--slew-deg",
        "0",
        "--luff-deg",
        "0",
        "--tele-m",
        "0",
        "--heel-deg",
        "inf",
    ]);
    assert!(e.contains("--heel-deg = inf"), "{e}");
    refused(&[
        "inertia",
        "--slew-deg",
        "zero",
        "--luff-deg",
        "0",
        "--tele-m",
        "0",
    ]);
}

/// A copy of `model/` in a temporary folder, with `edit` applied to the named file.
fn edited_model(name: &str, file: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("model");
    let dir = std::env::temp_dir().join(format!("gangway-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["gangway.urdf", "gangway.toml", "control.toml"] {
        let text = std::fs::read_to_string(src.join(f)).unwrap();
        let text = if f == file { edit(text) } else { text };
        std::fs::write(dir.join(f), text).unwrap();
    }
    dir
}

#[test]
fn bad_model_files_are_refused_with_file_field_and_value() {
    let dir = edited_model("rod", "gangway.toml", |t| {
        t.replace("rod_diameter_m = 0.175", "rod_diameter_m = 0.25")
    });
    let e = refused(&["--model", dir.to_str().unwrap(), "sizing"]);
    assert!(
        e.contains("gangway.toml: luffing.cylinder.rod_diameter_m = 0.25: must be smaller"),
        "{e}"
    );

    let dir = edited_model("cycle", "control.toml", |t| {
        t.replace("cycle_s = 0.001", "cycle_s = -1")
    });
    let e = refused(&["--model", dir.to_str().unwrap(), "sizing"]);
    assert!(
        e.contains("control.toml: cycle_s = -1: must be within [0.0001, 0.1]"),
        "{e}"
    );

    let dir = edited_model("typo", "gangway.toml", |t| {
        t.replace("[contact]", "[contact]\nstifness = 1")
    });
    let e = refused(&["--model", dir.to_str().unwrap(), "sizing"]);
    assert!(e.contains("gangway.toml:") && e.contains("stifness"), "{e}");

    let dir = edited_model("urdf", "gangway.urdf", |t| {
        t.replace("<mass value=\"4114\"/>", "<mass value=\"-4114\"/>")
    });
    let e = refused(&["--model", dir.to_str().unwrap(), "sizing"]);
    assert!(
        e.contains("gangway.urdf: link \"boom\" inertial mass = -4114"),
        "{e}"
    );

    let e = refused(&["--model", "/nonexistent/model", "sizing"]);
    assert!(
        e.contains("/nonexistent/model/gangway.urdf: cannot read"),
        "{e}"
    );
}

#[test]
fn static_json_has_the_documented_keys_and_the_parked_load_pressure() {
    for dynamics in ["multibody", "equivalent"] {
        let v = json(&["static", "--dynamics", dynamics, "--json"]);
        for key in ["chamber_a_bar", "chamber_b_bar", "load_pressure_bar"] {
            assert!(v["luff"][key].is_f64(), "luff.{key}");
        }
        for circuit in ["slew", "telescope"] {
            for key in ["port_a_bar", "port_b_bar", "delta_p_bar"] {
                assert!(v[circuit][key].is_f64(), "{circuit}.{key}");
            }
        }
        for key in ["slew_torque_nm", "luff_torque_nm", "telescope_force_n"] {
            assert!(v["joint_loads"][key].is_f64(), "joint_loads.{key}");
        }
        assert_eq!(v["settled"], true);
        // Eq. 2.78 at the parked pose: 717 297.5 N·m / 2.1252 m / (π/4 · 0.25²) = 68.76 bar.
        // 68.759 bar by hand (tests/plant.rs), to 1e-5 as the manual claims.
        let p = v["luff"]["load_pressure_bar"].as_f64().unwrap();
        assert!((p - 68.759).abs() < 1e-3, "{dynamics}: {p}");
    }
}

#[test]
fn static_is_the_gangway_alone_unless_the_turbine_is_asked_for() {
    let pose = ["static", "--luff-deg", "10", "--tele-m", "5", "--json"];
    let alone = json(&pose);
    assert_eq!(alone["settled"], true, "{alone}");
    assert_eq!(alone["turbine"], false);
    assert!(alone.get("contact_force_n").is_none(), "{alone}");
    let tele = alone["settled_pose"]["telescope_m"].as_f64().unwrap();
    assert!((tele - 5.0).abs() <= 1e-3, "{tele}");
    for key in [
        "slew_torque_nm",
        "luff_torque_nm",
        "luff_cylinder_force_n",
        "telescope_force_n",
    ] {
        assert_eq!(alone["stop_loads"][key], 0.0, "stop_loads.{key}");
    }
    // The turbine stands where the landing needs it: the tip reaches into it and is pushed
    // back, which the report says instead of answering for another pose.
    let with = json(&[&pose[..], &["--turbine"]].concat());
    assert_eq!(with["settled"], false, "{with}");
    // Contact begins at 2.7 m (36 − 3 − 0.3 − 30): it was pushed back to there or beyond.
    let d = with["settled_pose"]["telescope_m"].as_f64().unwrap();
    assert!(d <= 2.7, "{with}");
    // The force it reports is the contact law's at the pose it reports: the tip by hand
    // from Table 2.1 (L2 + (L3 + d) cos θ − L4 sin θ out of the slew axis, 10 m forward on
    // the vessel), the turbine's surface at 36 − 3 m, the bumper's ball 0.3 m: a spring
    // k δ in contact, nothing clear of it.
    let theta = with["settled_pose"]["luff_deg"]
        .as_f64()
        .unwrap()
        .to_radians();
    let tip_x = 10.0 + 0.040 + (19.960 + d) * theta.cos() - 0.290 * theta.sin();
    let depth = tip_x + 0.3 - 33.0;
    let f = with["contact_force_n"].as_f64().unwrap();
    if depth < 0.0 {
        assert_eq!(f, 0.0, "clear of the turbine by {} m: {with}", -depth);
    } else {
        assert!(
            (f - 1e5 * depth).abs() <= 0.1 * 1e5 * depth,
            "{f} N at {depth} m: {with}"
        );
    }
    let reason = with["reason"].as_str().unwrap();
    assert!(reason.contains("telescope drifted 5.000 →"), "{reason}");
}

#[test]
fn static_refuses_poses_outside_the_limits_and_unknown_backends() {
    let e = refused(&["static", "--luff-deg", "16"]);
    assert!(e.contains("--luff-deg = 16"), "{e}");
    let e = refused(&["static", "--dynamics", "rigid"]);
    assert!(e.contains("rigid"), "{e}");
}

#[test]
fn crosscheck_reports_every_signal_on_both_backends() {
    let v = json(&["crosscheck", "--scenario", "luff-step", "--json"]);
    let d = v["differences"].as_array().unwrap();
    assert_eq!(d.len(), 9);
    // The luff angle's row against the two backends stepped here, outside the command.
    let model = gangway::Model::embedded().unwrap();
    let scenario = gangway::scenario::Scenario::load(&model, "luff-step").unwrap();
    let run = |backend| {
        let mut s = scenario.simulation(&model, backend).unwrap();
        let mut luff = vec![];
        while s.time_s() < scenario.duration_s() - 1e-9 {
            s.step(&scenario.timeline().at(s.time_s())).unwrap();
            luff.push((s.time_s(), s.joints().positions.luff_angle_rad.to_degrees()));
        }
        luff
    };
    let (mb, eq) = (run(Backend::Multibody), run(Backend::Equivalent));
    let (worst, at) = mb
        .iter()
        .zip(&eq)
        .map(|(m, e)| ((e.1 - m.1).abs(), m.0))
        .fold((0.0, 0.0), |best, x| if x.0 > best.0 { x } else { best });
    let rms = (mb
        .iter()
        .zip(&eq)
        .map(|(m, e)| (e.1 - m.1).powi(2))
        .sum::<f64>()
        / mb.len() as f64)
        .sqrt();
    let row = d
        .iter()
        .find(|r| r["signal"].as_str().unwrap().starts_with("luff"))
        .unwrap();
    assert!(worst > 1e-4, "the backends differ: {worst} deg");
    assert_rel("max |diff|", row["max_abs"].as_f64().unwrap(), worst, 1e-9);
    assert_rel("rms", row["rms"].as_f64().unwrap(), rms, 1e-9);
    assert_abs("at", row["time_of_max_s"].as_f64().unwrap(), at, 1e-9, "s");
    let e = refused(&["crosscheck", "--scenario", "nope"]);
    assert!(
        e.contains("--scenario = nope") && e.contains("luff-step"),
        "{e}"
    );
}

#[test]
fn run_writes_scenario_rrd_here_and_a_summary_with_the_documented_keys() {
    let dir = std::env::temp_dir().join(format!("gangway-cli-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args([
            "run",
            "--scenario",
            "luff-step",
            "--duration",
            "2",
            "--summary",
            "s.json",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::metadata(dir.join("luff-step.rrd")).unwrap().len() > 10_000);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("s.json")).unwrap()).unwrap();
    let sim = v["sim_time_s"].as_f64().unwrap();
    let wall = v["wall_time_s"].as_f64().unwrap();
    assert!((sim - 2.0).abs() < 1e-9, "{sim}");
    assert!((v["real_time_factor"].as_f64().unwrap() - sim / wall).abs() < 1e-6 * sim / wall);
    assert_eq!(v["backend"], "multibody");
    assert_eq!(v["mechanics_step_s"], 0.002);
    assert_eq!(v["interrupted"], false);
    assert_eq!(v["controller"], "valves");
    // The same 2 s stepped here, outside the runner: the summary's luff A peak and mean and
    // the luff range are those of its own steps (the mean over the steps' ends).
    let model = gangway::Model::embedded().unwrap();
    let scenario = gangway::scenario::Scenario::load(&model, "luff-step").unwrap();
    let mut s = scenario.simulation(&model, scenario.backend()).unwrap();
    let (mut peak, mut sum, mut n) = (0.0f64, 0.0, 0);
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    while s.time_s() < 2.0 - 1e-9 {
        s.step(&scenario.timeline().at(s.time_s())).unwrap();
        let p = s.circuit(Axis::Luff).actuator_a_pressure_pa() / 1e5;
        (peak, sum, n) = (peak.max(p), sum + p, n + 1);
        let luff = s.joints().positions.luff_angle_rad.to_degrees();
        (low, high) = (low.min(luff), high.max(luff));
    }
    let a = &v["luffing"]["port_a"];
    assert_rel("luff A peak", a["peak_bar"].as_f64().unwrap(), peak, 1e-12);
    assert_rel(
        "luff A mean",
        a["mean_bar"].as_f64().unwrap(),
        sum / n as f64,
        1e-9,
    );
    let luff = &v["joint_ranges"]["luff_deg"];
    assert_abs("luff min", luff["min"].as_f64().unwrap(), low, 1e-12, "deg");
    assert_rel("luff max", luff["max"].as_f64().unwrap(), high, 1e-12);
    // The step lifts the boom (half command from 1 s), and nothing reaches the turbine.
    assert!(high > 0.5, "{high}");
    assert_eq!(v["peak_contact_force_n"], 0.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn tune_refuses_bad_arguments_in_one_line() {
    for (arg, v, said) in [
        (
            "--sea",
            "nan:8:150",
            "--sea = nan:8:150: hs_m = NaN: must be within (0, 20] m",
        ),
        (
            "--sea",
            "-1:8:150",
            "--sea = -1:8:150: hs_m = -1: must be within (0, 20] m",
        ),
        (
            "--sea",
            "2:0:150",
            "--sea = 2:0:150: tp_s = 0: must be within (0, 30] s",
        ),
        (
            "--sea",
            "2:8:400",
            "--sea = 2:8:400: heading_deg = 400: must be within (-360, 360] deg",
        ),
        ("--sea", "2:8", "--sea = 2:8: write HS:TP:HEADING"),
        (
            "--sea",
            "2:x:150",
            "--sea = 2:x:150: tp_s = x is not a number",
        ),
        (
            "--duration-s",
            "inf",
            "--duration-s = inf: must be within (0, 10800] s",
        ),
    ] {
        let e = refused(&["tune", arg, v]);
        assert!(e.contains(said), "{e}");
    }
    assert!(refused(&["tune", "--iterations", "0"]).contains("--iterations = 0"));
}

#[test]
fn run_refuses_bad_arguments_and_missing_peers_in_one_line() {
    let run = |extra: &[&str]| {
        let mut args = vec!["run", "--scenario", "luff-step", "--no-record"];
        args.extend_from_slice(extra);
        refused(&args)
    };
    assert!(run(&["--duration", "nan"]).contains("--duration = NaN"));
    assert!(run(&["--duration", "-1"]).contains("--duration = -1"));
    assert!(run(&["--heel-deg", "90"]).contains("--heel-deg = 90"));
    assert!(run(&["--sea", "stormy"]).contains("--sea = stormy"));
    assert!(run(&["--dynamics", "rigid"]).contains("rigid"));
    for hz in ["0", "nan", "1000"] {
        let e = run(&["--plots-hz", hz]);
        assert!(
            e.contains("--plots-hz = ") && e.contains("(0, 500] Hz"),
            "{e}"
        );
    }
    let e = refused(&["run", "--scenario", "luff-step", "--connect", "notaurl"]);
    assert!(e.contains("--connect = notaurl"), "{e}");
    // Nothing listens on port 1: a missing viewer is an error, not a silent retry.
    let e = refused(&[
        "run",
        "--scenario",
        "luff-step",
        "--connect",
        "rerun+http://127.0.0.1:1/proxy",
    ]);
    assert!(e.contains("no viewer there"), "{e}");
    let e = refused(&[
        "run",
        "--scenario",
        "luff-step",
        "--out",
        "/nonexistent/x.rrd",
    ]);
    assert!(e.contains("/nonexistent/x.rrd: cannot write"), "{e}");
    // A file that takes no data (a full disk): the writer's error ends the run, for either
    // encoding, rather than being logged and lost.
    for compression in ["lz4", "off"] {
        let e = refused(&[
            "run",
            "--scenario",
            "luff-step",
            "--compression",
            compression,
            "--out",
            "/dev/full",
        ]);
        assert!(
            e.contains("/dev/full: cannot write") && e.contains("No space left"),
            "{e}"
        );
    }
    let e = run(&["--summary", "/nonexistent/s.json"]);
    assert!(e.contains("/nonexistent/s.json: cannot write"), "{e}");
    let e = refused(&["run", "--scenario", "no-such-scenario"]);
    assert!(
        e.contains("--scenario = no-such-scenario") && e.contains("landing"),
        "{e}"
    );
}

#[test]
fn bench_json_has_the_documented_keys() {
    // The full bench takes seconds; its keys are what this checks, not its speed.
    let v = json(&["bench", "--json"]);
    for key in [
        "multibody_rtf",
        "equivalent_rtf",
        "multibody_rtf_recording",
        "equivalent_rtf_recording",
        "mechanics_step_s",
        "hydraulic_step_s",
        "hydraulic_substeps",
        "multibody_recording_overhead_percent",
        "equivalent_recording_overhead_percent",
        "multibody_rtf_plc",
        "plc_cost_percent",
        "hydraulic_steps_per_s",
        "multibody_mechanics_steps_per_s",
        "equivalent_mechanics_steps_per_s",
        "controller_cycles_per_s",
    ] {
        // Recording's overhead is a difference of two wall times: any sign; the rest > 0.
        let x = v[key].as_f64().unwrap_or(f64::NAN);
        let ok = if key.ends_with("overhead_percent") {
            x.is_finite()
        } else {
            x.is_finite() && x > 0.0
        };
        assert!(ok, "{key}: {v}");
    }
}

#[test]
fn realtime_paces_sim_time_to_wall_time() {
    let dir = std::env::temp_dir().join(format!("gangway-cli-rt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let s = dir.join("s.json");
    let out = gangway(&[
        "run",
        "--scenario",
        "luff-step",
        "--duration",
        "1.5",
        "--realtime",
        "--no-record",
        "--summary",
        s.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&s).unwrap()).unwrap();
    // Never ahead of the wall clock: the run cannot end before its simulated time has passed.
    assert!(v["wall_time_s"].as_f64().unwrap() >= 1.5 - 0.002, "{v}");
    assert!(v["real_time_factor"].as_f64().unwrap() <= 1.0 + 1e-3, "{v}");
    assert!(v["missed_deadlines"].as_u64().is_some());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn spawn_without_a_viewer_on_path_is_one_line() {
    let out = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args([
            "run",
            "--scenario",
            "luff-step",
            "--spawn",
            "--duration",
            "1",
        ])
        .env("PATH", "/nonexistent")
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("--spawn") && stderr.contains("rerun-sdk==0.36.3"),
        "{stderr}"
    );
}

#[test]
fn run_help_lists_every_shipped_scenario() {
    for command in ["run", "crosscheck"] {
        let out = gangway(&[command, "--help"]);
        assert!(out.status.success());
        // Clap wraps long help: compare with the whitespace folded.
        let help = String::from_utf8(out.stdout).unwrap();
        let folded: String = help.split_whitespace().collect::<Vec<_>>().join(" ");
        for (name, _) in gangway::scenario::EMBEDDED {
            assert!(
                folded.contains(name),
                "{command} --help lacks {name}:\n{help}"
            );
        }
    }
}

#[test]
fn stepping_out_of_range_names_the_file_actually_read() {
    // Zero substeps would freeze the hydraulics; the error names the file under --model,
    // not the embedded one.
    let dir = edited_model("substeps", "gangway.toml", |t| {
        t.replace("hydraulic_substeps = 2", "hydraulic_substeps = 0")
    });
    let e = refused(&["--model", dir.to_str().unwrap(), "sizing"]);
    let file = dir.join("gangway.toml");
    assert!(
        e.contains(&format!(
            "{}: simulation.hydraulic_substeps = 0: must be within [1, 1000]",
            file.display()
        )),
        "{e}"
    );
    let dir = edited_model("step", "gangway.toml", |t| {
        t.replace("mechanics_step_s = 0.002", "mechanics_step_s = 0.5")
    });
    let e = refused(&["--model", dir.to_str().unwrap(), "sizing"]);
    assert!(e.contains("simulation.mechanics_step_s = 0.5"), "{e}");
}

/// The files below `dir`, by their path relative to it, with their text.
fn tree(dir: &Path) -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let text = std::fs::read_to_string(&path).unwrap();
                files.push((path.strip_prefix(dir).unwrap().to_path_buf(), text));
            }
        }
    }
    files.sort();
    files
}

#[test]
fn the_committed_cli_reference_and_man_pages_are_what_the_code_generates() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("docs-generated");
    let _ = std::fs::remove_dir_all(&out);
    let run = gangway(&["docs", "--out", out.to_str().unwrap()]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    let generated = tree(&out);
    let mut committed: Vec<(PathBuf, String)> = tree(&docs.join("man"))
        .into_iter()
        .map(|(p, t)| (Path::new("man").join(p), t))
        .collect();
    for file in ["cli.md", "parameters.md", "scenario-file.md"] {
        committed.push((
            PathBuf::from(file),
            std::fs::read_to_string(docs.join(file)).unwrap(),
        ));
    }
    committed.sort();
    let names = |v: &[(PathBuf, String)]| v.iter().map(|(p, _)| p.clone()).collect::<Vec<_>>();
    assert_eq!(
        names(&generated),
        names(&committed),
        "docs/man, docs/cli.md, docs/parameters.md and docs/scenario-file.md: other files"
    );
    for ((path, new), (_, old)) in generated.iter().zip(&committed) {
        assert!(
            new == old,
            "docs/{} differs from what `gangway docs --out docs` writes: run it and commit",
            path.display()
        );
    }
    // Every subcommand is in the reference, and its help text is clap's.
    let reference = &committed
        .iter()
        .find(|(p, _)| p == Path::new("cli.md"))
        .unwrap()
        .1;
    for sub in [
        "run",
        "crosscheck",
        "hil",
        "operability",
        "operability merge",
        "bench",
        "static",
    ] {
        assert!(reference.contains(&format!("## `gangway {sub}`")), "{sub}");
    }
    let help = String::from_utf8(gangway(&["run", "--help"]).stdout).unwrap();
    let first = help.lines().next().unwrap();
    assert!(reference.contains(first), "{first}");
}

/// The dotted keys of every value (not table) in `t`, arrays of tables left whole.
fn keys(prefix: &str, t: &toml::Table, out: &mut Vec<String>) {
    for (k, v) in t {
        let key = format!("{prefix}{k}");
        match v {
            toml::Value::Table(sub) => keys(&format!("{key}."), sub, out),
            _ => out.push(key),
        }
    }
}

#[test]
fn the_scenario_reference_lists_every_field_of_the_shipped_scenarios() {
    // Every key a shipped scenario holds (arrays of tables entry by entry) is a row of
    // docs/scenario-file.md, under its table's heading.
    let reference = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/scenario-file.md"),
    )
    .unwrap();
    let row = |table: &str, key: &str| {
        let heading = match table {
            "" => "## The top level".to_string(),
            "vessel.sea" => "## `[vessel] sea = { … }`".to_string(),
            "operator" | "faults" => format!("## `[[{table}]]`"),
            t => format!("## `[{t}]`"),
        };
        let section = reference
            .split("\n## ")
            .find(|s| format!("## {s}").starts_with(&heading))
            .unwrap_or_else(|| panic!("no section {heading}"));
        section.contains(&format!("\n| `{key}` |"))
    };
    let mut seen = 0;
    for (name, text) in gangway::scenario::EMBEDDED {
        let file: toml::Table = toml::from_str(text).unwrap();
        let mut found = Vec::new();
        for (k, v) in &file {
            match v {
                toml::Value::Array(entries) if entries.iter().all(toml::Value::is_table) => {
                    for e in entries {
                        keys(&format!("{k}."), e.as_table().unwrap(), &mut found);
                    }
                }
                toml::Value::Table(t) => keys(&format!("{k}."), t, &mut found),
                _ => found.push(k.clone()),
            }
        }
        for key in found {
            let (table, field) = key.rsplit_once('.').unwrap_or(("", &key));
            assert!(
                row(table, field),
                "{name}: {key} is not in docs/scenario-file.md"
            );
            seen += 1;
        }
    }
    assert!(seen > 100, "{seen} keys");
}

#[test]
fn the_parameter_reference_lists_every_field_of_the_shipped_files() {
    // The reference is generated from the declarations; the shipped files are read by
    // them too, so every key the files hold must be in it, and every table of the
    // reference must be one of theirs (gangway.toml's top level is listed by hand).
    let model = gangway::Model::embedded().unwrap();
    for (name, text, reference) in [
        (
            "gangway.toml",
            model.params_text(),
            gangway::params::Params::reference(),
        ),
        (
            "control.toml",
            model.control_text(),
            gangway::params::ControlParams::reference(""),
        ),
    ] {
        let table: toml::Table = toml::from_str(text).unwrap();
        let mut shipped = Vec::new();
        keys("", &table, &mut shipped);
        let documented: Vec<&str> = reference.iter().map(|f| f.key.as_str()).collect();
        for key in shipped.iter().filter(|k| !k.starts_with("sea_states.")) {
            assert!(
                documented.contains(&key.as_str()),
                "{name}: {key} is not in the reference"
            );
        }
        for f in &reference {
            let top = f.key.split('.').next().unwrap();
            assert!(
                !f.key.contains('.') || table.contains_key(top),
                "{name}: the reference's table {top} is not the file's"
            );
            assert!(
                !f.doc.is_empty() || f.kind != "number",
                "{name}: {} has no doc",
                f.key
            );
        }
        assert!(reference.len() > 20, "{name}: {} fields", reference.len());
    }
}
