//! The scenario file's fields, declared once: what each holds, its unit, its default and its
//! range. The checks take their ranges from here (check.rs, the sea of file.rs, `--heel-deg`), from
//! `[[operator]]`'s declaration in `control::operator_timeline` and from `[[faults]]`'s in
//! `runtime::faults::fields`; `gangway docs` writes the file's reference,
//! `docs/scenario-file.md`, from [`all`]. The serde types of file.rs read the file;
//! `tests/scenario_fields.rs` holds the two to the same fields, defaults and ranges.

use crate::base::field::{Bounds, Field, Kind};
use crate::params::Stepping;
use crate::sim::waves::{Jonswap, Spreading};

pub use crate::control::operator_timeline::{BUTTONS, OPERATOR_FIELDS};
pub use crate::runtime::faults::fields::{FAULT_FIELDS, FAULT_KINDS};

/// Every field of a scenario file, table by table: this module's, `[[operator]]`'s before
/// `[plc]`, and `[[faults]]`'s last.
pub fn all() -> Vec<&'static Field> {
    let plc = OWN
        .iter()
        .position(|f| f.table == "plc")
        .unwrap_or(OWN.len());
    OWN[..plc]
        .iter()
        .chain(OPERATOR_FIELDS)
        .chain(&OWN[plc..])
        .chain(FAULT_FIELDS)
        .copied()
        .collect()
}
const HEEL_RANGE_DEG: Bounds = Bounds::Within(-45.0, 45.0);
const STEP_S: (f64, f64) = Stepping::MECHANICS_STEP_RANGE_S;
const SUBSTEPS: (usize, usize) = Stepping::SUBSTEPS_RANGE;
const ITERATIONS: (usize, usize) = Stepping::SOLVER_ITERATIONS_RANGE;

