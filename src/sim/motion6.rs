//! The six degrees of freedom of the vessel's motion, with their rates and accelerations:
//! what every motion source gives ([`crate::sim::vessel_motion`], [`crate::sim::motion_feed`]).

/// Value, rate and acceleration of the six degrees of freedom (m, rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion6 {
    pub value: [f64; 6],
    pub rate: [f64; 6],
    pub acceleration: [f64; 6],
}
