//! A pose asked for at an edge (the command line's flags, the Python package's arguments):
//! in degrees and metres, checked against the model's joint limits and the heel's declared
//! range, each refusal naming the edge's own name for the value; in SI.

use crate::base::error::{Error, Result};
use crate::model::joints::JointPositions;
use crate::model::Model;
use crate::scenario::fields::{VESSEL_HEEL_DEG, VESSEL_TRIM_DEG};

/// A pose and the vessel's static attitude, as asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AskedPose {
    pub slew_deg: f64,
    pub luff_deg: f64,
    pub telescope_m: f64,
    pub heel_deg: f64,
    pub trim_deg: f64,
}

impl AskedPose {
    /// The joints and the heel and trim in radians, or the first value out of range,
    /// named by `names` (slew, luff, telescope, heel, trim).
    pub fn checked(&self, model: &Model, names: [&str; 5]) -> Result<(JointPositions, f64, f64)> {
        let q = JointPositions::new(
            self.slew_deg.to_radians(),
            self.luff_deg.to_radians(),
            self.telescope_m,
        );
        let deg = 180.0 / std::f64::consts::PI;
        model
            .mechanism
            .check_limits(&q, [(names[0], deg), (names[1], deg), (names[2], 1.0)])?;
        for (name, field, v) in [
            (names[3], VESSEL_HEEL_DEG, self.heel_deg),
            (names[4], VESSEL_TRIM_DEG, self.trim_deg),
        ] {
            field
                .check(v)
                .map_err(|why| Error::argument(name, v, why))?;
        }
        Ok((q, self.heel_deg.to_radians(), self.trim_deg.to_radians()))
    }
}
