//! `gangway crosscheck`: one scenario on both backends, and where they part.

use std::path::PathBuf;

use clap::Args;

use gangway::scenario::Scenario;
use gangway::studies::crosscheck::{cross_check, CrossCheck};
use gangway::{Model, Result};

#[derive(Args)]
pub struct CrosscheckArgs {
    /// A shipped scenario or a scenario file (the help lists them).
    #[arg(long, default_value = "luff-step")]
    scenario: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Record both backends into this .rrd, under `multibody/` and `equivalent/`, with
    /// plots that overlay them.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

pub fn main(model: &Model, a: CrosscheckArgs) -> Result<()> {
    let scenario = Scenario::load(model, &a.scenario)?;
    let r = match &a.out {
        None => cross_check(model, &scenario, None)?,
        Some(path) => recorded(model, &scenario, path)?,
    };
    crate::print_report(&r, a.json, print_crosscheck);
    Ok(())
}

#[cfg(feature = "recording")]
fn recorded(model: &Model, scenario: &Scenario, path: &std::path::Path) -> Result<CrossCheck> {
    use gangway::recording::{self, Recorder};
    let roots = gangway::studies::crosscheck::ROOTS;
    let rec = recording::to_file("gangway-crosscheck", path, &roots)?;
    let recorder = |k: usize| {
        let r = Recorder::new(
            rec.clone(),
            model,
            roots[k],
            scenario.transforms_hz(),
            recording::FILE_SEND_PERIOD_S,
        )?
        .with_plots(scenario.plots().clone())
        .with_palette(gangway::studies::crosscheck::PALETTES[k]);
        Ok::<_, gangway::Error>(if scenario.control() == gangway::scenario::Control::Plc {
            r.with_control()
        } else {
            r
        })
    };
    let (mut mb, mut eq) = (recorder(0)?, recorder(1)?);
    cross_check(model, scenario, Some([&mut mb, &mut eq]))
}

#[cfg(not(feature = "recording"))]
fn recorded(_: &Model, _: &Scenario, _: &std::path::Path) -> Result<CrossCheck> {
    Err(crate::run::no_recording("--out"))
}

fn print_crosscheck(r: &CrossCheck) {
    println!(
        "scenario {} ({} s, mechanics step {} s, {} hydraulic substeps): equivalent - multibody",
        r.scenario, r.duration_s, r.mechanics_step_s, r.hydraulic_substeps
    );
    println!(
        "  {:28} {:>12} {:>12} {:>10}",
        "signal", "max |diff|", "rms", "at (s)"
    );
    for d in &r.differences {
        println!(
            "  {:28} {:>9.4} {:<3}{:>9.4} {:<3}{:>9.3}",
            d.signal, d.max_abs, d.unit, d.rms, d.unit, d.time_of_max_s
        );
    }
}
