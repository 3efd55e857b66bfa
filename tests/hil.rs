//! `gangway hil` against a real third-party ADS peer on loopback: pyads' test server
//! (`tests/peers/ads_plc.py`) playing the PLC. Each test runs the twin paced to the wall
//! clock for a few seconds, so control data really crosses ADS both ways. The peer runs in
//! the tests' own Python environment (`tests/python_peers`, pyads pinned), made on first use.

mod python_peers;
mod readback;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::{Mutex, MutexGuard};
use std::time::{Duration, Instant};

use readback::Readback;
use serde_json::Value;

/// One real-time run at a time: two beside each other on two cores would measure each
/// other's load, not the link.
static REAL_TIME: Mutex<()> = Mutex::new(());

fn serial() -> MutexGuard<'static, ()> {
    REAL_TIME.lock().unwrap_or_else(|e| e.into_inner())
}

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("gangway-hil-{}-{name}", std::process::id()))
}

/// A free TCP port on loopback.
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// The PLC stand-in, started and listening.
struct Peer {
    child: Child,
    stats: PathBuf,
}

/// The peers' Python, or `None` (the test skipped, and said so) with `GANGWAY_SKIP_PEERS`.
fn python(test: &str) -> Option<PathBuf> {
    python_peers::python(&format!("hil::{test}"))
}

impl Peer {
    fn start(python: &Path, port: u16, name: &str, extra: &[&str]) -> Peer {
        let stats = temp(&format!("{name}-peer.json"));
        let _ = std::fs::remove_file(&stats);
        let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/peers/ads_plc.py");
        let mut child = Command::new(python)
            .arg(script)
            .args(["--port", &port.to_string(), "--stats"])
            .arg(&stats)
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("the peers' Python runs");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        assert_eq!(line.trim(), "ready", "the ADS peer did not start");
        Peer { child, stats }
    }

    /// What the peer saw (its file is rewritten every 100 ms and at the end).
    fn stats(&self) -> Value {
        serde_json::from_str(&std::fs::read_to_string(&self.stats).unwrap()).unwrap()
    }

    fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// Ends it gracefully (its stats written last).
    fn stop(mut self) -> Value {
        let _ = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status();
        let _ = self.child.wait();
        self.stats()
    }
}

impl Drop for Peer {
    fn drop(&mut self) {
        self.kill();
    }
}

fn plc(port: u16) -> String {
    format!("127.0.0.1.1.1@127.0.0.1:{port}")
}

/// `gangway hil` with `args`, recording to `<name>.rrd` and summarising to `<name>.json`.
fn hil_command(port: u16, name: &str, args: &[&str]) -> (Command, PathBuf, PathBuf) {
    let out = temp(&format!("{name}.rrd"));
    let summary = temp(&format!("{name}.json"));
    let _ = std::fs::remove_file(&out);
    let mut c = Command::new(env!("CARGO_BIN_EXE_gangway"));
    c.args(["hil", "--plc", &plc(port)])
        .args(args)
        .arg("--out")
        .arg(&out)
        .arg("--summary")
        .arg(&summary);
    (c, out, summary)
}

fn finished(o: &Output, summary: &Path) -> Value {
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "gangway hil failed: {stderr}");
    serde_json::from_str(&std::fs::read_to_string(summary).unwrap()).unwrap()
}

/// The link's and the remote PLC's alarms (the twin's plant alarms left out: they are the
/// physics', tested in tests/faults.rs).
fn alarms(s: &Value) -> Vec<String> {
    alarms_from(s, "hil")
}

