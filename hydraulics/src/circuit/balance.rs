//! The flow balance (the spec's steps 1, 3 and 4, section 3.3.2): every component's flow
//! at given node pressures, the net inflow of each node and its Jacobian.

use super::{Actuator, Circuit};
use crate::directional_valve::LoadSense;
use crate::flow::PortFlow;
use crate::network::{Balance, FIXED, MAX_NODES};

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

impl Circuit {
    /// Capacitance of each node at pressures `p`.
    pub(super) fn capacitances(&self, p: &[f64; MAX_NODES]) -> [f64; MAX_NODES] {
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

    /// Steps 1, 3 and 4: every component's flow at pressures `p`, and the balance.
    pub(super) fn balance(&self, p: &[f64; MAX_NODES], flows: &mut Flows) -> Balance {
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
        // The power unit's outlet check valve ([`crate::power_unit`]): closed, it lets
        // nothing back in.
        if self.supply_check_closed && supply.flow_m3_s < 0.0 {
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
}
