//! Range checks for parameters read from a file: each failure names the file, the
//! field and the value. Every check has bounds: a number larger than [`MAX_MAGNITUDE`] in
//! the file's unit is a typo, not a gangway, and would take the simulation out of the
//! numbers it can represent.

use crate::base::error::{Error, Result};

/// The largest magnitude any parameter may have, in its file's unit.
pub const MAX_MAGNITUDE: f64 = 1e12;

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

    /// A positive number, normal (not a subnormal), up to [`MAX_MAGNITUDE`].
    pub fn positive(&self, field: &str, value: f64) -> Result<()> {
        if value.is_normal() && value > 0.0 && value <= MAX_MAGNITUDE {
            Ok(())
        } else {
            Err(self.fail(
                field,
                value,
                format!("must be a positive number up to {MAX_MAGNITUDE:e}"),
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

    /// `small < large`, both fields of this table.
    pub fn less(&self, small: (&str, f64), large: (&str, f64)) -> Result<()> {
        if small.1 < large.1 {
            Ok(())
        } else {
            Err(self.fail(
                small.0,
                small.1,
                format!("must be smaller than {} = {}", self.path(large.0), large.1),
            ))
        }
    }
}
