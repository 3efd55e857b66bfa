//! The gangway's generalized coordinates, always in the order slew, luff, telescope.

use nalgebra::Vector3;
use serde::Serialize;

/// URDF names of the actuated joints, in coordinate order.
pub const ACTUATED_JOINTS: [&str; 3] = ["slew", "luff", "telescope"];

/// Joint positions: θ_slew, θ_boom and d_boom of Table 2.2.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct JointPositions {
    /// Slew angle about the vertical, positive counter-clockwise seen from above, in rad.
    pub slew_angle_rad: f64,
    /// Boom (luff) angle, positive = tip up, in rad.
    pub luff_angle_rad: f64,
    /// Telescope extension from retracted, in m.
    pub telescope_extension_m: f64,
}

impl JointPositions {
    pub fn new(slew_angle_rad: f64, luff_angle_rad: f64, telescope_extension_m: f64) -> Self {
        JointPositions {
            slew_angle_rad,
            luff_angle_rad,
            telescope_extension_m,
        }
    }

    pub fn as_vector(&self) -> Vector3<f64> {
        Vector3::new(
            self.slew_angle_rad,
            self.luff_angle_rad,
            self.telescope_extension_m,
        )
    }

    pub fn from_vector(q: &Vector3<f64>) -> Self {
        JointPositions::new(q[0], q[1], q[2])
    }
}
