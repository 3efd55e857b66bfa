//! What the gangway's sensors report: the simulation's state as a [`SensorFrame`] —
//! the joint encoders, the six actuator pressures, the bumper's load cell (the contact
//! force along the telescope, as appendix C.3 sends it) and the vessel's motion reference
//! unit — with the operator's panel as it stands.

use crate::base::axis::PerAxis;
use crate::control::{MotionReference, Operator, SensorFrame};
use crate::params::EncoderParams;
use crate::sim::simulation::Outputs;

/// The sensors' own properties.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sensors {
    /// Encoder steps (rad, rad, m); 0: exact.
    pub encoder_resolution: PerAxis<f64>,
}

impl Sensors {
    pub fn from_params(p: &EncoderParams) -> Sensors {
        Sensors {
            encoder_resolution: PerAxis::new(
                p.slew_resolution_rad,
                p.luff_resolution_rad,
                p.telescope_resolution_m,
            ),
        }
    }

    /// Samples the sensors, the encoders rounded to their steps.
    pub fn sample(&self, out: &Outputs, operator: Operator) -> SensorFrame {
        let q = out.joints.positions.as_vector();
        let v = &out.vessel;
        let d = v.dofs;
        // Euler rates are not what a motion reference unit integrates; it reports the body
        // rates and the velocity of its origin, which is what the vessel state carries.
        let w = v.angular_velocity_rad_s;
        let u = v.velocity_m_s;
        SensorFrame {
            time_s: out.time_s,
            encoders: PerAxis::from_fn(|a| {
                let (v, step) = (q[a.index()], self.encoder_resolution[a]);
                if step > 0.0 {
                    (v / step).round() * step
                } else {
                    v
                }
            }),
            pressures_pa: out.port_pressures_pa,
            supply_pressure_pa: out.supply_pressure_pa,
            bumper_force_n: out.contact.load_cell_force_n,
            motion_reference: MotionReference {
                pose: d,
                rates: [u.x, u.y, u.z, w.x, w.y, w.z],
            },
            operator,
            plant_alarms: 0,
        }
    }
}
