//! The FMUs' variables, declared once: name, type, causality, unit, description and where
//! the value lives in an [`Instance`]. The model description lists them from here (value
//! reference = index, start = a fresh instance's value), and `fmi2Get*`/`fmi2Set*` reach
//! them through the same entries. The sensor frame's channels come from the library's own
//! list ([`gangway::control::Channel`]), in SI: a pressure is `*_pa` here.

use std::sync::LazyLock;

use gangway::control::channel::Instrument;
use gangway::control::{Channel, Mode};
use gangway::Axis;

use crate::instance::Instance;
use crate::kind::Kind;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Structural: set before initialization ends (`variability="fixed"`).
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// A variable's value type and its place in the instance.
#[derive(Clone, Copy)]
pub enum Access {
    Real(fn(&Instance) -> f64, fn(&mut Instance, f64)),
    Integer(fn(&Instance) -> i32, fn(&mut Instance, i32)),
    Boolean(fn(&Instance) -> bool, fn(&mut Instance, bool)),
    String(fn(&Instance) -> &std::ffi::CStr, fn(&mut Instance, &str)),
    /// A sensor-frame channel: read from the plant's outputs, or set as the controller's
    /// input.
    Channel(Channel),
}

impl Access {
    pub fn type_name(&self) -> &'static str {
        match self {
            Access::Real(..) | Access::Channel(_) => "Real",
            Access::Integer(..) => "Integer",
            Access::Boolean(..) => "Boolean",
            Access::String(..) => "String",
        }
    }
}

/// One scalar variable.
#[derive(Clone)]
pub struct Variable {
    pub name: String,
    pub causality: Causality,
    /// Changes only at communication points (the operator's panel, words, modes); a Real
    /// that is not is continuous.
    pub discrete: bool,
    /// SI unit, for Reals.
    pub unit: Option<&'static str>,
    pub description: String,
    pub access: Access,
}

fn nothing<T>(_: &mut Instance, _: T) {}

fn var(
    name: &str,
    causality: Causality,
    unit: Option<&'static str>,
    description: &str,
    access: Access,
) -> Variable {
    let discrete = !matches!(access, Access::Real(..) | Access::Channel(_));
    Variable {
        name: name.to_string(),
        causality,
        discrete,
        unit,
        description: description.to_string(),
        access,
    }
}

/// The unit of a channel, from its instrument and name.
fn channel_unit(c: Channel) -> &'static str {
    match c.instrument() {
        Instrument::Encoder(Axis::Telescope) => "m",
        Instrument::Encoder(_) => "rad",
        Instrument::Pressure => "Pa",
        Instrument::Force => "N",
        Instrument::MotionReference => {
            let n = c.name();
            if n.ends_with("_rate_m_s") {
                "m/s"
            } else if n.ends_with("_rate_rad_s") {
                "rad/s"
            } else if n.ends_with("_rad") {
                "rad"
            } else {
                "m"
            }
        }
    }
}

/// A channel's FMU name: SI in the name (Pa for the file's bar), the motion reference
/// unit's named as such.
fn channel_name(c: Channel) -> String {
    let n = c.name();
    match c.instrument() {
        Instrument::Pressure => format!("{}_pa", n.trim_end_matches("_bar")),
        Instrument::MotionReference => format!("mru_{n}"),
        _ => n.to_string(),
    }
}

fn channel_description(c: Channel) -> &'static str {
    match c.instrument() {
        Instrument::Encoder(_) => "joint encoder",
        Instrument::Pressure => "pressure transmitter",
        Instrument::Force => "the bumper's load cell: the contact force along the telescope, positive pushing the tip back",
        Instrument::MotionReference => {
            "motion reference unit: surge, sway, heave and roll, pitch, yaw (zyx Euler); its rates are the origin's velocity and the body rates"
        }
    }
}

fn channels(causality: Causality) -> Vec<Variable> {
    Channel::ALL
        .iter()
        .map(|&c| {
            var(
                &channel_name(c),
                causality,
                Some(channel_unit(c)),
                channel_description(c),
                Access::Channel(c),
            )
        })
        .collect()
}

