//! A scenario file checked into a [`Scenario`]: section by section, each value against its
//! range, with the file's line (or the override that set it) in every error.

use std::path::{Path, PathBuf};

use crate::base::axis::PerAxis;
use crate::base::error::{Error, Result};
use crate::base::field::Field;
use crate::control::{OperatorTimeline, ValveTimeline};
use crate::model::Model;
use crate::params::ControlParams;
use crate::scenario::fields;
use crate::scenario::file::ScenarioFile;
use crate::scenario::overrides::{Layer, Overrides};
use crate::scenario::plot_groups::{PlotOptions, GROUP_PATHS};
use crate::scenario::Scenario;
use crate::sim::simulation::Stepping;
use crate::sim::vessel_motion::MotionSource;

/// The line (1-based) of byte `offset` in `text`.
fn line_at(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Where `path` (table names, then a key or an array's 0-based index) is in `text`, by the
/// TOML parser's spans: the deepest part of it the file has (a missing key: its table).
/// `text` parsed before, so the parse does not fail; if it did, line 1.
fn line_of_path(text: &str, path: &[Part]) -> usize {
    use toml::de::{DeTable, DeValue};
    let Ok(doc) = DeTable::parse(text) else {
        return 1;
    };
    let mut offset = 0;
    // Where the path has got to: the document, then each value it names.
    let mut value: Option<&DeValue> = None;
    for part in path {
        let next = match (part, value) {
            (Part::Key(k), None) => doc.get_ref().get(*k),
            (Part::Key(k), Some(DeValue::Table(t))) => t.get(*k),
            (Part::Index(i), Some(DeValue::Array(a))) => a.get(*i),
            _ => None,
        };
        let Some(next) = next else {
            break;
        };
        offset = next.span().start;
        value = Some(next.get_ref());
    }
    line_at(text, offset)
}

/// One step of a path into a TOML document.
enum Part<'a> {
    Key(&'a str),
    Index(usize),
}

/// The line (1-based) of `key` in `[table]` (or at the top for ""), for error messages.
fn line_of(text: &str, table: &str, key: &str) -> usize {
    let mut path: Vec<Part> = table
        .split('.')
        .filter(|t| !t.is_empty())
        .map(Part::Key)
        .collect();
    path.push(Part::Key(key));
    line_of_path(text, &path)
}

/// The line (1-based) of the `n`-th (1-based) entry of the array of tables `[[key]]`.
fn nth_line(text: &str, key: &str, n: usize) -> usize {
    line_of_path(text, &[Part::Key(key), Part::Index(n.saturating_sub(1))])
}

/// Where the text being checked came from, for its errors: the file, its text (for line
/// numbers), the folder its CSVs resolve against and the overrides laid over it.
pub(super) struct Source<'a> {
    pub model: &'a Model,
    file: &'a str,
    text: &'a str,
    dir: Option<&'a Path>,
    overrides: &'a Overrides,
}

impl Source<'_> {
    /// `[table] key = value` is wrong for `reason`: the override's error if one set it, or
    /// the file's line.
    pub(super) fn bad(
        &self,
        table: &str,
        key: &str,
        value: &dyn std::fmt::Display,
        reason: &str,
    ) -> Error {
        let path: Vec<&str> = [table, key].into_iter().filter(|p| !p.is_empty()).collect();
        if let Some(e) = self.overrides.blame(Layer::Scenario, &path, reason) {
            return e;
        }
        Error::Syntax {
            file: self.file.to_string(),
            line: line_of(self.text, table, key),
            message: format!(
                "{}{key} = {value}: {reason}",
                if table.is_empty() {
                    String::new()
                } else {
                    format!("{table}.")
                }
            ),
        }
    }

    /// `v` of `field` checked against the field's declared bounds.
    pub(super) fn check(&self, field: &Field, v: f64) -> Result<()> {
        field
            .check(v)
            .map_err(|why| self.bad(field.table, field.name, &v, &why))
    }

    /// The duration and `[vessel]`: the vessel's motion and its label.
    fn vessel(&self, f: &ScenarioFile) -> Result<(MotionSource, String)> {
        self.check(&fields::DURATION_S, f.duration_s)?;
        self.check(&fields::VESSEL_HEEL_DEG, f.vessel.heel_deg)?;
        self.check(&fields::VESSEL_TRIM_DEG, f.vessel.trim_deg)?;
        if let Some(end) = f.vessel.heel_end_deg {
            self.check(&fields::VESSEL_HEEL_END_DEG, end)?;
        }
        if f.vessel.csv.is_some() {
            // A time series carries its own roll and pitch: a static attitude on top of it
            // would be silently ignored.
            for (key, v) in [
                ("heel_deg", f.vessel.heel_deg),
                ("trim_deg", f.vessel.trim_deg),
            ] {
                if v != 0.0 {
                    return Err(self.bad(
                        "vessel",
                        key,
                        &v,
                        "cannot be combined with a CSV vessel motion (its roll and pitch columns are the attitude)",
                    ));
                }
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
            return Err(self.bad(
                "vessel",
                "sea_state",
                &"(one of sea_state, csv, sea)",
                "give exactly one of sea_state, csv and sea",
            ));
        }
        let (motion, label) = match (&f.vessel.sea_state, &f.vessel.csv) {
            _ if f.vessel.sea.is_some() => {
                let sea = f.vessel.sea.as_ref().expect("checked");
                let motion = sea
                    .motion(self.dir, heel, trim)
                    .map_err(|why| Error::Syntax {
                        file: self.file.to_string(),
                        line: line_of(self.text, "vessel", "sea"),
                        message: format!("vessel.sea.{why}"),
                    })?;
                (motion, sea.label())
            }
            (Some(_), Some(_)) | (None, None) => unreachable!("checked above"),
            (Some(s), None) if s == "calm" => (MotionSource::fixed(heel, trim), "calm".to_string()),
            (Some(s), None) => match self.model.params.sea_states.get(s) {
                Some(sea) => (MotionSource::sea_state(sea, heel, trim), s.clone()),
                None => {
                    let names: Vec<&str> = self
                        .model
                        .params
                        .sea_states
                        .keys()
                        .map(String::as_str)
                        .collect();
                    return Err(self.bad(
                        "vessel",
                        "sea_state",
                        &format!("{s:?}"),
                        &format!("unknown; use calm, {}", names.join(", ")),
                    ));
                }
            },
            (None, Some(csv)) => {
                let path = self.dir.unwrap_or(Path::new(".")).join(csv);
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
                return Err(self.bad(
                    "vessel",
                    "heel_end_deg",
                    &end,
                    "a heel ramp needs a sea state, not a CSV",
                ))
            }
            (None, m) => m,
        };
        Ok((motion, label))
    }

    /// `[commands]`: times in order, efforts within their declared bounds.
    fn commands(&self, c: &crate::scenario::file::CommandsSection) -> Result<()> {
        for (field, points) in [
            (&fields::COMMANDS_SLEW, &c.slew),
            (&fields::COMMANDS_LUFF, &c.luff),
            (&fields::COMMANDS_TELESCOPE, &c.telescope),
        ] {
            let key = field.name;
            let mut last = f64::NEG_INFINITY;
            for [t, u] in points {
                if !(t.is_finite() && *t >= 0.0 && *t >= last) {
                    return Err(self.bad(
                        "commands",
                        key,
                        &format!("[{t}, {u}]"),
                        "times must be finite, non-negative and in order",
                    ));
                }
                if let Err(why) = field.check(*u) {
                    return Err(self.bad(
                        "commands",
                        key,
                        &format!("[{t}, {u}]"),
                        &format!("efforts {why}"),
                    ));
                }
                last = *t;
            }
        }
        Ok(())
    }

    /// `[steps]` over `gangway.toml`'s `[simulation]`.
    fn stepping(&self, f: &ScenarioFile) -> Result<Stepping> {
        let mut stepping = Stepping::from_params(&self.model.params);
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
            return Err(self.bad("steps", field, &value, &reason));
        }
        Ok(stepping)
    }

    /// `[record]`: the 3D frames' rate and the plots' groups and rate.
    fn record(&self, f: &ScenarioFile, stepping: &Stepping) -> Result<(f64, PlotOptions)> {
        let hz = f.record.transforms_hz;
        self.check(&fields::RECORD_TRANSFORMS_HZ, hz)?;
        let every_steps = match f.record.plots_hz {
            None => 1,
            Some(hz) => Scenario::plot_interval(hz, stepping.mechanics_step_s)
                .map_err(|reason| self.bad("record", "plots_hz", &hz, &reason))?,
        };
        if let Some(groups) = &f.record.groups {
            for g in groups {
                if !GROUP_PATHS.iter().any(|p| PlotOptions::matches(g, p)) {
                    return Err(self.bad(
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
        Ok((hz, plots))
    }

    /// `[plc]` over `control.toml`, checked by its ranges.
    fn control_params(&self, f: &ScenarioFile) -> Result<ControlParams> {
        let mut control_params = self.model.control;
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
        if let Some(v) = o.controller {
            control_params.controller = v;
        }
        control_params.validate(self.file).map_err(|e| match &e {
            // The link's values come from [plc] here (the file's or an override).
            Error::Invalid {
                field,
                value,
                reason,
                ..
            } if [
                "link.sensor_delay_s",
                "link.command_delay_s",
                "link.jitter_s",
            ]
            .contains(&field.as_str()) =>
            {
                self.bad("plc", field.trim_start_matches("link."), value, reason)
            }
            _ => e,
        })?;
        Ok(control_params)
    }
}

impl Scenario {
    /// Parses and checks `text` (read from `file`) with `overrides`' scenario entries laid
    /// over it, section by section; CSV paths resolve against `dir`. An overridden value is
    /// checked as the file's are, and its error names the override.
    pub fn parse_with(
        model: &Model,
        name: &str,
        file: &str,
        text: &str,
        dir: Option<PathBuf>,
        overrides: &Overrides,
    ) -> Result<Scenario> {
        let own: ScenarioFile = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        let own_duration_s = own.duration_s;
        let f: ScenarioFile = if overrides.layer(Layer::Scenario).next().is_none() {
            own
        } else {
            let table: toml::Table =
                toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
            overrides.overlay(Layer::Scenario, &table)?
        };
        let src = Source {
            model,
            file,
            text,
            dir: dir.as_deref(),
            overrides,
        };
        let (motion, label) = src.vessel(&f)?;
        let initial = src.initial(&f, &motion, &label)?;
        let c = &f.commands;
        src.commands(c)?;
        let stepping = src.stepping(&f)?;
        let (hz, plots) = src.record(&f, &stepping)?;
        let operator =
            OperatorTimeline::from_entries(&f.operator).map_err(|(n, message)| Error::Syntax {
                file: file.to_string(),
                line: nth_line(text, "operator", n),
                message: format!("operator entry {n}: {message}"),
            })?;
        // A run shortened by an override ends before its later faults.
        let fault_window_s = f.duration_s.max(own_duration_s);
        let faults = crate::runtime::faults::from_tables(&f.faults, fault_window_s).map_err(
            |(n, message)| Error::Syntax {
                file: file.to_string(),
                line: nth_line(text, "faults", n),
                message: format!("faults entry {n}: {message}"),
            },
        )?;
        let control_params = src.control_params(&f)?;
        Ok(Scenario {
            name: name.to_string(),
            description: f.description,
            duration_s: f.duration_s,
            backend: f.dynamics,
            motion,
            initial,
            control: f.control,
            timeline: ValveTimeline::new(
                PerAxis::new(c.slew.clone(), c.luff.clone(), c.telescope.clone()),
                stepping.mechanics_step_s,
            ),
            stepping,
            operator,
            control_params,
            transforms_hz: hz,
            plots,
            vessel_label: label,
            faults,
        })
    }
}
