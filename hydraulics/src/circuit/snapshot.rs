//! A circuit's state after a step as plain values: what a sensor, a plot or an alarm reads,
//! without a reference to the circuit.

use super::{Circuit, Flows, LinePoint, NodeRole, Work};
use crate::circuit::ActuatorMotion;

/// One circuit now, by node role (in [`NodeRole::ALL`]'s order).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CircuitSnapshot {
    /// Each role's node pressure, in Pa.
    pub pressures_pa: [f64; 5],
    /// The void each role's node holds (zero unless it cavitates), in m³.
    pub voids_m3: [f64; 5],
    /// Whether a role has a node of its own: an actuator port on a line without a
    /// counterbalance valve is its valve port's node, and is reported once.
    pub own_node: [bool; 5],
    /// The lowest and the highest node pressure, in Pa.
    pub lowest_pressure_pa: f64,
    pub highest_pressure_pa: f64,
    /// The voids of all nodes together, in m³.
    pub void_m3: f64,
    /// The supply the circuit is fed, in Pa.
    pub supply_pressure_pa: f64,
    /// The valve effort it stepped under, in [−1, 1], and where its spool is.
    pub valve_command: f64,
    pub spool_position: f64,
    /// The last step's flows, in m³/s.
    pub flows: Flows,
    /// Whether the circuit has cross-port reliefs.
    pub has_relief: bool,
    /// The actuator's end stops' force at its motion, in N (N·m for a motor).
    pub end_stop_force: f64,
    /// The work done so far (steps, Newton iterations, splits).
    pub work: Work,
    /// The flow out of a hole to tank (a burst hose) at each of the valve A, valve B,
    /// actuator A and actuator B points, in m³/s (zero without one).
    pub leak_flows_m3_s: [f64; 4],
}

/// What a signal of [`CircuitSnapshot::for_each_signal`] measures, and so its SI unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A node pressure, in Pa (the name ends in `_pressure_pa`).
    Pressure,
    /// The valve's command or spool position, in [−1, 1].
    Valve,
    /// A flow, in m³/s (`_m3_s`).
    Flow,
    /// A node's void, in m³ (`_void_m3`).
    Void,
}

impl Circuit {
    /// The state now, the end stops' force at `motion` (inlined: a caller that reads a few
    /// fields pays for those).
    #[inline]
    pub fn snapshot(&self, motion: &ActuatorMotion) -> CircuitSnapshot {
        let nodes = &self.pressure[..self.nodes.n];
        let own_node = NodeRole::ALL.map(|r| {
            let node = self.nodes.of(r);
            match r {
                NodeRole::ActuatorA => node != self.nodes.valve_a,
                NodeRole::ActuatorB => node != self.nodes.valve_b,
                _ => true,
            }
        });
        CircuitSnapshot {
            pressures_pa: self.pressures(),
            voids_m3: NodeRole::ALL.map(|r| self.cavity_m3[self.nodes.of(r)]),
            own_node,
            lowest_pressure_pa: nodes.iter().cloned().fold(f64::INFINITY, f64::min),
            highest_pressure_pa: nodes.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            void_m3: self.cavity_m3.iter().sum(),
            supply_pressure_pa: self.supply_pa,
            valve_command: self.command,
            spool_position: self.valve.spool.position,
            flows: self.flows,
            has_relief: self.relief.is_some(),
            end_stop_force: self.end_stop_force(motion),
            work: self.work,
            leak_flows_m3_s: if self.leaks.is_empty() {
                [0.0; 4]
            } else {
                LinePoint::ALL.map(|point| self.leak_flow(point).flow_m3_s)
            },
        }
    }
}

impl CircuitSnapshot {
    /// The actuator's A and B port pressures, in Pa.
    #[inline]
    pub fn actuator_pressures_pa(&self) -> [f64; 2] {
        [self.actuator_a_pressure_pa(), self.actuator_b_pressure_pa()]
    }

    #[inline]
    pub fn actuator_a_pressure_pa(&self) -> f64 {
        self.pressures_pa[NodeRole::ActuatorA as usize]
    }

    #[inline]
    pub fn actuator_b_pressure_pa(&self) -> f64 {
        self.pressures_pa[NodeRole::ActuatorB as usize]
    }

    /// The flow out of a hole to tank at `point`, in m³/s.
    #[inline]
    pub fn leak_flow_m3_s(&self, point: LinePoint) -> f64 {
        self.leak_flows_m3_s[point as usize]
    }

    /// Whether the cross-port relief passes flow (beyond `threshold_m3_s`).
    #[inline]
    pub fn relief_open(&self, threshold_m3_s: f64) -> bool {
        self.has_relief && self.flows.relief_a_to_b.abs() > threshold_m3_s
    }

    /// Every value with its name (SI units in the name) and quantity, for plots and logs:
    /// the node pressures (each node once), the valve, the flows, the voids.
    pub fn for_each_signal(&self, mut f: impl FnMut(&'static str, Quantity, f64)) {
        const PRESSURES: [&str; 5] = [
            "compensator_outlet_pressure_pa",
            "valve_a_pressure_pa",
            "valve_b_pressure_pa",
            "actuator_a_pressure_pa",
            "actuator_b_pressure_pa",
        ];
        const VOIDS: [&str; 5] = [
            "compensator_outlet_void_m3",
            "valve_a_void_m3",
            "valve_b_void_m3",
            "actuator_a_void_m3",
            "actuator_b_void_m3",
        ];
        for (r, name) in PRESSURES.iter().enumerate() {
            if self.own_node[r] {
                f(name, Quantity::Pressure, self.pressures_pa[r]);
            }
        }
        f("valve_command", Quantity::Valve, self.valve_command);
        f("spool_position", Quantity::Valve, self.spool_position);
        let fl = &self.flows;
        let flow = Quantity::Flow;
        f("supply_flow_m3_s", flow, fl.supply);
        f("valve_a_flow_m3_s", flow, fl.valve_a);
        f("valve_b_flow_m3_s", flow, fl.valve_b);
        f("actuator_a_flow_m3_s", flow, fl.actuator_a);
        f("actuator_b_flow_m3_s", flow, fl.actuator_b);
        if self.has_relief {
            f("relief_a_to_b_flow_m3_s", flow, fl.relief_a_to_b);
        }
        // The void a cavitating node holds (zero otherwise): what the 0.05 bar floor stands
        // for, to be seen rather than inferred from a pressure plateau.
        for (r, name) in VOIDS.iter().enumerate() {
            if self.own_node[r] {
                f(name, Quantity::Void, self.voids_m3[r]);
            }
        }
    }
}
