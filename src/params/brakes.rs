//! `[brakes]`: the holding brakes' capacities and stiffness (not in the spec).

hydraulics::parameters! {
    /// `[brakes]` of `gangway.toml`.
    pub struct BrakeParams {
        /// Slew brake's holding torque at the slew ring, in N·m.
        slew_capacity_n_m = "slew_capacity_n_m" in Si, Positive;
        /// Its torsional stiffness, in N·m/rad.
        slew_stiffness_n_m_per_rad = "slew_stiffness_n_m_per_rad" in Si, Positive;
        /// Its damping, in N·m·s/rad.
        slew_damping_n_m_s_per_rad = "slew_damping_n_m_s_per_rad" in Si, NonNegative;
        /// Winch brake's holding force on the telescope, in N.
        telescope_capacity_n = "telescope_capacity_n" in Si, Positive;
        /// The rope's stiffness when the winch is held, in N/m.
        telescope_stiffness_n_per_m = "telescope_stiffness_n_per_m" in Si, Positive;
        /// Its damping, in N·s/m.
        telescope_damping_n_s_per_m = "telescope_damping_n_s_per_m" in Si, NonNegative;
    }
}
