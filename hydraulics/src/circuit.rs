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

use crate::counterbalance_valve::{CounterbalanceParams, CounterbalanceValve};
use crate::cylinder::{Cylinder, CylinderParams};
use crate::directional_valve::{DirectionalValve, LoadSense};
use crate::end_stop::EndStopParams;
use crate::error::{ParamError, StateError};
use crate::flow::PortFlow;
use crate::fluid::{Fluid, FluidParams, CAVITATION_FLOOR_PA};
use crate::motor::{Motor, MotorParams, Transmission};
use crate::network::{solve_shifted, Balance, FIXED, MAX_NODES};
use crate::orifice::{NominalFlow, Orifice};
use crate::parameters::sub_table;
use crate::pressure_compensator::{CompensatorParams, PressureCompensator};
use crate::relief_valve::{ReliefParams, ReliefValve};
use crate::spool::ValveDynamics;
use crate::volume::Volume;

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

/// Work counters, for benchmarks and tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Work {
    /// Steps taken (calls of [`Circuit::step`]).
    pub steps: u64,
    /// Newton iterations (flow evaluations with a linear solve).
    pub iterations: u64,
    /// Sub-steps added by splitting.
    pub splits: u64,
    /// Finest sub-steps that needed the long Newton iteration.
    pub rescues: u64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Actuator {
    Motor {
        motor: Motor,
        transmission: Transmission,
    },
    Cylinder(Cylinder),
}

/// Roles of the nodes; a line without counterbalance valve has valve_x == actuator_x.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Nodes {
    n: usize,
    compensator_outlet: usize,
    valve_a: usize,
    valve_b: usize,
    actuator_a: usize,
    actuator_b: usize,
}

/// The actuator's state, given by the mechanics each step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ActuatorMotion {
    /// Output position: rad or m at the gear/drum output; m of stroke for a cylinder.
    pub position: f64,
    /// Output velocity: rad/s or m/s.
    pub velocity: f64,
}

/// Flows of the last step (evaluated at its start), in m³/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Flows {
    pub supply: f64,
    /// Into the tank, through the valve's A-T and B-T paths.
    pub tank: f64,
    /// Power lost in every path (orifices, valves, the motor's leakage): Σ Q Δp, in W.
    pub dissipation_w: f64,
    pub valve_a: f64,
    pub valve_b: f64,
    pub actuator_a: f64,
    pub actuator_b: f64,
    pub relief_a_to_b: f64,
}

/// Where the circuit's power goes, at one instant, in W: what the pump delivers less what
/// returns to tank is what the actuator takes, what the paths dissipate, and the rate of
/// change of the energy stored in the compressed oil.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Power {
    /// p_supply · Q_supply.
    pub supply_w: f64,
    /// p_tank · Q_tank.
    pub tank_w: f64,
    /// Delivered to the mechanics: (p_A A_A − p_B A_B) ẋ, or Δp D ω at the motor shaft.
    pub actuator_w: f64,
    /// Lost in the paths: Σ Q Δp over compensator, valve, counterbalances, checks, reliefs
    /// and the motor's volumetric loss.
    pub dissipation_w: f64,
}

/// The actuator's load on the mechanics, split so that a caller may treat friction
/// implicitly: effort(v) = pressure_effort − coulomb·tanh(v/friction_velocity) − viscous·v.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorLoad {
    /// Pressure force or torque at the output, in N or N·m.
    pub pressure_effort: f64,
    /// Coulomb friction magnitude at the output, in N or N·m.
    pub coulomb_friction: f64,
    /// Velocity scale of the friction's tanh, in m/s or rad/s.
    pub friction_velocity: f64,
    /// Viscous friction at the output, in N·s/m or N·m·s/rad.
    pub viscous_friction: f64,
}

impl ActuatorLoad {
    /// Total effort at output velocity `v`.
    #[inline]
    pub fn effort(&self, v: f64) -> f64 {
        self.pressure_effort
            - self.coulomb_friction * (v / self.friction_velocity).tanh()
            - self.viscous_friction * v
    }

