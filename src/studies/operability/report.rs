//! The study's tables: the limiting Hs per (Tp, heading) and mode, the percent operability
//! over a scatter diagram, and the files of `--out DIR`; the merge of shards.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use super::heatmap::{HeatMap, Panel};
use super::scatter::{Operability, Scatter};
use super::study::{LineResult, Shard, ShardFile, Study};
use super::CaseMode;
use crate::base::error::{Error, Result};

/// One mode's limits (or, for "both", the lower of the two modes').
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// "amc", "bumper", or "amc+bumper".
    pub mode: String,
    pub tp_s: Vec<f64>,
    pub heading_deg: Vec<f64>,
    /// `[tp][heading]`: the highest Hs that passes for every seed (None: the lowest fails).
    pub limit_hs_m: Vec<Vec<Option<f64>>>,
    /// `[tp][heading]`: a failure was found on the grid (false: the limit is at least the
    /// value shown).
    pub reached: Vec<Vec<bool>>,
    /// `[tp][heading]`: the lowest grid Hs that breaks at that Tp (DNV-RP-C205's steepness
    /// limit): not a sea state, not run. Absent when every cell is a sea state.
    #[serde(skip_serializing_if = "no_breaking")]
    pub breaking_hs_m: Vec<Vec<Option<f64>>>,
    /// Per scatter diagram (the report's `scatters`, in order), per heading.
    pub operability: Vec<Vec<Operability>>,
}

/// The whole study's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    pub study: Study,
    pub cases_run: usize,
    /// Cases the twin could not finish (they count as failures).
    pub simulation_errors: usize,
    /// The scatter diagrams the percentages are over.
    pub scatters: Vec<String>,
    pub tables: Vec<Table>,
}

impl Report {
    /// The tables as the heat map draws them: each cell coloured from red at the grid's
    /// lowest Hs (or below it) to green at its highest, labelled as the Markdown table.
    pub fn heat_map(&self) -> HeatMap {
        let study = &self.study;
        let (lo, hi) = (study.hs_m[0], study.hs_m[study.hs_m.len() - 1]);
        let panels = self
            .tables
            .iter()
            .map(|t| Panel {
                title: format!("limiting Hs (m): {}, layout {}", t.mode, study.layout),
                cells: t
                    .limit_hs_m
                    .iter()
                    .zip(&t.reached)
                    .zip(&t.breaking_hs_m)
                    .map(|((limits, reached), breaking)| {
                        limits
                            .iter()
                            .zip(reached)
                            .zip(breaking)
                            .map(|((&limit, &reached), &breaking)| {
                                let fraction = match limit {
                                    None if breaking == Some(study.hs_m[0]) => 0.5,
                                    None => 0.0,
                                    Some(h) if hi > lo => 0.1 + 0.9 * (h - lo) / (hi - lo),
                                    Some(_) => 1.0,
                                };
                                (fraction, cell(study, limit, reached, breaking))
                            })
                            .collect()
                    })
                    .collect(),
                column_notes: t.operability[0]
                    .iter()
                    .map(|o| {
                        format!(
                            "{}{:.0} %",
                            if o.lower_bound { ">=" } else { "" },
                            o.percent
                        )
                    })
                    .collect(),
            })
            .collect();
        HeatMap {
            rows: study.tp_s.iter().map(|t| format!("{t}")).collect(),
            columns: study.heading_deg.iter().map(|h| format!("{h}")).collect(),
            panels,
            footer: format!(
                "{} s per case, {} seed(s), {} dynamics; operability over the scatter diagram {}; *: higher Hs breaks (DNV-RP-C205 3.5.5.4)",
                study.duration_s,
                study.seeds.len(),
                study.dynamics.name(),
                self.scatters[0]
            ),
        }
    }

    /// The tables of a complete study.
    /// `scatters`: at least one diagram; the heat map's notes are over the first.
    pub fn new(whole: &ShardFile, scatters: &[Scatter]) -> Report {
        assert!(!scatters.is_empty(), "a report needs a scatter diagram");
        let study = &whole.study;
        let mut tables: Vec<Table> = study
            .modes
            .iter()
            .map(|&mode| table(study, &whole.lines, &[mode], scatters))
            .collect();
        if study.modes.len() > 1 {
            tables.push(table(study, &whole.lines, &study.modes, scatters));
        }
        Report {
            study: study.clone(),
            cases_run: whole.lines.iter().map(|l| l.cases.len()).sum(),
            simulation_errors: whole
                .lines
                .iter()
                .flat_map(|l| &l.cases)
                .filter(|c| c.error.is_some())
                .count(),
            scatters: scatters.iter().map(|s| s.name.clone()).collect(),
            tables,
        }
    }

