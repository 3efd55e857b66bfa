//! The main job's figures: the spec's operational cycle (section 4.4) in normal, severe and
//! local waves, as the hover and bumper table of docs/control.md states them, at 0 and 10 ms of link
//! delay each way.
//!
//! Measured here, independently of the PLC's own error signal and of the run's summary: the
//! plant's true tip in the world from the URDF's forward kinematics (the mechanism's link
//! poses at the plant's joint positions, not the PLC's DH chain on its encoders, nor the
//! plant's own tip) and the vessel's pose as the sea state prescribes it at that instant,
//! against the world setpoint the PLC stored (the tip at AMC entry, moved only by the
//! operator's joystick); the bumper's force as the contact force's component along the
//! telescope, from the same forward kinematics. The windows come from the scenario's
//! operator timeline, not from the controller's modes.
//!
//! Each figure is read from docs/control.md's table and must hold within a stated margin of at
//! most 1.5×, both ways: a figure that stops being true fails here.

mod common;

use std::sync::atomic::AtomicBool;

use gangway::control::{CommandFrame, Mode, ModeEvent};
use gangway::runtime::runner::{Flow, Sink};
use gangway::scenario::{Scenario, EMBEDDED};
use gangway::sim::simulation::Outputs;
use gangway::studies::run::{run, RunOptions, Summary};
use gangway::{JointPositions, Model};
use nalgebra::{UnitQuaternion, Vector3};

/// One plant step, as measured here.
#[derive(Debug, Clone, Copy)]
struct Row {
    t: f64,
    /// The plant's joints.
    q: JointPositions,
    /// The PLC's world setpoint, and its mode.
    setpoint: Option<Vector3<f64>>,
    mode: Option<Mode>,
    /// The contact force on the tip (world), and whether the tip touches.
    contact_n: Vector3<f64>,
    touching: bool,
}

#[derive(Default)]
struct Trace {
    rows: Vec<Row>,
    commands: CommandFrame,
}

impl Sink for Trace {
    fn observe_control(&mut self, c: &CommandFrame, _: &[ModeEvent]) -> gangway::Result<()> {
        self.commands = *c;
        Ok(())
    }
    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        let status = self.commands.status;
        self.rows.push(Row {
            t: out.time_s,
            q: out.joints.positions,
            setpoint: status.and_then(|s| s.setpoint_w).map(Vector3::from),
            mode: status.map(|s| s.mode),
            contact_n: out.contact.force_n,
            touching: out.contact.penetration_m > 0.0,
        });
        Ok(Flow::Continue)
    }
}

/// A run of `text` (a scenario file named `name`) into `sink`: the scenario and the summary.
fn run_into(model: &Model, name: &str, text: &str, sink: &mut dyn Sink) -> (Scenario, Summary) {
    let s = Scenario::parse(model, name, &format!("{name}.toml"), text, None).unwrap();
    let stop = AtomicBool::new(false);
    let summary = run(
        model,
        &s,
        RunOptions {
            realtime: false,
            sinks: vec![sink],
            stop: &stop,
            controller: None,
        },
    )
    .unwrap();
    (s, summary)
}

/// A run of `text` (a scenario file) with its trace.
fn trace(model: &Model, name: &str, text: &str) -> (Scenario, Summary, Vec<Row>) {
    let mut t = Trace::default();
    let (s, summary) = run_into(model, name, text, &mut t);
    (s, summary, t.rows)
}

/// What the feed-forward's joint-speed model leaves out: the pressure compensator's band, up
/// to δ = √((p* + k_s)/Δp_nom) − 1 more flow than nominal, and the 5 Hz valve's lag 2ζ/ω_n, in s.
fn feed_forward_omissions(model: &Model) -> (f64, f64) {
    let comp = &model.params.luffing.pressure_compensator;
    let nominal = model
        .params
        .luffing
        .directional_valve
        .nominal_pressure_drop_pa;
    let delta = ((comp.setting_pa + comp.spring_band_pa) / nominal).sqrt() - 1.0;
    let v = &model.params.directional_valve;
    (
        delta,
        2.0 * v.damping_ratio / (std::f64::consts::TAU * v.bandwidth_hz),
    )
}

fn shipped(name: &str) -> &'static str {
    EMBEDDED.iter().find(|(n, _)| *n == name).unwrap().1
}

/// The shipped scenario with `extra` appended (a `[plc]` table).
fn with_plc(name: &str, plc: &str) -> String {
    format!("{}\n[plc]\n{plc}\n", shipped(name))
}

/// The independent measure: the tip and the load cell's axis in the world.
struct Truth {
    model: Model,
    tip: usize,
}

impl Truth {
    /// On the spec's controller, `[pi]` the hand gains without the lead (what the tables' rows
    /// name; `SHIPPED` rows take control.toml as it is).
    fn new() -> Truth {
        let model = common::spec_model();
        let tip = model.mechanism.link_index("tip").unwrap();
        Truth { model, tip }
    }

    /// The vessel's pose at `t` as the scenario's sea prescribes it.
    fn vessel(&self, s: &Scenario, t: f64) -> (Vector3<f64>, UnitQuaternion<f64>) {
        let d = s.motion().sample(t).value;
        (
            Vector3::new(d[0], d[1], d[2]),
            UnitQuaternion::from_euler_angles(d[3], d[4], d[5]),
        )
    }

    /// The tip's world position and the telescope's outward axis in the world.
    fn tip(&self, s: &Scenario, r: &Row) -> (Vector3<f64>, Vector3<f64>) {
        let pose = self.model.mechanism.link_poses(&r.q)[self.tip];
        let (o, att) = self.vessel(s, r.t);
        (
            o + att * pose.translation.vector,
            att * (pose.rotation * Vector3::x()),
        )
    }

    fn error_mm(&self, s: &Scenario, r: &Row) -> Option<f64> {
        let sp = r.setpoint?;
        Some((self.tip(s, r).0 - sp).norm() * 1e3)
    }

