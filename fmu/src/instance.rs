//! One FMU instance in Rust: its parameters, its inputs, its run and the outputs read from
//! it, on the library's stepping API ([`gangway::runtime::rig`]). The C functions
//! ([`crate::ffi`]) are a thin shell over this.
//!
//! Stepping: a communication step must be a whole number of the FMU's grid, the plant step
//! (`mechanics_step_s`, 2 ms as shipped) for the plant and the whole twin, the PLC's cycle
//! (`cycle_s`, 1 ms) for the controller. Any whole number is accepted, so the step may vary
//! (`canHandleVariableCommunicationStepSize`); one that is not whole (beyond 1e-6 of the
//! grid, which absorbs the importers' rounding of `t + h`) is refused with `fmi2Error` and
//! the reason logged, the state unchanged. Time counts in whole ticks inside, so no
//! remainder is carried.

use std::borrow::Cow;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use gangway::control::{CommandFrame, Controller, Operator, Plc, PlcDesign, SensorFrame};
use gangway::runtime::hover::hover_error_m;
use gangway::runtime::runner::Runner;
use gangway::scenario::{Overrides, Scenario};
use gangway::sim::motion_inputs::MotionInputs;
use gangway::sim::plant::Backend;
use gangway::sim::vessel_motion::MotionSource;
use gangway::{Error, Model, Result};

use crate::kind::Kind;

/// The structural parameters: fixed once the instance leaves initialization.
#[derive(Debug, Clone)]
pub struct Params {
    /// A shipped scenario's name or a scenario file.
    pub scenario: CString,
    /// "" the model's own placement, else a shipped layout's name or a layout file.
    pub layout: CString,
    /// "" the scenario's own, else `multibody` or `equivalent`.
    pub backend: CString,
    /// "" the scenario's own sea, else calm, normal, severe or local.
    pub sea: CString,
    /// "" the model in the FMU's `resources/model` (the embedded one if there is none),
    /// else a folder with `gangway.urdf`, `gangway.toml` and `control.toml`.
    pub model_dir: CString,
    /// `KEY=VALUE` assignments separated by `;`, as `gangway run --set` takes them.
    pub overrides: CString,
    /// Static heel and trim in rad; `None`: the scenario's own.
    pub heel_rad: Option<f64>,
    pub trim_rad: Option<f64>,
    /// The plant's vessel moves by its twelve inputs, not by the scenario's sea.
    pub vessel_motion_from_inputs: bool,
}

impl Params {
    fn defaults(kind: Kind) -> Params {
        let scenario = match kind {
            Kind::Plant => "luff-step",
            Kind::Controller | Kind::Twin => "operation-normal",
        };
        Params {
            scenario: CString::new(scenario).expect("no NUL"),
            layout: CString::default(),
            backend: CString::default(),
            sea: CString::default(),
            model_dir: CString::default(),
            overrides: CString::default(),
            heel_rad: None,
            trim_rad: None,
            vessel_motion_from_inputs: false,
        }
    }
}

/// What the importer sets each step.
#[derive(Debug, Clone, Copy, Default)]
pub struct Inputs {
    /// Valve efforts in [−1, 1] and brakes (the plant).
    pub commands: CommandFrame,
    /// The vessel's six positions (m, rad) and their rates (m/s, rad/s) (the plant with
    /// `vessel_motion_from_inputs`).
    pub vessel: [f64; 6],
    pub vessel_rate: [f64; 6],
    /// The operator's panel (the controller, the twin).
    pub operator: Operator,
    /// The sensor frame (the controller).
    pub sensors: SensorFrame,
}