    /// Writes cases.json, cases.csv, limits.json, limits.csv, limits.md and operability.png into
    /// `dir`, each through a temporary file, so that no file is ever half written.
    pub fn write(&self, whole: &ShardFile, dir: &Path) -> Result<()> {
        create_dir(dir)?;
        write_file(&dir.join("cases.json"), &to_json(whole))?;
        write_file(&dir.join("cases.csv"), &cases_csv(&whole.lines))?;
        write_file(&dir.join("limits.json"), &to_json(self))?;
        write_file(&dir.join("limits.csv"), &self.limits_csv())?;
        write_file(&dir.join("limits.md"), &self.markdown())?;
        let png = dir.join("operability.png");
        let tmp = png.with_extension("png.part");
        super::heatmap::draw(&self.heat_map(), &tmp)?;
        std::fs::rename(&tmp, &png).map_err(|source| Error::Write {
            file: png.display().to_string(),
            source,
        })
    }

    /// One row per (mode, Tp, heading): the limiting Hs (empty: the lowest fails) and
    /// whether a failure was found on the grid.
    pub fn limits_csv(&self) -> String {
        let mut csv = String::from("mode,tp_s,heading_deg,limit_hs_m,reached,breaking_hs_m\n");
        for t in &self.tables {
            for (i, tp) in t.tp_s.iter().enumerate() {
                for (j, h) in t.heading_deg.iter().enumerate() {
                    let shown = |v: Option<f64>| v.map(|l| l.to_string()).unwrap_or_default();
                    let _ = writeln!(
                        csv,
                        "{},{tp},{h},{},{},{}",
                        t.mode,
                        shown(t.limit_hs_m[i][j]),
                        t.reached[i][j],
                        shown(t.breaking_hs_m[i][j]),
                    );
                }
            }
        }
        csv
    }

    /// The Markdown summary: per mode, Tp as rows and heading as columns.
    pub fn markdown(&self) -> String {
        let s = &self.study;
        let mut md = String::new();
        let _ = writeln!(md, "# Operability: limiting significant wave height\n");
        let _ = writeln!(
            md,
            "Layout `{}`. JONSWAP seas through the RAOs `{}`, {} s measured per case after the warm-up, {} seed(s), {} dynamics, model {}, gangway {}. {} cases run on Hs over {:?} m (each line its highest sea state first, then bisection below it).\n",
            s.layout,
            s.raos,
            s.duration_s,
            s.seeds.len(),
            s.dynamics.name(),
            s.model,
            s.gangway_version,
            self.cases_run,
            s.hs_m
        );
        if self.simulation_errors > 0 {
            let _ = writeln!(
                md,
                "**{} case(s) ended in a simulation error** (cases.csv, `failed`); they count as failures.\n",
                self.simulation_errors
            );
        }
        let c = &s.criteria;
        let _ = writeln!(
            md,
            "Criteria: hover error < {} mm (AMC), valve utilisation < {}, bumper force {}-{} N (bumper), end-stop hits <= {}, relief openings <= {}, no time outside the mode.\n",
            c.hover_error_max_mm,
            c.valve_utilisation_max,
            c.bumper_force_min_n,
            c.bumper_force_max_n,
            c.end_stop_hits_max,
            c.relief_openings_max
        );
        let _ = writeln!(
            md,
            "Cells: the highest Hs (m) that passes for every seed; `>= x`: no failure up to the grid's top; `< x`: the lowest fails; `*`: the grid's higher Hs at this Tp break (steeper than DNV-RP-C205 3.5.5.4's S_p = 2π Hs/(g Tp²) of 1/15 at Tp <= 8 s to 1/25 at Tp >= 15 s): not a sea state, not run; `breaking`: no Hs of the grid is a sea state at this Tp. Heading: the direction the waves travel, 180 = head seas.\n"
        );
        for t in &self.tables {
            let _ = writeln!(md, "## {}\n", t.mode);
            let _ = write!(md, "| Tp (s) \\ heading (deg) |");
            for h in &t.heading_deg {
                let _ = write!(md, " {h} |");
            }
            let _ = write!(md, "\n|---|");
            for _ in &t.heading_deg {
                let _ = write!(md, "---|");
            }
            md.push('\n');
            for (i, tp) in t.tp_s.iter().enumerate() {
                let _ = write!(md, "| {tp} |");
                for j in 0..t.heading_deg.len() {
                    let c = cell(
                        s,
                        t.limit_hs_m[i][j],
                        t.reached[i][j],
                        t.breaking_hs_m[i][j],
                    );
                    let _ = write!(md, " {c} |");
                }
                md.push('\n');
            }
            for (name, row) in self.scatters.iter().zip(&t.operability) {
                let _ = write!(md, "| operability, % of {name} |");
                for o in row {
                    let _ = write!(
                        md,
                        " {}{:.1} |",
                        if o.lower_bound { ">= " } else { "" },
                        o.percent
                    );
                }
                md.push('\n');
            }
            md.push('\n');
            for (name, row) in self.scatters.iter().zip(&t.operability) {
                if let Some(o) = row.first() {
                    let _ = writeln!(
                        md,
                        "The study's Tp range covers {:.1} % of the time of {name}; the rest counts as not workable.",
                        o.covered_percent
                    );
                }
            }
            md.push('\n');
        }
        md
    }
}