/// The messages of the alarms whose source starts with `source`.
fn alarms_from(s: &Value, source: &str) -> Vec<String> {
    s["alarms"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|a| a["source"].as_str().unwrap().starts_with(source))
        .map(|a| a["message"].as_str().unwrap().to_string())
        .collect()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// An array of numbers the peer saw (a PLC array's REALs).
fn reals(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(num)
        .collect()
}

#[test]
fn every_slot_crosses_ads_with_its_unit_the_loop_closes_and_the_latency_test_runs() {
    let _one = serial();
    let Some(py) =
        python("every_slot_crosses_ads_with_its_unit_the_loop_closes_and_the_latency_test_runs")
    else {
        return;
    };
    let port = free_port();
    let target_rad = 0.2;
    let peer = Peer::start(
        &py,
        port,
        "slots",
        &["--luff-target-rad", &target_rad.to_string()],
    );
    // The luff step's start in the spec's normal waves, with the operator at the panel from
    // 0.5 s: every joystick axis and both buttons held.
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("model/scenarios/luff-step.toml"),
    )
    .unwrap()
    .replace("sea_state = \"calm\"", "sea_state = \"normal\"");
    let file = temp("slots-scenario.toml");
    std::fs::write(
        &file,
        format!(
            "{base}\n[[operator]]\ntime_s = 0.5\njoystick = [0.25, -0.5, 0.75, 1.0]\nbuttons = [\"amc\", \"bumper\"]\n"
        ),
    )
    .unwrap();
    let (mut c, out, summary) = hil_command(
        port,
        "slots",
        &["--scenario", file.to_str().unwrap(), "--duration", "4"],
    );
    let o = c.output().unwrap();
    let s = finished(&o, &summary);
    let p = peer.stop();
    let h = &s["hil"];
    let input = reals(&p["last_input"]);
    let motion = reals(&p["last_motion"]);
    // The last frame the PLC got is the twin's state at the end, in the layout's units:
    // angles in rad (within the run's range, given in degrees), pressures in bar.
    let r = &s["joint_ranges"];
    let luff = input[5];
    let (lo, hi) = (num(&r["luff_deg"]["min"]), num(&r["luff_deg"]["max"]));
    assert!(
        (lo.to_radians() - 1e-4..=hi.to_radians() + 1e-4).contains(&luff),
        "luff {luff} rad outside [{lo}, {hi}] deg"
    );
    let slew = input[4];
    let (lo, hi) = (num(&r["slew_deg"]["min"]), num(&r["slew_deg"]["max"]));
    assert!((lo.to_radians() - 1e-4..=hi.to_radians() + 1e-4).contains(&slew));
    let tele = input[6];
    let (lo, hi) = (num(&r["telescope_m"]["min"]), num(&r["telescope_m"]["max"]));
    assert!((lo - 1e-4..=hi + 1e-4).contains(&tele));
    for (k, circuit) in [(7, "slew"), (9, "luffing"), (11, "telescope")] {
        for (side, port) in [(0, "port_a"), (1, "port_b")] {
            let bar = input[k + side];
            let peak = num(&s[circuit][port]["peak_bar"]);
            assert!(
                bar >= 0.0 && bar <= peak + 1e-3,
                "{circuit} {port}: {bar} bar, peak {peak}"
            );
        }
    }
    // The luff holds its load: the A side carries it, tens of bar (not Pa, not MPa).
    assert!((10.0..300.0).contains(&input[9]), "luff A {} bar", input[9]);
    assert_eq!(input[13], 0.0, "no contact in luff-step");
    // The operator's panel: the four axes at 0..3, the buttons' bits (AMC 1, bumper 2) at 14.
    assert_eq!(&input[..4], &[0.25, -0.5, 0.75, 1.0]);
    assert_eq!(input[14], 3.0);
    // The motion array: the simulated time within a cycle or two of the end, and the
    // vessel's pose at that time as the sea state gives it (m, rad), to REAL's precision.
    let t = num(&s["sim_time_s"]);
    assert!(
        (motion[12] - t).abs() < 0.01,
        "sim time {} vs {t}",
        motion[12]
    );
    let model = gangway::Model::embedded().unwrap();
    let sea = gangway::scenario::Scenario::load(&model, file.to_str().unwrap()).unwrap();
    // The motion reference unit reads the vessel where the plant is: at the end of the
    // plant step the tick is in (the plant steps at its first tick).
    let tick_s = sea.stepping().hydraulic_step_s();
    let per_step = sea.stepping().hydraulic_substeps as f64;
    let plant_s = ((motion[12] / tick_s).round() / per_step).ceil() * per_step * tick_s;
    let pose = sea.motion().sample(plant_s).value;
    assert!(
        pose[2].abs() > 0.01,
        "the sea moves the vessel: heave {}",
        pose[2]
    );
    for k in 0..6 {
        let tolerance = 1e-5 * (1.0 + pose[k].abs());
        assert!(
            (motion[k] - pose[k]).abs() < tolerance,
            "dof {k}: {} vs {}",
            motion[k],
            pose[k]
        );
    }
    // PLC → twin: the peer's luff loop drives the boom towards its target (it starts at
    // the parked angle, below it).
    let luff_min = num(&r["luff_deg"]["min"]).to_radians();
    assert!(
        (luff - target_rad).abs() < 0.5 * (luff_min - target_rad).abs(),
        "luff went from {luff_min} to {luff} rad, target {target_rad}"
    );
    // The latency test: ~10 toggles a second, each returned; the twin's turnaround (read
    // to echo written) under two cycles: the echo goes out in the first write after the
    // read, not a cycle later (the spec's double peak).
    let toggles = num(&h["toggles"]);
    assert!(toggles >= 25.0, "{toggles} toggles in 4 s");
    assert!(num(&h["echo_us"]["count"]) >= toggles - 2.0);
    // (Two cycles and the twin's own lateness: a late cycle writes its echo late.)
    let late_us = num(&h["step_lateness_us"]["p50"]);
    assert!(
        num(&h["echo_us"]["p50"]) < 2000.0 + late_us,
        "{} with the cycles {late_us} µs late at p50",
        h["echo_us"]
    );
    let plc_side = p["latencies_ms"].as_array().unwrap().len();
    assert!(
        plc_side as f64 >= toggles - 3.0,
        "{plc_side} echoes seen by the PLC"
    );
    // Every exchange's round trip is in the histogram.
    let bins: f64 = h["round_trip_bins"]
        .as_array()
        .unwrap()
        .iter()
        .map(num)
        .sum();
    assert_eq!(bins, num(&h["exchanges"]));
    assert!(
        num(&h["exchanges"]) > 2000.0,
        "{} exchanges in 4 s at 1 ms",
        h["exchanges"]
    );
    assert_eq!(num(&h["link_losses"]), 0.0);
    assert_eq!(
        h["sum_write"], true,
        "both twin → PLC arrays in one sum write"
    );
    assert!(alarms(&s).is_empty(), "{:?}", alarms(&s));
    // The recording holds the histogram and the latency table.
    let rec = Readback::open(&out);
    let e = rec.entities();
    assert!(e.contains("/hil/round_trip_histogram"), "{e:?}");
    let doc = rec.texts("/hil/latency").join("\n");
    assert!(
        doc.contains("ADS round trip") && doc.contains("p95"),
        "{doc}"
    );
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
    let _ = std::fs::remove_file(&file);
}

/// The spec's normal waves (eq. 4.2) at `t_s`: surge, sway, heave in m.
fn eq_4_2(t_s: f64) -> [f64; 3] {
    use std::f64::consts::PI;
    // Before the peer's first read, the vessel rests where it starts.
    if t_s <= 0.0 {
        return [0.0; 3];
    }
    [
        0.25 * (0.07 * PI * t_s).sin(),
        0.25 * (0.06 * PI * t_s).sin(),
        (0.05 * PI * t_s).sin(),
    ]
}

/// When the spec's PLC stand-in started its clock, on the twin's: the median over the run
/// of the recorded time less the peer's time of the heave recorded (eq. 4.2's heave rises
/// for 10 s, so its time is asin(z)/ω), in s.
fn peer_clock_offset_s(heave: &[(f64, f64)]) -> f64 {
    let mut offsets: Vec<f64> = heave
        .iter()
        .filter(|(t, _)| *t > 0.05)
        .map(|&(t, z)| t - z.asin() / (0.05 * std::f64::consts::PI))
        .collect();
    offsets.sort_by(f64::total_cmp);
    let offset_s = offsets[offsets.len() / 2];
    assert!(
        (0.0..0.05).contains(&offset_s),
        "the peer's clock starts {offset_s} s after the twin's"
    );
    offset_s
}

