//! One simulation: vessel motion, the three hydraulic circuits, the plant (multibody or
//! equivalent) and the turbine contact, stepped together. One step reads top to bottom:
//! vessel pose → valve commands → hydraulics' loads → contact → plant → actuator motions →
//! hydraulics.
//!
//! Multi-rate: the plant steps at `mechanics_step_s`, the hydraulics `hydraulic_substeps`
//! times within it, seeing the actuator positions interpolated across the step and the
//! new velocities.

use hydraulics::ActuatorMotion;
use nalgebra::{Point3, Vector3};

use crate::contact::{ContactState, TurbineContact};
use crate::error::{Error, Result};
use crate::hydraulic_circuits::Circuits;
use crate::joint_space_dynamics::{
    gravity_load, mass_matrix, vessel_gravity, STANDARD_GRAVITY_M_S2,
};
use crate::joints::JointPositions;
use crate::kinematics::DhChain;
use crate::luff_geometry::LuffGeometry;
use crate::mechanism::Mechanism;
use crate::model::Model;
use crate::plant::equivalent::EquivalentPlant;
use crate::plant::multibody::MultibodyPlant;
use crate::plant::{ActuatorEfforts, ActuatorMotions, Backend, JointState, Plant};
use crate::vessel_motion::{MotionSource, VesselState};
use hydraulics::end_stop::EndStops;

/// How to step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepping {
    /// Plant step, in s.
    pub mechanics_step_s: f64,
    /// Hydraulic steps per plant step.
    pub hydraulic_substeps: usize,
    /// rapier solver iterations per plant step.
    pub solver_iterations: usize,
}

impl Stepping {
    pub fn from_model(model: &Model) -> Stepping {
        let s = &model.params.simulation;
        Stepping {
            mechanics_step_s: s.mechanics_step_s,
            hydraulic_substeps: s.hydraulic_substeps,
            solver_iterations: s.solver_iterations,
        }
    }

    pub fn hydraulic_step_s(&self) -> f64 {
        self.mechanics_step_s / self.hydraulic_substeps as f64
    }
}

