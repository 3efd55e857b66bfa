//! Where each signal sits in the PLC's variables: the HIL layout, a TOML file of symbols
//! (`[[symbol]]`: name, direction, element type, length, and `slots`, a table of signal =
//! index). The default (`model/hil_layout.toml`) is the spec's appendix C.1/C.3 with a
//! third array for the motion reference unit; a user's PLC project gets its own file
//! without recompiling.
//!
//! Units are in the signal names, as on the wire: angles in rad, lengths in m, pressures
//! in bar, forces in N; efforts in [−1, 1]; bits as 0.0 / 1.0.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::axis::{Axis, PerAxis};
use crate::control::{CommandFrame, SensorFrame};
use crate::error::{Error, Result};

/// The layout the twin ships with (the spec's arrays and the motion array).
pub const DEFAULT_LAYOUT: &str = include_str!("../../model/hil_layout.toml");
/// Its name in messages.
pub const DEFAULT_LAYOUT_FILE: &str = "model/hil_layout.toml";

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

/// Every signal that can cross the link, with its unit in its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Signal {
    // twin → PLC
    #[serde(rename = "joystick_1")]
    Joystick1,
    #[serde(rename = "joystick_2")]
    Joystick2,
    #[serde(rename = "joystick_3")]
    Joystick3,
    #[serde(rename = "joystick_4")]
    Joystick4,
    /// The mode buttons as a bit field (bit 0 AMC, bit 1 bumper).
    Buttons,
    SlewAngleRad,
    LuffAngleRad,
    TelescopeExtensionM,
    SlewAPressureBar,
    SlewBPressureBar,
    LuffAPressureBar,
    LuffBPressureBar,
    TelescopeAPressureBar,
    TelescopeBPressureBar,
    BumperForceN,
    SurgeM,
    SwayM,
    HeaveM,
    RollRad,
    PitchRad,
    YawRad,
    SurgeRateMS,
    SwayRateMS,
    HeaveRateMS,
    RollRateRadS,
    PitchRateRadS,
    YawRateRadS,
    /// The power unit's supply pressure.
    SupplyPressureBar,
    /// The twin's own alarm word (src/plant_alarms.rs: one bit per condition).
    TwinAlarmWord,
    /// The twin's simulated time, in s.
    SimTimeS,
    /// The latency test's bit, returned.
    TestEcho,
    // PLC → twin
    SlewEffort,
    LuffEffort,
    TelescopeEffort,
    SlewBrake,
    LuffBrake,
    TelescopeBrake,
    /// The PLC's alarm word.
    AlarmWord,
    /// The latency test's bit, toggled by the PLC.
    TestBit,
    /// A counter the PLC raises each cycle: lets the twin refuse frames out of order.
    Sequence,
}

impl Signal {
    pub fn direction(self) -> Direction {
        use Signal::*;
        match self {
            SlewEffort | LuffEffort | TelescopeEffort | SlewBrake | LuffBrake | TelescopeBrake
            | AlarmWord | TestBit | Sequence => Direction::FromPlc,
            _ => Direction::ToPlc,
        }
    }

