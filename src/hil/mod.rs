//! Hardware in the loop: a PLC over ADS (Beckhoff TwinCAT, or any ADS server) takes the
//! controller's place at the sensor-frame / command-frame boundary (spec sections 3.3,
//! 4.1; appendix C.1, C.3).
//!
//! - [`layout`]: where each signal sits in the PLC's variables (a TOML file);
//! - [`address`]: the PLC's address, `AMS_NET_ID@HOST:PORT`;
//! - [`exchange`]: the communication thread, phase-locked to the controller cycle;
//! - [`remote_plc`]: the [`crate::control::Controller`] that paces the simulation to the
//!   wall clock, trades frames with that thread and keeps the plant safe when the PLC
//!   fails (its module docs give the rules).
//!
//! The latency test of section 4.1.1 is built in: the PLC toggles `test_bit`, the
//! simulation thread returns it as `test_echo` in its next sensor frame.

pub mod address;
pub mod conversion;
pub mod exchange;
pub mod layout;
pub mod remote_plc;

pub use address::PlcAddress;
pub use exchange::{LinkConfig, LinkStats};
pub use layout::{Layout, Signal};
pub use remote_plc::{HilReport, PacingStats, RemotePlc};

use hdrhistogram::Histogram;
use serde::Serialize;

use crate::base::error::{Error, Result};
use crate::scenario::Scenario;
use crate::sim::motion_feed::FeedStats;

/// Width of the round-trip histogram's bins in the summary and the recording, in µs.
pub const BIN_US: u64 = 50;
/// Its number of bins (the last one holds everything above).
pub const BINS: usize = 40;

/// A distribution's count and percentiles, in µs.
#[derive(Debug, Clone, Copy, Serialize, Default)]
pub struct Percentiles {
    pub count: u64,
    pub p50: u64,
    pub p95: u64,
    pub p99: u64,
    pub max: u64,
}

impl Percentiles {
    pub fn of(h: &Histogram<u64>) -> Percentiles {
        if h.is_empty() {
            return Percentiles::default();
        }
        Percentiles {
            count: h.len(),
            p50: h.value_at_quantile(0.50),
            p95: h.value_at_quantile(0.95),
            p99: h.value_at_quantile(0.99),
            max: h.max(),
        }
    }
}

/// A histogram of `BINS` bins of `BIN_US`, the last open-ended.
pub fn bins(h: &Histogram<u64>) -> Vec<u64> {
    let mut counts = vec![0u64; BINS];
    for v in h.iter_recorded() {
        let k = ((v.value_iterated_to() / BIN_US) as usize).min(BINS - 1);
        counts[k] += v.count_at_value();
    }
    counts
}

/// What a HIL run measured of its link (the summary's `hil`).
#[derive(Debug, Clone, Serialize)]
pub struct HilSummary {
    pub plc: String,
    pub layout: String,
    /// Where the vessel's motion came from: `scenario` (its sea), or the PLC's slots.
    pub vessel_motion: String,
    /// What became of the PLC's vessel poses (a layout with vessel slots).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vessel_samples: Option<FeedStats>,
    pub exchange_cycle_s: f64,
    pub timeout_s: f64,
    pub exchanges: u64,
    /// Each exchange's ADS round trips (its writes and its read), in µs.
    pub round_trip_us: Percentiles,
    /// Their histogram: counts per `BIN_US` µs, the last bin open-ended.
    pub round_trip_bins: Vec<u64>,
    pub round_trip_bin_us: u64,
    /// The latency test: toggles of the PLC's bit seen.
    pub toggles: u64,
    /// From the read that brought a toggle to the write that returned it, in µs.
    pub echo_us: Percentiles,
    /// How late the simulation's controller cycles started, in µs.
    pub step_lateness_us: Percentiles,
    /// Cycles that started more than a cycle late.
    pub missed_deadlines: u64,
    /// Exchanges the communication thread started more than a cycle late.
    pub exchange_overruns: u64,
    pub link_losses: u64,
    pub reconnects: u64,
    /// The twin → PLC symbols went in one ADS sum write (false: one write each, the PLC
    /// refused sums).
    pub sum_write: bool,
    pub frames_applied: u64,
    pub frames_out_of_order: u64,
    pub non_finite_commands: u64,
    pub clamped_commands: u64,
    pub neutral_cycles: u64,
    /// The longest time from the last command read to the cycle that went neutral, in ms
    /// (bounded by one exchange cycle plus the timeout, and one cycle to apply it).
    pub max_neutral_delay_ms: f64,
}

impl HilSummary {
    /// The summary of a run's link, from both threads' measurements.
    pub fn new(link: &LinkConfig, report: Option<HilReport>) -> HilSummary {
        let empty = exchange::histogram();
        let (pacing, stats) = match &report {
            Some(r) => (Some(&r.pacing), r.link.as_ref()),
            None => (None, None),
        };
        let rt = stats.map_or(&empty, |s| &s.round_trip_us);
        HilSummary {
            plc: link.address.label(),
            layout: link.layout.file.clone(),
            vessel_motion: link
                .layout
                .vessel_slots()
                .map_or_else(|| "scenario".to_string(), |s| format!("PLC {s}")),
            vessel_samples: report.as_ref().and_then(|r| r.vessel),
            exchange_cycle_s: link.cycle.as_secs_f64(),
            timeout_s: link.timeout.as_secs_f64(),
            exchanges: stats.map_or(0, |s| s.exchanges),
            round_trip_us: Percentiles::of(rt),
            round_trip_bins: bins(rt),
            round_trip_bin_us: BIN_US,
            toggles: stats.map_or(0, |s| s.toggles),
            echo_us: Percentiles::of(stats.map_or(&empty, |s| &s.echo_us)),
            step_lateness_us: Percentiles::of(pacing.map_or(&empty, |p| &p.lateness_us)),
            missed_deadlines: pacing.map_or(0, |p| p.missed_deadlines),
            exchange_overruns: stats.map_or(0, |s| s.overruns),
            link_losses: stats.map_or(0, |s| s.link_losses),
            reconnects: stats.map_or(0, |s| s.reconnects),
            sum_write: stats.is_some_and(|s| s.sum_write),
            frames_applied: pacing.map_or(0, |p| p.frames_applied),
            frames_out_of_order: pacing.map_or(0, |p| p.frames_out_of_order),
            non_finite_commands: pacing.map_or(0, |p| p.non_finite_commands),
            clamped_commands: pacing.map_or(0, |p| p.clamped_commands),
            neutral_cycles: pacing.map_or(0, |p| p.neutral_cycles),
            max_neutral_delay_ms: pacing.map_or(0.0, |p| p.max_neutral_delay_us as f64 * 1e-3),
        }
    }
}

/// The exchange cycle of `link` in the scenario's ticks (it must be a whole number).
pub fn cycle_ticks(scenario: &Scenario, link: &LinkConfig) -> Result<u64> {
    let cycle_s = link.cycle.as_secs_f64();
    scenario
        .whole_ticks(cycle_s)
        .map_err(|reason| Error::argument("--cycle-ms", cycle_s * 1e3, reason))
}

/// Connects to the PLC and starts the communication thread: an unreachable PLC, or one
/// whose symbols do not match the layout, is an error here, before anything runs.
pub fn connect(link: &LinkConfig) -> Result<exchange::Exchange> {
    exchange::Exchange::start(link.clone())
}
