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

/// |a − b| ≤ tol·max(|b|, floor).
pub fn assert_close(what: &str, a: f64, b: f64, rel: f64, floor: f64) {
    let err = (a - b).abs();
    assert!(
        err <= rel * b.abs().max(floor),
        "{what}: {a} vs {b} (error {err:e}, allowed {rel:e} relative)"
    );
}
