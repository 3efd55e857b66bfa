//! Recordings read back through rerun's own decoder (ChunkStore): entity paths, the
//! `sim_time` timeline, logged values equal to the simulation's own at the same time, the
//! luff cylinder as long as the geometry says, and what a killed or interrupted run leaves.

mod common;
mod readback;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use gangway::base::axis::Axis;
use gangway::model::luff_geometry::LuffGeometry;
use gangway::recording::{self, Recorder};
use gangway::scenario::{Overrides, Scenario};
use gangway::sim::simulation::Simulation;
use gangway::studies::run::{run, RunOptions};
use readback::Readback;

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("gangway-test-{}-{name}", std::process::id()))
}

/// The instance index of `series` in the plot group `path`.
fn instance(r: &Recorder, path: &str, series: &str) -> usize {
    let g = r.groups().iter().find(|g| g.path == path).unwrap();
    g.series.iter().position(|s| s == series).unwrap()
}

fn record(scenario: &Scenario, out: &Path) -> Recorder {
    readback::record(&common::model(), scenario, out).0
}

/// The value at the sample nearest `t`, and that sample's time.
fn at(series: &[(f64, f64)], t: f64) -> (f64, f64) {
    *series
        .iter()
        .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
        .unwrap()
}

#[test]
fn a_recording_has_the_entities_the_timeline_and_the_simulated_values() {
    let model = common::model();
    let scenario = with_duration(&model, "luff-step", 3.0);
    let out = temp("luff.rrd");
    let recorder = record(&scenario, &out);

    // The same simulation, unrecorded: its own piston-side pressure and luff angle at 2 s.
    let mut sim = scenario.simulation(&model, scenario.backend()).unwrap();
    while sim.time_s() < 2.0 - 1e-9 {
        sim.step(&scenario.timeline().at(sim.time_s())).unwrap();
    }
    let own_bar = sim.circuit(Axis::Luff).actuator_a_pressure_pa() / 1e5;
    let own_luff_deg = sim.joints().positions.luff_angle_rad.to_degrees();

    let r = Readback::open(&out);
    let entities = r.entities();
    for e in [
        "/world/vessel",
        "/world/vessel/tower/king/boom/telescope",
        "/world/vessel/tower/king/boom/telescope/mesh",
        "/world/vessel/luff_cylinder",
        "/world/turbine",
        "/world/tip_trail",
        "/world/contact_force",
        "/pressures/luffing",
        "/pressures/slew",
        "/pressures/telescope",
        "/valves/luffing",
        "/flows/telescope",
        "/joints/angles",
        "/forces/luff",
        "/vessel/rotation",
    ] {
        assert!(entities.contains(e), "{e} missing from {entities:?}");
    }
    let pressures = r.series(
        "/pressures/luffing",
        instance(&recorder, "pressures/luffing", "actuator_a_bar"),
    );
    let (t, logged) = at(&pressures, 2.0);
    assert!((t - 2.0).abs() < 1e-6, "a sample at 2 s: {t}");
    assert!(logged > 50.0, "a real pressure: {logged} bar");
    assert_eq!(
        logged, own_bar,
        "logged pressure equals the simulation's own"
    );
    let angles = r.series(
        "/joints/angles",
        instance(&recorder, "joints/angles", "luff_angle_deg"),
    );
    assert_eq!(at(&angles, 2.0).1, own_luff_deg);
    // Every step was logged: 3 s at 2 ms plus the initial state, on one timeline.
    assert_eq!(pressures.len(), 1501);
    assert!((pressures.last().unwrap().0 - 3.0).abs() < 1e-6);
    // The 3D scene at its rate: 3 s at 50 Hz plus the initial frame.
    let frames =
        r.rows::<rerun::components::Translation3D>("/world/vessel/tower/king/boom", "translation");
    assert_eq!(frames.len(), 151, "{}", frames.len());
    let _ = std::fs::remove_file(&out);
}

