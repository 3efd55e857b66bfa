//! The study: its settings, its lines, the search of each line on Hs, and the shards.

use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::case::{run_case, Case, CaseMode, CaseResult, CaseSettings, SeaSettings};
use super::criteria::Criteria;
use crate::base::error::{Error, Result};
use crate::model::layout::Layout;
use crate::model::Model;
use crate::sim::plant::Backend;
use crate::sim::waves::steepness::is_sea_state;

/// Everything that decides a study's results: two shards merge only when their studies
/// are equal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Study {
    pub hs_m: Vec<f64>,
    pub tp_s: Vec<f64>,
    pub heading_deg: Vec<f64>,
    /// Measured time per case (after its template's warm-up), in s.
    pub duration_s: f64,
    /// The wave seeds, each a line of its own.
    pub seeds: Vec<u64>,
    pub modes: Vec<CaseMode>,
    pub dynamics: Backend,
    pub criteria: Criteria,
    /// "built-in" or the RAO file.
    pub raos: String,
    /// cos-2s directional spreading's s (None: long-crested seas).
    pub spreading_s: Option<f64>,
    /// The layout the cases run in: a shipped one's name or a file (`crate::model::layout`).
    pub layout: String,
    /// The model's fingerprint ([`model_fingerprint`]): `--model` changes the results.
    pub model: String,
    pub gangway_version: String,
}

/// A fingerprint of what the model holds (mechanism, parameters, control system, layout), not
/// of where it was read from: SHA-256 of their debug print, its first 16 hex digits.
pub fn model_fingerprint(model: &Model) -> String {
    use sha2::{Digest, Sha256};
    let text = format!(
        "{:?}{:?}{:?}{:?}{:?}",
        model.mechanism.links, model.mechanism.joints, model.params, model.control, model.layout
    );
    Sha256::digest(text.as_bytes())
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// One line: the cases along Hs for one (mode, Tp, heading, seed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Line {
    pub index: usize,
    pub mode: CaseMode,
    pub tp_s: f64,
    pub heading_deg: f64,
    pub seed: u64,
}

/// A line's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineResult {
    #[serde(flatten)]
    pub line: Line,
    /// The highest Hs of the grid that passes (None: the lowest fails).
    pub limit_hs_m: Option<f64>,
    /// The lowest Hs of the grid that fails (None: the highest passes, so the limit is at
    /// least the grid's top).
    pub first_fail_hs_m: Option<f64>,
    /// The cases run, in the order they ran (the line's highest sea state first).
    pub cases: Vec<CaseResult>,
    /// The lowest Hs of the grid beyond DNV-RP-C205's steepness limit at the line's Tp
    /// (a breaking sea, not run); None: every grid Hs is a sea state.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub breaking_hs_m: Option<f64>,
}

/// `--shard K/N`: the lines whose index is K − 1 modulo N.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// Parses `K/N`, 1 ≤ K ≤ N.
    pub fn parse(text: &str) -> std::result::Result<Shard, String> {
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| "write K/N, for example 2/8".to_string())?;
        let number = |s: &str| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| format!("{s:?} is not a whole number (write K/N)"))
        };
        let (k, n) = (number(k)?, number(n)?);
        if n == 0 || !(1..=n).contains(&k) {
            return Err(format!("the shard index {k} is outside 1...{n}"));
        }
        Ok(Shard { k, n })
    }

    pub fn holds(&self, line: usize) -> bool {
        line % self.n == self.k - 1
    }
}

/// What a shard (or a whole study) writes: its study, which shard, and its lines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardFile {
    pub study: Study,
    pub shard: Shard,
    pub lines: Vec<LineResult>,
}

/// Progress of a study, for a bar: a case finished, or a line finished with this many of
/// its budgeted cases not needed.
pub enum Progress<'a> {
    Case(&'a CaseResult),
    LineDone { unused_cases: usize },
}

