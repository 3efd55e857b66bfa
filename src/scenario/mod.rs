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

pub mod plot_groups;

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::base::axis::PerAxis;
use crate::base::error::{Error, Result};
use crate::control::operator_timeline::OperatorEntry;
use crate::control::{Controller, OperatorTimeline, Plc, PlcDesign, ValveTimeline};
use crate::model::joints::JointPositions;
use crate::model::Model;
use crate::params::ControlParams;
use crate::runtime::faults::{Fault, FaultPlayer};
use crate::runtime::plant_alarms::PlantAlarms;
use crate::runtime::runner::{Link, Runner};
use crate::runtime::sensors::Sensors;
use crate::scenario::plot_groups::{PlotOptions, GROUP_PATHS};
use crate::sim::contact::TurbineContact;
use crate::sim::plant::Backend;
use crate::sim::simulation::{Simulation, Stepping};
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

/// Which controller drives the valves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Control {
    /// The valve timeline of `[commands]` ([`ValveTimeline`]).
    Valves,
    /// The gangway's control system ([`Plc`]), driven by the `[[operator]]` timeline.
    Plc,
}

/// `[plc]`: this scenario's changes to `control.toml`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlcSection {
    pub pressure_feedback: Option<bool>,
    pub compensate_rotations: Option<bool>,
    pub sensor_delay_s: Option<f64>,
    pub command_delay_s: Option<f64>,
    pub jitter_s: Option<f64>,
    /// The MRU's own rates, or its positions differentiated (section 2.3.2).
    pub mru_rates: Option<crate::params::MruRates>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VesselSection {
    /// A sea state of `gangway.toml`, or "calm".
    pub sea_state: Option<String>,
    /// A CSV time series, relative to the scenario file.
    pub csv: Option<String>,
    /// An irregular sea through the vessel's RAOs.
    pub sea: Option<SeaSpec>,
    #[serde(default)]
    pub heel_deg: f64,
    #[serde(default)]
    pub trim_deg: f64,
    /// Heel ramp (heel-sweep): the heel goes from `heel_deg` to this over the duration.
    pub heel_end_deg: Option<f64>,
}

/// Which spectrum an irregular sea has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpectrumKind {
    Jonswap,
    PiersonMoskowitz,
}

/// `[vessel] sea = { spectrum = "jonswap", hs_m = 2.5, tp_s = 8.0, heading_deg = 150, seed = 1 }`:
/// an irregular sea (crate::sim::waves) through the vessel's RAOs (`raos`: "built-in", the
/// 85 m vessel of `model/vessel/sov85.4`, or a WAMIT .4 file beside the scenario).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaSpec {
    pub spectrum: SpectrumKind,
    pub hs_m: f64,
    pub tp_s: f64,
    /// The direction the waves travel, from the bow towards port (180: head seas), in degrees.
    pub heading_deg: f64,
    #[serde(default = "default_sea_seed")]
    pub seed: u64,
    /// JONSWAP's peak enhancement (default: DNV's from Tp/√Hs).
    pub gamma: Option<f64>,
    #[serde(default = "default_components")]
    pub components: usize,
    /// cos-2s directional spreading's s (DNV-RP-C205 3.5.8); default: long-crested.
    pub spreading_s: Option<f64>,
    #[serde(default = "default_raos")]
    pub raos: String,
}

fn default_sea_seed() -> u64 {
    1
}

fn default_components() -> usize {
    crate::sim::waves::synthesis::DEFAULT_COMPONENTS
}

fn default_raos() -> String {
    "built-in".into()
}