    /// The velocity after `dt` of a mass `mass` moving at `v0` under this load plus
    /// `other_force`, with the friction taken implicitly:
    /// m (v − v₀)/dt = F + pressure_effort − F_c tanh(v/v_s) − c v.
    ///
    /// The friction's tanh is far too steep for an explicit step (the slew's is 10 kN·m
    /// over 2 µrad/s): explicitly, a held joint chatters. The residual is increasing in v, so
    /// a Newton iteration kept inside its bracket always converges.
    pub fn implicit_velocity(&self, mass: f64, v0: f64, other_force: f64, dt: f64) -> f64 {
        let m_dt = mass / dt;
        let drive = m_dt * v0 + other_force + self.pressure_effort;
        let denom = m_dt + self.viscous_friction;
        let fc = self.coulomb_friction;
        let (mut lo, mut hi) = ((drive - fc) / denom, (drive + fc) / denom);
        if fc == 0.0 {
            return lo;
        }
        let vs = self.friction_velocity;
        let residual = |v: f64| denom * v - drive + fc * (v / vs).tanh();
        // Start where the answer is: stuck (tanh linear) or sliding (tanh saturated).
        let stuck = drive / (denom + fc / vs);
        let mut v = if stuck.abs() < vs {
            stuck
        } else {
            (drive - fc * drive.signum()) / denom
        }
        .clamp(lo, hi);
        for _ in 0..60 {
            let t = (v / vs).tanh();
            let r = denom * v - drive + fc * t;
            if r == 0.0 {
                return v;
            }
            if r > 0.0 {
                hi = v;
            } else {
                lo = v;
            }
            let slope = denom + fc * (1.0 - t * t) / vs;
            let mut next = v - r / slope;
            if !(next >= lo && next <= hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - v).abs() <= 1e-14 * (1.0 + v.abs()) || hi - lo <= 1e-15 * (1.0 + v.abs()) {
                return next;
            }
            v = next;
        }
        debug_assert!(residual(v).is_finite());
        v
    }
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

/// Flow through a leak at one node, for checks: (node pressure, flow out), in Pa and m³/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LeakFlow {
    pub pressure_pa: f64,
    pub flow_m3_s: f64,
}

/// How much more compliant than its oil a node with a void is: it takes the step's flow at
/// the floor pressure (the void's volume balance is settled after the step).
const CAVITY_COMPLIANCE: f64 = 1e9;

