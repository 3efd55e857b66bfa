//! The circuit's power account and work counters.

use super::{Actuator, Circuit, Flows};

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

impl Circuit {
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
}
