//! `gangway._native`: the twin for Python, on the library's rig and stepping API (not the
//! command line). The pure-Python package `gangway` (`py/gangway/`) wraps it: its result
//! types, pandas, the Gymnasium environment. Every call that runs the simulation releases
//! the GIL; every error is a `gangway.Error` (a `ValueError`) carrying the one line the
//! command line prints; no panic crosses into Python (a panic in the library is caught and
//! raised as an error).

mod convert;
mod residual;
mod simulation;

use std::sync::atomic::AtomicBool;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use gangway::scenario::{Overrides, Scenario as Checked};
use gangway::studies::pose::AskedPose;
use gangway::Model;

pyo3::create_exception!(
    gangway,
    Error,
    PyValueError,
    "A bad input, or a run that cannot go on: the one line the command line prints."
);

/// A library error as Python's.
pub(crate) fn py_err(e: gangway::Error) -> PyErr {
    Error::new_err(e.to_string())
}

/// `f` with the GIL released and a panic turned into an error.
pub(crate) fn without_gil<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> gangway::Result<T> + Send,
) -> PyResult<T> {
    py.detach(|| std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)))
        .map_err(|panic| {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Error::new_err(format!("internal error (please report it): {what}"))
        })?
        .map_err(py_err)
}

/// The embedded scenarios' names, as `gangway run --help` lists them.
#[pyfunction]
fn scenarios() -> Vec<&'static str> {
    gangway::scenario::embedded_names()
}

/// A scenario checked with its overrides, and the model they change: what a run starts from.
#[pyclass(frozen, module = "gangway._native")]
pub struct Scenario {
    pub(crate) model: Model,
    pub(crate) scenario: Checked,
}

#[pymethods]
impl Scenario {
    /// `Scenario(name_or_path, overrides, model_dir=None)`: a shipped scenario by name or a
    /// scenario file by path; `overrides` maps keys as `--set` takes them
    /// (`vessel.heel_deg`, `model.turbine.radius_m`, `control.link.jitter_s`) to values in
    /// the files' units. Checked exactly as the files are.
    /// `layout`: a shipped layout's name (`spec`, `walk-to-work`) or a layout file, in
    /// place of the spec's.
    #[new]
    #[pyo3(signature = (name_or_path, overrides=None, layout=None, model_dir=None))]
    fn new(
        py: Python<'_>,
        name_or_path: &str,
        overrides: Option<&Bound<'_, PyDict>>,
        layout: Option<&str>,
        model_dir: Option<std::path::PathBuf>,
    ) -> PyResult<Scenario> {
        let mut o = convert::overrides(overrides)?;
        if let Some(layout) = layout {
            o.layout(layout);
        }
        let name = name_or_path.to_string();
        without_gil(py, move || {
            build(Source::Named(&name), &o, model_dir.as_deref())
        })
    }

    /// The operability study's case template (`mode`: `amc` or `bumper`, embedded as
    /// `model/operability/<mode>.toml`) in `layout` (default the study's, walk-to-work),
    /// with `overrides` (its sea: `vessel.sea` as a dict, its duration).
    #[staticmethod]
    #[pyo3(signature = (mode="amc", overrides=None, layout="walk-to-work", model_dir=None))]
    fn operability_case(
        py: Python<'_>,
        mode: &str,
        overrides: Option<&Bound<'_, PyDict>>,
        layout: &str,
        model_dir: Option<std::path::PathBuf>,
    ) -> PyResult<Scenario> {
        use gangway::studies::operability::CaseMode;
        let mode = match mode {
            "amc" => CaseMode::Amc,
            "bumper" => CaseMode::Bumper,
            other => {
                return Err(Error::new_err(format!(
                    "mode = {other:?}: use amc or bumper"
                )))
            }
        };
        let mut o = convert::overrides(overrides)?;
        o.layout(layout);
        without_gil(py, move || {
            build(Source::Text(mode.template()), &o, model_dir.as_deref())
        })
    }

    /// Its name.
    #[getter]
    fn name(&self) -> &str {
        self.scenario.name()
    }

    #[getter]
    fn description(&self) -> &str {
        self.scenario.description()
    }

    /// Its duration, in s (as overridden).
    #[getter]
    fn duration_s(&self) -> f64 {
        self.scenario.duration_s()
    }

    /// `multibody` or `equivalent`.
    #[getter]
    fn backend(&self) -> &'static str {
        self.scenario.backend().name()
    }

    /// `valves` or `plc`.
    #[getter]
    fn control(&self) -> &'static str {
        match self.scenario.control() {
            gangway::scenario::Control::Valves => "valves",
            gangway::scenario::Control::Plc => "plc",
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, {} s, {}, {})",
            self.name(),
            self.duration_s(),
            self.backend(),
            self.control()
        )
    }
}

