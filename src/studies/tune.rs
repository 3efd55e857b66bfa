//! `gangway tune`: the `pi` controller's gains by optimisation over a seeded irregular sea.
//!
//! The gains are `[pi]`'s: its three position gains K_p (eq. 3.2's; the spec's are in
//! `[position]`) and its three integral times T_i. Nelder–Mead (argmin) searches them in
//! logarithms, so that they stay positive and a step is a ratio, from the model's
//! `control.toml` values, each evaluated as `control.toml` would hold it (three digits).
//!
//! Each evaluation is the sum of four terms, in mm:
//! - three operability cases (the walk-to-work layout, on the multibody) in the sea the seed
//!   draws: AMC holding the tip beside the turbine on a direct link and with 10 ms each way
//!   (the spec measured about 10 ms round trip over ADS before its fixes; 10–20 ms each way
//!   is what a PLC over a network meets), each scored by its hover error over the measured
//!   time, RMS + max / 4; and the bumper pressed on the turbine, scored by its force's
//!   largest departure from the setpoint at 1 mm per 50 N;
//! - the spec's operational cycle in its severe sinusoid (`operation-severe`, the spec's
//!   layout): its AMC hold's hover error RMS + max / 4 and its settled bumper's largest
//!   departure at 1 mm per 50 N.
//!
//! A case that fails its criteria (a valve at full command, a relief valve opening, the mode
//! left, the hover or force limits), or a cycle that stops, adds 1000. The same seed, sea,
//! budget and model give the same gains, bit for bit.

use std::sync::atomic::AtomicBool;

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use serde::Serialize;

use crate::base::error::{Error, Result};
use crate::model::layout::{Layout, WALK_TO_WORK};
use crate::model::Model;
use crate::params::ControllerKind;
use crate::sim::plant::Backend;
use crate::studies::operability::case::{run_case, CaseSettings, SeaSettings};
use crate::studies::operability::{Case, CaseMode, Criteria};

/// What a failing case adds to its score, in mm.
pub const FAILURE_PENALTY_MM: f64 = 1000.0;

/// The bumper's force departure that scores as 1 mm of hover error, in N.
pub const BUMPER_N_PER_MM: f64 = 50.0;

/// The link's delay each way of the delayed AMC case, in s.
pub const DELAYED_LINK_S: f64 = 0.01;

/// A hover term's score: the hover error's RMS + max / 4, in mm.
fn hover_score_mm(rms_mm: f64, max_mm: f64) -> f64 {
    rms_mm + 0.25 * max_mm
}

/// A bumper term's score: the force's largest departure from `set_n`, 1 mm per 50 N.
fn bumper_score_mm(set_n: f64, min_n: f64, max_n: f64) -> f64 {
    (set_n - min_n).max(max_n - set_n) / BUMPER_N_PER_MM
}

/// The gains' names, in the order of [`Gains::to_vec`].
pub const GAIN_NAMES: [&str; 6] = [
    "pi.position_gains[0]",
    "pi.position_gains[1]",
    "pi.position_gains[2]",
    "pi.integral_time_s[0]",
    "pi.integral_time_s[1]",
    "pi.integral_time_s[2]",
];

/// What `gangway tune` searches over and in.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneOptions {
    /// The sea's seed.
    pub seed: u64,
    pub hs_m: f64,
    pub tp_s: f64,
    pub heading_deg: f64,
    /// Measured time of each evaluation after the case's warm-up, in s.
    pub duration_s: f64,
    /// Nelder–Mead iterations at most (each one to a few evaluations).
    pub iterations: u64,
}

impl Default for TuneOptions {
    fn default() -> TuneOptions {
        TuneOptions {
            seed: 1,
            hs_m: 2.5,
            tp_s: 8.0,
            heading_deg: 150.0,
            duration_s: 120.0,
            iterations: 60,
        }
    }
}

/// The six gains: K_p per axis (1/rad, 1/rad, 1/m) and T_i per axis (s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gains {
    pub proportional: [f64; 3],
    pub integral_time_s: [f64; 3],
}

impl Gains {
    /// The model's `control.toml` gains.
    pub fn of(model: &Model) -> Gains {
        Gains {
            proportional: model.control.pi.position_gains,
            integral_time_s: model.control.pi.integral_time_s,
        }
    }

    pub fn to_vec(self) -> Vec<f64> {
        self.proportional
            .into_iter()
            .chain(self.integral_time_s)
            .collect()
    }

    fn from_slice(v: &[f64]) -> Gains {
        Gains {
            proportional: [v[0], v[1], v[2]],
            integral_time_s: [v[3], v[4], v[5]],
        }
    }

