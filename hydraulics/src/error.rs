//! Errors: a bad parameter at construction, or a state that stopped being finite.

/// A number as an error message shows it: plain, or in exponent form when very large or
/// very small (1e308, not three hundred digits).
pub fn shown(v: f64) -> String {
    if v.is_finite() && v != 0.0 && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A parameter out of range, named with its component and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{component}.{parameter} = {}: {reason}", shown(*value))]
pub struct ParamError {
    pub component: String,
    /// Its name in the file (an array's element with its index: `tolerance[2]`).
    pub parameter: String,
    pub value: f64,
    pub reason: String,
}

impl ParamError {
    pub fn new(
        component: &str,
        parameter: impl Into<String>,
        value: f64,
        reason: impl Into<String>,
    ) -> ParamError {
        ParamError {
            component: component.to_string(),
            parameter: parameter.into(),
            value,
            reason: reason.into(),
        }
    }
}

/// The simulation left the physical range: a pressure became NaN, infinite or runaway.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{circuit}: node {node} pressure = {value} Pa at t = {time_s:.6} s: {reason}")]
pub struct StateError {
    pub circuit: String,
    pub node: &'static str,
    pub value: f64,
    pub time_s: f64,
    pub reason: &'static str,
}