#[test]
fn a_nan_or_a_jump_in_the_plcs_vessel_motion_is_held_with_one_alarm_each() {
    let _one = serial();
    let Some(py) = python("a_nan_or_a_jump_in_the_plcs_vessel_motion_is_held_with_one_alarm_each")
    else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(
        &py,
        port,
        "motion-faults",
        &["--spec-plc", "--motion-faults"],
    );
    let (mut c, out, summary) = hil_command(
        port,
        "motion-faults",
        &[
            "--layout",
            "spec",
            "--scenario",
            "luff-step",
            "--duration",
            "3",
        ],
    );
    let o = c.output().unwrap();
    let s = finished(&o, &summary);
    drop(peer);
    // One alarm at each refusal's onset, one at its end: the NaN, then the 1 m jump.
    let motion = alarms_from(&s, "hil.motion");
    assert_eq!(motion.len(), 4, "{motion:?}");
    assert!(
        motion[0].starts_with("vessel heave = NaN from the PLC"),
        "{motion:?}"
    );
    assert!(motion[2].starts_with("vessel heave stepped"), "{motion:?}");
    for k in [1, 3] {
        assert_eq!(motion[k], "the PLC's vessel motion is followed again");
    }
    // The NaN frames and the jumped ones refused: 0.2 s and 0.05 s of the frames applied,
    // at the rate they came (half of it, on a loaded machine, is the bound).
    let v = &s["hil"]["vessel_samples"];
    let per_s = num(&s["hil"]["frames_applied"]) / num(&s["sim_time_s"]);
    assert!(
        num(&v["non_finite"]) > 0.5 * 0.2 * per_s,
        "{v} at {per_s} frames/s"
    );
    assert!(
        num(&v["implausible"]) > 0.5 * 0.05 * per_s,
        "{v} at {per_s} frames/s"
    );
    // The vessel never saw either: its heave finite, held through the NaN (the same value
    // throughout), and never beyond eq. 4.2 by more than the lag allows.
    let rec = Readback::open(&out);
    let heave = rec.series("/vessel/translation", 2);
    assert!(heave.iter().all(|(_, z)| z.is_finite()));
    let offset_s = peer_clock_offset_s(&heave);
    let held: Vec<f64> = heave
        .iter()
        .filter(|(t, _)| (1.02..1.18).contains(&(t - offset_s)))
        .map(|(_, z)| *z)
        .collect();
    assert!(
        held.len() > 10 && held.iter().all(|z| *z == held[0]),
        "{held:?}"
    );
    let worst = heave
        .iter()
        .map(|&(t, z)| (z - eq_4_2(t - offset_s)[2]).abs())
        .fold(0.0, f64::max);
    // Held for 0.2 s at 0.157 m/s: 31 mm at most; the jump would have been 1 m.
    assert!(worst < 0.04, "heave off eq. 4.2 by {worst} m");
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

#[test]
fn the_specs_plc_with_only_its_two_arrays_moves_the_vessel_reads_degrees_and_minus_fx_and_closes_its_loop(
) {
    let _one = serial();
    let name = "the_specs_plc_with_only_its_two_arrays_moves_the_vessel_reads_degrees_and_minus_fx_and_closes_its_loop";
    let Some(py) = python(name) else {
        return;
    };
    let port = free_port();
    let (target_deg, roll_rad) = (3.0, 0.02);
    let peer = Peer::start(
        &py,
        port,
        "spec",
        &[
            "--spec-plc",
            "--luff-target-deg",
            &target_deg.to_string(),
            "--telescope-effort",
            "0.1",
            "--roll-amplitude-rad",
            &roll_rad.to_string(),
        ],
    );
    // The landing's start 0.1 m short of the turbine, in the scenario's severe sea, which
    // must not run: the PLC's waves move the vessel. The operator holds every joystick axis.
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("model/scenarios/landing.toml"),
    )
    .unwrap()
    .replace("sea_state = \"normal\"", "sea_state = \"severe\"")
    .replace("telescope_m = 1.0", "telescope_m = 2.6");
    let file = temp("spec-scenario.toml");
    std::fs::write(
        &file,
        format!("{base}\n[[operator]]\ntime_s = 0.5\njoystick = [0.25, -0.5, 0.75, 1.0]\n"),
    )
    .unwrap();
    let (mut c, out, summary) = hil_command(
        port,
        "spec",
        &[
            "--layout",
            "spec",
            "--scenario",
            file.to_str().unwrap(),
            "--duration",
            "4",
        ],
    );
    let o = c.output().unwrap();
    let s = finished(&o, &summary);
    let p = peer.stop();
    let h = &s["hil"];
    let input = reals(&p["last_input"]);
    // Where the motion came from, in the summary.
    assert_eq!(h["vessel_motion"], "PLC P_Unity.adsOutput[0..5]");
    assert_eq!(s["vessel"], "from the PLC (P_Unity.adsOutput[0..5])");
    let v = &h["vessel_samples"];
    assert_eq!((num(&v["non_finite"]), num(&v["implausible"])), (0.0, 0.0));
    // A new wave value in nearly every frame (the peer computes them at each read).
    assert!(
        num(&v["taken"]) > 0.9 * num(&h["frames_applied"]),
        "{v} of {} frames",
        h["frames_applied"]
    );
    // The operator's panel in the spec's order: joystick 0 negated (C.3), the rest as is.
    assert_eq!(&input[..4], &[-0.25, -0.5, 0.75, 1.0]);
    // The telescope's B pressure twice, as C.3 writes it, in every frame the PLC read.
    assert_eq!(num(&p["telescope_b_mismatch"]), 0.0);
    assert_eq!(input[11], input[12]);
    // Pressures in bar (C.3's p*1e-5f): the luffing cylinder's A side holds the boom, tens of
    // bar; each within the run's peak of its port.
    assert!((10.0..300.0).contains(&input[9]), "luff A {} bar", input[9]);
    for (k, circuit, port) in [
        (7, "slew", "port_a"),
        (8, "slew", "port_b"),
        (9, "luffing", "port_a"),
        (10, "telescope", "port_a"),
        (11, "telescope", "port_b"),
    ] {
        let peak = num(&s[circuit][port]["peak_bar"]);
        assert!(
            (0.0..=peak + 1e-3).contains(&input[k]),
            "{circuit} {port}: {} bar, peak {peak}",
            input[k]
        );
    }
    let rec = Readback::open(&out);
    let last = |entity: &str, k: usize| rec.series(entity, k).last().unwrap().1;
    // Angles in degrees (C.4's Rad2Deg): the last frame is the twin's last state, and the
    // PLC's loop in degrees took the boom most of the way to its target from 0.
    let luff_deg = last("/joints/angles", 1);
    assert!(
        (input[5] - luff_deg).abs() < 0.05,
        "luff {} in the frame, {luff_deg} deg recorded",
        input[5]
    );
    assert!(
        (input[5] - target_deg).abs() < 0.5 * target_deg,
        "the loop took the luff to {} deg, target {target_deg}",
        input[5]
    );
    assert!((input[4] - last("/joints/angles", 0)).abs() < 0.05);
    assert!((input[6] - last("/joints/telescope", 0)).abs() < 1e-3);
    // -F_x: the load along the boom, positive as the turbine pushes the tip back, and most
    // of the contact force (the tip meets the tower nearly head on; the rest is friction
    // and the normal's angle to the boom as the vessel sways and the boom luffs).
    let (load_n, contact_n) = (
        last("/forces/contact", 1) * 1e3,
        last("/forces/contact", 0) * 1e3,
    );
    assert!(
        input[13] > 1e3,
        "-F_x {} N: the tip is in contact",
        input[13]
    );
    assert!(
        (input[13] - load_n).abs() < 0.05 * load_n + 100.0,
        "-F_x {} N in the frame, the load cell {load_n} N recorded",
        input[13]
    );
    assert!(
        input[13] > 0.8 * contact_n,
        "{} of {contact_n} N",
        input[13]
    );
    // The vessel moved by the PLC's eq. 4.2 (and its roll), not by the scenario's severe
    // sea. The peer's clock starts at its first read, some milliseconds from the twin's
    // start: that offset is the median over the run of the recorded time less the peer's
    // time of the heave recorded (eq. 4.2's heave rises for 10 s, so its time is asin(z)/ω).
    // Each pose then came within the exchange that brought it of the peer sending it: the
    // longest round trip of the run, a cycle to apply it, the plant step that records it,
    // and the twin's own lateness against the wall clock.
    use std::f64::consts::PI;
    let translation: Vec<Vec<(f64, f64)>> = (0..3)
        .map(|k| rec.series("/vessel/translation", k))
        .collect();
    let roll = rec.series("/vessel/rotation", 0);
    let offset_s = peer_clock_offset_s(&translation[2]);
    let lag_s = num(&h["round_trip_us"]["max"]) * 1e-6 + 0.001 + 0.002 + twin_lateness_s(&s);
    let rates = [0.25 * 0.07, 0.25 * 0.06, 0.05].map(|r| r * PI);
    let (mut heave_max, mut worst_lag_s) = (0.0f64, 0.0f64);
    for (i, &(t, heave)) in translation[2].iter().enumerate() {
        let peer_s = (t - offset_s).max(0.0);
        let wave = eq_4_2(peer_s);
        worst_lag_s = worst_lag_s.max((heave - wave[2]).abs() / rates[2]);
        for k in 0..3 {
            let x = translation[k][i].1;
            assert!(
                (x - wave[k]).abs() <= rates[k] * lag_s + 1e-6,
                "dof {k} at {t} s: {x} recorded, eq. 4.2 gives {} (lag bound {lag_s} s)",
                wave[k]
            );
        }
        let roll_deg = (roll_rad * (0.1 * PI * peer_s).sin()).to_degrees();
        let roll_rate_deg_s = (roll_rad * 0.1 * PI).to_degrees();
        assert!((roll[i].1 - roll_deg).abs() <= roll_rate_deg_s * lag_s + 1e-4);
        heave_max = heave_max.max(heave.abs());
    }
    assert!(
        heave_max > 0.5,
        "the waves moved the vessel: heave {heave_max} m"
    );
    eprintln!(
        "the peer's clock {:.2} ms after the twin's; heave within {:.2} ms of eq. 4.2 (bound {:.2} ms)",
        offset_s * 1e3,
        worst_lag_s * 1e3,
        lag_s * 1e3
    );
    // The recording says where the motion came from.
    let doc = rec.texts("/hil/latency").join("\n");
    assert!(
        doc.contains("vessel motion: PLC P_Unity.adsOutput[0..5]"),
        "{doc}"
    );
    // The latency test runs through the spec's slot 15 both ways.
    let toggles = num(&h["toggles"]);
    assert!(toggles >= 25.0, "{toggles} toggles in 4 s");
    assert!(num(&h["echo_us"]["count"]) >= toggles - 2.0);
    assert!(p["latencies_ms"].as_array().unwrap().len() as f64 >= toggles - 3.0);
    assert!(alarms(&s).is_empty(), "{:?}", alarms(&s));
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
    let _ = std::fs::remove_file(&file);
}