/// What the importer reads after each step.
#[derive(Debug, Clone, Copy, Default)]
pub struct Outputs {
    /// The sensor frame the plant sends now (the plant, the twin).
    pub sensors: SensorFrame,
    /// The tip (the bumper) in the world frame, in m.
    pub tip_m: [f64; 3],
    /// The contact force on the tip, world frame, in N.
    pub contact_force_n: [f64; 3],
    /// The twin's own alarm word.
    pub plant_alarms: u32,
    /// The commands: as the plant steps under them (the twin), as the PLC gave them (the
    /// controller).
    pub commands: CommandFrame,
    /// |setpoint − tip| (eq. 2.34), in m; 0 without a setpoint.
    pub tip_error_m: f64,
}

/// The run, once initialization is over.
enum Run {
    /// The plant (commands from the inputs) or the whole twin (the PLC in the loop).
    Runner(Box<Runner>),
    /// The PLC alone, at its cycle.
    Controller {
        plc: Box<Plc>,
        cycle_s: f64,
        cycles: u64,
    },
}

/// One FMU instance.
pub struct Instance {
    pub kind: Kind,
    pub params: Params,
    pub inputs: Inputs,
    pub outputs: Outputs,
    /// The FMU's `resources/` folder, if the importer gave one.
    resources: Option<PathBuf>,
    run: Option<Run>,
    /// Initialization is over: the parameters are fixed.
    locked: bool,
}

/// Whether `h` is a whole number (at least one) of `grid`, within the importers' rounding.
fn whole_steps(h: f64, grid: f64) -> Option<u64> {
    let n = (h / grid).round();
    (h.is_finite() && n >= 1.0 && (h / grid - n).abs() < 1e-6).then_some(n as u64)
}

/// An irregular sea as the `sea` parameter gives it: a TOML inline table, as a scenario's
/// `[vessel] sea = { spectrum = "jonswap", hs_m = 2.5, tp_s = 8.0, heading_deg = 150,
/// seed = 1 }` (checked where the scenario is).
fn irregular_sea(text: &str) -> Result<toml::Table> {
    let parsed: toml::Table = toml::from_str(&format!("sea = {text}")).map_err(|e| {
        Error::argument(
            "sea",
            text,
            format!("is not a TOML inline table: {}", e.message()),
        )
    })?;
    match parsed.get("sea") {
        Some(toml::Value::Table(t)) => Ok(t.clone()),
        _ => Err(Error::argument("sea", text, "is not a TOML inline table")),
    }
}

fn text(c: &CString) -> &str {
    c.to_str().unwrap_or("")
}

impl Instance {
    /// A new instance with its built-in defaults (the model description's start values are
    /// read from one of these).
    pub fn new(kind: Kind, resources: Option<PathBuf>) -> Instance {
        Instance {
            kind,
            params: Params::defaults(kind),
            inputs: Inputs::default(),
            outputs: Outputs::default(),
            resources,
            run: None,
            locked: false,
        }
    }

    /// Back to the state after instantiation, parameters and inputs included (`fmi2Reset`).
    pub fn reset(&mut self) {
        *self = Instance::new(self.kind, self.resources.take());
    }

    /// Initialization is over (`fmi2ExitInitializationMode`): the parameters are fixed.
    pub fn locked(&self) -> bool {
        self.locked
    }

    /// A parameter changed during initialization: the run is built again when next needed.
    pub fn parameters_changed(&mut self) {
        if !self.locked {
            self.run = None;
        }
    }

    /// Builds the run if it is not (an importer reads the outputs during initialization,
    /// and libcosim passes them on to the other FMU's inputs there).
    pub fn ensure_run(&mut self) -> Result<()> {
        if self.run.is_none() {
            self.initialize()?;
        }
        Ok(())
    }

    /// Ends initialization: the run built, the parameters fixed.
    pub fn lock(&mut self) -> Result<()> {
        self.ensure_run()?;
        self.locked = true;
        Ok(())
    }

    /// The model the parameters name.
    fn model(&self) -> Result<Model> {
        let dir = text(&self.params.model_dir);
        if !dir.is_empty() {
            return Model::load_dir(Path::new(dir));
        }
        match &self.resources {
            Some(r) if r.join("model/gangway.toml").is_file() => Model::load_dir(&r.join("model")),
            _ => Model::embedded(),
        }
    }

