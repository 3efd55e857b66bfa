//! `gangway run`: one scenario, recorded; its summary.

use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use serde::Serialize;

use crate::base::axis::{Axis, PerAxis};
use crate::base::error::Result;
use crate::control::{Alarm, Controller};
use crate::model::Model;
use crate::runtime::runner::{Flow, Link, Sink};
use crate::scenario::Scenario;
use crate::sim::simulation::Outputs;
use crate::studies::control_summary::{ControlStats, ControlSummary};

/// Peak and mean of one pressure over the run, in bar.
#[derive(Debug, Clone, Serialize, Default)]
pub struct PressureStats {
    pub peak_bar: f64,
    pub mean_bar: f64,
}

/// Per circuit: the two actuator ports.
#[derive(Debug, Clone, Serialize, Default)]
pub struct CircuitStats {
    pub port_a: PressureStats,
    pub port_b: PressureStats,
}

/// A joint's range over the run.
#[derive(Debug, Clone, Serialize)]
pub struct Range {
    pub min: f64,
    pub max: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct JointRanges {
    pub slew_deg: Range,
    pub luff_deg: Range,
    pub telescope_m: Range,
}

/// What a run did.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub backend: &'static str,
    /// Who set the valves (the scenario's `control`).
    pub controller: String,
    pub vessel: String,
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    /// Simulated seconds per wall second.
    pub real_time_factor: f64,
    /// Wall time spent in the controller's cycles, in s (one cycle in
    /// [`CONTROLLER_TIMING_EVERY`](crate::runtime::runner::CONTROLLER_TIMING_EVERY) timed,
    /// standing for them all).
    pub controller_wall_time_s: f64,
    pub mechanics_step_s: f64,
    pub hydraulic_substeps: usize,
    pub slew: CircuitStats,
    pub luffing: CircuitStats,
    pub telescope: CircuitStats,
    pub joint_ranges: JointRanges,
    pub peak_contact_force_n: f64,
    /// What the control system achieved (PLC runs).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub control: Option<ControlSummary>,
    /// Stopped by Ctrl-C before the scenario's end.
    pub interrupted: bool,
    /// With --realtime: steps that finished after their wall-clock deadline.
    pub missed_deadlines: u64,
    /// Alarms, in the order raised.
    pub alarms: Vec<Alarm>,
}

/// How to run.
pub struct RunOptions<'a> {
    /// Pace simulated time to wall time.
    pub realtime: bool,
    /// More sinks: a recorder, a progress bar.
    pub sinks: Vec<&'a mut dyn Sink>,
    /// Set to stop early (Ctrl-C).
    pub stop: &'a AtomicBool,
    /// In place of the scenario's controller: a controller (at its own cycle) and the link
    /// it works over (a PLC over ADS, whose link is real, over a direct one).
    pub controller: Option<(Box<dyn Controller>, Link)>,
}

fn range() -> Range {
    Range {
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    }
}

fn widen(r: &mut Range, v: f64) {
    r.min = r.min.min(v);
    r.max = r.max.max(v);
}

/// The summary's statistics, gathered at every plant step.
struct Statistics {
    sums: PerAxis<[f64; 2]>,
    peaks: PerAxis<[f64; 2]>,
    ranges: PerAxis<Range>,
    peak_contact_n: f64,
    steps: u64,
    time_s: f64,
    alarms: Vec<Alarm>,
}

impl Sink for Statistics {
    fn observe_alarms(&mut self, alarms: &[Alarm]) -> Result<()> {
        self.alarms.extend_from_slice(alarms);
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        self.steps += 1;
        self.time_s = out.time_s;
        for (axis, ports) in out.port_pressures_pa.iter() {
            for (side, p) in ports.iter().enumerate() {
                self.sums[axis][side] += p;
                self.peaks[axis][side] = self.peaks[axis][side].max(*p);
            }
        }
        let q = out.joints.positions;
        widen(&mut self.ranges.slew, q.slew_angle_rad.to_degrees());
        widen(&mut self.ranges.luff, q.luff_angle_rad.to_degrees());
        widen(&mut self.ranges.telescope, q.telescope_extension_m);
        self.peak_contact_n = self.peak_contact_n.max(out.contact.force_n.norm());
        Ok(Flow::Continue)
    }
}

