//! The operator at the panel, scripted: from each entry's time the joystick and the mode
//! buttons hold what the entry sets (a scenario's `[[operator]]` entries). It is the
//! operator, not a controller: the runner samples it into the sensor frame.
//!
//! ```toml
//! [[operator]]
//! time_s = 20.0
//! joystick = [0.6, 0.0, 0.0, 0.0]   # radius (telescope), slew, height (luff), unused
//! [[operator]]
//! time_s = 40.0
//! joystick = [0.0, 0.0, 0.0, 0.0]
//! buttons = ["amc"]                 # held until an entry sets others; [] releases all
//! ```

use serde::Deserialize;

use super::status::{BUTTON_AMC, BUTTON_BUMPER, BUTTON_DISCONNECT, BUTTON_PARK, BUTTON_RESET};
use super::Operator;

/// One entry as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatorEntry {
    pub time_s: f64,
    pub joystick: Option<[f64; 4]>,
    pub buttons: Option<Vec<String>>,
}

/// The operator's inputs over time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OperatorTimeline {
    /// (time s, joystick, buttons), each held from its time; in time order.
    steps: Vec<(f64, Option<[f64; 4]>, Option<u32>)>,
}

/// The button of a name.
pub fn button(name: &str) -> Option<u32> {
    match name {
        "amc" => Some(BUTTON_AMC),
        "bumper" => Some(BUTTON_BUMPER),
        "disconnect" => Some(BUTTON_DISCONNECT),
        "reset" => Some(BUTTON_RESET),
        "park" => Some(BUTTON_PARK),
        _ => None,
    }
}

impl OperatorTimeline {
    /// Checks the entries: times finite, non-negative and in order, joystick axes in
    /// [−1, 1], buttons known. The error names the entry (1-based) and the field.
    pub fn from_entries(entries: &[OperatorEntry]) -> Result<OperatorTimeline, (usize, String)> {
        let mut steps = Vec::with_capacity(entries.len());
        let mut last = 0.0;
        for (k, e) in entries.iter().enumerate() {
            let n = k + 1;
            if !(e.time_s.is_finite() && e.time_s >= last) {
                return Err((
                    n,
                    format!(
                        "time_s = {}: times must be finite, non-negative and in order",
                        e.time_s
                    ),
                ));
            }
            last = e.time_s;
            if let Some(j) = e.joystick {
                if let Some(v) = j.iter().find(|v| !(v.is_finite() && v.abs() <= 1.0)) {
                    return Err((n, format!("joystick = {j:?}: {v} is outside [-1, 1]")));
                }
            }
            let buttons = match &e.buttons {
                None => None,
                Some(names) => {
                    let mut bits = 0;
                    for name in names {
                        bits |= button(name).ok_or_else(|| {
                            (
                                n,
                                format!(
                                    "buttons = {names:?}: unknown button {name:?}; use amc, bumper, disconnect, reset"
                                ),
                            )
                        })?;
                    }
                    Some(bits)
                }
            };
            steps.push((e.time_s, e.joystick, buttons));
        }
        Ok(OperatorTimeline { steps })
    }

    /// The panel at time `t_s`.
    pub fn at(&self, t_s: f64) -> Operator {
        let mut op = Operator::default();
        for (t, joystick, buttons) in &self.steps {
            if *t > t_s {
                break;
            }
            if let Some(j) = joystick {
                op.joystick = *j;
            }
            if let Some(b) = buttons {
                op.buttons = *b;
            }
        }
        op
    }

    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }
}
