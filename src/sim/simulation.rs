//! One simulation: vessel motion, the three hydraulic circuits, the plant (multibody or
//! equivalent), the joints' end stops and the turbine contact, advanced one tick at a time.
//!
//! Time counts in ticks of the hydraulic step; the plant steps every `hydraulic_substeps`
//! ticks. A plant step reads top to bottom: vessel pose → the hydraulics' and stops' loads →
//! contact → plant; each tick then steps the hydraulics under the valve efforts it is given,
//! seeing the actuator positions interpolated across the plant step and its new velocities.
//!
//! What happened leaves through [`Outputs`]; nothing here knows who sets the valves (the
//! runner ties a controller to it) or who watches (the sinks).

use hydraulics::end_stop::EndStops;
use hydraulics::{ActuatorMotion, Circuit, CircuitSnapshot, PowerUnit};
use nalgebra::Vector3;

use crate::base::axis::{Axis, PerAxis};
use crate::base::error::{Error, Result, SimulationError};
use crate::model::joint_space_dynamics::{
    gravity_load, mass_matrix, vessel_gravity, STANDARD_GRAVITY_M_S2,
};
use crate::model::joints::JointPositions;
use crate::model::kinematics::DhChain;
use crate::model::luff_geometry::LuffGeometry;
use crate::model::mechanism::Mechanism;
use crate::model::Model;
use crate::sim::brakes::Holds;
use crate::sim::contact::{ContactState, TurbineContact};
use crate::sim::hydraulic_circuits::Circuits;
use crate::sim::motion_sampler::MotionSampler;
use crate::sim::plant::{ActuatorEfforts, ActuatorMotions, Backend, JointState, Plant};
use crate::sim::vessel_motion::{MotionSource, VesselState};

pub use crate::params::Stepping;

/// A running simulation. A clone is the same run from here on, bit for bit (an FMU's
/// rollback).
#[derive(Clone)]
pub struct Simulation {
    /// Ticks done.
    tick: u64,
    stepping: Stepping,
    /// The power unit that feeds the three circuits.
    power_unit: PowerUnit,
    /// The tick whose power-unit step is done ([`Simulation::step_supply`]).
    supply_tick: Option<u64>,
    circuits: Circuits,
    plant: Box<dyn Plant>,
    motion: MotionSampler,
    /// The turbine and the contact law; `None` for the gangway alone.
    contact: Option<TurbineContact>,
    /// The joints' end stops (slew and luff in rad, telescope in m): the URDF limits.
    joint_stops: PerAxis<EndStops>,
    luff: LuffGeometry,
    /// The vessel frame in the world now (at the end of the last plant step, where the
    /// joints are): the next plant step starts from it.
    vessel: VesselState,
    /// The contact at the start of the last plant step.
    contact_state: ContactState,
    /// The actuator loads applied at the last plant step, the end stops' included (a luff
    /// stop's torque as the cylinder force that gives it).
    efforts: ActuatorEfforts,
    /// The end stops' loads at the last plant step, in joint space: slew and luff torques
    /// (N·m), telescope force (N); positive pushes toward the upper limit.
    stop_loads: PerAxis<f64>,
    /// Brakes and jams.
    holds: Holds,
    /// Their loads at the last plant step, in joint space (N·m, N·m, N).
    hold_loads: PerAxis<f64>,
    /// Actuator motions at the start and the end of the current plant step.
    motions: ActuatorMotions,
    motions_after: ActuatorMotions,
    /// The joints after the last plant step (the plant's state until the next).
    joints: JointState,
    /// The tip in the world after the last plant step, with `vessel`: where the next plant
    /// step's contact starts.
    tip: TipInWorld,
    mechanism: Mechanism,
    /// The tip link (the bumper and its load cell), by index in the mechanism.
    tip_link: usize,
    dh: DhChain,
    /// Rotation of the gangway frame in the vessel frame.
    gangway_in_vessel: nalgebra::UnitQuaternion<f64>,
    /// Each circuit's Newton iterations at the last simulated second's end.
    work_mark: [u64; 3],
    /// Ticks in a simulated second (at least one), for the work guard.
    ticks_per_second: u64,
    /// Where the tick counts are, kept as counters rather than found by dividing the tick
    /// every tick (a 64-bit division costs as much as a hydraulic node's update): the tick
    /// within its plant step, and the tick of the next work check.
    plant_phase: u64,
    next_work_tick: u64,
    /// The tick's length, in s ([`Stepping::hydraulic_step_s`], one division once).
    tick_s: f64,
}