fn string_param(
    name: &str,
    description: &str,
    get: fn(&Instance) -> &std::ffi::CStr,
    set: fn(&mut Instance, &str),
) -> Variable {
    var(
        name,
        Causality::Parameter,
        None,
        description,
        Access::String(get, set),
    )
}

fn cstring(s: &str) -> std::ffi::CString {
    std::ffi::CString::new(s.replace('\0', "")).expect("NUL removed")
}

/// The parameters every kind has.
fn common_parameters() -> Vec<Variable> {
    vec![
        string_param(
            "scenario",
            "a shipped scenario's name (gangway run --help lists them) or a scenario file: the run's initial pose, sea, faults, control parameters and link",
            |i| &i.params.scenario,
            |i, v| i.params.scenario = cstring(v),
        ),
        string_param(
            "layout",
            "\"\" for the model's own placement, else a shipped layout (spec, walk-to-work) or a layout file",
            |i| &i.params.layout,
            |i, v| i.params.layout = cstring(v),
        ),
        string_param(
            "model_dir",
            "\"\" for the model in the FMU's resources/model, else a folder with gangway.urdf, gangway.toml and control.toml",
            |i| &i.params.model_dir,
            |i, v| i.params.model_dir = cstring(v),
        ),
        string_param(
            "overrides",
            "KEY=VALUE assignments separated by ';', as gangway run --set takes them (in the files' own units; TOML values)",
            |i| &i.params.overrides,
            |i, v| i.params.overrides = cstring(v),
        ),
    ]
}

/// The plant's parameters (the plant and the twin).
fn plant_parameters() -> Vec<Variable> {
    vec![
        string_param(
            "backend",
            "\"\" for the scenario's own, else multibody or equivalent",
            |i| &i.params.backend,
            |i, v| i.params.backend = cstring(v),
        ),
        string_param(
            "sea",
            "\"\" for the scenario's own sea; a sea state of gangway.toml (calm, normal, severe, local: sinusoids); or an irregular sea as a TOML inline table, { spectrum = \"jonswap\", hs_m = 2.5, tp_s = 8.0, heading_deg = 150, seed = 1 }",
            |i| &i.params.sea,
            |i, v| i.params.sea = cstring(v),
        ),
        var(
            "heel_rad",
            Causality::Parameter,
            Some("rad"),
            "static heel (roll, positive starboard down); the scenario's own unless set",
            Access::Real(
                |i| i.params.heel_rad.unwrap_or(0.0),
                |i, v| i.params.heel_rad = Some(v),
            ),
        ),
        var(
            "trim_rad",
            Causality::Parameter,
            Some("rad"),
            "static trim (pitch, positive bow down); the scenario's own unless set",
            Access::Real(
                |i| i.params.trim_rad.unwrap_or(0.0),
                |i, v| i.params.trim_rad = Some(v),
            ),
        ),
    ]
}

/// The command frame's valves and brakes, read from `commands` (inputs of the plant,
/// outputs of the controller and the twin).
fn command_variables(causality: Causality) -> Vec<Variable> {
    let mut v = Vec::new();
    let valve_desc = "directional valve effort in [-1, 1]";
    let brake_desc = "brake applied (spring-applied, released by the control system)";
    macro_rules! axis {
        ($axis:ident, $name:literal) => {{
            v.push(var(
                concat!($name, "_effort"),
                causality,
                None,
                valve_desc,
                if causality == Causality::Input {
                    Access::Real(
                        |i| i.inputs.commands.valves.$axis,
                        |i, x| i.inputs.commands.valves.$axis = x,
                    )
                } else {
                    Access::Real(|i| i.outputs.commands.valves.$axis, nothing)
                },
            ));
            v.push(var(
                concat!($name, "_brake"),
                causality,
                None,
                brake_desc,
                if causality == Causality::Input {
                    Access::Boolean(
                        |i| i.inputs.commands.brakes.$axis,
                        |i, x| i.inputs.commands.brakes.$axis = x,
                    )
                } else {
                    Access::Boolean(|i| i.outputs.commands.brakes.$axis, nothing)
                },
            ));
        }};
    }
    axis!(slew, "slew");
    axis!(luff, "luff");
    axis!(telescope, "telescope");
    v
}