/// The recorder's buffering, batching and columns lose and reorder nothing: over three send
/// periods, every series of every plot group reads back, at every plant step, as the plotted
/// signals of the same simulation stepped alone and unrecorded, bit for bit.
#[test]
fn every_series_reads_back_as_the_simulation_stepped_alone_across_send_periods() {
    let model = common::model();
    let duration_s = 2.5 * recording::FILE_SEND_PERIOD_S;
    let scenario = with_duration(&model, "luff-step", duration_s);
    let out = temp("periods.rrd");
    let recorder = record(&scenario, &out);
    let r = Readback::open(&out);

    let mut sim = scenario.simulation(&model, scenario.backend()).unwrap();
    let mut expected: Vec<Vec<(u64, u64)>> = vec![];
    let mut row = |sim: &Simulation| {
        let mut k = 0;
        gangway::runtime::signals::for_each(&sim.outputs(), None, |_, v| {
            if expected.len() == k {
                expected.push(vec![]);
            }
            expected[k].push((sim.time_s().to_bits(), v.to_bits()));
            k += 1;
        });
    };
    row(&sim);
    while sim.time_s() < duration_s - 1e-9 {
        sim.step(&scenario.timeline().at(sim.time_s())).unwrap();
        row(&sim);
    }
    let steps = expected[0].len();
    assert_eq!(steps, (duration_s / 2e-3).round() as usize + 1);
    let mut k = 0;
    for g in recorder.groups() {
        for (i, series) in g.series.iter().enumerate() {
            let logged: Vec<(u64, u64)> = r
                .series(&format!("/{}", g.path), i)
                .into_iter()
                .map(|(t, v)| ((t * 1e9).round() as u64, v.to_bits()))
                .collect();
            // rerun keeps time in whole nanoseconds: compare the times so.
            let own: Vec<(u64, u64)> = expected[k]
                .iter()
                .map(|&(t, v)| ((f64::from_bits(t) * 1e9).round() as u64, v))
                .collect();
            assert!(
                logged == own,
                "{}/{series}: {} logged values against {} stepped",
                g.path,
                logged.len(),
                own.len()
            );
            k += 1;
        }
    }
    assert_eq!(k, expected.len(), "every plotted signal has its series");
    let _ = std::fs::remove_file(&out);
}

/// A recording holds what it held before the recorder was made faster (send period,
/// signal names resolved lazily, the hydraulics' rest points, the kinematics read once):
/// `tests/data/operation-normal-2s-307872f.rrd` was written by `gangway run --scenario
/// operation-normal --duration 2` at commit 307872f. The same run now has the same entities,
/// the same blueprint entities, and every plot series and 3D transform equal bit for bit.
/// Asserts that two recordings hold the same entities, blueprint, plot series (bit for bit)
/// and 3D frames; the number of plotted values compared.
fn assert_same_recording(before: &Path, after: &Path) -> usize {
    let (a, b) = (Readback::open(before), Readback::open(after));
    assert_eq!(a.entities(), b.entities());
    assert_eq!(
        Readback::open_blueprint(before).entities(),
        Readback::open_blueprint(after).entities()
    );
    let mut values = 0;
    for e in a.entities() {
        let bits = |r: &Readback| -> Vec<(u64, Vec<u64>)> {
            r.rows::<rerun::components::Scalar>(&e, "scalars")
                .into_iter()
                .map(|(t, v)| (t.to_bits(), v.iter().map(|x| x.0 .0.to_bits()).collect()))
                .collect()
        };
        let (x, y) = (bits(&a), bits(&b));
        assert!(x == y, "{e}: the plot series differ");
        values += x.iter().map(|r| r.1.len()).sum::<usize>();
        let frames = |r: &Readback| {
            format!(
                "{:?}",
                r.rows::<rerun::components::Translation3D>(&e, "translation")
            )
        };
        assert_eq!(frames(&a), frames(&b), "{e}: the 3D frames differ");
    }
    values
}