/// The most Newton iterations a circuit's hydraulics takes in any one simulated second of
/// the shipped scenarios, on either backend, rounded up: 2595 measured (the luffing in
/// `pressure-feedback`), against 1050-1060 for a circuit at rest (one or two per 1 ms tick).
/// `tests/hydraulic_circuits.rs` keeps it true.
pub const USUAL_ITERATIONS_PER_S: u64 = 2600;

/// The work guard's bound: twenty times the usual, 52 000 a simulated second. One tick at
/// the hydraulics' worst (split 2⁸ times, each split's Newton iteration at its longest:
/// 256 × (6 + 48) = 13 824) fits within it; every tick split like that does not.
pub const WORK_BOUND_ITERATIONS_PER_S: u64 = 20 * USUAL_ITERATIONS_PER_S;

/// The simulation's state after a tick, for sinks and sensors: plain values (the tip in the
/// world once per plant step, the circuits' as a snapshot when asked) and the mechanism,
/// read-only.
#[derive(Clone, Copy)]
pub struct Outputs<'a> {
    /// Ticks done.
    pub tick: u64,
    /// Simulated time, in s.
    pub time_s: f64,
    /// The tick's length (the hydraulic step), in s: to turn rates into whole ticks.
    pub tick_s: f64,
    pub backend: Backend,
    /// Joint positions and velocities now.
    pub joints: JointState,
    /// Actuator positions and velocities now, as the hydraulics see them.
    pub motions: ActuatorMotions,
    /// The loads applied in the last plant step (end stops included).
    pub efforts: ActuatorEfforts,
    /// The end stops' share of them, in joint space (N·m, N·m, N).
    pub stop_loads: PerAxis<f64>,
    /// The brakes' and jams' share, in joint space (N·m, N·m, N).
    pub hold_loads: PerAxis<f64>,
    /// The brakes that hold now.
    pub brakes_engaged: PerAxis<bool>,
    /// The axes that are jammed.
    pub jammed: PerAxis<bool>,
    /// The contact in the last plant step, in the world frame (borrowed, as the larger
    /// parts are: the runner reads the outputs twice a plant step).
    pub contact: &'a ContactState,
    /// The vessel now, at the end of the last plant step (where the joints are).
    pub vessel: &'a VesselState,
    /// The power unit's supply pressure now, in Pa.
    pub supply_pressure_pa: f64,
    /// Each actuator's A and B port pressures now, in Pa (what the transmitters read).
    pub port_pressures_pa: PerAxis<[f64; 2]>,
    /// The tip in the world frame, at the end of the last plant step.
    pub tip: TipInWorld,
    /// The mechanism the plant was built from.
    pub mechanism: &'a Mechanism,
    circuits: &'a Circuits,
}

impl Outputs<'_> {
    /// The three circuits now as plain values ([`CircuitSnapshot`]: every node's pressure
    /// and void, the supply, the valve, the flows, the end stops' force at `motions`), made
    /// when asked: made for every plant step of every run, they cost 15 % of the equivalent
    /// backend's instructions.
    pub fn hydraulics(&self) -> PerAxis<CircuitSnapshot> {
        PerAxis::from_fn(|a| self.circuit(a))
    }

    /// One circuit now, as plain values.
    #[inline]
    pub fn circuit(&self, axis: Axis) -> CircuitSnapshot {
        self.circuits[axis].snapshot(&self.motions[axis])
    }
}

/// The tip (the bumper) in the world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TipInWorld {
    pub position_m: Vector3<f64>,
    pub velocity_m_s: Vector3<f64>,
}

impl Outputs<'_> {
    /// A period as a whole number of ticks (at least one): "is it time" is then an integer
    /// comparison.
    pub fn ticks(&self, period_s: f64) -> u64 {
        ((period_s / self.tick_s).round() as u64).max(1)
    }
}

