//! Stepping a run from outside the crate, as an FMU or the Python package does: the shipped
//! `luff-step` scenario's plant (its rig) with no controller of its own; this program sets
//! the command frame, steps one controller cycle at a time and reads the sensor frame.
//!
//! `cargo run --release --example step_rig [-- --quick]`
//!
//! Prints one line per 0.25 s: time (s), luff valve effort, luff encoder (deg), luff
//! cylinder A and B pressures (bar).

use gangway::control::CommandFrame;
use gangway::scenario::{Overrides, Scenario};
use gangway::{Model, PerAxis};

/// How often this program sets the commands, in s (a whole number of the plant's ticks).
const CYCLE_S: f64 = 0.01;

fn main() -> gangway::Result<()> {
    let quick = std::env::args().any(|a| a == "--quick");
    let model = Model::embedded()?;
    let mut overrides = Overrides::new();
    overrides.duration_s(if quick { 3.0 } else { 6.0 });
    let scenario = Scenario::load_with(&model, "luff-step", &overrides)?;
    let mut run = scenario
        .rig(&model, scenario.backend())?
        .external(CYCLE_S)?;
    let print = |effort: f64, frame: &gangway::control::SensorFrame| {
        let [a, b] = frame.pressures_pa.luff;
        println!(
            "{:5.2} {effort:5.2} {:8.4} {:7.2} {:7.2}",
            frame.time_s,
            frame.encoders.luff.to_degrees(),
            a / 1e5,
            b / 1e5
        );
    };
    let end_s = scenario.duration_s();
    let mut next_print_s = 0.0;
    while run.time_s() < end_s - 1e-9 {
        let frame = run.sensor_frame();
        // Lift for a second after the first quarter, then hold.
        let t = frame.time_s;
        let effort = if (0.25..1.25).contains(&t) { 0.5 } else { 0.0 };
        if t >= next_print_s - 1e-9 {
            print(effort, &frame);
            next_print_s += 0.25;
        }
        run.set_commands(CommandFrame::valves(PerAxis::new(0.0, effort, 0.0)))?;
        let raised = run.step_cycle()?;
        for alarm in raised.alarms {
            eprintln!("{:.3} s {}: {}", alarm.time_s, alarm.source, alarm.message);
        }
    }
    print(0.0, &run.sensor_frame());
    Ok(())
}