impl SeaSpec {
    /// The vessel motion of this sea, or what is wrong: `field = value: why`.
    pub fn motion(
        &self,
        dir: Option<&Path>,
        heel_rad: f64,
        trim_rad: f64,
    ) -> std::result::Result<MotionSource, String> {
        use crate::sim::waves::{Jonswap, Raos, WaveRecord};
        let gamma = match (self.spectrum, self.gamma) {
            (SpectrumKind::PiersonMoskowitz, None) => 1.0,
            (SpectrumKind::PiersonMoskowitz, Some(g)) => {
                return Err(format!("gamma = {g}: Pierson-Moskowitz has none (it is 1)"))
            }
            (SpectrumKind::Jonswap, Some(g)) => g,
            (SpectrumKind::Jonswap, None) => Jonswap::default_gamma(self.hs_m, self.tp_s),
        };
        let spectrum = Jonswap::new(self.hs_m, self.tp_s, gamma)?;
        if !self.heading_deg.is_finite() {
            return Err(format!(
                "heading_deg = {}: must be finite",
                self.heading_deg
            ));
        }
        if !(1..=5000).contains(&self.components) {
            return Err(format!(
                "components = {}: must be within [1, 5000]",
                self.components
            ));
        }
        let raos = if self.raos == "built-in" {
            Raos::built_in()
        } else {
            let path = dir.unwrap_or(Path::new(".")).join(&self.raos);
            Raos::load(&path).map_err(|e| format!("raos = {:?}: {e}", self.raos))?
        };
        let spreading = self
            .spreading_s
            .map(crate::sim::waves::Spreading::new)
            .transpose()?;
        let record =
            WaveRecord::directional(&spectrum, self.components, self.seed, spreading.as_ref());
        MotionSource::irregular(
            &record,
            &raos,
            spectrum.peak_rad_s(),
            self.heading_deg,
            heel_rad,
            trim_rad,
        )
        .map_err(|e| format!("tp_s = {}: {e}", self.tp_s))
    }

    /// A label for summaries.
    pub fn label(&self) -> String {
        format!(
            "{} Hs {} m Tp {} s heading {} deg seed {}",
            match self.spectrum {
                SpectrumKind::Jonswap => "jonswap",
                SpectrumKind::PiersonMoskowitz => "pierson-moskowitz",
            },
            self.hs_m,
            self.tp_s,
            self.heading_deg,
            self.seed
        )
    }
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    #[serde(default)]
    pub slew_deg: f64,
    #[serde(default)]
    pub luff_deg: f64,
    #[serde(default)]
    pub telescope_m: f64,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CommandsSection {
    #[serde(default)]
    pub slew: Vec<[f64; 2]>,
    #[serde(default)]
    pub luff: Vec<[f64; 2]>,
    #[serde(default)]
    pub telescope: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepsSection {
    pub mechanics_step_s: Option<f64>,
    pub hydraulic_substeps: Option<usize>,
    pub solver_iterations: Option<usize>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordSection {
    /// Rate of the 3D transforms, in Hz of simulated time.
    #[serde(default = "default_transforms_hz")]
    pub transforms_hz: f64,
    /// Rate of the plots, in Hz of simulated time (min and max per interval); default:
    /// every plant step.
    pub plots_hz: Option<f64>,
    /// The plot groups to record, by path or prefix; default: all.
    pub groups: Option<Vec<String>>,
}

fn default_transforms_hz() -> f64 {
    50.0
}

impl Default for RecordSection {
    fn default() -> Self {
        RecordSection {
            transforms_hz: default_transforms_hz(),
            plots_hz: None,
            groups: None,
        }
    }
}

/// A scenario file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    #[serde(default)]
    pub description: String,
    pub duration_s: f64,
    pub dynamics: Backend,
    pub control: Control,
    pub vessel: VesselSection,
    #[serde(default)]
    pub initial: InitialSection,
    #[serde(default)]
    pub commands: CommandsSection,
    #[serde(default)]
    pub steps: StepsSection,
    #[serde(default)]
    pub record: RecordSection,
    #[serde(default)]
    pub operator: Vec<OperatorEntry>,
    #[serde(default)]
    pub plc: PlcSection,
    /// `[[faults]]`: read as tables, checked by [`crate::runtime::faults::from_tables`].
    #[serde(default)]
    pub faults: Vec<toml::Table>,
}

/// A checked scenario, in SI.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub duration_s: f64,
    pub backend: Backend,
    pub motion: MotionSource,
    pub initial: JointPositions,
    /// How the valves are driven.
    pub control: Control,
    /// `[commands]`: per axis, (time s, effort) points for the valve timeline.
    pub timeline: ValveTimeline,
    pub stepping: Stepping,
    /// The directional valves' bandwidth instead of `gangway.toml`'s, in Hz.
    pub valve_bandwidth_hz: Option<f64>,
    /// The operator at the panel (`[[operator]]`).
    pub operator: OperatorTimeline,
    /// The control system's parameters: `control.toml` with the scenario's `[plc]`.
    pub control_params: ControlParams,
    pub transforms_hz: f64,
    /// Which plots the recording holds, at what rate (`[record] plots_hz`, `groups`).
    pub plots: PlotOptions,
    /// Sea state name (or "calm", or the CSV path) for summaries.
    pub vessel_label: String,
    /// `[[faults]]`, checked.
    pub faults: Vec<Fault>,
}

/// The line (1-based) of the `n`-th (1-based) `header` line, for errors in arrays of tables.
fn nth_line(text: &str, header: &str, n: usize) -> usize {
    text.lines()
        .enumerate()
        .filter(|(_, l)| l.trim() == header)
        .nth(n.saturating_sub(1))
        .map_or(1, |(i, _)| i + 1)
}

/// The line (1-based) of `key` in `[table]` (or at the top for ""), for error messages.
fn line_of(text: &str, table: &str, key: &str) -> usize {
    let mut current = String::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('[') && !t.starts_with("[[") {
            current = t.trim_matches(|c| c == '[' || c == ']').trim().to_string();
            continue;
        }
        if current == table {
            if let Some(rest) = t.strip_prefix(key) {
                if rest.trim_start().starts_with('=') {
                    return i + 1;
                }
            }
        }
    }
    text.lines()
        .position(|l| l.trim() == format!("[{table}]"))
        .map_or(1, |i| i + 1)
}