    /// The load cell: the contact force along the telescope, pushing the tip back.
    fn bumper_n(&self, s: &Scenario, r: &Row) -> f64 {
        -r.contact_n.dot(&self.tip(s, r).1)
    }
}

/// Max and RMS of `v`.
fn max_rms(v: &[f64]) -> (f64, f64) {
    let max = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    (max, rms)
}

/// The AMC hold, from the operator timeline of the operational cycles: AMC engaged (its
/// entry ramp over), the joystick at rest, the tip clear of the turbine: from entry + 1 s
/// to the approach at 20 s, 30-60 s (the spec's 40-60 s hold and the settling before it),
/// and 122-140 s after driving away.
fn in_hold(t: f64, amc_from_s: f64) -> bool {
    (amc_from_s + 1.0..20.0).contains(&t)
        || (30.0..60.0).contains(&t)
        || (122.0..140.0).contains(&t)
}

/// The AMC button's time in the scenario's operator timeline.
fn amc_from_s(name: &str) -> f64 {
    let text = shipped(name);
    let v: toml::Value = toml::from_str(text).unwrap();
    v["operator"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| {
            e.get("buttons")
                .and_then(|b| b.as_array())
                .is_some_and(|b| b.iter().any(|x| x.as_str() == Some("amc")))
        })
        .unwrap()["time_s"]
        .as_float()
        .unwrap()
}

/// What docs/control.md's table states for a scenario at a delay: hold max and RMS, AMC max (mm),
/// the settled bumper's min / mean / max (N).
#[derive(Debug)]
struct Stated {
    hold_max_mm: f64,
    hold_rms_mm: f64,
    amc_max_mm: f64,
    bumper_n: [f64; 3],
}

fn stated(controller: &str, scenario: &str, delay_ms: u32) -> Stated {
    let readme = include_str!("../docs/control.md");
    // The spec's table has no controller column; the others' tables name theirs first.
    let row = readme
        .lines()
        .find(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            if controller == "spec" {
                cells.len() == 8 && cells[1] == scenario && cells[2] == delay_ms.to_string()
            } else {
                cells.len() == 9
                    && cells[1] == controller
                    && cells[2] == scenario
                    && cells[3] == delay_ms.to_string()
            }
        })
        .unwrap_or_else(|| {
            panic!("docs/control.md's hover tables have no row {controller} {scenario} {delay_ms}")
        });
    let mut cells: Vec<&str> = row.split('|').map(str::trim).collect();
    if controller != "spec" {
        cells.remove(1);
    }
    let n = |s: &str| s.parse::<f64>().unwrap();
    let band: Vec<f64> = cells[6].split('/').map(|x| n(x.trim())).collect();
    Stated {
        hold_max_mm: n(cells[3]),
        hold_rms_mm: n(cells[4]),
        amc_max_mm: n(cells[5]),
        bumper_n: [band[0], band[1], band[2]],
    }
}

/// The margin every figure holds within, both ways.
const MARGIN: f64 = 1.5;

fn within_margin(what: &str, measured: f64, figure: f64) {
    assert!(
        measured <= MARGIN * figure && measured >= figure / MARGIN,
        "{what}: measured {measured:.2}, docs/control.md states {figure} (margin {MARGIN}x)"
    );
}

/// What was measured of one row beyond the table: the hold over 42-58 s, the settled bumper's
/// min / mean / max (N).
struct Measured {
    /// Over the spec's own hold, 42-58 s (issue 27's measure of its targets).
    hold_42_58_max_mm: f64,
    bumper_n: [f64; 3],
}

/// The `pi` controller with its Smith predictor set to the link's round trip, as the tables
/// name it.
const PI_PREDICTOR: &str = "pi + predictor";

/// The `pi` controller with the lead on its pressure feedback (`[pi] pressure_lead_ratio =
/// 6`, the rest of `[pi]` as shipped), as the tables name it; with the predictor as well.
const PI_LEAD: &str = "pi + lead";
const PI_LEAD_PREDICTOR: &str = "pi + lead + predictor";

/// The ratio the tables' lead rows set.
const LEAD_RATIO: f64 = 6.0;

/// The shipped controller, control.toml as it is (`pi`, its gains from `gangway tune`, the
/// lead), as the tables name it; with the predictor as well.
const SHIPPED: &str = "shipped";
const SHIPPED_PREDICTOR: &str = "shipped + predictor";

