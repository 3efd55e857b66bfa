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
use crate::base::field::{Bounds, Kind};

/// The operator's buttons by name, in the order of their bits.
pub const BUTTONS: &[&str] = &["amc", "bumper", "disconnect", "reset", "park"];

crate::fields! {
    OPERATOR_FIELDS;
    OPERATOR_TIME_S = { table: "operator", name: "time_s", unit: "s", bounds: Some(Bounds::NonNegative),
        doc: "When the entry's settings take hold; entries in time order.", };
    OPERATOR_JOYSTICK = { table: "operator", name: "joystick", kind: Kind::Array("[radius, slew, height, unused]"), default: "held",
        bounds: Some(Bounds::Within(-1.0, 1.0)),
        doc: "The joystick's four axes: radius (telescope), slew, height (luff), unused; held until an entry sets it.", };
    OPERATOR_BUTTONS = { table: "operator", name: "buttons", kind: Kind::Choice(BUTTONS), default: "held",
        doc: "The buttons pressed, as a list; held until an entry sets others, `[]` releases all.", };

}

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

/// The bit word of buttons by name, or why not (`buttons = [...]: unknown button ...`).
pub fn button_word(names: &[String]) -> Result<u32, String> {
    let mut bits = 0;
    for name in names {
        bits |= button(name).ok_or_else(|| {
            format!(
                "buttons = {names:?}: unknown button {name:?}; use {}",
                BUTTONS.join(", ")
            )
        })?;
    }
    Ok(bits)
}

impl OperatorTimeline {
    /// Checks the entries: times finite, non-negative and in order, joystick axes in
    /// [−1, 1], buttons known. The error names the entry (1-based) and the field.
    pub fn from_entries(entries: &[OperatorEntry]) -> Result<OperatorTimeline, (usize, String)> {
        let mut steps = Vec::with_capacity(entries.len());
        let mut last = 0.0;
        for (k, e) in entries.iter().enumerate() {
            let n = k + 1;
            OPERATOR_TIME_S
                .check_named(e.time_s)
                .map_err(|why| (n, why))?;
            if e.time_s < last {
                return Err((
                    n,
                    format!(
                        "time_s = {}: must not be before the entry before it ({last} s)",
                        e.time_s
                    ),
                ));
            }
            last = e.time_s;
            if let Some(j) = e.joystick {
                for v in j {
                    if let Err(why) = OPERATOR_JOYSTICK.check(v) {
                        return Err((n, format!("joystick = {j:?}: {v}: each axis {why}")));
                    }
                }
            }
            let buttons = e
                .buttons
                .as_deref()
                .map(button_word)
                .transpose()
                .map_err(|why| (n, why))?;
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
