//! The twin's own alarms that gate an operability case, each provoked by a scenario and
//! cleared where its cause clears: relief, cavitation, over-pressure, end stop, contact
//! band, a saturated valve, and the on/off debounce.
//!
//! The test reads the plant's physical state after every plant step (relief flow, node
//! pressures, stop loads, the load cell, the commands the plant stepped under) and applies
//! the documented rule itself (`src/runtime/plant_alarms.rs`: looked at every 10 ms, raised once a
//! condition has held for 0.1 s, cleared once it has been gone for 1 s, per circuit): the
//! alarms must be exactly those, at those times, naming the circuit.

mod common;

use std::sync::atomic::AtomicBool;

use gangway::base::axis::Axis;
use gangway::control::{Alarm, CommandFrame, Mode, ModeEvent, Severity};
use gangway::runtime::runner::{Flow, Sink};
use gangway::scenario::{Scenario, EMBEDDED};
use gangway::sim::simulation::Outputs;
use gangway::studies::run::{run, RunOptions};
use gangway::Model;

/// What a condition is, from the plant's state and the commands it stepped under.
type Probe = fn(&Model, &Outputs, &CommandFrame) -> bool;

struct Watch {
    model: Model,
    probe: Probe,
    commands: CommandFrame,
    /// (time, the condition holds).
    states: Vec<(f64, bool)>,
    alarms: Vec<Alarm>,
}

impl Sink for Watch {
    fn observe_control(&mut self, c: &CommandFrame, _: &[ModeEvent]) -> gangway::Result<()> {
        self.commands = *c;
        Ok(())
    }
    fn observe_alarms(&mut self, alarms: &[Alarm]) -> gangway::Result<()> {
        self.alarms.extend_from_slice(alarms);
        Ok(())
    }
    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        let holds = (self.probe)(&self.model, out, &self.commands);
        self.states.push((out.time_s, holds));
        Ok(Flow::Continue)
    }
}

/// The documented rule, applied here: the raise and clear times of a condition sampled
/// every 10 ms (from the first plant step), on after 0.1 s held, off after 1 s gone.
fn debounced(model: &Model, states: &[(f64, bool)]) -> Vec<(f64, bool)> {
    let p = &model.params.plant_alarms;
    let (mut raised, mut since, mut next) = (false, None::<f64>, 0.0);
    let mut out = Vec::new();
    for &(t, holds) in states {
        if t + 1e-12 < next {
            continue;
        }
        next = t + 0.01;
        if holds == raised {
            since = None;
            continue;
        }
        let s = *since.get_or_insert(t);
        let delay = if holds { p.on_delay_s } else { p.off_delay_s };
        if t - s + 1e-12 >= delay {
            raised = holds;
            since = None;
            out.push((t, holds));
        }
    }
    out
}

/// Runs `text` watching `probe`; the alarms from `source` and the rule's times for them.
fn provoke(text: &str, probe: Probe, source: &str) -> (Vec<Alarm>, Vec<(f64, bool)>) {
    let model = common::model();
    let s = Scenario::parse(&model, "provoke", "provoke.toml", text, None).unwrap();
    let mut w = Watch {
        model: common::model(),
        probe,
        commands: CommandFrame::default(),
        states: Vec::new(),
        alarms: Vec::new(),
    };
    common::run_with(&model, &s, &mut w);
    let alarms: Vec<Alarm> = w
        .alarms
        .iter()
        .filter(|a| a.source == source)
        .cloned()
        .collect();
    (alarms, debounced(&model, &w.states))
}

/// The alarms are the rule's, one for one: raised at its times with `raised` in the
/// message and the `severity`, cleared at its times with `cleared` in the message.
fn assert_follows(
    alarms: &[Alarm],
    expected: &[(f64, bool)],
    raised: &str,
    cleared: &str,
    severity: Severity,
) {
    let lines: Vec<String> = alarms.iter().map(|a| a.line()).collect();
    assert!(
        expected.iter().any(|e| e.1) && expected.iter().any(|e| !e.1),
        "the scenario must raise and clear it: {expected:?}"
    );
    assert_eq!(
        alarms.len(),
        expected.len(),
        "{lines:?} against {expected:?}"
    );
    for (a, (t, on)) in alarms.iter().zip(expected) {
        common::assert_abs(&a.line(), a.time_s, *t, 1e-9, "s");
        if *on {
            assert_eq!(a.severity, severity, "{}", a.line());
            assert!(a.message.contains(raised), "{}: not {raised:?}", a.line());
        } else {
            assert_eq!(a.severity, Severity::Info, "{}", a.line());
            assert_eq!(a.message, cleared, "{}", a.line());
        }
    }
}

fn shipped(name: &str) -> &'static str {
    EMBEDDED.iter().find(|(n, _)| *n == name).unwrap().1
}

fn valves(duration_s: f64, initial: &str, commands: &str) -> String {
    format!(
        "duration_s = {duration_s}\ndynamics = \"multibody\"\ncontrol = \"valves\"\n[vessel]\nsea_state = \"calm\"\n[initial]\n{initial}\n[commands]\n{commands}\n"
    )
}