    /// Each gain to three significant digits, as `control.toml` would hold it.
    pub fn rounded(self) -> Gains {
        let r = |x: f64| {
            if x == 0.0 {
                return 0.0;
            }
            let scale = 10f64.powi(2 - x.abs().log10().floor() as i32);
            (x * scale).round() / scale
        };
        Gains {
            proportional: self.proportional.map(r),
            integral_time_s: self.integral_time_s.map(r),
        }
    }

    /// The model with these gains, under the `pi` controller.
    pub fn apply(&self, model: &Model) -> Model {
        let mut m = model.clone();
        m.control.controller = ControllerKind::Pi;
        m.control.pi.position_gains = self.proportional;
        m.control.pi.integral_time_s = self.integral_time_s;
        m
    }
}

/// One case of an evaluation: what it measured and its share of the score.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Term {
    /// "amc", "amc, 10 ms each way" or "bumper".
    pub name: String,
    pub hover_error_rms_mm: f64,
    pub hover_error_max_mm: f64,
    pub bumper_force_min_n: f64,
    pub bumper_force_max_n: f64,
    pub failed: Vec<String>,
    pub score_mm: f64,
}

/// One evaluation: the gains, each case's measures, and the score (their sum).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    pub gains: Gains,
    pub terms: Vec<Term>,
    pub score_mm: f64,
}

/// What `gangway tune` found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tuned {
    pub start: Evaluation,
    /// The best gains Nelder–Mead found (to three digits, as each evaluation rounds them),
    /// evaluated again.
    pub tuned: Evaluation,
    pub evaluations: u64,
    pub iterations: u64,
}

/// The score's cases: the options' sea, the walk-to-work layout; and the spec's cycle.
struct Problem<'a> {
    model: &'a Model,
    /// The model as given (the spec's layout), for `operation-severe`.
    spec_model: &'a Model,
    hs_m: f64,
    tp_s: f64,
    heading_deg: f64,
    seed: u64,
    settings: CaseSettings,
    /// Each set of gains evaluated, by their bits: the search revisits rounded gains, and
    /// the report asks again for the start and the best.
    evaluated: std::cell::RefCell<std::collections::HashMap<[u64; 6], Evaluation>>,
}

impl Problem<'_> {
    /// The gains' evaluation, run once per set of gains.
    fn evaluate(&self, gains: Gains) -> Result<Evaluation> {
        let key: [u64; 6] = std::array::from_fn(|k| gains.to_vec()[k].to_bits());
        if let Some(e) = self.evaluated.borrow().get(&key) {
            return Ok(e.clone());
        }
        let e = self.run(gains)?;
        self.evaluated.borrow_mut().insert(key, e.clone());
        Ok(e)
    }

    /// The four runs under these gains.
    fn run(&self, gains: Gains) -> Result<Evaluation> {
        let stop = AtomicBool::new(false);
        let mut terms = Vec::new();
        for (name, mode, delay_s) in [
            ("amc", CaseMode::Amc, 0.0),
            ("amc, 10 ms each way", CaseMode::Amc, DELAYED_LINK_S),
            ("bumper", CaseMode::Bumper, 0.0),
        ] {
            let mut model = gains.apply(self.model);
            model.control.link.sensor_delay_s = delay_s;
            model.control.link.command_delay_s = delay_s;
            let case = Case {
                mode,
                hs_m: self.hs_m,
                tp_s: self.tp_s,
                heading_deg: self.heading_deg,
                seed: self.seed,
            };
            let r = run_case(&model, &case, &self.settings, &stop)?;
            let penalty = if r.pass { 0.0 } else { FAILURE_PENALTY_MM };
            let measured = match mode {
                CaseMode::Amc => hover_score_mm(r.hover_error_rms_mm, r.hover_error_max_mm),
                CaseMode::Bumper => bumper_score_mm(
                    model.control.bumper.force_setpoint_n,
                    r.bumper_force_min_n,
                    r.bumper_force_max_n,
                ),
            };
            terms.push(Term {
                name: name.into(),
                hover_error_rms_mm: r.hover_error_rms_mm,
                hover_error_max_mm: r.hover_error_max_mm,
                bumper_force_min_n: r.bumper_force_min_n,
                bumper_force_max_n: r.bumper_force_max_n,
                failed: r.failed,
                score_mm: measured + penalty,
            });
        }
        terms.push(self.operational_cycle(gains)?);
        Ok(Evaluation {
            gains,
            score_mm: terms.iter().map(|t| t.score_mm).sum(),
            terms,
        })
    }

    /// The spec's operational cycle in severe waves under these gains.
    fn operational_cycle(&self, gains: Gains) -> Result<Term> {
        let model = gains.apply(self.spec_model);
        let scenario = crate::scenario::Scenario::load(&model, "operation-severe")?;
        let stop = AtomicBool::new(false);
        let opts = crate::studies::run::RunOptions {
            realtime: false,
            sinks: Vec::new(),
            stop: &stop,
            controller: None,
        };
        let (summary, failed) = match crate::studies::run::run(&model, &scenario, opts) {
            Ok(s) => (Some(s), Vec::new()),
            Err(e) => (None, vec![format!("simulation error: {e}")]),
        };
        let c = summary.and_then(|s| s.control);
        let (hold, bumper) = match &c {
            Some(c) => (c.amc_hold.tip_error_mm, c.bumper_settled.bumper_force_n),
            None => Default::default(),
        };
        let departure_mm = bumper_score_mm(
            model.control.bumper.force_setpoint_n,
            bumper.min,
            bumper.max,
        );
        let penalty = if failed.is_empty() && c.is_some() {
            0.0
        } else {
            FAILURE_PENALTY_MM
        };
        Ok(Term {
            name: "operation-severe".into(),
            hover_error_rms_mm: hold.rms(),
            hover_error_max_mm: hold.max,
            bumper_force_min_n: bumper.min,
            bumper_force_max_n: bumper.max,
            score_mm: hover_score_mm(hold.rms(), hold.max) + departure_mm + penalty,
            failed,
        })
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, log_gains: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        // The gains as control.toml will hold them: the search scores what it reports.
        let gains =
            Gains::from_slice(&log_gains.iter().map(|x| x.exp()).collect::<Vec<_>>()).rounded();
        // Beyond what control.toml accepts (T_i up to 1000 s): not a candidate.
        if gains.integral_time_s.iter().any(|t| *t > 1e3) {
            return Ok(f64::MAX / 4.0);
        }
        Ok(self.evaluate(gains)?.score_mm)
    }
}

