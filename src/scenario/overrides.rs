//! What a caller may change about a run, in one place: the duration, the backend, the sea,
//! the heel, the link's delay, the PLC's options, the valve bandwidth, and any value of the
//! scenario, of `gangway.toml` or of `control.toml`.
//!
//! An override is a TOML overlay: each entry sets (or removes) one key of one of the three
//! documents before it is checked, so an override is checked exactly like the file, and an
//! error names the override as the caller gave it (`--heel-deg = 90: …`).
//!
//! ```
//! use gangway::scenario::Overrides;
//! let mut o = Overrides::new();
//! o.duration_s(30.0).heel_deg(2.0).set("model.directional_valve.bandwidth_hz", 15.0.into());
//! assert_eq!(o.len(), 3);
//! ```

use std::borrow::Cow;

use crate::base::error::{Error, Result};
use crate::model::Model;
use crate::params::{ControlParams, MruRates, Params};
use crate::sim::plant::Backend;

/// Which document an entry changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layer {
    /// The scenario file.
    Scenario,
    /// `gangway.toml`, written `model.<table>.<key>`.
    Params,
    /// `control.toml`, written `control.<table>.<key>`.
    Control,
}

/// One change: `path` in `layer` set to `value` (None: removed).
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub layer: Layer,
    /// The key's path in its document (`["vessel", "heel_deg"]`).
    pub path: Vec<String>,
    pub value: Option<toml::Value>,
    /// Who asked, for errors: a command-line flag, or the key as the caller wrote it.
    pub origin: String,
    /// The value as the caller gave it (in the caller's unit), for errors.
    pub shown: String,
}

/// The changes to a run's scenario and model, applied in order (a later entry for the same
/// key wins).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    entries: Vec<Entry>,
    /// Where the last setter's entries start (for [`Overrides::named`]).
    mark: usize,
    /// The layout the run's model is placed by (`crate::model::layout`): a shipped one's
    /// name or a file. None: the model's own (the spec's).
    layout: Option<String>,
}

/// A TOML value as a caller reads it (strings without quotes).
fn shown(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(f) => f.to_string(),
        v => v.to_string(),
    }
}

