//! Where each signal sits in the PLC's variables: the HIL layout, a TOML file of symbols
//! (`[[symbol]]`: name, direction, element type, length, and `slots`, a table of signal =
//! index). Two ship: `twin` (`model/hil/twin.toml`, the default: the spec's array names
//! with SI units and a third array for the motion reference unit, the twin's sea moving
//! the vessel) and `spec` (`model/hil/spec.toml`: appendix C.1/C.3/C.4 slot by slot, in
//! the spec's units, the PLC's waves moving the vessel). A user's PLC project gets its own
//! file without recompiling.
//!
//! Units are in the signal names: angles in rad, lengths in m, pressures in bar, forces in
//! N; efforts in [−1, 1]; bits as 0.0 / 1.0. That is how they cross, unless a slot declares
//! its own unit, scale, offset and sign (`luff_angle_rad = { slot = 5, unit = "deg" }`:
//! [`super::conversion`]). A signal the twin writes may fill several slots
//! (`telescope_b_pressure_bar = [11, 12]`); one it reads comes from one.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::base::axis::{Axis, PerAxis};
use crate::base::error::{Error, Result};
use crate::control::{Channel, CommandFrame, SensorFrame};
use crate::hil::conversion::{Conversion, Quantity};
use crate::sim::motion_feed::FeedParams;

/// The layouts compiled in, by name.
pub const EMBEDDED: &[(&str, &str)] = &[
    ("twin", DEFAULT_LAYOUT),
    ("spec", include_str!("../../model/hil/spec.toml")),
];
/// The default layout's text: the twin's own (the spec's arrays in SI and the motion array).
pub const DEFAULT_LAYOUT: &str = include_str!("../../model/hil/twin.toml");
/// Its name.
pub const DEFAULT_LAYOUT_NAME: &str = "twin";

/// Which way a symbol's data goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Written by the twin, read by the PLC (sensors).
    ToPlc,
    /// Written by the PLC, read by the twin (commands).
    FromPlc,
}

/// A symbol's element type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum Element {
    /// IEC 61131-3 REAL: 32-bit float.
    #[serde(rename = "REAL")]
    Real,
    /// LREAL: 64-bit float.
    #[serde(rename = "LREAL")]
    LReal,
}

impl Element {
    pub fn bytes(self) -> usize {
        match self {
            Element::Real => 4,
            Element::LReal => 8,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Element::Real => "REAL",
            Element::LReal => "LREAL",
        }
    }
}

/// Every signal that can cross the link, with its unit in its name: the sensor frame's
/// measured channels (by their [`Channel`] names: `luff_angle_rad`, `heave_m`, …), the
/// operator's panel, the twin's own words, and what the PLC writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Signal {
    // twin → PLC
    /// A measured channel of the sensor frame, in the unit of its name.
    Measured(Channel),
    /// A joystick axis (0-based; named `joystick_1` … `joystick_4`).
    Joystick(usize),
    /// The mode buttons as a bit field (bit 0 AMC, bit 1 bumper, bit 2 disconnect, bit 3
    /// reset).
    Buttons,
    /// The twin's own alarm word (src/runtime/plant_alarms.rs: one bit per condition).
    TwinAlarmWord,
    /// The twin's simulated time, in s.
    SimTimeS,
    /// The latency test's bit, returned.
    TestEcho,
    // PLC → twin
    /// An axis's valve effort (`slew_effort`, …).
    Effort(Axis),
    /// An axis's brake, 1 = applied (`slew_brake`, …).
    Brake(Axis),
    /// The PLC's alarm word.
    AlarmWord,
    /// The latency test's bit, toggled by the PLC.
    TestBit,
    /// A counter the PLC raises each cycle: lets the twin refuse frames out of order.
    Sequence,
    /// A degree of freedom of the vessel's motion, sent by a PLC that owns the waves
    /// (0..5: `vessel_surge_m`, `vessel_sway_m`, `vessel_heave_m`, `vessel_roll_rad`,
    /// `vessel_pitch_rad`, `vessel_yaw_rad`; [`crate::sim::motion_feed`]).
    Vessel(usize),
}

/// The vessel's degrees of freedom as the PLC sends them.
const VESSEL: [&str; 6] = [
    "vessel_surge_m",
    "vessel_sway_m",
    "vessel_heave_m",
    "vessel_roll_rad",
    "vessel_pitch_rad",
    "vessel_yaw_rad",
];