/// Tunes the `pi` controller's gains from the model's, over the options' sea.
pub fn tune(model: &Model, o: &TuneOptions) -> Result<Tuned> {
    let start = Gains::of(model);
    if let Some((name, v)) = GAIN_NAMES
        .iter()
        .zip(start.to_vec())
        .find(|(_, v)| !(*v > 0.0 && v.is_finite()))
    {
        return Err(Error::Domain(format!(
            "gangway tune: control.toml {name} = {v}: the search is in logarithms, every gain must be positive"
        )));
    }
    let spec_model = model;
    let model = model.with_layout(&Layout::load(WALK_TO_WORK)?)?;
    let problem = Problem {
        model: &model,
        spec_model,
        hs_m: o.hs_m,
        tp_s: o.tp_s,
        heading_deg: o.heading_deg,
        seed: o.seed,
        settings: CaseSettings {
            duration_s: o.duration_s,
            dynamics: Backend::Multibody,
            criteria: Criteria::embedded(),
            sea: SeaSettings::built_in(),
            // Run to the end: a failing case's score still ranks it by its hover error.
            stop_at_first_violation: false,
        },
        evaluated: Default::default(),
    };
    let first = problem.evaluate(start)?;
    // The simplex: the start and, per gain, the start with that gain 1.5 times larger.
    let x0: Vec<f64> = start.to_vec().iter().map(|g| g.ln()).collect();
    let simplex: Vec<Vec<f64>> = std::iter::once(x0.clone())
        .chain((0..x0.len()).map(|k| {
            let mut x = x0.clone();
            x[k] += 1.5f64.ln();
            x
        }))
        .collect();
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-3)
        .map_err(|e| Error::Domain(format!("gangway tune: {e}")))?;
    let result = Executor::new(problem, solver)
        .configure(|s| s.max_iters(o.iterations))
        .run()
        .map_err(|e| match e.downcast::<Error>() {
            Ok(e) => e,
            Err(e) => Error::Domain(format!("gangway tune: {e}")),
        })?;
    let state = result.state();
    let best: Vec<f64> = state
        .get_best_param()
        .map(|x| x.iter().map(|v| v.exp()).collect())
        .unwrap_or_else(|| start.to_vec());
    let evaluations = state
        .get_func_counts()
        .get("cost_count")
        .copied()
        .unwrap_or(0);
    let iterations = state.get_iter();
    let tuned = result
        .problem
        .problem
        .as_ref()
        .expect("the executor hands its problem back")
        .evaluate(Gains::from_slice(&best).rounded())?;
    Ok(Tuned {
        start: first,
        tuned,
        evaluations,
        iterations,
    })
}
