//! Scenario files (`model/scenarios/*.toml`): what to simulate and record.
//!
//! ```toml
//! description = "luffing step from parked (fig. 4.5)"
//! duration_s = 10.0
//! dynamics = "multibody"          # or "equivalent"
//! control = "valves"              # valve efforts from [commands]; later: joystick, amc, force
//!
//! [vessel]                        # a sea state of gangway.toml, or a CSV time series
//! sea_state = "calm"              # "calm" = at rest; or csv = "waves.csv" (beside this file)
//! heel_deg = 0.0
//! trim_deg = 0.0
//!
//! [initial]
//! slew_deg = 0.0
//! luff_deg = 0.0
//! telescope_m = 0.0
//!
//! [commands]                      # piecewise-linear [time_s, effort] per axis, effort in [-1, 1]
//! luff = [[1.0, 0.0], [1.2, 0.5], [4.0, 0.5], [4.2, 0.0]]
//!
//! [steps]                         # optional: defaults from gangway.toml [simulation]
//! mechanics_step_s = 0.002
//! hydraulic_substeps = 2
//!
//! [[faults]]                      # optional: what goes wrong, when (crate::runtime::faults)
//! at_s = 20.0
//! kind = "telescope_jam"
//!
//! [record]                        # optional
//! transforms_hz = 50.0            # 3D frames
//! plots_hz = 50.0                 # plot samples/s: min and max per 2/50 s (default: every step)
//! groups = ["pressures", "joints/angles"]   # plot groups (default: all)
//! ```
//!
//! `control` and its sections leave room for what comes next (controller modes, setpoints,
//! an operator's joystick timeline) without changing what is here.

mod assembly;
mod check;
pub mod fields;
pub mod file;
mod initial;
pub mod overrides;
pub mod plot_groups;

pub use file::{
    CommandsSection, Control, InitialSection, PlcSection, RecordSection, ScenarioFile, SeaSpec,
    SpectrumKind, StepsSection, VesselSection,
};
pub use initial::initial_penetration;
pub use overrides::{Layer, Overrides};

use std::path::PathBuf;

use crate::base::error::Result;
use crate::control::{OperatorTimeline, ValveTimeline};
use crate::model::joints::JointPositions;
use crate::model::Model;
use crate::params::ControlParams;
use crate::runtime::faults::Fault;
use crate::scenario::plot_groups::PlotOptions;
use crate::sim::plant::Backend;
use crate::sim::simulation::Stepping;
use crate::sim::vessel_motion::MotionSource;

/// Where the scenarios that ship with the model live.
pub const SCENARIO_DIR: &str = "model/scenarios";

/// The scenarios compiled in, by name.
pub const EMBEDDED: &[(&str, &str)] = &[
    (
        "luff-step",
        include_str!("../../model/scenarios/luff-step.toml"),
    ),
    (
        "slew-step",
        include_str!("../../model/scenarios/slew-step.toml"),
    ),
    (
        "telescope-step",
        include_str!("../../model/scenarios/telescope-step.toml"),
    ),
    (
        "severe-waves",
        include_str!("../../model/scenarios/severe-waves.toml"),
    ),
    (
        "normal-waves",
        include_str!("../../model/scenarios/normal-waves.toml"),
    ),
    (
        "heel-sweep",
        include_str!("../../model/scenarios/heel-sweep.toml"),
    ),
    (
        "local-waves",
        include_str!("../../model/scenarios/local-waves.toml"),
    ),
    (
        "landing",
        include_str!("../../model/scenarios/landing.toml"),
    ),
    (
        "operation-normal",
        include_str!("../../model/scenarios/operation-normal.toml"),
    ),
    (
        "operation-severe",
        include_str!("../../model/scenarios/operation-severe.toml"),
    ),
    (
        "operation-local",
        include_str!("../../model/scenarios/operation-local.toml"),
    ),
    (
        "pressure-feedback",
        include_str!("../../model/scenarios/pressure-feedback.toml"),
    ),
    (
        "fault-supply-loss",
        include_str!("../../model/scenarios/fault-supply-loss.toml"),
    ),
    (
        "fault-hose-burst",
        include_str!("../../model/scenarios/fault-hose-burst.toml"),
    ),
    (
        "fault-valve-stuck",
        include_str!("../../model/scenarios/fault-valve-stuck.toml"),
    ),
    (
        "fault-sensor",
        include_str!("../../model/scenarios/fault-sensor.toml"),
    ),
    (
        "fault-telescope-jam",
        include_str!("../../model/scenarios/fault-telescope-jam.toml"),
    ),
    (
        "fault-link-loss",
        include_str!("../../model/scenarios/fault-link-loss.toml"),
    ),
    (
        "fault-brake-fail",
        include_str!("../../model/scenarios/fault-brake-fail.toml"),
    ),
    (
        "imca-telescope-jam",
        include_str!("../../model/scenarios/imca-telescope-jam.toml"),
    ),
    (
        "emergency-disconnect",
        include_str!("../../model/scenarios/emergency-disconnect.toml"),
    ),
];