impl Simulation {
    /// A simulation from pose `q`, the circuits preloaded to hold it against gravity at
    /// the vessel's initial attitude (from the URDF's mass data, independent of the plant).
    pub fn new(
        model: &Model,
        backend: Backend,
        q: &JointPositions,
        motion: MotionSource,
        stepping: Stepping,
    ) -> Result<Simulation> {
        let p = &model.params;
        let mut circuits = Circuits::from_params(p, &model.params_file)?;
        for (_, c) in circuits.iter_mut() {
            c.set_integrator(hydraulics::Integrator::default());
        }
        let mut motion = MotionSampler::new(motion, stepping);
        let vessel = motion.state(0);
        let [phi, theta, _] = [vessel.dofs[3], vessel.dofs[4], vessel.dofs[5]];
        let hold = gravity_load(
            &model.mechanism,
            q,
            &vessel_gravity(phi, theta, STANDARD_GRAVITY_M_S2),
        );
        let luff = model.luff_geometry();
        circuits.slew.preload(hold[0]);
        circuits
            .luff
            .preload(luff.force_from_torque(hold[1], q.luff_angle_rad));
        circuits.telescope.preload(hold[2]);
        let plant = backend.plant(model, q, stepping.solver_iterations)?;
        let joint_stops = Self::joint_stops(model)?;
        let motions = plant.actuator_motions();
        let joints = plant.joints();
        let no_holds = PerAxis::default();
        let (efforts, stop_loads) =
            Self::loads(&circuits, &joint_stops, &luff, &joints, &motions, &no_holds);
        let tip = tip_in_world(plant.as_ref(), &vessel);
        Ok(Simulation {
            tick: 0,
            stepping,
            power_unit: PowerUnit::new(&p.fluid),
            supply_tick: None,
            circuits,
            plant,
            motion,
            contact: Some(TurbineContact::new(
                &p.turbine,
                model.turbine_axis_m(),
                &p.contact,
            )),
            joint_stops,
            luff,
            vessel,
            contact_state: ContactState::default(),
            efforts,
            stop_loads,
            holds: Holds::from_params(&p.brakes),
            hold_loads: no_holds,
            motions,
            motions_after: motions,
            joints,
            tip,
            mechanism: model.mechanism.clone(),
            tip_link: model.mechanism.link_index(crate::model::TIP_LINK)?,
            dh: model.dh(),
            work_mark: [0; 3],
            ticks_per_second: stepping.ticks(1.0).max(1),
            plant_phase: 0,
            next_work_tick: stepping.ticks(1.0).max(1),
            tick_s: stepping.hydraulic_step_s(),
            gangway_in_vessel: {
                let poses = model.mechanism.link_poses(&JointPositions::default());
                model
                    .mechanism
                    .joint_frame(model.mechanism.actuated[0], &poses)
                    .rotation
            },
        })
    }

    /// The gangway alone: no turbine, no contact.
    pub fn without_turbine(mut self) -> Simulation {
        self.contact = None;
        self
    }

    /// The end stops at the URDF's joint limits: the slew's and luff's of `[joint_stops]`,
    /// the telescope's of `[telescope.end_stop]` (appendix C.7).
    fn joint_stops(model: &Model) -> Result<PerAxis<EndStops>> {
        let p = &model.params;
        let tel = p.telescope.end_stop.expect("checked at load");
        let js = &p.joint_stops;
        let spec = PerAxis::new(
            (
                "joint_stops.slew",
                js.slew_stiffness_n_m_per_rad,
                js.slew_damping_n_m_s_per_rad,
            ),
            (
                "joint_stops.luff",
                js.luff_stiffness_n_m_per_rad,
                js.luff_damping_n_m_s_per_rad,
            ),
            (
                "telescope.end_stop",
                tel.stiffness_n_per_m,
                tel.damping_n_s_per_m,
            ),
        );
        // The URDF's limits are finite and ordered (checked when the mechanism loads).
        Ok(spec.map(|axis, (_, stiffness, damping)| {
            let j = model.mechanism.actuated_joint(axis.index());
            EndStops::new(j.lower, j.upper, stiffness, damping)
        }))
    }