impl Signal {
    /// Every signal, in a fixed order.
    pub fn all() -> Vec<Signal> {
        let mut all: Vec<Signal> = Channel::ALL.iter().map(|c| Signal::Measured(*c)).collect();
        all.extend((0..4).map(Signal::Joystick));
        all.extend([
            Signal::Buttons,
            Signal::TwinAlarmWord,
            Signal::SimTimeS,
            Signal::TestEcho,
        ]);
        all.extend(Axis::ALL.map(Signal::Effort));
        all.extend(Axis::ALL.map(Signal::Brake));
        all.extend([Signal::AlarmWord, Signal::TestBit, Signal::Sequence]);
        all.extend((0..6).map(Signal::Vessel));
        all
    }

    /// Its name in layout files.
    pub fn name(self) -> String {
        match self {
            Signal::Measured(c) => c.name().to_string(),
            Signal::Joystick(i) => format!("joystick_{}", i + 1),
            Signal::Buttons => "buttons".into(),
            Signal::TwinAlarmWord => "twin_alarm_word".into(),
            Signal::SimTimeS => "sim_time_s".into(),
            Signal::TestEcho => "test_echo".into(),
            Signal::Effort(a) => format!("{}_effort", a.name()),
            Signal::Brake(a) => format!("{}_brake", a.name()),
            Signal::AlarmWord => "alarm_word".into(),
            Signal::TestBit => "test_bit".into(),
            Signal::Sequence => "sequence".into(),
            Signal::Vessel(dof) => VESSEL[dof].into(),
        }
    }

    /// The signal of a name.
    pub fn from_name(name: &str) -> Option<Signal> {
        Signal::all().into_iter().find(|s| s.name() == name)
    }

    pub fn direction(self) -> Direction {
        match self {
            Signal::Effort(_)
            | Signal::Brake(_)
            | Signal::AlarmWord
            | Signal::TestBit
            | Signal::Sequence
            | Signal::Vessel(_) => Direction::FromPlc,
            _ => Direction::ToPlc,
        }
    }

    /// A twin → PLC signal's value in the frame (`values`: its channels, read once per
    /// frame), in the signal's unit.
    fn sample(self, f: &SensorFrame, values: &[f64; 23], test_echo: f64) -> f64 {
        match self {
            Signal::Measured(c) => values[c as usize] / c.si_per_unit(),
            Signal::Joystick(i) => f.operator.joystick[i],
            Signal::Buttons => f64::from(f.operator.buttons),
            Signal::TwinAlarmWord => f64::from(f.plant_alarms),
            Signal::SimTimeS => f.time_s,
            Signal::TestEcho => test_echo,
            _ => 0.0,
        }
    }
}

impl<'de> Deserialize<'de> for Signal {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Signal, D::Error> {
        let name = String::deserialize(d)?;
        Signal::from_name(&name).ok_or_else(|| {
            let names: Vec<String> = Signal::all().into_iter().map(Signal::name).collect();
            serde::de::Error::custom(format!(
                "unknown signal `{name}`, expected one of {}",
                names.join(", ")
            ))
        })
    }
}

/// A symbol as the file declares it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SymbolFile {
    name: String,
    direction: Direction,
    #[serde(rename = "type", default = "real")]
    element: Element,
    length: usize,
    /// A slot index, a table `{ slot, unit, scale, offset, sign }`, or an array of either.
    slots: BTreeMap<Signal, toml::Value>,
}

fn real() -> Element {
    Element::Real
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct LayoutFile {
    symbol: Vec<SymbolFile>,
    /// With vessel slots: how their motion is checked and differentiated.
    vessel_motion: Option<FeedParams>,
}

/// One PLC variable: an array of `length` elements.
#[derive(Debug, Clone, PartialEq)]
pub struct Symbol {
    pub name: String,
    pub direction: Direction,
    pub element: Element,
    pub length: usize,
    /// In index order.
    pub slots: Vec<Slot>,
}

/// One element of a symbol: the signal it carries and how.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slot {
    pub signal: Signal,
    pub index: usize,
    pub conversion: Conversion,
}

impl Symbol {
    /// Its size on the PLC, in bytes.
    pub fn bytes(&self) -> usize {
        self.length * self.element.bytes()
    }