/// The telescope held against the turbine while the normal waves' surge pushes it back:
/// the motor's pressure passes its relief setting (250 bar), the relief passes flow.
#[test]
fn the_relief_alarm_follows_the_telescope_relief_valves_flow() {
    let probe: Probe = |m, out, _| {
        let q = m.params.plant_alarms.relief_flow_m3_s;
        out.circuit(Axis::Telescope).flows.relief_a_to_b.abs() > q
    };
    let (alarms, expected) = provoke(shipped("landing"), probe, "plant.relief");
    assert_follows(
        &alarms,
        &expected,
        "telescope relief valve open",
        "telescope relief valve: cleared",
        Severity::Warning,
    );
}

/// The luffing step (fig. 4.5): when the valve closes, the boom's inertia pulls the rod
/// side below the floor: a void of 0.16 l in the B line from 4.134 s, then 0.47 l in
/// chamber A as the boom rebounds. The alarm names the luffing circuit, from the void's own
/// onset (the node at the threshold), and clears when the void has filled.
#[test]
fn the_cavitation_alarm_names_the_luffing_circuit_where_its_void_forms_and_fills() {
    let probe: Probe = |m, out, _| {
        let low = out
            .circuit(Axis::Luff)
            .pressures_pa
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        low <= m.params.plant_alarms.cavitation_pa
    };
    // The shipped 10 s, and 10 s more for the void to fill.
    let text = shipped("luff-step").replace("duration_s = 10.0", "duration_s = 20.0");
    assert_ne!(text, shipped("luff-step"));
    let (alarms, expected) = provoke(&text, probe, "plant.cavitation");
    let luffing: Vec<Alarm> = alarms
        .into_iter()
        .filter(|a| a.message.contains("luffing"))
        .collect();
    assert_follows(
        &luffing,
        &expected,
        "luffing circuit cavitates",
        "luffing circuit: cleared",
        Severity::Alarm,
    );
    // The void is real: the alarm reports it, and it is recorded as a signal.
    assert!(
        luffing[0].message.contains("ml of void"),
        "{}",
        luffing[0].line()
    );
}

/// Lowering at full speed from 10° and closing the valve at once: the boom's inertia on
/// the piston side's oil, behind the counterbalance valve, spikes chamber A past 280 bar.
#[test]
fn the_over_pressure_alarm_follows_a_stopped_lowering() {
    let probe: Probe = |m, out, _| {
        let high = out
            .circuit(Axis::Luff)
            .pressures_pa
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max);
        high > m.params.plant_alarms.over_pressure_pa
    };
    let text = valves(
        6.0,
        "luff_deg = 10.0\ntelescope_m = 1.0",
        "luff = [[0.5, 0.0], [0.52, -1.0], [1.5, -1.0], [1.52, 0.0]]",
    );
    let (alarms, expected) = provoke(&text, probe, "plant.pressure");
    assert_follows(
        &alarms,
        &expected,
        "luffing circuit over-pressure",
        "luffing circuit: cleared",
        Severity::Alarm,
    );
}

/// The telescope driven in onto its inner stop, then out again.
#[test]
fn the_end_stop_alarm_follows_the_telescopes_stop_load() {
    let probe: Probe = |_, out, _| {
        out.stop_loads.telescope != 0.0 || out.circuit(Axis::Telescope).end_stop_force != 0.0
    };
    let text = valves(
        8.0,
        "telescope_m = 0.5",
        "telescope = [[0.5, 0.0], [0.6, -0.3], [2.5, -0.3], [2.6, 0.0], [4.0, 0.0], [4.1, 0.3], [4.6, 0.3], [4.7, 0.0]]",
    );
    let (alarms, expected) = provoke(&text, probe, "plant.end_stop");
    let telescope: Vec<Alarm> = alarms
        .into_iter()
        .filter(|a| a.message.contains("telescope"))
        .collect();
    assert_follows(
        &telescope,
        &expected,
        "telescope end stop hit",
        "telescope end stop: cleared",
        Severity::Warning,
    );
}

