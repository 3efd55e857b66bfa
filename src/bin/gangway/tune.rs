//! `gangway tune`: the `pi` controller's gains by Nelder–Mead over a seeded irregular sea.

use clap::Args;

use gangway::base::error::Error;
use gangway::studies::tune::{tune, Evaluation, TuneOptions, Tuned, GAIN_NAMES};
use gangway::{Model, Result};

#[derive(Args)]
pub struct TuneArgs {
    /// The irregular sea's seed: the same seed gives the same gains.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The sea's significant wave height (JONSWAP), in m.
    #[arg(long, allow_hyphen_values = true, default_value_t = 2.5)]
    hs_m: f64,
    /// Its peak period, in s.
    #[arg(long, allow_hyphen_values = true, default_value_t = 8.0)]
    tp_s: f64,
    /// Where the waves come from, relative to the bow, in degrees.
    #[arg(long, default_value_t = 150.0, allow_hyphen_values = true)]
    heading_deg: f64,
    /// Measured time of each evaluation after its 30 s warm-up, in s.
    #[arg(long, allow_hyphen_values = true, default_value_t = 120.0)]
    duration_s: f64,
    /// Nelder–Mead iterations at most.
    #[arg(long, default_value_t = 60)]
    iterations: u64,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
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

pub fn main(model: &Model, a: TuneArgs) -> Result<()> {
    if !(1..=10_000).contains(&a.iterations) {
        return Err(Error::Domain(format!(
            "--iterations = {}: must be within [1, 10000]",
            a.iterations
        )));
    }
    let o = TuneOptions {
        seed: a.seed,
        hs_m: within("--hs-m", a.hs_m, 0.0, 20.0, "m")?,
        tp_s: within("--tp-s", a.tp_s, 0.0, 30.0, "s")?,
        heading_deg: within("--heading-deg", a.heading_deg, -360.0, 360.0, "deg")?,
        duration_s: within("--duration-s", a.duration_s, 0.0, 10_800.0, "s")?,
        iterations: a.iterations,
    };
    let t = tune(model, &o)?;
    crate::print_report(&t, a.json, |t| print_tuned(t, &o));
    Ok(())
}

fn print_tuned(t: &Tuned, o: &TuneOptions) {
    println!(
        "gangway tune: the pi controller over JONSWAP Hs {} m, Tp {} s, heading {} deg, seed {} ({} s measured; AMC, walk-to-work, multibody)",
        o.hs_m, o.tp_s, o.heading_deg, o.seed, o.duration_s
    );
    println!(
        "  {} evaluations in {} Nelder-Mead iterations; score (mm) = AMC's hover error RMS + max / 4, direct and 10 ms each way, + the bumper's largest departure / 50 N, + operation-severe's hold and bumper alike, + 1000 per failing case",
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
            let measured = if term.name == "bumper" {
                format!(
                    "bumper force {:.0}-{:.0} N",
                    term.bumper_force_min_n, term.bumper_force_max_n
                )
            } else if term.name == "operation-severe" {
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
                "    {:20} {:8.2}: {measured}{fails}",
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
