//! A run in time: the rig (the plant side of a run), the runner's one stepping loop on
//! integer ticks, the link between plant and controller, the valve guard every command
//! frame passes on its way to the valves, the sensors that make the sensor frame, the
//! twin's own alarms, the faults a scenario plays and a step's plotted signals.

pub mod faults;
pub mod hover;
pub mod plant_alarms;
pub mod rig;
pub mod runner;
pub mod sensors;
pub mod signals;
pub mod valve_guard;
