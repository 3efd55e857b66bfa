//! `gangway operability`: the limiting Hs per (Tp, heading) by a search on Hs, on one machine
//! (rayon over lines) or as one shard of a cluster job; `gangway operability merge`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Args, Subcommand, ValueEnum};

use gangway::sim::plant::Backend;
use gangway::studies::operability::study::Progress;
use gangway::studies::operability::{
    report, CaseMode, Criteria, GridAxis, Report, Scatter, Shard, ShardFile, Study,
};
use gangway::{Error, Model, Result};

#[derive(Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct OperabilityArgs {
    #[command(subcommand)]
    merge: Option<Merge>,
    #[command(flatten)]
    study: StudyArgs,
}

#[derive(Subcommand)]
enum Merge {
    /// Merge the shards of one study (shard-*.json files, or folders holding them) into
    /// the whole study's tables.
    Merge(MergeArgs),
}

#[derive(Args)]
struct MergeArgs {
    /// Shard files, or folders holding shard-*.json.
    #[arg(required = true, value_name = "SHARD")]
    inputs: Vec<PathBuf>,
    /// Folder for cases.json, cases.csv, limits.json, limits.csv, limits.md and
    /// operability.png.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// A scatter diagram CSV (hs_m,tp_s,probability) in place of the built-in ones (the
    /// North Atlantic's and the North Sea's); repeatable.
    #[arg(long, value_name = "FILE")]
    scatter: Vec<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum ModeArg {
    Amc,
    Bumper,
    Both,
}

#[derive(Clone, Copy, ValueEnum)]
enum DynamicsArg {
    Multibody,
    Equivalent,
}

#[derive(Args)]
struct StudyArgs {
    /// Significant wave heights, in m: start:stop:step or one value.
    #[arg(
        long,
        default_value = "0.5:4.0:0.5",
        value_name = "RANGE",
        allow_hyphen_values = true
    )]
    hs_m: String,
    /// Peak periods, in s.
    #[arg(
        long,
        default_value = "4:12:1",
        value_name = "RANGE",
        allow_hyphen_values = true
    )]
    tp_s: String,
    /// Wave headings (the direction the waves travel, from the bow towards port; 180 is
    /// head seas), in degrees.
    #[arg(
        long,
        default_value = "0:180:30",
        value_name = "RANGE",
        allow_hyphen_values = true
    )]
    heading_deg: String,
    /// Measured time per case, after its warm-up, in s.
    #[arg(long, default_value_t = 1200.0, allow_negative_numbers = true)]
    duration_s: f64,
    /// Wave seeds per sea state (1…N); a cell's limit is the lowest over them.
    #[arg(long, default_value_t = 1)]
    seeds: u64,
    /// Instead of --seeds: the seeds A…B (a study's further seeds, to set beside one run
    /// with fewer; the cases of a seed are the same in any study).
    #[arg(long, value_name = "A:B", conflicts_with = "seeds")]
    seed_range: Option<String>,
    /// The controller mode: AMC hold, bumper, or both in turn.
    #[arg(long, value_enum, default_value = "amc")]
    mode: ModeArg,
    /// Criteria TOML (default: model/operability/criteria.toml).
    #[arg(long, value_name = "FILE")]
    criteria: Option<PathBuf>,
    #[arg(long, value_enum, default_value = "multibody")]
    dynamics: DynamicsArg,
    /// Vessel RAOs, a WAMIT .4 file (default: the built-in 88 m vessel, sov88).
    #[arg(long, value_name = "FILE")]
    raos: Option<PathBuf>,
    /// cos-2s directional spreading's s (DNV-RP-C205 3.5.8; default: long-crested seas).
    #[arg(long)]
    spreading_s: Option<f64>,
    /// The layout: a shipped one (walk-to-work, spec) or a layout TOML file.
    #[arg(long, default_value = gangway::model::layout::WALK_TO_WORK, value_name = "NAME|FILE")]
    layout: String,
    /// A scatter diagram CSV (hs_m,tp_s,probability) in place of the built-in ones (the
    /// North Atlantic's and the North Sea's); repeatable.
    #[arg(long, value_name = "FILE")]
    scatter: Vec<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "operability", value_name = "DIR")]
    out: PathBuf,
    /// Run only shard K of N (1 ≤ K ≤ N): writes DIR/shard-K-of-N.json for `merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Worker threads (default: one per core). The results do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
}

