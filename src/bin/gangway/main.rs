//! The `gangway` command line: parse, load the model, dispatch to one file per subcommand.
//! Bad input gets one line on stderr and exit code 2.

mod args;
mod bench;
mod crosscheck;
mod differentiation;
mod docs;
mod hil;
mod inertia;
mod operability;
mod pressure_feedback;
mod progress;
mod run;
mod sizing;
mod static_pose;
mod tune;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

use gangway::{Model, Result};

#[derive(Parser)]
#[command(
    name = "gangway",
    version,
    about = "Digital twin of a 3D motion-compensated offshore gangway"
)]
struct Cli {
    /// Folder holding gangway.urdf and gangway.toml (default: the model compiled in).
    #[arg(long, global = true, value_name = "DIR")]
    model: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Table 3.4: pressure and speed of each axis from the sizing method of appendix D.
    Sizing(sizing::SizingArgs),
    /// Joint-space mass matrix and gravity load at a pose, beside the spec's hand model.
    Inertia(inertia::InertiaArgs),
    /// Run a scenario and record it to a rerun .rrd file (the main job).
    Run(run::RunArgs),
    /// Real-time factor of each backend on 300 s of severe waves, with and without recording,
    /// and under the PLC on a minute of operation-severe.
    Bench(bench::BenchArgs),
    /// Settle at a pose with the valves centred; print the steady pressures and joint loads.
    Static(static_pose::StaticArgs),
    /// Run a scenario on both backends with identical inputs; report where they differ.
    Crosscheck(crosscheck::CrosscheckArgs),
    /// Hardware in the loop: a PLC over ADS drives the twin in real time.
    Hil(hil::HilArgs),
    /// Operability study: the limiting Hs per (Tp, heading), each line's highest Hs first, then
    /// bisection; `merge` joins the shards of a cluster run.
    Operability(operability::OperabilityArgs),
    /// Fig. 4.8: the slow luff down with and without pressure feedback, 5 and 15 Hz valves.
    PressureFeedback(pressure_feedback::PressureFeedbackArgs),
    /// Fig. 4.4: a position through the link differentiated the naive way and the spec's.
    Differentiation(differentiation::DifferentiationArgs),
    /// The pi controller's gains by Nelder-Mead over a seeded irregular sea; prints them and
    /// their score.
    Tune(tune::TuneArgs),
    /// Write the command line's reference (cli.md) and man pages from these definitions.
    #[command(hide = true)]
    Docs(docs::DocsArgs),
}

/// The command line, with the shipped scenarios listed from the embedded table, so that
/// the help cannot go stale.
fn command() -> clap::Command {
    let names = gangway::scenario::embedded_names().join(", ");
    let help = format!("A shipped scenario ({names}) or a scenario file");
    Cli::command()
        .mut_subcommand("run", |c| c.mut_arg("scenario", |a| a.help(help.clone())))
        .mut_subcommand("hil", |c| c.mut_arg("scenario", |a| a.help(help.clone())))
        .mut_subcommand("crosscheck", |c| {
            c.mut_arg("scenario", |a| a.help(help.clone()))
        })
}

fn main() -> ExitCode {
    let parsed = command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version
        Err(e) => {
            // Clap's message, folded to its first line: "error: invalid value 'x' for '--y'…"
            let text = e.to_string();
            eprintln!("{}", text.lines().next().unwrap_or("error: bad arguments"));
            return ExitCode::from(2);
        }
    };
    match dispatch(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn dispatch(cli: Cli) -> Result<()> {
    // The reference needs no model.
    let command = match cli.command {
        Command::Docs(a) => return docs::main(a),
        other => other,
    };
    let model = match &cli.model {
        Some(dir) => Model::load_dir(dir)?,
        None => Model::embedded()?,
    };
    match command {
        Command::Sizing(a) => sizing::main(&model, a),
        Command::Inertia(a) => inertia::main(&model, a),
        Command::Run(a) => run::main(&model, a),
        Command::Bench(a) => bench::main(&model, a),
        Command::Static(a) => static_pose::main(&model, a),
        Command::Crosscheck(a) => crosscheck::main(&model, a),
        Command::PressureFeedback(a) => pressure_feedback::main(&model, a),
        Command::Hil(a) => hil::main(&model, a),
        Command::Operability(a) => operability::main(&model, a),
        Command::Differentiation(a) => differentiation::main(&model, a),
        Command::Tune(a) => tune::main(&model, a),
        Command::Docs(_) => unreachable!("handled before the model is loaded"),
    }
}

/// A report as pretty JSON or, without `--json`, as the command's table.
pub fn print_report<T: serde::Serialize>(report: &T, json: bool, table: impl Fn(&T)) {
    if json {
        println!("{}", to_json(report));
    } else {
        table(report);
    }
}

/// Pretty JSON of a report.
pub fn to_json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).expect("reports serialize")
}

#[cfg(test)]
mod tests {
    /// No subcommand has a flag twice (clap checks it only in debug builds, and the test
    /// command builds release: two flattened `--layout`s once shadowed each other in `hil`).
    #[test]
    fn no_subcommand_has_a_flag_twice() {
        use clap::CommandFactory;
        let cli = super::Cli::command();
        let mut subcommands = 0;
        for sub in cli.get_subcommands() {
            subcommands += 1;
            let mut seen = std::collections::HashSet::new();
            for arg in sub.get_arguments() {
                if let Some(long) = arg.get_long() {
                    assert!(
                        seen.insert(long),
                        "gangway {} --{long} twice",
                        sub.get_name()
                    );
                }
            }
        }
        assert!(subcommands > 5, "{subcommands} subcommands");
    }
}