    /// The PLC type, as TwinCAT declares it: `ARRAY [0..15] OF REAL`.
    pub fn plc_type(&self) -> String {
        format!(
            "ARRAY [0..{}] OF {}",
            self.length.saturating_sub(1),
            self.element.name()
        )
    }

    fn encode(&self, values: impl Fn(Signal) -> f64, out: &mut Vec<u8>) {
        out.clear();
        out.resize(self.bytes(), 0);
        for slot in &self.slots {
            let (k, v) = (slot.index, slot.conversion.to_wire(values(slot.signal)));
            match self.element {
                Element::Real => out[4 * k..4 * k + 4].copy_from_slice(&(v as f32).to_le_bytes()),
                Element::LReal => out[8 * k..8 * k + 8].copy_from_slice(&v.to_le_bytes()),
            }
        }
    }

    fn decode(&self, bytes: &[u8], mut set: impl FnMut(Signal, f64)) {
        for slot in &self.slots {
            let k = slot.index;
            let v = match self.element {
                Element::Real => bytes
                    .get(4 * k..4 * k + 4)
                    .map(|b| f64::from(f32::from_le_bytes(b.try_into().expect("4 bytes")))),
                Element::LReal => bytes
                    .get(8 * k..8 * k + 8)
                    .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes"))),
            };
            set(
                slot.signal,
                v.map_or(f64::NAN, |w| slot.conversion.from_wire(w)),
            );
        }
    }
}

/// What the PLC wrote, as read off the wire, before any check (a PLC may send NaN).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlcFrame {
    pub efforts: PerAxis<f64>,
    pub brakes: PerAxis<f64>,
    pub alarm_word: f64,
    pub test_bit: f64,
    pub sequence: Option<f64>,
    /// The vessel's pose (m, rad), where the layout has its slots (0 where it has not).
    pub vessel: [f64; 6],
}

impl PlcFrame {
    fn set(&mut self, signal: Signal, v: f64) {
        match signal {
            Signal::Effort(a) => self.efforts[a] = v,
            Signal::Brake(a) => self.brakes[a] = v,
            Signal::AlarmWord => self.alarm_word = v,
            Signal::TestBit => self.test_bit = v,
            Signal::Sequence => self.sequence = Some(v),
            Signal::Vessel(dof) => self.vessel[dof] = v,
            _ => {}
        }
    }

    /// The commands, once checked ([`super::CommandCheck`]).
    pub fn commands(&self, efforts: PerAxis<f64>) -> CommandFrame {
        CommandFrame {
            valves: efforts,
            brakes: self.brakes.map(|_, b| b >= 0.5),
            alarms: if self.alarm_word.is_finite() {
                self.alarm_word.clamp(0.0, f64::from(u32::MAX)) as u32
            } else {
                0
            },
            status: None,
        }
    }
}

/// The whole layout: which symbols, and what is in them.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub symbols: Vec<Symbol>,
    /// With vessel slots, the PLC moves the vessel: how its samples are taken.
    pub vessel_motion: Option<FeedParams>,
    /// Where it came from, for messages.
    pub file: String,
}

impl Layout {
    /// The default layout, `twin`.
    pub fn default_layout() -> Layout {
        Layout::load(DEFAULT_LAYOUT_NAME).expect("the shipped layouts are valid")
    }

    /// A shipped layout by name (`twin`, `spec`), or a layout file by path.
    pub fn load(name_or_file: &str) -> Result<Layout> {
        let s = crate::base::shipped::shipped_or_file(
            name_or_file,
            EMBEDDED,
            "model/hil",
            "HIL layout",
            "--layout",
        )?;
        Layout::parse(&s.text, &s.file)
    }

