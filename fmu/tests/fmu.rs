//! The FMUs: the instance in Rust (rollback bit for bit, reset, refusals, the vessel's
//! motion from inputs against the values sent), the model description against its
//! declaration, and the packaged FMUs through FMPy (validation, simulation, reset,
//! rollback, bad input, equality with `gangway run`).

#[path = "../../tests/python_peers/mod.rs"]
mod python_peers;

use std::path::{Path, PathBuf};
use std::process::Command;

use gangway_fmu::model_description::model_description;
use gangway_fmu::variables::{variables, Causality, Value};
use gangway_fmu::{Instance, Kind};

fn var(kind: Kind, name: &str) -> &'static gangway_fmu::variables::Variable {
    variables(kind)
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is not a variable of {kind:?}"))
}

/// Every Real output of `i`.
fn reals(i: &Instance) -> Vec<f64> {
    variables(i.kind)
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter_map(|v| v.real(i))
        .collect()
}

fn steps(i: &mut Instance, n: usize, h: f64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| {
            let t = i.time_s();
            i.do_step(t, h).unwrap();
            reals(i)
        })
        .collect()
}

fn twin(backend: &str) -> Instance {
    let mut i = Instance::new(Kind::Twin, None);
    var(Kind::Twin, "backend")
        .set_string(&mut i, backend)
        .unwrap();
    var(Kind::Twin, "buttons").set_integer(&mut i, 1).unwrap();
    i.initialize().unwrap();
    i
}

#[test]
fn a_run_rolled_back_and_stepped_again_equals_the_run_that_never_rolled_back() {
    for backend in ["multibody", "equivalent"] {
        let mut i = twin(backend);
        steps(&mut i, 200, 0.002);
        let saved = i.snapshot().unwrap();
        let ahead = steps(&mut i, 300, 0.002);
        let mut back = saved.snapshot().unwrap();
        let replay = steps(&mut back, 300, 0.002);
        assert_eq!(ahead, replay, "{backend}");
        // The run moved in between (AMC holds the tip while the vessel heaves), so the
        // equality is not two idle runs.
        let at = variables(Kind::Twin)
            .iter()
            .filter(|v| v.causality == Causality::Output && v.real(&i).is_some())
            .position(|v| v.name == "mru_heave_m")
            .unwrap();
        let heave = |r: &Vec<f64>| r[at];
        assert!(
            (heave(&ahead[0]) - heave(&ahead[299])).abs() > 1e-3,
            "{backend}: the vessel did not move"
        );
    }
}

#[test]
fn a_reset_instance_runs_as_a_fresh_one() {
    let mut fresh = twin("multibody");
    let first = steps(&mut fresh, 100, 0.002);
    fresh.reset();
    var(Kind::Twin, "backend")
        .set_string(&mut fresh, "multibody")
        .unwrap();
    var(Kind::Twin, "buttons")
        .set_integer(&mut fresh, 1)
        .unwrap();
    fresh.initialize().unwrap();
    assert_eq!(steps(&mut fresh, 100, 0.002), first);
}