/// Bumper mode at 8000 N on a calm sea: once settled (3 s after bumper mode engaged) the
/// load cell is above the 2-6 kN band; releasing the bumper clears it.
#[test]
fn the_contact_band_alarm_follows_the_load_cell_in_bumper_mode() {
    let text = r#"
duration_s = 40.0
dynamics = "multibody"
control = "plc"
[vessel]
sea_state = "calm"
[initial]
telescope_m = 1.5
[[operator]]
time_s = 1.0
buttons = ["amc"]
[[operator]]
time_s = 2.0
joystick = [0.4, 0.0, 0.0, 0.0]
buttons = ["amc", "bumper"]
[[operator]]
time_s = 30.0
joystick = [0.0, 0.0, 0.0, 0.0]
buttons = ["amc"]
"#;
    let mut model = common::model();
    model.control.bumper.force_setpoint_n = 8000.0;
    let s = Scenario::parse(&model, "band", "band.toml", text, None).unwrap();
    // The raw condition, with bumper mode's time in it: (in bumper mode, outside the band).
    let probe: Probe = |m, out, c| {
        let [lo, hi] = m.params.plant_alarms.contact_band_n;
        let bumper = c.status.is_some_and(|s| s.mode == Mode::Bumper);
        bumper && !(lo..=hi).contains(&out.contact.load_cell_force_n)
    };
    let mut w = Watch {
        model: model.clone(),
        probe,
        commands: CommandFrame::default(),
        states: Vec::new(),
        alarms: Vec::new(),
    };
    let mut modes = ModeLog::default();
    let stop = AtomicBool::new(false);
    run(
        &model,
        &s,
        RunOptions {
            realtime: false,
            sinks: vec![&mut w, &mut modes],
            stop: &stop,
            controller: None,
        },
    )
    .unwrap();
    let engaged = modes.first(Mode::Bumper).expect("the bumper engages");
    let settle = model.params.plant_alarms.contact_settle_s;
    let states: Vec<(f64, bool)> = w
        .states
        .iter()
        .map(|&(t, h)| (t, h && t - engaged + 1e-12 >= settle))
        .collect();
    let expected = debounced(&model, &states);
    let alarms: Vec<Alarm> = w
        .alarms
        .into_iter()
        .filter(|a| a.source == "plant.contact")
        .collect();
    assert_follows(
        &alarms,
        &expected,
        "bumper force",
        "cleared",
        Severity::Alarm,
    );
    assert!(
        alarms[0].message.contains("outside [2000, 6000] N"),
        "{}",
        alarms[0].line()
    );
}

/// When the controller's mode changed, plant step by plant step.
#[derive(Default)]
struct ModeLog {
    commands: CommandFrame,
    modes: Vec<(f64, Option<Mode>)>,
}

impl ModeLog {
    fn first(&self, mode: Mode) -> Option<f64> {
        self.modes.iter().find(|m| m.1 == Some(mode)).map(|m| m.0)
    }
}

impl Sink for ModeLog {
    fn observe_control(&mut self, c: &CommandFrame, _: &[ModeEvent]) -> gangway::Result<()> {
        self.commands = *c;
        Ok(())
    }
    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        self.modes
            .push((out.time_s, self.commands.status.map(|s| s.mode)));
        Ok(Flow::Continue)
    }
}

/// A valve command at its stop, in process (the valve timeline), per axis: the slew's
/// alarm names the slew.
#[test]
fn the_saturated_valve_alarm_follows_the_command_in_process() {
    let probe: Probe = |_, _, c| c.valves[Axis::Slew].abs() >= 1.0 - 1e-9;
    let text = valves(
        6.0,
        "",
        "slew = [[0.5, 0.0], [0.5, 1.0], [2.0, 1.0], [2.0, 0.5], [3.0, 0.5], [3.0, 0.0]]",
    );
    let (alarms, expected) = provoke(&text, probe, "plant.valve");
    assert_follows(
        &alarms,
        &expected,
        "slew valve saturated",
        "slew valve: cleared",
        Severity::Warning,
    );
}

/// The debounce: a saturation shorter than the on-delay raises nothing, a gap shorter than
/// the off-delay clears nothing; held longer, each acts after its delay.
#[test]
fn the_debounce_ignores_blips_and_gaps_shorter_than_its_delays() {
    let probe: Probe = |_, _, c| c.valves[Axis::Slew].abs() >= 1.0 - 1e-9;
    // 0.05 s at the stop (a blip), then 0.5 s (raised at 0.1 s), a 0.5 s gap (not cleared),
    // 0.5 s the other way, and off (cleared 1 s later).
    let text = valves(
        8.0,
        "",
        "slew = [[0.5, 0.0], [0.5, 1.0], [0.55, 1.0], [0.55, 0.0], [1.5, 0.0], [1.5, 1.0], [2.0, 1.0], [2.0, 0.0], [2.5, 0.0], [2.5, -1.0], [3.0, -1.0], [3.0, 0.0]]",
    );
    let (alarms, expected) = provoke(&text, probe, "plant.valve");
    assert_eq!(expected.len(), 2, "{expected:?}");
    assert_follows(
        &alarms,
        &expected,
        "slew valve saturated",
        "slew valve: cleared",
        Severity::Warning,
    );
    // Raised 0.1 s after the second saturation began (not the blip's), cleared 1 s after
    // the last ended: the gap did not clear it. Each within two 10 ms looks of its delay
    // (the first look that sees the command, the first past the delay).
    for (a, from) in [(&alarms[0], 1.5 + 0.1), (&alarms[1], 3.0 + 1.0)] {
        assert!(
            (from..from + 0.02 + 1e-9).contains(&a.time_s),
            "{} (from {from} s)",
            a.line()
        );
    }
}