    /// Parses and checks a layout: names unique, each slot inside its array, each signal
    /// once and in a symbol of its own direction, and a valve effort for every axis.
    pub fn parse(text: &str, file: &str) -> Result<Layout> {
        let raw: LayoutFile = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        let invalid = |field: String, value: String, reason: &str| {
            Error::invalid(file, field, value, reason.to_string())
        };
        let mut symbols = Vec::new();
        let mut seen: BTreeMap<Signal, String> = BTreeMap::new();
        for (i, s) in raw.symbol.into_iter().enumerate() {
            let at = |f: &str| format!("symbol[{i}].{f}");
            if s.name.trim().is_empty() {
                return Err(invalid(
                    at("name"),
                    format!("{:?}", s.name),
                    "must name a PLC variable",
                ));
            }
            if symbols.iter().any(|o: &Symbol| o.name == s.name) {
                return Err(invalid(at("name"), s.name.clone(), "is declared twice"));
            }
            if s.length == 0 || s.length > 4096 {
                return Err(invalid(
                    at("length"),
                    s.length.to_string(),
                    "must be within [1, 4096]",
                ));
            }
            let mut slots: Vec<Slot> = Vec::new();
            for (signal, value) in &s.slots {
                let field = at(&format!("slots.{}", signal.name()));
                let declared = slot_values(*signal, value, &field, s.direction)
                    .map_err(|(field, value, reason)| invalid(field, value, &reason))?;
                slots.extend(declared);
            }
            slots.sort_by_key(|slot| slot.index);
            for w in slots.windows(2) {
                if w[0].index == w[1].index {
                    return Err(invalid(
                        at("slots"),
                        w[0].index.to_string(),
                        &format!(
                            "holds two signals ({:?} and {:?})",
                            w[0].signal, w[1].signal
                        ),
                    ));
                }
            }
            for slot in &slots {
                let (signal, k) = (slot.signal, slot.index);
                let name = signal.name();
                if k >= s.length {
                    return Err(invalid(
                        at(&format!("slots.{name}")),
                        k.to_string(),
                        &format!("is outside the array [0..{}]", s.length - 1),
                    ));
                }
                if signal.direction() != s.direction {
                    return Err(invalid(
                        at(&format!("slots.{name}")),
                        k.to_string(),
                        "goes the other way: this symbol's direction cannot carry it",
                    ));
                }
                if let Some(other) = seen.insert(signal, s.name.clone()).filter(|o| *o != s.name) {
                    return Err(invalid(
                        at(&format!("slots.{name}")),
                        k.to_string(),
                        &format!("is already in {other}"),
                    ));
                }
            }
            symbols.push(Symbol {
                name: s.name,
                direction: s.direction,
                element: s.element,
                length: s.length,
                slots,
            });
        }
        for signal in Axis::ALL.map(Signal::Effort) {
            if !seen.contains_key(&signal) {
                return Err(invalid(
                    "symbol.slots".into(),
                    signal.name(),
                    "is missing: every valve effort needs a slot",
                ));
            }
        }
        let moves_vessel = (0..6).any(|dof| seen.contains_key(&Signal::Vessel(dof)));
        match (moves_vessel, raw.vessel_motion) {
            (true, None) => {
                return Err(invalid(
                    "vessel_motion".into(),
                    "(none)".into(),
                    "is missing: a layout whose slots move the vessel needs \
                     [vessel_motion] max_speed_m_s, max_rate_rad_s, fit_window_s",
                ))
            }
            (false, Some(_)) => {
                return Err(invalid(
                    "vessel_motion".into(),
                    "(a table)".into(),
                    "applies to vessel slots (vessel_surge_m, …), and this layout has none",
                ))
            }
            (_, Some(p)) => p
                .check("vessel_motion")
                .map_err(|e| Error::parameter(file, e))?,
            (false, None) => {}
        }
        Ok(Layout {
            symbols,
            vessel_motion: raw.vessel_motion,
            file: file.to_string(),
        })
    }

