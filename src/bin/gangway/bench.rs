//! `gangway bench`: real-time factors of each backend, with and without recording.

use std::sync::atomic::AtomicBool;

use clap::Args;

use gangway::runtime::runner::Sink;
use gangway::scenario::{Overrides, Scenario};
use gangway::sim::plant::Backend;
use gangway::studies::run::{run, RunOptions, Summary};
use gangway::{Model, Result};

#[derive(Args)]
pub struct BenchArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Instead: the cost of one 20-minute operability case (JONSWAP Hs 2.5 m, Tp 8 s,
    /// heading 150 deg, the walk-to-work layout; AMC and bumper) on each backend, on one thread.
    #[arg(long)]
    operability: bool,
}

/// `gangway bench --operability`.
fn operability(model: &Model, json: bool) -> Result<()> {
    use gangway::studies::operability::case::{run_case, CaseSettings, SeaSettings};
    use gangway::studies::operability::{Case, CaseMode, Criteria};
    let stop = AtomicBool::new(false);
    let mut results = serde_json::Map::new();
    let duration_s = 1200.0;
    // The study's default layout.
    let model = &model.with_layout(&gangway::model::layout::Layout::load(
        gangway::model::layout::WALK_TO_WORK,
    )?)?;
    for backend in [Backend::Multibody, Backend::Equivalent] {
        for mode in [CaseMode::Amc, CaseMode::Bumper] {
            let case = Case {
                mode,
                hs_m: 2.5,
                tp_s: 8.0,
                heading_deg: 150.0,
                seed: 1,
            };
            let start = std::time::Instant::now();
            // To its end, pass or fail: the bench times a whole case.
            let settings = CaseSettings {
                duration_s,
                dynamics: backend,
                criteria: Criteria::embedded(),
                sea: SeaSettings::built_in(),
                stop_at_first_violation: false,
            };
            run_case(model, &case, &settings, &stop)?;
            let wall_s = start.elapsed().as_secs_f64();
            let simulated_s = mode.warm_up_s() + duration_s;
            let key = format!("{}_{}_case_wall_s", backend.name(), mode.name());
            if !json {
                println!(
                    "{key:32} {wall_s:8.2} s for {simulated_s} s simulated ({:.0}x real time)",
                    simulated_s / wall_s
                );
            }
            results.insert(key, wall_s.into());
        }
    }
    if json {
        println!("{}", crate::to_json(&results));
    }
    Ok(())
}

/// A recorder writing to `out`, as `gangway run` would.
#[cfg(feature = "recording")]
fn file_recorder(
    model: &Model,
    scenario: &Scenario,
    out: &std::path::Path,
) -> Result<Box<dyn Sink>> {
    use gangway::recording::{self, Compression, Recorder};
    // As `gangway run` writes it by default.
    let compression = Compression::default_for(scenario.backend());
    let rec = recording::open("gangway-bench", Some(out), compression, None, &[""])?;
    Ok(Box::new(Recorder::new(
        rec,
        model,
        "",
        scenario.transforms_hz(),
        recording::FILE_SEND_PERIOD_S,
    )?))
}

#[cfg(not(feature = "recording"))]
fn file_recorder(_: &Model, _: &Scenario, _: &std::path::Path) -> Result<Box<dyn Sink>> {
    Err(crate::run::no_recording("bench"))
}

/// Files removed when dropped (at the end, or on an error).
struct TempFiles(Vec<std::path::PathBuf>);

impl Drop for TempFiles {
    fn drop(&mut self) {
        for f in &self.0 {
            let _ = std::fs::remove_file(f);
        }
    }
}

/// How long each backend's severe-waves run is, in simulated s: long enough that the
/// recording's start (its blueprint and meshes) and its end (the last batch written after
/// the last step) weigh a few per cent, as in a run of minutes.
pub const BENCH_DURATION_S: f64 = 300.0;

/// The PLC's run: `operation-severe`'s first minute.
pub const PLC_DURATION_S: f64 = 60.0;

