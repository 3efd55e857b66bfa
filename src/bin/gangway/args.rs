//! Argument groups shared by subcommands: a pose, scenario overrides, recording.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use gangway::scenario::Scenario;
use gangway::sim::plant::Backend;
use gangway::{Error, JointPositions, Model, Result};

/// Which mechanics, on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Dynamics {
    /// King, boom and telescope as a rapier multibody; feels the vessel's accelerations.
    Multibody,
    /// The spec's three 1-DOF models with hand-written inertias (appendix C.4).
    Equivalent,
}

impl From<Dynamics> for Backend {
    fn from(d: Dynamics) -> Backend {
        match d {
            Dynamics::Multibody => Backend::Multibody,
            Dynamics::Equivalent => Backend::Equivalent,
        }
    }
}

/// Where the PLC's vessel rates come from, on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MruRatesArg {
    /// The motion reference unit's rates, as it reports them.
    Measured,
    /// Its positions differentiated by the spec's differentiator for uncertain sample times.
    Differentiated,
}

/// A pose and the vessel's static attitude.
#[derive(Args)]
pub struct PoseArgs {
    /// Slew angle, in degrees.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    pub slew_deg: f64,
    /// Luff (boom) angle, positive = tip up, in degrees.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    pub luff_deg: f64,
    /// Telescope extension, in m.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    pub tele_m: f64,
    /// Vessel heel (roll, positive = starboard down), in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub heel_deg: f64,
    /// Vessel trim (pitch, positive = bow down), in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub trim_deg: f64,
}

impl PoseArgs {
    /// The pose and heel/trim in SI, checked against the URDF limits.
    pub fn checked(&self, model: &Model) -> Result<(JointPositions, f64, f64)> {
        let q = JointPositions::new(
            self.slew_deg.to_radians(),
            self.luff_deg.to_radians(),
            self.tele_m,
        );
        let deg = 180.0 / std::f64::consts::PI;
        model.mechanism.check_limits(
            &q,
            [("--slew-deg", deg), ("--luff-deg", deg), ("--tele-m", 1.0)],
        )?;
        for (name, v) in [("--heel-deg", self.heel_deg), ("--trim-deg", self.trim_deg)] {
            if !v.is_finite() || v.abs() > 45.0 {
                return Err(Error::argument(
                    name,
                    v,
                    "must be a finite angle within [-45, 45]",
                ));
            }
        }
        Ok((q, self.heel_deg.to_radians(), self.trim_deg.to_radians()))
    }
}

/// What may override a scenario's own settings.
#[derive(Args)]
pub struct ScenarioOverrides {
    /// Override the scenario's backend.
    #[arg(long, value_enum)]
    pub dynamics: Option<Dynamics>,
    /// Override the static heel, in degrees.
    #[arg(long, allow_hyphen_values = true)]
    pub heel_deg: Option<f64>,
    /// Override the vessel motion: calm, normal, severe or local.
    #[arg(long)]
    pub sea: Option<String>,
    /// Override the duration, in s.
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Override the directional valves' bandwidth (gangway.toml), in Hz.
    #[arg(long)]
    pub valve_bandwidth_hz: Option<f64>,
    /// Switch the PLC's pressure feedback on or off (control.toml).
    #[arg(long, value_parser = ["on", "off"])]
    pub pressure_feedback: Option<String>,
    /// Transport delay of the link each way (plant → PLC and PLC → plant), in ms.
    #[arg(long)]
    pub delay_ms: Option<f64>,
    /// Jitter of the link: each frame is late by a further uniform [0, J] ms.
    #[arg(long)]
    pub jitter_ms: Option<f64>,
    /// Where the PLC takes the vessel's rates from: the motion reference unit's own, or its
    /// positions differentiated (section 2.3.2).
    #[arg(long, value_enum)]
    pub mru_rates: Option<MruRatesArg>,
    /// Record the plots at this rate, keeping each interval's minimum and maximum, in Hz
    /// (default: the scenario's `[record] plots_hz`, or every plant step).
    #[arg(long)]
    pub plots_hz: Option<f64>,
}