pub fn main(model: &Model, a: OperabilityArgs) -> Result<()> {
    match a.merge {
        Some(Merge::Merge(m)) => merge(m),
        None => study(model, a.study),
    }
}

/// `A:B`, 1 ≤ A ≤ B.
fn seed_range(text: &str) -> Result<Vec<u64>> {
    let bad = || {
        Error::argument(
            "--seed-range",
            text,
            "must be A:B with 1 <= A <= B <= 1000000",
        )
    };
    let (a, b) = text.split_once(':').ok_or_else(bad)?;
    let (a, b): (u64, u64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if !(1 <= a && a <= b && b <= 1_000_000) {
        return Err(bad());
    }
    Ok((a..=b).collect())
}

fn grid(flag: &str, text: &str) -> Result<Vec<f64>> {
    GridAxis::parse(text)
        .map(|g| g.values)
        .map_err(|why| Error::argument(flag, text, why))
}

fn scatters(paths: &[PathBuf]) -> Result<Vec<Scatter>> {
    if paths.is_empty() {
        return Ok(Scatter::shipped());
    }
    paths.iter().map(|p| Scatter::load(p)).collect()
}

fn study(model: &Model, a: StudyArgs) -> Result<()> {
    let shard = a
        .shard
        .as_deref()
        .map(|s| Shard::parse(s).map_err(|why| Error::argument("--shard", s, why)))
        .transpose()?;
    if a.seeds == 0 {
        return Err(Error::argument("--seeds", 0, "at least one seed"));
    }
    if a.jobs == Some(0) {
        return Err(Error::argument("--jobs", 0, "at least one thread"));
    }
    let criteria = match &a.criteria {
        Some(p) => Criteria::load(p)?,
        None => Criteria::embedded(),
    };
    let scatters = scatters(&a.scatter)?;
    let mut study = Study {
        hs_m: grid("--hs-m", &a.hs_m)?,
        tp_s: grid("--tp-s", &a.tp_s)?,
        heading_deg: grid("--heading-deg", &a.heading_deg)?,
        duration_s: a.duration_s,
        seeds: match &a.seed_range {
            None => (1..=a.seeds).collect(),
            Some(r) => seed_range(r)?,
        },
        modes: match a.mode {
            ModeArg::Amc => vec![CaseMode::Amc],
            ModeArg::Bumper => vec![CaseMode::Bumper],
            ModeArg::Both => vec![CaseMode::Amc, CaseMode::Bumper],
        },
        dynamics: match a.dynamics {
            DynamicsArg::Multibody => Backend::Multibody,
            DynamicsArg::Equivalent => Backend::Equivalent,
        },
        criteria,
        raos: a
            .raos
            .as_ref()
            .map_or_else(|| "built-in".into(), |p| p.display().to_string()),
        spreading_s: a.spreading_s,
        layout: a.layout.clone(),
        model: String::new(),
        gangway_version: env!("CARGO_PKG_VERSION").into(),
    };
    study.check()?;
    // Of the model as the cases run it: placed by the study's layout.
    study.model = gangway::studies::operability::study::model_fingerprint(&study.laid_out(model)?);
    report::create_dir(&a.out)?;
    let shard = shard.unwrap_or(Shard::WHOLE);
    let lines = study
        .lines()
        .iter()
        .filter(|l| shard.holds(l.index))
        .count();
    let bar = indicatif::ProgressBar::new((lines * study.cases_per_line()) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} [{bar:40}] {pos}/{len} cases (at most), {elapsed} elapsed, eta {eta}: {msg}",
        )
        .expect("a valid template")
        .progress_chars("=> "),
    );
    let progress = |p: Progress| match p {
        Progress::Case(r) => {
            bar.inc(1);
            bar.set_message(format!(
                "{} Hs {} Tp {} heading {} seed {}: {}",
                r.case.mode.name(),
                r.case.hs_m,
                r.case.tp_s,
                r.case.heading_deg,
                r.case.seed,
                if r.pass { "pass" } else { "fail" }
            ));
        }
        Progress::LineDone { unused_cases } => bar.inc(unused_cases as u64),
    };
    let stop = crate::run::stop_on_ctrl_c();
    let start = Instant::now();
    let threads = a
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Domain(format!("--jobs: {e}")))?;
    let result = pool.install(|| study.run(model, shard, &stop, &progress));
    bar.finish_and_clear();
    let file = result?;
    let wall_s = start.elapsed().as_secs_f64();
    let cases: usize = file.lines.iter().map(|l| l.cases.len()).sum();
    // What was simulated: a failing case only up to its first violation.
    let simulated_s: f64 = file
        .lines
        .iter()
        .flat_map(|l| {
            l.cases.iter().map(|c| {
                c.stopped_at_s
                    .unwrap_or(l.line.mode.warm_up_s() + c.measured_s)
            })
        })
        .sum();
    eprintln!(
        "operability: {cases} cases on {lines} lines in {wall_s:.1} s wall on {threads} thread(s), {simulated_s:.0} s simulated ({:.1}x real time in all, {:.1} s wall per case)",
        simulated_s / wall_s.max(1e-9),
        wall_s / cases.max(1) as f64,
    );
    if shard != Shard::WHOLE {
        let path = a.out.join(report::shard_file_name(shard));
        report::write_file(&path, &report::to_json(&file))?;
        eprintln!(
            "shard {}/{}: written to {}; when all {} are done: gangway operability merge <their folders> --out DIR",
            shard.k,
            shard.n,
            path.display(),
            shard.n
        );
        return Ok(());
    }
    finish(&file, &scatters, &a.out)
}