impl Study {
    /// The lines, in their fixed order: mode, Tp, heading, seed.
    pub fn lines(&self) -> Vec<Line> {
        let mut lines = Vec::new();
        for &mode in &self.modes {
            for &tp_s in &self.tp_s {
                for &heading_deg in &self.heading_deg {
                    for &seed in &self.seeds {
                        lines.push(Line {
                            index: lines.len(),
                            mode,
                            tp_s,
                            heading_deg,
                            seed,
                        });
                    }
                }
            }
        }
        lines
    }

    /// The most cases a line's search runs: its highest sea state, then a bisection over
    /// the n − 1 below it, ⌈log2 n⌉ (n the grid's Hs values; 0 when n is).
    pub fn cases_per_line(&self) -> usize {
        let n = self.hs_m.len();
        if n == 0 {
            return 0;
        }
        1 + n.next_power_of_two().trailing_zeros() as usize
    }

    /// Checks the grid and the sea of every (Tp, heading) against the RAOs, before any
    /// case runs: errors name the command-line flag.
    pub fn check(&self) -> Result<()> {
        let nonempty = |flag: &str, v: &[f64]| {
            if v.is_empty() {
                Err(Error::argument(flag, "(empty)", "the grid has no values"))
            } else {
                Ok(())
            }
        };
        nonempty("--hs-m", &self.hs_m)?;
        nonempty("--tp-s", &self.tp_s)?;
        nonempty("--heading-deg", &self.heading_deg)?;
        for (flag, values) in [
            ("--hs-m", &self.hs_m),
            ("--tp-s", &self.tp_s),
            ("--heading-deg", &self.heading_deg),
        ] {
            if values.windows(2).any(|w| w[0] >= w[1]) {
                return Err(Error::argument(
                    flag,
                    format!("{values:?}"),
                    "the values must ascend",
                ));
            }
        }
        if let Some(hs) = self.hs_m.iter().find(|h| !(**h > 0.0 && **h <= 20.0)) {
            return Err(Error::argument("--hs-m", hs, "Hs must be within (0, 20] m"));
        }
        if let Some(h) = self
            .heading_deg
            .iter()
            .find(|h| !(-360.0..=360.0).contains(*h))
        {
            return Err(Error::argument(
                "--heading-deg",
                h,
                "must be within [-360, 360] degrees",
            ));
        }
        let longest = self.modes.iter().map(|m| m.warm_up_s()).fold(0.0, f64::max);
        if !(self.duration_s.is_finite()
            && self.duration_s > 0.0
            && self.duration_s + longest <= 86_400.0)
        {
            return Err(Error::argument(
                "--duration-s",
                self.duration_s,
                "must be positive and, with the warm-up, at most a day",
            ));
        }
        if self.seeds.is_empty() {
            return Err(Error::argument("--seeds", 0, "at least one seed"));
        }
        if self.modes.is_empty() {
            return Err(Error::argument("--mode", "(none)", "at least one mode"));
        }
        // The sea of each (Tp, heading) at the lowest and highest Hs: the RAO file, its
        // frequency range and headings.
        let sea = self.sea_settings();
        for &tp in &self.tp_s {
            for &heading in &self.heading_deg {
                for &hs in [self.hs_m[0], self.hs_m[self.hs_m.len() - 1]].iter() {
                    sea.sea(hs, tp, heading, self.seeds[0])
                        .motion(None, 0.0, 0.0)
                        .map_err(|why| {
                            let flag = match why.split(" = ").next() {
                                Some("hs_m") => "--hs-m",
                                Some("tp_s") => "--tp-s",
                                Some("heading_deg") => "--heading-deg",
                                Some("spreading_s") => "--spreading-s",
                                _ => "--raos",
                            };
                            Error::Domain(format!("{flag}: {why}"))
                        })?;
                }
            }
        }
        Ok(())
    }

