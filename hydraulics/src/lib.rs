//! A fluid-power component library and the valve-controlled actuator circuit built from
//! it. It knows nothing about rapier, rerun or the gangway.
//!
//! Sources: section 2.2, section 3.2.2, Table 3.3 and appendix C.5-C.9 of the spec
//! (`../shared/seeds/000_fc3de8abb60f742c.txt`). Every component has the same shape, as in
//! Hopsan: parameters declared once ([`parameters!`]: SI inside, the file's name and unit,
//! one range) and checked at construction, state, and one
//! flow function that also gives its slopes, so that the circuit can take a
//! linearised-implicit step ([`network`]). Pressures are absolute, in Pa.
//!
//! | component | file | equations |
//! | --- | --- | --- |
//! | turbulent orifice, laminar near Δp = 0 | [`orifice`] | 2.48-2.50 |
//! | volume (capacitance), optional entrained air | [`volume`], [`fluid`] | 2.51 |
//! | 4/3 directional valve, lap, load sense | [`directional_valve`] | 2.53-2.57 |
//! | spool dynamics | [`spool`] | 2.52 |
//! | check valve | [`check_valve`] | 2.58 |
//! | counterbalance valve | [`counterbalance_valve`] | 2.59 |
//! | pressure compensator | [`pressure_compensator`] | 2.60 |
//! | relief valve | [`relief_valve`] | 2.61 |
//! | motor, gear, winch drum | [`motor`] | 2.62-2.66, 2.46-2.47 |
//! | double-acting cylinder | [`cylinder`] | 2.67-2.75 |
//! | end stops | [`end_stop`] | appendix C.7 |
//! | the circuit | [`circuit`] | section 3.3.2 |

pub mod check_valve;
pub mod circuit;
pub mod counterbalance_valve;
pub mod cylinder;
pub mod directional_valve;
pub mod end_stop;
pub mod error;
pub mod flow;
pub mod fluid;
pub mod mass_load;
pub mod motor;
pub mod network;
pub mod orifice;
pub mod parameters;
pub mod power_unit;
pub mod pressure_compensator;
pub mod relief_valve;
pub mod spool;
pub mod volume;

pub use circuit::{
    ActuatorLoad, ActuatorMotion, Circuit, CircuitLayout, CircuitParams, CircuitSnapshot,
    CylinderCircuitParams, Integrator, LeakFlow, LinePoint, MotorCircuitParams, Power, Work,
};
pub use counterbalance_valve::CounterbalanceParams;
pub use cylinder::CylinderParams;
pub use end_stop::EndStopParams;
pub use error::{shown, ParamError, StateError};
pub use fluid::{Fluid, FluidParams};
pub use motor::MotorParams;
pub use orifice::NominalFlow;
pub use power_unit::PowerUnit;
pub use pressure_compensator::CompensatorParams;
pub use relief_valve::ReliefParams;
pub use spool::ValveDynamics;