const DOFS: [(&str, &str, &str); 6] = [
    ("surge_m", "m", "m/s"),
    ("sway_m", "m", "m/s"),
    ("heave_m", "m", "m/s"),
    ("roll_rad", "rad", "rad/s"),
    ("pitch_rad", "rad", "rad/s"),
    ("yaw_rad", "rad", "rad/s"),
];

/// The plant's vessel-motion inputs.
fn vessel_inputs() -> Vec<Variable> {
    let mut v = vec![var(
        "vessel_motion_from_inputs",
        Causality::Parameter,
        None,
        "the vessel moves by the twelve vessel_* inputs (positions and their time derivatives, Euler rates for the angles) in place of the scenario's sea",
        Access::Boolean(
            |i| i.params.vessel_motion_from_inputs,
            |i, x| i.params.vessel_motion_from_inputs = x,
        ),
    )];
    macro_rules! dof {
        ($k:literal) => {{
            let (name, unit, rate_unit) = DOFS[$k];
            v.push(var(
                &format!("vessel_{name}"),
                Causality::Input,
                Some(unit),
                "vessel position (surge, sway, heave) or attitude (roll, pitch, yaw: zyx Euler), held with its rate through the step",
                Access::Real(|i| i.inputs.vessel[$k], |i, x| i.inputs.vessel[$k] = x),
            ));
            let base = name.rsplit_once('_').expect("suffix").0;
            let rate_suffix = rate_unit.replace('/', "_");
            v.push(var(
                &format!("vessel_{base}_rate_{rate_suffix}"),
                Causality::Input,
                Some(rate_unit),
                "its time derivative",
                Access::Real(|i| i.inputs.vessel_rate[$k], |i, x| i.inputs.vessel_rate[$k] = x),
            ));
        }};
    }
    dof!(0);
    dof!(1);
    dof!(2);
    dof!(3);
    dof!(4);
    dof!(5);
    v
}

/// The plant's outputs beside its sensor frame.
fn plant_outputs() -> Vec<Variable> {
    let out = Causality::Output;
    let mut v = channels(out);
    v.push(var(
        "plant_alarm_word",
        out,
        None,
        "the twin's own alarm word (one bit per condition, src/runtime/plant_alarms.rs)",
        Access::Integer(|i| i.outputs.plant_alarms as i32, nothing),
    ));
    v.extend([
        var(
            "tip_x_m",
            out,
            Some("m"),
            "the tip (bumper) in the world frame",
            Access::Real(|i| i.outputs.tip_m[0], nothing),
        ),
        var(
            "tip_y_m",
            out,
            Some("m"),
            "the tip (bumper) in the world frame",
            Access::Real(|i| i.outputs.tip_m[1], nothing),
        ),
        var(
            "tip_z_m",
            out,
            Some("m"),
            "the tip (bumper) in the world frame",
            Access::Real(|i| i.outputs.tip_m[2], nothing),
        ),
        var(
            "contact_force_x_n",
            out,
            Some("N"),
            "the turbine's force on the tip, world frame",
            Access::Real(|i| i.outputs.contact_force_n[0], nothing),
        ),
        var(
            "contact_force_y_n",
            out,
            Some("N"),
            "the turbine's force on the tip, world frame",
            Access::Real(|i| i.outputs.contact_force_n[1], nothing),
        ),
        var(
            "contact_force_z_n",
            out,
            Some("N"),
            "the turbine's force on the tip, world frame",
            Access::Real(|i| i.outputs.contact_force_n[2], nothing),
        ),
    ]);
    v
}