/// Checks one row of the tables (`controller` "spec", "pi", [`PI_PREDICTOR`], [`PI_LEAD`],
/// [`PI_LEAD_PREDICTOR`], [`SHIPPED`] or [`SHIPPED_PREDICTOR`]) against an independent
/// measurement of the run; what it measured.
fn check_row(truth: &Truth, controller: &str, name: &str, delay_ms: u32) -> Measured {
    let s = delay_ms as f64 * 1e-3;
    let shipped_controller = controller.starts_with(SHIPPED);
    let mut model = if shipped_controller {
        common::model()
    } else {
        truth.model.clone()
    };
    if [PI_PREDICTOR, PI_LEAD_PREDICTOR, SHIPPED_PREDICTOR].contains(&controller) {
        model.control.pi.predictor_delay_s = 2.0 * s;
    }
    if [PI_LEAD, PI_LEAD_PREDICTOR].contains(&controller) {
        model.control.pi.pressure_lead_ratio = LEAD_RATIO;
    }
    let kind = if shipped_controller {
        model.control.controller.name()
    } else if controller.starts_with("pi") {
        "pi"
    } else {
        controller
    };
    let text = if delay_ms == 0 && controller == "spec" {
        shipped(name).to_string()
    } else {
        with_plc(
            name,
            &format!("controller = \"{kind}\"\nsensor_delay_s = {s}\ncommand_delay_s = {s}"),
        )
    };
    let (s, summary, rows) = trace(&model, name, &text);
    let want = stated(controller, name, delay_ms);
    let amc_from = amc_from_s(name);
    let hold: Vec<f64> = rows
        .iter()
        .filter(|r| in_hold(r.t, amc_from))
        .map(|r| {
            assert_eq!(r.mode, Some(Mode::Amc), "{name} at {} s: not in AMC", r.t);
            assert!(!r.touching, "{name} at {} s: touching in the hold", r.t);
            truth.error_mm(&s, r).unwrap()
        })
        .collect();
    assert!(hold.len() > 20_000, "{name}: {} hold steps", hold.len());
    let (max, rms) = max_rms(&hold);
    // All of AMC: from entry + its ramp to AMC off at 140 s, bumper mode included.
    let amc: Vec<f64> = rows
        .iter()
        .filter(|r| r.t >= amc_from + 1.0 && r.t < 140.0)
        .filter_map(|r| truth.error_mm(&s, r))
        .collect();
    // The bumper from 2 s after the first contact after the bumper button (60 s) to its
    // release at 110 s: about the setpoint, the band's deviations within the margin.
    let contact = rows
        .iter()
        .find(|r| r.t >= 60.0 && r.touching)
        .expect("the bumper touches")
        .t;
    let band: Vec<f64> = rows
        .iter()
        .filter(|r| r.t >= contact + 2.0 && r.t < 110.0)
        .map(|r| truth.bumper_n(&s, r))
        .collect();
    let set = truth.model.control.bumper.force_setpoint_n;
    let (lo, hi) = (
        band.iter().cloned().fold(f64::INFINITY, f64::min),
        band.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
    );
    let mean = band.iter().sum::<f64>() / band.len() as f64;
    eprintln!(
        "{controller} {name} {delay_ms} ms: hold max {max:.1} RMS {rms:.1} mm, AMC max {:.1} mm, bumper {lo:.0} / {mean:.0} / {hi:.0} N",
        max_rms(&amc).0
    );
    let at = format!("{controller} {name} at {delay_ms} ms");
    within_margin(&format!("{at}: hold max (mm)"), max, want.hold_max_mm);
    within_margin(&format!("{at}: hold RMS (mm)"), rms, want.hold_rms_mm);
    within_margin(
        &format!("{at}: AMC max (mm)"),
        max_rms(&amc).0,
        want.amc_max_mm,
    );
    within_margin(
        &format!("{at}: bumper dip below the setpoint (N)"),
        set - lo,
        set - want.bumper_n[0],
    );
    within_margin(
        &format!("{at}: bumper rise above the setpoint (N)"),
        hi - set,
        want.bumper_n[2] - set,
    );
    common::assert_rel(
        &format!("{at}: bumper mean (N)"),
        mean,
        want.bumper_n[1],
        0.01,
    );
    // The summary agrees with this measure (to within the step between a plant step's
    // vessel and its tip, both are the plant's truth).
    let c = summary.control.as_ref().unwrap();
    common::assert_abs(
        &format!("{at}: the summary's hold max"),
        c.amc_hold.tip_error_mm.max,
        max,
        0.5,
        "mm",
    );
    let spec_hold: Vec<f64> = rows
        .iter()
        .filter(|r| (42.0..58.0).contains(&r.t))
        .filter_map(|r| truth.error_mm(&s, r))
        .collect();
    assert!(
        spec_hold.len() > 7_900,
        "{at}: {} steps in 42-58 s",
        spec_hold.len()
    );
    Measured {
        hold_42_58_max_mm: max_rms(&spec_hold).0,
        bumper_n: [lo, mean, hi],
    }
}

#[test]
fn the_operational_cycle_in_normal_waves_holds_the_manuals_hover_and_bumper_figures() {
    let truth = Truth::new();
    for delay in [0, 10] {
        check_row(&truth, "spec", "operation-normal", delay);
    }
}

#[test]
fn the_operational_cycle_in_severe_waves_holds_the_manuals_hover_and_bumper_figures() {
    let truth = Truth::new();
    for delay in [0, 10] {
        check_row(&truth, "spec", "operation-severe", delay);
    }
}

#[test]
fn the_operational_cycle_in_local_waves_holds_the_manuals_hover_and_bumper_figures() {
    let truth = Truth::new();
    for delay in [0, 10] {
        check_row(&truth, "spec", "operation-local", delay);
    }
}

/// The `pi` controller's rows of docs/control.md at 0 and 10 ms, and issue 27's targets at
/// 0 ms with the spec's 5 Hz valves: the hold (the spec's, 42-58 s) under 25 mm in severe
/// waves and under 35 mm in local waves with rotations; the bumper within 4000 ± 1000 N from 2 s after contact in
/// severe, normal and local waves.
#[test]
fn the_pi_controller_holds_its_figures_and_the_hover_and_bumper_targets() {
    let truth = Truth::new();
    for name in ["operation-normal", "operation-severe", "operation-local"] {
        let m = check_row(&truth, "pi", name, 0);
        let [lo, _, hi] = m.bumper_n;
        assert!(
            (3000.0..=5000.0).contains(&lo) && (3000.0..=5000.0).contains(&hi),
            "{name}: bumper {lo:.0}-{hi:.0} N"
        );
        let target_mm = match name {
            "operation-severe" => Some(25.0),
            "operation-local" => Some(35.0),
            _ => None,
        };
        eprintln!("pi {name}: 42-58 s max {:.1} mm", m.hold_42_58_max_mm);
        if let Some(t) = target_mm {
            assert!(
                m.hold_42_58_max_mm < t,
                "{name}: 42-58 s max {:.1} mm",
                m.hold_42_58_max_mm
            );
        }
        check_row(&truth, "pi", name, 10);
    }
}