#[test]
fn a_step_off_the_grid_or_off_the_clock_is_refused_and_changes_nothing() {
    let mut i = twin("equivalent");
    steps(&mut i, 5, 0.002);
    let before = reals(&i);
    for (t, h, field) in [
        (0.010, 0.0015, "communicationStepSize"),
        (0.010, 0.0, "communicationStepSize"),
        (0.010, f64::NAN, "communicationStepSize"),
        (0.012, 0.002, "currentCommunicationPoint"),
    ] {
        let e = i.do_step(t, h).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
    assert_eq!(reals(&i), before);
    // Several plant steps at once, and the rounding an importer's t + h brings.
    i.do_step(0.010000000000000002, 0.006000000000000001)
        .unwrap();
    assert_eq!(i.time_s(), 0.016);
}

#[test]
fn a_non_finite_input_and_a_bad_parameter_are_refused_by_name() {
    let mut i = Instance::new(Kind::Plant, None);
    let e = var(Kind::Plant, "luff_effort")
        .set_real(&mut i, f64::NAN)
        .unwrap_err();
    assert!(e.contains("luff_effort") && e.contains("NaN"), "{e}");
    let e = var(Kind::Plant, "tip_x_m")
        .set_real(&mut i, 1.0)
        .unwrap_err();
    assert!(e.contains("output"), "{e}");
    var(Kind::Plant, "backend")
        .set_string(&mut i, "rigid")
        .unwrap();
    let e = i.initialize().unwrap_err().to_string();
    assert!(e.contains("backend") && e.contains("rigid"), "{e}");
    let mut i = Instance::new(Kind::Plant, None);
    var(Kind::Plant, "overrides")
        .set_string(&mut i, "model.directional_valve.bandwidth_hz = -3.0")
        .unwrap();
    let e = i.initialize().unwrap_err().to_string();
    assert!(e.contains("-3"), "{e}");
    assert!(!e.contains('\n'), "{e}");
}

#[test]
fn the_plants_vessel_follows_its_inputs_with_their_rates() {
    // A heave of a sin(wt) sent as position and rate every 10 ms: the motion reference unit
    // reads the position sent at each communication point, exactly, and the rate.
    let mut i = Instance::new(Kind::Plant, None);
    var(Kind::Plant, "vessel_motion_from_inputs")
        .set_boolean(&mut i, true)
        .unwrap();
    i.initialize().unwrap();
    let (a, w, h) = (0.8, 0.6, 0.01);
    let (heave, rate) = (
        var(Kind::Plant, "vessel_heave_m"),
        var(Kind::Plant, "vessel_heave_rate_m_s"),
    );
    let mru = var(Kind::Plant, "mru_heave_m");
    let mru_rate = var(Kind::Plant, "mru_heave_rate_m_s");
    for k in 0..200 {
        let t = k as f64 * h;
        heave.set_real(&mut i, a * (w * t).sin()).unwrap();
        rate.set_real(&mut i, a * w * (w * t).cos()).unwrap();
        i.do_step(t, h).unwrap();
        // After the step, at t + h: the pose advanced by the rate held through it.
        let x = mru.real(&i).unwrap();
        let expected = a * (w * t).sin() + a * w * (w * t).cos() * h;
        assert!((x - expected).abs() < 1e-12, "t {t}: {x} vs {expected}");
        let v = mru_rate.real(&i).unwrap();
        assert!((v - a * w * (w * t).cos()).abs() < 1e-12, "t {t}: rate {v}");
    }
}

#[test]
fn the_model_description_lists_each_declared_variable_once_with_its_start() {
    for kind in Kind::ALL {
        let xml = model_description(kind, 0.002);
        let vars = variables(kind);
        let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), vars.len(), "{kind:?}: a name twice");
        let outputs = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count();
        let structure = xml.split("<Outputs>").nth(1).unwrap();
        let structure = structure.split("</Outputs>").next().unwrap();
        assert_eq!(structure.matches("<Unknown").count(), outputs, "{kind:?}");
        assert_eq!(xml.matches("<ScalarVariable").count(), vars.len());
        // Start values: what a fresh instance holds (neither importer applies them).
        let fresh = Instance::new(kind, None);
        for v in vars.iter().filter(|v| v.causality != Causality::Output) {
            let line = xml
                .lines()
                .skip_while(|l| !l.contains(&format!("name=\"{}\"", v.name)))
                .nth(1)
                .unwrap();
            let start = line
                .split("start=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            let shown = match v.get(&fresh) {
                Value::Real(r) => format!("{r:?}"),
                Value::Integer(n) => n.to_string(),
                Value::Boolean(b) => b.to_string(),
                Value::String(s) => s,
            };
            assert_eq!(start, shown, "{kind:?} {}", v.name);
        }
    }
}

/// The three FMUs, packaged by the workspace's own packager into a fresh folder.
fn packaged(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("fmus-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new(env!("CARGO_BIN_EXE_gangway-fmu"))
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gangway-fmu: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for kind in Kind::ALL {
        assert!(dir.join(kind.file_name()).is_file());
    }
    dir
}

/// `fmu/tests/fmpy_checks.py MODE ARGS…` with the peers' Python; its JSON line.
fn check(python: &Path, args: &[&str]) -> String {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fmpy_checks.py");
    let out = Command::new(python)
        .arg(script)
        .args(args)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "fmpy_checks.py {args:?}: {stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{stdout}");
    stdout
}

#[test]
fn fmpy_validates_and_runs_each_fmu() {
    let Some(python) = python_peers::python("fmpy_validates_and_runs_each_fmu") else {
        return;
    };
    let dir = packaged("validate");
    let dir = dir.to_str().unwrap();
    check(&python, &["validate", dir]);
    check(&python, &["simulate", dir]);
}