    /// The actuators' loads with the end stops and `holds` (joint space) added, and the
    /// stops' loads alone.
    fn loads(
        c: &Circuits,
        stops: &PerAxis<EndStops>,
        luff: &LuffGeometry,
        joints: &JointState,
        m: &ActuatorMotions,
        holds: &PerAxis<f64>,
    ) -> (ActuatorEfforts, PerAxis<f64>) {
        let q = joints.positions.as_vector();
        let stop_loads =
            PerAxis::from_fn(|a| stops[a].force(q[a.index()], joints.velocities[a.index()]));
        let joint = PerAxis::from_fn(|a| stop_loads[a] + holds[a]);
        let mut efforts = PerAxis::from_fn(|a| c[a].actuator_load(&m[a]));
        efforts.slew.pressure_effort += joint.slew;
        // A torque about the luff pivot is, for the one luff coordinate, the cylinder force
        // T / (dl/dθ) (eq. 2.32); the stops are rarely touched, so this costs nothing off them.
        if joint.luff != 0.0 {
            efforts.luff.pressure_effort +=
                joint.luff / luff.length_rate_per_angle(joints.positions.luff_angle_rad);
        }
        efforts.telescope.pressure_effort += joint.telescope;
        (efforts, stop_loads)
    }

    fn joint_positions(&self) -> PerAxis<f64> {
        let q = self.joints.positions.as_vector();
        PerAxis::from_fn(|a| q[a.index()])
    }

    /// Applies or releases the brakes (the command frame's), at the joints' positions.
    pub fn command_brakes(&mut self, applied: &PerAxis<bool>) {
        let q = self.joint_positions();
        self.holds.command(applied, &q);
    }

    /// A brake fails or is mended (a fault).
    pub fn set_brake_failed(&mut self, axis: Axis, failed: bool) {
        self.holds.set_failed(axis, failed);
    }

    /// Jams an axis where it stands, or frees it (a fault).
    pub fn set_jammed(&mut self, axis: Axis, jammed: bool) {
        let q = self.joint_positions();
        self.holds.set_jammed(axis, jammed, q[axis]);
    }

    /// Advances one tick under the valve efforts (each in [−1, 1]: anything else is an
    /// error, and the state is left as it was); at the first tick of a plant step, steps
    /// the plant.
    pub fn tick(&mut self, valves: &PerAxis<f64>) -> Result<()> {
        let within = |v: f64| v.abs() <= 1.0 + 1e-9; // false for NaN
        if let Some((axis, v)) = valves.iter().find(|(_, v)| !within(**v)) {
            return Err(SimulationError::BadEffort {
                axis: axis.name(),
                value: *v,
                time_s: self.time_s(),
            }
            .into());
        }
        let n = self.stepping.ticks_per_plant_step();
        let k = self.plant_phase;
        debug_assert_eq!(k, self.tick % n);
        if k == 0 {
            self.step_plant();
        }
        let s = (k + 1) as f64 / n as f64;
        let h = self.tick_s;
        self.step_supply();
        for (axis, c) in self.circuits.iter_mut() {
            let (a, b) = (self.motions[axis], self.motions_after[axis]);
            let motion = ActuatorMotion {
                position: a.position + s * (b.position - a.position),
                velocity: b.velocity,
            };
            c.step(valves[axis], motion, h)
                .map_err(SimulationError::Hydraulics)?;
        }
        self.tick += 1;
        self.plant_phase = if k + 1 == n { 0 } else { k + 1 };
        if self.plant_phase == 0 {
            self.motions = self.motions_after;
            self.check_finite()?;
        }
        self.check_work()
    }

    /// Whether the simulation stands at the start of a plant step (every tick count that is
    /// a multiple of the ticks per plant step).
    #[inline]
    pub fn at_plant_step(&self) -> bool {
        self.plant_phase == 0
    }

    /// The vessel's motion now, set from outside: positions (surge, sway, heave in m; roll,
    /// pitch, yaw in rad) and their rates, for a simulation moved by
    /// [`MotionSource::Inputs`](crate::sim::vessel_motion::MotionSource::Inputs). The next
    /// plant step starts from it. Refused between plant steps, with a non-finite value, or
    /// for another motion source.
    pub fn set_vessel_motion(&mut self, value: [f64; 6], rate: [f64; 6]) -> Result<()> {
        const NAMES: [&str; 6] = [
            "surge_m",
            "sway_m",
            "heave_m",
            "roll_rad",
            "pitch_rad",
            "yaw_rad",
        ];
        for (i, name) in NAMES.iter().enumerate() {
            if !value[i].is_finite() {
                return Err(Error::argument(
                    format!("vessel_{name}"),
                    value[i],
                    "must be finite",
                ));
            }
            if !rate[i].is_finite() {
                return Err(Error::argument(
                    format!("vessel_{name}_rate"),
                    rate[i],
                    "must be finite",
                ));
            }
        }
        if !self.at_plant_step() {
            return Err(Error::argument(
                "the vessel motion's time",
                self.time_s(),
                "must fall on a plant step",
            ));
        }
        if !self.motion.set_inputs(self.time_s(), value, rate) {
            return Err(Error::argument(
                "the vessel motion",
                "set from outside",
                "needs a simulation moved by its inputs (MotionSource::Inputs)",
            ));
        }
        self.vessel = self.motion.state(self.tick);
        Ok(())
    }