/// Issue 27's delay target: with 20 ms each way the `pi` controller's Smith predictor, set
/// to the 40 ms round trip, holds the tip within 100 mm over the spec's hold (42-58 s) in
/// severe waves, where the same controller without it does not. Its rows of docs/control.md
/// at 10 and 20 ms in all three seas, and the row without it.
#[test]
fn the_smith_predictor_holds_the_hover_target_with_20_ms_each_way() {
    let truth = Truth::new();
    let without = check_row(&truth, "pi", "operation-severe", 20);
    let with = check_row(&truth, PI_PREDICTOR, "operation-severe", 20);
    eprintln!(
        "severe, 20 ms each way, 42-58 s max: {:.1} mm with the predictor, {:.1} mm without",
        with.hold_42_58_max_mm, without.hold_42_58_max_mm
    );
    assert!(with.hold_42_58_max_mm < 100.0);
    assert!(without.hold_42_58_max_mm > 100.0);
    check_row(&truth, PI_PREDICTOR, "operation-severe", 10);
    for name in ["operation-normal", "operation-local"] {
        for delay in [10, 20] {
            check_row(&truth, PI_PREDICTOR, name, delay);
        }
    }
}

/// Issue 27's targets met together, in one configuration, for `controller` and the same with
/// its predictor (`predicted`): over the spec's hold (42-58 s) under 25 mm in severe waves,
/// under 35 mm in local waves with rotations, under 100 mm in severe waves over a link of
/// 20 ms each way with the Smith predictor set to the 40 ms round trip; the bumper within
/// 4000 ± 1000 N from 2 s after contact in normal, severe and local waves, and with the
/// delay. Each row as docs/control.md states it, and the row at 20 ms without the predictor.
fn meets_the_targets_together(controller: &str, predicted: &str) {
    let truth = Truth::new();
    let within_band = |at: &str, m: &Measured| {
        let [lo, _, hi] = m.bumper_n;
        assert!(
            lo >= 3000.0 && hi <= 5000.0,
            "{controller} {at}: bumper {lo:.0}-{hi:.0} N"
        );
    };
    for (name, target_mm) in [
        ("operation-normal", 25.0),
        ("operation-severe", 25.0),
        ("operation-local", 35.0),
    ] {
        let m = check_row(&truth, controller, name, 0);
        eprintln!(
            "{controller} {name}: 42-58 s max {:.1} mm",
            m.hold_42_58_max_mm
        );
        assert!(
            m.hold_42_58_max_mm < target_mm,
            "{controller} {name}: 42-58 s max {:.1} mm",
            m.hold_42_58_max_mm
        );
        within_band(name, &m);
    }
    check_row(&truth, controller, "operation-severe", 20);
    let delayed = check_row(&truth, predicted, "operation-severe", 20);
    eprintln!(
        "severe, {predicted}, 20 ms each way: 42-58 s max {:.1} mm",
        delayed.hold_42_58_max_mm
    );
    assert!(delayed.hold_42_58_max_mm < 100.0);
    within_band("severe, 20 ms each way", &delayed);
}

/// The `pi` controller with the hand gains and the lead on its pressure feedback (its ripple
/// under 2 bar is `the_pressure_lead_holds_the_luffs_ripple_under_2_bar_without_cavitating`'s).
#[test]
fn the_pi_controller_with_its_lead_meets_the_hover_bumper_and_delay_targets_together() {
    meets_the_targets_together(PI_LEAD, PI_LEAD_PREDICTOR);
}

/// The shipped controller, control.toml as it is: `pi` with the gains `gangway tune` finds
/// and the lead (its ripple: `the_shipped_controllers_main_job_holds_the_ripple_under_2_bar`).
#[test]
fn the_shipped_controller_meets_the_hover_bumper_and_delay_targets_together() {
    meets_the_targets_together(SHIPPED, SHIPPED_PREDICTOR);
}

/// The limit case: the `pi` controller with no integral (T_i = 0 on every axis) is the
/// spec's, bit for bit, over the main job's first 30 s (AMC entry and the approach).
#[test]
fn the_pi_controller_without_its_integral_is_the_spec_bit_for_bit() {
    let truth = Truth::new();
    let mut model = truth.model.clone();
    model.control.pi.integral_time_s = [0.0; 3];
    let short = |text: &str| text.replace("duration_s = 165.0", "duration_s = 30.0");
    let spec = short(shipped("operation-normal"));
    let pi = short(&with_plc("operation-normal", "controller = \"pi\""));
    let (_, _, a) = trace(&model, "operation-normal", &spec);
    let (_, _, b) = trace(&model, "operation-normal", &pi);
    assert_eq!(a.len(), b.len());
    assert!(a.len() > 14_000, "{} steps", a.len());
    let bits = |r: &Row| r.q.as_vector().map(f64::to_bits);
    assert!(a.iter().zip(&b).all(|(x, y)| bits(x) == bits(y)));
    // And with its integral, it is not.
    let (_, _, c) = trace(&truth.model, "operation-normal", &pi);
    assert!(a.iter().zip(&c).any(|(x, y)| bits(x) != bits(y)));
}

/// Normal waves: the bumper within 4000 ± 1000 N, min and max, from 2 s after contact.
#[test]
fn the_bumper_holds_4000_n_within_1000_n_in_normal_waves() {
    let truth = Truth::new();
    let (s, _, rows) = trace(
        &truth.model,
        "operation-normal",
        shipped("operation-normal"),
    );
    let contact = rows.iter().find(|r| r.t >= 60.0 && r.touching).unwrap().t;
    for r in rows.iter().filter(|r| r.t >= contact + 2.0 && r.t < 110.0) {
        let f = truth.bumper_n(&s, r);
        assert!((3000.0..=5000.0).contains(&f), "{f} N at {} s", r.t);
    }
}

