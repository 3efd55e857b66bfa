//! `[brakes]`: the holding brakes' capacities and stiffness (not in the spec).

use serde::Deserialize;

/// `[brakes]` of `gangway.toml`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrakeParams {
    /// Slew brake's holding torque at the slew ring, in N·m.
    pub slew_capacity_n_m: f64,
    /// Its torsional stiffness, in N·m/rad.
    pub slew_stiffness_n_m_per_rad: f64,
    /// Its damping, in N·m·s/rad.
    pub slew_damping_n_m_s_per_rad: f64,
    /// Winch brake's holding force on the telescope, in N.
    pub telescope_capacity_n: f64,
    /// The rope's stiffness when the winch is held, in N/m.
    pub telescope_stiffness_n_per_m: f64,
    /// Its damping, in N·s/m.
    pub telescope_damping_n_s_per_m: f64,
}
