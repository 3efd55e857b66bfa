//! One valve-controlled actuator circuit, assembled from parameters; the gangway uses it
//! three times (slew, luffing, telescope: section 3.2.2, appendix C.5-C.7).
//!
//! ```text
//! supply ─ pressure compensator ─(P)─ 4/3 valve ─(valve A)─ [counterbalance A] ─(actuator A)─┐
//!                 ▲ load sense ────────┘   │     └(valve B)─ [counterbalance B] ─(actuator B)─┤ motor or
//!                                         tank                  [cross-port reliefs A⇄B] ─────┘ cylinder
//! ```
//!
//! A line without a counterbalance valve joins its valve port to the actuator directly
//! (one node). Each step follows the spec's five steps (section 3.3.2): port pressures from
//! the nodes, the spool, the component flows, the flow balance, the pressure update (see
//! [`crate::network`] for the update).

mod balance;
mod integration;
mod load;
mod nodes;
mod params;
mod power;
mod snapshot;

pub use balance::Flows;
pub use load::{ActuatorLoad, ActuatorMotion};
pub use nodes::NodeRole;
pub use params::{
    CircuitLayout, CircuitParams, CylinderCircuitParams, Integrator, MotorCircuitParams,
};
pub use power::{Power, Work};
pub use snapshot::{CircuitSnapshot, Quantity};

use crate::counterbalance_valve::CounterbalanceValve;
use crate::cylinder::Cylinder;
use crate::directional_valve::DirectionalValve;
use crate::error::{ParamError, StateError};
use crate::fluid::Fluid;
use crate::motor::{Motor, Transmission};
use crate::network::MAX_NODES;
use crate::orifice::Orifice;
use crate::parameters::sub_table;
use crate::pressure_compensator::PressureCompensator;
use crate::relief_valve::ReliefValve;
use crate::volume::Volume;
use nodes::Nodes;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Actuator {
    Motor {
        motor: Motor,
        transmission: Transmission,
    },
    Cylinder(Cylinder),
}

/// A valve-controlled actuator circuit.
#[derive(Debug, Clone)]
pub struct Circuit {
    name: String,
    fluid: Fluid,
    supply_pa: f64,
    /// The supply pressure it was built with: a pressure ten times this is a runaway (a
    /// supply that has been lost does not lower the bound).
    rated_supply_pa: f64,
    /// The power unit's outlet check valve is closed: nothing flows back into it.
    supply_check_closed: bool,
    tank_pa: f64,
    node_volume: Volume,
    compensator: PressureCompensator,
    valve: DirectionalValve,
    counterbalance: [Option<CounterbalanceValve>; 2],
    relief: Option<ReliefValve>,
    actuator: Actuator,
    nodes: Nodes,
    pressure: [f64; MAX_NODES],
    /// Vapour/air void in each node, in m³: the volume the oil would have needed to stay
    /// above the cavitation floor. A node with a void sits at the floor until inflow fills it.
    cavity_m3: [f64; MAX_NODES],
    integrator: Integrator,
    time_s: f64,
    command: f64,
    motion: ActuatorMotion,
    flows: Flows,
    work: Work,
    /// The node that moved most in the last Newton iteration.
    unsettled: usize,
    /// Pressure change per second over the last step, for the Newton predictor.
    rate: [f64; MAX_NODES],
    /// Why the last Newton iteration gave up, if it left the physical range.
    last_failure: Option<StateError>,
    /// Holes to tank (a burst hose): (node, orifice).
    leaks: Vec<(usize, Orifice)>,
    /// The spool is stuck where it is: commands do not move it.
    spool_stuck: bool,
    /// The inputs under which the last step left the state as it found it: the same inputs
    /// again step nothing. Cleared by whatever else changes the circuit.
    at_rest: Option<integration::RestInputs>,
}

/// A place in the circuit a fault can act on: a line (A or B) on the valve's side of its
/// counterbalance valve or on the actuator's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinePoint {
    ValveA,
    ValveB,
    ActuatorA,
    ActuatorB,
}

