//! The gangway's three circuits, built from the hydraulic sections of `gangway.toml`:
//! one [`hydraulics::Circuit`] type, three parameter sets (appendix C.5-C.7).
//!
//! - Slew: motor through the slew gear, counterbalance valves on both lines, cross-port
//!   reliefs, pressure compensator. Output: slew angle (rad) and torque (N·m).
//! - Luffing: cylinder (250/175 mm equivalent), counterbalance valve on the piston side,
//!   pressure compensator. Output: cylinder stroke (m) and force (N).
//! - Telescope: motor through its gear and winch drum, counterbalance valves, reliefs,
//!   pressure compensator. Output: telescope extension (m) and force (N).

use hydraulics::{Circuit, CircuitLayout, CircuitParams};

use crate::base::axis::PerAxis;
use crate::base::error::{Error, Result};
use crate::params::Params;

/// The three circuits, one per axis (the luff's is the luffing circuit).
pub type Circuits = PerAxis<Circuit>;

/// Parameters of each circuit, in SI, as `gangway.toml` gives them.
pub fn circuit_params(p: &Params) -> PerAxis<CircuitParams> {
    let circuit = |name: &str, layout| CircuitParams {
        name: name.to_string(),
        fluid: p.fluid,
        valve_dynamics: p.directional_valve,
        layout,
    };
    PerAxis::new(
        circuit("slew", CircuitLayout::Motor(p.slew)),
        circuit("luffing", CircuitLayout::Cylinder(p.luffing)),
        circuit("telescope", CircuitLayout::Motor(p.telescope)),
    )
}

impl Circuits {
    /// Builds the three circuits; `file` names the parameter file in errors.
    pub fn from_params(p: &Params, file: &str) -> Result<Circuits> {
        let wrap = |e| Error::parameter(file, e);
        let c = circuit_params(p);
        Ok(PerAxis::new(
            Circuit::new(&c.slew).map_err(wrap)?,
            Circuit::new(&c.luff).map_err(wrap)?,
            Circuit::new(&c.telescope).map_err(wrap)?,
        ))
    }
}
