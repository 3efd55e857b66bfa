//! `gangway tune`: the `pi` controller's gains by optimisation over seeded irregular seas.
//!
//! The gains are `[pi]`'s: its three position gains K_p (eq. 3.2's; the spec's are in
//! `[position]`) and its three integral times T_i. Nelder–Mead (argmin) searches them in
//! logarithms, so that they stay positive and a step is a ratio, each evaluated as
//! `control.toml` would hold it (three digits). It starts from the spec's K_p (`[position]`)
//! with T_i = 1 s on each axis ([`TuneStart::Spec`], the default), so that what it finds
//! does not depend on the `[pi]` gains it may have written before; [`TuneStart::Pi`] starts
//! from `[pi]`'s instead. What it finds on its defaults is what `control.toml` ships in `[pi]`
//! (`tests/tune.rs` runs it), checked through the default operability study in
//! docs/control.md.
//!
//! Each evaluation is a sum of terms, in mm, over the operability cases (the walk-to-work
//! layout, on the multibody) in the seas the seed draws and the spec's cycle:
//! - AMC holding the tip beside the turbine on a direct link in each of the options' seas
//!   ([`TuneOptions::seas`]: by default eight (Hs, Tp, heading) cells, [`DEFAULT_SEAS`], from
//!   head to beam seas; one sea alone overfits, since what the search gains there it pays
//!   for in the others),
//!   each scored by its hover error over the measured time, RMS + max / 4;
//! - in the first sea, AMC with 10 ms each way (the spec measured about 10 ms round trip
//!   over ADS before its fixes; 10–20 ms each way is what a PLC over a network meets),
//!   scored alike, and the bumper pressed on the turbine, scored by its force's largest
//!   departure from the setpoint at 1 mm per 50 N;
//! - the spec's operational cycle in its three sinusoid seas ([`CYCLES`]: `operation-normal`,
//!   `operation-severe`, and `operation-local` with its rotations; the spec's layout): each
//!   its AMC hold's hover error RMS + max / 4 and its settled bumper's largest departure at
//!   1 mm per 50 N; a settled bumper outside issue 27's 4000 ± 1000 N fails the cycle.
//!
//! The runs of an evaluation are independent, and run in parallel (rayon); their terms are
//! summed in their fixed order, so the score does not depend on the threads.
//!
//! A case that fails its criteria (a valve at full command, a relief valve opening, the mode
//! left, the hover or force limits), or a cycle that stops, adds 1000. The same seed, sea,
//! budget and model give the same gains, bit for bit.

use std::sync::atomic::AtomicBool;

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use serde::Serialize;

use crate::base::error::{Error, Result};
use crate::model::layout::{Layout, WALK_TO_WORK};
use crate::model::Model;
use crate::params::ControllerKind;
use crate::sim::plant::Backend;
use crate::studies::operability::case::{run_case, CaseSettings, SeaSettings};
use crate::studies::operability::{Case, CaseMode, Criteria};

/// The spec's operational cycles the score runs, each in its own sinusoid sea.
pub const CYCLES: [&str; 3] = ["operation-normal", "operation-severe", "operation-local"];

/// What a failing case adds to its score, in mm.
pub const FAILURE_PENALTY_MM: f64 = 1000.0;

/// The bumper's force departure that scores as 1 mm of hover error, in N.
pub const BUMPER_N_PER_MM: f64 = 50.0;

/// Issue 27's bumper target about the setpoint, in N: a spec cycle whose settled bumper
/// leaves it fails (and adds [`FAILURE_PENALTY_MM`]).
pub const BUMPER_TARGET_BAND_N: f64 = 1000.0;

/// The link's delay each way of the delayed AMC case, in s.
pub const DELAYED_LINK_S: f64 = 0.01;

/// A hover term's score: the hover error's RMS + max / 4, in mm.
fn hover_score_mm(rms_mm: f64, max_mm: f64) -> f64 {
    rms_mm + 0.25 * max_mm
}

/// The bumper force's largest departure from `set_n` over [`min_n`, `max_n`], in N.
fn bumper_departure_n(set_n: f64, min_n: f64, max_n: f64) -> f64 {
    (set_n - min_n).max(max_n - set_n)
}

/// A bumper term's score: the force's largest departure from `set_n`, 1 mm per 50 N.
fn bumper_score_mm(set_n: f64, min_n: f64, max_n: f64) -> f64 {
    bumper_departure_n(set_n, min_n, max_n) / BUMPER_N_PER_MM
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

/// One sea of the score: JONSWAP Hs (m), Tp (s) and heading (the direction the waves
/// travel, degrees; 180 is head seas), as the operability study's cases take them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TuneSea {
    pub hs_m: f64,
    pub tp_s: f64,
    pub heading_deg: f64,
}

