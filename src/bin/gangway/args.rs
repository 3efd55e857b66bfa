//! Argument groups shared by subcommands: a pose, scenario overrides, recording.

use std::borrow::Cow;
use std::path::PathBuf;

use clap::{Args, ValueEnum};

use gangway::scenario::{Overrides, Scenario};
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
    /// The pose and heel/trim in SI, checked against the URDF limits and the heel's range.
    pub fn checked(&self, model: &Model) -> Result<(JointPositions, f64, f64)> {
        gangway::studies::pose::AskedPose {
            slew_deg: self.slew_deg,
            luff_deg: self.luff_deg,
            telescope_m: self.tele_m,
            heel_deg: self.heel_deg,
            trim_deg: self.trim_deg,
        }
        .checked(
            model,
            [
                "--slew-deg",
                "--luff-deg",
                "--tele-m",
                "--heel-deg",
                "--trim-deg",
            ],
        )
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
    /// Set any value: `KEY=VALUE` with KEY a scenario key (`vessel.trim_deg`,
    /// `plc.jitter_s`), `model.<table>.<key>` of gangway.toml or `control.<table>.<key>` of
    /// control.toml, and VALUE in TOML (SI units, as in the files); repeatable.
    #[arg(long, value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl ScenarioOverrides {
    /// The overrides, as the library applies them (each checked as its file's value is,
    /// and named by its flag in errors).
    pub fn overrides(&self) -> Result<Overrides> {
        let mut o = Overrides::new();
        if let Some(b) = self.dynamics {
            o.backend(b.into())
                .named("--dynamics", Backend::from(b).name());
        }
        if let Some(sea) = &self.sea {
            o.sea_state(sea).named("--sea", sea);
        }
        if let Some(h) = self.heel_deg {
            o.heel_deg(h).named("--heel-deg", h);
        }
        if let Some(d) = self.duration {
            o.duration_s(d).named("--duration", d);
        }
        if let Some(hz) = self.valve_bandwidth_hz {
            o.valve_bandwidth_hz(hz).named("--valve-bandwidth-hz", hz);
        }
        if let Some(pf) = &self.pressure_feedback {
            o.pressure_feedback(pf == "on")
                .named("--pressure-feedback", pf);
        }
        // The link's times in ms at this edge, checked in their unit here.
        for (flag, ms) in [
            ("--delay-ms", self.delay_ms),
            ("--jitter-ms", self.jitter_ms),
        ] {
            if let Some(ms) = ms {
                if !(ms.is_finite() && (0.0..=1000.0).contains(&ms)) {
                    return Err(Error::argument(flag, ms, "must be within [0, 1000] ms"));
                }
            }
        }
        if let Some(ms) = self.delay_ms {
            o.delay_s(ms * 1e-3).named("--delay-ms", ms);
        }
        if let Some(ms) = self.jitter_ms {
            o.jitter_s(ms * 1e-3).named("--jitter-ms", ms);
        }
        if let Some(r) = self.mru_rates {
            let (rates, name) = match r {
                MruRatesArg::Measured => (gangway::params::MruRates::Measured, "measured"),
                MruRatesArg::Differentiated => {
                    (gangway::params::MruRates::Differentiated, "differentiated")
                }
            };
            o.mru_rates(rates).named("--mru-rates", name);
        }
        if let Some(hz) = self.plots_hz {
            o.plots_hz(hz).named("--plots-hz", hz);
        }
        for assignment in &self.set {
            o.parse_assignment(assignment)?;
        }
        Ok(o)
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
    /// The model and the scenario with the overrides applied.
    pub fn setup<'m>(&self, model: &'m Model) -> Result<(Cow<'m, Model>, Scenario)> {
        self.overrides.setup(model, &self.scenario, None)
    }

    /// The same with the model placed by `layout` (a shipped one's name or a file).
    pub fn setup_in<'m>(
        &self,
        model: &'m Model,
        layout: Option<&str>,
    ) -> Result<(Cow<'m, Model>, Scenario)> {
        self.overrides.setup(model, &self.scenario, layout)
    }
}

impl ScenarioOverrides {
    /// The model and the scenario `name_or_file` with these overrides applied, the model
    /// placed by `layout` if one is given.
    pub fn setup<'m>(
        &self,
        model: &'m Model,
        name_or_file: &str,
        layout: Option<&str>,
    ) -> Result<(Cow<'m, Model>, Scenario)> {
        let mut overrides = self.overrides()?;
        if let Some(layout) = layout {
            overrides.layout(layout);
        }
        let model = overrides.model(model)?;
        let scenario = Scenario::load_with(&model, name_or_file, &overrides)?;
        Ok((model, scenario))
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
    /// How the file is encoded: `auto` is lz4, except for an unpaced run on the equivalent
    /// backend, which is written uncompressed (about twice the size) so that the writer keeps
    /// pace with it.
    #[arg(long, value_enum, default_value_t = CompressionArg::Auto)]
    pub compression: CompressionArg,
}

/// The recording file's encoding, on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CompressionArg {
    /// lz4 where the writer keeps pace with it, uncompressed where it would not.
    Auto,
    /// lz4, as rerun's own file sink (about half the size).
    Lz4,
    /// Uncompressed.
    Off,
}
