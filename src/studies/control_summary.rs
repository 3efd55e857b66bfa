//! What a controlled run achieved, per phase (section 4.4): the hover error (the norm of
//! eq. 2.34, between the PLC's world setpoint and the plant's true tip), the bumper's force
//! (its load cell: the contact force along the telescope, what the force loop holds), each
//! valve's peak utilisation, and the mode timeline.
//!
//! Phases: "amc hold" is AMC with the setpoint at rest (the operator not driving, the
//! spec's accuracy condition) and the tip clear of the turbine; "amc" all of AMC; "bumper"
//! the force-controlled time; "bumper settled" the same from [`BUMPER_SETTLE_S`] after it
//! engaged (at first contact, when the force starts from the engagement threshold).

use serde::Serialize;

use crate::base::axis::PerAxis;
use crate::base::error::Result;
use crate::control::{CommandFrame, Mode, ModeEvent};
use crate::runtime::runner::{Flow, Sink};
use crate::sim::simulation::Outputs;

/// How long after the bumper engages its force is counted as settled, in s.
pub const BUMPER_SETTLE_S: f64 = 2.0;

pub use crate::runtime::hover::hover_error_m;

/// Running statistics of one quantity; the mean and RMS are derived when serialized.
#[derive(Debug, Clone, Copy, Default)]
pub struct Stat {
    pub samples: u64,
    pub min: f64,
    pub max: f64,
    sum: f64,
    sum_sq: f64,
}

impl Stat {
    pub fn add(&mut self, v: f64) {
        if self.samples == 0 {
            self.min = v;
            self.max = v;
        }
        self.samples += 1;
        self.min = self.min.min(v);
        self.max = self.max.max(v);
        self.sum += v;
        self.sum_sq += v * v;
    }

    pub fn mean(&self) -> f64 {
        self.sum / (self.samples.max(1) as f64)
    }

    pub fn rms(&self) -> f64 {
        (self.sum_sq / (self.samples.max(1) as f64)).sqrt()
    }
}

impl Serialize for Stat {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("Stat", 5)?;
        st.serialize_field("samples", &self.samples)?;
        st.serialize_field("min", &self.min)?;
        st.serialize_field("max", &self.max)?;
        st.serialize_field("mean", &self.mean())?;
        st.serialize_field("rms", &self.rms())?;
        st.end()
    }
}

/// One phase's numbers.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct PhaseStats {
    pub duration_s: f64,
    /// |r_sp,w − r_tip,w|, in mm.
    pub tip_error_mm: Stat,
    /// The bumper's load cell (the contact force along the telescope), in N.
    pub bumper_force_n: Stat,
    /// Peak |valve command| per axis.
    pub peak_valve: PerAxis<f64>,
}

/// A mode change or refusal, as the summary lists it.
#[derive(Debug, Clone, Serialize)]
pub struct ModeLine {
    pub time_s: f64,
    pub mode: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

/// The control part of a run's summary.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ControlSummary {
    pub amc_hold: PhaseStats,
    pub amc: PhaseStats,
    pub bumper: PhaseStats,
    pub bumper_settled: PhaseStats,
    /// Peak |valve command| per axis over the whole run.
    pub peak_valve: PerAxis<f64>,
    pub modes: Vec<ModeLine>,
}

/// The sink that gathers it.
#[derive(Debug, Default)]
pub struct ControlStats {
    pub summary: ControlSummary,
    commands: CommandFrame,
    last_mode: Mode,
    /// When the bumper last engaged, in s.
    bumper_since_s: f64,
    last_time_s: Option<f64>,
    /// A command frame carried a control system's status.
    controlled: bool,
}

impl ControlStats {
    pub fn new() -> ControlStats {
        ControlStats::default()
    }

    /// Whether a control system ran (a command frame carried its status): a scripted
    /// controller's or a remote PLC's frames carry none.
    pub fn controlled(&self) -> bool {
        self.controlled
    }
}

fn add_phase(p: &mut PhaseStats, dt: f64, error_mm: f64, force_n: f64, valves: &PerAxis<f64>) {
    p.duration_s += dt;
    p.tip_error_mm.add(error_mm);
    p.bumper_force_n.add(force_n);
    for (a, v) in valves.iter() {
        p.peak_valve[a] = p.peak_valve[a].max(v.abs());
    }
}

impl Sink for ControlStats {
    fn observe_control(&mut self, commands: &CommandFrame, events: &[ModeEvent]) -> Result<()> {
        self.summary.modes.extend(events.iter().map(|e| ModeLine {
            time_s: e.time_s,
            mode: e.mode.name(),
            reason: e.reason.clone(),
        }));
        self.controlled |= commands.status.is_some();
        if self.controlled {
            self.commands = *commands;
        }
        Ok(())
    }

    fn start(&mut self, out: &Outputs) -> Result<()> {
        self.last_time_s = Some(out.time_s);
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        let dt = out.time_s - self.last_time_s.unwrap_or(out.time_s);
        self.last_time_s = Some(out.time_s);
        if !self.controlled {
            return Ok(Flow::Continue);
        }
        let valves = self.commands.valves;
        for (a, v) in valves.iter() {
            self.summary.peak_valve[a] = self.summary.peak_valve[a].max(v.abs());
        }
        let Some(status) = self.commands.status else {
            return Ok(Flow::Continue);
        };
        let force = out.contact.load_cell_force_n;
        let in_contact = out.contact.penetration_m > 0.0;
        if let Some(error_m) = hover_error_m(out, &self.commands) {
            let error_mm = error_m * 1e3;
            let s = &mut self.summary;
            match status.mode {
                Mode::Amc => {
                    add_phase(&mut s.amc, dt, error_mm, force, &valves);
                    if !status.setpoint_moving && !in_contact {
                        add_phase(&mut s.amc_hold, dt, error_mm, force, &valves);
                    }
                }
                Mode::Bumper => {
                    if self.last_mode != Mode::Bumper {
                        self.bumper_since_s = out.time_s;
                    }
                    add_phase(&mut s.bumper, dt, error_mm, force, &valves);
                    if out.time_s - self.bumper_since_s >= BUMPER_SETTLE_S {
                        add_phase(&mut s.bumper_settled, dt, error_mm, force, &valves);
                    }
                }
                Mode::Manual | Mode::Disconnect | Mode::Safe | Mode::Park => {}
            }
        }
        self.last_mode = status.mode;
        Ok(Flow::Continue)
    }
}
