//! The operability study: its search on Hs against a full sweep, its independence of threads
//! and shards (bit for bit), the bumper case's force band about its setpoint, the shipped
//! scatter diagram against the closed-form distribution it was made from, and bad input.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::AtomicBool;

use gangway::sim::plant::Backend;
use gangway::studies::operability::case::{run_case, CaseSettings, SeaSettings};
use gangway::studies::operability::study::Progress;
use gangway::studies::operability::{Case, CaseMode, Criteria, Scatter, Shard, Study};

fn gangway(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(args)
        .output()
        .expect("gangway runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("gangway-operability-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn study(hs_m: Vec<f64>, tp_s: Vec<f64>, heading_deg: Vec<f64>, duration_s: f64) -> Study {
    Study {
        hs_m,
        tp_s,
        heading_deg,
        duration_s,
        seeds: vec![1],
        modes: vec![CaseMode::Amc],
        dynamics: Backend::Multibody,
        criteria: Criteria::embedded(),
        raos: "built-in".into(),
        spreading_s: None,
        layout: "walk-to-work".into(),
        model: "test".into(),
        gangway_version: "test".into(),
    }
}

/// The search (the highest Hs, then bisection below it) runs at most 1 + ⌈log2 n⌉ cases,
/// 4 for these 6, where a sweep runs n; it must find the limit the sweep finds: the highest
/// Hs below the first failure (the sweep also checks the monotonicity the search assumes).
/// A 45 mm hover criterion puts the limit inside the grid. (At Tp 8 s the hover error falls
/// again from Hs 3.0 to 3.5 m, 61 to 48 mm at 150°: DNV's γ(Tp/√Hs) rises from 1.5 to 2.3
/// there and takes energy from the spectrum's high-frequency tail; with γ held, it rises,
/// 55 to 63 mm. The grid stops at 3.0 m.) The spec's controller: the shipped one holds the
/// whole grid there.
#[test]
fn bisection_finds_the_limit_a_full_sweep_finds() {
    let model = common::on_walk_to_work(common::spec_model());
    let mut s = study(
        vec![0.5, 1.0, 1.5, 2.0, 2.5, 3.0],
        vec![8.0],
        vec![150.0],
        20.0,
    );
    s.criteria.hover_error_max_mm = 45.0;
    let stop = AtomicBool::new(false);
    let file = s
        .run(&model, Shard::WHOLE, &stop, &|_: Progress| {})
        .unwrap();
    let line = &file.lines[0];
    assert!(line.cases.len() <= 4, "{} cases", line.cases.len());
    assert_eq!(s.cases_per_line(), 4);
    assert_eq!(line.cases[0].case.hs_m, 3.0, "the highest Hs runs first");
    let sweep: Vec<bool> = s
        .hs_m
        .iter()
        .map(|&hs_m| {
            let case = Case {
                mode: CaseMode::Amc,
                hs_m,
                tp_s: 8.0,
                heading_deg: 150.0,
                seed: 1,
            };
            let mut to_the_end = s.case_settings();
            to_the_end.stop_at_first_violation = false;
            run_case(&model, &case, &to_the_end, &stop).unwrap().pass
        })
        .collect();
    let first_fail = sweep.iter().position(|p| !p);
    assert!(
        sweep
            .iter()
            .skip(first_fail.unwrap_or(sweep.len()))
            .all(|p| !p),
        "failing is not monotonic in Hs here: {sweep:?}"
    );
    let (Some(i), true) = (first_fail, first_fail.is_some_and(|i| i > 0)) else {
        panic!("the limit is not inside the grid: {sweep:?}");
    };
    assert_eq!(line.limit_hs_m, Some(s.hs_m[i - 1]), "sweep {sweep:?}");
    assert_eq!(line.first_fail_hs_m, Some(s.hs_m[i]));
    // The cases the search ran agree with the sweep's.
    for c in &line.cases {
        let k = s.hs_m.iter().position(|h| *h == c.case.hs_m).unwrap();
        assert_eq!(c.pass, sweep[k], "Hs {}", c.case.hs_m);
    }
}

/// A line whose highest Hs passes is done in that one case (bisection alone ran
/// ⌈log2(3 + 1)⌉ = 2 passing cases for these 3), and its limit is the grid's top.
#[test]
fn a_line_whose_highest_sea_state_passes_runs_one_case() {
    let model = common::walk_to_work();
    let s = study(vec![0.25, 0.5, 0.75], vec![8.0], vec![150.0], 20.0);
    let stop = AtomicBool::new(false);
    let file = s
        .run(&model, Shard::WHOLE, &stop, &|_: Progress| {})
        .unwrap();
    let line = &file.lines[0];
    assert_eq!(line.cases.len(), 1, "{:?}", line.cases);
    assert!(line.cases[0].pass);
    assert_eq!(line.cases[0].case.hs_m, 0.75);
    assert_eq!(line.limit_hs_m, Some(0.75));
    assert_eq!(line.first_fail_hs_m, None);
}

use common::{assert_same_tables, read, SMALL_STUDY as SMALL};

/// The same inputs give the same tables, bit for bit, on 1 or 2 threads, whole or as two
/// shards merged.
#[test]
fn threads_and_shards_give_the_same_tables_bit_for_bit() {
    let dir = scratch("shards");
    let whole = dir.join("whole");
    let run = |extra: &[&str]| {
        let mut args = vec!["operability"];
        args.extend_from_slice(&SMALL);
        args.extend_from_slice(extra);
        let o = gangway(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let summary = run(&["--jobs", "2", "--out", whole.to_str().unwrap()]);
    assert!(summary.contains("cases on 4 lines"), "{summary}");
    for k in ["1/2", "2/2"] {
        let out = dir.join(format!("shard{}", &k[..1]));
        run(&["--jobs", "1", "--shard", k, "--out", out.to_str().unwrap()]);
        assert!(
            !out.join("limits.md").exists(),
            "a shard wrote the whole study's table"
        );
    }
    let merged = dir.join("merged");
    let o = gangway(&[
        "operability",
        "merge",
        dir.join("shard1").to_str().unwrap(),
        dir.join("shard2/shard-2-of-2.json").to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_same_tables(&whole, &merged);
    let limits: serde_json::Value = serde_json::from_slice(&read(&whole, "limits.json")).unwrap();
    assert_eq!(
        limits["tables"][0]["limit_hs_m"].as_array().unwrap().len(),
        2
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The case that stopped the first default study (AMC held where it engaged, Hs 2 m,
/// Tp 9 s, heading 120 deg): the luffing circuit's Newton iteration cycled at the pressure
/// compensator's corner in the finest split, 342.7 s in. The finest split's long iteration
/// now converges there, and the run completes.
#[test]
fn the_case_that_stopped_a_study_completes() {
    let model = common::model();
    let text = r#"
description = "the first default study's failing case"
duration_s = 345.0
dynamics = "multibody"
control = "plc"
[vessel]
sea = { spectrum = "jonswap", hs_m = 2.0, tp_s = 9.0, heading_deg = 120.0 }
[initial]
telescope_m = 1.5
[[operator]]
time_s = 5.0
buttons = ["amc"]
"#;
    let scenario =
        gangway::scenario::Scenario::parse(&model, "stopped", "inline", text, None).unwrap();
    let stop = AtomicBool::new(false);
    let opts = gangway::studies::run::RunOptions {
        realtime: false,
        sinks: Vec::new(),
        stop: &stop,
        controller: None,
    };
    let summary = gangway::studies::run::run(&model, &scenario, opts).unwrap();
    common::assert_rel("simulated", summary.sim_time_s, 345.0, 1e-9);
}

/// In a small sea the bumper presses at its setpoint (control.toml's 4000 N): the force
/// band of a case holds it, within the criteria's 2-6 kN.
#[test]
fn a_bumper_case_holds_its_force_setpoint() {
    let model = common::walk_to_work();
    let setpoint_n = model.control.bumper.force_setpoint_n;
    let stop = AtomicBool::new(false);
    let case = Case {
        mode: CaseMode::Bumper,
        hs_m: 0.5,
        tp_s: 8.0,
        heading_deg: 90.0,
        seed: 1,
    };
    let settings = CaseSettings {
        duration_s: 20.0,
        dynamics: Backend::Multibody,
        criteria: Criteria::embedded(),
        sea: SeaSettings::built_in(),
        stop_at_first_violation: true,
    };
    let r = run_case(&model, &case, &settings, &stop).unwrap();
    assert!(r.pass, "{r:?}");
    assert!(
        r.bumper_force_min_n < setpoint_n && setpoint_n < r.bumper_force_max_n,
        "{r:?}"
    );
    assert_eq!(r.off_mode_s, 0.0);
    common::assert_rel("measured time", r.measured_s, 20.0, 1e-3);
}

/// DNV-RP-C205's Hs marginal of the North Atlantic (table C-2): a 3-parameter Weibull,
/// α 3.041 m, β 1.484, γ 0.661 m; the probability that Hs ≤ h.
fn north_atlantic_hs_cdf(h: f64) -> f64 {
    let (alpha, beta, gamma) = (3.041, 1.484, 0.661);
    if h <= gamma {
        0.0
    } else {
        1.0 - (-((h - gamma) / alpha).powf(beta)).exp()
    }
}

/// The shipped diagram is the DNV-RP-C205 North Atlantic model it claims: its Hs marginal
/// at each bin edge against the 3-parameter Weibull's closed form (the Tp bins and the
/// 1e-7 floor lose a little of the mass).
#[test]
fn the_shipped_scatter_diagram_follows_its_weibull_marginal() {
    let s = Scatter::embedded();
    let total: f64 = s.cells.iter().map(|c| c.probability).sum();
    common::assert_abs("normalised", total, 1.0, 1e-12, "");
    for h in [1.0, 2.0, 2.5, 3.0, 4.0, 6.0] {
        let p: f64 = s
            .cells
            .iter()
            .filter(|c| c.hs_m <= h + 1e-9)
            .map(|c| c.probability)
            .sum();
        common::assert_abs(
            &format!("P(Hs <= {h})"),
            p,
            north_atlantic_hs_cdf(h),
            2e-3,
            "",
        );
    }
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let o = gangway(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err:?} lacks {n:?}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

/// Each bad input gets one line naming the flag or file, exit code 2, and no table.
#[test]
fn bad_input_gets_one_line_and_no_table() {
    let dir = scratch("bad");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    for (flag, value, needle) in [
        ("--hs-m", "4:1:1", "inverted"),
        ("--hs-m", "0:2:1", "--hs-m = 0"),
        ("--hs-m", "-1", "--hs-m"),
        ("--tp-s", "1", "outside the RAOs' frequencies"),
        ("--tp-s", "", "--tp-s"),
        ("--heading-deg", "0:180:0", "step"),
        ("--shard", "3/2", "outside 1...2"),
        ("--shard", "0/2", "outside 1...2"),
        ("--duration-s", "-5", "--duration-s"),
        ("--seeds", "0", "--seeds"),
        ("--spreading-s", "0.1", "within [0.5, 100]"),
    ] {
        fails_with(
            &["operability", flag, value, "--duration-s", "1", "--out", o],
            &[flag, needle],
        );
    }
    // An RAO file with a NaN, and one with a heading missing.
    let built_in =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("model/vessel/sov88.4"))
            .unwrap();
    let data: Vec<&str> = built_in.lines().filter(|l| !l.starts_with('#')).collect();
    let first = data[0];
    let re = first.split_whitespace().nth(5).unwrap();
    let nan = built_in.replacen(first, &first.replacen(re, "NaN", 1), 1);
    let nan_file = dir.join("nan.4");
    std::fs::write(&nan_file, nan).unwrap();
    fails_with(
        &[
            "operability",
            "--raos",
            nan_file.to_str().unwrap(),
            "--out",
            o,
        ],
        &["--raos", "nan.4:", "NaN"],
    );
    // One period without mode 1 at 30 degrees.
    let gap = data
        .iter()
        .find(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            f[1].parse::<f64>() == Ok(30.0) && f[2] == "1"
        })
        .unwrap();
    let missing = built_in.replacen(&format!("{gap}\n"), "", 1);
    assert_ne!(missing, built_in);
    let missing_file = dir.join("missing.4");
    std::fs::write(&missing_file, missing).unwrap();
    fails_with(
        &[
            "operability",
            "--raos",
            missing_file.to_str().unwrap(),
            "--out",
            o,
        ],
        &["--raos", "missing.4", "every period needs every heading"],
    );
    let criteria = dir.join("criteria.toml");
    std::fs::write(
        &criteria,
        Criteria::embedded_text().replace("hover_error_max_mm = 100.0", "hover_error_max_mm = nan"),
    )
    .unwrap();
    fails_with(
        &[
            "operability",
            "--criteria",
            criteria.to_str().unwrap(),
            "--out",
            o,
        ],
        &["criteria.toml", "hover_error_max_mm = NaN"],
    );
    assert!(!out.join("limits.md").exists());

    // Shards: one missing, two of different studies, one given twice.
    let shard = |k: &str, duration: &str| {
        let d = dir.join(format!("s{}-{duration}", &k[..1]));
        let o = gangway(&[
            "operability",
            "--hs-m",
            "1",
            "--tp-s",
            "8",
            "--heading-deg",
            "90:180:90",
            "--duration-s",
            duration,
            "--shard",
            k,
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        d
    };
    let (a, b, c) = (shard("1/2", "2"), shard("2/2", "2"), shard("2/2", "3"));
    let merged = dir.join("merged");
    let m = merged.to_str().unwrap();
    fails_with(
        &["operability", "merge", a.to_str().unwrap(), "--out", m],
        &["shard 2/2 is missing"],
    );
    fails_with(
        &[
            "operability",
            "merge",
            a.to_str().unwrap(),
            c.to_str().unwrap(),
            "--out",
            m,
        ],
        &["different study", "duration_s"],
    );
    fails_with(
        &[
            "operability",
            "merge",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            b.to_str().unwrap(),
            "--out",
            m,
        ],
        &["shard 2/2 is also in"],
    );
    let not_json = dir.join("shard-9.json");
    std::fs::write(&not_json, "{").unwrap();
    fails_with(
        &[
            "operability",
            "merge",
            not_json.to_str().unwrap(),
            "--out",
            m,
        ],
        &["shard-9.json", "not a shard file"],
    );
    assert!(
        !merged.join("limits.md").exists(),
        "a failed merge wrote a table"
    );
    let ok = gangway(&[
        "operability",
        "merge",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--out",
        m,
    ]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(merged.join("limits.md").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// A sea steeper than DNV-RP-C205's limit (S_p = 2π Hs/(g Tp²) of 1/15 at Tp ≤ 8 s) is
/// not a sea state: the study runs none, and its tables say so. At Tp 4 s the limit is
/// Hs = 1.67 m by hand; at Tp 3.5 s it is 1.28 m, below the whole grid.
#[test]
fn breaking_seas_are_not_run_and_the_tables_mark_them() {
    let model = common::model();
    let mut s = study(vec![1.5, 2.0, 3.0], vec![3.5, 4.0], vec![180.0], 10.0);
    s.dynamics = Backend::Equivalent;
    let stop = AtomicBool::new(false);
    let file = s
        .run(&model, Shard::WHOLE, &stop, &|_: Progress| {})
        .unwrap();
    let hand = |tp: f64| 9.81 * tp * tp / (2.0 * std::f64::consts::PI * 15.0);
    assert!((hand(4.0) - 1.665).abs() < 1e-3 && hand(3.5) < 1.5);
    let line = |tp: f64| file.lines.iter().find(|l| l.line.tp_s == tp).unwrap();
    assert!(line(3.5).cases.is_empty());
    assert_eq!(line(3.5).breaking_hs_m, Some(1.5));
    assert_eq!(line(4.0).breaking_hs_m, Some(2.0));
    assert!(!line(4.0).cases.is_empty());
    assert!(line(4.0).cases.iter().all(|c| c.case.hs_m <= hand(4.0)));
    let report = gangway::studies::operability::report::Report::new(&file, &[Scatter::embedded()]);
    let md = report.markdown();
    assert!(md.contains("| 3.5 | breaking |"), "{md}");
    let t = &report.tables[0];
    let row = md.lines().find(|l| l.starts_with("| 4 |")).unwrap();
    if !t.reached[1][0] {
        assert_eq!(t.limit_hs_m[1][0], Some(1.5));
        assert!(row.contains(">= 1.5*"), "{row}");
    }
    let csv = report.limits_csv();
    assert!(csv.lines().any(|l| l == "amc,3.5,180,,false,1.5"), "{csv}");
    assert!(
        csv.lines()
            .any(|l| l.starts_with("amc,4,180,") && l.ends_with(",2")),
        "{csv}"
    );
}

/// The shipped scatter diagram holds no breaking sea: its percentages are those of sea
/// states only, whatever the tables mark.
#[test]
fn the_shipped_scatter_diagram_holds_no_breaking_sea() {
    use gangway::sim::waves::steepness::is_sea_state;
    for c in Scatter::embedded().cells {
        if c.probability > 0.0 {
            assert!(
                is_sea_state(c.hs_m, c.tp_s),
                "Hs {} m at Tp {} s",
                c.hs_m,
                c.tp_s
            );
        }
    }
}

/// One spectral shape: the shipped diagram's Tz → Tp is the cases' JONSWAP, DNV's γ(Tp/√Hs).
/// A cell's probability again from the joint model its header gives (DNV-RP-C205's North
/// Atlantic Hs-Tz), each Tp bin's edges turned into Tz by the zero-crossing period of the
/// study's own spectrum, 2π √(m0/m2) of `Jonswap` at `default_gamma` (not the diagram's
/// polynomial fit of Tz/Tp), within 5 % (the spectrum's moments are integrated over a finite
/// band: 1.5 % on Tz): γ = 3.3 throughout would move these cells by 74-250 %.
#[test]
fn the_scatter_diagram_converts_tz_to_tp_with_the_cases_spectrum() {
    use gangway::sim::waves::Jonswap;
    // 2/√π ∫0^x e^(−t²) dt.
    let erf = |x: f64| {
        common::simpson(|t| (-t * t).exp(), 0.0, x, 2000) * 2.0 / std::f64::consts::PI.sqrt()
    };
    let tp_cdf = |tp: f64, hs: f64| {
        let s = Jonswap::new(hs, tp, Jonswap::default_gamma(hs, tp)).unwrap();
        let tz = 2.0 * std::f64::consts::PI * (s.moment(0) / s.moment(2)).sqrt();
        let mu = 0.70 + 1.27 * hs.powf(0.131);
        let sigma = 0.1334 + 0.0264 * (-0.1906 * hs).exp();
        0.5 * (1.0 + erf((tz.ln() - mu) / (sigma * 2f64.sqrt())))
    };
    let scatter = Scatter::embedded();
    for (hs_hi, tp) in [(1.5, 7.0), (2.0, 8.0), (2.5, 9.0), (3.0, 10.0)] {
        let cell = scatter
            .cells
            .iter()
            .find(|c| c.hs_m == hs_hi && c.tp_s == tp)
            .unwrap();
        let mid = hs_hi - 0.25;
        let p = (north_atlantic_hs_cdf(hs_hi) - north_atlantic_hs_cdf(hs_hi - 0.5))
            * (tp_cdf(tp + 0.5, mid) - tp_cdf(tp - 0.5, mid));
        common::assert_rel(
            &format!("cell Hs {hs_hi} Tp {tp}"),
            cell.probability,
            p,
            0.05,
        );
    }
}

/// A failing case ends at its first violation (every criterion only gets worse with time):
/// the same verdicts, limits and first failed criterion as running each case to its end,
/// with fewer seconds simulated. The spec's controller, which fails two of these three.
#[test]
fn a_failing_case_stops_at_its_first_violation_with_the_verdict_of_a_full_run() {
    let model = common::on_walk_to_work(common::spec_model());
    let mut s = study(vec![1.0, 2.0, 3.0], vec![8.0], vec![180.0], 30.0);
    s.criteria.hover_error_max_mm = 40.0;
    s.dynamics = Backend::Equivalent;
    let stop = AtomicBool::new(false);
    let early = s
        .run(&model, Shard::WHOLE, &stop, &|_: Progress| {})
        .unwrap();
    let line = &early.lines[0];
    let mut to_the_end = s.case_settings();
    to_the_end.stop_at_first_violation = false;
    let mut stopped = 0;
    for c in &line.cases {
        let full = run_case(&model, &c.case, &to_the_end, &stop).unwrap();
        assert_eq!(c.pass, full.pass, "Hs {}", c.case.hs_m);
        assert_eq!(full.stopped_at_s, None);
        if c.pass {
            assert_eq!(c.stopped_at_s, None);
            assert_eq!(c, &full, "a passing case runs to its end");
        } else {
            let t = c.stopped_at_s.expect("a failing case stops early");
            assert!(
                c.measured_s < full.measured_s,
                "{} s of {}",
                c.measured_s,
                full.measured_s
            );
            assert!(t < 30.0 + 30.0, "stopped at {t} s");
            // What it was stopped for is among the full run's failures (by criterion; the
            // values grow after the stop).
            let criteria = |failed: &[String]| -> Vec<String> {
                failed
                    .iter()
                    .map(|f| f.split(':').next().unwrap().to_string())
                    .collect()
            };
            let (now, end) = (criteria(&c.failed), criteria(&full.failed));
            assert!(
                !now.is_empty() && now.iter().all(|k| end.contains(k)),
                "{now:?} {end:?}"
            );
            stopped += 1;
        }
    }
    assert!(
        stopped > 0,
        "no case failed: the test would not test the stop"
    );
}

/// A case whose sea at t = 0 moves the vessel more than the layout's start clearance (the tip
/// would start inside the turbine) fails with that reason instead of stopping the study: the
/// walk-to-work layout with the spec's 1.2 m start, in beam seas of Hs 2 m, Tp 12 s (the
/// vessel's roll and sway at t = 0 move the tip 1.36 m towards the turbine).
#[test]
fn a_sea_that_starts_the_tip_in_the_turbine_fails_its_case() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("model/layouts/walk-to-work.toml"),
    )
    .unwrap()
    .replace("start_clearance_m = 3.0", "start_clearance_m = 1.2")
    .replace("distance_m = 37.1", "distance_m = 35.3");
    let layout = gangway::model::layout::Layout::parse("close", "close.toml", &text, None).unwrap();
    let model = common::model().with_layout(&layout).unwrap();
    let case = Case {
        mode: CaseMode::Amc,
        hs_m: 2.0,
        tp_s: 12.0,
        heading_deg: 90.0,
        seed: 1,
    };
    let settings = CaseSettings {
        duration_s: 1.0,
        dynamics: Backend::Equivalent,
        criteria: Criteria::embedded(),
        sea: SeaSettings::built_in(),
        stop_at_first_violation: true,
    };
    let r = run_case(&model, &case, &settings, &AtomicBool::new(false)).unwrap();
    assert!(!r.pass);
    assert_eq!(r.failed.len(), 1, "{:?}", r.failed);
    assert!(
        r.failed[0].starts_with("start: the sea at t = 0 puts the tip 0.156 m into the turbine"),
        "{:?}",
        r.failed
    );
    // The shipped layout's 3.0 m start clears it.
    let shipped = common::walk_to_work();
    let r = run_case(&shipped, &case, &settings, &AtomicBool::new(false)).unwrap();
    assert!(
        r.failed.iter().all(|f| !f.starts_with("start:")),
        "{:?}",
        r.failed
    );
}