    /// `model` placed by the study's layout.
    pub fn laid_out(&self, model: &Model) -> Result<Model> {
        model.with_layout(&Layout::load(&self.layout)?)
    }

    /// How its cases run: each failing one ends at its first violation.
    pub fn case_settings(&self) -> CaseSettings {
        CaseSettings {
            duration_s: self.duration_s,
            dynamics: self.dynamics,
            criteria: self.criteria,
            sea: self.sea_settings(),
            stop_at_first_violation: true,
        }
    }

    /// What its cases' seas share: the RAOs and the spreading.
    pub fn sea_settings(&self) -> SeaSettings {
        SeaSettings {
            raos: self.raos.clone(),
            spreading_s: self.spreading_s,
        }
    }

    /// Runs the lines of `shard`, each on one rayon thread at a time, and returns them in
    /// line order: the same for any number of threads.
    pub fn run(
        &self,
        model: &Model,
        shard: Shard,
        stop: &AtomicBool,
        progress: &(dyn Fn(Progress) + Sync),
    ) -> Result<ShardFile> {
        self.check()?;
        let model = &self.laid_out(model)?;
        let lines: Vec<Line> = self
            .lines()
            .into_iter()
            .filter(|l| shard.holds(l.index))
            .collect();
        let results: Result<Vec<LineResult>> = lines
            .par_iter()
            .map(|line| self.search(model, line, stop, progress))
            .collect();
        if stop.load(Ordering::Relaxed) {
            return Err(Error::Domain(
                "interrupted: no table written (a partial study is never presented as complete)"
                    .into(),
            ));
        }
        Ok(ShardFile {
            study: self.clone(),
            shard,
            lines: results?,
        })
    }

    /// A line's limiting Hs: its highest sea state first, then bisection below it.
    ///
    /// A passing case runs its whole duration; a failing one stops at its first violation,
    /// which well above a line's limit comes within a minute or two of simulated time
    /// (30–167 s, 64 s on average, for the tops that fail in the default study). So the highest sea state runs first:
    /// where it passes, the line is done in one case (bisection alone ran ⌈log2(n + 1)⌉
    /// passing cases there); where it fails, it cost a short case, and bisection over the
    /// values below it (the one below the grid taken to pass, the top known to fail)
    /// halves the interval until it is one step. Where failing is monotonic in Hs, which
    /// bisection assumes too, the limit is bisection's.
    fn search(
        &self,
        model: &Model,
        line: &Line,
        stop: &AtomicBool,
        progress: &(dyn Fn(Progress) + Sync),
    ) -> Result<LineResult> {
        // The grid's sea states at this Tp: Hs ascends, so they are a prefix.
        let sea_states = self
            .hs_m
            .iter()
            .take_while(|&&hs| is_sea_state(hs, line.tp_s))
            .count();
        let n = sea_states as isize;
        let (mut pass, mut fail) = (-1isize, n);
        let mut cases = Vec::new();
        while fail - pass > 1 && !stop.load(Ordering::Relaxed) {
            let mid = if cases.is_empty() {
                n - 1
            } else {
                (pass + fail) / 2
            };
            let case = Case {
                mode: line.mode,
                hs_m: self.hs_m[mid as usize],
                tp_s: line.tp_s,
                heading_deg: line.heading_deg,
                seed: line.seed,
            };
            let r = run_case(model, &case, &self.case_settings(), stop)?;
            progress(Progress::Case(&r));
            if r.pass {
                pass = mid;
            } else {
                fail = mid;
            }
            cases.push(r);
        }
        progress(Progress::LineDone {
            unused_cases: self.cases_per_line().saturating_sub(cases.len()),
        });
        Ok(LineResult {
            line: *line,
            limit_hs_m: (pass >= 0).then(|| self.hs_m[pass as usize]),
            first_fail_hs_m: (fail < n).then(|| self.hs_m[fail as usize]),
            cases,
            breaking_hs_m: self.hs_m.get(sea_states).copied(),
        })
    }
}
