//! The node network of one circuit: net flows, their Jacobian, and the pressure update.
//!
//! Each component adds its [`PortFlow`] between two ports; a port is a node (a pressure
//! state) or a fixed pressure (supply, tank). The update solves, for the node pressures p,
//!
//! ```text
//! C(pⁿ) (pⁿ⁺¹ − pⁿ)/dt = Q(pⁿ⁺¹) ≈ Q(pⁿ) + J (pⁿ⁺¹ − pⁿ)        (linearised implicit Euler)
//! ```
//!
//! a Rosenbrock-type step: L-stable, so the 1 L nodes between turbulent orifices (time
//! constants near 0.1 ms) cannot go unstable at millisecond steps, and the slow
//! dynamics keep first-order accuracy. The spec's explicit step (section 3.3.2, step 5)
//! is `p += dt·Q/C`.

use crate::flow::PortFlow;

/// The most nodes a circuit has.
pub const MAX_NODES: usize = 5;

/// A fixed-pressure port (supply or tank): not a state.
pub const FIXED: usize = usize::MAX;

/// Net flows into each node and their Jacobian ∂Q_i/∂p_j.
#[derive(Debug, Clone, Copy)]
pub struct Balance {
    pub n: usize,
    /// Net inflow of each node, in m³/s.
    pub net: [f64; MAX_NODES],
    /// ∂net_i/∂p_j, in m³/s/Pa.
    pub jacobian: [[f64; MAX_NODES]; MAX_NODES],
}

impl Balance {
    pub fn new(n: usize) -> Balance {
        Balance {
            n,
            net: [0.0; MAX_NODES],
            jacobian: [[0.0; MAX_NODES]; MAX_NODES],
        }
    }

    /// A flow from port `from` to port `to`, its slopes, and its pilot port (or FIXED).
    #[inline]
    pub fn add(&mut self, from: usize, to: usize, pilot: usize, f: &PortFlow) {
        let mut row = |node: usize, sign: f64| {
            if node == FIXED {
                return;
            }
            self.net[node] += sign * f.flow_m3_s;
            let j = &mut self.jacobian[node];
            if from != FIXED {
                j[from] += sign * f.d_from;
            }
            if to != FIXED {
                j[to] += sign * f.d_to;
            }
            if pilot != FIXED {
                j[pilot] += sign * f.d_pilot;
            }
        };
        row(from, -1.0);
        row(to, 1.0);
    }

    /// A flow into `node` that does not depend on pressure (a displacement), in m³/s.
    #[inline]
    pub fn add_inflow(&mut self, node: usize, q: f64) {
        self.net[node] += q;
    }
}

/// Solves (diag(c) − J) x = b in place for x (b is overwritten), with partial pivoting.
/// Returns false if the matrix is singular.
#[inline]
pub fn solve_shifted(n: usize, c: &[f64; MAX_NODES], jac: &[[f64; MAX_NODES]; MAX_NODES], b: &mut [f64; MAX_NODES]) -> bool {
    let mut a = [[0.0; MAX_NODES]; MAX_NODES];
    for i in 0..n {
        for j in 0..n {
            a[i][j] = -jac[i][j];
        }
        a[i][i] += c[i];
    }
    for k in 0..n {
        let mut piv = k;
        for i in (k + 1)..n {
            if a[i][k].abs() > a[piv][k].abs() {
                piv = i;
            }
        }
        if a[piv][k] == 0.0 || !a[piv][k].is_finite() {
            return false;
        }
        if piv != k {
            a.swap(piv, k);
            b.swap(piv, k);
        }
        let inv = 1.0 / a[k][k];
        for i in (k + 1)..n {
            let f = a[i][k] * inv;
            if f != 0.0 {
                let pivot_row = a[k];
                for (x, y) in a[i][(k + 1)..n].iter_mut().zip(&pivot_row[(k + 1)..n]) {
                    *x -= f * y;
                }
                b[i] -= f * b[k];
            }
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for j in (k + 1)..n {
            s -= a[k][j] * b[j];
        }
        b[k] = s / a[k][k];
    }
    true
}
