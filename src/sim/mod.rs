//! The simulation: one tick at a time, vessel → loads → contact → plant → hydraulics; the
//! plant backends, the contact, brakes, the three hydraulic circuits, the vessel's motion
//! and the waves that make it. What happened leaves through [`simulation::Outputs`].

pub mod brakes;
pub mod contact;
pub mod hydraulic_circuits;
pub mod motion6;
pub mod motion_feed;
pub mod motion_inputs;
pub mod motion_sampler;
pub mod plant;
pub mod simulation;
pub mod vessel_motion;
pub mod waves;
