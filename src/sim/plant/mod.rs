//! The plant: the gangway's mechanics on the moving vessel, behind one trait with two
//! backends, the rapier multibody ([`multibody`]) and the spec's equivalent-inertia model
//! ([`equivalent`]). Hydraulics, vessel motion and contact are shared by both.

pub mod convert;
pub mod equivalent;
pub mod multibody;

use hydraulics::{ActuatorLoad, ActuatorMotion};
use nalgebra::Vector3;

use crate::base::axis::PerAxis;
use crate::model::joints::JointPositions;
use crate::sim::vessel_motion::VesselState;

/// Which backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Backend {
    /// King, boom and telescope as a rapier multibody; feels the vessel's accelerations.
    Multibody,
    /// The spec's three 1-DOF models with hand-written inertias (appendix C.4); feels
    /// gravity's direction only.
    Equivalent,
}

impl Backend {
    /// This backend's plant at joint positions `q`, with `solver_iterations` for rapier.
    pub fn plant(
        &self,
        model: &crate::model::Model,
        q: &JointPositions,
        solver_iterations: usize,
    ) -> crate::base::error::Result<Box<dyn Plant>> {
        Ok(match self {
            Backend::Multibody => {
                Box::new(multibody::MultibodyPlant::new(model, q, solver_iterations)?)
            }
            Backend::Equivalent => Box::new(equivalent::EquivalentPlant::new(model, q)?),
        })
    }

    pub fn name(&self) -> &'static str {
        match self {
            Backend::Multibody => "multibody",
            Backend::Equivalent => "equivalent",
        }
    }
}

/// The three actuators' loads on the mechanics: slew torque (N·m, at the slew joint),
/// luff cylinder force (N, along the anchors, positive extends), telescope force (N,
/// along the boom, positive extends).
pub type ActuatorEfforts = PerAxis<ActuatorLoad>;

/// The three actuators' positions and velocities as the hydraulics see them: slew angle
/// (rad), luff cylinder stroke (m), telescope extension (m).
pub type ActuatorMotions = PerAxis<ActuatorMotion>;

/// Joint positions and velocities (order slew, luff, telescope).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointState {
    pub positions: JointPositions,
    /// rad/s, rad/s, m/s.
    pub velocities: [f64; 3],
}

/// The tip in the vessel frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TipState {
    /// Tip position, in m.
    pub position_m: Vector3<f64>,
    /// Tip velocity relative to the vessel, in m/s.
    pub velocity_m_s: Vector3<f64>,
}

/// One mechanics backend. `Send`, so that studies can run cases on threads.
pub trait Plant: Send {
    fn backend(&self) -> Backend;
    fn joints(&self) -> JointState;
    fn actuator_motions(&self) -> ActuatorMotions;
    fn tip(&self) -> TipState;
    /// Advances by `dt` under the actuators, a force on the tip (N, vessel frame), and
    /// the vessel's motion at the start of the step.
    fn step(
        &mut self,
        efforts: &ActuatorEfforts,
        tip_force_n: &Vector3<f64>,
        vessel: &VesselState,
        dt: f64,
    );
    /// The same plant, to go on from here as this one would (a clone of the run).
    fn boxed_clone(&self) -> Box<dyn Plant>;
}

impl Clone for Box<dyn Plant> {
    fn clone(&self) -> Box<dyn Plant> {
        self.boxed_clone()
    }
}
