//! What a circuit is built from: its layout and its components' parameters, and how its
//! node pressures are advanced.

use crate::counterbalance_valve::CounterbalanceParams;
use crate::cylinder::CylinderParams;
use crate::end_stop::EndStopParams;
use crate::fluid::FluidParams;
use crate::motor::{MotorParams, Transmission};
use crate::orifice::NominalFlow;
use crate::pressure_compensator::CompensatorParams;
use crate::relief_valve::ReliefParams;
use crate::spool::ValveDynamics;

crate::parameters! {
    /// A motor circuit, slew or telescope (appendix C.6-C.7): counterbalance valves on
    /// both lines, cross-port reliefs. `[slew]`, `[telescope]`.
    pub struct MotorCircuitParams {
        /// Motor speed over output speed.
        gear_ratio = "gear_ratio" in Si, Within(0.001, 100000.0);
        /// Winch drum radius for a linear output (the telescope), in m.
        drum_radius_m ?= "drum_radius_m" in Si, Within(0.001, 10.0);
        /// Volume of every small node (section 3.2.2), in m³.
        node_volume_m3 = "node_volume_l" in Litre, Within(0.001, 10000.0);
        directional_valve: NominalFlow = "directional_valve";
        pressure_compensator: CompensatorParams = "pressure_compensator";
        /// The same valve on both lines.
        counterbalance: CounterbalanceParams = "counterbalance";
        /// Cross-port, both directions.
        relief: ReliefParams = "relief";
        motor: MotorParams = "motor";
        /// The output's end stops (the telescope's, appendix C.7), applied by the mechanics.
        end_stop ?: EndStopParams = "end_stop";
    }
}

impl MotorCircuitParams {
    /// The gear and, for a linear output, the drum.
    pub fn transmission(&self) -> Transmission {
        Transmission {
            gear_ratio: self.gear_ratio,
            drum_radius_m: self.drum_radius_m,
        }
    }
}

crate::parameters! {
    /// A cylinder circuit, the luffing (appendix C.5): a counterbalance valve on the
    /// piston (A) side, optionally one on the rod side. `[luffing]`.
    pub struct CylinderCircuitParams {
        /// Volume of every small node (section 3.2.2), in m³.
        node_volume_m3 = "node_volume_l" in Litre, Within(0.001, 10000.0);
        directional_valve: NominalFlow = "directional_valve";
        pressure_compensator: CompensatorParams = "pressure_compensator";
        /// On the piston (A) side.
        counterbalance: CounterbalanceParams = "counterbalance";
        /// On the rod (B) side too, if given (the spec has none).
        counterbalance_b ?: CounterbalanceParams = "counterbalance_b";
        cylinder: CylinderParams = "cylinder";
    }
}

/// Which circuit, with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CircuitLayout {
    Motor(MotorCircuitParams),
    Cylinder(CylinderCircuitParams),
}

/// Everything a circuit is built from, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct CircuitParams {
    /// The circuit's table, used in errors and signal paths ("slew", "luffing", …).
    pub name: String,
    pub fluid: FluidParams,
    /// Every directional valve's spool and lap (`[directional_valve]`).
    pub valve_dynamics: ValveDynamics,
    pub layout: CircuitLayout,
}

/// How the node pressures are advanced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Implicit Euler solved by Newton's method on the analytic Jacobian. A step whose
    /// Newton iteration has not converged after `max_iterations` (it can cycle across a
    /// valve's saturation) is split into two half steps, down to `1/2^max_splits` of it.
    Implicit {
        max_iterations: u32,
        /// Converged when no node pressure changes by more than this, in Pa.
        tolerance_pa: f64,
        max_splits: u32,
    },
    /// The spec's explicit Euler (section 3.3.2): needs steps near 1 µs.
    Explicit,
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::Implicit {
            max_iterations: 6,
            tolerance_pa: 100.0,
            max_splits: 8,
        }
    }
}