#[test]
fn through_fmpy_reset_rollback_and_bad_input_behave_as_the_standard_says() {
    let Some(python) = python_peers::python("through_fmpy_reset_rollback") else {
        return;
    };
    let dir = packaged("interface");
    for kind in Kind::ALL {
        check(
            &python,
            &["interface", dir.join(kind.file_name()).to_str().unwrap()],
        );
    }
}

/// The `gangway` binary the workspace built beside this test.
fn gangway_binary() -> PathBuf {
    let exe = Path::new(env!("CARGO_BIN_EXE_gangway-fmu"));
    let g = exe.with_file_name("gangway");
    assert!(
        g.is_file(),
        "{} is missing: build the workspace (cargo test --release --workspace builds it)",
        g.display()
    );
    g
}

#[test]
fn the_whole_twin_through_fmpy_equals_gangway_run() {
    let Some(python) = python_peers::python("the_whole_twin_through_fmpy_equals_gangway_run")
    else {
        return;
    };
    let dir = packaged("equal");
    let summary = dir.join("operation-normal.json");
    let out = Command::new(gangway_binary())
        .args([
            "run",
            "--scenario",
            "operation-normal",
            "--no-record",
            "--summary",
        ])
        .arg(&summary)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gangway run: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../model/scenarios/operation-normal.toml");
    check(
        &python,
        &[
            "equal-cli",
            dir.join("gangway.fmu").to_str().unwrap(),
            summary.to_str().unwrap(),
            scenario.to_str().unwrap(),
        ],
    );
}

/// A `gangway run` of `scenario` with `args`; its summary.
fn gangway_run(scenario: &Path, args: &[&str], summary: &Path) -> serde_json::Value {
    let out = Command::new(gangway_binary())
        .arg("run")
        .arg("--scenario")
        .arg(scenario)
        .args(["--no-record", "--summary"])
        .arg(summary)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gangway run {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(summary).unwrap()).unwrap()
}

fn amc_error_mm(summary: &serde_json::Value) -> (f64, f64) {
    let s = &summary["control"]["amc"]["tip_error_mm"];
    (s["max"].as_f64().unwrap(), s["rms"].as_f64().unwrap())
}

