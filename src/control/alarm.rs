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