impl LinePoint {
    pub const ALL: [LinePoint; 4] = [
        LinePoint::ValveA,
        LinePoint::ValveB,
        LinePoint::ActuatorA,
        LinePoint::ActuatorB,
    ];
}

/// Flow through a leak at one node, for checks: (node pressure, flow out), in Pa and m³/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LeakFlow {
    pub pressure_pa: f64,
    pub flow_m3_s: f64,
}

/// How much more compliant than its oil a node with a void is: it takes the step's flow at
/// the floor pressure (the void's volume balance is settled after the step).
const CAVITY_COMPLIANCE: f64 = 1e9;

impl Circuit {
    /// Builds the circuit; a parameter out of range is reported with its table
    /// (`fluid`, `directional_valve` or the circuit's) and its name in the file.
    pub fn new(p: &CircuitParams) -> Result<Circuit, ParamError> {
        let name = p.name.as_str();
        let table = |t: &str| sub_table(name, t);
        p.fluid.check("fluid")?;
        let (node_volume_m3, nominal, compensator, counterbalance) = match &p.layout {
            CircuitLayout::Motor(m) => {
                m.check(name)?;
                (
                    m.node_volume_m3,
                    &m.directional_valve,
                    &m.pressure_compensator,
                    &m.counterbalance,
                )
            }
            CircuitLayout::Cylinder(c) => {
                c.check(name)?;
                (
                    c.node_volume_m3,
                    &c.directional_valve,
                    &c.pressure_compensator,
                    &c.counterbalance,
                )
            }
        };
        let valve = DirectionalValve::new(&table("directional_valve"), nominal, &p.valve_dynamics)?;
        let compensator = PressureCompensator::new(&table("pressure_compensator"), compensator)?;
        let cbv = CounterbalanceValve::new(&table("counterbalance"), counterbalance)?;
        let (cbv_a, cbv_b, relief, actuator) = match &p.layout {
            CircuitLayout::Motor(m) => (
                Some(cbv),
                Some(cbv),
                Some(ReliefValve::new(&table("relief"), &m.relief)?),
                Actuator::Motor {
                    motor: Motor::new(&table("motor"), &m.motor)?,
                    transmission: m.transmission(),
                },
            ),
            CircuitLayout::Cylinder(c) => (
                Some(cbv),
                c.counterbalance_b
                    .as_ref()
                    .map(|b| CounterbalanceValve::new(&table("counterbalance_b"), b))
                    .transpose()?,
                None,
                Actuator::Cylinder(Cylinder::new(&table("cylinder"), &c.cylinder)?),
            ),
        };
        // Nodes: P, valve A, [actuator A], valve B, [actuator B].
        let mut n = 0;
        let mut next = || {
            n += 1;
            n - 1
        };
        let compensator_outlet = next();
        let valve_a = next();
        let actuator_a = if cbv_a.is_some() { next() } else { valve_a };
        let valve_b = next();
        let actuator_b = if cbv_b.is_some() { next() } else { valve_b };
        let nodes = Nodes {
            n,
            compensator_outlet,
            valve_a,
            valve_b,
            actuator_a,
            actuator_b,
        };
        Ok(Circuit {
            name: p.name.clone(),
            fluid: p.fluid.fluid(),
            supply_pa: p.fluid.supply_pressure_pa,
            rated_supply_pa: p.fluid.supply_pressure_pa,
            supply_check_closed: false,
            tank_pa: p.fluid.tank_pressure_pa,
            node_volume: Volume::new(node_volume_m3),
            compensator,
            valve,
            counterbalance: [cbv_a, cbv_b],
            relief,
            actuator,
            nodes,
            pressure: [p.fluid.tank_pressure_pa; MAX_NODES],
            cavity_m3: [0.0; MAX_NODES],
            integrator: Integrator::default(),
            time_s: 0.0,
            command: 0.0,
            motion: ActuatorMotion::default(),
            flows: Flows::default(),
            work: Work::default(),
            unsettled: 0,
            rate: [0.0; MAX_NODES],
            last_failure: None,
            leaks: Vec::new(),
            spool_stuck: false,
            at_rest: None,
        })
    }

