//! The hydraulic sections of `gangway.toml` (section 2.2, Table 3.3, appendix C.5-C.7).
//! Each table is declared once, in the `hydraulics` crate, with its file names, units and
//! ranges; this module names them as the file does.

pub use hydraulics::{
    CompensatorParams, CounterbalanceParams, CylinderCircuitParams, CylinderParams, EndStopParams,
    FluidParams, MotorCircuitParams, MotorParams, NominalFlow, ReliefParams, ValveDynamics,
};

/// `[slew]`: motor, slew gear, counterbalances, cross-port reliefs (appendix C.6).
pub type SlewCircuit = MotorCircuitParams;
/// `[telescope]`: motor, gear, winch drum, end stops (appendix C.7).
pub type TelescopeCircuit = MotorCircuitParams;
/// `[luffing]`: the cylinder and its counterbalance (appendix C.5).
pub type LuffingCircuit = CylinderCircuitParams;