/// The default seas: the first (Hs 2.5 m, Tp 8 s, 150°) where the delayed and bumper cases
/// run too; beam seas at Tp 8 s and quartering seas at Tp 10 s either side, each at the `pi`
/// controller's limiting Hs in the default operability study (the hand gains with the lead);
/// head seas at Tp 11 s and bow-quartering seas at Tp 10 s, high enough that gains which trip
/// AMC's entry or open a relief valve there fail (a score over the first four alone found
/// such gains: they lost the head and following seas of the operability study); and Hs 4 m
/// in following seas at Tp 8 s and head seas at Tp 10 s, the grid's top, where gains tuned
/// over the first six opened a relief valve 31 s into the case or left AMC at its entry.
pub const DEFAULT_SEAS: [TuneSea; 8] = [
    TuneSea {
        hs_m: 2.5,
        tp_s: 8.0,
        heading_deg: 150.0,
    },
    TuneSea {
        hs_m: 2.0,
        tp_s: 8.0,
        heading_deg: 90.0,
    },
    TuneSea {
        hs_m: 1.5,
        tp_s: 10.0,
        heading_deg: 60.0,
    },
    TuneSea {
        hs_m: 1.5,
        tp_s: 10.0,
        heading_deg: 120.0,
    },
    TuneSea {
        hs_m: 3.0,
        tp_s: 11.0,
        heading_deg: 180.0,
    },
    TuneSea {
        hs_m: 2.0,
        tp_s: 10.0,
        heading_deg: 30.0,
    },
    TuneSea {
        hs_m: 4.0,
        tp_s: 8.0,
        heading_deg: 0.0,
    },
    TuneSea {
        hs_m: 4.0,
        tp_s: 10.0,
        heading_deg: 180.0,
    },
];

/// Where the search starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum TuneStart {
    /// The spec's position gains (`[position]`) with [`START_INTEGRAL_TIME_S`].
    Spec,
    /// `control.toml`'s `[pi]` gains.
    Pi,
}

/// The integral times the search starts from with [`TuneStart::Spec`], in s: the hand
/// choice of docs/control.md (0.5 s and 2 s were worse in severe waves).
pub const START_INTEGRAL_TIME_S: [f64; 3] = [1.0; 3];

/// What `gangway tune` searches over and in.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneOptions {
    /// The seas' seed.
    pub seed: u64,
    /// The seas of the AMC cases; the first also has the delayed and the bumper case.
    pub seas: Vec<TuneSea>,
    /// Measured time of each evaluation after the case's warm-up, in s.
    pub duration_s: f64,
    /// Nelder–Mead iterations at most (each one to a few evaluations).
    pub iterations: u64,
    pub start: TuneStart,
}

