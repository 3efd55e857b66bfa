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

/// Solves (diag(c) − J) x = b in place for x (b is overwritten). Returns false if the
/// matrix is singular.
///
/// The matrix is nearly always diagonally dominant (capacitance over dt plus the
/// conductances, against the same conductances off the diagonal), so elimination runs
/// without pivoting, with constant loop bounds that unroll and keep the matrix in
/// registers; if a pivot comes out small against its column, it starts over with
/// partial pivoting. Nodes past `n` are padded with identity rows.
#[inline]
pub fn solve_shifted(
    n: usize,
    c: &[f64; MAX_NODES],
    jac: &[[f64; MAX_NODES]; MAX_NODES],
    b: &mut [f64; MAX_NODES],
) -> bool {
    let a = shifted(n, c, jac);
    let mut x = *b;
    x[n..].fill(0.0);
    if eliminate::<false>(a, &mut x) {
        *b = x;
        return true;
    }
    b[n..].fill(0.0);
    eliminate::<true>(a, b)
}

fn shifted(
    n: usize,
    c: &[f64; MAX_NODES],
    jac: &[[f64; MAX_NODES]; MAX_NODES],
) -> [[f64; MAX_NODES]; MAX_NODES] {
    let mut a = [[0.0; MAX_NODES]; MAX_NODES];
    for i in 0..MAX_NODES {
        if i < n {
            for j in 0..n {
                a[i][j] = -jac[i][j];
            }
            a[i][i] += c[i];
        } else {
            a[i][i] = 1.0;
        }
    }
    a
}

/// Gaussian elimination and back substitution. Without pivoting it gives up (false) on a
/// pivot that is not positive or fell below 1e-6 of its starting diagonal (the matrix is
/// an M-matrix when diagonally dominant, and then its pivots stay positive); with
/// pivoting it fails only on a singular matrix.
#[inline]
fn eliminate<const PIVOT: bool>(
    mut a: [[f64; MAX_NODES]; MAX_NODES],
    b: &mut [f64; MAX_NODES],
) -> bool {
    const N: usize = MAX_NODES;
    let mut inv_diag = [0.0; N];
    let diag0: [f64; N] = std::array::from_fn(|i| a[i][i].abs());
    for k in 0..N {
        if PIVOT {
            let mut piv = k;
            for i in (k + 1)..N {
                if a[i][k].abs() > a[piv][k].abs() {
                    piv = i;
                }
            }
            if piv != k {
                a.swap(piv, k);
                b.swap(piv, k);
            }
        } else if a[k][k].partial_cmp(&(1e-6 * diag0[k])) != Some(std::cmp::Ordering::Greater) {
            // A pivot that lost its diagonal dominance: start over with pivoting.
            return false;
        }
        let d = a[k][k];
        if !(d != 0.0 && d.is_finite()) {
            return false;
        }
        let inv = 1.0 / d;
        inv_diag[k] = inv;
        let pivot_row = a[k];
        let bk = b[k];
        for i in (k + 1)..N {
            let f = a[i][k] * inv;
            for j in (k + 1)..N {
                a[i][j] -= f * pivot_row[j];
            }
            b[i] -= f * bk;
        }
    }
    for k in (0..N).rev() {
        let mut s = b[k];
        for j in (k + 1)..N {
            s -= a[k][j] * b[j];
        }
        b[k] = s * inv_diag[k];
    }
    true
}