/// The bound on going neutral after the last command, on a machine that paces the twin
/// perfectly: the exchange cycle in which the next read is asked, the request timeout, the
/// cycle that applies neutral, and the recording's plant step (2 ms) that shows it, in s.
/// The twin's own pacing adds how late its cycles ran ([`neutral_bound_s`]).
const NEUTRAL_BOUND_S: f64 = 0.001 + 0.050 + 0.001 + 0.002;

/// [`NEUTRAL_BOUND_S`] plus the latest the twin's controller cycles started against the
/// wall clock in this run (its summary's `step_lateness_us.max`): neutral cannot come before
/// the cycle that applies it runs. The machine must pace the twin (99 % of its cycles within
/// 10 ms of their time); its worst single stall is the scheduler's (18 ms in the manual's
/// 10-minute run on this 2-core machine), and it is in the bound.
fn neutral_bound_s(summary: &Value) -> f64 {
    NEUTRAL_BOUND_S + twin_lateness_s(summary)
}

/// The twin's worst cycle lateness in a run, in s, once its pacing is checked.
fn twin_lateness_s(summary: &Value) -> f64 {
    let late = &summary["hil"]["step_lateness_us"];
    let p99_s = num(&late["p99"]) * 1e-6;
    assert!(
        p99_s < 0.01,
        "the twin's cycles ran {p99_s} s late at p99: {late}"
    );
    num(&late["max"]) * 1e-6
}

/// The first recorded time after `after_s` at which every valve command the plant stepped
/// under is zero, and the luff command just before it (what was applied till then).
fn first_neutral_after(rec: &Readback, after_s: f64) -> Option<(f64, f64)> {
    let series: Vec<Vec<(f64, f64)>> = ["slew", "luffing", "telescope"]
        .iter()
        .map(|c| rec.series(&format!("/valves/{c}"), 0))
        .collect();
    let luff = &series[1];
    (1..luff.len()).find_map(|k| {
        let t = luff[k].0;
        let all_zero = series.iter().all(|s| s.get(k).is_some_and(|v| v.1 == 0.0));
        (t > after_s && all_zero).then_some((t, luff[k - 1].1))
    })
}