/// Without rotation compensation the PLC reckons the tip with the vessel level: it holds
/// its reckoned tip on the setpoint, so the true tip is off by (R − I)(s − o), the vessel's
/// rotation R acting on the lever from the vessel's origin o to the setpoint s (26 m up and
/// 31 m out: 5° of roll is 2.3 m). The hold's error must follow that prediction, far above
/// the compensated run's.
#[test]
fn rotation_compensation_is_worth_the_rotations_times_their_lever_arm() {
    let truth = Truth::new();
    let name = "operation-local";
    let amc_from = amc_from_s(name);
    let (on_s, _, on) = trace(&truth.model, name, shipped(name));
    let (off_s, _, off) = trace(
        &truth.model,
        name,
        &with_plc(name, "compensate_rotations = false"),
    );
    let hold = |s: &Scenario, rows: &[Row]| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| (amc_from + 1.0..20.0).contains(&r.t) && r.mode == Some(Mode::Amc))
            .map(|r| {
                let sp = r.setpoint.unwrap();
                let (o, att) = truth.vessel(s, r.t);
                let predicted =
                    (att.to_rotation_matrix().matrix() - nalgebra::Matrix3::identity()) * (sp - o);
                (truth.error_mm(s, r).unwrap(), predicted.norm() * 1e3)
            })
            .collect()
    };
    let on = hold(&on_s, &on);
    let off = hold(&off_s, &off);
    let rms = |v: &[(f64, f64)], k: usize| {
        (v.iter()
            .map(|p| if k == 0 { p.0 * p.0 } else { p.1 * p.1 })
            .sum::<f64>()
            / v.len() as f64)
            .sqrt()
    };
    let (off_rms, predicted_rms, on_rms) = (rms(&off, 0), rms(&off, 1), rms(&on, 0));
    eprintln!(
        "local hold: uncompensated {off_rms:.0} mm RMS, predicted {predicted_rms:.0} mm, compensated {on_rms:.1} mm"
    );
    common::assert_rel(
        "uncompensated hold RMS against (R - I)(s - o)",
        off_rms,
        predicted_rms,
        0.05,
    );
    assert!(
        off_rms > 10.0 * on_rms,
        "uncompensated {off_rms:.0} mm RMS, compensated {on_rms:.0} mm RMS"
    );
}

/// Pure heave A sin(ωt) with the tip held in AMC, `feed_forward` on or off: per
/// direction of the luff (0: rising, the vessel falling; 1: lowering), the largest error of
/// the tip averaged over 0.5 s (which takes out the luff's 4 Hz ripple with the 5 Hz valve,
/// two periods, and keeps the wave's 21 s period), and the largest instantaneous error.
/// How long after the luff's reversal the feed-forward's residual is not judged, in s.
const REVERSAL_S: f64 = 1.0;

fn heave_hold(model: &Model, feed_forward: bool, a: f64, w: f64) -> ([f64; 2], [f64; 2]) {
    let mut truth = Truth::new();
    truth.model = model.clone();
    truth.model.params.sea_states.insert(
        "heave".into(),
        toml::from_str(&format!(
            "heave_m = [{{ amplitude = {a}, frequency_rad_s = {w} }}]"
        ))
        .unwrap(),
    );
    truth.model.control.position.rate_feed_forward = feed_forward;
    let text = r#"
duration_s = 55.0
dynamics = "multibody"
control = "plc"
[vessel]
sea_state = "heave"
[initial]
telescope_m = 1.5
[[operator]]
time_s = 1.0
buttons = ["amc"]
"#;
    let (s, _, rows) = trace(&truth.model, "heave", text);
    let errors: Vec<(f64, Vector3<f64>)> = rows
        .iter()
        .map(|r| (r.t, truth.tip(&s, r).0 - r.setpoint.unwrap_or_default()))
        .collect();
    let half = 125; // plant steps in 0.25 s
    let (mut averaged, mut raw) = ([0.0f64; 2], [0.0f64; 2]);
    for k in half..errors.len() - half {
        let (t, e) = errors[k];
        if t < 15.0 {
            continue;
        }
        assert_eq!(rows[k].mode, Some(Mode::Amc));
        let mean = errors[k - half..=k + half]
            .iter()
            .map(|x| x.1)
            .sum::<Vector3<f64>>()
            / (2 * half + 1) as f64;
        // The vessel rising: the luff lowers to hold the tip. Not within a second of a
        // reversal, where the counterbalance valve's pilot pressure builds up first.
        let rate = s.motion().sample(t).rate[2];
        if rate.abs() < a * w * (w * REVERSAL_S).sin() {
            continue;
        }
        let side = usize::from(rate > 0.0);
        averaged[side] = averaged[side].max(mean.norm() * 1e3);
        raw[side] = raw[side].max(e.norm() * 1e3);
    }
    (averaged, raw)
}

/// The feed-forward's worth under pure heave, A = 1 m at ω = 0.3 rad/s, in each direction of
/// the luff. The P loop alone (crossover ω_c = K_p q̇_max) leaves ω A/ω_c at the tip: 94 mm
/// rising, 46 mm lowering (the cylinder meters in on the rod side, A_a/A_b = 2.04 times
/// faster per command). With u = K_p e + q̇_sp/q̇_max, the loop's error is what the
/// feed-forward misses, through the same P loop: its gain error δ (the pressure compensator
/// holds the valve's Δp between its setting p* and p* + k_s, so the flow per command is
/// that of q̇_max within √((p* + k_s)/Δp_nom) − 1 = 9.5 %) and its lag T (the 5 Hz valve's
/// 2ζ/ω_n = 51 ms, half a PLC cycle, and half a plant step of the motion reference unit's
/// sample), a residual of (δ + ωT) ω A/ω_c: 10.5 mm rising, 5.1 mm lowering, which only the
/// feed-forward meets. The luff's 4 Hz ripple with the spec's 5 Hz valve rides on top of it
/// when lowering (averaged out here over two of its periods; reported beside).
#[test]
fn amc_under_pure_heave_leaves_only_the_feed_forwards_residual_in_both_directions() {
    // The spec's controller: u = K_p e + q̇_sp/q̇_max, which the bound is derived for.
    let model = common::spec_model();
    let (a, w) = (1.0, 0.3);
    let d = gangway::control::PlcDesign::from_model(&model).unwrap();
    let kp = model.control.position.luff_gain_per_rad;
    let (delta, valve_lag_s) = feed_forward_omissions(&model);
    let lag_s =
        valve_lag_s + 0.5 * model.control.cycle_s + 0.5 * model.params.simulation.mechanics_step_s;
    let p_bound_mm = [d.max_joint_speed.luff, d.max_joint_speed_negative.luff]
        .map(|q_max| w * a / (kp * q_max) * 1e3);
    let ff_bound_mm = p_bound_mm.map(|p| (delta + w * lag_s) * p);
    let (with, with_raw) = heave_hold(&model, true, a, w);
    let (without, _) = heave_hold(&model, false, a, w);
    eprintln!(
        "pure heave: P-loop bound {p_bound_mm:.1?} mm, feed-forward bound {ff_bound_mm:.1?} mm; \
         averaged error with {with:.1?}, without {without:.1?}; instantaneous with {with_raw:.1?} mm"
    );
    for (k, dir) in ["rising", "lowering"].iter().enumerate() {
        assert!(
            with[k] < ff_bound_mm[k],
            "{dir}: {:.1} mm with the feed-forward, its residual's bound {:.1} mm",
            with[k],
            ff_bound_mm[k]
        );
        assert!(
            without[k] > ff_bound_mm[k] * 3.0,
            "{dir}: {:.1} mm without the feed-forward must miss its bound {:.1} mm",
            without[k],
            ff_bound_mm[k]
        );
    }
}