/// Where a scenario comes from: a shipped name or a file, or a file's name and text.
enum Source<'a> {
    Named(&'a str),
    Text((&'static str, &'static str)),
}

/// The model (embedded, or `model_dir`'s files), the overrides laid over it, the scenario.
fn build(
    source: Source<'_>,
    o: &Overrides,
    model_dir: Option<&std::path::Path>,
) -> gangway::Result<Scenario> {
    let base = model_of(model_dir)?;
    let model = o.model(&base)?.into_owned();
    let scenario = match source {
        Source::Named(name) => Checked::load_named(&model, name, o, "scenario")?,
        Source::Text((file, text)) => {
            let name = file.trim_end_matches(" (embedded)");
            Checked::parse_with(&model, name, file, text, None, o)?
        }
    };
    Ok(Scenario { model, scenario })
}

/// `run(scenario, signals=True)`: the scenario to its end under its own controller, as
/// `gangway run` (unrecorded). Returns the summary as JSON text (the CLI's `--summary`),
/// the signals' names and their values, row-major, one row per plant step.
#[pyfunction]
#[pyo3(signature = (scenario, signals=true))]
fn run(
    py: Python<'_>,
    scenario: &Scenario,
    signals: bool,
) -> PyResult<(String, Vec<String>, Vec<f64>)> {
    let (summary, rows) = without_gil(py, || {
        let controlled = scenario.scenario.control() == gangway::scenario::Control::Plc;
        let mut rows = convert::Rows::new(signals, controlled);
        let stop = AtomicBool::new(false);
        let summary = gangway::studies::run::run(
            &scenario.model,
            &scenario.scenario,
            gangway::studies::run::RunOptions {
                realtime: false,
                sinks: vec![&mut rows],
                stop: &stop,
                controller: None,
            },
        )?;
        Ok((summary, rows))
    })?;
    let json = serde_json::to_string(&summary)
        .map_err(|e| Error::new_err(format!("the summary as JSON: {e}")))?;
    Ok((json, rows.names, rows.values))
}

/// A report of the CLI's as JSON text.
fn json<T: serde::Serialize>(value: &T) -> PyResult<String> {
    serde_json::to_string(value).map_err(|e| Error::new_err(format!("the report as JSON: {e}")))
}

/// The model (embedded, or `model_dir`'s) and the pose asked (slew and luff in degrees,
/// the telescope in m, heel and trim in degrees), checked against its joint limits and the
/// heel's range, in SI.
fn at_pose(
    model_dir: Option<&std::path::Path>,
    [slew_deg, luff_deg, telescope_m, heel_deg, trim_deg]: [f64; 5],
) -> gangway::Result<(Model, gangway::JointPositions, f64, f64)> {
    let model = model_of(model_dir)?;
    let pose = AskedPose {
        slew_deg,
        luff_deg,
        telescope_m,
        heel_deg,
        trim_deg,
    };
    let names = [
        "slew_deg",
        "luff_deg",
        "telescope_m",
        "heel_deg",
        "trim_deg",
    ];
    let (q, heel, trim) = pose.checked(&model, names)?;
    Ok((model, q, heel, trim))
}

fn model_of(model_dir: Option<&std::path::Path>) -> gangway::Result<Model> {
    match model_dir {
        None => Model::embedded(),
        Some(dir) => Model::load_dir(dir),
    }
}

/// `gangway inertia --json` at a pose: the joint-space mass matrix and gravity load beside
/// the spec's hand model.
#[pyfunction]
#[pyo3(signature = (slew_deg=0.0, luff_deg=0.0, telescope_m=0.0, heel_deg=0.0, trim_deg=0.0, model_dir=None))]
fn inertia(
    py: Python<'_>,
    slew_deg: f64,
    luff_deg: f64,
    telescope_m: f64,
    heel_deg: f64,
    trim_deg: f64,
    model_dir: Option<std::path::PathBuf>,
) -> PyResult<String> {
    let r = without_gil(py, move || {
        let pose = [slew_deg, luff_deg, telescope_m, heel_deg, trim_deg];
        let (model, q, heel, trim) = at_pose(model_dir.as_deref(), pose)?;
        gangway::studies::inertia_report::inertia_report(&model, &q, heel, trim)
    })?;
    json(&r)
}