    /// Advances one plant step (its ticks) under the valve efforts.
    pub fn step(&mut self, valves: &PerAxis<f64>) -> Result<()> {
        for _ in 0..self.stepping.ticks_per_plant_step() {
            self.tick(valves)?;
        }
        Ok(())
    }

    /// The plant's part of a plant step: the loads at its start, the contact, the mechanics.
    fn step_plant(&mut self) {
        let dt = self.stepping.mechanics_step_s;
        let vessel = self.vessel;
        let q_now = self.joint_positions();
        let v_now = PerAxis::from_fn(|a| self.joints.velocities[a.index()]);
        let hold_loads = self.holds.loads(&q_now, &v_now);
        let (efforts, stop_loads) = Self::loads(
            &self.circuits,
            &self.joint_stops,
            &self.luff,
            &self.joints,
            &self.motions,
            &hold_loads,
        );
        let TipInWorld {
            position_m: tip,
            velocity_m_s: tip_velocity,
        } = self.tip;
        let q = self.joints.positions;
        let (mech, dh, gangway) = (&self.mechanism, &self.dh, self.gangway_in_vessel);
        // The tip's effective mass along a world direction: 1/(tᵀ J M⁻¹ Jᵀ t).
        let mass_along = |t: &Vector3<f64>| {
            let m = mass_matrix(mech, &q);
            let j = (vessel.attitude * gangway).to_rotation_matrix().matrix() * dh.jacobian(&q);
            let jt = j.transpose() * t;
            m.cholesky()
                .map_or(f64::INFINITY, |c| 1.0 / jt.dot(&c.solve(&jt)))
        };
        let mut contact = self
            .contact
            .as_ref()
            .map_or_else(ContactState::default, |c| {
                c.evaluate(&tip, &tip_velocity, Some((&mass_along, dt)))
            });
        if contact.penetration_m > 0.0 {
            // The load cell's axis: the tip link's x, along the telescope.
            let tip_rotation = self.mechanism.link_poses(&q)[self.tip_link].rotation;
            let axis = vessel.attitude * (tip_rotation * Vector3::x());
            contact = contact.with_load_cell_axis(&axis);
        }
        let tip_force_vessel = vessel.attitude.inverse() * contact.force_n;
        self.plant.step(&efforts, &tip_force_vessel, &vessel, dt);
        self.motions_after = self.plant.actuator_motions();
        self.joints = self.plant.joints();
        // The vessel where the step ends: what the sensors read with these joints, and where
        // the next step starts (one evaluation of the motion per plant step, as before).
        self.vessel = self
            .motion
            .state(self.tick + self.stepping.ticks_per_plant_step());
        self.tip = tip_in_world(self.plant.as_ref(), &self.vessel);
        self.contact_state = contact;
        self.efforts = efforts;
        self.stop_loads = stop_loads;
        self.hold_loads = hold_loads;
    }

    fn check_finite(&self) -> Result<()> {
        let j = self.joints;
        let values = j.positions.as_vector();
        if values
            .iter()
            .chain(j.velocities.iter())
            .all(|v| v.is_finite())
        {
            return Ok(());
        }
        Err(SimulationError::NotFinite {
            backend: self.plant.backend().name(),
            time_s: self.time_s(),
            q: [values[0], values[1], values[2]],
        }
        .into())
    }