/// A limit as the tables show it; `breaking`: the lowest grid Hs that breaks at its Tp.
pub fn cell(study: &Study, limit: Option<f64>, reached: bool, breaking: Option<f64>) -> String {
    match (limit, reached, breaking) {
        (None, _, Some(b)) if b == study.hs_m[0] => "breaking".into(),
        (None, _, _) => format!("< {}", study.hs_m[0]),
        (Some(h), false, Some(_)) => format!(">= {h}*"),
        (Some(h), false, None) => format!(">= {h}"),
        (Some(h), true, _) => format!("{h}"),
    }
}

fn no_breaking(cells: &[Vec<Option<f64>>]) -> bool {
    cells.iter().flatten().all(Option::is_none)
}

fn table(study: &Study, lines: &[LineResult], modes: &[CaseMode], scatters: &[Scatter]) -> Table {
    let (nt, nh) = (study.tp_s.len(), study.heading_deg.len());
    let mut limit = vec![vec![Some(f64::INFINITY); nh]; nt];
    let mut reached = vec![vec![false; nh]; nt];
    let mut breaking = vec![vec![None; nh]; nt];
    for l in lines.iter().filter(|l| modes.contains(&l.line.mode)) {
        let i = study
            .tp_s
            .iter()
            .position(|t| *t == l.line.tp_s)
            .expect("a study Tp");
        let j = study
            .heading_deg
            .iter()
            .position(|h| *h == l.line.heading_deg)
            .expect("a study heading");
        limit[i][j] = match (limit[i][j], l.limit_hs_m) {
            (Some(a), Some(b)) => Some(a.min(b)),
            _ => None,
        };
        reached[i][j] |= l.first_fail_hs_m.is_some();
        // The steepness limit is the Tp's alone: every line of a cell has the same.
        breaking[i][j] = l.breaking_hs_m;
    }
    let operability = scatters
        .iter()
        .map(|scatter| {
            (0..nh)
                .map(|j| {
                    let col: Vec<Option<f64>> = (0..nt).map(|i| limit[i][j]).collect();
                    let r: Vec<bool> = (0..nt).map(|i| reached[i][j]).collect();
                    scatter.operability(&study.tp_s, &col, &r)
                })
                .collect()
        })
        .collect();
    Table {
        mode: modes.iter().map(|m| m.name()).collect::<Vec<_>>().join("+"),
        tp_s: study.tp_s.clone(),
        heading_deg: study.heading_deg.clone(),
        limit_hs_m: limit,
        reached,
        breaking_hs_m: breaking,
        operability,
    }
}

/// One row per case run, in line order.
pub fn cases_csv(lines: &[LineResult]) -> String {
    let mut csv = String::from(
        "line,mode,tp_s,heading_deg,seed,hs_m,pass,hover_error_max_mm,hover_error_rms_mm,valve_slew,valve_luff,valve_telescope,bumper_force_min_n,bumper_force_max_n,relief_openings,end_stop_hits,off_mode_s,measured_s,stopped_at_s,failed\n",
    );
    for l in lines {
        for c in &l.cases {
            let v = &c.valve_utilisation;
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},\"{}\"",
                l.line.index,
                c.case.mode.name(),
                c.case.tp_s,
                c.case.heading_deg,
                c.case.seed,
                c.case.hs_m,
                c.pass,
                c.hover_error_max_mm,
                c.hover_error_rms_mm,
                v.slew,
                v.luff,
                v.telescope,
                c.bumper_force_min_n,
                c.bumper_force_max_n,
                c.relief_openings,
                c.end_stop_hits,
                c.off_mode_s,
                c.measured_s,
                c.stopped_at_s.map(|t| t.to_string()).unwrap_or_default(),
                c.failed.join("; ").replace('"', "'"),
            );
        }
    }
    csv
}