/// `gangway static --json` at a pose: the gangway settled there with the valves centred.
#[pyfunction]
#[pyo3(signature = (slew_deg=0.0, luff_deg=0.0, telescope_m=0.0, heel_deg=0.0, trim_deg=0.0, backend="multibody", turbine=false, model_dir=None))]
#[allow(clippy::too_many_arguments)]
fn static_pose(
    py: Python<'_>,
    slew_deg: f64,
    luff_deg: f64,
    telescope_m: f64,
    heel_deg: f64,
    trim_deg: f64,
    backend: &str,
    turbine: bool,
    model_dir: Option<std::path::PathBuf>,
) -> PyResult<String> {
    let backend = convert::backend(backend)?;
    let r = without_gil(py, move || {
        let pose = [slew_deg, luff_deg, telescope_m, heel_deg, trim_deg];
        let (model, q, heel, trim) = at_pose(model_dir.as_deref(), pose)?;
        gangway::studies::static_report::settle(&model, backend, &q, heel, trim, turbine)
    })?;
    json(&r)
}

/// `gangway sizing --json`: the spec's section 3.3 sizing from the model.
#[pyfunction]
#[pyo3(signature = (model_dir=None))]
fn sizing(py: Python<'_>, model_dir: Option<std::path::PathBuf>) -> PyResult<String> {
    let r = without_gil(py, move || {
        gangway::studies::sizing::size(&model_of(model_dir.as_deref())?)
    })?;
    json(&r)
}

/// `gangway operability` on this process's cores: the limiting Hs per (mode, Tp, heading,
/// seed) line over `hs_m` (its highest Hs first, then bisection), each case `duration_s` measured after its
/// template's warm-up. Returns the study's result as JSON text (the CLI's shard file).
#[pyfunction]
#[pyo3(signature = (hs_m, tp_s, heading_deg, duration_s=1200.0, seeds=vec![1], modes=vec!["amc".to_string()], dynamics="multibody", layout="walk-to-work", spreading_s=None, jobs=None, model_dir=None))]
#[allow(clippy::too_many_arguments)]
fn operability(
    py: Python<'_>,
    hs_m: Vec<f64>,
    tp_s: Vec<f64>,
    heading_deg: Vec<f64>,
    duration_s: f64,
    seeds: Vec<u64>,
    modes: Vec<String>,
    dynamics: &str,
    layout: &str,
    spreading_s: Option<f64>,
    jobs: Option<usize>,
    model_dir: Option<std::path::PathBuf>,
) -> PyResult<String> {
    use gangway::studies::operability::study::{model_fingerprint, Shard, Study};
    use gangway::studies::operability::{CaseMode, Criteria};
    let modes = modes
        .iter()
        .map(|m| match m.as_str() {
            "amc" => Ok(CaseMode::Amc),
            "bumper" => Ok(CaseMode::Bumper),
            other => Err(Error::new_err(format!(
                "modes = {other:?}: use amc or bumper"
            ))),
        })
        .collect::<PyResult<Vec<_>>>()?;
    if seeds.is_empty() {
        return Err(Error::new_err("seeds = []: at least one seed"));
    }
    let dynamics = convert::backend(dynamics)?;
    let layout = layout.to_string();
    let file = without_gil(py, move || {
        let model = model_of(model_dir.as_deref())?;
        let mut study = Study {
            hs_m,
            tp_s,
            heading_deg,
            duration_s,
            seeds,
            modes,
            dynamics,
            criteria: Criteria::embedded(),
            raos: "built-in".into(),
            spreading_s,
            layout,
            model: String::new(),
            gangway_version: env!("CARGO_PKG_VERSION").into(),
        };
        study.check()?;
        study.model = model_fingerprint(&study.laid_out(&model)?);
        let threads =
            jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| gangway::Error::Domain(format!("jobs: {e}")))?;
        let stop = AtomicBool::new(false);
        pool.install(|| study.run(&model, Shard::WHOLE, &stop, &|_| {}))
    })?;
    json(&file)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("Error", m.py().get_type::<Error>())?;
    m.add_function(wrap_pyfunction!(scenarios, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(inertia, m)?)?;
    m.add_function(wrap_pyfunction!(static_pose, m)?)?;
    m.add_function(wrap_pyfunction!(sizing, m)?)?;
    m.add_function(wrap_pyfunction!(operability, m)?)?;
    m.add_function(wrap_pyfunction!(simulation::sensor_channels, m)?)?;
    m.add_class::<Scenario>()?;
    m.add_class::<simulation::Simulation>()?;
    Ok(())
}