crate::fields! {
    OWN;
    DESCRIPTION = { name: "description", kind: Kind::Text, default: "\"\"",
        doc: "What the scenario shows, for the summary and `gangway scenarios`.", };
    DURATION_S = { name: "duration_s", unit: "s", bounds: Some(Bounds::AboveUpTo(0.0, 86_400.0)),
        doc: "How long the run lasts, in simulated time.", };
    DYNAMICS = { name: "dynamics", kind: Kind::Choice(&["multibody", "equivalent"]),
        doc: "The mechanics: rapier's multibody, or the spec's equivalent-inertia model.", };
    CONTROL = { name: "control", kind: Kind::Choice(&["valves", "plc"]),
        doc: "What drives the valves: the `[commands]` timeline, or the control system driven by the `[[operator]]` timeline.", };
    VESSEL = { name: "vessel", kind: Kind::Table,
        doc: "How the vessel moves: exactly one of `sea_state`, `csv` and `sea`, with a static heel and trim.", };
    INITIAL = { name: "initial", kind: Kind::Table, default: "parked",
        doc: "The pose at t = 0: within the joints' limits, the tip clear of the turbine.", };
    COMMANDS = { name: "commands", kind: Kind::Table, default: "none",
        doc: "The valve timeline (`control = \"valves\"`): piecewise-linear efforts per axis.", };
    STEPS = { name: "steps", kind: Kind::Table, default: "gangway.toml's `[simulation]`",
        doc: "How the run steps, over `gangway.toml`'s `[simulation]`.", };
    RECORD = { name: "record", kind: Kind::Table, default: "all, at full rate",
        doc: "What the recording holds, and how often.", };
    OPERATOR = { name: "operator", kind: Kind::Tables, default: "none",
        doc: "The operator at the panel (`control = \"plc\"`): each entry's joystick and buttons hold from its time.", };
    PLC = { name: "plc", kind: Kind::Table, default: "control.toml's",
        doc: "This scenario's changes to `control.toml`, each checked by its declaration there.", };
    FAULTS = { name: "faults", kind: Kind::Tables, default: "none",
        doc: "What goes wrong and when ([faults.md](faults.md)): each entry acts from `at_s` until `until_s`; two on one component may not overlap.", };

    VESSEL_SEA_STATE = { table: "vessel", name: "sea_state", kind: Kind::Text, default: "none",
        bounds: Some(Bounds::Rule("`calm` or a sea state of gangway.toml (`normal`, `severe`, `local`)")),
        doc: "Regular waves: a sum of sinusoids of gangway.toml's `[sea_states]`; `calm` is at rest.", };
    VESSEL_CSV = { table: "vessel", name: "csv", kind: Kind::Text, default: "none",
        doc: "A time series `time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg`, relative to the scenario file; its roll and pitch are the attitude.", };
    VESSEL_SEA = { table: "vessel", name: "sea", kind: Kind::Table, default: "none",
        doc: "An irregular sea through the vessel's RAOs ([operability.md](operability.md)), as an inline table.", };
    VESSEL_HEEL_DEG = { table: "vessel", name: "heel_deg", unit: "deg", default: "0", bounds: Some(HEEL_RANGE_DEG),
        doc: "Static heel (roll), positive with starboard down; not with `csv`.", };
    VESSEL_TRIM_DEG = { table: "vessel", name: "trim_deg", unit: "deg", default: "0", bounds: Some(HEEL_RANGE_DEG),
        doc: "Static trim (pitch), positive with the bow down; not with `csv`.", };
    VESSEL_HEEL_END_DEG = { table: "vessel", name: "heel_end_deg", unit: "deg", default: "none", bounds: Some(HEEL_RANGE_DEG),
        doc: "A heel ramp: the heel goes from `heel_deg` to this over the duration (with a `sea_state`).", };

    SEA_SPECTRUM = { table: "vessel.sea", name: "spectrum", kind: Kind::Choice(&["jonswap", "pierson_moskowitz"]),
        doc: "The wave spectrum.", };
    SEA_HS_M = { table: "vessel.sea", name: "hs_m", unit: "m", bounds: Some(Bounds::Positive),
        doc: "Significant wave height.", };
    SEA_TP_S = { table: "vessel.sea", name: "tp_s", unit: "s", bounds: Some(Bounds::Positive),
        doc: "Peak period.", };
    SEA_HEADING_DEG = { table: "vessel.sea", name: "heading_deg", unit: "deg", bounds: Some(Bounds::Finite),
        doc: "The direction the waves travel, from the bow towards port (180: head seas).", };
    SEA_SEED = { table: "vessel.sea", name: "seed", kind: Kind::Integer, default: "1",
        doc: "The random phases' seed: the same seed, the same sea.", };
    SEA_GAMMA = { table: "vessel.sea", name: "gamma", default: "DNV's, from Tp/√Hs",
        bounds: Some(Bounds::Within(Jonswap::GAMMA_RANGE.0, Jonswap::GAMMA_RANGE.1)),
        doc: "JONSWAP's peak enhancement (Pierson-Moskowitz has none).", };
    SEA_COMPONENTS = { table: "vessel.sea", name: "components", kind: Kind::Integer, default: "200",
        bounds: Some(Bounds::Within(1.0, 5000.0)),
        doc: "Wave components, of equal energy.", };
    SEA_SPREADING_S = { table: "vessel.sea", name: "spreading_s", default: "long-crested",
        bounds: Some(Bounds::Within(Spreading::S_RANGE.0, Spreading::S_RANGE.1)),
        doc: "cos-2s directional spreading's s (DNV-RP-C205 3.5.8).", };
    SEA_RAOS = { table: "vessel.sea", name: "raos", kind: Kind::Text, default: "\"built-in\"",
        doc: "The vessel's RAOs: `built-in` (the 88 m service operation vessel of `model/vessel/sov88.4`) or a WAMIT .4 file beside the scenario.", };

    INITIAL_POSE = { table: "initial", name: "pose", kind: Kind::Choice(&["layout"]), default: "none",
        doc: "The layout's working pose: facing the turbine at the landing's height, the bumper `start_clearance_m` from it; then leave out the three joints.", };
    INITIAL_SLEW_DEG = { table: "initial", name: "slew_deg", unit: "deg", default: "0",
        bounds: Some(Bounds::Rule("within the slew joint's limits (model/gangway.urdf)")),
        doc: "The slew angle.", };
    INITIAL_LUFF_DEG = { table: "initial", name: "luff_deg", unit: "deg", default: "0",
        bounds: Some(Bounds::Rule("within the luff joint's limits (model/gangway.urdf)")),
        doc: "The luff angle.", };
    INITIAL_TELESCOPE_M = { table: "initial", name: "telescope_m", unit: "m", default: "0",
        bounds: Some(Bounds::Rule("within the telescope joint's limits (model/gangway.urdf); the tip clear of the turbine")),
        doc: "The telescope's extension.", };

    COMMANDS_SLEW = { table: "commands", name: "slew", kind: Kind::Array("[[time_s, effort], …]"), default: "[]",
        bounds: Some(Bounds::Within(-1.0, 1.0)),
        doc: "The slew valve's effort over time, piecewise linear; times non-negative and in order.", };
    COMMANDS_LUFF = { table: "commands", name: "luff", kind: Kind::Array("[[time_s, effort], …]"), default: "[]",
        bounds: Some(Bounds::Within(-1.0, 1.0)),
        doc: "The luffing valve's effort over time.", };
    COMMANDS_TELESCOPE = { table: "commands", name: "telescope", kind: Kind::Array("[[time_s, effort], …]"), default: "[]",
        bounds: Some(Bounds::Within(-1.0, 1.0)),
        doc: "The telescope valve's effort over time.", };

    STEPS_MECHANICS_STEP_S = { table: "steps", name: "mechanics_step_s", unit: "s", default: "gangway.toml's",
        bounds: Some(Bounds::Within(STEP_S.0, STEP_S.1)),
        doc: "The plant step (rapier's, or the equivalent model's).", };
    STEPS_HYDRAULIC_SUBSTEPS = { table: "steps", name: "hydraulic_substeps", kind: Kind::Integer, default: "gangway.toml's",
        bounds: Some(Bounds::Within(SUBSTEPS.0 as f64, SUBSTEPS.1 as f64)),
        doc: "Hydraulic steps (ticks) per plant step.", };
    STEPS_SOLVER_ITERATIONS = { table: "steps", name: "solver_iterations", kind: Kind::Integer, default: "gangway.toml's",
        bounds: Some(Bounds::Within(ITERATIONS.0 as f64, ITERATIONS.1 as f64)),
        doc: "rapier's solver iterations per plant step.", };

    RECORD_TRANSFORMS_HZ = { table: "record", name: "transforms_hz", unit: "Hz", default: "50",
        bounds: Some(Bounds::Within(1.0, 1000.0)),
        doc: "The 3D frames' rate, in simulated time.", };
    RECORD_PLOTS_HZ = { table: "record", name: "plots_hz", unit: "Hz", default: "every plant step",
        bounds: Some(Bounds::Rule("within (0, 1/mechanics_step_s] Hz")),
        doc: "The plots' rate, in simulated time: the min and max of each interval.", };
    RECORD_GROUPS = { table: "record", name: "groups", kind: Kind::Array("[\"group\", …]"), default: "all",
        bounds: Some(Bounds::Rule("plot groups, by path or prefix (`gangway run --help`)")),
        doc: "The plot groups to record.", };

    PLC_PRESSURE_FEEDBACK = { table: "plc", name: "pressure_feedback", kind: Kind::Flag, default: "control.toml's",
        doc: "The luffing's pressure feedback (eq. 2.80) on or off.", };
    PLC_COMPENSATE_ROTATIONS = { table: "plc", name: "compensate_rotations", kind: Kind::Flag, default: "control.toml's",
        doc: "Whether hover compensates the vessel's roll, pitch and yaw as well as its translations.", };
    PLC_SENSOR_DELAY_S = { table: "plc", name: "sensor_delay_s", unit: "s", default: "control.toml's",
        bounds: Some(Bounds::ControlToml("link.sensor_delay_s")),
        doc: "The link's delay from plant to controller.", };
    PLC_COMMAND_DELAY_S = { table: "plc", name: "command_delay_s", unit: "s", default: "control.toml's",
        bounds: Some(Bounds::ControlToml("link.command_delay_s")),
        doc: "The link's delay from controller to plant.", };
    PLC_JITTER_S = { table: "plc", name: "jitter_s", unit: "s", default: "control.toml's",
        bounds: Some(Bounds::ControlToml("link.jitter_s")),
        doc: "The link's jitter, uniform up to this on each delay.", };
    PLC_MRU_RATES = { table: "plc", name: "mru_rates", kind: Kind::Choice(&["measured", "differentiated"]), default: "control.toml's",
        doc: "The MRU's own rates, or its positions differentiated (section 2.3.2).", };
    PLC_CONTROLLER = { table: "plc", name: "controller", kind: Kind::Choice(&["spec", "pi"]), default: "control.toml's",
        doc: "Which control system runs: the spec's, or the spec's with integral action (`[pi]`).", };

}