/// `gangway run` to `out` with `extra` arguments; panics with its stderr if it fails.
fn run_to(out: &Path, extra: &[&str]) {
    let run = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(["run", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
}

#[test]
fn an_uncompressed_recording_holds_what_a_compressed_one_does_and_auto_picks_by_backend() {
    let size = |p: &Path| std::fs::metadata(p).unwrap().len() as f64;
    for (backend, auto_is_lz4) in [("equivalent", false), ("multibody", true)] {
        let base = [
            "--scenario",
            "severe-waves",
            "--duration",
            "10",
            "--dynamics",
            backend,
        ];
        let (auto, lz4, off) = (
            temp(&format!("auto-{backend}.rrd")),
            temp(&format!("lz4-{backend}.rrd")),
            temp(&format!("off-{backend}.rrd")),
        );
        run_to(&auto, &base);
        run_to(&lz4, &[&base[..], &["--compression", "lz4"]].concat());
        run_to(&off, &[&base[..], &["--compression", "off"]].concat());
        let values = assert_same_recording(&lz4, &off);
        assert!(values > 5001 * 50, "{backend}: {values} values compared");
        assert_same_recording(&lz4, &auto);
        // Uncompressed is the larger (about 3.4 times in severe waves); auto is one of them.
        let ratio = size(&off) / size(&lz4);
        assert!(ratio > 1.5, "{backend}: off / lz4 = {ratio:.2}");
        let auto_ratio = size(&auto) / size(&lz4);
        let expected = if auto_is_lz4 { 1.0 } else { ratio };
        assert!(
            (auto_ratio / expected - 1.0).abs() < 0.05,
            "{backend}: auto / lz4 = {auto_ratio:.2}, expected {expected:.2}"
        );
        for f in [auto, lz4, off] {
            let _ = std::fs::remove_file(f);
        }
    }
}

#[test]
fn a_recording_holds_the_same_series_as_before_the_speed_work() {
    let before =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/operation-normal-2s-307872f.rrd");
    let out = temp("after.rrd");
    run_to(&out, &["--scenario", "operation-normal", "--duration", "2"]);
    let values = assert_same_recording(&before, &out);
    // 2 s at the 2 ms plant step, over every plotted signal of a controlled run.
    assert!(values > 1001 * 80, "{values} values compared");
    let _ = std::fs::remove_file(&out);
}

#[test]
fn the_drawn_luff_cylinder_is_as_long_as_the_geometry_says() {
    let model = common::model();
    let scenario = with_duration(&model, "luff-step", 4.0);
    let out = temp("cylinder.rrd");
    let recorder = record(&scenario, &out);
    let r = Readback::open(&out);
    let strips = r.rows::<rerun::components::LineStrip3D>("/world/vessel/luff_cylinder", "strips");
    let angles = r.series(
        "/joints/angles",
        instance(&recorder, "joints/angles", "luff_angle_deg"),
    );
    let mut lifted = false;
    for (t, strip) in strips.iter().step_by(20) {
        let [a, b] = [strip[0].0[0].0, strip[0].0[1].0];
        let d = (0..3)
            .map(|k| f64::from(b[k] - a[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        let luff_rad = at(&angles, *t).1.to_radians();
        let expected = LuffGeometry::from(model.params.luff_cylinder_geometry).length(luff_rad);
        // The drawn anchors are f32 (rerun's positions): 1e-7 of their ~30 m, 3e-6 m.
        assert!(
            (d - expected).abs() < 1e-5,
            "t = {t}: drawn {d} m, eq. 2.29 gives {expected} m"
        );
        lifted |= luff_rad > 1f64.to_radians();
    }
    assert!(lifted, "the boom moved during the run");
    let _ = std::fs::remove_file(&out);
}

/// The instance of `series` in the plot group `path`, for a run of the luff-step scenario.
fn instance_in(path: &str, series: &str) -> usize {
    let model = common::model();
    let s = Scenario::load(&model, "luff-step").unwrap();
    let sim = Simulation::new(
        &model,
        s.backend(),
        &s.initial(),
        s.motion().clone(),
        s.stepping(),
    )
    .unwrap();
    let groups = recording::signals::groups(&sim.outputs(), None);
    let g = groups.iter().find(|g| g.path == path).unwrap();
    g.series.iter().position(|s| s == series).unwrap()
}

/// The luff piston-side pressures of a run's recording at `out`.
fn luff_pressures(out: &Path) -> Vec<(f64, f64)> {
    let r = Readback::open(out);
    assert!(r
        .entities()
        .contains("/world/vessel/tower/king/boom/telescope/mesh"));
    r.series(
        "/pressures/luffing",
        instance_in("pressures/luffing", "actuator_a_bar"),
    )
}

#[test]
fn a_killed_run_leaves_a_readable_recording() {
    let out = temp("killed.rrd");
    let mut child = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(["run", "--scenario", "severe-waves", "--realtime", "--out"])
        .arg(&out)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(4));
    child.kill().unwrap();
    child.wait().unwrap();
    let values = luff_pressures(&out);
    // Paced at real time for 4 s, sent and flushed once per simulated second
    // (`PACED_SEND_PERIOD_S`).
    let last = values.last().map_or(0.0, |v| v.0);
    assert!((2.0..4.5).contains(&last), "readable up to {last} s");
    let _ = std::fs::remove_file(&out);
}

#[test]
fn ctrl_c_stops_cleanly_with_a_complete_recording() {
    let out = temp("interrupted.rrd");
    let summary = temp("interrupted.json");
    let child = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(["run", "--scenario", "severe-waves", "--realtime", "--out"])
        .arg(&out)
        .arg("--summary")
        .arg(&summary)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(2500));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let done = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(done.status.success(), "{stderr}");
    assert!(stderr.contains("interrupted"), "{stderr}");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(s["interrupted"], true);
    let stopped_at = s["sim_time_s"].as_f64().unwrap();
    assert!((1.5..20.0).contains(&stopped_at), "{stopped_at}");
    // Complete up to the stop: the last logged step is the last simulated one.
    let values = luff_pressures(&out);
    let last = values.last().unwrap().0;
    assert!((last - stopped_at).abs() < 1e-6, "{last} vs {stopped_at}");
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

#[test]
fn a_crosscheck_recording_overlays_both_backends() {
    let model = common::model();
    let out = temp("both.rrd");
    let status = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(["crosscheck", "--scenario", "luff-step", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let r = Readback::open(&out);
    let entities = r.entities();
    for root in ["multibody", "equivalent"] {
        for e in [
            "world/vessel/tower/king/boom/telescope",
            "pressures/luffing",
        ] {
            assert!(entities.contains(&format!("/{root}/{e}")), "{root}/{e}");
        }
    }
    // Each root holds its own backend's run: compare with a standalone equivalent run.
    let scenario = Scenario::load(&model, "luff-step").unwrap();
    let mut eq = Simulation::new(
        &model,
        gangway::sim::plant::Backend::Equivalent,
        &scenario.initial(),
        scenario.motion().clone(),
        scenario.stepping(),
    )
    .unwrap();
    while eq.time_s() < 3.0 - 1e-9 {
        eq.step(&scenario.timeline().at(eq.time_s())).unwrap();
    }
    let own = eq.circuit(Axis::Luff).actuator_a_pressure_pa() / 1e5;
    let a = instance_in("pressures/luffing", "actuator_a_bar");
    let logged = at(&r.series("/equivalent/pressures/luffing", a), 3.0).1;
    assert_eq!(logged, own);
    let other = at(&r.series("/multibody/pressures/luffing", a), 3.0).1;
    assert_ne!(other, own, "the two roots hold different backends");
    let _ = std::fs::remove_file(&out);
}

#[test]
fn a_live_viewer_that_goes_away_leaves_the_run_and_its_file_whole() {
    // A peer that accepts connections and drops them at once, like a viewer closed by its user.
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            drop(stream);
        }
    });
    let out = temp("live.rrd");
    let done = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args([
            "run",
            "--scenario",
            "luff-step",
            "--duration",
            "2",
            "--connect",
        ])
        .arg(format!("rerun+http://127.0.0.1:{port}/proxy"))
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(done.status.success(), "{stderr}");
    assert!(stderr.contains("live viewer lost"), "{stderr}");
    // Every step of the 2 s is in the file.
    assert_eq!(luff_pressures(&out).len(), 1001);
    let _ = std::fs::remove_file(&out);
}

#[test]
fn the_same_run_recorded_twice_logs_the_same_values_bit_for_bit() {
    let model = common::model();
    // Through the first slew move.
    let scenario = with_duration(&model, "local-waves", 7.0);
    // And the control system over a jittered link: its AMC from 1 s, every plotted series,
    // the control system's included.
    let text = "duration_s = 4.0\ndynamics = \"multibody\"\ncontrol = \"plc\"\n[vessel]\nsea_state = \"normal\"\n[initial]\ntelescope_m = 1.5\n[[operator]]\ntime_s = 1.0\nbuttons = [\"amc\"]\n[plc]\nsensor_delay_s = 0.005\ncommand_delay_s = 0.005\njitter_s = 0.003\n";
    let jittered = Scenario::parse(&model, "jitter", "jitter.toml", text, None).unwrap();
    for (scenario, least) in [(&scenario, 3501 * 50), (&jittered, 2001 * 60)] {
        same_twice(scenario, least);
    }
}

/// Records `scenario` twice: every series of every plot group, equal bit for bit, and at
/// least `least` values.
fn same_twice(scenario: &Scenario, least: usize) {
    let logged = |name: &str| {
        let out = temp(name);
        let recorder = record(scenario, &out);
        let r = Readback::open(&out);
        let mut all = vec![];
        for g in recorder.groups() {
            for k in 0..g.series.len() {
                all.extend(
                    r.series(&format!("/{}", g.path), k)
                        .into_iter()
                        .map(|(t, v)| (t.to_bits(), v.to_bits())),
                );
            }
        }
        let _ = std::fs::remove_file(&out);
        all
    };
    let (a, b) = (logged("twice-a.rrd"), logged("twice-b.rrd"));
    assert!(
        a.len() > least,
        "{}: every step of every signal: {}",
        scenario.name(),
        a.len()
    );
    assert!(a == b, "{}: the two recordings differ", scenario.name());
}

#[test]
fn a_controlled_run_records_its_mode_setpoint_error_and_command_parts() {
    // Calm sea, AMC from 1 s: the setpoint drawn in 3D is where the tip was when AMC began
    // (eq. 2.33), the logged error is the distance between the two, and the commands' parts
    // add up to the command before the deadband compensation.
    let model = common::model();
    let text = r#"
duration_s = 3.0
dynamics = "multibody"
control = "plc"
[vessel]
sea_state = "normal"
[initial]
telescope_m = 1.5
[[operator]]
time_s = 1.0
buttons = ["amc"]
"#;
    let scenario = Scenario::parse(&model, "hold", "hold.toml", text, None).unwrap();
    let out = temp("hold.rrd");
    let rec = recording::to_file("gangway-test", &out, &[""]).unwrap();
    let mut recorder = Recorder::new(rec, &model, "", scenario.transforms_hz(), 1.0)
        .unwrap()
        .with_control();
    let stop = AtomicBool::new(false);
    let options = RunOptions {
        realtime: false,
        sinks: vec![&mut recorder],
        stop: &stop,
        controller: None,
    };
    let summary = run(&model, &scenario, options).unwrap();
    let r = Readback::open(&out);
    let entities = r.entities();
    for e in [
        "/world/setpoint",
        "/control/mode",
        "/control/tip_error",
        "/control/parts_luff",
    ] {
        assert!(entities.contains(e), "{e} missing from {entities:?}");
    }
    let mode = r.series("/control/mode", 0);
    assert_eq!(at(&mode, 0.5).1, 0.0, "manual before the button");
    assert_eq!(at(&mode, 2.0).1, 1.0, "AMC after it");
    // The setpoint: first drawn at AMC entry, where the tip was (the trail's point then).
    let setpoints = r.rows::<rerun::components::Position3D>("/world/setpoint", "positions");
    let (t0, first) = setpoints
        .iter()
        .find(|(_, p)| !p.is_empty())
        .unwrap()
        .clone();
    assert!((t0 - 1.0).abs() < 0.03, "setpoint first drawn at {t0} s");
    let trails = r.rows::<rerun::components::LineStrip3D>("/world/tip_trail", "strips");
    let (_, strip) = trails
        .iter()
        .min_by(|a, b| (a.0 - t0).abs().total_cmp(&(b.0 - t0).abs()))
        .unwrap();
    let tip = strip[0].0.last().unwrap();
    let sp = first[0].0;
    let gap =
        ((sp.x() - tip.x()).powi(2) + (sp.y() - tip.y()).powi(2) + (sp.z() - tip.z()).powi(2))
            .sqrt();
    assert!(gap < 0.05, "setpoint {sp:?} vs tip {tip:?}: {gap} m");
    // The logged error's maximum is the summary's.
    let error = r.series("/control/tip_error", 0);
    let logged_max = error
        .iter()
        .map(|(_, v)| *v)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    assert_eq!(logged_max, summary.control.unwrap().amc.tip_error_mm.max);
    // P + feed-forward + pressure feedback + deadband = the luff valve's command.
    let parts: Vec<_> = (0..4).map(|k| r.series("/control/parts_luff", k)).collect();
    let command = r.series(
        "/control/commands",
        instance(&recorder, "control/commands", "luff_valve"),
    );
    let (_, u) = at(&command, 2.5);
    let sum: f64 = parts.iter().map(|p| at(p, 2.5).1).sum();
    assert!((sum - u).abs() < 1e-12, "parts {sum} vs command {u}");
    let _ = std::fs::remove_file(&out);
}

/// The luff step (a pressure spike at the valve's opening), recorded at `plots_hz` (None:
/// every plant step); the luff A pressure series, the file's size and the summary's peak.
fn luff_step_at(plots_hz: Option<f64>, name: &str) -> (Vec<(f64, f64)>, u64, f64) {
    let model = common::model();
    let mut overrides = Overrides::new();
    overrides.duration_s(3.0);
    if let Some(hz) = plots_hz {
        overrides.plots_hz(hz);
    }
    let scenario = Scenario::load_with(&model, "luff-step", &overrides).unwrap();
    let out = temp(name);
    let r = record(&scenario, &out);
    let k = instance(&r, "pressures/luffing", "actuator_a_bar");
    let series = Readback::open(&out).series("/pressures/luffing", k);
    let size = std::fs::metadata(&out).unwrap().len();
    let _ = std::fs::remove_file(&out);
    // The summary's peak, from a run without a recorder: the simulation's every step.
    let stop = AtomicBool::new(false);
    let options = RunOptions {
        realtime: false,
        sinks: vec![],
        stop: &stop,
        controller: None,
    };
    let summary = run(&model, &scenario, options).unwrap();
    (series, size, summary.luffing.port_a.peak_bar)
}

fn peak(series: &[(f64, f64)]) -> f64 {
    series.iter().map(|v| v.1).fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn decimated_plots_keep_every_peak_and_shrink_with_the_rate() {
    let (full, full_size, summary_peak) = luff_step_at(None, "full.rrd");
    let (ten, ten_size, _) = luff_step_at(Some(20.0), "twenty.rrd");
    let (hundred, hundred_size, _) = luff_step_at(Some(100.0), "hundred.rrd");
    // 3 s of 2 ms steps and the start: 1501 rows; at 20 samples/s, min/max pairs over 0.1 s
    // (50 steps): 31 intervals (the last one short), two rows each.
    assert_eq!(full.len(), 1501);
    assert_eq!(ten.len(), 2 * 31);
    assert_eq!(hundred.len(), 2 * 151);
    // The true peak, between the samples a 20 Hz sampler would take, is kept exactly; so
    // is the summary's, which is computed at every step whatever the recording keeps.
    let true_peak = peak(&full);
    let sampled = full
        .iter()
        .filter(|(t, _)| ((t * 10.0).round() / 10.0 - t).abs() < 1e-9)
        .map(|v| v.1)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        sampled < true_peak - 0.5,
        "sampling every 0.1 s keeps {sampled} of {true_peak} bar"
    );
    assert_eq!(peak(&ten), true_peak);
    assert_eq!(peak(&hundred), true_peak);
    assert_eq!(summary_peak, true_peak);
    // And the lowest value too; each decimated sample is a value the full rate has.
    let low = |s: &[(f64, f64)]| s.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
    assert_eq!(low(&ten), low(&full));
    assert!(ten.iter().all(|v| full.iter().any(|f| f.1 == v.1)));
    // The file shrinks with the rate.
    assert!(
        ten_size < hundred_size && hundred_size < full_size,
        "{ten_size} < {hundred_size} < {full_size} bytes"
    );
}

#[test]
fn a_scenario_records_only_its_plot_groups_and_refuses_one_that_does_not_exist() {
    let model = common::model();
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("model/scenarios/luff-step.toml"),
    )
    .unwrap();
    let text =
        format!("{base}\n[record]\ngroups = [\"pressures\", \"joints/angles\"]\nplots_hz = 50.0\n");
    let scenario = Scenario::parse_with(
        &model,
        "groups",
        "groups.toml",
        &text,
        None,
        Overrides::new().duration_s(1.0),
    )
    .unwrap();
    let out = temp("groups.rrd");
    record(&scenario, &out);
    let e = Readback::open(&out).entities();
    for present in [
        "/pressures/luffing",
        "/pressures/slew",
        "/pressures/telescope",
        "/joints/angles",
    ] {
        assert!(e.contains(present), "{present}: {e:?}");
    }
    for absent in [
        "/joints/rates",
        "/valves/luffing",
        "/flows/luffing",
        "/forces/luff",
        "/vessel/rotation",
    ] {
        assert!(!e.contains(absent), "{absent}: {e:?}");
    }
    assert!(
        e.contains("/world/vessel/tower/king/boom"),
        "the 3D scene stays"
    );
    let _ = std::fs::remove_file(&out);
    // A group that does not exist, a rate above the plant's: the file, the line, the field.
    let bad = format!("{base}\n[record]\ngroups = [\"pressure\"]\n");
    let e = Scenario::parse(&model, "bad", "bad.toml", &bad, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("bad.toml:")
            && e.contains("record.groups = pressure")
            && e.contains("pressures/luffing"),
        "{e}"
    );
    for hz in ["0.0", "501.0", "nan"] {
        let bad = format!("{base}\n[record]\nplots_hz = {hz}\n");
        let e = Scenario::parse(&model, "bad", "bad.toml", &bad, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("record.plots_hz") && e.contains("500"),
            "{hz}: {e}"
        );
    }
}

#[test]
fn the_group_list_that_scenarios_are_checked_against_is_what_the_recorder_plots() {
    let model = common::model();
    let scenario = Scenario::load(&model, "operation-normal").unwrap();
    let sim = scenario.simulation(&model, scenario.backend()).unwrap();
    let control = gangway::control::CommandFrame::default();
    let paths: Vec<String> = recording::signals::groups(&sim.outputs(), Some(&control))
        .into_iter()
        .map(|g| g.path)
        .collect();
    assert_eq!(paths, gangway::scenario::plot_groups::GROUP_PATHS);
}

#[test]
fn the_blueprint_puts_each_legend_in_a_corner_and_keys_the_backends_colours() {
    let out = temp("blueprint.rrd");
    let rec =
        recording::to_file("gangway-test", &out, &gangway::studies::crosscheck::ROOTS).unwrap();
    drop(rec);
    let bp = Readback::open_blueprint(&out);
    let legends: Vec<String> = bp
        .entities()
        .into_iter()
        .filter(|e| e.ends_with("/PlotLegend"))
        .collect();
    // One per time-series view: the three pressures and nineteen tabs.
    assert_eq!(legends.len(), 22, "{legends:?}");
    let names = bp.texts_of("ViewBlueprint:display_name");
    let luffing = names
        .iter()
        .find(|n| n.starts_with("luffing pressures"))
        .unwrap();
    assert_eq!(
        luffing,
        "luffing pressures (bar) · blue: multibody, orange: equivalent"
    );
    // Every time-series view sets its time axis (a file: the whole run).
    let axes = bp
        .entities()
        .into_iter()
        .filter(|e| e.ends_with("/TimeAxis"))
        .count();
    assert_eq!(axes, 22);
    let _ = std::fs::remove_file(&out);
    // For a live viewer too (a scrolling window of the last minute), with the legend on the
    // left, over the oldest data of the window.
    let rec = rerun::RecordingStreamBuilder::new("gangway-test")
        .save(&out)
        .unwrap();
    recording::send_blueprint(&rec, "gangway-test", &[""], true).unwrap();
    drop(rec);
    let bp = Readback::open_blueprint(&out);
    let windows = bp
        .entities()
        .into_iter()
        .filter(|e| e.ends_with("/TimeAxis"))
        .count();
    assert_eq!(windows, legends.len());
    // Each scrolls through the last 60 s of simulated time (the manual's figure), up to
    // the time cursor.
    use rerun::external::re_sdk_types::datatypes::{TimeInt, TimeRangeBoundary};
    let ranges: Vec<rerun::blueprint::components::TimeRange> =
        bp.values_of("/TimeAxis", "view_range");
    assert_eq!(ranges.len(), legends.len());
    for r in &ranges {
        assert_eq!(
            r.0.start,
            TimeRangeBoundary::CursorRelative(TimeInt(-60_000_000_000))
        );
        assert_eq!(r.0.end, TimeRangeBoundary::CursorRelative(TimeInt(0)));
    }
    let _ = std::fs::remove_file(&out);
}

/// A shipped scenario, shortened.
fn with_duration(model: &gangway::Model, name: &str, duration_s: f64) -> Scenario {
    Scenario::load_with(model, name, Overrides::new().duration_s(duration_s)).unwrap()
}

/// The recording draws the layout: the walk-to-work hull's waterline where the hull's
/// outline is (stern to stem, the half-beam at its widest, at the waterline's height in the
/// vessel frame), its surface in place of the URDF's vessel mesh, the tower where the
/// layout stands it, and the turbine on its axis.
#[test]
fn a_recording_draws_the_layout() {
    let base = common::model();
    let layout = gangway::model::layout::Layout::load("walk-to-work").unwrap();
    let model = base.with_layout(&layout).unwrap();
    let hull = layout.hull.clone().unwrap();
    let scenario = Scenario::load_with(
        &model,
        "model/operability/amc.toml",
        Overrides::new().duration_s(0.1).sea_state("calm"),
    )
    .unwrap();
    let out = temp("layout.rrd");
    readback::record(&model, &scenario, &out);
    let r = Readback::open(&out);
    let strips = r.values_of::<rerun::components::LineStrip3D>("/world/vessel/waterline", "strips");
    let points: Vec<[f32; 3]> = strips[0].0.iter().map(|p| p.0).collect();
    let (lo, hi) = points.iter().fold((f32::MAX, f32::MIN), |(lo, hi), p| {
        (lo.min(p[0]), hi.max(p[0]))
    });
    assert_eq!(
        (lo as f64, hi as f64),
        (
            hull.form.stern_x_m as f32 as f64,
            hull.form.bow_x_m as f32 as f64
        )
    );
    let widest = points.iter().map(|p| p[1].abs()).fold(0.0f32, f32::max);
    assert_eq!(widest as f64, 0.5 * hull.form.beam_m);
    for p in &points {
        assert_eq!(
            p[2] as f64,
            -hull.form.cog_above_waterline_m() as f32 as f64
        );
    }
    assert!(r.entities().contains("/world/vessel/mesh"));
    let tower = r.rows::<rerun::components::Translation3D>("/world/vessel/tower", "translation");
    let t = layout.tower.unwrap().position_m;
    assert_eq!(tower[0].1[0].0 .0, [t.x as f32, t.y as f32, t.z as f32]);
    let centres = r.values_of::<rerun::components::Translation3D>("/world/turbine", "centers");
    let [ax, ay] = model.turbine_axis_m();
    let c = centres[0].0 .0;
    assert_eq!((c[0], c[1]), (ax as f32, ay as f32));
    let _ = std::fs::remove_file(&out);
}

/// Issue 27's ripple, before (the spec's controller) and after (the shipped `pi` with its
/// lead), from a recording of the main job read back through rerun's decoder: luff A over
/// 30-60 s of `operation-normal`'s AMC hold, through a first-order high-pass of 1 s run over
/// the recorded samples from the start, its RMS; the README's 6.0 and 1.64 bar within 10 %.
#[test]
fn the_main_jobs_recording_shows_the_luffs_ripple_before_and_after_the_lead() {
    for (model, readme_bar) in [(common::spec_model(), 6.0), (common::model(), 1.64)] {
        let name = model.control.controller.name();
        let s = with_duration(&model, "operation-normal", 61.0);
        let out = temp(&format!("ripple-{name}.rrd"));
        readback::record(&model, &s, &out);
        let p = luff_pressures(&out);
        let _ = std::fs::remove_file(&out);
        let (mut low, mut last_t, mut sum, mut n) = (p[0].1, p[0].0, 0.0, 0usize);
        for &(t, bar) in &p {
            let dt = t - last_t;
            low += dt / (1.0 + dt) * (bar - low);
            last_t = t;
            if (30.0..60.0).contains(&t) {
                sum += (bar - low).powi(2);
                n += 1;
            }
        }
        assert!(
            n > 14_000,
            "{name}: {n} samples in 30-60 s (a plot point each 2 ms plant step)"
        );
        let rms = (sum / n as f64).sqrt();
        eprintln!("{name}: the recording's ripple {rms:.2} bar RMS over {n} samples");
        common::assert_rel(&format!("{name}'s ripple (bar RMS)"), rms, readme_bar, 0.1);
    }
}