impl Overrides {
    pub fn new() -> Overrides {
        Overrides::default()
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// The entries of one layer.
    pub fn layer(&self, layer: Layer) -> impl Iterator<Item = &Entry> {
        self.entries.iter().filter(move |e| e.layer == layer)
    }

    fn push(
        &mut self,
        layer: Layer,
        path: &str,
        value: Option<toml::Value>,
        origin: &str,
        shown: String,
    ) -> &mut Overrides {
        self.entries.push(Entry {
            layer,
            path: path.split('.').map(str::to_string).collect(),
            value,
            origin: origin.to_string(),
            shown,
        });
        self
    }

    /// Any value: `model.<table>.<key>` in `gangway.toml`, `control.<table>.<key>` in
    /// `control.toml`, anything else in the scenario (`vessel.heel_deg`, `plc.jitter_s`).
    pub fn set(&mut self, key: &str, value: toml::Value) -> &mut Overrides {
        let shown = shown(&value);
        self.set_as(key, value, key, shown)
    }

    /// [`Overrides::set`], with the origin and value errors name (a flag and its text).
    pub fn set_as(
        &mut self,
        key: &str,
        value: toml::Value,
        origin: &str,
        shown: String,
    ) -> &mut Overrides {
        self.begin();
        let (layer, path) = if let Some(p) = key.strip_prefix("model.") {
            (Layer::Params, p)
        } else if let Some(p) = key.strip_prefix("control.") {
            (Layer::Control, p)
        } else {
            (Layer::Scenario, key)
        };
        self.push(layer, path, Some(value), origin, shown)
    }

    /// `KEY=VALUE` as the command line's `--set` gives it; the value is TOML (a bare word
    /// is taken as a string).
    pub fn parse_assignment(&mut self, text: &str) -> Result<&mut Overrides> {
        let Some((key, value)) = text.split_once('=') else {
            return Err(Error::argument("--set", text, "must be KEY=VALUE"));
        };
        let key = key.trim();
        let ok_key = !key.is_empty()
            && key
                .split('.')
                .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'));
        if !ok_key {
            return Err(Error::argument(
                "--set",
                text,
                "the key must be a dotted path such as vessel.heel_deg or model.directional_valve.bandwidth_hz",
            ));
        }
        let raw = value.trim();
        let value = match toml::from_str::<toml::Table>(&format!("v = {raw}")) {
            Ok(mut t) => t.remove("v").expect("parsed"),
            Err(_)
                if raw
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_-".contains(c)) =>
            {
                toml::Value::String(raw.to_string())
            }
            Err(_) => {
                return Err(Error::argument(
                    format!("--set {key}"),
                    raw,
                    "is no TOML value",
                ))
            }
        };
        Ok(self.set_as(key, value, &format!("--set {key}"), raw.to_string()))
    }

    /// The entries from here on are one setter's (for [`Overrides::named`]).
    fn begin(&mut self) -> &mut Overrides {
        self.mark = self.entries.len();
        self
    }

    fn scenario(&mut self, path: &str, value: toml::Value, origin: &str) -> &mut Overrides {
        let s = shown(&value);
        self.push(Layer::Scenario, path, Some(value), origin, s)
    }

    /// The run's length, in s.
    pub fn duration_s(&mut self, s: f64) -> &mut Overrides {
        self.begin();
        self.scenario("duration_s", s.into(), "duration_s")
    }

    /// The mechanics.
    pub fn backend(&mut self, backend: Backend) -> &mut Overrides {
        self.begin();
        self.scenario("dynamics", backend.name().into(), "dynamics")
    }

    /// The vessel motion: a sea state of `gangway.toml` by name, or "calm".
    pub fn sea_state(&mut self, name: &str) -> &mut Overrides {
        self.begin();
        self.push(
            Layer::Scenario,
            "vessel.csv",
            None,
            "vessel.sea_state",
            name.into(),
        );
        self.push(
            Layer::Scenario,
            "vessel.sea",
            None,
            "vessel.sea_state",
            name.into(),
        );
        self.scenario("vessel.sea_state", name.into(), "vessel.sea_state")
    }

    /// The vessel motion: an irregular sea (the scenario's `[vessel.sea]` table).
    pub fn sea(&mut self, sea: toml::Table) -> &mut Overrides {
        self.begin();
        self.push(
            Layer::Scenario,
            "vessel.csv",
            None,
            "vessel.sea",
            String::new(),
        );
        self.push(
            Layer::Scenario,
            "vessel.sea_state",
            None,
            "vessel.sea",
            String::new(),
        );
        self.scenario("vessel.sea", sea.into(), "vessel.sea")
    }

    /// The static heel, in degrees.
    pub fn heel_deg(&mut self, deg: f64) -> &mut Overrides {
        self.begin();
        self.scenario("vessel.heel_deg", deg.into(), "vessel.heel_deg")
    }

    /// The link's transport delay each way (plant → PLC and PLC → plant), in s.
    pub fn delay_s(&mut self, s: f64) -> &mut Overrides {
        self.begin();
        self.scenario("plc.sensor_delay_s", s.into(), "plc.sensor_delay_s");
        self.scenario("plc.command_delay_s", s.into(), "plc.command_delay_s")
    }

    /// The link's jitter: each frame late by a further uniform [0, J], in s.
    pub fn jitter_s(&mut self, s: f64) -> &mut Overrides {
        self.begin();
        self.scenario("plc.jitter_s", s.into(), "plc.jitter_s")
    }

    /// Where the PLC takes the vessel's rates from.
    pub fn mru_rates(&mut self, rates: MruRates) -> &mut Overrides {
        self.begin();
        let name = match rates {
            MruRates::Measured => "measured",
            MruRates::Differentiated => "differentiated",
        };
        self.scenario("plc.mru_rates", name.into(), "plc.mru_rates")
    }

    /// The PLC's pressure feedback on or off.
    pub fn pressure_feedback(&mut self, on: bool) -> &mut Overrides {
        self.begin();
        self.scenario("plc.pressure_feedback", on.into(), "plc.pressure_feedback")
    }

    /// The directional valves' bandwidth (`gangway.toml`), in Hz.
    pub fn valve_bandwidth_hz(&mut self, hz: f64) -> &mut Overrides {
        self.begin();
        self.push(
            Layer::Params,
            "directional_valve.bandwidth_hz",
            Some(hz.into()),
            "model.directional_valve.bandwidth_hz",
            hz.to_string(),
        )
    }

    /// The plots' rate, in samples per second.
    pub fn plots_hz(&mut self, hz: f64) -> &mut Overrides {
        self.begin();
        self.scenario("record.plots_hz", hz.into(), "record.plots_hz")
    }

    /// The last entries added name `origin` and `shown` in errors (a command-line flag and
    /// the text it was given).
    pub fn named(&mut self, origin: &str, shown: impl std::fmt::Display) -> &mut Overrides {
        let shown = shown.to_string();
        for e in &mut self.entries[self.mark..] {
            e.origin = origin.to_string();
            e.shown = shown.clone();
        }
        self
    }

    /// The entry that set `path` in `layer` or a table above it (the last one wins).
    pub fn origin_of(&self, layer: Layer, path: &[&str]) -> Option<&Entry> {
        self.entries.iter().rev().find(|e| {
            e.layer == layer
                && e.value.is_some()
                && e.path.len() <= path.len()
                && e.path.iter().zip(path).all(|(a, b)| a == b)
        })
    }

    /// An error about `path` in `layer` as the override that set it, if one did.
    pub fn blame(&self, layer: Layer, path: &[&str], reason: &str) -> Option<Error> {
        self.origin_of(layer, path)
            .map(|e| Error::argument(e.origin.clone(), e.shown.clone(), reason))
    }

    /// An [`Error::Invalid`] of `layer`'s file as the override that set its field, if one
    /// did; any other error as it is.
    pub fn attribute(&self, layer: Layer, error: Error) -> Error {
        if let Error::Invalid { field, reason, .. } = &error {
            let path: Vec<&str> = field.split('.').collect();
            if let Some(e) = self.blame(layer, &path, reason) {
                return e;
            }
        }
        error
    }

    /// `table` (a document's top level) with `layer`'s entries applied, or the entry that
    /// does not fit it.
    pub fn apply(&self, layer: Layer, table: &mut toml::Table) -> Result<()> {
        for e in self.layer(layer) {
            let (last, parents) = e.path.split_last().expect("a path has a key");
            let mut t = &mut *table;
            for p in parents {
                let next = t
                    .entry(p.clone())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                t = match next {
                    toml::Value::Table(inner) => inner,
                    _ => {
                        return Err(Error::argument(
                            e.origin.clone(),
                            e.shown.clone(),
                            format!("{p} is no table"),
                        ))
                    }
                };
            }
            match &e.value {
                Some(v) => {
                    t.insert(last.clone(), v.clone());
                }
                None => {
                    t.remove(last);
                }
            }
        }
        Ok(())
    }

    /// Deserializes `table` with `layer`'s entries applied; a value that does not fit (a
    /// wrong type, an unknown key) is the error of the first entry that breaks it.
    pub fn overlay<T: serde::de::DeserializeOwned>(
        &self,
        layer: Layer,
        table: &toml::Table,
    ) -> Result<T> {
        let mut merged = table.clone();
        self.apply(layer, &mut merged)?;
        match merged.try_into::<T>() {
            Ok(v) => Ok(v),
            Err(full) => {
                // Which entry: add them one at a time.
                let mut t = table.clone();
                for e in self.layer(layer) {
                    let one = Overrides {
                        entries: vec![e.clone()],
                        ..Overrides::default()
                    };
                    one.apply(layer, &mut t)?;
                    if let Err(why) = t.clone().try_into::<T>() {
                        return Err(Error::argument(
                            e.origin.clone(),
                            e.shown.clone(),
                            why.message().trim().to_string(),
                        ));
                    }
                }
                Err(Error::argument(
                    "overrides",
                    "",
                    full.message().trim().to_string(),
                ))
            }
        }
    }

    /// `model` with the entries for `gangway.toml` and `control.toml` applied and checked
    /// as the files are (borrowed when there are none).
    pub fn model<'m>(&self, model: &'m Model) -> Result<Cow<'m, Model>> {
        let model = self.parameters(model)?;
        match &self.layout {
            None => Ok(model),
            Some(layout) => Ok(Cow::Owned(
                model.with_layout(&crate::model::layout::Layout::load(layout)?)?,
            )),
        }
    }

    /// The model placed by a layout: a shipped one (`walk-to-work`, `spec`) or a layout file.
    pub fn layout(&mut self, name_or_file: &str) -> &mut Overrides {
        self.layout = Some(name_or_file.to_string());
        self
    }

    /// The parameter layers applied to `model`.
    fn parameters<'m>(&self, model: &'m Model) -> Result<Cow<'m, Model>> {
        let has = |layer| self.layer(layer).next().is_some();
        if !has(Layer::Params) && !has(Layer::Control) {
            return Ok(Cow::Borrowed(model));
        }
        let table = |file: &str, text: &str| -> Result<toml::Table> {
            toml::from_str(text).map_err(|e| Error::toml(file, text, &e))
        };
        let params: Params = self.overlay(
            Layer::Params,
            &table(&model.params_file, model.params_text())?,
        )?;
        let control: ControlParams = self.overlay(
            Layer::Control,
            &table(&model.control_file, model.control_text())?,
        )?;
        let blamed = |e: Error| match &e {
            Error::Invalid { file, .. } if *file == model.control_file => {
                self.attribute(Layer::Control, e)
            }
            _ => self.attribute(Layer::Params, e),
        };
        model
            .with_params(params, control)
            .map(Cow::Owned)
            .map_err(blamed)
    }
}
