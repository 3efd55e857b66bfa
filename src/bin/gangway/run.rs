//! `gangway run`: a scenario to a recording and a summary.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use clap::Args;

use gangway::runtime::runner::Sink;
use gangway::scenario::Scenario;
use gangway::studies::run::{run, RunOptions};
use gangway::{Error, Model, Result};

use crate::args::{RecordArgs, ScenarioRunArgs};
use crate::progress::Progress;

#[derive(Args)]
pub struct RunArgs {
    #[command(flatten)]
    run: ScenarioRunArgs,
    /// Pace simulated time to wall time and count missed deadlines.
    #[arg(long)]
    realtime: bool,
    /// The layout: a shipped one (spec, the default; walk-to-work) or a layout TOML file.
    #[arg(long, value_name = "NAME|FILE")]
    layout: Option<String>,
}

/// The error for asking a build without the `recording` feature to record.
#[allow(dead_code)]
pub fn no_recording(flag: &str) -> Error {
    Error::argument(
        flag,
        "(given)",
        "this gangway was built without recording (cargo feature `recording`); use --no-record",
    )
}

pub fn main(model: &Model, a: RunArgs) -> Result<()> {
    let (model, scenario) = a.run.setup_in(model, a.layout.as_deref())?;
    let model = &*model;
    let summary_file = create_summary_file(a.run.summary.as_deref())?;
    let stop = stop_on_ctrl_c();
    // The control system's plots for a scenario whose controller is one.
    let controlled = scenario.control() == gangway::scenario::Control::Plc;
    let mut recording = recorder(model, &scenario, &a.run.record, controlled, a.realtime)?;
    let mut progress = (scenario.duration_s() > 1.0)
        .then(|| Progress::new(scenario.name(), scenario.duration_s()));
    let mut sinks: Vec<&mut dyn Sink> = Vec::new();
    if let Some(r) = recording.sink.as_deref_mut() {
        sinks.push(r);
    }
    if let Some(p) = progress.as_mut() {
        sinks.push(p);
    }
    let opts = RunOptions {
        realtime: a.realtime,
        sinks,
        stop: &stop,
        controller: None,
    };
    let summary = run(model, &scenario, opts)?;
    write_summary(summary_file, a.run.summary.as_deref(), &summary)?;
    print_summary(&summary, recording.out.as_deref());
    Ok(())
}

/// The summary file, created before the run so that a bad path fails before any work.
pub fn create_summary_file(path: Option<&Path>) -> Result<Option<std::fs::File>> {
    path.map(|path| {
        std::fs::File::create(path).map_err(|source| Error::Write {
            file: path.display().to_string(),
            source,
        })
    })
    .transpose()
}

/// Writes the summary as JSON into the file made by [`create_summary_file`].
pub fn write_summary(
    file: Option<std::fs::File>,
    path: Option<&Path>,
    summary: &impl serde::Serialize,
) -> Result<()> {
    if let (Some(mut file), Some(path)) = (file, path) {
        use std::io::Write;
        file.write_all(crate::to_json(summary).as_bytes())
            .map_err(|source| Error::Write {
                file: path.display().to_string(),
                source,
            })?;
    }
    Ok(())
}

/// The stop flag that Ctrl-C raises.
pub fn stop_on_ctrl_c() -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // The first Ctrl-C ends the run cleanly (recording finished, summary written); a
        // second one, for a run that does not stop, exits at once (the file stays readable
        // up to its last send).
        let _ = ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::Relaxed) {
                std::process::exit(130);
            }
        });
    }
    stop
}

