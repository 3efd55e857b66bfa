//! A fixed equivalent mass on an actuator, for tests and examples that need a load
//! without a multibody engine (the spec's own 1-DOF model, eq. 2.67).
//!
//! Integrated with symplectic Euler: v ← v + a·dt, then x ← x + v·dt, so a free
//! mechanical-hydraulic oscillation keeps its energy; the actuator's friction is taken
//! implicitly ([`ActuatorLoad::implicit_velocity`]).

use crate::circuit::ActuatorLoad;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassLoad {
    /// Mass (or inertia, for a rotary output), in kg (kg·m²).
    pub mass: f64,
    /// Position, in m (rad).
    pub position: f64,
    /// Velocity, in m/s (rad/s).
    pub velocity: f64,
}

impl MassLoad {
    pub fn new(mass: f64, position: f64) -> MassLoad {
        MassLoad {
            mass,
            position,
            velocity: 0.0,
        }
    }

    /// Advances by `dt` under a total force (or torque) `force`.
    #[inline]
    pub fn step(&mut self, force: f64, dt: f64) {
        self.velocity += force / self.mass * dt;
        self.position += self.velocity * dt;
    }

    /// Advances by `dt` under an actuator's load and an external force (or torque).
    #[inline]
    pub fn step_with(&mut self, load: &ActuatorLoad, external: f64, dt: f64) {
        self.velocity = load.implicit_velocity(self.mass, self.velocity, external, dt);
        self.position += self.velocity * dt;
    }
}