#[test]
fn a_killed_plc_sends_the_valves_neutral_within_the_bound_and_a_restarted_one_resumes() {
    let _one = serial();
    let Some(py) = python("a_killed_plc") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(&py, port, "killed", &["--luff-target-rad", "0.2"]);
    let (mut c, out, summary) = hil_command(
        port,
        "killed",
        &[
            "--scenario",
            "luff-step",
            "--duration",
            "6",
            "--timeout-ms",
            "50",
        ],
    );
    let child = c.stderr(Stdio::piped()).spawn().unwrap();
    let t0 = Instant::now();
    std::thread::sleep(Duration::from_millis(2000));
    // The PLC dies: it stops answering, writes down the last command it sent, and exits
    // (its connection closes).
    let p1 = peer.stop();
    std::thread::sleep(Duration::from_millis(1500));
    let peer2 = Peer::start(&py, port, "killed2", &["--luff-target-rad", "0.2"]);
    let o = child.wait_with_output().unwrap();
    assert!(t0.elapsed() < Duration::from_secs(20));
    let s = finished(&o, &summary);
    let p2 = peer2.stop();
    let h = &s["hil"];
    // The run went on to its end.
    assert!((num(&s["sim_time_s"]) - 6.0).abs() < 1e-6);
    assert!(num(&h["link_losses"]) >= 1.0);
    assert!(num(&h["reconnects"]) >= 1.0);
    // Measured on the PLC's side: the simulated time of the last command it sent, against
    // the first plant step the twin stepped under neutral valves after it (the recording).
    let rec = Readback::open(&out);
    let last = num(&p1["last_command_sim_s"]);
    assert!((1.0..3.0).contains(&last), "last command at {last} s");
    let (neutral_s, before) = first_neutral_after(&rec, last).expect("the valves went neutral");
    assert!(
        before != 0.0,
        "the PLC's luff command was applied till then"
    );
    let delay = neutral_s - last;
    let bound = neutral_bound_s(&s);
    assert!(
        delay > 0.0 && delay <= bound,
        "neutral {:.1} ms after the PLC's last command (bound {:.1} ms)",
        delay * 1e3,
        bound * 1e3
    );
    // The plant's valve guard went fail-safe: the brakes held while the PLC was away, and
    // the PLC's release let them go again.
    let slew_brake = rec.series("/brakes", 0);
    let held = |from: f64, to: f64| {
        slew_brake
            .iter()
            .filter(|(t, _)| (from..to).contains(t))
            .all(|(_, b)| *b == 1.0)
    };
    assert!(
        held(neutral_s + 0.01, neutral_s + 1.0),
        "brakes held when silent"
    );
    assert!(
        slew_brake
            .iter()
            .any(|(t, b)| *t > neutral_s + 1.0 && *b == 0.0),
        "brakes released when the PLC resumed"
    );
    let watchdog = alarms_from(&s, "plant.watchdog");
    assert!(
        watchdog
            .iter()
            .any(|m| m.starts_with("the controller has no fresh commands")),
        "{watchdog:?}"
    );
    // ~1.5 s without a PLC: that many cycles neutral, at 1 ms.
    let neutral = num(&h["neutral_cycles"]);
    assert!(
        (1000.0..2500.0).contains(&neutral),
        "{neutral} neutral cycles"
    );
    let a = alarms(&s);
    let lost = a.iter().position(|m| m.contains("PLC link lost"));
    let restored = a.iter().position(|m| m.contains("restored"));
    let resumed = a.iter().position(|m| m.contains("resumed"));
    assert!(
        lost < restored && restored <= resumed && lost.is_some(),
        "{a:?}"
    );
    // Control resumed: the second PLC got a frame in most cycles from the reconnection to
    // the end (the doubling backoff decides when, up to a second after it started).
    let restored_s = s["alarms"]
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["message"].as_str().unwrap().contains("restored"))
        .map(|a| num(&a["time_s"]))
        .unwrap();
    let cycles = (6.0 - restored_s) / 0.001;
    assert!(
        num(&p2["writes"]) > 0.5 * cycles && cycles > 300.0,
        "{} writes to the restarted PLC in the {cycles} cycles after {restored_s} s",
        p2["writes"]
    );
    let luff = rec.series("/valves/luffing", 0);
    assert!(
        luff.iter().any(|(t, v)| *t > neutral_s + 1.5 && *v != 0.0),
        "the restarted PLC's commands reach the plant"
    );
    // The alarm is in the recording, at its simulated time.
    let logs = rec.texts("/alarms");
    assert!(logs.iter().any(|l| l.contains("PLC link lost")), "{logs:?}");
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

/// The default layout with the PLC's cycle counter at adsOutput[14].
fn layout_with_sequence(name: &str) -> PathBuf {
    let layout = temp(&format!("{name}-layout.toml"));
    let text = gangway::hil::layout::DEFAULT_LAYOUT
        .replace("test_bit = 15 }", "test_bit = 15, sequence = 14 }");
    assert!(text.contains("sequence = 14"));
    std::fs::write(&layout, text).unwrap();
    layout
}

#[test]
fn a_silent_plc_sends_the_valves_neutral_within_the_bound_and_its_late_reply_is_dropped() {
    let _one = serial();
    let Some(py) = python("a_silent_plc") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(
        &py,
        port,
        "late",
        &[
            "--freeze-after",
            "1.0",
            "--freeze-s",
            "0.3",
            "--sequence",
            "--luff-target-rad",
            "0.2",
        ],
    );
    let layout = layout_with_sequence("late");
    let (mut c, out, summary) = hil_command(
        port,
        "late",
        &[
            "--scenario",
            "luff-step",
            "--duration",
            "3",
            "--timeout-ms",
            "50",
            "--layout",
            layout.to_str().unwrap(),
        ],
    );
    let s = finished(&c.output().unwrap(), &summary);
    let p = peer.stop();
    let h = &s["hil"];
    assert_eq!(num(&h["link_losses"]), 1.0, "{h}");
    assert_eq!(num(&h["reconnects"]), 1.0, "{h}");
    assert!(p["froze"].as_bool().unwrap());
    let a = alarms(&s);
    assert!(
        a.iter()
            .any(|m| m.contains("PLC link lost") && m.contains("read")),
        "{a:?}"
    );
    // Whether and when, on the PLC's side: the twin's request it left unanswered (at the
    // simulated time of the twin's newest frame, plus the wall time since it came), against
    // the first plant step under neutral valves after it. The request's timeout, the cycle
    // that applies neutral, the recording's plant step, and the twin's own lateness.
    let rec = Readback::open(&out);
    let last = num(&p["last_command_before_freeze_sim_s"]);
    let asked = num(&p["frozen_request_sim_s"]);
    // The request came within a cycle or so of the last reply, less the twin's own stalls:
    // the peer dates it by the twin's newest frame plus the wall time since, and a stalled
    // simulation thread writes no frame.
    let stall_s = twin_lateness_s(&s);
    assert!(
        asked > last && asked - last < 0.01 + stall_s,
        "asked at {asked} s, last reply {last} s, the twin stalled up to {stall_s} s"
    );
    let (neutral_s, before) = first_neutral_after(&rec, last).expect("the valves went neutral");
    assert!(
        before != 0.0,
        "the PLC's luff command was applied till then"
    );
    // The PLC dates the request from the twin's last frame plus the wall time since that
    // frame arrived; the frame left late by the twin's lateness and took its write's round
    // trip to arrive, so the estimate of `asked` is early by up to both. The twin's
    // lateness also delays the cycle that applies neutral.
    let late_s = twin_lateness_s(&s);
    let write_s = num(&h["round_trip_us"]["max"]) * 1e-6;
    let bound = 0.050 + 0.001 + 0.002 + 2.0 * late_s + write_s;
    let delay = neutral_s - asked;
    assert!(
        delay > 0.0 && delay <= bound,
        "neutral {:.1} ms after the request the PLC left unanswered (bound {:.1} ms; {:.1} ms after its last reply)",
        delay * 1e3,
        bound * 1e3,
        (neutral_s - last) * 1e3
    );
    // Neutral until the link is back on a new connection (the first reconnection waits
    // 20 ms); then the PLC's commands flow again.
    let luff = rec.series("/valves/luffing", 0);
    let resumed = luff
        .iter()
        .find(|(t, v)| *t > neutral_s && *v != 0.0)
        .map(|(t, _)| *t)
        .expect("commands resume after the reconnection");
    assert!(
        resumed - neutral_s >= 0.02 - 0.002,
        "neutral for {} s",
        resumed - neutral_s
    );
    assert!(num(&h["frames_applied"]) > 1000.0, "{h}");
    assert!(num(&p["writes"]) > 1000.0, "{}", p["writes"]);
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
    let _ = std::fs::remove_file(&layout);
}

