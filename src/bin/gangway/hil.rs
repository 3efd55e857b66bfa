//! `gangway hil`: a PLC over ADS drives the twin in real time.

use std::time::Duration;

use clap::Args;

use gangway::hil::{self, Layout, LinkConfig, PlcAddress};
use gangway::runtime::runner::Sink;
use gangway::scenario::Layer;
use gangway::studies::hil::HilOptions;
use gangway::{Error, Model, Result};

use crate::args::ScenarioRunArgs;
use crate::run::{create_summary_file, print_summary, recorder, stop_on_ctrl_c, write_summary};

#[derive(Args)]
pub struct HilArgs {
    /// The PLC: its AMS NetId, optionally @HOST[:TCP_PORT] (default host: the NetId's first
    /// four numbers; default port 48898).
    #[arg(long, value_name = "AMS_NET_ID[@HOST[:PORT]]")]
    plc: String,
    /// The PLC runtime's AMS port.
    #[arg(long, default_value_t = 851)]
    ads_port: u16,
    /// Where the signals sit in the PLC's variables: `twin` (the twin's own, SI, its sea
    /// moving the vessel), `spec` (the spec's appendix C interface, its PLC's waves moving
    /// the vessel) or a layout file.
    #[arg(long, value_name = "NAME|FILE", default_value = "twin")]
    layout: String,
    #[command(flatten)]
    run: ScenarioRunArgs,
    /// The exchange cycle, in ms (a whole number of hydraulic steps).
    #[arg(long, default_value_t = 1.0)]
    cycle_ms: f64,
    /// Each ADS request's timeout, in ms; the valves go neutral within one cycle plus it.
    #[arg(long, default_value_t = 50.0)]
    timeout_ms: f64,
}

fn milliseconds(argument: &str, ms: f64, max: f64) -> Result<Duration> {
    if !(ms.is_finite() && ms > 0.0 && ms <= max) {
        return Err(Error::argument(
            argument,
            ms,
            format!("must be within (0, {max}] ms"),
        ));
    }
    Ok(Duration::from_secs_f64(ms * 1e-3))
}

pub fn main(model: &Model, a: HilArgs) -> Result<()> {
    let address = PlcAddress::parse(&a.plc, a.ads_port, "--plc")?;
    let layout = Layout::load(&a.layout)?;
    let link = LinkConfig {
        address,
        layout,
        cycle: milliseconds("--cycle-ms", a.cycle_ms, 1000.0)?,
        timeout: milliseconds("--timeout-ms", a.timeout_ms, 10_000.0)?,
    };
    // The link is real and the control system is the PLC's: the in-process ones' knobs
    // do not apply.
    let overrides = a.run.overrides.overrides()?;
    for e in overrides.entries() {
        let in_process = e.layer == Layer::Control || e.path.first().is_some_and(|p| p == "plc");
        if in_process {
            return Err(Error::argument(
                e.origin.clone(),
                e.shown.clone(),
                "does not apply to hil: the link is ADS and the control system is the PLC's",
            ));
        }
    }
    // The PLC takes the scenario's controller's place (its rig, the plant side, is the
    // scenario's): its command frames carry no in-process status to record or summarise.
    let (model, scenario) = a.run.setup(model)?;
    let model = &*model;
    let summary_file = create_summary_file(a.run.summary.as_deref())?;
    let stop = stop_on_ctrl_c();
    // A cycle that is no whole number of ticks is refused before any connection is tried.
    hil::cycle_ticks(&scenario, &link)?;
    // Connected before the recording is opened: an unreachable PLC leaves no empty file.
    let exchange = hil::connect(&link)?;
    let mut recording = recorder(model, &scenario, &a.run.record, false, true)?;
    let mut sinks: Vec<&mut dyn Sink> = Vec::new();
    if let Some(r) = recording.sink.as_deref_mut() {
        sinks.push(r);
    }
    let summary = gangway::studies::hil::run(
        model,
        &scenario,
        HilOptions {
            link,
            exchange,
            sinks,
            stop: &stop,
        },
    )?;
    #[cfg(feature = "recording")]
    if let Some(rec) = &recording.stream {
        gangway::recording::log_hil(rec, &summary.hil)?;
    }
    write_summary(summary_file, a.run.summary.as_deref(), &summary)?;
    print_summary(&summary.run, recording.out.as_deref());
    {
        let h = &summary.hil;
        let p = |q: &hil::Percentiles| {
            format!("p50 {} p95 {} p99 {} max {} µs", q.p50, q.p95, q.p99, q.max)
        };
        eprintln!(
            "  link: {} exchanges, round trip {}; latency test {} toggles, echo {}",
            h.exchanges,
            p(&h.round_trip_us),
            h.toggles,
            p(&h.echo_us)
        );
        eprintln!(
            "  pacing: cycle lateness {}; {} missed deadlines; {} link losses, {} reconnects, {} frames out of order, {} neutral cycles",
            p(&h.step_lateness_us),
            h.missed_deadlines,
            h.link_losses,
            h.reconnects,
            h.frames_out_of_order,
            h.neutral_cycles
        );
        if let Some(v) = &h.vessel_samples {
            eprintln!(
                "  vessel motion: {}: {} poses taken, {} repeated, {} refused (NaN), {} refused (implausible step)",
                h.vessel_motion, v.taken, v.repeated, v.non_finite, v.implausible
            );
        }
    }
    Ok(())
}
