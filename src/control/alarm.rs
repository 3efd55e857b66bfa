//! Alarms: what the control side (a controller, the HIL link) tells the operator, at the
//! simulated time it happened. They go into the recording (a text log at `alarms`, with its
//! severity) and into the summary, in order.

use serde::Serialize;

/// How loud an alarm is (rerun's text-log levels).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Something the operator should know (a link restored).
    Info,
    /// Degraded but safe (a command clamped).
    Warning,
    /// The twin acted to stay safe (valves to neutral).
    Alarm,
}

impl Severity {
    /// The rerun text-log level.
    pub fn level(self) -> &'static str {
        match self {
            Severity::Info => "INFO",
            Severity::Warning => "WARN",
            Severity::Alarm => "ERROR",
        }
    }
}

/// One alarm.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Alarm {
    /// Simulated time, in s.
    pub time_s: f64,
    pub severity: Severity,
    /// Who raised it ("hil.link", "hil.command").
    pub source: &'static str,
    pub message: String,
}

impl Alarm {
    pub fn new(time_s: f64, severity: Severity, source: &'static str, message: String) -> Alarm {
        Alarm {
            time_s,
            severity,
            source,
            message,
        }
    }

    /// One line: `12.345 s ERROR hil.link: …`.
    pub fn line(&self) -> String {
        format!(
            "{:.3} s {} {}: {}",
            self.time_s,
            self.severity.level(),
            self.source,
            self.message
        )
    }
}

/// The controller's alarm word (the command frame's `alarms`), one bit per condition.
pub mod bits {
    pub const SENSOR: u32 = 1;
    pub const LINK: u32 = 1 << 1;
    pub const FOLLOWING: u32 = 1 << 2;
    pub const SUPPLY: u32 = 1 << 3;
    pub const DISCONNECT_WARNING: u32 = 1 << 4;
    pub const RETRACTING: u32 = 1 << 5;
    pub const STOW_ADVISORY: u32 = 1 << 6;
    pub const SAFE_STATE: u32 = 1 << 7;
}

/// Conditions raised once each until they clear: an alarm at the raise, an info line at
/// the clear.
#[derive(Debug, Clone, Default)]
pub struct AlarmBoard {
    /// Raised conditions by key, with their word bit.
    raised: std::collections::BTreeMap<String, u32>,
    /// Their bits, or'ed.
    word: u32,
    out: Vec<Alarm>,
}

impl AlarmBoard {
    /// Raises `key` (once) or, with `None`, clears it.
    pub fn set(
        &mut self,
        key: &str,
        bit: u32,
        t: f64,
        source: &'static str,
        raise: Option<(Severity, String)>,
    ) {
        if raise.is_none() && self.raised.is_empty() {
            return;
        }
        match (raise, self.raised.contains_key(key)) {
            (Some((severity, message)), false) => {
                self.raised.insert(key.to_string(), bit);
                self.word |= bit;
                self.out.push(Alarm::new(t, severity, source, message));
            }
            (None, true) => {
                self.raised.remove(key);
                self.word = self.raised.values().fold(0, |w, b| w | b);
                self.out.push(Alarm::new(
                    t,
                    Severity::Info,
                    source,
                    format!("{key} cleared"),
                ));
            }
            _ => {}
        }
    }

    /// An alarm that is not a condition (an event), at once.
    pub fn event(&mut self, t: f64, severity: Severity, source: &'static str, message: String) {
        self.out.push(Alarm::new(t, severity, source, message));
    }

    pub fn is_raised(&self, key: &str) -> bool {
        self.raised.contains_key(key)
    }

    /// The raised conditions' bits.
    pub fn word(&self) -> u32 {
        self.word
    }

    /// The alarms since the last call.
    pub fn take(&mut self) -> Vec<Alarm> {
        std::mem::take(&mut self.out)
    }
}
