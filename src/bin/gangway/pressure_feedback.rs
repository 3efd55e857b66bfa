//! `gangway pressure-feedback`: fig. 4.8's four cases in one command.

use clap::Args;

use gangway::scenario::Scenario;
use gangway::studies::pressure_feedback::{study, Case, WINDOW_S};
use gangway::{Model, Result};

#[derive(Args)]
pub struct PressureFeedbackArgs {
    /// The scenario to lower in (default: the shipped `pressure-feedback`).
    #[arg(long, default_value = "pressure-feedback")]
    scenario: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn main(model: &Model, a: PressureFeedbackArgs) -> Result<()> {
    // Checked before the four runs.
    Scenario::load(model, &a.scenario)?;
    let cases = study(model, &a.scenario)?;
    crate::print_report(&cases, a.json, print_cases);
    Ok(())
}

fn print_cases(cases: &Vec<Case>) {
    println!(
        "Slow luff down from parked (fig. 4.8): luff A pressure oscillation over {}-{} s",
        WINDOW_S.0, WINDOW_S.1
    );
    for c in cases {
        println!(
            "  valve {:4.0} Hz  pressure feedback {:3}  {:5.2} Hz  {:7.2} bar  ring-down log decrement {}",
            c.valve_bandwidth_hz,
            if c.pressure_feedback { "on" } else { "off" },
            c.frequency_hz,
            c.amplitude_bar,
            c.log_decrement
                .map_or("- (rung down within a period)".to_string(), |d| format!("{d:.2}"))
        );
    }
}