/// The operator's panel (inputs of the controller and the twin).
fn operator_inputs() -> Vec<Variable> {
    let input = Causality::Input;
    let d = "joystick axis in [-1, 1] (1: radius, 2: slew, 3: height, 4: spare)";
    vec![
        var(
            "joystick_1",
            input,
            None,
            d,
            Access::Real(
                |i| i.inputs.operator.joystick[0],
                |i, x| i.inputs.operator.joystick[0] = x,
            ),
        ),
        var(
            "joystick_2",
            input,
            None,
            d,
            Access::Real(
                |i| i.inputs.operator.joystick[1],
                |i, x| i.inputs.operator.joystick[1] = x,
            ),
        ),
        var(
            "joystick_3",
            input,
            None,
            d,
            Access::Real(
                |i| i.inputs.operator.joystick[2],
                |i, x| i.inputs.operator.joystick[2] = x,
            ),
        ),
        var(
            "joystick_4",
            input,
            None,
            d,
            Access::Real(
                |i| i.inputs.operator.joystick[3],
                |i, x| i.inputs.operator.joystick[3] = x,
            ),
        ),
        var(
            "buttons",
            input,
            None,
            "mode buttons as bits: 1 AMC, 2 bumper, 4 disconnect, 8 reset, 16 park",
            Access::Integer(
                |i| i.inputs.operator.buttons as i32,
                |i, x| i.inputs.operator.buttons = x as u32,
            ),
        ),
    ]
    .into_iter()
    .map(|mut v| {
        v.discrete = true;
        v
    })
    .collect()
}

/// What the PLC publishes beside its commands.
fn status_outputs() -> Vec<Variable> {
    let out = Causality::Output;
    vec![
        var(
            "plc_alarm_word",
            out,
            None,
            "the control system's alarm word (src/control/alarm.rs bits)",
            Access::Integer(|i| i.outputs.commands.alarms as i32, nothing),
        ),
        var(
            "mode",
            out,
            None,
            "the PLC's mode: 0 manual, 1 AMC, 2 bumper, 3 disconnect, 4 safe, 5 park",
            Access::Integer(
                |i| i.outputs.commands.status.map_or(Mode::Manual, |s| s.mode) as i32,
                nothing,
            ),
        ),
        var(
            "holding_setpoint",
            out,
            None,
            "the PLC holds a hover setpoint (AMC and bumper): setpoint_* are valid",
            Access::Boolean(
                |i| {
                    i.outputs
                        .commands
                        .status
                        .is_some_and(|s| s.setpoint_w.is_some())
                },
                nothing,
            ),
        ),
        var(
            "setpoint_x_m",
            out,
            Some("m"),
            "the hover setpoint in the world frame (0 when none)",
            Access::Real(|i| setpoint(i)[0], nothing),
        ),
        var(
            "setpoint_y_m",
            out,
            Some("m"),
            "the hover setpoint in the world frame (0 when none)",
            Access::Real(|i| setpoint(i)[1], nothing),
        ),
        var(
            "setpoint_z_m",
            out,
            Some("m"),
            "the hover setpoint in the world frame (0 when none)",
            Access::Real(|i| setpoint(i)[2], nothing),
        ),
        var(
            "force_setpoint_n",
            out,
            Some("N"),
            "the bumper's force setpoint (0 outside bumper mode)",
            Access::Real(
                |i| {
                    i.outputs
                        .commands
                        .status
                        .and_then(|s| s.force_setpoint_n)
                        .unwrap_or(0.0)
                },
                nothing,
            ),
        ),
    ]
}

fn setpoint(i: &Instance) -> [f64; 3] {
    i.outputs
        .commands
        .status
        .and_then(|s| s.setpoint_w)
        .unwrap_or([0.0; 3])
}