/// The summary's lines on stderr.
pub fn print_summary(summary: &gangway::studies::run::Summary, out: Option<&Path>) {
    let l = &summary.luffing;
    eprintln!(
        "{}: {:.1} s simulated in {:.2} s ({:.0}x real time, {}), luff A peak {:.1} bar mean {:.1} bar, peak contact {:.0} N{}{}",
        summary.scenario,
        summary.sim_time_s,
        summary.wall_time_s,
        summary.real_time_factor,
        summary.backend,
        l.port_a.peak_bar,
        l.port_a.mean_bar,
        summary.peak_contact_force_n,
        if summary.interrupted { ", interrupted" } else { "" },
        out.map(|out| format!(", recorded to {}", out.display())).unwrap_or_default(),
    );
    if let Some(c) = &summary.control {
        for (name, p, force) in [
            ("amc hold", &c.amc_hold, false),
            ("amc", &c.amc, false),
            ("bumper", &c.bumper, true),
            ("bumper settled", &c.bumper_settled, true),
        ] {
            if p.duration_s > 0.0 {
                let force = if force {
                    format!(
                        "; bumper force {:.0} / {:.0} / {:.0} N (min / mean / max)",
                        p.bumper_force_n.min,
                        p.bumper_force_n.mean(),
                        p.bumper_force_n.max,
                    )
                } else {
                    String::new()
                };
                eprintln!(
                    "  {name:14} {:6.1} s: tip error max {:6.1} mm rms {:5.1} mm{force}; peak valve slew {:.2} luff {:.2} telescope {:.2}",
                    p.duration_s,
                    p.tip_error_mm.max,
                    p.tip_error_mm.rms(),
                    p.peak_valve.slew,
                    p.peak_valve.luff,
                    p.peak_valve.telescope,
                );
            }
        }
        for m in &c.modes {
            eprintln!(
                "  {:8.3} s  {}{}",
                m.time_s,
                m.mode,
                m.reason
                    .as_ref()
                    .map(|r| format!(" ({r})"))
                    .unwrap_or_default()
            );
        }
    }
    for a in &summary.alarms {
        eprintln!("  {}", a.line());
    }
}

/// A recorder, if any, the file it writes and its stream (for what is logged after the run).
pub struct Recording {
    pub sink: Option<Box<dyn Sink>>,
    pub out: Option<PathBuf>,
    #[cfg(feature = "recording")]
    pub stream: Option<gangway::recording::RecordingStream>,
}

impl Recording {
    fn none() -> Recording {
        Recording {
            sink: None,
            out: None,
            #[cfg(feature = "recording")]
            stream: None,
        }
    }
}

/// The recorder the arguments ask for, and the file it writes: a file by default; with a
/// live viewer, a file only when --out names one. `paced`: the run keeps to wall time.
#[cfg(feature = "recording")]
pub fn recorder(
    model: &Model,
    scenario: &Scenario,
    a: &RecordArgs,
    controlled: bool,
    paced: bool,
) -> Result<Recording> {
    use crate::args::CompressionArg;
    use gangway::recording::{self, Compression, Live, Recorder};
    let live = if a.spawn {
        Some(Live::Spawn)
    } else {
        a.connect.clone().map(Live::Connect)
    };
    let out = match (&a.out, &live) {
        _ if a.no_record => None,
        (Some(out), _) => Some(out.clone()),
        (None, None) => Some(PathBuf::from(format!("{}.rrd", scenario.name()))),
        (None, Some(_)) => None,
    };
    if out.is_none() && live.is_none() {
        return Ok(Recording::none());
    }
    let compression = match a.compression {
        CompressionArg::Lz4 => Compression::Lz4,
        CompressionArg::Off => Compression::Off,
        // Paced or watched, the writer has time to spare.
        CompressionArg::Auto if paced || live.is_some() => Compression::Lz4,
        CompressionArg::Auto => Compression::default_for(scenario.backend()),
    };
    let rec = recording::open("gangway", out.as_deref(), compression, live.as_ref(), &[""])?;
    let period = if live.is_some() {
        recording::LIVE_SEND_PERIOD_S
    } else if paced {
        recording::PACED_SEND_PERIOD_S
    } else {
        recording::FILE_SEND_PERIOD_S
    };
    let recorder = Recorder::new(rec.clone(), model, "", scenario.transforms_hz(), period)?
        .with_plots(scenario.plots().clone());
    let recorder = if live.is_some() {
        recorder.with_live_viewer()
    } else {
        recorder
    };
    let recorder = if controlled {
        recorder.with_control()
    } else {
        recorder
    };
    Ok(Recording {
        sink: Some(Box::new(recorder)),
        out,
        stream: Some(rec),
    })
}

#[cfg(not(feature = "recording"))]
pub fn recorder(_: &Model, _: &Scenario, a: &RecordArgs, _: bool, _: bool) -> Result<Recording> {
    match (a.no_record, &a.out, a.spawn, &a.connect) {
        (true, ..) => Ok(Recording::none()),
        (false, Some(_), ..) => Err(no_recording("--out")),
        (false, None, true, _) => Err(no_recording("--spawn")),
        (false, None, false, Some(_)) => Err(no_recording("--connect")),
        (false, None, false, None) => Err(no_recording("run")),
    }
}
