//! The pressure update (step 5): implicit Euler by Newton's method with step splitting, or
//! the spec's explicit Euler; the cavitation floor's void account; the range checks.

use super::balance::Flows;
use super::load::ActuatorMotion;
use super::params::Integrator;
use super::{Circuit, CAVITY_COMPLIANCE};
use crate::error::StateError;
use crate::fluid::CAVITATION_FLOOR_PA;
use crate::network::{solve_shifted, MAX_NODES};

/// Bit-for-bit equality: a rest point is reused only for exactly the same inputs (NaN
/// and the zeros' signs included).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// What a step reads besides the circuit's state: with these unchanged and a state the
/// last step left as it found it, the next step leaves it so too.
#[derive(Debug, Clone, Copy)]
pub(super) struct RestInputs {
    values: [f64; 5],
    check_closed: bool,
}

impl RestInputs {
    fn new(c: &Circuit, dt: f64) -> RestInputs {
        RestInputs {
            values: [
                c.command,
                c.motion.position,
                c.motion.velocity,
                dt,
                c.supply_pa,
            ],
            check_closed: c.supply_check_closed,
        }
    }

    fn same(&self, other: &RestInputs) -> bool {
        self.check_closed == other.check_closed && same_bits(&self.values, &other.values)
    }
}

/// The state a step changes: pressures, voids, the predictor's rate, the spool (its
/// transition matrix is a function of the step it was made for).
struct RestState {
    values: [f64; 3 * MAX_NODES + 3],
}

impl RestState {
    fn of(c: &Circuit) -> RestState {
        let mut values = [0.0; 3 * MAX_NODES + 3];
        values[..MAX_NODES].copy_from_slice(&c.pressure);
        values[MAX_NODES..2 * MAX_NODES].copy_from_slice(&c.cavity_m3);
        values[2 * MAX_NODES..3 * MAX_NODES].copy_from_slice(&c.rate);
        let spool = &c.valve.spool;
        values[3 * MAX_NODES..].copy_from_slice(&[
            spool.position,
            spool.velocity,
            spool.transition_step_s(),
        ]);
        RestState { values }
    }

    fn same(&self, other: &RestState) -> bool {
        same_bits(&self.values, &other.values)
    }
}

impl Circuit {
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
                let inputs = RestInputs::new(self, dt);
                if self.at_rest.is_some_and(|r| r.same(&inputs)) {
                    // At rest under the same inputs: the step is the last one again, bit
                    // for bit (one quiescent Newton iteration that changed nothing).
                    self.work.iterations += 1;
                    self.time_s += dt;
                    return Ok(());
                }
                // A state can come back to itself only if its pressures are not moving: the
                // full comparison is made for those steps alone.
                let before = (self.rate == [0.0; MAX_NODES]).then(|| RestState::of(self));
                let work = self.work;
                self.implicit_step(command, dt, max_iterations, tolerance_pa, max_splits)?;
                let settled = before.is_some_and(|before| {
                    self.work.iterations == work.iterations + 1
                        && self.work.splits == work.splits
                        && self.work.rescues == work.rescues
                        && RestState::of(self).same(&before)
                });
                self.at_rest = settled.then_some(inputs);
            }
        }
        Ok(())
    }

    pub(super) fn implicit_step(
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
    pub(super) fn try_implicit(
        &mut self,
        dt: f64,
        iterations: u32,
        tol: f64,
    ) -> Result<bool, StateError> {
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
                    .find(|&i| self.nodes.role_of(i).name() == e.node)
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
    pub(super) fn accept(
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
    pub(super) fn account_cavities(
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

    pub(super) fn state_error(
        &self,
        node: usize,
        value: f64,
        dt: f64,
        reason: &'static str,
    ) -> StateError {
        StateError {
            circuit: self.name.clone(),
            node: self.nodes.role_of(node).name(),
            value,
            time_s: self.time_s + dt,
            reason,
        }
    }

    /// Holds pressures at the cavitation floor and refuses NaN or runaway values
    /// (above ten times the supply pressure).
    pub(super) fn clamp_and_check(
        &self,
        p: &mut [f64; MAX_NODES],
        dt: f64,
    ) -> Result<(), StateError> {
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
}