    /// The last guard on the hydraulics' work: at each simulated second's end, a circuit
    /// that took more than [`WORK_BOUND_ITERATIONS_PER_S`] Newton iterations in it stops the
    /// run (each step's iteration is bounded; this bounds their sum, so that no input makes
    /// a run crawl on for hours).
    fn check_work(&mut self) -> Result<()> {
        if self.tick < self.next_work_tick {
            return Ok(());
        }
        self.next_work_tick += self.ticks_per_second;
        for (axis, c) in self.circuits.iter() {
            let done = c.work().iterations;
            let k = axis.index();
            let iterations = done - self.work_mark[k];
            self.work_mark[k] = done;
            if iterations > WORK_BOUND_ITERATIONS_PER_S {
                return Err(SimulationError::Overworked {
                    circuit: axis.circuit(),
                    iterations,
                    bound: WORK_BOUND_ITERATIONS_PER_S,
                    usual: USUAL_ITERATIONS_PER_S,
                    time_s: self.time_s(),
                }
                .into());
            }
        }
        Ok(())
    }

    /// The state now, for sinks and sensors.
    pub fn outputs(&self) -> Outputs<'_> {
        Outputs {
            tick: self.tick,
            time_s: self.time_s(),
            tick_s: self.tick_s,
            backend: self.plant.backend(),
            joints: self.joints,
            motions: self.motions_after,
            efforts: self.efforts,
            stop_loads: self.stop_loads,
            hold_loads: self.hold_loads,
            brakes_engaged: self.holds.engaged(),
            jammed: self.holds.jammed(),
            contact: &self.contact_state,
            vessel: &self.vessel,
            supply_pressure_pa: self.power_unit.supply_pressure_pa(),
            port_pressures_pa: PerAxis::from_fn(|a| {
                let c = &self.circuits[a];
                [c.actuator_a_pressure_pa(), c.actuator_b_pressure_pa()]
            }),
            tip: self.tip,
            mechanism: &self.mechanism,
            circuits: &self.circuits,
        }
    }

    /// Ticks done.
    pub fn tick_count(&self) -> u64 {
        self.tick
    }

    /// Simulated time, in s (ticks × the hydraulic step).
    pub fn time_s(&self) -> f64 {
        // Stepping::time_s's product, with the tick's length taken once.
        self.tick as f64 * self.tick_s
    }

    pub fn stepping(&self) -> &Stepping {
        &self.stepping
    }

    /// Joint positions and velocities now.
    pub fn joints(&self) -> JointState {
        self.joints
    }

    /// One axis's circuit, read-only.
    pub fn circuit(&self, axis: Axis) -> &Circuit {
        &self.circuits[axis]
    }

    /// The power unit that feeds the circuits.
    pub fn power_unit(&self) -> &PowerUnit {
        &self.power_unit
    }

    /// The power unit's step for the coming tick (a tripped unit's bleed), fed to the
    /// circuits: once per tick, at its start, before the sensors read the supply (the
    /// runner calls it after the faults; [`Simulation::tick`] does if nobody has).
    pub fn step_supply(&mut self) {
        if self.supply_tick == Some(self.tick) {
            return;
        }
        self.supply_tick = Some(self.tick);
        if self.power_unit.step(self.tick_s) {
            let outlet = self.power_unit.outlet();
            for (_, c) in self.circuits.iter_mut() {
                c.set_supply(outlet);
            }
        }
    }

    /// Trips the power unit, its supply bleeding to tank with time constant `Some(τ)` in
    /// s, or restarts it (`None`).
    pub fn set_supply_tripped(&mut self, time_constant_s: Option<f64>) {
        self.power_unit.set_tripped(time_constant_s);
    }

    /// One axis's circuit, to set its state (a test's starting pressures, a fault).
    pub fn circuit_mut(&mut self, axis: Axis) -> &mut Circuit {
        &mut self.circuits[axis]
    }

    /// The mechanism (our reading of the URDF) the simulation was built from.
    pub fn mechanism(&self) -> &Mechanism {
        &self.mechanism
    }
}

/// The plant's tip in the world frame, with the vessel at `vessel`.
fn tip_in_world(plant: &dyn Plant, vessel: &VesselState) -> TipInWorld {
    let tip = plant.tip();
    let r = vessel.attitude * tip.position_m;
    let w = vessel.attitude * vessel.angular_velocity_rad_s;
    TipInWorld {
        position_m: vessel.position_m + r,
        velocity_m_s: vessel.velocity_m_s + w.cross(&r) + vessel.attitude * tip.velocity_m_s,
    }
}

impl From<hydraulics::StateError> for crate::base::error::Error {
    fn from(e: hydraulics::StateError) -> Self {
        SimulationError::Hydraulics(e).into()
    }
}
