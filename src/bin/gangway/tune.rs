//! `gangway tune`: the `pi` controller's gains by Nelder–Mead over seeded irregular seas.

use clap::Args;

use gangway::base::error::Error;
use gangway::studies::tune::{
    tune, Evaluation, TuneOptions, TuneSea, TuneStart, Tuned, DEFAULT_SEAS, GAIN_NAMES,
};
use gangway::{Model, Result};

#[derive(Args)]
pub struct TuneArgs {
    /// The irregular seas' seed: the same seed gives the same gains.
    #[arg(long, default_value_t = TuneOptions::default().seed)]
    seed: u64,
    /// A sea of the score, HS:TP:HEADING (JONSWAP Hs in m, Tp in s, the heading the waves
    /// travel in degrees, 180 head seas); repeatable, the first also scores the delayed and
    /// the bumper case [default: 2.5:8:150, 2:8:90, 1.5:10:60, 1.5:10:120, 3:11:180, 2:10:30, 4:8:0, 4:10:180]
    #[arg(long = "sea", value_name = "HS:TP:HEADING", allow_hyphen_values = true)]
    seas: Vec<String>,
    /// Measured time of each evaluation after its 30 s warm-up, in s.
    #[arg(long, allow_hyphen_values = true, default_value_t = TuneOptions::default().duration_s)]
    duration_s: f64,
    /// Nelder–Mead iterations at most.
    #[arg(long, default_value_t = TuneOptions::default().iterations)]
    iterations: u64,
    /// Where the search starts: the spec's K_p (`[position]`) with T_i = 1 s, or
    /// control.toml's `[pi]` gains.
    #[arg(long, value_enum, default_value_t = Start::Spec)]
    start: Start,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Start {
    Spec,
    Pi,
}

/// One line naming the argument, its value and its range.
fn within(name: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<f64> {
    if v.is_finite() && v > lo && v <= hi {
        Ok(v)
    } else {
        Err(Error::Domain(format!(
            "{name} = {v}: must be within ({lo}, {hi}] {unit}"
        )))
    }
}

/// `HS:TP:HEADING`, each within its range; an error names the argument and the field.
fn sea(text: &str) -> Result<TuneSea> {
    let fields: Vec<&str> = text.split(':').collect();
    let [hs, tp, heading] = fields[..] else {
        return Err(Error::Domain(format!(
            "--sea = {text}: write HS:TP:HEADING, for example 2.5:8:150"
        )));
    };
    let number = |name: &str, v: &str| {
        v.trim()
            .parse::<f64>()
            .map_err(|_| Error::Domain(format!("--sea = {text}: {name} = {v} is not a number")))
    };
    let field = |name: &str, v: &str, lo: f64, hi: f64, unit: &str| {
        within(
            &format!("--sea = {text}: {name}"),
            number(name, v)?,
            lo,
            hi,
            unit,
        )
    };
    Ok(TuneSea {
        hs_m: field("hs_m", hs, 0.0, 20.0, "m")?,
        tp_s: field("tp_s", tp, 0.0, 30.0, "s")?,
        heading_deg: field("heading_deg", heading, -360.0, 360.0, "deg")?,
    })
}

pub fn main(model: &Model, a: TuneArgs) -> Result<()> {
    if !(1..=10_000).contains(&a.iterations) {
        return Err(Error::Domain(format!(
            "--iterations = {}: must be within [1, 10000]",
            a.iterations
        )));
    }
    let o = TuneOptions {
        seed: a.seed,
        seas: if a.seas.is_empty() {
            DEFAULT_SEAS.to_vec()
        } else {
            a.seas.iter().map(|t| sea(t)).collect::<Result<_>>()?
        },
        duration_s: within("--duration-s", a.duration_s, 0.0, 10_800.0, "s")?,
        iterations: a.iterations,
        start: match a.start {
            Start::Spec => TuneStart::Spec,
            Start::Pi => TuneStart::Pi,
        },
    };
    let t = tune(model, &o)?;
    crate::print_report(&t, a.json, |t| print_tuned(t, &o));
    Ok(())
}

fn print_tuned(t: &Tuned, o: &TuneOptions) {
    let seas: Vec<String> = o
        .seas
        .iter()
        .map(|s| format!("Hs {} m Tp {} s {} deg", s.hs_m, s.tp_s, s.heading_deg))
        .collect();
    println!(
        "gangway tune: the pi controller over JONSWAP {}, seed {} ({} s measured; AMC, walk-to-work, multibody)",
        seas.join("; "),
        o.seed,
        o.duration_s
    );
    println!(
        "  {} evaluations in {} Nelder-Mead iterations; score (mm) = AMC's hover error RMS + max / 4 in each sea, and in the first with 10 ms each way, + the bumper's largest departure / 50 N in the first, + operation-normal's, -severe's and -local's hold and bumper alike, + 1000 per failing case",
        t.evaluations, t.iterations
    );
    let (s, n) = (t.start.gains.to_vec(), t.tuned.gains.to_vec());
    println!("  {:32} {:>10} {:>10}", "gain", "start", "tuned");
    for (k, name) in GAIN_NAMES.iter().enumerate() {
        println!("  {name:32} {:10.4} {:10.4}", s[k], n[k]);
    }
    let line = |what: &str, e: &Evaluation| {
        println!("  {what:6} score {:8.2}", e.score_mm);
        for term in &e.terms {
            let measured = if term.name.starts_with("bumper") {
                format!(
                    "bumper force {:.0}-{:.0} N",
                    term.bumper_force_min_n, term.bumper_force_max_n
                )
            } else if term.name.starts_with("operation-") {
                format!(
                    "AMC hold RMS {:.2} mm, max {:.2} mm; bumper settled {:.0}-{:.0} N",
                    term.hover_error_rms_mm,
                    term.hover_error_max_mm,
                    term.bumper_force_min_n,
                    term.bumper_force_max_n
                )
            } else {
                format!(
                    "hover error RMS {:.2} mm, max {:.2} mm",
                    term.hover_error_rms_mm, term.hover_error_max_mm
                )
            };
            let fails = if term.failed.is_empty() {
                String::new()
            } else {
                format!("; fails: {}", term.failed.join("; "))
            };
            println!(
                "    {:44} {:8.2}: {measured}{fails}",
                term.name, term.score_mm
            );
        }
    };
    line("start", &t.start);
    line("tuned", &t.tuned);
    let g = &t.tuned.gains;
    println!("control.toml:");
    println!("  [pi]");
    println!(
        "  position_gains = [{}, {}, {}]",
        g.proportional[0], g.proportional[1], g.proportional[2]
    );
    println!(
        "  integral_time_s = [{}, {}, {}]",
        g.integral_time_s[0], g.integral_time_s[1], g.integral_time_s[2]
    );
}
