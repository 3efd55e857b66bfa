//! Errors: a bad parameter at construction, or a state that stopped being finite.

/// A parameter out of range, named with its component and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{component}.{parameter} = {value}: {reason}")]
pub struct ParamError {
    pub component: String,
    pub parameter: &'static str,
    pub value: f64,
    pub reason: &'static str,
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

/// Checks for component constructors.
pub(crate) struct Check<'a> {
    pub component: &'a str,
}

impl Check<'_> {
    fn fail(&self, parameter: &'static str, value: f64, reason: &'static str) -> ParamError {
        ParamError {
            component: self.component.to_string(),
            parameter,
            value,
            reason,
        }
    }

    pub fn positive(&self, parameter: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(self.fail(parameter, value, "must be a positive, finite number"))
        }
    }

    pub fn non_negative(&self, parameter: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(self.fail(parameter, value, "must be a non-negative, finite number"))
        }
    }

    pub fn fraction(&self, parameter: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && value > 0.0 && value <= 1.0 {
            Ok(value)
        } else {
            Err(self.fail(parameter, value, "must be within (0, 1]"))
        }
    }

    pub fn less(
        &self,
        parameter: &'static str,
        value: f64,
        bound: f64,
        reason: &'static str,
    ) -> Result<f64, ParamError> {
        if value < bound {
            Ok(value)
        } else {
            Err(self.fail(parameter, value, reason))
        }
    }
}
