//! The circuit's pressure nodes, and what each one is.

/// What a node is in the circuit (two roles share a node on a line without a
/// counterbalance valve: its valve port is its actuator port).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeRole {
    /// Between the pressure compensator and the directional valve's P port.
    CompensatorOutlet,
    /// The directional valve's A and B ports.
    ValveA,
    ValveB,
    /// The actuator's A and B ports (beyond the counterbalance valves).
    ActuatorA,
    ActuatorB,
}

impl NodeRole {
    /// Every role, in the order of [`crate::Circuit::pressures`].
    pub const ALL: [NodeRole; 5] = [
        NodeRole::CompensatorOutlet,
        NodeRole::ValveA,
        NodeRole::ValveB,
        NodeRole::ActuatorA,
        NodeRole::ActuatorB,
    ];

    /// The role's name, for signals and errors.
    pub fn name(self) -> &'static str {
        match self {
            NodeRole::CompensatorOutlet => "compensator_outlet",
            NodeRole::ValveA => "valve_a",
            NodeRole::ValveB => "valve_b",
            NodeRole::ActuatorA => "actuator_a",
            NodeRole::ActuatorB => "actuator_b",
        }
    }
}

/// Roles of the nodes; a line without counterbalance valve has valve_x == actuator_x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Nodes {
    pub n: usize,
    pub compensator_outlet: usize,
    pub valve_a: usize,
    pub valve_b: usize,
    pub actuator_a: usize,
    pub actuator_b: usize,
}

impl Nodes {
    /// The node of `role`.
    pub fn of(&self, role: NodeRole) -> usize {
        match role {
            NodeRole::CompensatorOutlet => self.compensator_outlet,
            NodeRole::ValveA => self.valve_a,
            NodeRole::ValveB => self.valve_b,
            NodeRole::ActuatorA => self.actuator_a,
            NodeRole::ActuatorB => self.actuator_b,
        }
    }

    /// The role of node `node` (its first role, for a node shared by two).
    pub fn role_of(&self, node: usize) -> NodeRole {
        NodeRole::ALL
            .into_iter()
            .find(|&r| self.of(r) == node)
            .unwrap_or(NodeRole::CompensatorOutlet)
    }
}
