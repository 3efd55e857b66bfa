//! Fig. 4.4 reproduced: a position channel as the controller receives it through the link
//! (its transport delay and jitter, sample-and-hold), differentiated two ways each cycle:
//!
//! - **naive**: (x_k − x_{k−1}) / cycle, every PLC cycle, whether a new sample came or not;
//! - **the spec's** (section 2.3.2, [`Differentiator`]): a new derivative only when the
//!   value changes, over the time since it last changed; and the same through the 0.01 s
//!   first-order low-pass of fig. 4.4.
//!
//! Each against the channel's true rate at that cycle: the vessel motion's own for the
//! motion reference unit's positions, the plant's joint velocity for an encoder. The probe
//! sits at the controller's side of the link, in the scenario's controller's place, and
//! passes every frame on to it: a PLC scenario's control system runs as it would, and with
//! `mru_rates = "differentiated"` it takes its vessel rates from the same differentiator.

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};

use serde::Serialize;

use crate::base::error::{Error, Result};
use crate::control::filters::{Differentiator, LowPass};
use crate::control::{Alarm, Channel, CommandFrame, Controller, ModeEvent, SensorFrame};
use crate::model::Model;
use crate::runtime::runner::{Flow, Sink};
use crate::scenario::Scenario;
use crate::sim::simulation::Outputs;

/// The low-pass of fig. 4.4, in s.
pub const FIG_4_4_LOW_PASS_S: f64 = 0.01;

/// The channels that can be differentiated: the MRU's positions and the encoders.
pub const CHANNELS: [Channel; 9] = [
    Channel::SurgeM,
    Channel::SwayM,
    Channel::HeaveM,
    Channel::RollRad,
    Channel::PitchRad,
    Channel::YawRad,
    Channel::SlewAngleRad,
    Channel::LuffAngleRad,
    Channel::TelescopeExtensionM,
];

/// One controller cycle.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Row {
    /// The controller's time (from its first cycle, when the first frame arrived), in s.
    pub time_s: f64,
    /// The channel as the controller received it.
    pub value: f64,
    /// Its true rate at the simulated time of this cycle.
    pub truth: f64,
    pub naive: f64,
    pub spec: f64,
    pub spec_filtered: f64,
}

/// An estimate's error against the true rate, in the channel's unit per s.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct ErrorStats {
    pub rms: f64,
    pub max: f64,
}

impl ErrorStats {
    fn of(errors: impl Iterator<Item = f64>) -> ErrorStats {
        let (mut n, mut sq, mut max) = (0usize, 0.0, 0.0f64);
        for e in errors {
            n += 1;
            sq += e * e;
            max = max.max(e.abs());
        }
        ErrorStats {
            rms: (sq / n.max(1) as f64).sqrt(),
            max,
        }
    }
}

/// What the comparison found.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub scenario: String,
    pub channel: &'static str,
    pub cycle_s: f64,
    pub sensor_delay_s: f64,
    pub jitter_s: f64,
    /// The true rate's RMS over the compared cycles, for scale.
    pub truth_rms: f64,
    pub naive: ErrorStats,
    pub spec: ErrorStats,
    pub spec_filtered: ErrorStats,
    /// Cycles compared (from 1 s on, after the link has filled).
    pub cycles: usize,
    /// The run's own summary (the control system's hover error in a PLC scenario).
    pub summary: crate::studies::run::Summary,
}

/// What the probe notes each cycle: (its time, the value, naive, spec, spec low-passed).
type Noted = Arc<Mutex<Vec<(f64, f64, f64, f64, f64)>>>;

/// The probe in the controller's place.
struct Probe {
    inner: Box<dyn Controller>,
    channel: Channel,
    cycle_s: f64,
    cycles: u64,
    last: Option<f64>,
    spec: Differentiator,
    filter: LowPass,
    rows: Noted,
}

impl Controller for Probe {
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// The PLC's cycle (`control.toml`), whoever the controller inside is.
    fn cycle_s(&self) -> f64 {
        self.cycle_s
    }

    fn cycle(&mut self, frame: &SensorFrame) -> Result<CommandFrame> {
        let t = self.cycles as f64 * self.cycle_s;
        self.cycles += 1;
        let x = self.channel.get(frame);
        let naive = self.last.map_or(0.0, |l| (x - l) / self.cycle_s);
        self.last = Some(x);
        let spec = self.spec.update(x, t);
        let filtered = self.filter.step(spec, self.cycle_s);
        if let Ok(mut rows) = self.rows.lock() {
            rows.push((t, x, naive, spec, filtered));
        }
        self.inner.cycle(frame)
    }