#[test]
fn an_old_plc_frame_is_refused_and_never_reaches_a_valve() {
    let _one = serial();
    let Some(py) = python("an_old_plc_frame") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(
        &py,
        port,
        "replay",
        &["--sequence", "--replay-after", "0.5"],
    );
    let layout = layout_with_sequence("replay");
    let (mut c, out, summary) = hil_command(
        port,
        "replay",
        &[
            "--scenario",
            "luff-step",
            "--duration",
            "1.5",
            "--layout",
            layout.to_str().unwrap(),
        ],
    );
    let s = finished(&c.output().unwrap(), &summary);
    let p = peer.stop();
    let h = &s["hil"];
    assert!(
        p["replayed_at_sim_s"].is_number(),
        "the PLC sent its old frame: {p}"
    );
    assert_eq!(num(&h["frames_out_of_order"]), 1.0, "{h}");
    let a = alarms(&s);
    assert_eq!(
        a.iter().filter(|m| m.contains("refused")).count(),
        1,
        "{a:?}"
    );
    // Its slew effort, 0.77, is in no other frame: had it been applied, the plant would
    // have stepped under it.
    let slew = Readback::open(&out).series("/valves/slew", 0);
    assert!(
        slew.iter().all(|(_, v)| *v == 0.0),
        "the old frame reached the slew valve"
    );
    assert!(num(&h["frames_applied"]) > 500.0, "{h}");
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
    let _ = std::fs::remove_file(&layout);
}

