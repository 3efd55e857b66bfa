//! Errors: each says what went wrong and where, in one line (file, field, value).

use std::fmt;

/// Everything that can go wrong when loading the model or checking input.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        file: String,
        source: std::io::Error,
    },
    /// A file could not be written.
    #[error("{file}: cannot write: {source}")]
    Write {
        file: String,
        source: std::io::Error,
    },
    /// A file is not valid TOML, or does not match the schema (unknown field, wrong type).
    #[error("{file}:{line}: {message}")]
    Syntax {
        file: String,
        line: usize,
        message: String,
    },
    /// The URDF is malformed or lacks something the gangway needs.
    #[error("{file}: {message}")]
    Urdf { file: String, message: String },
    /// A value parsed but is out of range or inconsistent.
    #[error("{file}: {field} = {value}: {reason}")]
    Invalid {
        file: String,
        field: String,
        value: String,
        reason: String,
    },
    /// A command-line argument is out of range.
    #[error("{argument} = {value}: {reason}")]
    Argument {
        argument: String,
        value: String,
        reason: String,
    },
    /// A peer (a PLC over ADS) is unreachable or refused a request.
    #[error("{peer}: {message}")]
    Peer { peer: String, message: String },
    /// A scenario's start puts the tip into the turbine, `depth_m` deep: `error` says where
    /// (an operability case whose sea does this fails, rather than its study).
    #[error("{error}")]
    StartsInTurbine { depth_m: f64, error: Box<Error> },
    /// A computation has no answer at this input (a singular Jacobian, an unreachable point).
    #[error("{0}")]
    Domain(String),
    /// A running simulation stopped: what did not converge or left the physical range,
    /// where and when.
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}

/// Why a running simulation stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimulationError {
    /// A circuit's pressure update did not converge, or a pressure left the physical range:
    /// the circuit, node, pressure and time.
    #[error(transparent)]
    Hydraulics(#[from] hydraulics::StateError),
    /// The plant's joints are not finite numbers.
    #[error("{backend} plant state is not finite at t = {time_s:.6} s: q = {q:?}")]
    NotFinite {
        backend: &'static str,
        time_s: f64,
        q: [f64; 3],
    },
    /// A simulated second took the hydraulics far more work than any shipped scenario's:
    /// the run stops rather than crawl on (each step is bounded; this bounds their sum).
    #[error(
        "{circuit} circuit: {iterations} Newton iterations in the simulated second to t = {time_s:.3} s, beyond the bound of {bound} (the shipped scenarios need at most {usual})"
    )]
    Overworked {
        circuit: &'static str,
        iterations: u64,
        bound: u64,
        usual: u64,
        time_s: f64,
    },
    /// The run was stopped from outside (Ctrl-C) before its end.
    #[error("{scenario}: interrupted at t = {time_s:.3} s")]
    Interrupted { scenario: String, time_s: f64 },
    /// A valve effort given to the simulation is not a number in [−1, 1].
    #[error("{axis} valve effort = {value} at t = {time_s:.6} s: must be a number within [-1, 1]")]
    BadEffort {
        axis: &'static str,
        value: f64,
        time_s: f64,
    },
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A hydraulic parameter out of range, found in `file`.
    pub fn parameter(file: &str, e: hydraulics::ParamError) -> Self {
        Self::invalid(
            file,
            hydraulics::parameters::sub_table(&e.component, &e.parameter),
            hydraulics::shown(e.value),
            e.reason,
        )
    }

    pub fn invalid(
        file: &str,
        field: impl Into<String>,
        value: impl fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        Error::Invalid {
            file: file.to_string(),
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    pub fn argument(
        argument: impl Into<String>,
        value: impl fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        Error::Argument {
            argument: argument.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    /// A TOML error, with the line its span starts on and its message folded to one line.
    pub fn toml(file: &str, text: &str, error: &toml::de::Error) -> Self {
        let line = error
            .span()
            .map(|span| text[..span.start.min(text.len())].matches('\n').count() + 1)
            .unwrap_or(1);
        Error::Syntax {
            file: file.to_string(),
            line,
            message: one_line(error.message()),
        }
    }
}

/// Folds a multi-line message into one line.
pub fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}
