//! Each part of a step alone, in steps per wall second: figures that a user can compare
//! across machines without a profiler (`gangway bench`), and the rigs that `cargo bench`
//! times. Timed outside a run, so that timing them does not slow the run that is measured.

use std::time::Instant;

use nalgebra::Vector3;

use hydraulics::mass_load::MassLoad;
use hydraulics::{ActuatorLoad, ActuatorMotion, Circuit};

use crate::base::axis::PerAxis;
use crate::base::error::Result;
use crate::model::joint_space_dynamics::{gravity_load, mass_matrix, vessel_gravity};
use crate::model::joints::JointPositions;
use crate::model::Model;
use crate::sim::hydraulic_circuits::Circuits;
use crate::sim::motion6::Motion6;
use crate::sim::plant::Backend;
use crate::sim::simulation::Stepping;
use crate::sim::vessel_motion::VesselState;

/// One circuit on its joint's equivalent mass (the mass matrix's diagonal at the parked
/// pose), under gravity's load on the luff.
pub struct HydraulicRig {
    pub circuit: Circuit,
    pub mass: MassLoad,
    /// The load on the mass besides the circuit's (N or N·m).
    pub external: f64,
}

impl HydraulicRig {
    /// One hydraulic step at valve command `command`: the mass under the circuit's load,
    /// then the circuit under the mass's motion.
    #[inline]
    pub fn step(&mut self, command: f64, dt: f64) {
        let motion = ActuatorMotion {
            position: self.mass.position,
            velocity: self.mass.velocity,
        };
        let load = self.circuit.actuator_load(&motion);
        self.mass.step_with(&load, self.external, dt);
        let motion = ActuatorMotion {
            position: self.mass.position,
            velocity: self.mass.velocity,
        };
        self.circuit
            .step(command, motion, dt)
            .expect("a rig's circuit stays in range");
    }
}

/// The slew, luffing and telescope circuits on their equivalent masses, at the parked pose
/// on an upright vessel, the luffing cylinder preloaded with gravity's load.
pub fn hydraulic_rigs(model: &Model) -> Result<[HydraulicRig; 3]> {
    let q = JointPositions::default();
    let mm = mass_matrix(&model.mechanism, &q);
    let tau = gravity_load(&model.mechanism, &q, &vessel_gravity(0.0, 0.0, 9.81));
    let luff = model.luff_geometry();
    let cs = Circuits::from_params(&model.params, "gangway.toml")?;
    let f_g = luff.force_from_torque(tau[1], 0.0);
    let mut luffing = cs.luff;
    luffing.preload(f_g);
    let stroke = luff.length(0.0) - model.params.luffing.cylinder.retracted_length_m;
    Ok([
        HydraulicRig {
            circuit: cs.slew,
            mass: MassLoad::new(mm[(0, 0)], 0.0),
            external: 0.0,
        },
        HydraulicRig {
            circuit: luffing,
            mass: MassLoad::new(luff.equivalent_mass(mm[(1, 1)], 0.0), stroke),
            external: -f_g,
        },
        HydraulicRig {
            circuit: cs.telescope,
            mass: MassLoad::new(mm[(2, 2)], 1.0),
            external: 0.0,
        },
    ])
}

/// Steps per wall second of `burst` (which makes `steps` steps from a fresh start, and is
/// timed from its second call on): the best of five bursts.
fn best_rate(steps: usize, mut burst: impl FnMut() -> Instant) -> f64 {
    burst(); // warm the caches and the branch predictors
    (0..5)
        .map(|_| {
            let started = burst();
            steps as f64 / started.elapsed().as_secs_f64().max(1e-12)
        })
        .fold(0.0, f64::max)
}

/// The three circuits' hydraulic steps per second, all moving at half command (one step
/// is all three, at the model's hydraulic step).
pub fn hydraulic_steps_per_s(model: &Model) -> Result<f64> {
    let dt = Stepping::from_params(&model.params).hydraulic_step_s();
    let mut settled = hydraulic_rigs(model)?;
    for rig in settled.iter_mut() {
        for _ in 0..3000 {
            rig.step(0.5, dt); // reach the steady motion first
        }
    }
    const STEPS: usize = 20_000;
    Ok(best_rate(STEPS, || {
        let started = Instant::now();
        for _ in 0..STEPS {
            for rig in settled.iter_mut() {
                rig.step(0.5, dt);
            }
        }
        started
    }))
}

/// A backend's plant steps per second alone (at the model's plant step and solver
/// iterations), holding gravity's load at the parked pose on a vessel at rest; each burst
/// starts again from the same plant.
pub fn mechanics_steps_per_s(model: &Model, backend: Backend) -> Result<f64> {
    let stepping = Stepping::from_params(&model.params);
    let q = JointPositions::default();
    let plant = backend.plant(model, &q, stepping.solver_iterations)?;
    let tau = gravity_load(&model.mechanism, &q, &vessel_gravity(0.0, 0.0, 9.81));
    let holding = |effort: f64| ActuatorLoad {
        pressure_effort: effort,
        coulomb_friction: 0.0,
        friction_velocity: 1.0,
        viscous_friction: 0.0,
    };
    let efforts = PerAxis::new(
        holding(tau[0]),
        holding(model.luff_geometry().force_from_torque(tau[1], 0.0)),
        holding(tau[2]),
    );
    let vessel = VesselState::from_motion(&Motion6::default());
    const STEPS: usize = 2_000;
    let dt = stepping.mechanics_step_s;
    Ok(best_rate(STEPS, || {
        let mut p = plant.clone();
        let started = Instant::now();
        for _ in 0..STEPS {
            p.step(&efforts, &Vector3::zeros(), &vessel, dt);
        }
        started
    }))
}
