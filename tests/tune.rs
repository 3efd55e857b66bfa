//! `gangway tune`: Nelder–Mead over the `pi` controller's gains in seeded irregular seas.

mod common;

use gangway::studies::tune::{
    tune, Gains, TuneOptions, TuneSea, TuneStart, BUMPER_N_PER_MM, DEFAULT_SEAS,
    FAILURE_PENALTY_MM, START_INTEGRAL_TIME_S,
};

/// A short search: 30 s measured per case, a few iterations, the first two default seas.
fn short(seed: u64) -> TuneOptions {
    TuneOptions {
        seed,
        seas: DEFAULT_SEAS[..2].to_vec(),
        duration_s: 30.0,
        iterations: 4,
        start: TuneStart::Spec,
    }
}

/// The same seed gives the same gains and scores bit for bit; the tuned gains, rounded to
/// three digits and run again, score no worse than the start (a vertex of the first
/// simplex); a score is the sum of its cases' (AMC's hover error RMS + max / 4 in each sea,
/// and delayed in the first; the bumper's largest departure at 50 N a mm; `operation-severe`'s
/// hold and bumper alike, and `operation-normal`'s and `operation-local`'s; the failure
/// penalty), in that order; another seed is another sea, and the same spec cycles.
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
    // It starts from the spec's K_p with T_i = 1 s, whatever [pi] holds.
    let p = &model.control.position;
    assert_eq!(
        a.start.gains,
        Gains {
            proportional: [
                p.slew_gain_per_rad,
                p.luff_gain_per_rad,
                p.telescope_gain_per_m
            ],
            integral_time_s: START_INTEGRAL_TIME_S,
        }
    );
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
            let bumper = t.name.starts_with("bumper");
            let measured = if bumper {
                departure
            } else if t.name.starts_with("operation-") {
                hover + departure
            } else {
                hover
            };
            if !bumper {
                assert!(t.hover_error_rms_mm > 0.0);
                assert!(t.hover_error_max_mm >= t.hover_error_rms_mm);
            }
            assert_eq!(t.score_mm, measured + penalty, "{}", t.name);
            sum += t.score_mm;
        }
        assert_eq!(e.score_mm, sum);
        let names: Vec<&str> = e.terms.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "amc Hs 2.5 m Tp 8 s 150 deg",
                "amc Hs 2 m Tp 8 s 90 deg",
                "amc Hs 2.5 m Tp 8 s 150 deg, 10 ms each way",
                "bumper Hs 2.5 m Tp 8 s 150 deg",
                "operation-normal",
                "operation-severe",
                "operation-local",
            ]
        );
    }
    // Each sea is its own, and the delayed case is the delayed link's.
    let t = &a.start.terms;
    assert_ne!(t[0].score_mm, t[1].score_mm);
    assert_ne!(t[0].score_mm, t[2].score_mm);
    // Each gain to three significant digits, as control.toml holds it.
    for g in a.tuned.gains.to_vec() {
        let digits = format!("{:e}", g);
        let mantissa = digits.split('e').next().unwrap().replace(['.', '-'], "");
        assert!(mantissa.len() <= 3, "{g}");
    }
    let c = tune(&model, &short(2)).unwrap();
    assert_ne!(c.start.terms[0].score_mm, a.start.terms[0].score_mm);
    assert_eq!(c.start.terms[4..], a.start.terms[4..]);
}

/// A gain that is not positive cannot be searched in logarithms: one error naming it, from
/// either start; and a search needs a sea.
#[test]
fn tune_refuses_a_gain_that_is_not_positive() {
    let mut model = common::model();
    model.control.pi.integral_time_s[2] = 0.0;
    let from_pi = TuneOptions {
        start: TuneStart::Pi,
        ..short(1)
    };
    let e = tune(&model, &from_pi).unwrap_err().to_string();
    assert!(e.contains("pi.integral_time_s[2] = 0"), "{e}");
    model.control.position.telescope_gain_per_m = 0.0;
    let e = tune(&model, &short(1)).unwrap_err().to_string();
    assert!(e.contains("position.telescope_gain_per_m = 0"), "{e}");
    let none = TuneOptions {
        seas: Vec::<TuneSea>::new(),
        ..short(1)
    };
    let e = tune(&common::model(), &none).unwrap_err().to_string();
    assert!(e.contains("no sea"), "{e}");
}

/// Issue 27: `gangway tune` on its defaults (seed 1, from the spec's K_p with T_i = 1 s, the
/// lead of the shipped `[pi]` on) prints the gains `model/control.toml` ships in `[pi]`, read
/// from the file's text, and scores them better than its start. The whole search, about
/// 4 minutes on two cores.
#[test]
fn gangway_tune_on_its_defaults_prints_the_shipped_gains() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(["tune", "--json"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let t: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let gains = |what: &str| -> Vec<f64> {
        t["tuned"]["gains"][what]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/model/control.toml"))
        .unwrap();
    let file: toml::Value = toml::from_str(&text).unwrap();
    let shipped = |key: &str| -> Vec<f64> {
        file["pi"][key]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_float().unwrap())
            .collect()
    };
    assert_eq!(gains("proportional"), shipped("position_gains"));
    assert_eq!(gains("integral_time_s"), shipped("integral_time_s"));
    let score = |which: &str| t[which]["score_mm"].as_f64().unwrap();
    eprintln!(
        "start {:.2} mm, tuned {:.2} mm",
        score("start"),
        score("tuned")
    );
    assert!(score("tuned") < score("start"));
    // It started from the spec's K_p, control.toml's [position].
    let spec: Vec<serde_json::Value> = [
        "slew_gain_per_rad",
        "luff_gain_per_rad",
        "telescope_gain_per_m",
    ]
    .map(|k| file["position"][k].as_float().unwrap().into())
    .into();
    assert_eq!(
        t["start"]["gains"]["proportional"],
        serde_json::Value::from(spec)
    );
}