#[test]
fn the_osp_structure_runs_in_libcosim_as_the_coupling_derived_says() {
    let Some(python) =
        python_peers::python("the_osp_structure_runs_in_libcosim_as_the_coupling_derived_says")
    else {
        return;
    };
    use gangway_fmu::osp::{system_structure, BASE_STEP_S};
    let shipped =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../deploy/osp/OspSystemStructure.xml");
    assert_eq!(
        std::fs::read_to_string(&shipped).unwrap(),
        system_structure(""),
        "deploy/osp/OspSystemStructure.xml is not what `gangway-fmu --out` writes"
    );
    let duration_s = 20.0;
    // The in-process reference: operation-normal's plant and PLC with the operator holding
    // AMC from the start, as the structure's controller does.
    let dir = packaged("osp");
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../model/scenarios/operation-normal.toml"),
    )
    .unwrap();
    let head = text.split("[[operator]]").next().unwrap();
    let head = head.replace("duration_s = 165.0", &format!("duration_s = {duration_s}"));
    assert!(head.contains(&format!("duration_s = {duration_s}")));
    let scenario = dir.join("amc-normal.toml");
    std::fs::write(
        &scenario,
        format!("{head}[[operator]]\ntime_s = 0.0\nbuttons = [\"amc\"]\n"),
    )
    .unwrap();
    let osp = |name: &str, controller_overrides: &str| -> serde_json::Value {
        let d = dir.join(name);
        std::fs::create_dir_all(&d).unwrap();
        for kind in [Kind::Plant, Kind::Controller] {
            std::fs::copy(dir.join(kind.file_name()), d.join(kind.file_name())).unwrap();
        }
        std::fs::write(
            d.join("OspSystemStructure.xml"),
            system_structure(controller_overrides),
        )
        .unwrap();
        let line = check(
            &python,
            &["osp", d.to_str().unwrap(), &duration_s.to_string()],
        );
        serde_json::from_str(line.trim()).unwrap()
    };
    let error = |v: &serde_json::Value| {
        let e = &v["amc_tip_error_mm"];
        (e["max"].as_f64().unwrap(), e["rms"].as_f64().unwrap())
    };

    // 1. The coupling, derived: with a fixed step h, each FMU steps from the other's
    // outputs at the step's start. The controller's frame is the plant at t, its commands
    // reach the plant at t + h: a sensor delay of one step, the commands held for h. With
    // the PLC's cycle set to h, that is exactly an in-process run with `cycle_s = h` and
    // `sensor_delay_s = h`: the two must agree to rounding.
    let h = BASE_STEP_S.to_string();
    let coupled_h = osp("cycle-h", &format!("control.cycle_s = {h}"));
    let in_process_h = gangway_run(
        &scenario,
        &[
            "--set",
            &format!("control.cycle_s={h}"),
            "--set",
            &format!("control.link.sensor_delay_s={h}"),
        ],
        &dir.join("in-process-h.json"),
    );
    let (a, b) = (error(&coupled_h), amc_error_mm(&in_process_h));
    eprintln!(
        "PLC at h: coupled {a:?} mm, in process with sensor_delay_s = h {b:?} mm (relative \
         differences {:.1e}, {:.1e})",
        (a.0 - b.0).abs() / b.0,
        (a.1 - b.1).abs() / b.1
    );
    assert!(
        (a.0 - b.0).abs() <= 1e-9 * b.0 && (a.1 - b.1).abs() <= 1e-9 * b.1,
        "coupled with the PLC at h: {a:?} mm, in process with the equivalent delays: {b:?} mm"
    );
    // The delay is what makes them agree: without it, or with the link's delay of one step
    // each way (`--delay-ms`, which delays the commands too), the run is another.
    for (label, args) in [
        ("no delay", vec![format!("control.cycle_s={h}")]),
        (
            "--delay-ms 2",
            vec![
                format!("control.cycle_s={h}"),
                "plc.sensor_delay_s=0.002".into(),
                "plc.command_delay_s=0.002".into(),
            ],
        ),
    ] {
        let mut flags = Vec::new();
        for a in &args {
            flags.push("--set");
            flags.push(a.as_str());
        }
        let other = amc_error_mm(&gangway_run(
            &scenario,
            &flags,
            &dir.join("in-process-other.json"),
        ));
        eprintln!("PLC at h, in process with {label}: {other:?} mm");
        assert!(
            (a.0 - other.0).abs() > 1e-6 * other.0,
            "the coupled run equals the in-process run with {label} too: the check cannot tell"
        );
    }

    // 2. The shipped structure (the PLC at its own 1 ms cycle, two cycles on each frame):
    // libcosim's run equals, exactly, the same structure stepped by a fixed-step master
    // written in Python over FMPy (fmpy_checks.py master), so the coupling is the one the
    // standard describes and the first check derived.
    let shipped_dir = dir.join("shipped");
    let coupled = osp("shipped", "");
    let line = check(
        &python,
        &[
            "master",
            shipped_dir.to_str().unwrap(),
            &duration_s.to_string(),
        ],
    );
    let mastered: serde_json::Value = serde_json::from_str(line.trim()).unwrap();
    assert_eq!(coupled, mastered, "libcosim and the FMPy master differ");
    // What the coupling costs against the PLC in process (no delay): printed, not bounded
    // (a delay in a feedback loop changes its transients, not only their timing).
    let direct = gangway_run(&scenario, &[], &dir.join("in-process.json"));
    let (c, d) = (error(&coupled), amc_error_mm(&direct));
    eprintln!("hover error max / rms, mm: coupled {c:?}, in process {d:?}");
    assert!(
        c != d,
        "the coupled run equals the direct one: the coupling did nothing"
    );
}

#[test]
fn the_python_example_drives_the_plant_fmu_and_its_loop_holds_the_tip() {
    let Some(python) = python_peers::python("the_python_example_drives_the_plant_fmu") else {
        return;
    };
    let dir = packaged("example");
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/fmu_plant.py");
    let out = Command::new(python)
        .arg(example)
        .arg(dir.join("gangway-plant.fmu"))
        .arg("--quick")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // "tip height error rms: valves centred A mm, luff loop B mm"
    let last = stdout.lines().last().unwrap_or_default();
    let numbers: Vec<f64> = last
        .split_whitespace()
        .filter_map(|w| w.trim_end_matches(',').parse().ok())
        .collect();
    let [free, held] = numbers[..] else {
        panic!("{stdout}")
    };
    // With the valves centred the tip heaves with the vessel: 1 m at 0.05π rad/s (eq. 4.2),
    // whose 20 s are half a period, so its rms is 1000/√2 mm (the joints' sag under the
    // moving load is a fraction of a mm). The loop holds it within a tenth of that.
    let heave_rms_mm = 1000.0 / 2f64.sqrt();
    assert!((free - heave_rms_mm).abs() < 2.0, "{stdout}");
    assert!(held < 0.1 * free, "{stdout}");
}