    /// Where the vessel's motion comes from, for the summary and the recording: the slots
    /// that carry it (`P_Unity.adsOutput[0..5]`), or `None` if the twin's sea moves it.
    pub fn vessel_slots(&self) -> Option<String> {
        self.vessel_motion?;
        let mut parts = Vec::new();
        for s in self.symbols(Direction::FromPlc) {
            let k: Vec<usize> = s
                .slots
                .iter()
                .filter(|slot| matches!(slot.signal, Signal::Vessel(_)))
                .map(|slot| slot.index)
                .collect();
            match k.as_slice() {
                [] => {}
                [one] => parts.push(format!("{}[{one}]", s.name)),
                [first, .., last] if last - first + 1 == k.len() => {
                    parts.push(format!("{}[{first}..{last}]", s.name))
                }
                _ => parts.push(format!(
                    "{}[{}]",
                    s.name,
                    k.iter()
                        .map(|i| i.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )),
            }
        }
        Some(parts.join(", "))
    }

    /// The symbols of one direction, in file order.
    pub fn symbols(&self, direction: Direction) -> impl Iterator<Item = &Symbol> {
        self.symbols
            .iter()
            .filter(move |s| s.direction == direction)
    }

    /// The twin → PLC symbols' bytes for a sensor frame, one buffer per symbol.
    pub fn encode(&self, frame: &SensorFrame, test_echo: f64, out: &mut [Vec<u8>]) {
        let values = Channel::values(frame);
        for (s, buf) in self.symbols(Direction::ToPlc).zip(out.iter_mut()) {
            s.encode(|g| g.sample(frame, &values, test_echo), buf);
        }
    }

    /// The PLC's frame from the PLC → twin symbols' bytes (one buffer per symbol).
    pub fn decode(&self, buffers: &[Vec<u8>]) -> PlcFrame {
        let mut f = PlcFrame::default();
        for (s, buf) in self.symbols(Direction::FromPlc).zip(buffers) {
            s.decode(buf, |g, v| f.set(g, v));
        }
        f
    }
}

/// The slots a `slots` entry declares for `signal` (`field` names it in messages), or the
/// field, value and reason it is refused for.
fn slot_values(
    signal: Signal,
    value: &toml::Value,
    field: &str,
    direction: Direction,
) -> std::result::Result<Vec<Slot>, (String, String, String)> {
    let quantity = Quantity::of_name(&signal.name());
    let index = |v: &toml::Value, field: &str| match v.as_integer() {
        Some(k) if (0..=4095).contains(&k) => Ok(k as usize),
        _ => Err((
            field.to_string(),
            v.to_string(),
            "must be a slot index within [0, 4095]".to_string(),
        )),
    };
    let one =
        |v: &toml::Value, field: &str| -> std::result::Result<Slot, (String, String, String)> {
            let Some(t) = v.as_table() else {
                return Ok(Slot {
                    signal,
                    index: index(v, field)?,
                    conversion: Conversion::none(quantity),
                });
            };
            let sub = |key: &str| format!("{field}.{key}");
            let bad = |key: &str, v: &toml::Value, reason: &str| {
                Err((sub(key), v.to_string(), reason.to_string()))
            };
            if let Some(key) = t
                .keys()
                .find(|k| !["slot", "unit", "scale", "offset", "sign"].contains(&k.as_str()))
            {
                return bad(
                    key,
                    &t[key],
                    "is not a slot's field (slot, unit, scale, offset, sign)",
                );
            }
            let Some(slot) = t.get("slot") else {
                return Err((sub("slot"), "(none)".into(), "is missing".into()));
            };
            let mut c = Conversion::none(quantity);
            if let Some(u) = t.get("unit") {
                let units = quantity.units();
                match units.iter().find(|(name, _)| Some(*name) == u.as_str()) {
                    Some(&(unit, per_unit)) => (c.unit, c.per_unit) = (unit, per_unit),
                    None => {
                        let names: Vec<&str> = units.iter().map(|(n, _)| *n).collect();
                        return bad(
                            "unit",
                            u,
                            &format!("must be one of {} for this signal", names.join(", ")),
                        );
                    }
                }
            }
            let number = |key: &str| {
                t.get(key)
                    .map(|v| (v, v.as_float().or(v.as_integer().map(|i| i as f64))))
            };
            if let Some((v, x)) = number("scale") {
                match x {
                    Some(x) if x.is_finite() && x != 0.0 => c.scale = x,
                    _ => return bad("scale", v, "must be a finite number other than 0"),
                }
            }
            if let Some((v, x)) = number("offset") {
                match x {
                    Some(x) if x.is_finite() => c.offset = x,
                    _ => return bad("offset", v, "must be a finite number"),
                }
            }
            if let Some((v, x)) = number("sign") {
                match x {
                    Some(x) if x == 1.0 || x == -1.0 => c.sign = x,
                    _ => return bad("sign", v, "must be 1 or -1"),
                }
            }
            Ok(Slot {
                signal,
                index: index(slot, &sub("slot"))?,
                conversion: c,
            })
        };
    match value.as_array() {
        Some(many) => {
            if direction == Direction::FromPlc || many.is_empty() {
                return Err((
                    field.to_string(),
                    value.to_string(),
                    if many.is_empty() {
                        "names no slot".to_string()
                    } else {
                        "comes from the PLC: a signal the twin reads has one slot".to_string()
                    },
                ));
            }
            many.iter()
                .enumerate()
                .map(|(i, v)| one(v, &format!("{field}[{i}]")))
                .collect()
        }
        None => Ok(vec![one(value, field)?]),
    }
}
