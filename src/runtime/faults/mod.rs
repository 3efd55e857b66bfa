//! Faults, scripted in a scenario's `[[faults]]` list: each acts on the plant (the power
//! unit, a hose, a spool, the winch, a brake), on the sensor frame (a channel) or on the
//! link between plant and controller, from `at_s` until `until_s` (or the end). None acts
//! on the controller's insides: a controller finds out as a real one would.
//!
//! ```toml
//! [[faults]]
//! at_s = 30.0
//! kind = "supply_loss"      # the power unit trips
//! time_constant_s = 1.5     # p_s(t) = p_t + (p_s0 − p_t) exp(−(t − at_s)/τ)
//!
//! [[faults]]
//! at_s = 20.0
//! until_s = 40.0
//! kind = "sensor"
//! channel = "heave_m"       # a channel of the sensor frame (control::Channel)
//! mode = "drift"            # freeze | drift | noise | nan
//! drift_per_s = 0.05        # in the channel's unit per s (noise: noise_std, seed)
//! ```
//!
//! The kinds: `supply_loss { time_constant_s }`, `hose_burst { circuit, line = "a"|"b",
//! side = "valve"|"actuator", diameter_mm, discharge_coefficient = 0.61 }`,
//! `valve_stuck { axis }`, `sensor { channel, mode, … }`, `telescope_jam`, `link_loss`,
//! `brake_fail { axis }` (slew or telescope: the luffing has no brake).
//!
//! **Overlaps.** Two faults on the same component (the supply; a hose at one place; one
//! valve, brake or sensor channel; the winch; the link) that overlap in time are refused:
//! which of two would win is not something a scenario should leave to an ordering rule.
//! Faults on different components combine freely.

pub mod fields;
mod player;

pub use player::FaultPlayer;

use serde::Deserialize;

use crate::base::axis::Axis;
use crate::base::field::Field;
use crate::control::Channel;

/// An axis as a fault names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AxisName {
    Slew,
    Luff,
    Telescope,
}

impl From<AxisName> for Axis {
    fn from(a: AxisName) -> Axis {
        match a {
            AxisName::Slew => Axis::Slew,
            AxisName::Luff => Axis::Luff,
            AxisName::Telescope => Axis::Telescope,
        }
    }
}

/// A line of a circuit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Line {
    A,
    B,
}

/// Which side of the line's counterbalance valve the hose is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Between the directional valve and the counterbalance valve: the counterbalance
    /// valve still holds the load.
    #[default]
    Valve,
    /// Between the counterbalance valve and the actuator: the chamber itself vents.
    Actuator,
}

/// What a failing sensor channel does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorMode {
    /// Holds the value it had when the fault began.
    Freeze,
    /// Adds `drift_per_s` × the time since the fault began.
    Drift,
    /// Adds seeded Gaussian noise of `noise_std`.
    Noise,
    /// Reads NaN.
    Nan,
}

/// A fault's kind and its parameters, as written (the edge's units).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FaultKind {
    SupplyLoss {
        time_constant_s: f64,
    },
    HoseBurst {
        circuit: AxisName,
        line: Line,
        #[serde(default)]
        side: Side,
        diameter_mm: f64,
        #[serde(default = "default_discharge_coefficient")]
        discharge_coefficient: f64,
    },
    ValveStuck {
        axis: AxisName,
    },
    Sensor {
        channel: Channel,
        mode: SensorMode,
        drift_per_s: Option<f64>,
        noise_std: Option<f64>,
        #[serde(default = "default_seed")]
        seed: u64,
    },
    TelescopeJam {},
    LinkLoss {},
    BrakeFail {
        axis: AxisName,
    },
}

/// A sharp-edged orifice's discharge coefficient.
fn default_discharge_coefficient() -> f64 {
    0.61
}

fn default_seed() -> u64 {
    1
}