    /// The supply pressure (the power unit's), in Pa.
    pub fn supply_pressure_pa(&self) -> f64 {
        self.supply_pa
    }

    /// Feeds the circuit from a power unit's outlet (one that trips or recovers): its
    /// pressure, held at or above the tank pressure, and its check valve.
    pub fn set_supply(&mut self, outlet: crate::power_unit::Outlet) {
        self.supply_pa = outlet.pressure_pa.max(self.tank_pa);
        self.supply_check_closed = outlet.check_closed;
    }

    /// The tank pressure, in Pa.
    pub fn tank_pressure_pa(&self) -> f64 {
        self.tank_pa
    }

    fn node_of(&self, point: LinePoint) -> usize {
        match point {
            LinePoint::ValveA => self.nodes.valve_a,
            LinePoint::ValveB => self.nodes.valve_b,
            LinePoint::ActuatorA => self.nodes.actuator_a,
            LinePoint::ActuatorB => self.nodes.actuator_b,
        }
    }

    /// Opens (`Some`) or closes (`None`) a hole to tank at `point`: a burst hose. The
    /// orifice law is the circuit's own (eq. 2.48-2.50, laminar near Δp = 0).
    pub fn set_leak(&mut self, point: LinePoint, hole: Option<Orifice>) {
        self.at_rest = None;
        let node = self.node_of(point);
        self.leaks.retain(|(n, _)| *n != node);
        if let Some(o) = hole {
            self.leaks.push((node, o));
        }
    }

    /// The flow out of the hole at `point` at the current pressures (zero without one).
    pub fn leak_flow(&self, point: LinePoint) -> LeakFlow {
        let node = self.node_of(point);
        let p = self.pressure[node];
        let flow_m3_s = self
            .leaks
            .iter()
            .filter(|(n, _)| *n == node)
            .map(|(_, o)| o.flow(1.0, p - self.tank_pa).flow_m3_s)
            .sum();
        LeakFlow {
            pressure_pa: p,
            flow_m3_s,
        }
    }

    /// Sticks the spool where it is (`true`) or frees it.
    pub fn set_spool_stuck(&mut self, stuck: bool) {
        self.at_rest = None;
        self.spool_stuck = stuck;
    }

    /// The spool's step: none while it is stuck.
    fn advance_spool(&mut self, command: f64, dt: f64) {
        if !self.spool_stuck {
            self.valve.spool.advance(command, dt);
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn set_integrator(&mut self, integrator: Integrator) {
        self.at_rest = None;
        self.integrator = integrator;
    }

    /// Whether the last step left the circuit as it found it, so that a step under the same
    /// inputs is skipped (it would change nothing, bit for bit).
    pub fn at_rest(&self) -> bool {
        self.at_rest.is_some()
    }

    /// Simulated time of this circuit, in s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Pressures by role: compensator outlet, valve A, valve B, actuator A, actuator B, in Pa.
    pub fn pressures(&self) -> [f64; 5] {
        NodeRole::ALL.map(|r| self.pressure[self.nodes.of(r)])
    }

    pub fn actuator_a_pressure_pa(&self) -> f64 {
        self.pressure[self.nodes.actuator_a]
    }

    pub fn actuator_b_pressure_pa(&self) -> f64 {
        self.pressure[self.nodes.actuator_b]
    }

    pub fn spool_position(&self) -> f64 {
        self.valve.spool.position
    }

    pub fn flows(&self) -> Flows {
        self.flows
    }

    /// Sets every node to `p_pa`.
    pub fn set_all_pressures(&mut self, p_pa: f64) {
        self.at_rest = None;
        self.pressure = [p_pa; MAX_NODES];
        self.cavity_m3 = [0.0; MAX_NODES];
    }

    /// The void in each node (node order), in m³: zero unless the node cavitates.
    pub fn cavities_m3(&self) -> [f64; MAX_NODES] {
        self.cavity_m3
    }

    /// Number of pressure nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.n
    }

    /// Node pressures in node order, in Pa.
    pub fn node_pressures(&self) -> [f64; MAX_NODES] {
        self.pressure
    }
}