#[test]
fn the_manuals_variable_table_is_the_declarations() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/fmu.md"))
            .unwrap();
    let (start, end) = ("<!-- fmu-variables -->\n", "<!-- /fmu-variables -->");
    let from = readme
        .find(start)
        .expect("docs/fmu.md: the fmu-variables marker")
        + start.len();
    let to = readme[from..]
        .find(end)
        .expect("docs/fmu.md: the closing marker")
        + from;
    assert_eq!(
        &readme[from..to],
        gangway_fmu::table::variables_table(),
        "docs/fmu.md's FMU variables differ from the declaration: paste \
         `cargo run --release -p gangway-fmu -- --variables-table` between the markers"
    );
}

#[test]
fn the_sea_parameter_takes_an_irregular_sea_and_names_a_bad_one() {
    let heave = |sea: &str| -> Vec<f64> {
        let mut i = Instance::new(Kind::Plant, None);
        var(Kind::Plant, "sea").set_string(&mut i, sea).unwrap();
        i.initialize().unwrap();
        (0..50)
            .map(|_| {
                let t = i.time_s();
                i.do_step(t, 0.1).unwrap();
                var(Kind::Plant, "mru_heave_m").real(&i).unwrap()
            })
            .collect()
    };
    let jonswap = |seed: u32| {
        format!(
            "{{ spectrum = \"jonswap\", hs_m = 2.5, tp_s = 8.0, heading_deg = 150, seed = {seed} }}"
        )
    };
    let (a, b, calm) = (heave(&jonswap(1)), heave(&jonswap(2)), heave("calm"));
    assert!(
        calm.iter().all(|&z| z.abs() < 1e-12),
        "calm moved: {calm:?}"
    );
    let range = |v: &[f64]| {
        v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
    };
    // Hs 2.5 m: over 5 s the heave moves by a good part of a metre, and another seed is
    // another sea.
    assert!(
        range(&a) > 0.1 && range(&b) > 0.1,
        "{} {}",
        range(&a),
        range(&b)
    );
    assert_ne!(a, b);
    let mut i = Instance::new(Kind::Plant, None);
    var(Kind::Plant, "sea")
        .set_string(&mut i, "{ spectrum = \"jonswap\", hs_m = ")
        .unwrap();
    let e = i.initialize().unwrap_err().to_string();
    assert!(
        e.contains("sea") && e.contains("inline table") && !e.contains('\n'),
        "{e}"
    );
}

#[test]
fn the_c_functions_refuse_what_the_standard_lets_them_refuse() {
    // The exported functions called as an importer calls them, without a logger (the
    // statuses are what FMPy's interface check cannot reach without its own logger).
    use gangway_fmu::ffi::*;
    use std::ffi::CString;
    let name = CString::new("t").unwrap();
    let guid = CString::new(Kind::Plant.guid()).unwrap();
    let other = CString::new("not-ours").unwrap();
    let none = CString::new("").unwrap();
    unsafe {
        let no = fmi2Instantiate(
            name.as_ptr(),
            1,
            other.as_ptr(),
            none.as_ptr(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(no.is_null(), "a GUID of another FMU was instantiated");
        let me = fmi2Instantiate(
            name.as_ptr(),
            0,
            guid.as_ptr(),
            none.as_ptr(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(me.is_null(), "model exchange was instantiated");
        let c = fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            none.as_ptr(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(!c.is_null());
        // The run starts at 0 s.
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 1.0, 0, 0.0),
            Fmi2Status::Error
        );
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        // A parameter after initialization, an unknown value reference, no serialization.
        let scenario = 0u32;
        let value = CString::new("landing").unwrap();
        let ptr = value.as_ptr();
        assert_eq!(fmi2SetString(c, &scenario, 1, &ptr), Fmi2Status::Error);
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &9999, 1, &mut x), Fmi2Status::Error);
        let mut size = 0usize;
        assert_eq!(
            fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), &mut size),
            Fmi2Status::Error
        );
        assert_eq!(fmi2DoStep(c, 0.0, 0.002, 1), Fmi2Status::Ok);
        assert_eq!(fmi2Reset(c), Fmi2Status::Ok);
        fmi2FreeInstance(c);
    }
}
