//! Helpers shared by the integration tests.
#![allow(dead_code)]

use gangway::{JointPositions, Model};

pub fn model() -> Model {
    Model::embedded().expect("the embedded model loads")
}

/// The embedded model under the spec's controller (`controller = "spec"`), and `[pi]` with
/// the hand gains (the spec's K_p with T_i = 1 s, where `gangway tune` starts) without the
/// lead (`pressure_lead_ratio = 1`): the model the spec's figures are of, and the `spec` and
/// `pi` rows of docs/control.md's tables, whatever control.toml ships.
pub fn spec_model() -> Model {
    use gangway::studies::tune::{Gains, TuneStart};
    let mut m = model();
    let hand = Gains::start(&m, TuneStart::Spec);
    m.control.controller = gangway::params::ControllerKind::Spec;
    m.control.pi.position_gains = hand.proportional;
    m.control.pi.integral_time_s = hand.integral_time_s;
    m.control.pi.pressure_lead_ratio = 1.0;
    m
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

/// What the spec's hand model (appendix C.4) leaves out of the slew and luff inertias at
/// pose `q`, in kg·m², written out from Tables 3.1 and 3.2. For boom and telescope, centres
/// (x, y, z) in the boom frame, the exact slew inertia about its axis is
/// Σ [Izz c² + Ixx s² + m ((L2 + x c − z s)² + y²)] (the boom tilted by θ, principal axes
/// along the links), the hand model's Σ [Izz c² + Ixx s² + m x² c²]; it also drops the
/// king's centre offset. The luff inertias differ by Σ m z².
pub fn hand_model_dropped_inertias_kgm2(q: &JointPositions) -> (f64, f64) {
    let l2 = 0.04;
    let king = 11999.0 * (0.16f64.powi(2) + 0.319f64.powi(2));
    let (s, c) = q.luff_angle_rad.sin_cos();
    let d = q.telescope_extension_m;
    let bodies = [
        (4114.0, 9.953, 0.048, 0.089),
        (2911.0, 0.2 + 10.852 + d, 0.0, 0.29 + 0.12),
    ];
    let slew = king
        + bodies
            .iter()
            .map(|&(m, x, y, z)| m * ((l2 + x * c - z * s).powi(2) + y * y - x * x * c * c))
            .sum::<f64>();
    let luff = bodies.iter().map(|&(m, _, _, z)| m * z * z).sum();
    (slew, luff)
}

/// A file of a folder, or a panic naming it.
/// The number a TOML text gives `key` on the first line that starts with it (its comment
/// cut), read as text: a value to check a parse against, independently of it.
pub fn toml_number(text: &str, key: &str) -> f64 {
    let line = text.lines().find(|l| l.starts_with(key)).unwrap();
    let v = line.split('=').nth(1).unwrap().split('#').next().unwrap();
    v.trim().parse().unwrap()
}

pub fn read(dir: &std::path::Path, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}/{file}: {e}", dir.display()))
}

/// The files of `gangway operability --out`, compared byte for byte.
pub fn assert_same_tables(a: &std::path::Path, b: &std::path::Path) {
    for f in [
        "cases.json",
        "cases.csv",
        "limits.json",
        "limits.csv",
        "limits.md",
        "operability.png",
    ] {
        assert!(
            read(a, f) == read(b, f),
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

/// A small operability study: 4 lines of 10 s cases.
pub const SMALL_STUDY: [&str; 8] = [
    "--hs-m",
    "1:3:1",
    "--tp-s",
    "6:10:4",
    "--heading-deg",
    "90:180:90",
    "--duration-s",
    "10",
];

/// Runs `scenario` to its end with `sink` watching (no recording, not paced); its summary.
pub fn run_with(
    model: &Model,
    scenario: &gangway::scenario::Scenario,
    sink: &mut dyn gangway::runtime::runner::Sink,
) -> gangway::studies::run::Summary {
    let stop = std::sync::atomic::AtomicBool::new(false);
    let opts = gangway::studies::run::RunOptions {
        realtime: false,
        sinks: vec![sink],
        stop: &stop,
        controller: None,
    };
    gangway::studies::run::run(model, scenario, opts).unwrap()
}

/// The embedded model placed by the walk-to-work layout (the operability study's default).
pub fn walk_to_work() -> Model {
    on_walk_to_work(model())
}

/// `model` on the walk-to-work layout.
pub fn on_walk_to_work(model: Model) -> Model {
    model
        .with_layout(&gangway::model::layout::Layout::load("walk-to-work").unwrap())
        .expect("the walk-to-work layout applies")
}

/// ∫ₐᵇ f by Simpson's rule on `n` (even) intervals.
pub fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let sum: f64 = (0..=n)
        .map(|k| {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(a + h * k as f64)
        })
        .sum();
    sum * h / 3.0
}