/// The names of the shipped scenarios, in the order of [`EMBEDDED`].
pub fn embedded_names() -> Vec<&'static str> {
    EMBEDDED.iter().map(|(n, _)| *n).collect()
}

/// A checked scenario, in SI.
#[derive(Debug, Clone)]
pub struct Scenario {
    name: String,
    description: String,
    duration_s: f64,
    backend: Backend,
    motion: MotionSource,
    initial: JointPositions,
    control: Control,
    timeline: ValveTimeline,
    stepping: Stepping,
    operator: OperatorTimeline,
    control_params: ControlParams,
    transforms_hz: f64,
    plots: PlotOptions,
    vessel_label: String,
    faults: Vec<Fault>,
}

/// What a checked scenario holds, read-only: a run is changed through [`Overrides`] before
/// it is checked, never after.
impl Scenario {
    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn description(&self) -> &str {
        &self.description
    }
    /// The run's length, in s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }
    pub fn backend(&self) -> Backend {
        self.backend
    }
    /// The vessel's motion.
    pub fn motion(&self) -> &MotionSource {
        &self.motion
    }
    /// The pose at t = 0.
    pub fn initial(&self) -> JointPositions {
        self.initial
    }
    /// How the valves are driven.
    pub fn control(&self) -> Control {
        self.control
    }
    /// `[commands]`: per axis, (time s, effort) points for the valve timeline.
    pub fn timeline(&self) -> &ValveTimeline {
        &self.timeline
    }
    pub fn stepping(&self) -> Stepping {
        self.stepping
    }
    /// The operator at the panel (`[[operator]]`).
    pub fn operator(&self) -> &OperatorTimeline {
        &self.operator
    }
    /// The control system's parameters: `control.toml` with the scenario's `[plc]`.
    pub fn control_params(&self) -> &ControlParams {
        &self.control_params
    }
    /// The 3D frames' rate, in Hz.
    pub fn transforms_hz(&self) -> f64 {
        self.transforms_hz
    }
    /// Which plots the recording holds, at what rate (`[record] plots_hz`, `groups`).
    pub fn plots(&self) -> &PlotOptions {
        &self.plots
    }
    /// Sea state name (or "calm", or the CSV path) for summaries.
    pub fn vessel_label(&self) -> &str {
        &self.vessel_label
    }
    /// `[[faults]]`, checked.
    pub fn faults(&self) -> &[Fault] {
        &self.faults
    }
}

impl Scenario {
    /// A shipped scenario by name, or a file by path.
    pub fn load(model: &Model, name_or_file: &str) -> Result<Scenario> {
        Self::load_with(model, name_or_file, &Overrides::new())
    }

    /// Parses and checks `text` (read from `file`); CSV paths resolve against `dir`.
    pub fn parse(
        model: &Model,
        name: &str,
        file: &str,
        text: &str,
        dir: Option<PathBuf>,
    ) -> Result<Scenario> {
        Self::parse_with(model, name, file, text, dir, &Overrides::new())
    }

    /// A shipped scenario by name, or a file by path, with `overrides`' scenario entries.
    pub fn load_with(model: &Model, name_or_file: &str, overrides: &Overrides) -> Result<Scenario> {
        Self::load_named(model, name_or_file, overrides, "--scenario")
    }

    /// [`Scenario::load_with`], a name that is neither a shipped scenario nor a file
    /// refused as the value of `field` (the command line's `--scenario`, an FMU's
    /// `scenario`).
    pub fn load_named(
        model: &Model,
        name_or_file: &str,
        overrides: &Overrides,
        field: &str,
    ) -> Result<Scenario> {
        let s = crate::base::shipped::shipped_or_file(
            name_or_file,
            EMBEDDED,
            SCENARIO_DIR,
            "scenario",
            field,
        )?;
        Self::parse_with(model, &s.name, &s.file, &s.text, s.dir, overrides)
    }

    /// Plant steps per plot interval for `plots_hz` samples per second (the nearest whole
    /// number): each interval gives two samples, its minimum and maximum, so an interval
    /// is 2 / `plots_hz`; at the plant step's own rate, every step is recorded as it is.
    pub fn plot_interval(plots_hz: f64, plant_step_s: f64) -> std::result::Result<usize, String> {
        let max = 1.0 / plant_step_s;
        if !(plots_hz.is_finite() && plots_hz > 0.0 && plots_hz <= max * (1.0 + 1e-9)) {
            return Err(format!(
                "must be within (0, {max}] Hz (the plant step's rate)"
            ));
        }
        let steps = (2.0 * max / plots_hz).round() as usize;
        Ok(if steps <= 2 { 1 } else { steps })
    }

    /// A duration as a whole number of hydraulic steps (ticks), or why it is not one.
    pub fn whole_ticks(&self, s: f64) -> std::result::Result<u64, String> {
        self.stepping.whole_ticks(s)
    }

    /// The tick at which the scenario ends.
    pub fn end_tick(&self) -> u64 {
        self.stepping.ticks(self.duration_s)
    }
}