#[test]
fn a_plc_that_refuses_sum_writes_gets_one_write_per_symbol() {
    let _one = serial();
    let Some(py) = python("a_plc_that_refuses_sum_writes") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(
        &py,
        port,
        "nosum",
        &["--refuse-sum", "--luff-target-rad", "0.2"],
    );
    let (mut c, out, summary) = hil_command(
        port,
        "nosum",
        &["--scenario", "luff-step", "--duration", "4"],
    );
    let s = finished(&c.output().unwrap(), &summary);
    let p = peer.stop();
    let h = &s["hil"];
    assert_eq!(h["sum_write"], false, "{h}");
    assert!(num(&p["sum_writes_refused"]) >= 1.0, "{p}");
    assert_eq!(num(&p["sum_writes"]), 0.0, "{p}");
    // Both twin → PLC arrays, one write each per exchange.
    let exchanges = num(&h["exchanges"]);
    assert!(exchanges > 1000.0, "{h}");
    assert!(num(&p["single_writes"]) >= 2.0 * exchanges - 2.0, "{p} {h}");
    assert!(alarms(&s).is_empty(), "{:?}", alarms(&s));
    // The loop closed through them: the boom rose from parked more than halfway to the
    // PLC's target.
    let luff = num(&s["joint_ranges"]["luff_deg"]["max"]).to_radians();
    assert!(luff > 0.1, "the luff rose to {luff} rad towards 0.2 rad");
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

#[test]
fn a_lost_plc_is_retried_with_a_doubling_backoff_up_to_a_second() {
    let _one = serial();
    let Some(py) = python("a_lost_plc_is_retried") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(&py, port, "backoff", &[]);
    let (mut c, out, summary) = hil_command(
        port,
        "backoff",
        &["--scenario", "luff-step", "--duration", "6"],
    );
    let child = c.stderr(Stdio::piped()).spawn().unwrap();
    std::thread::sleep(Duration::from_millis(1000));
    peer.stop();
    // In the PLC's place, a listener that takes each connection and closes it at once: the
    // twin's reconnection attempts, timed on this side.
    let listener = std::net::TcpListener::bind(("127.0.0.1", port)).unwrap();
    listener.set_nonblocking(true).unwrap();
    let mut attempts = Vec::new();
    let start = Instant::now();
    while start.elapsed() < Duration::from_millis(3500) {
        match listener.accept() {
            Ok((stream, _)) => {
                attempts.push(start.elapsed().as_secs_f64());
                drop(stream);
            }
            Err(_) => std::thread::sleep(Duration::from_micros(500)),
        }
    }
    drop(listener);
    let s = finished(&child.wait_with_output().unwrap(), &summary);
    assert!(num(&s["hil"]["link_losses"]) >= 1.0);
    // 20, 40, 80, … ms up to 1 s between attempts (each adds the failed attempt's own few
    // milliseconds); the first ones may have found no listener yet.
    let gaps: Vec<f64> = attempts.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(gaps.len() >= 4, "attempts at {attempts:?}");
    let first = (gaps[0] / 0.02).log2().round() as i32;
    for (k, g) in gaps.iter().enumerate() {
        let expected = (0.02 * 2f64.powi(first + k as i32)).min(1.0);
        assert!(
            (expected - 0.002..=expected + 0.03).contains(g),
            "gap {k}: {g:.3} s, expected {expected:.3} s (attempts at {attempts:?})"
        );
    }
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

#[test]
fn a_nan_effort_goes_neutral_and_an_overdriven_one_is_clamped_each_with_one_alarm() {
    let _one = serial();
    let Some(py) =
        python("a_nan_effort_goes_neutral_and_an_overdriven_one_is_clamped_each_with_one_alarm")
    else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(
        &py,
        port,
        "nan",
        &["--nan-after", "0.5", "--overdrive-after", "1.0"],
    );
    let (mut c, out, summary) =
        hil_command(port, "nan", &["--scenario", "luff-step", "--duration", "2"]);
    let s = finished(&c.output().unwrap(), &summary);
    drop(peer);
    let h = &s["hil"];
    // NaN from 0.5 s on, 1.7 from 1 s on, of a 2 s run: of the frames the twin applied, up
    // to 3/4 held the NaN and 1/2 the overdrive, less the peer's start-up; the bounds take
    // half of each, as shares of the frames applied rather than counts of cycles, which a
    // CI run lagging by 633 missed deadlines fell short of.
    let frames = num(&h["frames_applied"]);
    assert!(frames > 200.0, "{h}");
    assert!(num(&h["non_finite_commands"]) > 0.375 * frames, "{h}");
    assert!(num(&h["clamped_commands"]) > 0.25 * frames, "{h}");
    let a = alarms(&s);
    // Each raised once, at its onset: the NaN by the plant's valve guard, the overdrive by
    // the link.
    let valve = alarms_from(&s, "plant.valve");
    let nan: Vec<_> = valve
        .iter()
        .filter(|m| m.starts_with("slew valve command not finite"))
        .collect();
    assert_eq!(nan.len(), 1, "{valve:?}");
    let clamped: Vec<_> = a
        .iter()
        .filter(|m| m.contains("luff_effort = 1.7") && m.contains("clamped to 1"))
        .collect();
    assert_eq!(clamped.len(), 1, "{a:?}");
    // What reached the plant: the slew valve at neutral, the luff command never above 1.
    let rec = Readback::open(&out);
    let slew = rec.series("/valves/slew", 0);
    let luff = rec.series("/valves/luffing", 0);
    assert!(slew
        .iter()
        .filter(|(t, _)| *t > 0.7)
        .all(|(_, v)| *v == 0.0));
    assert!(luff.iter().all(|(_, v)| v.is_finite() && v.abs() <= 1.0));
    assert!(
        luff.iter().any(|(t, v)| *t > 1.2 && *v == 1.0),
        "clamped to 1, not neutral"
    );
    for circuit in ["slew", "luffing", "telescope"] {
        for port in ["port_a", "port_b"] {
            assert!(num(&s[circuit][port]["peak_bar"]).is_finite());
        }
    }
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

#[test]
fn ctrl_c_ends_a_hil_run_cleanly_with_its_summary_and_recording_complete() {
    let _one = serial();
    let Some(py) = python("ctrl_c_ends_a_hil_run_cleanly_with_its_summary_and_recording_complete")
    else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(&py, port, "ctrlc", &[]);
    let (mut c, out, summary) = hil_command(
        port,
        "ctrlc",
        &["--scenario", "luff-step", "--duration", "60"],
    );
    let child = c.stderr(Stdio::piped()).spawn().unwrap();
    std::thread::sleep(Duration::from_millis(2500));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let o = child.wait_with_output().unwrap();
    let s = finished(&o, &summary);
    drop(peer);
    assert_eq!(s["interrupted"], true);
    let stopped = num(&s["sim_time_s"]);
    assert!((1.0..10.0).contains(&stopped), "{stopped}");
    assert!(num(&s["hil"]["exchanges"]) > 500.0);
    let rec = Readback::open(&out);
    let luff = rec.series("/pressures/luffing", 0);
    assert!(
        (luff.last().unwrap().0 - stopped).abs() < 1e-6,
        "recorded to {:?}",
        luff.last()
    );
    assert!(rec.texts("/hil/latency").len() == 1);
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
}

/// `gangway hil` that must fail before running: one line, exit code 2, no recording.
fn refused(port: u16, name: &str, args: &[&str]) -> String {
    let (mut c, out, _) = hil_command(port, name, args);
    let o = c.output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        !out.exists(),
        "a recording was left by a run that did not start"
    );
    stderr
}

#[test]
fn an_unreachable_plc_a_bad_address_or_a_layout_that_does_not_match_is_one_line() {
    let _one = serial();
    let Some(py) =
        python("an_unreachable_plc_a_bad_address_or_a_layout_that_does_not_match_is_one_line")
    else {
        return;
    };
    let port = free_port();
    let run = ["--scenario", "luff-step", "--duration", "1"];
    // Nobody listens.
    let e = refused(port, "absent", &run);
    assert!(e.contains("cannot connect"), "{e}");
    // Malformed addresses.
    for (bad, says) in [
        ("1.2.3.4.1", "six numbers"),
        ("1.2.3.4.1.300", "`300`"),
        ("1.2.3.4.1.1@", "empty"),
        ("1.2.3.4.1.1@127.0.0.1:0", "TCP port"),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_gangway"))
            .args([
                "hil",
                "--plc",
                bad,
                "--scenario",
                "luff-step",
                "--no-record",
            ])
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2));
        assert!(e.contains("--plc") && e.contains(says), "{bad}: {e}");
    }
    // A cycle that is no whole number of ticks: refused before any connection is tried.
    let e = refused(port, "cycle", &[&run[..], &["--cycle-ms", "1.5"]].concat());
    assert!(
        e.contains("--cycle-ms = 1.5") && e.contains("whole number"),
        "{e}"
    );
    // The in-process link's and PLC's knobs do not apply.
    for flag in [["--delay-ms", "5"], ["--pressure-feedback", "on"]] {
        let e = refused(port, "knob", &[&run[..], &flag[..]].concat());
        assert!(e.contains(flag[0]) && e.contains("does not apply"), "{e}");
    }
    // A layout file with a typo in a signal's name: the file and its line.
    let typo = temp("typo.toml");
    std::fs::write(
        &typo,
        gangway::hil::layout::DEFAULT_LAYOUT.replace("slew_angle_rad = 4", "slew_angel_rad = 4"),
    )
    .unwrap();
    let e = refused(
        port,
        "typo",
        &[&run[..], &["--layout", typo.to_str().unwrap()]].concat(),
    );
    assert!(
        e.contains("typo.toml:") && e.contains("slew_angel_rad"),
        "{e}"
    );
    // A PLC whose sensor array is 8 REAL, not 16; one without the motion array.
    let peer = Peer::start(&py, port, "short", &["--input-length", "8"]);
    let e = refused(port, "short", &run);
    assert!(
        e.contains("model/hil/twin.toml")
            && e.contains("symbol[1].length")
            && e.contains("32 bytes"),
        "{e}"
    );
    drop(peer);
    let port = free_port();
    let peer = Peer::start(&py, port, "nomotion", &["--no-motion"]);
    let e = refused(port, "nomotion", &run);
    assert!(
        e.contains("P_Unity.adsMotion") && e.contains("0x710"),
        "{e}"
    );
    drop(peer);
    // A server that does not answer a symbol it lacks (pyads' bare test server): the line
    // names the symbol, the two it did answer, and TwinCAT's 0x710, not a guess at routes.
    let port = free_port();
    let peer = Peer::start(&py, port, "silent", &["--no-motion", "--silent-unknown"]);
    let e = refused(port, "silent", &run);
    assert!(
        e.contains("model/hil/twin.toml (embedded): symbol[2].name = P_Unity.adsMotion")
            && e.contains("answered the lookup of `P_Unity.adsOutput`, `P_Unity.adsInput`")
            && e.contains("0x710")
            && !e.contains("route"),
        "{e}"
    );
    drop(peer);
    let _ = std::fs::remove_file(&typo);
}