    fn events(&mut self) -> Vec<ModeEvent> {
        self.inner.events()
    }

    fn alarms(&mut self) -> Vec<Alarm> {
        self.inner.alarms()
    }
}

/// The true rates at each plant step: the joints' velocities.
#[derive(Default)]
struct JointRates(Vec<(f64, [f64; 3])>);

impl Sink for JointRates {
    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        self.0.push((out.time_s, out.joints.velocities));
        Ok(Flow::Continue)
    }
}

/// Runs `scenario` with the probe on `channel` and compares.
pub fn compare(model: &Model, scenario: &Scenario, channel: Channel) -> Result<(Report, Vec<Row>)> {
    if !CHANNELS.contains(&channel) {
        let names: Vec<&str> = CHANNELS.iter().map(|c| c.name()).collect();
        return Err(Error::argument(
            "--channel",
            channel.name(),
            format!("is no position channel; use {}", names.join(", ")),
        ));
    }
    let c = &scenario.control_params();
    // The probe sees the frames over the PLC's link, whoever the controller is.
    let (inner, _) = scenario.controller(model)?;
    let link = scenario.plc_link(model)?;
    let rows = Arc::new(Mutex::new(Vec::new()));
    let probe = Probe {
        inner,
        channel,
        cycle_s: c.cycle_s,
        cycles: 0,
        last: None,
        spec: Differentiator::new(c.position.mru_differentiator_timeout_s),
        filter: LowPass::new(FIG_4_4_LOW_PASS_S),
        rows: rows.clone(),
    };
    let mut joints = JointRates::default();
    let stop = AtomicBool::new(false);
    let summary = crate::studies::run::run(
        model,
        scenario,
        crate::studies::run::RunOptions {
            realtime: false,
            sinks: vec![&mut joints],
            stop: &stop,
            controller: Some((Box::new(probe), link)),
        },
    )?;
    let dof = |c: Channel| CHANNELS.iter().position(|x| *x == c).unwrap_or(0);
    let k = dof(channel);
    let truth = |t: f64| -> f64 {
        if k < 6 {
            return scenario.motion().sample(t).rate[k];
        }
        // A joint: its velocity between the plant steps around t.
        let j = &joints.0;
        let i = j
            .partition_point(|(s, _)| *s < t)
            .min(j.len().saturating_sub(1));
        match i {
            0 => j.first().map_or(0.0, |r| r.1[k - 6]),
            i => {
                let (t0, a) = j[i - 1];
                let (t1, b) = j[i];
                let w = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
                a[k - 6] + w.clamp(0.0, 1.0) * (b[k - 6] - a[k - 6])
            }
        }
    };
    let taken = std::mem::take(&mut *rows.lock().map_err(|_| Error::Domain("probe".into()))?);
    // The controller runs every cycle from the first frame's arrival to the end: its clock
    // is the simulation's less that arrival, which the count of its cycles gives. The true
    // rate is the one at the simulated time of each cycle.
    let arrival_s = summary.sim_time_s - taken.len() as f64 * c.cycle_s;
    let rows: Vec<Row> = taken
        .into_iter()
        .map(|(t, value, naive, spec, spec_filtered)| Row {
            time_s: t,
            value,
            truth: truth(t + arrival_s),
            naive,
            spec,
            spec_filtered,
        })
        .collect();
    let compared: Vec<&Row> = rows.iter().filter(|r| r.time_s >= 1.0).collect();
    let report = Report {
        scenario: scenario.name().to_string(),
        channel: channel.name(),
        cycle_s: c.cycle_s,
        sensor_delay_s: c.link.sensor_delay_s,
        jitter_s: c.link.jitter_s,
        truth_rms: ErrorStats::of(compared.iter().map(|r| r.truth)).rms,
        naive: ErrorStats::of(compared.iter().map(|r| r.naive - r.truth)),
        spec: ErrorStats::of(compared.iter().map(|r| r.spec - r.truth)),
        spec_filtered: ErrorStats::of(compared.iter().map(|r| r.spec_filtered - r.truth)),
        cycles: compared.len(),
        summary,
    };
    Ok((report, rows))
}