/// A running simulation.
pub struct Simulation {
    pub time_s: f64,
    pub circuits: Circuits,
    pub plant: Box<dyn Plant>,
    pub motion: MotionSource,
    /// The turbine and the contact law; `None` for the gangway alone.
    pub contact: Option<TurbineContact>,
    pub stepping: Stepping,
    /// The joints' end stops (slew and luff in rad, telescope in m): the URDF limits.
    joint_stops: [EndStops; 3],
    luff: LuffGeometry,
    /// The vessel frame in the world at the last step.
    pub vessel: VesselState,
    /// The contact at the last step.
    pub contact_state: ContactState,
    /// The actuator loads applied at the last step, the end stops' included (a luff stop's
    /// torque as the cylinder force that gives it).
    pub efforts: ActuatorEfforts,
    /// The end stops' loads at the last step, in joint space: slew and luff torques (N·m),
    /// telescope force (N); positive pushes toward the upper limit, zero off the stops.
    pub stop_loads: [f64; 3],
    motions: ActuatorMotions,
    mechanism: Mechanism,
    dh: DhChain,
    /// Rotation of the gangway frame in the vessel frame.
    gangway_in_vessel: nalgebra::UnitQuaternion<f64>,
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
        let mut circuits = Circuits::new(p, &model.params_file)?;
        for c in [
            &mut circuits.slew,
            &mut circuits.luffing,
            &mut circuits.telescope,
        ] {
            c.set_integrator(hydraulics::Integrator::default());
        }
        let vessel = motion.state(0.0);
        let [phi, theta, _] = [vessel.dofs[3], vessel.dofs[4], vessel.dofs[5]];
        let hold = gravity_load(
            &model.mechanism,
            q,
            &vessel_gravity(phi, theta, STANDARD_GRAVITY_M_S2),
        );
        let luff_geometry = model.luff_geometry();
        circuits.slew.preload(hold[0]);
        circuits
            .luffing
            .preload(luff_geometry.force_from_torque(hold[1], q.luff_angle_rad));
        circuits.telescope.preload(hold[2]);
        let plant: Box<dyn Plant> = match backend {
            Backend::Multibody => {
                Box::new(MultibodyPlant::new(model, q, stepping.solver_iterations)?)
            }
            Backend::Equivalent => Box::new(EquivalentPlant::new(model, q)?),
        };
        let joint_stops = Self::joint_stops(model)?;
        let motions = plant.actuator_motions();
        let luff = model.luff_geometry();
        let (efforts, stop_loads) =
            Self::loads(&circuits, &joint_stops, &luff, &plant.joints(), &motions);
        Ok(Simulation {
            time_s: 0.0,
            circuits,
            plant,
            motion,
            contact: Some(TurbineContact::new(&p.turbine, &p.contact)),
            stepping,
            joint_stops,
            luff,
            vessel,
            contact_state: ContactState::default(),
            efforts,
            stop_loads,
            motions,
            mechanism: model.mechanism.clone(),
            dh: model.dh(),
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
    fn joint_stops(model: &Model) -> Result<[EndStops; 3]> {
        let p = &model.params;
        let file = &model.params_file;
        let tel = p.telescope.end_stop.expect("checked at load");
        let js = &p.joint_stops;
        let spec = [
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
        ];
        let mut stops = Vec::with_capacity(3);
        for (i, (field, stiffness, damping)) in spec.into_iter().enumerate() {
            let j = model.mechanism.actuated_joint(i);
            let stop = EndStops::new(field, j.lower, j.upper, stiffness, damping)
                .map_err(|e| Error::invalid(file, field, e.value, e.reason))?;
            stops.push(stop);
        }
        Ok([stops[0], stops[1], stops[2]])
    }

    /// The actuators' loads with the end stops added, and the stops' loads alone.
    fn loads(
        c: &Circuits,
        stops: &[EndStops; 3],
        luff: &LuffGeometry,
        joints: &JointState,
        m: &ActuatorMotions,
    ) -> (ActuatorEfforts, [f64; 3]) {
        let q = joints.positions.as_vector();
        let stop_loads: [f64; 3] =
            std::array::from_fn(|i| stops[i].force(q[i], joints.velocities[i]));
        let mut efforts = ActuatorEfforts {
            slew: c.slew.actuator_load(&m.slew),
            luff: c.luffing.actuator_load(&m.luff),
            telescope: c.telescope.actuator_load(&m.telescope),
        };
        efforts.slew.pressure_effort += stop_loads[0];
        // A torque about the luff pivot is, for the one luff coordinate, the cylinder force
        // T / (dl/dθ) (eq. 2.32); the stops are rarely touched, so this costs nothing off them.
        if stop_loads[1] != 0.0 {
            efforts.luff.pressure_effort +=
                stop_loads[1] / luff.length_rate_per_angle(joints.positions.luff_angle_rad);
        }
        efforts.telescope.pressure_effort += stop_loads[2];
        (efforts, stop_loads)
    }

    /// The tip in the world frame: position and velocity.
    pub fn tip_in_world(&self, vessel: &VesselState) -> (Vector3<f64>, Vector3<f64>) {
        let tip = self.plant.tip();
        let r = vessel.attitude * tip.position_m;
        let w = vessel.attitude * vessel.angular_velocity_rad_s;
        (
            vessel.position_m + r,
            vessel.velocity_m_s + w.cross(&r) + vessel.attitude * tip.velocity_m_s,
        )
    }

    /// Advances one plant step with valve commands (slew, luff, telescope) in [−1, 1].
    pub fn step(&mut self, commands: [f64; 3]) -> Result<()> {
        let dt = self.stepping.mechanics_step_s;
        let vessel = self.motion.state(self.time_s);
        let (efforts, stop_loads) = Self::loads(
            &self.circuits,
            &self.joint_stops,
            &self.luff,
            &self.plant.joints(),
            &self.motions,
        );
        let (tip, tip_velocity) = self.tip_in_world(&vessel);
        let q = self.plant.joints().positions;
        let (mech, dh, gangway) = (&self.mechanism, &self.dh, self.gangway_in_vessel);
        // The tip's effective mass along a world direction: 1/(tᵀ J M⁻¹ Jᵀ t).
        let mass_along = |t: &Vector3<f64>| {
            let m = mass_matrix(mech, &q);
            let j = (vessel.attitude * gangway).to_rotation_matrix().matrix() * dh.jacobian(&q);
            let jt = j.transpose() * t;
            m.cholesky()
                .map_or(f64::INFINITY, |c| 1.0 / jt.dot(&c.solve(&jt)))
        };
        let contact = self
            .contact
            .as_ref()
            .map_or_else(ContactState::default, |c| {
                c.evaluate(&tip, &tip_velocity, Some((&mass_along, dt)))
            });
        let tip_force_vessel = vessel.attitude.inverse() * contact.force_n;
        self.plant.step(&efforts, &tip_force_vessel, &vessel, dt);
        let before = self.motions;
        let after = self.plant.actuator_motions();
        let n = self.stepping.hydraulic_substeps;
        let h = dt / n as f64;
        for k in 1..=n {
            let s = k as f64 / n as f64;
            let at = |a: &ActuatorMotion, b: &ActuatorMotion| ActuatorMotion {
                position: a.position + s * (b.position - a.position),
                velocity: b.velocity,
            };
            self.circuits
                .slew
                .step(commands[0], at(&before.slew, &after.slew), h)?;
            self.circuits
                .luffing
                .step(commands[1], at(&before.luff, &after.luff), h)?;
            self.circuits.telescope.step(
                commands[2],
                at(&before.telescope, &after.telescope),
                h,
            )?;
        }
        self.motions = after;
        self.vessel = vessel;
        self.contact_state = contact;
        self.efforts = efforts;
        self.stop_loads = stop_loads;
        self.time_s += dt;
        let j = self.plant.joints();
        let values = j.positions.as_vector();
        if !(values
            .iter()
            .chain(j.velocities.iter())
            .all(|v| v.is_finite()))
        {
            return Err(Error::Domain(format!(
                "{} plant state is not finite at t = {:.6} s: q = {values:?}",
                self.plant.backend().name(),
                self.time_s
            )));
        }
        Ok(())
    }

    /// The mechanism (our reading of the URDF) the simulation was built from.
    pub fn mechanism(&self) -> &Mechanism {
        &self.mechanism
    }

    /// The world position of a point given in the vessel frame.
    pub fn vessel_to_world(&self, p: &Vector3<f64>) -> Vector3<f64> {
        (self.vessel.attitude * Point3::from(*p)).coords + self.vessel.position_m
    }
}

impl From<hydraulics::StateError> for Error {
    fn from(e: hydraulics::StateError) -> Self {
        Error::Domain(e.to_string())
    }
}