/// Paces simulated time to wall time, and counts the plant steps that finished after their
/// deadline.
pub struct Pacer {
    start: Instant,
    step: Duration,
    missed: u64,
}

impl Pacer {
    pub fn new(plant_step_s: f64) -> Pacer {
        Pacer {
            start: Instant::now(),
            step: Duration::from_secs_f64(plant_step_s),
            missed: 0,
        }
    }
}

impl Sink for Pacer {
    fn start(&mut self, _out: &Outputs) -> Result<()> {
        self.start = Instant::now();
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        let due = self.start + Duration::from_secs_f64(out.time_s);
        let now = Instant::now();
        if now > due + self.step {
            self.missed += 1;
        } else if due > now {
            std::thread::sleep(due - now);
        }
        Ok(Flow::Continue)
    }
}

/// Runs `scenario` to its end (or until `stop`), recording if asked.
pub fn run(model: &Model, scenario: &Scenario, mut opts: RunOptions) -> Result<Summary> {
    let mut runner = match opts.controller.take() {
        Some((controller, link)) => scenario
            .rig(model, scenario.backend())?
            .runner(controller, link)?,
        None => scenario.runner(model, scenario.backend())?,
    };
    let mut stats = Statistics {
        sums: PerAxis::default(),
        peaks: PerAxis::from_fn(|_| [f64::NEG_INFINITY; 2]),
        ranges: PerAxis::from_fn(|_| range()),
        peak_contact_n: 0.0,
        steps: 0,
        time_s: 0.0,
        alarms: Vec::new(),
    };
    let dt = scenario.stepping().mechanics_step_s;
    let mut pacer = opts.realtime.then(|| Pacer::new(dt));
    // A control system's run if its command frames say so (they carry its status).
    let mut control = ControlStats::new();
    let mut sinks: Vec<&mut dyn Sink> = vec![&mut stats, &mut control];
    if let Some(p) = pacer.as_mut() {
        sinks.push(p);
    }
    for s in opts.sinks.iter_mut() {
        sinks.push(&mut **s);
    }
    let start = Instant::now();
    let end = runner.run(scenario.end_tick(), &mut sinks, opts.stop)?;
    drop(sinks);
    let wall = start.elapsed().as_secs_f64();
    let n = stats.steps.max(1) as f64;
    let circuit = |axis: Axis| CircuitStats {
        port_a: PressureStats {
            peak_bar: stats.peaks[axis][0] / 1e5,
            mean_bar: stats.sums[axis][0] / n / 1e5,
        },
        port_b: PressureStats {
            peak_bar: stats.peaks[axis][1] / 1e5,
            mean_bar: stats.sums[axis][1] / n / 1e5,
        },
    };
    let sim_time = runner.simulation().time_s();
    Ok(Summary {
        scenario: scenario.name().to_string(),
        backend: scenario.backend().name(),
        controller: runner.controller_name().to_string(),
        vessel: scenario.vessel_label().to_string(),
        sim_time_s: sim_time,
        wall_time_s: wall,
        real_time_factor: sim_time / wall.max(1e-9),
        controller_wall_time_s: runner.controller_wall_s(),
        mechanics_step_s: dt,
        hydraulic_substeps: scenario.stepping().hydraulic_substeps,
        slew: circuit(Axis::Slew),
        luffing: circuit(Axis::Luff),
        telescope: circuit(Axis::Telescope),
        joint_ranges: JointRanges {
            slew_deg: stats.ranges.slew.clone(),
            luff_deg: stats.ranges.luff.clone(),
            telescope_m: stats.ranges.telescope.clone(),
        },
        peak_contact_force_n: stats.peak_contact_n,
        control: control.controlled().then_some(control.summary),
        interrupted: end.interrupted,
        missed_deadlines: pacer.map_or(0, |p| p.missed),
        alarms: stats.alarms,
    })
}