/// The luff A pressure through a first-order high-pass of time constant 1 s over the AMC
/// hold of `text` (30-60 s), from 20 s so that the filter has settled: its RMS (bar), its
/// range (bar), and its main frequency from the zero crossings of the high-passed signal.
fn luff_ripple(model: &Model, text: &str) -> (f64, f64, f64, f64) {
    #[derive(Default)]
    struct Luff(Vec<(f64, f64)>);
    impl Sink for Luff {
        fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
            self.0
                .push((out.time_s, out.port_pressures_pa.luff[0] / 1e5));
            Ok(Flow::Continue)
        }
    }
    let mut luff = Luff::default();
    let (s, _) = run_into(model, "ripple", text, &mut luff);
    let (tau, dt) = (1.0, s.stepping().mechanics_step_s);
    let (mut low, mut out) = (luff.0[0].1, Vec::new());
    for &(t, p) in &luff.0 {
        low += dt / (tau + dt) * (p - low);
        if (30.0..60.0).contains(&t) {
            out.push((t, p, p - low));
        }
    }
    let rms = (out.iter().map(|x| x.2 * x.2).sum::<f64>() / out.len() as f64).sqrt();
    let lo = out.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
    let hi = out.iter().map(|x| x.1).fold(f64::NEG_INFINITY, f64::max);
    // The strongest frequency between 1 and 10 Hz, by its discrete Fourier amplitude on a
    // 0.05 Hz grid.
    let peak = (20..=200)
        .map(|k| {
            let f = k as f64 * 0.05;
            let (c, s) = out.iter().fold((0.0, 0.0), |(c, s), x| {
                let (sn, cs) = (std::f64::consts::TAU * f * x.0).sin_cos();
                (c + x.2 * cs, s + x.2 * sn)
            });
            (f, c * c + s * s)
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap()
        .0;
    (rms, lo, hi, peak)
}

/// Issue 27's ripple target on the main job as shipped (`operation-normal` under
/// control.toml's `pi`, its tuned gains and the lead): the luff A ripple in AMC (30-60 s, 1 s
/// high-pass) under 2 bar RMS, as the README states it (1.64 bar within 10 %, 78-91 bar
/// within 5 bar), where the
/// spec's controller rings at 6 (the next test); in severe waves the luffing does not
/// cavitate.
#[test]
fn the_shipped_controllers_main_job_holds_the_ripple_under_2_bar() {
    let model = common::model();
    let (rms, lo, hi, f) = luff_ripple(&model, shipped("operation-normal"));
    eprintln!("the main job's ripple: {rms:.2} bar RMS ({f:.2} Hz), {lo:.0}-{hi:.0} bar");
    assert!(rms < 2.0, "{rms} bar");
    common::assert_rel("the README's ripple (bar RMS)", rms, 1.64, 0.1);
    assert!(lo > 78.0 - 5.0 && hi < 91.0 + 5.0, "{lo}-{hi} bar");
    let void = luff_void_ml(&model, "operation-severe", shipped("operation-severe"));
    assert_eq!(void, 0.0, "the luffing cavitates in severe waves");
}

/// The ripple the main job's luff plot shows in AMC under the spec's controller (the README,
/// beside the main job): in operation-normal's hold the luff A pressure rings at 4.25 Hz,
/// 6.0 bar RMS after a 1 s high-pass (72-102 bar). Converged in the step: the same at a 4×
/// smaller plant step. It is the spec's marginal 5 Hz valve: 1.4 bar RMS with the 15 Hz
/// valve and no 4 Hz peak; without the pressure feedback the luff limit-cycles, 116 bar RMS
/// between the floor and 319 bar.
#[test]
fn the_luffs_ripple_in_amc_is_the_5_hz_valves_and_converged_in_the_step() {
    let text = shipped("operation-normal");
    let (rms, lo, hi, f) = luff_ripple(&common::spec_model(), text);
    within_margin("ripple RMS (bar)", rms, 6.0);
    within_margin("ripple frequency (Hz)", f, 4.25);
    assert!(lo > 72.0 - 5.0 && hi < 102.0 + 5.0, "{lo}-{hi} bar");
    let fine = format!(
        "{}\n[steps]\nmechanics_step_s = 0.0005\nhydraulic_substeps = 2\n",
        text.replace("duration_s = 165.0", "duration_s = 60.0")
    );
    let (fine_rms, _, _, fine_f) = luff_ripple(&common::spec_model(), &fine);
    common::assert_rel("ripple RMS at a 4x smaller step", fine_rms, rms, 0.03);
    common::assert_abs("its frequency", fine_f, f, 0.05, "Hz");
    let mut fast = common::spec_model();
    fast.params.directional_valve.bandwidth_hz = 15.0;
    let (fast_rms, _, _, fast_f) = luff_ripple(&fast, text);
    within_margin("ripple RMS with the 15 Hz valve (bar)", fast_rms, 1.4);
    assert!(
        fast_f < 3.0,
        "no 4 Hz peak with the 15 Hz valve: {fast_f} Hz"
    );
    let mut off = common::spec_model();
    off.control.pressure_feedback.enabled = false;
    let (off_rms, off_lo, off_hi, _) = luff_ripple(&off, text);
    within_margin("without pressure feedback (bar RMS)", off_rms, 116.0);
    assert!(off_lo < 0.1 && off_hi > 300.0, "{off_lo}-{off_hi} bar");
}

/// The main job, clean: each operational cycle ends where it began (the park button's
/// return, within its tolerance), with no plant alarm and no stow advisory; and with up to
/// 20 ms of link delay each way none of the control system's alarms. Under the shipped
/// controller and under the spec's.
#[test]
fn the_operational_cycles_end_at_their_initial_pose_without_an_alarm() {
    let shipped_model = common::model();
    let spec = common::spec_model();
    let k = shipped_model.control.park.tolerance;
    let cycles = ["operation-normal", "operation-severe", "operation-local"];
    for (model, name) in [&shipped_model, &spec]
        .into_iter()
        .flat_map(|m| cycles.map(|c| (m, c)))
    {
        let (s, summary, rows) = trace(model, name, shipped(name));
        let label = format!("{name} under {}", model.control.controller.name());
        let lines: Vec<String> = summary.alarms.iter().map(|a| a.line()).collect();
        assert!(lines.is_empty(), "{label}: {lines:?}");
        let end = rows.last().unwrap();
        let (q, q0) = (end.q.as_vector(), s.initial().as_vector());
        for a in 0..3 {
            assert!(
                (q[a] - q0[a]).abs() <= k[a],
                "{label}: joint {a} ends at {} against {} (tolerance {})",
                q[a],
                q0[a],
                k[a]
            );
        }
        assert_eq!(end.mode, Some(Mode::Manual), "{label}");
        let c = summary.control.unwrap();
        assert!(
            c.modes
                .iter()
                .any(|m| m.reason.as_deref() == Some("parked")),
            "{label}: {:?}",
            c.modes
        );
        let delayed = with_plc(name, "sensor_delay_s = 0.02\ncommand_delay_s = 0.02");
        let (_, summary, _) = trace(model, name, &delayed);
        let plc: Vec<String> = summary
            .alarms
            .iter()
            .filter(|a| a.source.starts_with("plc."))
            .map(|a| a.line())
            .collect();
        assert!(plc.is_empty(), "{label} at 20 ms: {plc:?}");
    }
}

/// Each plant step: its time, the luffing command applied over it (as the loop computed it,
/// before the deadband compensation, arrived over the link) and the plant's luff angle.
#[derive(Default)]
struct Applied {
    luff: f64,
    rows: Vec<(f64, f64, f64)>,
}

impl Sink for Applied {
    fn observe_control(&mut self, c: &CommandFrame, _: &[ModeEvent]) -> gangway::Result<()> {
        let parts = c.status.map(|s| s.parts.luff.deadband).unwrap_or(0.0);
        self.luff = c.valves.luff - parts;
        Ok(())
    }
    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        let q = out.joints.positions.luff_angle_rad;
        self.rows.push((out.time_s, self.luff, q));
        Ok(Flow::Continue)
    }
}