impl FaultKind {
    /// The kind's name in files.
    pub fn name(&self) -> &'static str {
        match self {
            FaultKind::SupplyLoss { .. } => "supply_loss",
            FaultKind::HoseBurst { .. } => "hose_burst",
            FaultKind::ValveStuck { .. } => "valve_stuck",
            FaultKind::Sensor { .. } => "sensor",
            FaultKind::TelescopeJam {} => "telescope_jam",
            FaultKind::LinkLoss {} => "link_loss",
            FaultKind::BrakeFail { .. } => "brake_fail",
        }
    }

    /// The component it acts on, for the overlap rule and messages.
    pub fn component(&self) -> String {
        match self {
            FaultKind::SupplyLoss { .. } => "the power unit".into(),
            FaultKind::HoseBurst {
                circuit,
                line,
                side,
                ..
            } => format!(
                "the {} {:?} line ({:?} side)",
                Axis::from(*circuit).name(),
                line,
                side
            )
            .to_lowercase(),
            FaultKind::ValveStuck { axis } => format!("the {} valve", Axis::from(*axis).name()),
            FaultKind::Sensor { channel, .. } => format!("sensor {}", channel.name()),
            FaultKind::TelescopeJam {} => "the telescope winch".into(),
            FaultKind::LinkLoss {} => "the link".into(),
            FaultKind::BrakeFail { axis } => format!("the {} brake", Axis::from(*axis).name()),
        }
    }

    /// Its parameters checked against their declarations ([`fields`]): the
    /// offending field and why.
    fn check(&self) -> std::result::Result<(), (&'static str, f64, String)> {
        use fields::*;
        let declared = |field: &Field, v: f64| field.check(v).map_err(|why| (field.name, v, why));
        match self {
            FaultKind::SupplyLoss { time_constant_s } => {
                declared(&FAULT_TIME_CONSTANT_S, *time_constant_s)
            }
            FaultKind::HoseBurst {
                diameter_mm,
                discharge_coefficient,
                ..
            } => {
                declared(&FAULT_HOSE_DIAMETER_MM, *diameter_mm)?;
                declared(&FAULT_HOSE_DISCHARGE_COEFFICIENT, *discharge_coefficient)
            }
            FaultKind::Sensor {
                mode,
                drift_per_s,
                noise_std,
                ..
            } => match (mode, drift_per_s, noise_std) {
                (SensorMode::Drift, Some(d), None) => declared(&FAULT_SENSOR_DRIFT_PER_S, *d),
                (SensorMode::Drift, _, _) => Err((
                    "drift_per_s",
                    f64::NAN,
                    "mode drift needs drift_per_s (and no noise_std)".into(),
                )),
                (SensorMode::Noise, None, Some(s)) => declared(&FAULT_SENSOR_NOISE_STD, *s),
                (SensorMode::Noise, _, _) => Err((
                    "noise_std",
                    f64::NAN,
                    "mode noise needs noise_std (and no drift_per_s)".into(),
                )),
                (SensorMode::Freeze | SensorMode::Nan, None, None) => Ok(()),
                (SensorMode::Freeze | SensorMode::Nan, d, s) => Err((
                    if d.is_some() {
                        "drift_per_s"
                    } else {
                        "noise_std"
                    },
                    d.or(*s).unwrap_or(f64::NAN),
                    "only modes drift and noise take a rate or a noise".into(),
                )),
            },
            FaultKind::BrakeFail {
                axis: AxisName::Luff,
            } => Err((
                "axis",
                f64::NAN,
                "the luffing has no brake (its counterbalance valve holds it); use slew or telescope"
                    .into(),
            )),
            _ => Ok(()),
        }
    }
}

/// One fault, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Fault {
    pub at_s: f64,
    /// None: to the end of the run.
    pub until_s: Option<f64>,
    pub kind: FaultKind,
}

impl Fault {
    /// Whether it acts at `t`.
    pub fn active(&self, t: f64) -> bool {
        t >= self.at_s && self.until_s.is_none_or(|u| t < u)
    }

    fn overlaps(&self, other: &Fault) -> bool {
        let end = |f: &Fault| f.until_s.unwrap_or(f64::INFINITY);
        self.at_s < end(other) && other.at_s < end(self)
    }
}

/// Reads and checks the `[[faults]]` entries (as TOML tables): the error is the entry
/// (1-based), the field and why.
pub fn from_tables(
    tables: &[toml::Table],
    duration_s: f64,
) -> std::result::Result<Vec<Fault>, (usize, String)> {
    let mut faults: Vec<Fault> = Vec::with_capacity(tables.len());
    for (k, table) in tables.iter().enumerate() {
        let n = k + 1;
        let mut rest = table.clone();
        let time =
            |rest: &mut toml::Table, key: &str| -> std::result::Result<Option<f64>, String> {
                match rest.remove(key) {
                    None => Ok(None),
                    Some(toml::Value::Float(v)) => Ok(Some(v)),
                    Some(toml::Value::Integer(v)) => Ok(Some(v as f64)),
                    Some(v) => Err(format!("{key} = {v}: must be a number of seconds")),
                }
            };
        let at_s = time(&mut rest, "at_s")
            .and_then(|t| t.ok_or_else(|| "missing field `at_s`".to_string()))
            .map_err(|m| (n, m))?;
        let until_s = time(&mut rest, "until_s").map_err(|m| (n, m))?;
        if !(at_s.is_finite() && at_s >= 0.0 && at_s < duration_s) {
            return Err((
                n,
                format!("at_s = {at_s}: must be within [0, duration_s = {duration_s}) s"),
            ));
        }
        if let Some(u) = until_s {
            if !(u.is_finite() && u > at_s) {
                return Err((n, format!("until_s = {u}: must be after at_s = {at_s}")));
            }
        }
        let kind: FaultKind = rest
            .try_into()
            .map_err(|e: toml::de::Error| (n, e.message().trim().to_string()))?;
        kind.check()
            .map_err(|(field, v, why)| (n, format!("{field} = {v}: {why}")))?;
        let fault = Fault {
            at_s,
            until_s,
            kind,
        };
        if let Some((j, _)) = faults
            .iter()
            .enumerate()
            .find(|(_, f)| f.kind.component() == fault.kind.component() && f.overlaps(&fault))
        {
            return Err((
                n,
                format!(
                    "{} overlaps entry {} on {} in time: faults on one component may not overlap",
                    fault.kind.name(),
                    j + 1,
                    fault.kind.component()
                ),
            ));
        }
        faults.push(fault);
    }
    Ok(faults)
}