impl Default for TuneOptions {
    fn default() -> TuneOptions {
        TuneOptions {
            seed: 1,
            seas: DEFAULT_SEAS.to_vec(),
            duration_s: 120.0,
            iterations: 30,
            start: TuneStart::Spec,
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
    /// The model's `control.toml` `[pi]` gains.
    pub fn of(model: &Model) -> Gains {
        Gains {
            proportional: model.control.pi.position_gains,
            integral_time_s: model.control.pi.integral_time_s,
        }
    }

    /// Where a search from `start` begins in `model`.
    pub fn start(model: &Model, start: TuneStart) -> Gains {
        let p = &model.control.position;
        match start {
            TuneStart::Spec => Gains {
                proportional: [
                    p.slew_gain_per_rad,
                    p.luff_gain_per_rad,
                    p.telescope_gain_per_m,
                ],
                integral_time_s: START_INTEGRAL_TIME_S,
            },
            TuneStart::Pi => Gains::of(model),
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
    /// "amc Hs 2.5 m Tp 8 s 150 deg", the same with ", 10 ms each way", "bumper ..." or a
    /// spec cycle's name ([`CYCLES`]).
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

/// One run of an evaluation: an operability case (its mode, the link's delay each way in
/// s, its sea), or one of the spec's cycles by name.
enum Run {
    Case(CaseMode, f64, TuneSea),
    Cycle(&'static str),
}

/// The score's cases: the options' seas, the walk-to-work layout; and the spec's cycles.
struct Problem<'a> {
    model: &'a Model,
    /// The model as given (the spec's layout), for the spec's cycles.
    spec_model: &'a Model,
    seas: &'a [TuneSea],
    seed: u64,
    settings: CaseSettings,
    /// Each set of gains evaluated, by their bits: the search revisits rounded gains, and
    /// the report asks again for the start and the best.
    evaluated: std::sync::Mutex<std::collections::HashMap<[u64; 6], Evaluation>>,
}

impl Problem<'_> {
    /// The gains' evaluation, run once per set of gains.
    fn evaluate(&self, gains: Gains) -> Result<Evaluation> {
        let key: [u64; 6] = std::array::from_fn(|k| gains.to_vec()[k].to_bits());
        if let Some(e) = self.evaluated.lock().expect("not poisoned").get(&key) {
            return Ok(e.clone());
        }
        let e = self.run(gains)?;
        self.evaluated
            .lock()
            .expect("not poisoned")
            .insert(key, e.clone());
        Ok(e)
    }

    /// The runs under these gains, in parallel; their terms in a fixed order.
    fn run(&self, gains: Gains) -> Result<Evaluation> {
        let first = self.seas[0];
        let runs: Vec<Run> = self
            .seas
            .iter()
            .map(|&sea| Run::Case(CaseMode::Amc, 0.0, sea))
            .chain([
                Run::Case(CaseMode::Amc, DELAYED_LINK_S, first),
                Run::Case(CaseMode::Bumper, 0.0, first),
            ])
            .chain(CYCLES.iter().map(|&c| Run::Cycle(c)))
            .collect();
        let terms: Result<Vec<Term>> = runs
            .par_iter()
            .map(|run| match run {
                Run::Case(mode, delay_s, sea) => self.case(gains, *mode, *delay_s, sea),
                Run::Cycle(name) => self.operational_cycle(gains, name),
            })
            .collect();
        let terms = terms?;
        Ok(Evaluation {
            gains,
            score_mm: terms.iter().map(|t| t.score_mm).sum(),
            terms,
        })
    }

    /// One operability case under these gains, as a term.
    fn case(&self, gains: Gains, mode: CaseMode, delay_s: f64, sea: &TuneSea) -> Result<Term> {
        let stop = AtomicBool::new(false);
        let mut model = gains.apply(self.model);
        model.control.link.sensor_delay_s = delay_s;
        model.control.link.command_delay_s = delay_s;
        let case = Case {
            mode,
            hs_m: sea.hs_m,
            tp_s: sea.tp_s,
            heading_deg: sea.heading_deg,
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
        let link = if delay_s > 0.0 {
            format!(", {} ms each way", delay_s * 1e3)
        } else {
            String::new()
        };
        Ok(Term {
            name: format!(
                "{} Hs {} m Tp {} s {} deg{link}",
                mode.name(),
                sea.hs_m,
                sea.tp_s,
                sea.heading_deg
            ),
            hover_error_rms_mm: r.hover_error_rms_mm,
            hover_error_max_mm: r.hover_error_max_mm,
            bumper_force_min_n: r.bumper_force_min_n,
            bumper_force_max_n: r.bumper_force_max_n,
            failed: r.failed,
            score_mm: measured + penalty,
        })
    }

    /// One of the spec's operational cycles under these gains.
    fn operational_cycle(&self, gains: Gains, name: &str) -> Result<Term> {
        let model = gains.apply(self.spec_model);
        let scenario = crate::scenario::Scenario::load(&model, name)?;
        let stop = AtomicBool::new(false);
        let opts = crate::studies::run::RunOptions {
            realtime: false,
            sinks: Vec::new(),
            stop: &stop,
            controller: None,
        };
        let (summary, mut failed) = match crate::studies::run::run(&model, &scenario, opts) {
            Ok(s) => (Some(s), Vec::new()),
            Err(e) => (None, vec![format!("simulation error: {e}")]),
        };
        let c = summary.and_then(|s| s.control);
        let (hold, bumper) = match &c {
            Some(c) => (c.amc_hold.tip_error_mm, c.bumper_settled.bumper_force_n),
            None => Default::default(),
        };
        let set = model.control.bumper.force_setpoint_n;
        if c.is_some() && bumper_departure_n(set, bumper.min, bumper.max) > BUMPER_TARGET_BAND_N {
            failed.push(format!(
                "bumper settled {:.0}-{:.0} N, outside {set:.0} ± {BUMPER_TARGET_BAND_N:.0} N",
                bumper.min, bumper.max
            ));
        }
        let departure_mm = bumper_score_mm(set, bumper.min, bumper.max);
        let penalty = if failed.is_empty() && c.is_some() {
            0.0
        } else {
            FAILURE_PENALTY_MM
        };
        Ok(Term {
            name: name.into(),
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
    let start = Gains::start(model, o.start);
    if o.seas.is_empty() {
        return Err(Error::Domain(
            "gangway tune: no sea to score the gains in (give at least one --sea)".into(),
        ));
    }
    let names = match o.start {
        TuneStart::Spec => [
            "position.slew_gain_per_rad",
            "position.luff_gain_per_rad",
            "position.telescope_gain_per_m",
            "the start's integral_time_s[0]",
            "the start's integral_time_s[1]",
            "the start's integral_time_s[2]",
        ],
        TuneStart::Pi => GAIN_NAMES,
    };
    if let Some((name, v)) = names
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
        seas: &o.seas,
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
