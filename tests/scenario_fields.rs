//! The scenario file's declared fields (`gangway::scenario::fields`) against the readers:
//! serde's own field and variant names, its defaults, and the checks' ranges at their edges.

use gangway::base::field::{Bounds, Field, Kind};
use gangway::runtime::faults::fields::*;
use gangway::scenario::fields::*;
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
    use gangway::control::operator_timeline::OperatorEntry;
    use gangway::scenario::file::*;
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
        let mut read = serde_fields(unknown::<gangway::runtime::faults::FaultKind>(&format!(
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
    use gangway::runtime::faults::{AxisName, Line, SensorMode, Side};
    use gangway::scenario::file::*;
    assert_eq!(
        choices(&DYNAMICS),
        serde_variants::<gangway::sim::plant::Backend>()
    );
    assert_eq!(choices(&CONTROL), serde_variants::<Control>());
    assert_eq!(choices(&SEA_SPECTRUM), serde_variants::<SpectrumKind>());
    assert_eq!(choices(&INITIAL_POSE), serde_variants::<InitialPose>());
    assert_eq!(
        choices(&PLC_MRU_RATES),
        serde_variants::<gangway::params::MruRates>()
    );
    assert_eq!(choices(&FAULT_HOSE_CIRCUIT), serde_variants::<AxisName>());
    assert_eq!(choices(&FAULT_VALVE_AXIS), serde_variants::<AxisName>());
    assert_eq!(choices(&FAULT_HOSE_LINE), serde_variants::<Line>());
    assert_eq!(choices(&FAULT_HOSE_SIDE), serde_variants::<Side>());
    assert_eq!(choices(&FAULT_SENSOR_MODE), serde_variants::<SensorMode>());
    let channels: Vec<String> = gangway::control::Channel::ALL
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    assert_eq!(channels, serde_variants::<gangway::control::Channel>());
    assert_eq!(choices(&FAULT_KIND), {
        let e = toml::from_str::<gangway::runtime::faults::FaultKind>("kind = \"__x\"")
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
            gangway::control::operator_timeline::button(name),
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
    let model = gangway::Model::embedded().unwrap();
    let parse = |text: &str| {
        gangway::scenario::Scenario::parse_with(
            &model,
            "probe",
            "probe.toml",
            text,
            None,
            &gangway::scenario::Overrides::new(),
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
    use gangway::scenario::file::*;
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
    let hose: gangway::runtime::faults::FaultKind = toml::from_str(
        "kind = \"hose_burst\"\ncircuit = \"luff\"\nline = \"a\"\ndiameter_mm = 8.0",
    )
    .unwrap();
    let sensor: gangway::runtime::faults::FaultKind =
        toml::from_str("kind = \"sensor\"\nchannel = \"heave_m\"\nmode = \"nan\"").unwrap();
    use gangway::runtime::faults::{FaultKind, Side};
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
