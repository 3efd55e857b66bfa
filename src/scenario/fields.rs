//! The scenario file's fields, declared once: what each holds, its unit, its default and its
//! range. The checks take their ranges from here (check.rs, initial.rs, `--heel-deg`), from
//! `[[operator]]`'s declaration in `control::operator_timeline` and from `[[faults]]`'s in
//! `runtime::faults::fields`; `gangway docs` writes the file's reference,
//! `docs/scenario-file.md`, from [`all`]. The serde types of file.rs read the file; a test
//! holds the two to the same fields.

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

}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runtime::faults::fields::*;
    use std::collections::BTreeSet;

    /// The names serde's derive knows for a struct, from its refusal of an unknown field
    /// ("unknown field `__x`, expected one of `a`, `b`" / "expected `a`" / "there are no
    /// fields"): the reader's own list, not this module's.
    fn serde_fields(error: String) -> BTreeSet<String> {
        let tail = error
            .split("unknown field `__x`")
            .nth(1)
            .unwrap_or_else(|| panic!("not an unknown-field error: {error}"));
        if tail.contains("there are no fields") {
            return BTreeSet::new();
        }
        tail.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    }

    fn unknown<T: serde::de::DeserializeOwned + std::fmt::Debug>(prefix: &str) -> String {
        toml::from_str::<T>(&format!("{prefix}__x = 0\n"))
            .unwrap_err()
            .to_string()
    }

    fn declared(table: &str, variant: &str) -> BTreeSet<String> {
        all()
            .into_iter()
            .filter(|f| f.table == table && (f.variant == variant || f.variant.is_empty()))
            .map(|f| f.name.to_string())
            .collect()
    }

    #[test]
    fn the_declaration_has_the_fields_serde_reads_no_more_no_fewer() {
        use crate::control::operator_timeline::OperatorEntry;
        use crate::scenario::file::*;
        let sections = [
            ("", unknown::<ScenarioFile>("")),
            ("vessel", unknown::<VesselSection>("")),
            ("vessel.sea", unknown::<SeaSpec>("")),
            ("initial", unknown::<InitialSection>("")),
            ("commands", unknown::<CommandsSection>("")),
            ("steps", unknown::<StepsSection>("")),
            ("record", unknown::<RecordSection>("")),
            ("operator", unknown::<OperatorEntry>("")),
            ("plc", unknown::<PlcSection>("")),
        ];
        for (table, error) in sections {
            assert_eq!(declared(table, ""), serde_fields(error), "[{table}]");
        }
        // [[faults]]: at_s, until_s and kind are read before the kind's own fields.
        let common: BTreeSet<String> = ["at_s", "until_s", "kind"].map(String::from).into();
        for kind in FAULT_KINDS {
            let mut read = serde_fields(unknown::<crate::runtime::faults::FaultKind>(&format!(
                "kind = \"{kind}\"\n"
            )));
            read.extend(common.iter().cloned());
            assert_eq!(declared("faults", kind), read, "[[faults]] kind = {kind}");
        }
        let tables: BTreeSet<&str> = all().iter().map(|f| f.table).collect();
        assert_eq!(tables.len(), 10, "{tables:?}");
    }

    /// serde's names of an enum, from its refusal of an unknown variant.
    fn serde_variants<T: serde::de::DeserializeOwned + std::fmt::Debug>() -> Vec<String> {
        #[derive(serde::Deserialize, Debug)]
        #[allow(dead_code)]
        struct One<T> {
            v: T,
        }
        let e = toml::from_str::<One<T>>("v = \"__x\"")
            .unwrap_err()
            .to_string();
        let tail = e
            .split("unknown variant `__x`")
            .nth(1)
            .unwrap_or_else(|| panic!("{e}"));
        tail.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    }

    fn choices(f: &Field) -> Vec<String> {
        match f.kind {
            Kind::Choice(c) => c.iter().map(|s| s.to_string()).collect(),
            other => panic!("{}: {other:?}", f.key()),
        }
    }

    #[test]
    fn the_declared_choices_are_the_readers() {
        use crate::runtime::faults::{AxisName, Line, SensorMode, Side};
        use crate::scenario::file::*;
        assert_eq!(
            choices(&DYNAMICS),
            serde_variants::<crate::sim::plant::Backend>()
        );
        assert_eq!(choices(&CONTROL), serde_variants::<Control>());
        assert_eq!(choices(&SEA_SPECTRUM), serde_variants::<SpectrumKind>());
        assert_eq!(choices(&INITIAL_POSE), serde_variants::<InitialPose>());
        assert_eq!(
            choices(&PLC_MRU_RATES),
            serde_variants::<crate::params::MruRates>()
        );
        assert_eq!(choices(&FAULT_HOSE_CIRCUIT), serde_variants::<AxisName>());
        assert_eq!(choices(&FAULT_VALVE_AXIS), serde_variants::<AxisName>());
        assert_eq!(choices(&FAULT_HOSE_LINE), serde_variants::<Line>());
        assert_eq!(choices(&FAULT_HOSE_SIDE), serde_variants::<Side>());
        assert_eq!(choices(&FAULT_SENSOR_MODE), serde_variants::<SensorMode>());
        let channels: Vec<String> = crate::control::Channel::ALL
            .iter()
            .map(|c| c.name().to_string())
            .collect();
        assert_eq!(channels, serde_variants::<crate::control::Channel>());
        assert_eq!(choices(&FAULT_KIND), {
            let e = toml::from_str::<crate::runtime::faults::FaultKind>("kind = \"__x\"")
                .unwrap_err()
                .to_string();
            let tail = e.split("unknown variant `__x`").nth(1).unwrap().to_string();
            tail.split('`')
                .skip(1)
                .step_by(2)
                .map(str::to_string)
                .collect::<Vec<_>>()
        });
        // The buttons' bits, one each, in order.
        for (k, name) in BUTTONS.iter().enumerate() {
            assert_eq!(
                crate::control::operator_timeline::button(name),
                Some(1 << k),
                "{name}"
            );
        }
    }

    /// A scenario that holds every table, with `field` set to `value`: a PLC run on the
    /// equivalent backend, and a fault of the field's kind.
    fn scenario_with(field: &Field, value: toml::Value) -> String {
        let mut doc: toml::Table = toml::from_str(
            r#"
duration_s = 10.0
dynamics = "equivalent"
control = "plc"
[vessel]
sea_state = "normal"
[[operator]]
time_s = 0.0
joystick = [0.0, 0.0, 0.0, 0.0]
"#,
        )
        .unwrap();
        if field.table == "vessel.sea" {
            let vessel = doc["vessel"].as_table_mut().unwrap();
            vessel.remove("sea_state");
            let sea: toml::Table = toml::from_str(
                "spectrum = \"jonswap\"\nhs_m = 1.0\ntp_s = 8.0\nheading_deg = 180.0\ncomponents = 10",
            )
            .unwrap();
            vessel.insert("sea".into(), sea.into());
        }
        let fault = match (field.variant, field.name) {
            ("", _) => "kind = \"link_loss\"",
            ("supply_loss", _) => "kind = \"supply_loss\"\ntime_constant_s = 1.0",
            ("hose_burst", _) => {
                "kind = \"hose_burst\"\ncircuit = \"luff\"\nline = \"a\"\ndiameter_mm = 8.0"
            }
            ("sensor", "noise_std") => {
                "kind = \"sensor\"\nchannel = \"heave_m\"\nmode = \"noise\"\nnoise_std = 0.1"
            }
            ("sensor", _) => {
                "kind = \"sensor\"\nchannel = \"heave_m\"\nmode = \"drift\"\ndrift_per_s = 0.1"
            }
            (v, _) => panic!("no base fault for {v}"),
        };
        let mut fault: toml::Table = toml::from_str(fault).unwrap();
        fault.insert("at_s".into(), toml::Value::Float(1.0));
        doc.insert("faults".into(), vec![toml::Value::Table(fault)].into());
        let value = match (field.table, field.name) {
            ("commands", _) => vec![toml::Value::Array(vec![0.0.into(), value])].into(),
            ("operator", "joystick") => vec![value, 0.0.into(), 0.0.into(), 0.0.into()].into(),
            _ => value,
        };
        let table: &mut toml::Table = match field.table {
            "" => &mut doc,
            "vessel.sea" => doc["vessel"]["sea"].as_table_mut().unwrap(),
            "operator" | "faults" => doc[field.table][0].as_table_mut().unwrap(),
            t => doc
                .entry(t)
                .or_insert(toml::Table::new().into())
                .as_table_mut()
                .unwrap(),
        };
        table.insert(field.name.into(), value);
        toml::to_string(&doc).unwrap()
    }

    /// The values just outside a field's bounds, and its edges (or a value) inside them.
    fn probes(f: &Field) -> Option<(Vec<f64>, Vec<f64>)> {
        let integer = f.kind == Kind::Integer;
        let step = |lo: f64, hi: f64| if integer { 1.0 } else { (hi - lo) * 1e-6 };
        Some(match f.bounds? {
            Bounds::Within(lo, hi) => (vec![lo - step(lo, hi), hi + step(lo, hi)], vec![lo, hi]),
            Bounds::AboveUpTo(lo, hi) => (vec![lo, hi + step(lo, hi)], vec![hi]),
            Bounds::Positive => (vec![0.0, -1.0], vec![1.0]),
            Bounds::NonNegative => (vec![-1e-9], vec![0.0]),
            Bounds::Finite => (vec![f64::INFINITY], vec![-3.5]),
            Bounds::ControlToml(_) | Bounds::Rule(_) => return None,
        })
    }

    #[test]
    fn every_declared_range_is_the_one_the_file_is_checked_against() {
        let model = crate::Model::embedded().unwrap();
        let parse = |text: &str| {
            crate::scenario::Scenario::parse_with(
                &model,
                "probe",
                "probe.toml",
                text,
                None,
                &crate::scenario::Overrides::new(),
            )
        };
        let base = scenario_with(&DESCRIPTION, "probe".into());
        parse(&base).unwrap_or_else(|e| panic!("the base scenario: {e}\n{base}"));
        let mut probed = 0;
        for f in all() {
            let Some((outside, inside)) = probes(f) else {
                continue;
            };
            let value = |v: f64| -> toml::Value {
                if f.kind == Kind::Integer {
                    toml::Value::Integer(v as i64)
                } else {
                    toml::Value::Float(v)
                }
            };
            let refusal = format!("must be {}", f.bounds.unwrap().text(f.unit));
            let mut values: Vec<f64> = outside.clone();
            if f.kind != Kind::Integer {
                values.push(f64::NAN);
            }
            for v in values {
                let text = scenario_with(f, value(v));
                let e = match parse(&text) {
                    Ok(_) => panic!("{} = {v} was taken\n{text}", f.key()),
                    Err(e) => e.to_string(),
                };
                assert!(
                    e.contains(f.name) && e.contains(&refusal),
                    "{} = {v}: {e} (not \"{refusal}\")",
                    f.key()
                );
            }
            for v in inside {
                let text = scenario_with(f, value(v));
                if let Err(e) = parse(&text) {
                    let e = e.to_string();
                    assert!(!e.contains(&refusal), "{} = {v} refused: {e}", f.key());
                }
            }
            probed += 1;
        }
        assert!(probed >= 20, "{probed} fields probed");
    }

    #[test]
    fn the_declared_defaults_are_the_readers() {
        use crate::scenario::file::*;
        let number = |f: &Field| -> f64 {
            f.default
                .parse()
                .unwrap_or_else(|_| panic!("{}: {}", f.key(), f.default))
        };
        let vessel: VesselSection = toml::from_str("").unwrap();
        let sea: SeaSpec =
            toml::from_str("spectrum = \"jonswap\"\nhs_m = 1.0\ntp_s = 8.0\nheading_deg = 0.0")
                .unwrap();
        let initial: InitialSection = toml::from_str("").unwrap();
        let record: RecordSection = toml::from_str("").unwrap();
        let hose: crate::runtime::faults::FaultKind = toml::from_str(
            "kind = \"hose_burst\"\ncircuit = \"luff\"\nline = \"a\"\ndiameter_mm = 8.0",
        )
        .unwrap();
        let sensor: crate::runtime::faults::FaultKind =
            toml::from_str("kind = \"sensor\"\nchannel = \"heave_m\"\nmode = \"nan\"").unwrap();
        use crate::runtime::faults::{FaultKind, Side};
        let (
            FaultKind::HoseBurst {
                side,
                discharge_coefficient,
                ..
            },
            FaultKind::Sensor { seed, .. },
        ) = (hose, sensor)
        else {
            panic!("kinds")
        };
        let read = [
            (&VESSEL_HEEL_DEG, vessel.heel_deg),
            (&VESSEL_TRIM_DEG, vessel.trim_deg),
            (&SEA_SEED, sea.seed as f64),
            (&SEA_COMPONENTS, sea.components as f64),
            (&INITIAL_SLEW_DEG, initial.slew_deg),
            (&INITIAL_LUFF_DEG, initial.luff_deg),
            (&INITIAL_TELESCOPE_M, initial.telescope_m),
            (&RECORD_TRANSFORMS_HZ, record.transforms_hz),
            (&FAULT_HOSE_DISCHARGE_COEFFICIENT, discharge_coefficient),
            (&FAULT_SENSOR_SEED, seed as f64),
        ];
        for (f, v) in read {
            assert_eq!(number(f), v, "{}", f.key());
        }
        // Every numeric default is one of those.
        let numeric = all()
            .iter()
            .filter(|f| f.default.parse::<f64>().is_ok())
            .count();
        assert_eq!(numeric, read.len());
        assert_eq!(side, Side::Valve);
        assert_eq!(FAULT_HOSE_SIDE.default, "\"valve\"");
        assert_eq!(sea.raos, SEA_RAOS.default.trim_matches('"'));
        assert!(vessel.sea_state.is_none() && vessel.heel_end_deg.is_none());
    }
}
