//! Range checks for parameters read from a file: each failure names the file, the
//! field and the value. Every check has bounds: a number larger than [`MAX_MAGNITUDE`] in
//! the file's unit is a typo, not a gangway, and would take the simulation out of the
//! numbers it can represent.

use crate::base::error::{Error, Result};

pub use hydraulics::parameters::MAX_MAGNITUDE;

/// Checks the fields of one file; `prefix` is the dotted path of the table being checked.
pub struct Checker<'a> {
    file: &'a str,
    prefix: String,
}

impl<'a> Checker<'a> {
    pub fn new(file: &'a str) -> Self {
        Checker {
            file,
            prefix: String::new(),
        }
    }

    /// A checker for the sub-table `name`.
    pub fn table(&self, name: &str) -> Checker<'a> {
        let prefix = if self.prefix.is_empty() {
            name.to_string()
        } else {
            format!("{}.{}", self.prefix, name)
        };
        Checker {
            file: self.file,
            prefix,
        }
    }

    fn path(&self, field: &str) -> String {
        if self.prefix.is_empty() {
            field.to_string()
        } else {
            format!("{}.{}", self.prefix, field)
        }
    }

    pub fn fail(&self, field: &str, value: f64, reason: impl Into<String>) -> Error {
        Error::invalid(
            self.file,
            self.path(field),
            hydraulics::shown(value),
            reason,
        )
    }

    /// A finite number within ±[`MAX_MAGNITUDE`].
    pub fn finite(&self, field: &str, value: f64) -> Result<()> {
        if value.is_finite() && value.abs() <= MAX_MAGNITUDE {
            Ok(())
        } else {
            Err(self.fail(
                field,
                value,
                format!("must be a finite number within ±{MAX_MAGNITUDE:e}"),
            ))
        }
    }

    /// Zero, or a positive normal number up to [`MAX_MAGNITUDE`].
    pub fn non_negative(&self, field: &str, value: f64) -> Result<()> {
        if value == 0.0 || value.is_normal() && value > 0.0 && value <= MAX_MAGNITUDE {
            Ok(())
        } else {
            Err(self.fail(
                field,
                value,
                format!("must be zero or a positive number up to {MAX_MAGNITUDE:e}"),
            ))
        }
    }

    /// `lo <= value <= hi`.
    pub fn within(&self, field: &str, value: f64, lo: f64, hi: f64) -> Result<()> {
        self.finite(field, value)?;
        if (lo..=hi).contains(&value) {
            Ok(())
        } else {
            Err(self.fail(field, value, format!("must be within [{lo}, {hi}]")))
        }
    }
}