    /// The parameters as the library's overrides, each named by its FMU variable.
    fn overrides(&self) -> Result<Overrides> {
        let p = &self.params;
        let mut o = Overrides::new();
        let layout = text(&p.layout);
        if !layout.is_empty() {
            o.layout(layout);
        }
        match text(&p.backend) {
            "" => {}
            "multibody" => {
                o.backend(Backend::Multibody).named("backend", "multibody");
            }
            "equivalent" => {
                o.backend(Backend::Equivalent)
                    .named("backend", "equivalent");
            }
            other => {
                return Err(Error::argument(
                    "backend",
                    other,
                    "must be \"\" (the scenario's), multibody or equivalent",
                ))
            }
        }
        let sea = text(&p.sea).trim();
        if sea.starts_with('{') {
            o.sea(irregular_sea(sea)?).named("sea", sea);
        } else if !sea.is_empty() {
            o.sea_state(sea).named("sea", sea);
        }
        if let Some(h) = p.heel_rad {
            o.heel_deg(h.to_degrees()).named("heel_rad", h);
        }
        if let Some(t) = p.trim_rad {
            o.set_as(
                "vessel.trim_deg",
                toml::Value::Float(t.to_degrees()),
                "trim_rad",
                t.to_string(),
            );
        }
        for assignment in text(&p.overrides).split(';').map(str::trim) {
            if !assignment.is_empty() {
                o.parse_assignment(assignment)?;
            }
        }
        Ok(o)
    }

    /// Builds the run from the parameters (`fmi2ExitInitializationMode`).
    pub fn initialize(&mut self) -> Result<()> {
        let base = self.model()?;
        let overrides = self.overrides()?;
        let model: Cow<Model> = overrides.model(&base)?;
        let scenario =
            Scenario::load_named(&model, text(&self.params.scenario), &overrides, "scenario")?;
        let run = match self.kind {
            Kind::Plant => {
                let scenario = if self.params.vessel_motion_from_inputs {
                    // The vessel starts where the inputs put it.
                    let mut inputs = MotionInputs::at_rest(0.0, self.inputs.vessel);
                    inputs.set(0.0, self.inputs.vessel, self.inputs.vessel_rate);
                    scenario.moved_by(MotionSource::Inputs(inputs), "the FMU's inputs".to_string())
                } else {
                    scenario
                };
                let rig = scenario.rig(&model, scenario.backend())?;
                Run::Runner(Box::new(rig.external(model.control.cycle_s)?))
            }
            Kind::Twin => {
                let mut runner = scenario.runner(&model, scenario.backend())?;
                runner.set_operator(self.inputs.operator);
                Run::Runner(Box::new(runner))
            }
            Kind::Controller => {
                let c = *scenario.control_params();
                let plc = Plc::new(c, PlcDesign::from_model(&model)?);
                Run::Controller {
                    plc: Box::new(plc),
                    cycle_s: c.cycle_s,
                    cycles: 0,
                }
            }
        };
        self.run = Some(run);
        self.refresh();
        Ok(())
    }

    /// The simulated time, in s.
    pub fn time_s(&self) -> f64 {
        match &self.run {
            None => 0.0,
            Some(Run::Runner(r)) => r.time_s(),
            Some(Run::Controller {
                cycle_s, cycles, ..
            }) => *cycles as f64 * cycle_s,
        }
    }

    /// The step grid: the plant step, or the PLC's cycle, in s.
    pub fn grid_s(&self) -> Option<f64> {
        match &self.run {
            None => None,
            Some(Run::Runner(r)) => Some(r.simulation().stepping().mechanics_step_s),
            Some(Run::Controller { cycle_s, .. }) => Some(*cycle_s),
        }
    }

