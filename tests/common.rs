//! Helpers shared by the integration tests.
#![allow(dead_code)]

use gangway::{JointPositions, Model};

pub fn model() -> Model {
    Model::embedded().expect("the embedded model loads")
}

/// A grid over the URDF joint limits, `n` points per joint, limits included.
pub fn joint_grid(model: &Model, n: usize) -> Vec<JointPositions> {
    let m = &model.mechanism;
    let span = |i: usize, k: usize| {
        let j = m.actuated_joint(i);
        j.lower + (j.upper - j.lower) * k as f64 / (n - 1) as f64
    };
    let mut out = Vec::with_capacity(n * n * n);
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                out.push(JointPositions::new(span(0, a), span(1, b), span(2, c)));
            }
        }
    }
    out
}

/// |got − expected| ≤ rel·|expected|: a relative tolerance, nothing absolute hidden in it
/// (an expected 0 must then be met exactly; use [`assert_abs`] there).
pub fn assert_rel(what: &str, got: f64, expected: f64, rel: f64) {
    let err = (got - expected).abs();
    assert!(
        err <= rel * expected.abs(),
        "{what}: {got} vs {expected} (relative error {:e}, allowed {rel:e})",
        err / expected.abs()
    );
}

/// |got − expected| ≤ `tolerance`, an absolute tolerance in the quantity's own `unit`
/// (named in the message), for expected values at or near zero.
pub fn assert_abs(what: &str, got: f64, expected: f64, tolerance: f64, unit: &str) {
    let err = (got - expected).abs();
    assert!(
        err <= tolerance,
        "{what}: {got} vs {expected} {unit} (error {err:e} {unit}, allowed {tolerance:e} {unit})"
    );
}
