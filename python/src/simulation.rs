//! `Simulation`: a run stepped from Python, one controller cycle (or a duration) per call,
//! under the scenario's own controller, the PLC, the caller's efforts, or the PLC with the
//! caller's residual on its efforts.

use std::sync::{Arc, Mutex};

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use gangway::control::{Alarm, CommandFrame, Controller, ModeEvent, Operator, Plc, PlcDesign};
use gangway::runtime::runner::Runner;
use gangway::{Axis, PerAxis};

use crate::residual::{Residual, Shared};
use crate::{convert, without_gil, Error, Scenario};

/// The sensor frame's channels, in the order of `Simulation.sensor_array()`, each named
/// with the unit its value has there (bar for pressures, SI otherwise).
#[pyfunction]
pub fn sensor_channels() -> Vec<&'static str> {
    gangway::control::Channel::ALL
        .iter()
        .map(|c| c.name())
        .collect()
}

/// Who sets the valves.
#[derive(Clone, Copy, PartialEq)]
enum Mode {
    /// The scenario's own controller (its valve timeline or the PLC).
    Own,
    /// The caller's efforts.
    External,
    /// The PLC, with the caller's residual added to its efforts.
    Residual,
}

struct State {
    runner: Runner,
    mode: Mode,
    residual: Option<Shared>,
    alarms: Vec<Alarm>,
    events: Vec<ModeEvent>,
}

/// A run stepped from Python.
#[pyclass(module = "gangway._native")]
pub struct Simulation {
    state: Mutex<State>,
    duration_s: f64,
}

impl Simulation {
    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// The PLC of `s` (whatever its `control` says) and its link.
fn plc(s: &Scenario) -> gangway::Result<(Box<dyn Controller>, gangway::runtime::runner::Link)> {
    let plc = Plc::new(
        *s.scenario.control_params(),
        PlcDesign::from_model(&s.model)?,
    );
    Ok((Box::new(plc), s.scenario.plc_link(&s.model)?))
}

/// `efforts` as a checked triple (slew, luff, telescope), each in [−1, 1].
fn triple(name: &str, v: &[f64]) -> PyResult<PerAxis<f64>> {
    if v.len() != 3 || v.iter().any(|x| !(x.is_finite() && x.abs() <= 1.0)) {
        return Err(Error::new_err(format!(
            "{name} = {v:?}: must be three finite values (slew, luff, telescope) within [-1, 1]"
        )));
    }
    Ok(PerAxis::new(v[0], v[1], v[2]))
}

fn alarm_dict<'py>(py: Python<'py>, a: &Alarm) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time_s", a.time_s)?;
    d.set_item("severity", a.severity.level())?;
    d.set_item("source", a.source)?;
    d.set_item("message", &a.message)?;
    Ok(d)
}

#[pymethods]
impl Simulation {
    /// `Simulation(scenario, controller=None, cycle_s=None)`. `controller`: None for the
    /// scenario's own (`valves` or `plc`), `"plc"` for the control system whatever the
    /// scenario says, `"external"` for the caller's efforts (set by `step(efforts=…)`,
    /// held until set again; a cycle of `cycle_s`, default the PLC's), `"residual"` for
    /// the PLC with the caller's residual added to its efforts.
    #[new]
    #[pyo3(signature = (scenario, controller=None, cycle_s=None))]
    fn new(
        py: Python<'_>,
        scenario: &Scenario,
        controller: Option<&str>,
        cycle_s: Option<f64>,
    ) -> PyResult<Simulation> {
        let mode = match controller {
            None | Some("plc") => Mode::Own,
            Some("external") => Mode::External,
            Some("residual") => Mode::Residual,
            Some(other) => {
                return Err(Error::new_err(format!(
                    "controller = {other:?}: use None (the scenario's own), \"plc\", \"external\" or \"residual\""
                )))
            }
        };
        let force_plc = controller == Some("plc");
        let (runner, residual) = without_gil(py, move || {
            let rig = scenario
                .scenario
                .rig(&scenario.model, scenario.scenario.backend())?;
            Ok(match mode {
                Mode::External => (
                    rig.external(cycle_s.unwrap_or(scenario.model.control.cycle_s))?,
                    None,
                ),
                Mode::Own if !force_plc => {
                    let (controller, link) = scenario.scenario.controller(&scenario.model)?;
                    (rig.runner(controller, link)?, None)
                }
                Mode::Own => {
                    let (controller, link) = plc(scenario)?;
                    (rig.runner(controller, link)?, None)
                }
                Mode::Residual => {
                    let (inner, link) = plc(scenario)?;
                    let shared: Shared = Arc::new(Mutex::new(PerAxis::default()));
                    let controller = Residual {
                        inner,
                        residual: shared.clone(),
                    };
                    (rig.runner(Box::new(controller), link)?, Some(shared))
                }
            })
        })?;
        Ok(Simulation {
            state: Mutex::new(State {
                runner,
                mode,
                residual,
                alarms: Vec::new(),
                events: Vec::new(),
            }),
            duration_s: scenario.scenario.duration_s(),
        })
    }

