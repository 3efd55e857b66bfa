//! The vessel's frame as the PLC reckons it from the motion reference unit (eq. 2.33).

use nalgebra::{Isometry3, Rotation3, Vector3};

use super::Plc;
use crate::control::SensorFrame;

/// The vessel's pose as the PLC reckons it, and the gangway's mounting on it.
pub(super) struct VesselFrame {
    /// World ← vessel (the spec's R_g^{w −1}).
    pub rotation: Rotation3<f64>,
    pub origin: Vector3<f64>,
    /// Vessel ← gangway.
    pub mounting: Isometry3<f64>,
}

impl VesselFrame {
    /// A gangway-frame point in the world (eq. 2.33).
    pub fn to_world(&self, p_g: &Vector3<f64>) -> Vector3<f64> {
        self.origin + self.rotation * (self.mounting * nalgebra::Point3::from(*p_g)).coords
    }

    /// A world point in the gangway frame.
    pub fn to_gangway(&self, p_w: &Vector3<f64>) -> Vector3<f64> {
        let p_v = self.rotation.inverse() * (p_w - self.origin);
        (self.mounting.inverse() * nalgebra::Point3::from(p_v)).coords
    }

    /// A world vector in the gangway frame.
    pub fn vector_to_gangway(&self, v_w: &Vector3<f64>) -> Vector3<f64> {
        self.mounting.rotation.inverse() * (self.rotation.inverse() * v_w)
    }
}

impl Plc {
    /// World ← vessel rotation and the vessel origin in the world, from the MRU.
    pub(super) fn vessel_frame(&self, f: &SensorFrame) -> VesselFrame {
        let d = f.motion_reference.pose;
        let r = if self.p.position.compensate_rotations {
            Rotation3::from_euler_angles(d[3], d[4], d[5])
        } else {
            Rotation3::identity()
        };
        VesselFrame {
            rotation: r,
            origin: Vector3::new(d[0], d[1], d[2]),
            mounting: self.design.mounting,
        }
    }
}