/// The Smith predictor's model against the plant: over the hold in severe waves with 20 ms
/// each way, what the commands in flight move the luffing at the valve's nominal joint speed
/// (u q̇_max, A_a/A_b faster lowering) against what the plant's luffing joint does over the
/// 40 ms round trip. The model leaves out the valve's lag (2ζ/ω_n = 51 ms: a window's motion
/// is that of commands T_v earlier) and the pressure compensator's band (up to δ = 9.5 % more
/// flow), so lifting, its residual stays within δ|P| + q̇_max T_v |Δu| in RMS and under half
/// the motion. Lowering it does not: the counterbalance valve opens only once the rod side's
/// pressure has built up to its pilot setting, a dead time the model has not, and the
/// residual exceeds the motion. docs/control.md states both.
#[test]
fn the_smith_predictors_motion_in_flight_is_the_plants_within_the_valves_lag_and_gain() {
    let truth = Truth::new();
    let mut model = truth.model.clone();
    let (d, l) = (0.02, 0.04);
    model.control.pi.predictor_delay_s = l;
    let name = "operation-severe";
    let text = with_plc(
        name,
        &format!("controller = \"pi\"\nsensor_delay_s = {d}\ncommand_delay_s = {d}"),
    )
    .replace("duration_s = 165.0", "duration_s = 60.0");
    let mut applied = Applied::default();
    run_into(&model, name, &text, &mut applied);
    let design = gangway::control::PlcDesign::from_model(&model).unwrap();
    let speed = |u: f64| design.joint_speed(gangway::Axis::Luff, u);
    let (delta, lag_s) = feed_forward_omissions(&model);
    let step_s = model.params.simulation.mechanics_step_s;
    let rows = &applied.rows;
    let steps = (l / step_s).round() as usize;
    // Sums of squares of the residual, the motion and the bound, lifting and lowering.
    let mut sums = [[0.0; 4]; 2];
    for (i, &(t, _, q)) in rows.iter().enumerate() {
        if !(42.0..58.0).contains(&t) {
            continue;
        }
        // The commands the predictor sums at the cycle that reads this step's sample (sent
        // over the last L) arrive over [t, t + L): their motion against the plant's.
        let window = &rows[i + 1..=i + steps];
        let predicted: f64 = window.iter().map(|&(_, u, _)| u * speed(u) * step_s).sum();
        let actual = window[steps - 1].2 - q;
        let du = window[steps - 1].1 - window[0].1;
        let bound = delta * predicted.abs() + speed(1.0).max(speed(-1.0)) * lag_s * du.abs();
        let s = &mut sums[usize::from(predicted < 0.0)];
        s[0] += (actual - predicted).powi(2);
        s[1] += actual.powi(2);
        s[2] += bound.powi(2);
        s[3] += 1.0;
    }
    let rms = sums.map(|s| [s[0], s[1], s[2]].map(|x| (x / s[3]).sqrt()));
    for (k, what) in ["lifting", "lowering"].iter().enumerate() {
        let [r, a, b] = rms[k];
        eprintln!(
            "luff over 40 ms, {what} ({} windows): motion {:.3} mrad RMS, residual {:.3}, bound {:.3} (T_v {:.0} ms, δ {:.1} %)",
            sums[k][3],
            a * 1e3,
            r * 1e3,
            b * 1e3,
            lag_s * 1e3,
            delta * 100.0
        );
    }
    assert!(sums[0][3] > 3000.0 && sums[1][3] > 1000.0);
    let [r, a, b] = rms[0];
    assert!(r <= b, "lifting: residual {r:.2e} above the bound {b:.2e}");
    assert!(
        r < 0.5 * a,
        "lifting: residual {r:.2e} against the motion {a:.2e}"
    );
    let [r, a, _] = rms[1];
    assert!(
        r > a,
        "lowering: residual {r:.2e} within the motion {a:.2e}"
    );
}

