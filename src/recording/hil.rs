//! A HIL run's link measurements in its recording: the round-trip histogram as a bar chart
//! (`hil/round_trip_histogram`, one bar per bin of [`crate::hil::BIN_US`] µs, the last
//! open-ended) and the latency test's table as a markdown document (`hil/latency`). Both
//! hold for the whole run, so they are static.

use rerun::RecordingStream;

use crate::base::error::Result;
use crate::hil::{HilSummary, Percentiles};

use super::rerun_error;

fn row(name: &str, p: &Percentiles) -> String {
    format!(
        "| {name} | {} | {} | {} | {} | {} |\n",
        p.count, p.p50, p.p95, p.p99, p.max
    )
}

/// Logs `hil` into `rec` and waits until it is written.
pub fn log_hil(rec: &RecordingStream, hil: &HilSummary) -> Result<()> {
    let counts: Vec<f64> = hil.round_trip_bins.iter().map(|&c| c as f64).collect();
    rec.log_static("hil/round_trip_histogram", &rerun::BarChart::new(counts))
        .map_err(rerun_error)?;
    let mut md = format!(
        "# Link to {}\n\nexchange cycle {:.3} ms, timeout {:.1} ms, layout `{}`\n\n\
         vessel motion: {}\n\n\
         | µs | count | p50 | p95 | p99 | max |\n|---|---|---|---|---|---|\n",
        hil.plc,
        hil.exchange_cycle_s * 1e3,
        hil.timeout_s * 1e3,
        hil.layout,
        match &hil.vessel_samples {
            Some(v) => format!(
                "{} ({} samples taken, {} repeats, {} refused as NaN, {} as implausible steps)",
                hil.vessel_motion, v.taken, v.repeated, v.non_finite, v.implausible
            ),
            None => hil.vessel_motion.clone(),
        }
    );
    md += &row("ADS round trip per exchange", &hil.round_trip_us);
    md += &row("latency test: toggle read to echo written", &hil.echo_us);
    md += &row("controller cycle lateness", &hil.step_lateness_us);
    md += &format!(
        "\n{} exchanges, {} toggles; missed deadlines {}, exchange overruns {}; \
         link losses {}, reconnects {}; frames out of order {}; neutral cycles {}\n\n\
         Histogram bins: {} µs each, the last one open-ended.\n",
        hil.exchanges,
        hil.toggles,
        hil.missed_deadlines,
        hil.exchange_overruns,
        hil.link_losses,
        hil.reconnects,
        hil.frames_out_of_order,
        hil.neutral_cycles,
        hil.round_trip_bin_us
    );
    rec.log_static(
        "hil/latency",
        &rerun::TextDocument::new(md).with_media_type(rerun::MediaType::markdown()),
    )
    .map_err(rerun_error)?;
    rec.flush_blocking().map_err(rerun_error)
}
