//! Range checks for parameters read from a file: each failure names the file, the
//! field and the value.

use crate::error::{Error, Result};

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
        Error::invalid(self.file, self.path(field), value, reason)
    }

    pub fn finite(&self, field: &str, value: f64) -> Result<()> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(self.fail(field, value, "must be a finite number"))
        }
    }

    pub fn positive(&self, field: &str, value: f64) -> Result<()> {
        self.finite(field, value)?;
        if value > 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, value, "must be positive"))
        }
    }

    pub fn non_negative(&self, field: &str, value: f64) -> Result<()> {
        self.finite(field, value)?;
        if value >= 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, value, "must not be negative"))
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