/// The largest void in the luffing circuit over a run of `text` (cavitation), in ml.
fn luff_void_ml(model: &Model, name: &str, text: &str) -> f64 {
    #[derive(Default)]
    struct Void(f64);
    impl Sink for Void {
        fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
            let v: f64 = out.circuit(gangway::Axis::Luff).voids_m3.iter().sum();
            self.0 = self.0.max(v * 1e6);
            Ok(Flow::Continue)
        }
    }
    let mut void = Void::default();
    run_into(model, name, text, &mut void);
    void.0
}

/// Issue 27's ripple target with the `pi` controller's lead on its pressure feedback
/// (`[pi] pressure_lead_ratio = 6`, its advance largest at 12 Hz, 0.003 per bar, waiting 5 s
/// after AMC entry and ramping in over 5 s): the luff A ripple in `operation-normal`'s AMC
/// (30-60 s, 1 s high-pass) under 2 bar RMS, where the same controller without it rings at
/// about 6; in severe waves the luffing does not cavitate, and the spec's hold (42-58 s)
/// stays under 25 mm in severe waves and 35 mm in local waves. The wait is what keeps the
/// entry from cavitating: the lead at once, through AMC entry's transient in severe waves,
/// opens a void in the luffing.
#[test]
fn the_pressure_lead_holds_the_luffs_ripple_under_2_bar_without_cavitating() {
    let truth = Truth::new();
    let mut lead = truth.model.clone();
    lead.control.pi.pressure_lead_ratio = 6.0;
    let pi = "controller = \"pi\"";
    let (rms, _, _, f) = luff_ripple(&lead, &with_plc("operation-normal", pi));
    let (without, _, _, _) = luff_ripple(&truth.model, &with_plc("operation-normal", pi));
    eprintln!("ripple with the lead {rms:.2} bar RMS ({f:.2} Hz), without {without:.2}");
    assert!(rms < 2.0 && without > 5.0, "{rms} against {without} bar");
    for (name, target_mm) in [("operation-severe", 25.0), ("operation-local", 35.0)] {
        let text = with_plc(name, pi);
        let (s, _, rows) = trace(&lead, name, &text);
        let hold: Vec<f64> = rows
            .iter()
            .filter(|r| (42.0..58.0).contains(&r.t))
            .filter_map(|r| truth.error_mm(&s, r))
            .collect();
        let (max, _) = max_rms(&hold);
        let void = luff_void_ml(&lead, name, &text);
        eprintln!("{name} with the lead: 42-58 s max {max:.1} mm, largest void {void:.2} ml");
        assert!(hold.len() > 7_900 && max < target_mm, "{name}: {max:.1} mm");
        assert_eq!(void, 0.0, "{name}: the luffing cavitates");
    }
    let mut at_once = lead.clone();
    at_once.control.pi.pressure_lead_after_entry_s = 0.0;
    at_once.control.pi.pressure_lead_ratio = 6.0;
    at_once.control.pi.pressure_lead_ramp_s = 0.001;
    let void = luff_void_ml(
        &at_once,
        "operation-severe",
        &with_plc("operation-severe", pi),
    );
    eprintln!("severe, the lead at once: largest void {void:.1} ml");
    assert!(void > 10.0, "{void} ml");
}

/// The `spec` controller's results unchanged, bit for bit (issue 27): `operation-severe`
/// under `controller = "spec"`, its whole summary (every number at full precision, the mode
/// log and the alarms; the wall-clock fields aside, they time the machine) against the one
/// committed in `tests/data/spec-operation-severe-summary.json`, written when the default
/// became `pi` (2026-12-24). A change that means to move the spec's results writes it anew
/// with `GANGWAY_WRITE_GOLDEN=1` and says so.
#[test]
fn the_spec_controllers_results_are_unchanged_bit_for_bit() {
    let name = "operation-severe";
    let whole = |model: &Model| {
        let (_, summary) = run_into(model, name, shipped(name), &mut Trace::default());
        let mut v = serde_json::to_value(&summary).unwrap();
        for wall in ["wall_time_s", "real_time_factor", "controller_wall_time_s"] {
            v.as_object_mut().unwrap().remove(wall);
        }
        serde_json::to_string_pretty(&v).unwrap() + "\n"
    };
    let got = whole(&common::spec_model());
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/spec-operation-severe-summary.json"
    );
    if std::env::var_os("GANGWAY_WRITE_GOLDEN").is_some() {
        std::fs::write(path, &got).unwrap();
    }
    let want = std::fs::read_to_string(path).unwrap();
    assert!(
        got == want,
        "the spec controller's {name} summary moved from {path}"
    );
    // The shipped controller's is another run: the file holds the spec's.
    assert_ne!(whole(&common::model()), want);
}