impl ScenarioOverrides {
    /// Applies the overrides to `scenario`.
    pub fn apply(&self, model: &Model, scenario: &mut Scenario) -> Result<()> {
        if let Some(b) = self.dynamics {
            scenario.backend = b.into();
        }
        if self.sea.is_some() || self.heel_deg.is_some() {
            scenario.override_vessel(model, self.sea.as_deref(), self.heel_deg)?;
        }
        if let Some(d) = self.duration {
            if !(d.is_finite() && d > 0.0 && d <= 86_400.0) {
                return Err(Error::argument(
                    "--duration",
                    d,
                    "must be within (0, 86400] s",
                ));
            }
            scenario.duration_s = d;
        }
        if let Some(hz) = self.valve_bandwidth_hz {
            if !(hz.is_finite() && hz > 0.0 && hz <= 1000.0) {
                return Err(Error::argument(
                    "--valve-bandwidth-hz",
                    hz,
                    "must be within (0, 1000] Hz",
                ));
            }
            scenario.valve_bandwidth_hz = Some(hz);
        }
        if let Some(pf) = &self.pressure_feedback {
            scenario.control_params.pressure_feedback.enabled = pf == "on";
        }
        if let Some(ms) = self.delay_ms {
            if !(ms.is_finite() && (0.0..=1000.0).contains(&ms)) {
                return Err(Error::argument(
                    "--delay-ms",
                    ms,
                    "must be within [0, 1000] ms",
                ));
            }
            scenario.control_params.link.sensor_delay_s = ms * 1e-3;
            scenario.control_params.link.command_delay_s = ms * 1e-3;
        }
        if let Some(ms) = self.jitter_ms {
            if !(ms.is_finite() && (0.0..=1000.0).contains(&ms)) {
                return Err(Error::argument(
                    "--jitter-ms",
                    ms,
                    "must be within [0, 1000] ms",
                ));
            }
            scenario.control_params.link.jitter_s = ms * 1e-3;
        }
        if let Some(r) = self.mru_rates {
            scenario.control_params.position.mru_rates = match r {
                MruRatesArg::Measured => gangway::params::MruRates::Measured,
                MruRatesArg::Differentiated => gangway::params::MruRates::Differentiated,
            };
        }
        if let Some(hz) = self.plots_hz {
            scenario.plots.every_steps =
                Scenario::plot_interval(hz, scenario.stepping.mechanics_step_s)
                    .map_err(|reason| Error::argument("--plots-hz", hz, reason))?;
        }
        Ok(())
    }
}

/// What `run` and `hil` share: the scenario, its overrides, the recording and the summary.
#[derive(Args)]
pub struct ScenarioRunArgs {
    /// A shipped scenario or a scenario file (the help lists them).
    #[arg(long)]
    pub scenario: String,
    #[command(flatten)]
    pub overrides: ScenarioOverrides,
    #[command(flatten)]
    pub record: RecordArgs,
    /// Write the summary as JSON to this file.
    #[arg(long, value_name = "FILE")]
    pub summary: Option<PathBuf>,
}

impl ScenarioRunArgs {
    /// The scenario with the overrides applied.
    pub fn scenario(&self, model: &Model) -> Result<Scenario> {
        let mut scenario = Scenario::load(model, &self.scenario)?;
        self.overrides.apply(model, &mut scenario)?;
        Ok(scenario)
    }
}

/// Where a run's recording goes.
#[derive(Args)]
pub struct RecordArgs {
    /// Recording to write (default: <scenario>.rrd in the current folder).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Do not record.
    #[arg(long, conflicts_with = "out")]
    pub no_record: bool,
    /// Also stream to a rerun viewer started for this run.
    #[arg(long)]
    pub spawn: bool,
    /// Also stream to a running rerun viewer at this URL (rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, value_name = "URL", conflicts_with = "spawn")]
    pub connect: Option<String>,
}
