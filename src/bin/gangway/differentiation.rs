//! `gangway differentiation`: fig. 4.4, a position channel through the link differentiated
//! the naive way and the spec's way (section 2.3.2), against its true rate.

use std::path::PathBuf;

use clap::Args;

use gangway::control::Channel;
use gangway::studies::differentiation::{compare, Report, Row, CHANNELS};
use gangway::{Error, Model, Result};

use crate::args::ScenarioOverrides;

#[derive(Args)]
pub struct DifferentiationArgs {
    /// A shipped scenario or a scenario file (fig. 4.4 used the luffing test's positions).
    #[arg(long, default_value = "luff-step")]
    scenario: String,
    /// The position channel: surge_m, sway_m, heave_m, roll_rad, pitch_rad, yaw_rad,
    /// slew_angle_rad, luff_angle_rad or telescope_extension_m.
    #[arg(long, default_value = "luff_angle_rad")]
    channel: String,
    #[command(flatten)]
    overrides: ScenarioOverrides,
    /// Write every cycle (time, value, true rate, naive, spec, spec low-passed) as CSV.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn main(model: &Model, a: DifferentiationArgs) -> Result<()> {
    let channel = CHANNELS
        .iter()
        .find(|c| c.name() == a.channel)
        .copied()
        .ok_or_else(|| {
            let names: Vec<&str> = CHANNELS.iter().map(|c: &Channel| c.name()).collect();
            Error::argument(
                "--channel",
                &a.channel,
                format!("is no position channel; use {}", names.join(", ")),
            )
        })?;
    let (model, scenario) = a.overrides.setup(model, &a.scenario, None)?;
    let model = &*model;
    let (report, rows) = compare(model, &scenario, channel)?;
    if let Some(path) = &a.csv {
        write_csv(path, &rows)?;
    }
    crate::print_report(&report, a.json, print_table);
    Ok(())
}

fn write_csv(path: &std::path::Path, rows: &[Row]) -> Result<()> {
    use std::fmt::Write;
    let mut text = String::from("time_s,value,truth,naive,spec,spec_filtered\n");
    for r in rows {
        let _ = writeln!(
            text,
            "{},{},{},{},{},{}",
            r.time_s, r.value, r.truth, r.naive, r.spec, r.spec_filtered
        );
    }
    std::fs::write(path, text).map_err(|source| Error::Write {
        file: path.display().to_string(),
        source,
    })
}

fn print_table(r: &Report) {
    println!(
        "{}: {} through the link ({:.0} ms each way, jitter up to {:.0} ms, {:.0} ms cycle): error against its true rate over {} cycles (true rate RMS {:.4}/s)",
        r.scenario,
        r.channel,
        r.sensor_delay_s * 1e3,
        r.jitter_s * 1e3,
        r.cycle_s * 1e3,
        r.cycles,
        r.truth_rms
    );
    for (name, e) in [
        ("naive, every cycle", &r.naive),
        ("the spec's (section 2.3.2)", &r.spec),
        ("the spec's, low-passed 0.01 s", &r.spec_filtered),
    ] {
        println!("  {name:30} rms {:10.5}/s  max {:10.5}/s", e.rms, e.max);
    }
    if let Some(c) = &r.summary.control {
        println!(
            "  the control system's hover error: AMC max {:.1} mm, hold max {:.1} mm",
            c.amc.tip_error_mm.max, c.amc_hold.tip_error_mm.max
        );
    }
}
