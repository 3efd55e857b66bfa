//! Python values to the library's and back: overrides, backends, operator buttons, and the
//! per-step rows of a run's signals.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use gangway::control::CommandFrame;
use gangway::runtime::runner::{Flow, Sink};
use gangway::scenario::Overrides;
use gangway::sim::simulation::Outputs;

use crate::Error;

/// A Python value as TOML: bool, int, float, str, a list or tuple, a dict of them.
fn toml_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
        return items
            .iter()
            .map(|item| toml_value(key, item))
            .collect::<PyResult<Vec<_>>>()
            .map(toml::Value::Array);
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, item) in d.iter() {
            let k: String = k.extract()?;
            t.insert(k.clone(), toml_value(&format!("{key}.{k}"), &item)?);
        }
        return Ok(toml::Value::Table(t));
    }
    Err(Error::new_err(format!(
        "{key} = {}: is no value a file can hold (a bool, a number, a string, a list or a dict)",
        v.repr().map(|r| r.to_string()).unwrap_or_default()
    )))
}

/// The overrides of `d`: each key as `--set` takes it (`vessel.heel_deg`,
/// `model.turbine.radius_m`, `control.link.jitter_s`, a top-level `duration_s`), the value
/// in the files' units; `sea` takes a sea state's name or an irregular sea's table, as
/// `--sea` and `[vessel] sea` do.
pub fn overrides(d: Option<&Bound<'_, PyDict>>) -> PyResult<Overrides> {
    let mut o = Overrides::new();
    let Some(d) = d else {
        return Ok(o);
    };
    for (k, v) in d.iter() {
        let key: String = k
            .extract()
            .map_err(|_| Error::new_err("an override's key must be a string"))?;
        let value = toml_value(&key, &v)?;
        match (key.as_str(), value) {
            ("sea", toml::Value::String(name)) => {
                o.sea_state(&name);
            }
            ("sea", toml::Value::Table(sea)) => {
                o.sea(sea);
            }
            (_, value) => {
                o.set(&key, value);
            }
        }
    }
    Ok(o)
}

/// `multibody` or `equivalent`.
pub fn backend(name: &str) -> PyResult<gangway::sim::plant::Backend> {
    use gangway::sim::plant::Backend;
    match name {
        "multibody" => Ok(Backend::Multibody),
        "equivalent" => Ok(Backend::Equivalent),
        other => Err(Error::new_err(format!(
            "backend = {other:?}: use multibody or equivalent"
        ))),
    }
}

/// The operator's buttons by name, as a bit word (the scenario file's own reading).
pub fn buttons(names: &[String]) -> PyResult<u32> {
    gangway::control::operator_timeline::button_word(names).map_err(Error::new_err)
}

/// A run's signals, one row per plant step: the recording's plot signals (group/series, in
/// plot units), the control system's when it is the PLC.
pub struct Rows {
    keep: bool,
    control: Option<CommandFrame>,
    pub names: Vec<String>,
    pub values: Vec<f64>,
}

impl Rows {
    /// `controlled`: the run's controller is the PLC, whose signals get columns from the
    /// first row (NaN until it has run).
    pub fn new(keep: bool, controlled: bool) -> Rows {
        Rows {
            keep,
            control: controlled.then(CommandFrame::default),
            names: Vec::new(),
            values: Vec::new(),
        }
    }

    fn row(&mut self, out: &Outputs) {
        if !self.keep {
            return;
        }
        let control = self.control.as_ref();
        if self.names.is_empty() {
            self.names.push("sim_time_s".into());
            gangway::runtime::signals::for_each(out, control, |name, _| {
                self.names
                    .push(format!("{}/{}", name.group(), name.series()));
            });
        }
        self.values.push(out.time_s);
        let values = &mut self.values;
        gangway::runtime::signals::for_each(out, control, |_, v| values.push(v));
    }
}

impl Sink for Rows {
    fn start(&mut self, out: &Outputs) -> gangway::Result<()> {
        self.row(out);
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        self.row(out);
        Ok(Flow::Continue)
    }

    fn observe_control(
        &mut self,
        commands: &CommandFrame,
        _: &[gangway::control::ModeEvent],
    ) -> gangway::Result<()> {
        if let Some(c) = &mut self.control {
            *c = *commands;
        }
        Ok(())
    }
}