fn merge(m: MergeArgs) -> Result<()> {
    let scatters = scatters(&m.scatter)?;
    let whole = report::merge(&m.inputs)?;
    finish(&whole, &scatters, &m.out)
}

/// The tables of a whole study: written, and summed up on stderr.
fn finish(whole: &ShardFile, scatters: &[Scatter], out: &Path) -> Result<()> {
    let report = Report::new(whole, scatters);
    report.write(whole, out)?;
    for c in whole.lines.iter().flat_map(|l| &l.cases) {
        if let Some(e) = &c.error {
            eprintln!(
                "  warning: {} Hs {} Tp {} heading {} seed {}: {e} (counted as a failure)",
                c.case.mode.name(),
                c.case.hs_m,
                c.case.tp_s,
                c.case.heading_deg,
                c.case.seed
            );
        }
    }
    for t in &report.tables {
        let lowest = t
            .limit_hs_m
            .iter()
            .flatten()
            .map(|l| l.unwrap_or(0.0))
            .fold(f64::INFINITY, f64::min);
        for (name, row) in report.scatters.iter().zip(&t.operability) {
            let best = row
                .iter()
                .zip(&t.heading_deg)
                .max_by(|a, b| a.0.percent.total_cmp(&b.0.percent));
            if let Some((o, h)) = best {
                eprintln!(
                    "  {}: lowest limiting Hs {lowest} m; best heading {h} deg, {}{:.1} % operable ({name}, Tp range covering {:.1} %)",
                    t.mode,
                    if o.lower_bound { ">= " } else { "" },
                    o.percent,
                    o.covered_percent
                );
            }
        }
    }
    eprintln!(
        "tables in {}: cases.json, cases.csv, limits.json, limits.csv, limits.md, operability.png",
        out.display()
    );
    Ok(())
}