    /// One communication step from `t_s` (which must be the instance's time) of `h_s`.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<()> {
        let n = self.check_step(t_s, h_s)?;
        self.step(n)
    }

    /// The whole steps of the grid a communication step from `t_s` of `h_s` makes, or why
    /// it is refused (nothing changed).
    pub fn check_step(&self, t_s: f64, h_s: f64) -> Result<u64> {
        let grid = self
            .grid_s()
            .ok_or_else(|| Error::argument("fmi2DoStep", t_s, "before initialization"))?;
        let now = self.time_s();
        if !t_s.is_finite() || (t_s - now).abs() > 1e-6 * grid {
            return Err(Error::argument(
                "currentCommunicationPoint",
                t_s,
                format!("must be the FMU's time, {now} s"),
            ));
        }
        let n = whole_steps(h_s, grid).ok_or_else(|| {
            Error::argument(
                "communicationStepSize",
                h_s,
                format!("must be a whole number (at least one) of the FMU's step, {grid} s"),
            )
        })?;
        Ok(n)
    }

    /// `n` steps of the grid under the inputs as they are.
    pub fn step(&mut self, n: u64) -> Result<()> {
        let grid = self
            .grid_s()
            .ok_or_else(|| Error::argument("fmi2DoStep", n, "before initialization"))?;
        let inputs = self.inputs;
        let from_inputs = self.params.vessel_motion_from_inputs;
        match self.run.as_mut().expect("initialized") {
            Run::Runner(runner) => {
                match self.kind {
                    Kind::Plant => {
                        runner.set_commands(CommandFrame {
                            valves: inputs.commands.valves,
                            brakes: inputs.commands.brakes,
                            ..CommandFrame::default()
                        })?;
                        if from_inputs {
                            runner.set_vessel_motion(inputs.vessel, inputs.vessel_rate)?;
                        }
                    }
                    _ => runner.set_operator(inputs.operator),
                }
                runner.advance(n as f64 * grid)?;
            }
            Run::Controller {
                plc,
                cycle_s,
                cycles,
            } => {
                for _ in 0..n {
                    let frame = SensorFrame {
                        time_s: *cycles as f64 * *cycle_s,
                        operator: inputs.operator,
                        ..inputs.sensors
                    };
                    self.outputs.commands = plc.cycle(&frame)?;
                    // Mode changes and alarms leave through the outputs' words.
                    plc.events();
                    plc.alarms();
                    *cycles += 1;
                }
            }
        }
        self.refresh();
        Ok(())
    }

    /// The outputs from the run as it is now.
    fn refresh(&mut self) {
        let Some(Run::Runner(runner)) = &self.run else {
            return;
        };
        let out = runner.outputs();
        let commands = *runner.applied_commands();
        self.outputs = Outputs {
            sensors: runner.sensor_frame(),
            tip_m: out.tip.position_m.into(),
            contact_force_n: out.contact.force_n.into(),
            plant_alarms: runner.plant_alarm_word(),
            commands,
            tip_error_m: hover_error_m(&out, &commands).unwrap_or(0.0),
        };
    }

    /// A copy to return to (`fmi2GetFMUstate`): the same run from here, bit for bit.
    pub fn snapshot(&self) -> Result<Instance> {
        let run = match &self.run {
            Some(Run::Runner(r)) => {
                Some(Run::Runner(Box::new(r.try_clone().ok_or_else(|| {
                    Error::argument("fmi2GetFMUstate", r.controller_name(), "cannot be copied")
                })?)))
            }
            Some(Run::Controller {
                plc,
                cycle_s,
                cycles,
            }) => Some(Run::Controller {
                plc: plc.clone(),
                cycle_s: *cycle_s,
                cycles: *cycles,
            }),
            None => None,
        };
        Ok(Instance {
            run,
            ..self.clone_without_run()
        })
    }

    fn clone_without_run(&self) -> Instance {
        Instance {
            kind: self.kind,
            params: self.params.clone(),
            inputs: self.inputs,
            outputs: self.outputs,
            resources: self.resources.clone(),
            run: None,
            locked: self.locked,
        }
    }
}
