//! Pass or fail of one case: `model/operability/criteria.toml`, or the user's file.

use serde::{Deserialize, Serialize};

use crate::base::error::{Error, Result};

/// The criteria file shipped in `model/operability/`.
pub const EMBEDDED: &str = include_str!("../../../model/operability/criteria.toml");
pub const EMBEDDED_FILE: &str = "model/operability/criteria.toml (embedded)";

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Criteria {
    pub hover_error_max_mm: f64,
    pub valve_utilisation_max: f64,
    pub bumper_force_min_n: f64,
    pub bumper_force_max_n: f64,
    pub end_stop_hits_max: u32,
    pub relief_openings_max: u32,
}

impl Criteria {
    /// The shipped criteria.
    pub fn embedded() -> Criteria {
        Criteria::parse(EMBEDDED_FILE, EMBEDDED).expect("the shipped criteria are valid")
    }

    /// The shipped file's text, a starting point for one's own.
    pub fn embedded_text() -> &'static str {
        EMBEDDED
    }

    /// Reads and checks a criteria file.
    pub fn load(path: &std::path::Path) -> Result<Criteria> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            file: file.clone(),
            source,
        })?;
        Criteria::parse(&file, &text)
    }

    pub fn parse(file: &str, text: &str) -> Result<Criteria> {
        let c: Criteria = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        let positive = |field: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(
                    file,
                    field,
                    v,
                    "must be finite and positive",
                ))
            }
        };
        positive("hover_error_max_mm", c.hover_error_max_mm)?;
        positive("valve_utilisation_max", c.valve_utilisation_max)?;
        positive("bumper_force_max_n", c.bumper_force_max_n)?;
        if !(c.bumper_force_min_n.is_finite()
            && c.bumper_force_min_n >= 0.0
            && c.bumper_force_min_n < c.bumper_force_max_n)
        {
            return Err(Error::invalid(
                file,
                "bumper_force_min_n",
                c.bumper_force_min_n,
                "must be within [0, bumper_force_max_n)",
            ));
        }
        Ok(c)
    }
}
