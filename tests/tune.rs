//! `gangway tune`: Nelder–Mead over the `pi` controller's gains in a seeded irregular sea.

mod common;

use gangway::studies::tune::{tune, TuneOptions, BUMPER_N_PER_MM, FAILURE_PENALTY_MM};

/// A short search: 30 s measured per case, a few iterations.
fn short(seed: u64) -> TuneOptions {
    TuneOptions {
        seed,
        duration_s: 30.0,
        iterations: 4,
        ..TuneOptions::default()
    }
}

/// The same seed gives the same gains and scores bit for bit; the tuned gains, rounded to
/// three digits and run again, score no worse than the start (a vertex of the first
/// simplex); a score is the sum of its cases' (AMC's hover error RMS + max / 4, direct and
/// delayed; the bumper's largest departure at 50 N a mm; `operation-severe`'s hold and
/// bumper alike; the failure penalty); another seed is another sea, and the same
/// `operation-severe`.
#[test]
fn tune_reproduces_its_gains_from_its_seed_and_does_not_end_worse_than_it_started() {
    let model = common::model();
    let a = tune(&model, &short(1)).unwrap();
    let b = tune(&model, &short(1)).unwrap();
    assert_eq!(a, b);
    eprintln!(
        "seed 1: start {:.2} mm, tuned {:.2} mm over {} evaluations ({:?})",
        a.start.score_mm, a.tuned.score_mm, a.evaluations, a.tuned.gains
    );
    assert!(a.evaluations >= 7, "{} evaluations", a.evaluations);
    assert!(a.tuned.score_mm <= a.start.score_mm);
    assert_ne!(a.tuned.gains, a.start.gains);
    // The score, recomputed from each case's measures.
    let set = model.control.bumper.force_setpoint_n;
    for e in [&a.start, &a.tuned] {
        let mut sum = 0.0;
        for t in &e.terms {
            let penalty = if t.failed.is_empty() {
                0.0
            } else {
                FAILURE_PENALTY_MM
            };
            let departure =
                (set - t.bumper_force_min_n).max(t.bumper_force_max_n - set) / BUMPER_N_PER_MM;
            let hover = t.hover_error_rms_mm + 0.25 * t.hover_error_max_mm;
            let measured = match t.name.as_str() {
                "bumper" => departure,
                "operation-severe" => hover + departure,
                _ => hover,
            };
            if t.name != "bumper" {
                assert!(t.hover_error_rms_mm > 0.0);
                assert!(t.hover_error_max_mm >= t.hover_error_rms_mm);
            }
            assert_eq!(t.score_mm, measured + penalty, "{}", t.name);
            sum += t.score_mm;
        }
        assert_eq!(e.score_mm, sum);
        assert_eq!(e.terms.len(), 4);
    }
    // The delayed case is the delayed link's: it differs from the direct one.
    assert_ne!(a.start.terms[0].score_mm, a.start.terms[1].score_mm);
    // Each gain to three significant digits, as control.toml holds it.
    for g in a.tuned.gains.to_vec() {
        let digits = format!("{:e}", g);
        let mantissa = digits.split('e').next().unwrap().replace(['.', '-'], "");
        assert!(mantissa.len() <= 3, "{g}");
    }
    let c = tune(&model, &short(2)).unwrap();
    assert_ne!(c.start.terms[0].score_mm, a.start.terms[0].score_mm);
    assert_eq!(c.start.terms[3], a.start.terms[3]);
}

/// A gain that is not positive cannot be searched in logarithms: one error naming it.
#[test]
fn tune_refuses_a_gain_that_is_not_positive() {
    let mut model = common::model();
    model.control.pi.integral_time_s[2] = 0.0;
    let e = tune(&model, &short(1)).unwrap_err().to_string();
    assert!(e.contains("pi.integral_time_s[2] = 0"), "{e}");
}