/// Node names, by role, for signals and errors.
const NODE_NAMES: [&str; 5] = [
    "compensator_outlet",
    "valve_a",
    "valve_b",
    "actuator_a",
    "actuator_b",
];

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
        })
    }

    /// The supply pressure (the power unit's), in Pa.
    pub fn supply_pressure_pa(&self) -> f64 {
        self.supply_pa
    }

    /// Sets the supply pressure (a power unit that trips or recovers), in Pa; it is held
    /// at or above the tank pressure.
    pub fn set_supply_pressure_pa(&mut self, p_pa: f64) {
        self.supply_pa = p_pa.max(self.tank_pa);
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
        self.spool_stuck = stuck;
    }

    /// The spool's step: none while it is stuck.
    fn advance_spool(&mut self, command: f64, dt: f64) {
        if !self.spool_stuck {
            self.valve.spool.advance(command, dt);
        }
    }

    /// Whether the cross-port relief passes flow now (beyond `threshold_m3_s`).
    pub fn relief_open(&self, threshold_m3_s: f64) -> bool {
        self.relief.is_some() && self.flows.relief_a_to_b.abs() > threshold_m3_s
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn set_integrator(&mut self, integrator: Integrator) {
        self.integrator = integrator;
    }

    /// Simulated time of this circuit, in s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    fn role_index(&self, role: usize) -> usize {
        let n = &self.nodes;
        [
            n.compensator_outlet,
            n.valve_a,
            n.valve_b,
            n.actuator_a,
            n.actuator_b,
        ][role]
    }

    /// Pressures by role: compensator outlet, valve A, valve B, actuator A, actuator B, in Pa.
    pub fn pressures(&self) -> [f64; 5] {
        std::array::from_fn(|r| self.pressure[self.role_index(r)])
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
        self.pressure = [p_pa; MAX_NODES];
        self.cavity_m3 = [0.0; MAX_NODES];
    }

    /// The void in each node (node order), in m³: zero unless the node cavitates.
    pub fn cavities_m3(&self) -> [f64; MAX_NODES] {
        self.cavity_m3
    }

    /// Sets the actuator port pressures so that the pressure effort at rest is `effort`
    /// (N or N·m at the output), the other side at tank: a held load's initial state.
    pub fn preload(&mut self, effort: f64) {
        let t = self.tank_pa;
        let (a, b) = match &self.actuator {
            Actuator::Cylinder(c) => {
                if effort >= 0.0 {
                    ((effort + t * c.annulus_area_m2) / c.piston_area_m2, t)
                } else {
                    (t, (-effort + t * c.piston_area_m2) / c.annulus_area_m2)
                }
            }
            Actuator::Motor {
                motor,
                transmission,
            } => {
                let dp = effort / transmission.output_effort(motor.displacement_m3_rad);
                if dp >= 0.0 {
                    (t + dp, t)
                } else {
                    (t, t - dp)
                }
            }
        };
        self.pressure[self.nodes.actuator_a] = a;
        self.pressure[self.nodes.actuator_b] = b;
        self.cavity_m3[self.nodes.actuator_a] = 0.0;
        self.cavity_m3[self.nodes.actuator_b] = 0.0;
    }

    /// The mechanical load of the actuator at the current pressures, for `motion`.
    pub fn actuator_load(&self, motion: &ActuatorMotion) -> ActuatorLoad {
        let (pa, pb) = (self.actuator_a_pressure_pa(), self.actuator_b_pressure_pa());
        match &self.actuator {
            Actuator::Cylinder(c) => {
                let f = c.pressure_force(pa, pb);
                ActuatorLoad {
                    pressure_effort: f + c.end_stops.force(motion.position, motion.velocity),
                    coulomb_friction: c.friction_scale(f),
                    friction_velocity: c.friction_velocity_m_s,
                    viscous_friction: 0.0,
                }
            }
            Actuator::Motor {
                motor,
                transmission,
            } => {
                let k = transmission.shaft_speed(1.0);
                ActuatorLoad {
                    pressure_effort: transmission.output_effort(motor.pressure_torque(pa - pb)),
                    coulomb_friction: transmission.output_effort(motor.coulomb_torque(pa - pb)),
                    friction_velocity: motor.friction_velocity_rad_s / k,
                    viscous_friction: k * k * motor.viscous_friction_nm_s,
                }
            }
        }
    }

    /// The force of a cylinder's end-of-stroke stops at `motion` (part of
    /// [`Circuit::actuator_load`]'s effort), in N; 0 for a motor.
    pub fn end_stop_force(&self, motion: &ActuatorMotion) -> f64 {
        match &self.actuator {
            Actuator::Cylinder(c) => c.end_stops.force(motion.position, motion.velocity),
            Actuator::Motor { .. } => 0.0,
        }
    }

    /// Capacitance of each node at pressures `p`.
    fn capacitances(&self, p: &[f64; MAX_NODES]) -> [f64; MAX_NODES] {
        let mut c = [0.0; MAX_NODES];
        for (i, ci) in c.iter_mut().enumerate().take(self.nodes.n) {
            *ci = self.node_volume.capacitance(&self.fluid, p[i]);
        }
        if let Actuator::Cylinder(cyl) = &self.actuator {
            let (va, vb) = cyl.volumes(self.motion.position);
            let (a, b) = (self.nodes.actuator_a, self.nodes.actuator_b);
            c[a] = va / self.fluid.effective_bulk_modulus(p[a]);
            c[b] = vb / self.fluid.effective_bulk_modulus(p[b]);
        }
        c
    }

    /// Net node inflows and their Jacobian at node pressures `p` (node order, `node_count`
    /// of them) with the circuit's current spool and motion: for checking the slopes.
    pub fn balance_at(&self, p: &[f64; MAX_NODES]) -> Balance {
        self.balance(p, &mut Flows::default())
    }

    /// Number of pressure nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.n
    }

    /// Node pressures in node order, in Pa.
    pub fn node_pressures(&self) -> [f64; MAX_NODES] {
        self.pressure
    }

    /// Steps 1, 3 and 4: every component's flow at pressures `p`, and the balance.
    fn balance(&self, p: &[f64; MAX_NODES], flows: &mut Flows) -> Balance {
        let nd = &self.nodes;
        let mut bal = Balance::new(nd.n);
        let (pp, pva, pvb, paa, pab) = (
            p[nd.compensator_outlet],
            p[nd.valve_a],
            p[nd.valve_b],
            p[nd.actuator_a],
            p[nd.actuator_b],
        );
        let (p_ls, ls_node) = match self.valve.load_sense() {
            LoadSense::A => (pva, nd.valve_a),
            LoadSense::B => (pvb, nd.valve_b),
            LoadSense::Tank => (self.tank_pa, FIXED),
        };
        let mut supply = self.compensator.flow(self.supply_pa, pp, p_ls);
        // A running power unit is an ideal source at the supply pressure: its line's
        // accumulator and relief take what flows back. A tripped one (below its rated
        // pressure) has stopped, and its outlet check valve lets nothing back in.
        if self.supply_pa < self.rated_supply_pa && supply.flow_m3_s < 0.0 {
            supply = PortFlow::default();
        }
        bal.add(FIXED, nd.compensator_outlet, ls_node, &supply);
        let mut loss = supply.flow_m3_s * (self.supply_pa - pp);

        let v = self.valve.flows(pp, self.tank_pa, pva, pvb);
        let path = |o: &crate::orifice::OrificeFlow| PortFlow {
            flow_m3_s: o.flow_m3_s,
            d_from: o.conductance,
            d_to: -o.conductance,
            d_pilot: 0.0,
            opening: 0.0,
        };
        bal.add(nd.compensator_outlet, nd.valve_a, FIXED, &path(&v.pa));
        bal.add(nd.compensator_outlet, nd.valve_b, FIXED, &path(&v.pb));
        bal.add(nd.valve_a, FIXED, FIXED, &path(&v.at));
        bal.add(nd.valve_b, FIXED, FIXED, &path(&v.bt));
        loss += v.pa.flow_m3_s * (pp - pva)
            + v.pb.flow_m3_s * (pp - pvb)
            + v.at.flow_m3_s * (pva - self.tank_pa)
            + v.bt.flow_m3_s * (pvb - self.tank_pa);

        let mut into_actuator = [
            v.pa.flow_m3_s - v.at.flow_m3_s,
            v.pb.flow_m3_s - v.bt.flow_m3_s,
        ];
        let lines = [
            (nd.actuator_a, nd.valve_a, nd.valve_b),
            (nd.actuator_b, nd.valve_b, nd.valve_a),
        ];
        for (k, cbv) in self.counterbalance.iter().enumerate() {
            if let Some(cbv) = cbv {
                let (load, valve, pilot) = lines[k];
                let f = cbv.flow(p[load], p[valve], p[pilot]);
                bal.add(load, valve, pilot, &f.main);
                bal.add(valve, load, FIXED, &f.check);
                loss += (f.main.flow_m3_s - f.check.flow_m3_s) * (p[load] - p[valve]);
                into_actuator[k] = f.check.flow_m3_s - f.main.flow_m3_s;
            }
        }
        for (node, hole) in &self.leaks {
            let f = hole.flow(1.0, p[*node] - self.tank_pa);
            bal.add(*node, FIXED, FIXED, &path(&f));
            loss += f.flow_m3_s * (p[*node] - self.tank_pa);
        }
        let mut relief_ab = 0.0;
        if let Some(r) = &self.relief {
            let ab = r.flow(paa, pab);
            let ba = r.flow(pab, paa);
            bal.add(nd.actuator_a, nd.actuator_b, FIXED, &ab);
            bal.add(nd.actuator_b, nd.actuator_a, FIXED, &ba);
            relief_ab = ab.flow_m3_s - ba.flow_m3_s;
            loss += relief_ab * (paa - pab);
        }
        match &self.actuator {
            Actuator::Motor {
                motor,
                transmission,
            } => {
                let w = transmission.shaft_speed(self.motion.velocity);
                let f = motor.flow(w, paa - pab);
                bal.add(nd.actuator_a, nd.actuator_b, FIXED, &f);
                // What passes the motor beyond its displacement is its volumetric loss.
                loss += (f.flow_m3_s - w * motor.displacement_m3_rad) * (paa - pab);
            }
            Actuator::Cylinder(c) => {
                // eq. 2.68-2.69: the piston displaces A_A ẋ out of A and into B.
                bal.add_inflow(nd.actuator_a, -c.piston_area_m2 * self.motion.velocity);
                bal.add_inflow(nd.actuator_b, c.annulus_area_m2 * self.motion.velocity);
            }
        }
        *flows = Flows {
            supply: supply.flow_m3_s,
            tank: v.at.flow_m3_s + v.bt.flow_m3_s,
            dissipation_w: loss,
            valve_a: v.pa.flow_m3_s - v.at.flow_m3_s,
            valve_b: v.pb.flow_m3_s - v.bt.flow_m3_s,
            actuator_a: into_actuator[0],
            actuator_b: into_actuator[1],
            relief_a_to_b: relief_ab,
        };
        bal
    }

    /// Where the power goes at the current pressures and motion (one more evaluation of
    /// every component: for energy accounts in tests and studies, not the step).
    pub fn power(&self) -> Power {
        let mut flows = Flows::default();
        self.balance(&self.pressure, &mut flows);
        let (pa, pb) = (self.actuator_a_pressure_pa(), self.actuator_b_pressure_pa());
        let actuator_w = match &self.actuator {
            Actuator::Cylinder(c) => c.pressure_force(pa, pb) * self.motion.velocity,
            Actuator::Motor {
                motor,
                transmission,
            } => {
                (pa - pb)
                    * motor.displacement_m3_rad
                    * transmission.shaft_speed(self.motion.velocity)
            }
        };
        Power {
            supply_w: self.supply_pa * flows.supply,
            tank_w: self.tank_pa * flows.tank,
            actuator_w,
            dissipation_w: flows.dissipation_w,
        }
    }

    /// The energy stored in the compressed oil at the current pressures, Σ C p²/2 over the
    /// nodes (C = V/β, each cylinder chamber at its volume), in J.
    pub fn stored_energy_j(&self) -> f64 {
        let c = self.capacitances(&self.pressure);
        (0..self.nodes.n)
            .map(|i| 0.5 * c[i] * self.pressure[i] * self.pressure[i])
            .sum()
    }

    /// Work done so far.
    pub fn work(&self) -> Work {
        self.work
    }

    /// Advances the circuit by `dt` with valve command `command` ∈ [−1, 1] and the actuator
    /// motion given by the mechanics (held over the step).
    pub fn step(
        &mut self,
        command: f64,
        motion: ActuatorMotion,
        dt: f64,
    ) -> Result<(), StateError> {
        self.command = command;
        self.motion = motion;
        self.work.steps += 1;
        match self.integrator {
            Integrator::Explicit => {
                self.advance_spool(command, dt); // step 2
                let old = self.pressure;
                let mut p = old;
                let mut flows = Flows::default();
                let bal = self.balance(&p, &mut flows);
                let c = self.capacitances(&p);
                for i in 0..self.nodes.n {
                    // A node with a void stays at the floor while the void takes the flow.
                    if self.cavity_m3[i] == 0.0 {
                        p[i] += dt * bal.net[i] / c[i]; // step 5, eq. 2.51
                    }
                }
                self.work.iterations += 1;
                self.clamp_and_check(&mut p, dt)?;
                self.account_cavities(&mut p, &old, &c, &bal.net, dt);
                self.pressure = p;
                self.flows = flows;
                self.time_s += dt;
            }
            Integrator::Implicit {
                max_iterations,
                tolerance_pa,
                max_splits,
            } => {
                self.implicit_step(command, dt, max_iterations, tolerance_pa, max_splits)?;
            }
        }
        Ok(())
    }

    fn implicit_step(
        &mut self,
        command: f64,
        dt: f64,
        iterations: u32,
        tol: f64,
        splits: u32,
    ) -> Result<(), StateError> {
        let spool = self.valve.spool;
        self.advance_spool(command, dt); // step 2
        if self.try_implicit(dt, iterations, tol)? {
            self.time_s += dt;
            return Ok(());
        }
        self.rate = [0.0; MAX_NODES];
        // The finest split's last resort: Newton with eight times the iterations, which
        // its halving of steps that do not contract turns into a damped iteration (a
        // compensator at its spring's corner can keep the plain one cycling).
        if splits == 0 && self.try_implicit(dt, 8 * iterations, tol)? {
            self.work.rescues += 1;
            self.time_s += dt;
            return Ok(());
        }
        if splits == 0 {
            let node = self.unsettled;
            return Err(self.state_error(
                node,
                self.pressure[node],
                dt,
                "pressure update did not converge",
            ));
        }
        self.valve.spool = spool;
        self.work.splits += 1;
        self.implicit_step(command, 0.5 * dt, iterations, tol, splits - 1)?;
        self.implicit_step(command, 0.5 * dt, iterations, tol, splits - 1)
    }

    /// One implicit Euler step by Newton's method; false if it did not converge.
    fn try_implicit(&mut self, dt: f64, iterations: u32, tol: f64) -> Result<bool, StateError> {
        let n = self.nodes.n;
        let old = self.pressure;
        let c = self.capacitances(&old);
        let mut c_dt = [0.0; MAX_NODES];
        for i in 0..n {
            // A node with a void is held at the floor: its compliance is the void's, which
            // takes any flow at the floor pressure.
            let pinned = if self.cavity_m3[i] > 0.0 {
                CAVITY_COMPLIANCE
            } else {
                1.0
            };
            c_dt[i] = pinned * c[i] / dt;
        }
        // Predictor: extrapolate the last step's rate, so a smooth stretch converges at once.
        let mut p = old;
        for i in 0..n {
            p[i] = (old[i] + self.rate[i] * dt).max(CAVITATION_FLOOR_PA);
        }
        let mut flows = Flows::default();
        let mut previous = f64::INFINITY;
        for it in 0..iterations.max(1) {
            self.work.iterations += 1;
            let mut scratch = Flows::default();
            let bal = self.balance(&p, if it == 0 { &mut flows } else { &mut scratch });
            if let Some(i) = (0..n).find(|&i| !bal.net[i].is_finite()) {
                return Err(self.state_error(i, p[i], dt, "its net inflow is not finite (m³/s)"));
            }
            let mut delta = [0.0; MAX_NODES];
            for i in 0..n {
                delta[i] = bal.net[i] - c_dt[i] * (p[i] - old[i]);
            }
            // Quiescent: the Jacobi estimate of the Newton step is below 1 % of the
            // tolerance at every node, so the step has converged without a solve.
            if (0..n).all(|i| delta[i].abs() <= 0.01 * tol * (c_dt[i] - bal.jacobian[i][i])) {
                self.accept(&mut p, &old, &c, dt, flows);
                return Ok(true);
            }
            if !solve_shifted(n, &c_dt, &bal.jacobian, &mut delta) {
                return Err(self.state_error(0, f64::NAN, dt, "singular pressure update"));
            }
            let before = p;
            // A step that does not contract is halved: it breaks the two-cycles Newton can
            // fall into next to a valve's corner.
            let largest_delta = (0..n).fold(0.0f64, |m, i| m.max(delta[i].abs()));
            let scale = if it >= 2 && largest_delta > 0.5 * previous {
                0.5
            } else {
                1.0
            };
            previous = largest_delta * scale;
            for i in 0..n {
                p[i] += scale * delta[i];
            }
            // An iterate that leaves the physical range has not converged: split the step
            // (the error is reported only if the finest split fails too).
            if let Err(e) = self.clamp_and_check(&mut p, dt) {
                self.unsettled = (0..n)
                    .find(|&i| NODE_NAMES[self.role_of(i)] == e.node)
                    .unwrap_or(0);
                self.last_failure = Some(e);
                return Ok(false);
            }
            // The change actually made: a node held at the cavitation floor has converged.
            let (mut largest, mut worst) = (0.0f64, 0);
            for i in 0..n {
                let change = (p[i] - before[i]).abs();
                if change > largest {
                    (largest, worst) = (change, i);
                }
            }
            self.unsettled = worst;
            if largest <= tol {
                self.accept(&mut p, &old, &c, dt, flows);
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// Takes the converged pressures and remembers the rate for the next predictor.
    fn accept(
        &mut self,
        p: &mut [f64; MAX_NODES],
        old: &[f64; MAX_NODES],
        c: &[f64; MAX_NODES],
        dt: f64,
        flows: Flows,
    ) {
        let n = self.nodes.n;
        if (0..n).any(|i| p[i] <= CAVITATION_FLOOR_PA || self.cavity_m3[i] > 0.0) {
            let net = self.balance(p, &mut Flows::default()).net;
            self.account_cavities(p, old, c, &net, dt);
        }
        for i in 0..self.nodes.n {
            let rate = (p[i] - old[i]) / dt;
            // Negligible rates are dropped: they would decay into subnormal floats.
            self.rate[i] = if rate.abs() < 1e-6 { 0.0 } else { rate };
        }
        self.pressure = *p;
        self.flows = flows; // evaluated at the first iteration: the step's start
    }

    /// The volume balance of the nodes at the cavitation floor (eq. 2.51 with a void):
    /// net inflow · dt = C Δp − Δ(void). What the floor held up is a void, not oil created;
    /// inflow fills a void before the pressure rises, and only what is left compresses.
    fn account_cavities(
        &mut self,
        p: &mut [f64; MAX_NODES],
        old: &[f64; MAX_NODES],
        c: &[f64; MAX_NODES],
        net: &[f64; MAX_NODES],
        dt: f64,
    ) {
        for i in 0..self.nodes.n {
            if p[i] > CAVITATION_FLOOR_PA && self.cavity_m3[i] == 0.0 {
                continue;
            }
            let void = self.cavity_m3[i] + c[i] * (p[i] - old[i]) - net[i] * dt;
            if void > 0.0 {
                self.cavity_m3[i] = void;
                p[i] = CAVITATION_FLOOR_PA;
            } else {
                self.cavity_m3[i] = 0.0;
                p[i] = CAVITATION_FLOOR_PA - void / c[i];
            }
        }
    }

    /// The role of node `node` (its first role, for a node shared by two).
    fn role_of(&self, node: usize) -> usize {
        (0..5).find(|&r| self.role_index(r) == node).unwrap_or(0)
    }

    fn state_error(&self, node: usize, value: f64, dt: f64, reason: &'static str) -> StateError {
        let role = self.role_of(node);
        StateError {
            circuit: self.name.clone(),
            node: NODE_NAMES[role],
            value,
            time_s: self.time_s + dt,
            reason,
        }
    }

    /// Holds pressures at the cavitation floor and refuses NaN or runaway values
    /// (above ten times the supply pressure).
    fn clamp_and_check(&self, p: &mut [f64; MAX_NODES], dt: f64) -> Result<(), StateError> {
        for (i, pi) in p.iter_mut().enumerate().take(self.nodes.n) {
            if !pi.is_finite() {
                return Err(self.state_error(i, *pi, dt, "not finite"));
            }
            if *pi > 10.0 * self.rated_supply_pa {
                return Err(self.state_error(
                    i,
                    *pi,
                    dt,
                    "runaway (over ten times the supply pressure)",
                ));
            }
            if *pi < CAVITATION_FLOOR_PA {
                *pi = CAVITATION_FLOOR_PA;
            }
        }
        Ok(())
    }

    /// Every output with its name (SI units in the name), for plots and logs.
    pub fn for_each_signal(&self, mut f: impl FnMut(&'static str, f64)) {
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
        // A line without counterbalance valve has one node: report it once.
        let duplicate = |r: usize, node: usize| {
            (r == 3 && node == self.nodes.valve_a) || (r == 4 && node == self.nodes.valve_b)
        };
        for (r, name) in PRESSURES.iter().enumerate() {
            let node = self.role_index(r);
            if !duplicate(r, node) {
                f(name, self.pressure[node]);
            }
        }
        f("valve_command", self.command);
        f("spool_position", self.valve.spool.position);
        let fl = &self.flows;
        f("supply_flow_m3_s", fl.supply);
        f("valve_a_flow_m3_s", fl.valve_a);
        f("valve_b_flow_m3_s", fl.valve_b);
        f("actuator_a_flow_m3_s", fl.actuator_a);
        f("actuator_b_flow_m3_s", fl.actuator_b);
        if self.relief.is_some() {
            f("relief_a_to_b_flow_m3_s", fl.relief_a_to_b);
        }
        // The void a cavitating node holds (zero otherwise): what the 0.05 bar floor stands
        // for, to be seen rather than inferred from a pressure plateau.
        for (r, name) in VOIDS.iter().enumerate() {
            let node = self.role_index(r);
            if !duplicate(r, node) {
                f(name, self.cavity_m3[node]);
            }
        }
    }
}