/// Faults play the same with a PLC over ADS: the PLC sees the supply pressure fall and the
/// twin's alarm word (a saturated valve, its bit 6), and a lost link freezes its inputs
/// while the twin's watchdog puts the valves to neutral.
#[test]
fn faults_reach_a_plc_over_ads_through_the_layout() {
    let _one = serial();
    let Some(py) = python("faults_reach_a_plc_over_ads_through_the_layout") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(&py, port, "faults", &["--overdrive-after", "0.5"]);
    let file = temp("faults.toml");
    std::fs::write(
        &file,
        "duration_s = 4.0\ndynamics = \"equivalent\"\ncontrol = \"valves\"\n[vessel]\nsea_state = \"calm\"\n\
         [[faults]]\nat_s = 1.0\nkind = \"supply_loss\"\ntime_constant_s = 0.2\n\
         [[faults]]\nat_s = 2.5\nuntil_s = 2.8\nkind = \"link_loss\"\n",
    )
    .unwrap();
    let (mut c, out, summary) =
        hil_command(port, "faults", &["--scenario", file.to_str().unwrap()]);
    let o = c.output().unwrap();
    let s = finished(&o, &summary);
    let p = peer.stop();
    let supply = num(&p["min_supply_bar"]);
    assert!(supply < 20.0, "the PLC saw the supply fall to {supply} bar");
    let bits = num(&p["twin_alarm_bits"]) as u32;
    assert!(
        bits & 64 != 0,
        "the PLC saw the saturated valve's bit: {bits:#b}"
    );
    let frozen = num(&p["longest_frozen_sim_time_s"]);
    assert!(
        (0.2..1.0).contains(&frozen),
        "the PLC's inputs stood still for {frozen} s in a 0.3 s link loss"
    );
    let twin: Vec<String> = s["alarms"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| {
            format!(
                "{} {}",
                a["source"].as_str().unwrap(),
                a["message"].as_str().unwrap()
            )
        })
        .collect();
    // The link loss trips the plant's watchdog, and the link's return clears it (before the
    // PLC's first frame the plant is fail-safe too, with its own alarm).
    let watchdog = twin
        .iter()
        .position(|a| a.starts_with("plant.watchdog no command frame"))
        .unwrap_or_else(|| panic!("no watchdog: {twin:?}"));
    assert!(
        twin[watchdog..]
            .iter()
            .any(|a| a == "plant.watchdog cleared"),
        "{twin:?}"
    );
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
    let _ = std::fs::remove_file(&file);
}

/// A hostile PLC: every command slot random REALs each exchange (NaN, infinities,
/// subnormals, ±3e38, ordinary values), the sequence jumping back one time in ten. The
/// twin holds: every valve the plant steps under is neutral or clamped into [−1, 1], each
/// bad value is alarmed at its onset (never more often than the PLC starts sending one),
/// old frames are refused, nothing in the plant goes non-finite, and the run ends cleanly.
#[test]
fn a_hostile_plc_cannot_put_a_nan_into_the_plant_or_crash_the_twin() {
    let _one = serial();
    let Some(py) = python("a_hostile_plc") else {
        return;
    };
    let port = free_port();
    let peer = Peer::start(&py, port, "hostile", &["--hostile", "7", "--sequence"]);
    let layout = layout_with_sequence("hostile");
    let (mut c, out, summary) = hil_command(
        port,
        "hostile",
        &[
            "--scenario",
            "luff-step",
            "--duration",
            "3",
            "--layout",
            layout.to_str().unwrap(),
        ],
    );
    let s = finished(&c.output().unwrap(), &summary);
    let p = peer.stop();
    let h = &s["hil"];
    let rec = Readback::open(&out);
    for circuit in ["slew", "luffing", "telescope"] {
        let v = rec.series(&format!("/valves/{circuit}"), 0);
        assert!(v.len() > 1000, "{circuit}: {} steps", v.len());
        assert!(
            v.iter().all(|(_, u)| u.is_finite() && u.abs() <= 1.0),
            "{circuit}: a command outside [-1, 1] reached the plant"
        );
        let pressures = rec.series(&format!("/pressures/{circuit}"), 0);
        assert!(pressures.iter().all(|(_, x)| x.is_finite()), "{circuit}");
        for port in ["port_a", "port_b"] {
            assert!(num(&s[circuit][port]["peak_bar"]).is_finite());
        }
    }
    for joint in ["slew_deg", "luff_deg", "telescope_m"] {
        let r = &s["joint_ranges"][joint];
        assert!(num(&r["min"]).is_finite() && num(&r["max"]).is_finite());
    }
    let a = alarms(&s);
    let valve = alarms_from(&s, "plant.valve");
    for (k, (name, axis)) in [
        ("slew_effort", "slew"),
        ("luff_effort", "luff"),
        ("telescope_effort", "telescope"),
    ]
    .iter()
    .enumerate()
    {
        let sent = num(&p["nonfinite_onsets"][k]);
        let over = num(&p["overrange_onsets"][k]);
        let nan_alarms = valve
            .iter()
            .filter(|m| m.starts_with(&format!("{axis} valve command not finite")))
            .count() as f64;
        let clamp_alarms = a
            .iter()
            .filter(|m| m.starts_with(&format!("{name} = ")) && m.contains("clamped"))
            .count() as f64;
        assert!(
            (1.0..=sent).contains(&nan_alarms),
            "{name}: {nan_alarms} non-finite alarms for {sent} onsets sent"
        );
        assert!(
            (1.0..=over).contains(&clamp_alarms),
            "{name}: {clamp_alarms} clamp alarms for {over} onsets sent"
        );
    }
    assert!(num(&p["sequence_jumps_back"]) > 10.0, "{p}");
    assert!(num(&h["frames_out_of_order"]) > 10.0, "{h}");
    assert!(num(&h["frames_applied"]) > 500.0, "{h}");
    let _ = std::fs::remove_file(&out);
    let _ = std::fs::remove_file(&summary);
    let _ = std::fs::remove_file(&layout);
}
