//! `[[faults]]`'s fields, declared once: the checks of `FaultKind::check` and
//! `from_tables` take their ranges from here, and the scenario file's reference
//! (`crate::scenario::fields::all`) lists them.

use crate::base::field::{Bounds, Kind};

/// The axes a fault names.
const AXES: &[&str] = &["slew", "luff", "telescope"];
/// The axes with a brake.
const BRAKED_AXES: &[&str] = &["slew", "telescope"];
/// The fault kinds.
pub const FAULT_KINDS: &[&str] = &[
    "supply_loss",
    "hose_burst",
    "valve_stuck",
    "sensor",
    "telescope_jam",
    "link_loss",
    "brake_fail",
];

crate::fields! {
    FAULT_FIELDS;
    FAULT_AT_S = { table: "faults", name: "at_s", unit: "s", bounds: Some(Bounds::Rule("within [0, duration_s) s")),
        doc: "When the fault begins.", };
    FAULT_UNTIL_S = { table: "faults", name: "until_s", unit: "s", default: "the end",
        bounds: Some(Bounds::Rule("after at_s")),
        doc: "When it ends.", };
    FAULT_KIND = { table: "faults", name: "kind", kind: Kind::Choice(FAULT_KINDS),
        doc: "What fails; the fields below belong to their kind.", };
    FAULT_TIME_CONSTANT_S = { table: "faults", variant: "supply_loss", name: "time_constant_s", unit: "s",
        bounds: Some(Bounds::Positive),
        doc: "The supply pressure decays to tank: p_s(t) = p_t + (p_s0 − p_t) exp(−(t − at_s)/τ).", };
    FAULT_HOSE_CIRCUIT = { table: "faults", variant: "hose_burst", name: "circuit", kind: Kind::Choice(AXES),
        doc: "The circuit of the hose.", };
    FAULT_HOSE_LINE = { table: "faults", variant: "hose_burst", name: "line", kind: Kind::Choice(&["a", "b"]),
        doc: "The line: A (luffing: the piston side) or B.", };
    FAULT_HOSE_SIDE = { table: "faults", variant: "hose_burst", name: "side", kind: Kind::Choice(&["valve", "actuator"]), default: "\"valve\"",
        doc: "Which side of the line's counterbalance valve: `valve` (it still holds the load) or `actuator` (the chamber itself vents).", };
    FAULT_HOSE_DIAMETER_MM = { table: "faults", variant: "hose_burst", name: "diameter_mm", unit: "mm",
        bounds: Some(Bounds::AboveUpTo(0.0, 50.0)),
        doc: "The hole's diameter: a sharp-edged orifice to tank.", };
    FAULT_HOSE_DISCHARGE_COEFFICIENT = { table: "faults", variant: "hose_burst", name: "discharge_coefficient", default: "0.61",
        bounds: Some(Bounds::AboveUpTo(0.0, 1.0)),
        doc: "The hole's discharge coefficient (0.61: sharp-edged).", };
    FAULT_VALVE_AXIS = { table: "faults", variant: "valve_stuck", name: "axis", kind: Kind::Choice(AXES),
        doc: "The valve whose spool sticks where it is.", };
    FAULT_SENSOR_CHANNEL = { table: "faults", variant: "sensor", name: "channel", kind: Kind::Channel,
        doc: "The sensor frame's channel that fails.", };
    FAULT_SENSOR_MODE = { table: "faults", variant: "sensor", name: "mode", kind: Kind::Choice(&["freeze", "drift", "noise", "nan"]),
        doc: "It holds its value, drifts, adds noise, or reads NaN.", };
    FAULT_SENSOR_DRIFT_PER_S = { table: "faults", variant: "sensor", name: "drift_per_s", unit: "channel's unit per s", default: "none",
        bounds: Some(Bounds::Finite),
        doc: "The drift's rate (mode `drift` only, and needed there).", };
    FAULT_SENSOR_NOISE_STD = { table: "faults", variant: "sensor", name: "noise_std", unit: "channel's unit", default: "none",
        bounds: Some(Bounds::Positive),
        doc: "The Gaussian noise's standard deviation (mode `noise` only, and needed there).", };
    FAULT_SENSOR_SEED = { table: "faults", variant: "sensor", name: "seed", kind: Kind::Integer, default: "1",
        doc: "The noise's seed.", };
    FAULT_BRAKE_AXIS = { table: "faults", variant: "brake_fail", name: "axis", kind: Kind::Choice(BRAKED_AXES),
        doc: "The brake that fails to hold (the luffing has none: its counterbalance valve holds it).", };
}