fn build(kind: Kind) -> Vec<Variable> {
    let mut v = common_parameters();
    match kind {
        Kind::Plant => {
            v.extend(plant_parameters());
            v.extend(command_variables(Causality::Input));
            v.extend(vessel_inputs());
            v.extend(plant_outputs());
        }
        Kind::Controller => {
            v.extend(channels(Causality::Input));
            v.push(var(
                "plant_alarm_word",
                Causality::Input,
                None,
                "the twin's own alarm word (the PLC shows it; it does not act on it)",
                Access::Integer(
                    |i| i.inputs.sensors.plant_alarms as i32,
                    |i, x| i.inputs.sensors.plant_alarms = x as u32,
                ),
            ));
            v.extend(operator_inputs());
            v.extend(command_variables(Causality::Output));
            v.extend(status_outputs());
        }
        Kind::Twin => {
            v.extend(plant_parameters());
            v.extend(operator_inputs());
            v.extend(plant_outputs());
            v.extend(command_variables(Causality::Output));
            v.extend(status_outputs());
            v.push(var(
                "tip_error_m",
                Causality::Output,
                Some("m"),
                "the hover error |setpoint - tip| (eq. 2.34) against the plant's true tip (0 without a setpoint)",
                Access::Real(|i| i.outputs.tip_error_m, nothing),
            ));
        }
    }
    v
}

static PLANT: LazyLock<Vec<Variable>> = LazyLock::new(|| build(Kind::Plant));
static CONTROLLER: LazyLock<Vec<Variable>> = LazyLock::new(|| build(Kind::Controller));
static TWIN: LazyLock<Vec<Variable>> = LazyLock::new(|| build(Kind::Twin));

/// The variables of `kind`, by value reference.
pub fn variables(kind: Kind) -> &'static [Variable] {
    match kind {
        Kind::Plant => &PLANT,
        Kind::Controller => &CONTROLLER,
        Kind::Twin => &TWIN,
    }
}

/// A value as read or set, for the model description's start values and the tests.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Variable {
    /// Its value in `i`.
    pub fn get(&self, i: &Instance) -> Value {
        match self.access {
            Access::Real(get, _) => Value::Real(get(i)),
            Access::Integer(get, _) => Value::Integer(get(i)),
            Access::Boolean(get, _) => Value::Boolean(get(i)),
            Access::String(get, _) => Value::String(get(i).to_string_lossy().into_owned()),
            Access::Channel(c) => Value::Real(self.real_channel(c, i)),
        }
    }

    /// A Real's value (a channel's from the frame its causality names).
    pub fn real(&self, i: &Instance) -> Option<f64> {
        match self.access {
            Access::Real(get, _) => Some(get(i)),
            Access::Channel(c) => Some(self.real_channel(c, i)),
            _ => None,
        }
    }

    fn real_channel(&self, c: Channel, i: &Instance) -> f64 {
        if self.causality == Causality::Input {
            c.get(&i.inputs.sensors)
        } else {
            c.get(&i.outputs.sensors)
        }
    }

    /// Sets a Real input or parameter; an output, or a non-finite value, is refused with
    /// the reason.
    pub fn set_real(&self, i: &mut Instance, v: f64) -> Result<(), String> {
        self.settable()?;
        if !v.is_finite() {
            return Err(format!("{} = {v}: must be finite", self.name));
        }
        match self.access {
            Access::Real(_, set) => set(i, v),
            Access::Channel(c) => *c.get_mut(&mut i.inputs.sensors) = v,
            _ => return Err(format!("{} is not a Real", self.name)),
        }
        Ok(())
    }

    pub fn set_integer(&self, i: &mut Instance, v: i32) -> Result<(), String> {
        self.settable()?;
        match self.access {
            Access::Integer(_, set) => set(i, v),
            _ => return Err(format!("{} is not an Integer", self.name)),
        }
        Ok(())
    }

    pub fn set_boolean(&self, i: &mut Instance, v: bool) -> Result<(), String> {
        self.settable()?;
        match self.access {
            Access::Boolean(_, set) => set(i, v),
            _ => return Err(format!("{} is not a Boolean", self.name)),
        }
        Ok(())
    }

    pub fn set_string(&self, i: &mut Instance, v: &str) -> Result<(), String> {
        self.settable()?;
        match self.access {
            Access::String(_, set) => set(i, v),
            _ => return Err(format!("{} is not a String", self.name)),
        }
        Ok(())
    }

    fn settable(&self) -> Result<(), String> {
        if self.causality == Causality::Output {
            return Err(format!("{} is an output: it cannot be set", self.name));
        }
        Ok(())
    }
}