    /// A twin → PLC signal's value in the frame, in the signal's unit.
    fn sample(self, f: &SensorFrame, test_echo: f64) -> f64 {
        use Signal::*;
        let mru = &f.motion_reference;
        let p = |a: Axis, side: usize| f.pressures_pa[a][side] / 1e5;
        match self {
            Joystick1 => f.operator.joystick[0],
            Joystick2 => f.operator.joystick[1],
            Joystick3 => f.operator.joystick[2],
            Joystick4 => f.operator.joystick[3],
            Buttons => f64::from(f.operator.buttons),
            SlewAngleRad => f.encoders.slew,
            LuffAngleRad => f.encoders.luff,
            TelescopeExtensionM => f.encoders.telescope,
            SlewAPressureBar => p(Axis::Slew, 0),
            SlewBPressureBar => p(Axis::Slew, 1),
            LuffAPressureBar => p(Axis::Luff, 0),
            LuffBPressureBar => p(Axis::Luff, 1),
            TelescopeAPressureBar => p(Axis::Telescope, 0),
            TelescopeBPressureBar => p(Axis::Telescope, 1),
            BumperForceN => f.bumper_force_n,
            SurgeM => mru.pose[0],
            SwayM => mru.pose[1],
            HeaveM => mru.pose[2],
            RollRad => mru.pose[3],
            PitchRad => mru.pose[4],
            YawRad => mru.pose[5],
            SurgeRateMS => mru.rates[0],
            SwayRateMS => mru.rates[1],
            HeaveRateMS => mru.rates[2],
            RollRateRadS => mru.rates[3],
            PitchRateRadS => mru.rates[4],
            YawRateRadS => mru.rates[5],
            SupplyPressureBar => f.supply_pressure_pa / 1e5,
            TwinAlarmWord => f64::from(f.plant_alarms),
            SimTimeS => f.time_s,
            TestEcho => test_echo,
            _ => 0.0,
        }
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
    slots: BTreeMap<Signal, usize>,
}

fn real() -> Element {
    Element::Real
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct LayoutFile {
    symbol: Vec<SymbolFile>,
}

/// One PLC variable: an array of `length` elements.
#[derive(Debug, Clone, PartialEq)]
pub struct Symbol {
    pub name: String,
    pub direction: Direction,
    pub element: Element,
    pub length: usize,
    /// (signal, index) in index order.
    pub slots: Vec<(Signal, usize)>,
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
        for &(signal, k) in &self.slots {
            let v = values(signal);
            match self.element {
                Element::Real => out[4 * k..4 * k + 4].copy_from_slice(&(v as f32).to_le_bytes()),
                Element::LReal => out[8 * k..8 * k + 8].copy_from_slice(&v.to_le_bytes()),
            }
        }
    }

    fn decode(&self, bytes: &[u8], mut set: impl FnMut(Signal, f64)) {
        for &(signal, k) in &self.slots {
            let v = match self.element {
                Element::Real => bytes
                    .get(4 * k..4 * k + 4)
                    .map(|b| f64::from(f32::from_le_bytes(b.try_into().expect("4 bytes")))),
                Element::LReal => bytes
                    .get(8 * k..8 * k + 8)
                    .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes"))),
            };
            set(signal, v.unwrap_or(f64::NAN));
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
}

impl PlcFrame {
    fn set(&mut self, signal: Signal, v: f64) {
        use Signal::*;
        match signal {
            SlewEffort => self.efforts.slew = v,
            LuffEffort => self.efforts.luff = v,
            TelescopeEffort => self.efforts.telescope = v,
            SlewBrake => self.brakes.slew = v,
            LuffBrake => self.brakes.luff = v,
            TelescopeBrake => self.brakes.telescope = v,
            AlarmWord => self.alarm_word = v,
            TestBit => self.test_bit = v,
            Sequence => self.sequence = Some(v),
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
    /// Where it came from, for messages.
    pub file: String,
}

impl Layout {
    /// The shipped layout.
    pub fn default_layout() -> Layout {
        Layout::parse(DEFAULT_LAYOUT, DEFAULT_LAYOUT_FILE).expect("the shipped layout is valid")
    }

    /// Reads a layout file.
    pub fn load(path: &std::path::Path) -> Result<Layout> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            file: file.clone(),
            source,
        })?;
        Layout::parse(&text, &file)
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
            let mut slots: Vec<(Signal, usize)> = s.slots.into_iter().collect();
            slots.sort_by_key(|&(_, k)| k);
            for w in slots.windows(2) {
                if w[0].1 == w[1].1 {
                    return Err(invalid(
                        at("slots"),
                        w[0].1.to_string(),
                        &format!("holds two signals ({:?} and {:?})", w[0].0, w[1].0),
                    ));
                }
            }
            for &(signal, k) in &slots {
                let name = signal_name(signal);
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
                if let Some(other) = seen.insert(signal, s.name.clone()) {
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
        for signal in [
            Signal::SlewEffort,
            Signal::LuffEffort,
            Signal::TelescopeEffort,
        ] {
            if !seen.contains_key(&signal) {
                return Err(invalid(
                    "symbol.slots".into(),
                    signal_name(signal),
                    "is missing: every valve effort needs a slot",
                ));
            }
        }
        Ok(Layout {
            symbols,
            file: file.to_string(),
        })
    }

    /// The symbols of one direction, in file order.
    pub fn symbols(&self, direction: Direction) -> impl Iterator<Item = &Symbol> {
        self.symbols
            .iter()
            .filter(move |s| s.direction == direction)
    }

    /// The twin → PLC symbols' bytes for a sensor frame, one buffer per symbol.
    pub fn encode(&self, frame: &SensorFrame, test_echo: f64, out: &mut [Vec<u8>]) {
        for (s, buf) in self.symbols(Direction::ToPlc).zip(out.iter_mut()) {
            s.encode(|g| g.sample(frame, test_echo), buf);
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

/// A signal's name as the layout file spells it.
pub fn signal_name(signal: Signal) -> String {
    let debug = format!("{signal:?}");
    let mut out = String::new();
    for (i, c) in debug.chars().enumerate() {
        if i > 0 && (c.is_ascii_uppercase() || (c.is_ascii_digit() && !out.ends_with('_'))) {
            out.push('_');
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}