/// How deep the tip's bumper starts inside the turbine at pose `q` and the vessel's pose at
/// t = 0, in m (≤ 0: clear of it).
pub fn initial_penetration(model: &Model, motion: &MotionSource, q: &JointPositions) -> f64 {
    let mech = &model.mechanism;
    let tip_link = mech
        .link_index(crate::model::TIP_LINK)
        .expect("checked at load");
    let tip = mech.link_poses(q)[tip_link].translation.vector;
    let vessel = motion.state(0.0);
    let tip_world = vessel.position_m + vessel.attitude * tip;
    let p = &model.params;
    let state = TurbineContact::new(&p.turbine, &p.contact).evaluate(
        &tip_world,
        &nalgebra::Vector3::zeros(),
        None,
    );
    -state.distance_m
}

impl Scenario {
    /// A shipped scenario by name, or a file by path.
    pub fn load(model: &Model, name_or_file: &str) -> Result<Scenario> {
        if let Some((name, text)) = EMBEDDED.iter().find(|(n, _)| *n == name_or_file) {
            return Self::parse(
                model,
                name,
                &format!("{SCENARIO_DIR}/{name}.toml (embedded)"),
                text,
                None,
            );
        }
        let path = Path::new(name_or_file);
        if !path.exists() && !name_or_file.ends_with(".toml") {
            return Err(Error::argument(
                "--scenario",
                name_or_file,
                format!(
                    "no such file or scenario; shipped: {}",
                    embedded_names().join(", ")
                ),
            ));
        }
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            file: file.clone(),
            source,
        })?;
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("scenario")
            .to_string();
        Self::parse(
            model,
            &name,
            &file,
            &text,
            path.parent().map(Path::to_path_buf),
        )
    }

    /// Parses and checks `text` (read from `file`); CSV paths resolve against `dir`.
    pub fn parse(
        model: &Model,
        name: &str,
        file: &str,
        text: &str,
        dir: Option<PathBuf>,
    ) -> Result<Scenario> {
        let f: ScenarioFile = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        let bad =
            |table: &str, key: &str, value: &dyn std::fmt::Display, reason: &str| Error::Syntax {
                file: file.to_string(),
                line: line_of(text, table, key),
                message: format!(
                    "{}{key} = {value}: {reason}",
                    if table.is_empty() {
                        String::new()
                    } else {
                        format!("{table}.")
                    }
                ),
            };
        if !(f.duration_s.is_finite() && f.duration_s > 0.0 && f.duration_s <= 86_400.0) {
            return Err(bad(
                "",
                "duration_s",
                &f.duration_s,
                "must be within (0, 86400] s",
            ));
        }
        for (key, v) in [
            ("heel_deg", f.vessel.heel_deg),
            ("trim_deg", f.vessel.trim_deg),
            ("heel_end_deg", f.vessel.heel_end_deg.unwrap_or(0.0)),
        ] {
            if !(v.is_finite() && v.abs() <= 45.0) {
                return Err(bad(
                    "vessel",
                    key,
                    &v,
                    "must be a finite angle within [-45, 45] degrees",
                ));
            }
        }
        let (heel, trim) = (
            f.vessel.heel_deg.to_radians(),
            f.vessel.trim_deg.to_radians(),
        );
        let given = [
            f.vessel.sea_state.is_some(),
            f.vessel.csv.is_some(),
            f.vessel.sea.is_some(),
        ];
        if given.iter().filter(|g| **g).count() != 1 {
            return Err(bad(
                "vessel",
                "sea_state",
                &"(one of sea_state, csv, sea)",
                "give exactly one of sea_state, csv and sea",
            ));
        }
        let (motion, label) = match (&f.vessel.sea_state, &f.vessel.csv) {
            _ if f.vessel.sea.is_some() => {
                let sea = f.vessel.sea.as_ref().expect("checked");
                let motion =
                    sea.motion(dir.as_deref(), heel, trim)
                        .map_err(|why| Error::Syntax {
                            file: file.to_string(),
                            line: line_of(text, "vessel", "sea"),
                            message: format!("vessel.sea.{why}"),
                        })?;
                (motion, sea.label())
            }
            (Some(_), Some(_)) | (None, None) => unreachable!("checked above"),
            (Some(s), None) if s == "calm" => (MotionSource::fixed(heel, trim), "calm".to_string()),
            (Some(s), None) => match model.params.sea_states.get(s) {
                Some(sea) => (MotionSource::sea_state(sea, heel, trim), s.clone()),
                None => {
                    let names: Vec<&str> =
                        model.params.sea_states.keys().map(String::as_str).collect();
                    return Err(bad(
                        "vessel",
                        "sea_state",
                        &format!("{s:?}"),
                        &format!("unknown; use calm, {}", names.join(", ")),
                    ));
                }
            },
            (None, Some(csv)) => {
                let path = dir.as_deref().unwrap_or(Path::new(".")).join(csv);
                (MotionSource::from_csv(&path)?, csv.clone())
            }
        };
        let motion = match (f.vessel.heel_end_deg, motion) {
            (Some(end), MotionSource::Sinusoids { offset, waves }) => MotionSource::HeelRamp {
                offset,
                waves,
                heel_rate_rad_s: (end.to_radians() - heel) / f.duration_s,
            },
            (Some(end), _) => {
                return Err(bad(
                    "vessel",
                    "heel_end_deg",
                    &end,
                    "a heel ramp needs a sea state, not a CSV",
                ))
            }
            (None, m) => m,
        };
        let i = f.initial;
        let initial = JointPositions::new(
            i.slew_deg.to_radians(),
            i.luff_deg.to_radians(),
            i.telescope_m,
        );
        for (k, (key, shown, per_si)) in [
            ("slew_deg", i.slew_deg, 180.0 / std::f64::consts::PI),
            ("luff_deg", i.luff_deg, 180.0 / std::f64::consts::PI),
            ("telescope_m", i.telescope_m, 1.0),
        ]
        .iter()
        .enumerate()
        {
            let j = model.mechanism.actuated_joint(k);
            let v = initial.as_vector()[k];
            if !v.is_finite() || v < j.lower - 1e-12 || v > j.upper + 1e-12 {
                return Err(bad(
                    "initial",
                    key,
                    shown,
                    &format!(
                        "must be within the {} joint's limits [{:.6}, {:.6}]",
                        j.name,
                        j.lower * per_si,
                        j.upper * per_si
                    ),
                ));
            }
        }
        let penetration_m = initial_penetration(model, &motion, &initial);
        if penetration_m > 0.0 {
            let key = if i.telescope_m > 0.0 {
                "telescope_m"
            } else {
                "luff_deg"
            };
            let shown = if i.telescope_m > 0.0 {
                i.telescope_m
            } else {
                i.luff_deg
            };
            return Err(bad("initial", key, &shown, &{
                let d = motion.sample(0.0).value;
                format!(
                        "the pose (slew {} deg, luff {} deg, telescope {} m) starts the tip {penetration_m:.3} m inside the turbine, with the vessel where {label} starts it (surge {:.2} m, sway {:.2} m, yaw {:.2} deg)",
                        i.slew_deg,
                        i.luff_deg,
                        i.telescope_m,
                        d[0],
                        d[1],
                        d[5].to_degrees()
                    )
            }));
        }
        let c = &f.commands;
        for (key, points) in [
            ("slew", &c.slew),
            ("luff", &c.luff),
            ("telescope", &c.telescope),
        ] {
            let mut last = f64::NEG_INFINITY;
            for [t, u] in points {
                if !(t.is_finite() && *t >= 0.0 && *t >= last) {
                    return Err(bad(
                        "commands",
                        key,
                        &format!("[{t}, {u}]"),
                        "times must be finite, non-negative and in order",
                    ));
                }
                if !(u.is_finite() && (-1.0..=1.0).contains(u)) {
                    return Err(bad(
                        "commands",
                        key,
                        &format!("[{t}, {u}]"),
                        "efforts must be within [-1, 1]",
                    ));
                }
                last = *t;
            }
        }
        let mut stepping = Stepping::from_params(&model.params);
        let s = f.steps;
        if let Some(dt) = s.mechanics_step_s {
            stepping.mechanics_step_s = dt;
        }
        if let Some(n) = s.hydraulic_substeps {
            stepping.hydraulic_substeps = n;
        }
        if let Some(n) = s.solver_iterations {
            stepping.solver_iterations = n;
        }
        if let Err((field, value, reason)) = stepping.check() {
            return Err(bad("steps", field, &value, &reason));
        }
        let hz = f.record.transforms_hz;
        if !(hz.is_finite() && (1.0..=1000.0).contains(&hz)) {
            return Err(bad(
                "record",
                "transforms_hz",
                &hz,
                "must be within [1, 1000] Hz",
            ));
        }
        let every_steps = match f.record.plots_hz {
            None => 1,
            Some(hz) => Scenario::plot_interval(hz, stepping.mechanics_step_s)
                .map_err(|reason| bad("record", "plots_hz", &hz, &reason))?,
        };
        if let Some(groups) = &f.record.groups {
            for g in groups {
                if !GROUP_PATHS.iter().any(|p| PlotOptions::matches(g, p)) {
                    return Err(bad(
                        "record",
                        "groups",
                        &g,
                        &format!("is no plot group (there are: {})", GROUP_PATHS.join(", ")),
                    ));
                }
            }
        }
        let plots = PlotOptions {
            every_steps,
            groups: f.record.groups.clone(),
        };
        let operator =
            OperatorTimeline::from_entries(&f.operator).map_err(|(n, message)| Error::Syntax {
                file: file.to_string(),
                line: nth_line(text, "[[operator]]", n),
                message: format!("operator entry {n}: {message}"),
            })?;
        let faults = crate::runtime::faults::from_tables(&f.faults, f.duration_s).map_err(
            |(n, message)| Error::Syntax {
                file: file.to_string(),
                line: nth_line(text, "[[faults]]", n),
                message: format!("faults entry {n}: {message}"),
            },
        )?;
        let mut control_params = model.control;
        let o = f.plc;
        if let Some(v) = o.pressure_feedback {
            control_params.pressure_feedback.enabled = v;
        }
        if let Some(v) = o.compensate_rotations {
            control_params.position.compensate_rotations = v;
        }
        if let Some(v) = o.sensor_delay_s {
            control_params.link.sensor_delay_s = v;
        }
        if let Some(v) = o.command_delay_s {
            control_params.link.command_delay_s = v;
        }
        if let Some(v) = o.jitter_s {
            control_params.link.jitter_s = v;
        }
        if let Some(v) = o.mru_rates {
            control_params.position.mru_rates = v;
        }
        control_params.validate(file)?;
        Ok(Scenario {
            name: name.to_string(),
            description: f.description,
            duration_s: f.duration_s,
            backend: f.dynamics,
            motion,
            initial,
            control: f.control,
            timeline: ValveTimeline {
                points: PerAxis::new(c.slew.clone(), c.luff.clone(), c.telescope.clone()),
            },
            stepping,
            valve_bandwidth_hz: None,
            operator,
            control_params,
            transforms_hz: hz,
            plots,
            vessel_label: label,
            faults,
        })
    }

    /// Replaces the vessel motion by a sea state of the model (or "calm") and/or sets the
    /// static heel (degrees), from the command line.
    pub fn override_vessel(
        &mut self,
        model: &Model,
        sea: Option<&str>,
        heel_deg: Option<f64>,
    ) -> Result<()> {
        if let Some(h) = heel_deg {
            if !(h.is_finite() && h.abs() <= 45.0) {
                return Err(Error::argument(
                    "--heel-deg",
                    h,
                    "must be a finite angle within [-45, 45]",
                ));
            }
        }
        // An irregular sea keeps its components under a new heel.
        if let (MotionSource::Irregular { offset, .. }, None, Some(h)) =
            (&mut self.motion, sea, heel_deg)
        {
            offset[crate::sim::vessel_motion::ROLL] = h.to_radians();
            return Ok(());
        }
        let current = match &self.motion {
            MotionSource::Sinusoids { offset, .. }
            | MotionSource::HeelRamp { offset, .. }
            | MotionSource::Irregular { offset, .. } => Some(*offset),
            MotionSource::TimeSeries(_) => None,
        };
        let mut offset = match (current, sea) {
            (Some(o), _) => o,
            (None, Some(_)) => [0.0; 6],
            (None, None) if heel_deg.is_some() => {
                return Err(Error::argument(
                    "--heel-deg",
                    heel_deg.unwrap_or_default(),
                    "cannot be combined with a CSV vessel motion",
                ))
            }
            (None, None) => return Ok(()),
        };
        if let Some(h) = heel_deg {
            offset[crate::sim::vessel_motion::ROLL] = h.to_radians();
        }
        let waves = match sea {
            Some("calm") => vec![],
            Some(name) => match model.params.sea_states.get(name) {
                Some(sea) => match MotionSource::sea_state(sea, 0.0, 0.0) {
                    MotionSource::Sinusoids { waves, .. } => waves,
                    _ => unreachable!(),
                },
                None => {
                    return Err(Error::argument(
                        "--sea",
                        name,
                        "unknown sea state; use calm, normal, severe or local",
                    ))
                }
            },
            None => match &self.motion {
                MotionSource::Sinusoids { waves, .. } | MotionSource::HeelRamp { waves, .. } => {
                    waves.clone()
                }
                MotionSource::TimeSeries(_) | MotionSource::Irregular { .. } => vec![],
            },
        };
        if let Some(name) = sea {
            self.vessel_label = name.to_string();
        }
        self.motion = match &self.motion {
            MotionSource::HeelRamp {
                heel_rate_rad_s, ..
            } if heel_deg.is_none() => MotionSource::HeelRamp {
                offset,
                waves,
                heel_rate_rad_s: *heel_rate_rad_s,
            },
            _ => MotionSource::Sinusoids { offset, waves },
        };
        Ok(())
    }

    /// A simulation of the scenario's start on `backend` (the scenario's own, or the other
    /// for a cross-check).
    pub fn simulation(&self, model: &Model, backend: Backend) -> Result<Simulation> {
        let changed;
        let model = match self.valve_bandwidth_hz {
            Some(hz) => {
                let mut m = model.clone();
                m.params.directional_valve.bandwidth_hz = hz;
                changed = m;
                &changed
            }
            None => model,
        };
        Simulation::new(
            model,
            backend,
            &self.initial,
            self.motion.clone(),
            self.stepping,
        )
    }

    /// The controller the scenario names (`control`).
    pub fn controller(&self, model: &Model) -> Result<Box<dyn Controller>> {
        Ok(match self.control {
            Control::Valves => Box::new(self.timeline.clone()),
            Control::Plc => Box::new(Plc::new(self.control_params, PlcDesign::from_model(model)?)),
        })
    }

    /// The scenario ready to run on `backend`: the simulation, its controller at its cycle
    /// (the valve timeline once a plant step, the PLC at `cycle_s`), the link, the
    /// encoders and the operator.
    pub fn runner(&self, model: &Model, backend: Backend) -> Result<Runner> {
        let sim = self.simulation(model, backend)?;
        let ticks = |field: &str, s: f64| -> Result<u64> {
            self.whole_ticks(s)
                .map_err(|reason| Error::invalid(&model.control_file, field, s, reason))
        };
        let c = &self.control_params;
        let runner = match self.control {
            Control::Valves => Runner::per_plant_step(sim, self.controller(model)?)?,
            Control::Plc => {
                let cycle = ticks("cycle_s", c.cycle_s)?.max(1);
                Runner::new(sim, self.controller(model)?, cycle)?.with_link(Link::new(
                    ticks("link.sensor_delay_s", c.link.sensor_delay_s)?,
                    ticks("link.command_delay_s", c.link.command_delay_s)?,
                    ticks("link.jitter_s", c.link.jitter_s)?,
                    c.link.seed,
                ))
            }
        };
        let watchdog = ticks("link.watchdog_s", c.link.watchdog_s)?;
        Ok(runner
            .with_operator(self.operator.clone())
            .with_sensors(Sensors::from_params(&c.encoders))
            .with_faults(FaultPlayer::new(&self.faults))
            .with_plant_alarms(PlantAlarms::new(model.params.plant_alarms))
            .with_watchdog(watchdog))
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
        let tick_s = self.stepping.hydraulic_step_s();
        let n = (s / tick_s).round();
        if (n * tick_s - s).abs() > 1e-9 * s.max(1.0) {
            return Err(format!(
                "must be a whole number of hydraulic steps ({tick_s} s)"
            ));
        }
        Ok(n as u64)
    }

    /// The tick at which the scenario ends.
    pub fn end_tick(&self) -> u64 {
        self.stepping.ticks(self.duration_s)
    }
}
