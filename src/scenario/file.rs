//! The scenario file as written: its sections, each as serde reads it.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::control::operator_timeline::OperatorEntry;
use crate::sim::plant::Backend;
use crate::sim::vessel_motion::MotionSource;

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
    /// Which control system runs (`control.toml`'s `controller`).
    pub controller: Option<crate::params::ControllerKind>,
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpectrumKind {
    Jonswap,
    PiersonMoskowitz,
}

/// `[vessel] sea = { spectrum = "jonswap", hs_m = 2.5, tp_s = 8.0, heading_deg = 150, seed = 1 }`:
/// an irregular sea (crate::sim::waves) through the vessel's RAOs (`raos`: "built-in", the
/// 88 m service operation vessel of `model/vessel/sov88.4`, or a WAMIT .4 file beside the scenario).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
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
    /// Its `[vessel] sea` table: what a scenario file would say (its inverse is the
    /// scenario's parser).
    pub fn to_table(&self) -> toml::Table {
        toml::Table::try_from(self).expect("a sea's fields are TOML values")
    }

    /// The vessel motion of this sea, or what is wrong: `field = value: why`.
    pub fn motion(
        &self,
        dir: Option<&Path>,
        heel_rad: f64,
        trim_rad: f64,
    ) -> std::result::Result<MotionSource, String> {
        use crate::scenario::fields::*;
        use crate::sim::waves::{Jonswap, Raos, WaveRecord};
        SEA_HS_M.check_named(self.hs_m)?;
        SEA_TP_S.check_named(self.tp_s)?;
        SEA_HEADING_DEG.check_named(self.heading_deg)?;
        SEA_COMPONENTS.check_named(self.components as f64)?;
        if let Some(g) = self.gamma {
            SEA_GAMMA.check_named(g)?;
        }
        if let Some(s) = self.spreading_s {
            SEA_SPREADING_S.check_named(s)?;
        }
        let gamma = match (self.spectrum, self.gamma) {
            (SpectrumKind::PiersonMoskowitz, None) => 1.0,
            (SpectrumKind::PiersonMoskowitz, Some(g)) => {
                return Err(format!("gamma = {g}: Pierson-Moskowitz has none (it is 1)"))
            }
            (SpectrumKind::Jonswap, Some(g)) => g,
            (SpectrumKind::Jonswap, None) => Jonswap::default_gamma(self.hs_m, self.tp_s),
        };
        let spectrum = Jonswap::new(self.hs_m, self.tp_s, gamma)?;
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

/// `[initial] pose = "layout"`: a named pose in place of the three joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InitialPose {
    /// The layout's working pose (`crate::Model::working_pose`): facing the turbine at the
    /// landing's height, the bumper `start_clearance_m` from it.
    Layout,
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    /// A named pose; slew_deg, luff_deg and telescope_m are then left out.
    pub pose: Option<InitialPose>,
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
