//! The actuator's load on the mechanics, with its friction taken implicitly, and the
//! pressures that hold a load at rest.

use super::{Actuator, Circuit};

/// The actuator's state, given by the mechanics each step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ActuatorMotion {
    /// Output position: rad or m at the gear/drum output; m of stroke for a cylinder.
    pub position: f64,
    /// Output velocity: rad/s or m/s.
    pub velocity: f64,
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

impl Circuit {
    /// Sets the actuator port pressures so that the pressure effort at rest is `effort`
    /// (N or N·m at the output), the other side at tank: a held load's initial state.
    pub fn preload(&mut self, effort: f64) {
        self.at_rest = None;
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
}