/// The shard file's name in `--out DIR`.
pub fn shard_file_name(shard: Shard) -> String {
    format!("shard-{}-of-{}.json", shard.k, shard.n)
}

/// Reads shard files (or folders holding them) and merges them into the whole study,
/// checking that they are the shards 1…N of one study, each once.
pub fn merge(inputs: &[std::path::PathBuf]) -> Result<ShardFile> {
    let mut files = Vec::new();
    for input in inputs {
        if input.is_dir() {
            let mut found: Vec<_> = std::fs::read_dir(input)
                .map_err(|source| Error::Io {
                    file: input.display().to_string(),
                    source,
                })?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.file_name()
                        .and_then(|n| n.to_str())
                        .is_some_and(|n| n.starts_with("shard-") && n.ends_with(".json"))
                })
                .collect();
            if found.is_empty() {
                return Err(Error::Domain(format!(
                    "{}: no shard-*.json in this folder",
                    input.display()
                )));
            }
            found.sort();
            files.extend(found);
        } else {
            files.push(input.clone());
        }
    }
    if files.is_empty() {
        return Err(Error::argument(
            "merge",
            "(none)",
            "give shard files or folders",
        ));
    }
    let mut shards: Vec<(String, ShardFile)> = Vec::new();
    for f in &files {
        let name = f.display().to_string();
        let text = std::fs::read_to_string(f).map_err(|source| Error::Io {
            file: name.clone(),
            source,
        })?;
        let shard: ShardFile = serde_json::from_str(&text).map_err(|e| Error::Syntax {
            file: name.clone(),
            line: e.line(),
            message: format!("not a shard file of gangway operability: {e}"),
        })?;
        shards.push((name, shard));
    }
    let (first_name, first) = &shards[0];
    let n = first.shard.n;
    let mut seen = vec![None::<&str>; n];
    for (name, s) in &shards {
        if s.study != first.study {
            return Err(Error::Domain(format!(
                "{name}: a shard of a different study than {first_name} ({})",
                study_difference(&first.study, &s.study)
            )));
        }
        if s.shard.n != n {
            return Err(Error::Domain(format!(
                "{name}: shard {}/{} of a study split {n} ways in {first_name}",
                s.shard.k, s.shard.n
            )));
        }
        if let Some(other) = seen[s.shard.k - 1].replace(name) {
            return Err(Error::Domain(format!(
                "{name}: shard {}/{n} is also in {other}",
                s.shard.k
            )));
        }
    }
    if let Some(k) = seen.iter().position(Option::is_none) {
        return Err(Error::Domain(format!(
            "shard {}/{n} is missing: the merge would not be the whole study",
            k + 1
        )));
    }
    let study = first.study.clone();
    let mut lines: Vec<LineResult> = shards.into_iter().flat_map(|(_, s)| s.lines).collect();
    lines.sort_by_key(|l| l.line.index);
    let expected = study.lines();
    if lines.len() != expected.len() || lines.iter().zip(&expected).any(|(a, b)| a.line != *b) {
        return Err(Error::Domain(format!(
            "the shards hold {} lines, the study has {}: a shard file was edited or truncated",
            lines.len(),
            expected.len()
        )));
    }
    Ok(ShardFile {
        study,
        shard: Shard::WHOLE,
        lines,
    })
}

/// The first setting where two studies differ.
fn study_difference(a: &Study, b: &Study) -> String {
    let (va, vb) = (
        serde_json::to_value(a).expect("a study serializes"),
        serde_json::to_value(b).expect("a study serializes"),
    );
    if let (Some(ma), Some(mb)) = (va.as_object(), vb.as_object()) {
        for (k, x) in ma {
            if mb.get(k) != Some(x) {
                return format!(
                    "{k}: {x} against {}",
                    mb.get(k).unwrap_or(&serde_json::Value::Null)
                );
            }
        }
    }
    "they differ".into()
}

pub fn to_json<T: Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).expect("reports serialize");
    s.push('\n');
    s
}

pub fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Write {
        file: dir.display().to_string(),
        source,
    })
}

/// Writes `text` to `path` through `path.part` and a rename.
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension(format!(
        "{}.part",
        path.extension().and_then(|e| e.to_str()).unwrap_or("")
    ));
    let err = |source| Error::Write {
        file: path.display().to_string(),
        source,
    };
    std::fs::write(&tmp, text).map_err(err)?;
    std::fs::rename(&tmp, path).map_err(err)
}