/// `gangway bench`: the severe-waves scenario (parked, all hydraulics on) per backend,
/// unrecorded and recorded to a temporary file.
pub fn main(model: &Model, a: BenchArgs) -> Result<()> {
    let json = a.json;
    if a.operability {
        return operability(model, json);
    }
    let stop = AtomicBool::new(false);
    let mut results = serde_json::Map::new();
    // The recordings are removed at the end: removing a just-written file of 190 MB before
    // the next run slowed that run by a third on this machine (the kernel freeing its pages).
    let mut written = TempFiles(Vec::new());
    for backend in [Backend::Multibody, Backend::Equivalent] {
        let scenario = Scenario::load_with(
            model,
            "severe-waves",
            Overrides::new()
                .duration_s(BENCH_DURATION_S)
                .backend(backend),
        )?;
        let mut walls = [0.0; 2];
        for recording in [false, cfg!(feature = "recording")] {
            // Best of three: the least disturbed run.
            let mut best: Option<Summary> = None;
            for k in 0..3 {
                let out = std::env::temp_dir().join(format!(
                    "gangway-bench-{}-{}-{k}.rrd",
                    backend.name(),
                    std::process::id()
                ));
                let mut recorder = if recording {
                    Some(file_recorder(model, &scenario, &out)?)
                } else {
                    None
                };
                let mut sinks: Vec<&mut dyn Sink> = Vec::new();
                if let Some(r) = recorder.as_deref_mut() {
                    sinks.push(r);
                }
                let opts = RunOptions {
                    realtime: false,
                    sinks,
                    stop: &stop,
                    controller: None,
                };
                let summary = run(model, &scenario, opts)?;
                drop(recorder);
                written.0.push(out);
                if best
                    .as_ref()
                    .is_none_or(|b| summary.wall_time_s < b.wall_time_s)
                {
                    best = Some(summary);
                }
            }
            let summary = best.expect("three runs");
            let key = format!(
                "{}_rtf{}",
                backend.name(),
                if recording { "_recording" } else { "" }
            );
            if !json {
                println!(
                    "{key:28} {:8.0}x real time ({:.3} s for {BENCH_DURATION_S} s)",
                    summary.real_time_factor, summary.wall_time_s
                );
            }
            results.insert(key, summary.real_time_factor.into());
            walls[usize::from(recording)] = summary.wall_time_s;
        }
        // What recording adds, against the unrecorded run's wall time.
        let overhead = 100.0 * (walls[1] / walls[0] - 1.0);
        if !json {
            println!(
                "{:28} {overhead:8.1} % of the unrecorded run",
                format!("{}_recording_overhead", backend.name())
            );
        }
        results.insert(
            format!("{}_recording_overhead_percent", backend.name()),
            overhead.into(),
        );
    }
    drop(written);
    // The control system's cost: the operational cycle in severe waves under the PLC at its
    // 1 ms cycle, the share of the wall time spent in its cycles (best of three).
    let plc = Scenario::load_with(
        model,
        "operation-severe",
        Overrides::new().duration_s(PLC_DURATION_S),
    )?;
    let mut best: Option<Summary> = None;
    for _ in 0..3 {
        let opts = RunOptions {
            realtime: false,
            sinks: Vec::new(),
            stop: &stop,
            controller: None,
        };
        let summary = run(model, &plc, opts)?;
        if best
            .as_ref()
            .is_none_or(|b| summary.wall_time_s < b.wall_time_s)
        {
            best = Some(summary);
        }
    }
    let summary = best.expect("three runs");
    let share = 100.0 * summary.controller_wall_time_s / summary.wall_time_s.max(1e-9);
    if !json {
        println!(
            "{:28} {:8.0}x real time ({:.3} s for {PLC_DURATION_S} s of operation-severe)",
            "multibody_rtf_plc", summary.real_time_factor, summary.wall_time_s
        );
        println!(
            "{:28} {share:8.1} % of that run, at a {} ms cycle",
            "plc_cost",
            model.control.cycle_s * 1e3
        );
    }
    results.insert("multibody_rtf_plc".into(), summary.real_time_factor.into());
    // Each part alone, in steps per wall second (figures to compare across machines).
    use gangway::studies::component_rates::{hydraulic_steps_per_s, mechanics_steps_per_s};
    let cycles = (PLC_DURATION_S / model.control.cycle_s).round();
    let rates = [
        ("hydraulic_steps_per_s", hydraulic_steps_per_s(model)?),
        (
            "multibody_mechanics_steps_per_s",
            mechanics_steps_per_s(model, Backend::Multibody)?,
        ),
        (
            "equivalent_mechanics_steps_per_s",
            mechanics_steps_per_s(model, Backend::Equivalent)?,
        ),
        (
            "controller_cycles_per_s",
            cycles / summary.controller_wall_time_s.max(1e-9),
        ),
    ];
    for (key, rate) in rates {
        if !json {
            println!("{key:32} {rate:12.0}");
        }
        results.insert(key.into(), rate.into());
    }
    results.insert("plc_cost_percent".into(), share.into());
    results.insert("duration_s".into(), BENCH_DURATION_S.into());
    results.insert("plc_duration_s".into(), PLC_DURATION_S.into());
    results.insert(
        "mechanics_step_s".into(),
        plc.stepping().mechanics_step_s.into(),
    );
    results.insert(
        "hydraulic_substeps".into(),
        plc.stepping().hydraulic_substeps.into(),
    );
    results.insert(
        "hydraulic_step_s".into(),
        plc.stepping().hydraulic_step_s().into(),
    );
    if json {
        println!("{}", crate::to_json(&results));
    }
    Ok(())
}