    /// One controller cycle (or `dt` s, a whole number of the plant's ticks). `efforts`:
    /// the valves (external) or the residual on the PLC's (residual), slew, luff,
    /// telescope in [−1, 1], held until set again. `joystick` (four axes in [−1, 1]) and
    /// `buttons` (names: amc, bumper, disconnect, reset, park) take the operator's panel
    /// from the scenario's timeline from now on. Returns the alarms raised.
    #[pyo3(signature = (efforts=None, joystick=None, buttons=None, dt=None))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        efforts: Option<Vec<f64>>,
        joystick: Option<Vec<f64>>,
        buttons: Option<Vec<String>>,
        dt: Option<f64>,
    ) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let efforts = efforts.map(|e| triple("efforts", &e)).transpose()?;
        let joystick = match joystick {
            None => None,
            Some(j) if j.len() == 4 && j.iter().all(|x| x.is_finite() && x.abs() <= 1.0) => {
                Some([j[0], j[1], j[2], j[3]])
            }
            Some(j) => {
                return Err(Error::new_err(format!(
                    "joystick = {j:?}: must be four finite values within [-1, 1]"
                )))
            }
        };
        let buttons = buttons.map(|b| convert::buttons(&b)).transpose()?;
        let raised = without_gil(py, || {
            let mut s = self.lock();
            if let Some(e) = efforts {
                match (s.mode, &s.residual) {
                    (Mode::External, _) => s.runner.set_commands(CommandFrame::valves(e))?,
                    (Mode::Residual, Some(r)) => *r.lock().unwrap_or_else(|p| p.into_inner()) = e,
                    _ => {
                        return Err(gangway::Error::argument(
                            "efforts",
                            format!("{:?}", [e.slew, e.luff, e.telescope]),
                            "this simulation's controller sets the valves; build it with controller=\"external\" or \"residual\"",
                        ))
                    }
                }
            }
            if joystick.is_some() || buttons.is_some() {
                let now = s.runner.sensor_frame().operator;
                s.runner.set_operator(Operator {
                    joystick: joystick.unwrap_or(now.joystick),
                    buttons: buttons.unwrap_or(now.buttons),
                });
            }
            let advanced = match dt {
                None => s.runner.step_cycle()?,
                Some(dt) => s.runner.advance(dt)?,
            };
            s.alarms.extend(advanced.alarms.iter().cloned());
            s.events.extend(advanced.events.iter().cloned());
            Ok(advanced.alarms)
        })?;
        raised.iter().map(|a| alarm_dict(py, a)).collect()
    }

    /// The simulated time, in s.
    #[getter]
    fn time(&self) -> f64 {
        self.lock().runner.time_s()
    }

    /// The scenario's duration, in s.
    #[getter]
    fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// The controller's cycle, in s.
    #[getter]
    fn cycle_s(&self) -> f64 {
        self.lock().runner.cycle_s()
    }

    /// Every alarm raised so far, in order: dicts of time_s, severity, source, message.
    #[getter]
    fn alarms<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.lock()
            .alarms
            .iter()
            .map(|a| alarm_dict(py, a))
            .collect()
    }

    /// The control system's mode changes so far: (time_s, mode, reason or None).
    #[getter]
    fn modes(&self) -> Vec<(f64, &'static str, Option<String>)> {
        self.lock()
            .events
            .iter()
            .map(|e| (e.time_s, e.mode.name(), e.reason.clone()))
            .collect()
    }

    /// The sensor frame now, channel by channel, each in the unit of its name.
    fn sensors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let frame = self.lock().runner.sensor_frame();
        let d = PyDict::new(py);
        for c in gangway::control::Channel::ALL {
            d.set_item(c.name(), c.get(&frame) / c.si_per_unit())?;
        }
        Ok(d)
    }

    /// The sensor frame now as an array, in the order and units of `sensor_channels()`.
    fn sensor_array<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let frame = self.lock().runner.sensor_frame();
        let values: Vec<f64> = gangway::control::Channel::ALL
            .iter()
            .map(|c| c.get(&frame) / c.si_per_unit())
            .collect();
        PyArray1::from_vec(py, values)
    }

    /// The plant's state now: joints, tip, contact, pressures, the commands it steps under
    /// and, under the control system, its mode and the hover error.
    fn outputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.lock();
        let out = s.runner.outputs();
        let commands = *s.runner.applied_commands();
        let d = PyDict::new(py);
        let q = out.joints.positions;
        d.set_item("time_s", out.time_s)?;
        d.set_item("slew_angle_rad", q.slew_angle_rad)?;
        d.set_item("luff_angle_rad", q.luff_angle_rad)?;
        d.set_item("telescope_extension_m", q.telescope_extension_m)?;
        let v = out.joints.velocities;
        d.set_item("slew_rate_rad_s", v[0])?;
        d.set_item("luff_rate_rad_s", v[1])?;
        d.set_item("telescope_rate_m_s", v[2])?;
        let tip: [f64; 3] = out.tip.position_m.into();
        d.set_item("tip_m", tip.to_vec())?;
        let force: [f64; 3] = out.contact.force_n.into();
        d.set_item("contact_force_n", force.to_vec())?;
        d.set_item("load_cell_force_n", out.contact.load_cell_force_n)?;
        d.set_item("supply_pressure_bar", out.supply_pressure_pa / 1e5)?;
        for a in Axis::ALL {
            let [pa, pb] = out.port_pressures_pa[a];
            d.set_item(format!("{}_a_pressure_bar", a.name()), pa / 1e5)?;
            d.set_item(format!("{}_b_pressure_bar", a.name()), pb / 1e5)?;
        }
        let e = commands.valves;
        d.set_item("efforts", vec![e.slew, e.luff, e.telescope])?;
        let b = commands.brakes;
        d.set_item("brakes", vec![b.slew, b.luff, b.telescope])?;
        d.set_item("controller_alarm_word", commands.alarms)?;
        d.set_item("plant_alarm_word", s.runner.plant_alarm_word())?;
        d.set_item("mode", commands.status.map(|st| st.mode.name()))?;
        d.set_item(
            "hover_error_m",
            gangway::runtime::hover::hover_error_m(&out, &commands),
        )?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let s = self.lock();
        format!(
            "Simulation(t = {} s of {} s, {})",
            s.runner.time_s(),
            self.duration_s,
            s.runner.controller_name()
        )
    }
}
