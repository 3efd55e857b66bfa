//! The runner and the controller boundary: the controller runs on its own whole number of
//! ticks and sees only the sensor frame; sinks see every plant step and can end the run;
//! the frames map onto the spec's 16-REAL arrays as documented.

mod common;

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};

use gangway::control::{CommandFrame, Controller, SensorFrame};
use gangway::hil::Layout;
use gangway::runtime::runner::{Flow, Runner, Sink};
use gangway::sim::simulation::{Outputs, Simulation, Stepping};
use gangway::sim::vessel_motion::MotionSource;
use gangway::{Axis, JointPositions, PerAxis, Result};

/// Remembers every frame it was given; commands a constant slew effort.
struct Recording {
    frames: Arc<Mutex<Vec<SensorFrame>>>,
    cycle_s: f64,
}

impl Controller for Recording {
    fn name(&self) -> &str {
        "recording"
    }
    fn cycle_s(&self) -> f64 {
        self.cycle_s
    }
    fn cycle(&mut self, frame: &SensorFrame) -> Result<CommandFrame> {
        self.frames.lock().unwrap().push(*frame);
        Ok(CommandFrame::valves(PerAxis::new(0.3, 0.0, 0.0)))
    }
}

/// Counts plant steps; stops after `stop_after` of them if set.
struct Counter {
    starts: u32,
    steps: u64,
    last_tick: u64,
    stop_after: Option<u64>,
    finished: bool,
}

impl Sink for Counter {
    fn start(&mut self, _: &Outputs) -> Result<()> {
        self.starts += 1;
        Ok(())
    }
    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        self.steps += 1;
        self.last_tick = out.tick;
        Ok(match self.stop_after {
            Some(n) if self.steps >= n => Flow::Stop,
            _ => Flow::Continue,
        })
    }
    fn finish(&mut self) -> Result<()> {
        self.finished = true;
        Ok(())
    }
}

fn counter(stop_after: Option<u64>) -> Counter {
    Counter {
        starts: 0,
        steps: 0,
        last_tick: 0,
        stop_after,
        finished: false,
    }
}

fn simulation() -> Simulation {
    let model = common::model();
    let q = JointPositions::new(0.2, 0.05, 3.0);
    let motion = MotionSource::sea_state(&model.params.sea_states["local"], 0.0, 0.0);
    Simulation::new(
        &model,
        gangway::sim::plant::Backend::Multibody,
        &q,
        motion,
        Stepping::from_params(&model.params),
    )
    .unwrap()
}

#[test]
fn the_controller_cycles_on_whole_ticks_and_sinks_see_every_plant_step() {
    let frames = Arc::new(Mutex::new(Vec::new()));
    let sim = simulation();
    let h = sim.stepping().hydraulic_step_s();
    let per_plant = sim.stepping().ticks_per_plant_step();
    // A 3-tick cycle against the 2-tick plant step: the two do not line up.
    let controller = Recording {
        frames: frames.clone(),
        cycle_s: 3.0 * h,
    };
    let mut runner = Runner::new(sim, Box::new(controller)).unwrap();
    let mut c = counter(None);
    let end = runner
        .run(60, &mut [&mut c], &AtomicBool::new(false))
        .unwrap();
    assert_eq!(
        (end.ticks, end.interrupted, end.stopped),
        (60, false, false)
    );
    let frames = frames.lock().unwrap();
    // Cycles at ticks 0, 3, …, 57, each frame stamped with its tick's time.
    assert_eq!(frames.len(), 20);
    for (k, f) in frames.iter().enumerate() {
        assert_eq!(f.time_s, (3 * k) as f64 * h);
    }
    assert_eq!((c.starts, c.steps, c.last_tick), (1, 60 / per_plant, 60));
    assert!(c.finished);
    // The slew effort reached the valve.
    let spool = runner.simulation().circuit(Axis::Slew).spool_position();
    assert!(spool > 0.0, "{spool}");
}

#[test]
fn a_sink_or_the_stop_flag_ends_the_run_at_a_plant_step() {
    let plant_step_s = simulation().stepping().mechanics_step_s;
    let timeline = |cycle_s| Box::new(gangway::control::ValveTimeline::neutral(cycle_s));
    let mut runner = Runner::new(simulation(), timeline(plant_step_s)).unwrap();
    let mut c = counter(Some(7));
    let end = runner
        .run(1000, &mut [&mut c], &AtomicBool::new(false))
        .unwrap();
    assert!(end.stopped && !end.interrupted);
    assert_eq!((c.steps, end.ticks), (7, 14));
    let mut runner = Runner::new(simulation(), timeline(plant_step_s)).unwrap();
    let mut c = counter(None);
    let end = runner
        .run(1000, &mut [&mut c], &AtomicBool::new(true))
        .unwrap();
    assert!(end.interrupted && end.ticks == 0 && c.finished);
    // The controller's cycle: at least one tick, and a whole number of them.
    let e = Runner::new(simulation(), timeline(0.0))
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("cycle_s = 0") && e.contains("at least one"),
        "{e}"
    );
    let e = Runner::new(simulation(), timeline(1.5 * plant_step_s / 2.0))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("whole number of hydraulic steps"), "{e}");
}

#[test]
fn the_sensor_frame_reports_the_joints_pressures_and_vessel_and_maps_onto_the_ads_slots() {
    let frames = Arc::new(Mutex::new(Vec::new()));
    let sim = simulation();
    let controller = Recording {
        frames: frames.clone(),
        cycle_s: sim.stepping().mechanics_step_s,
    };
    let mut runner = Runner::new(sim, Box::new(controller)).unwrap();
    runner.run(400, &mut [], &AtomicBool::new(false)).unwrap();
    // The last cycle, at tick 398, against the state it was sampled from: the same
    // simulation under the same constant efforts, stepped to tick 398 by hand.
    let last = *frames.lock().unwrap().last().unwrap();
    let mut sim = simulation();
    let valves = PerAxis::new(0.3, 0.0, 0.0);
    while sim.tick_count() < 398 {
        sim.tick(&valves).unwrap();
    }
    let out = sim.outputs();
    let q = out.joints.positions;
    assert_eq!(
        last.encoders,
        PerAxis::new(q.slew_angle_rad, q.luff_angle_rad, q.telescope_extension_m)
    );
    let luff = sim.circuit(Axis::Luff);
    assert_eq!(
        last.pressures_pa.luff,
        [luff.actuator_a_pressure_pa(), luff.actuator_b_pressure_pa()]
    );
    assert_eq!(last.motion_reference.pose, out.vessel.dofs);
    assert_eq!(last.bumper_force_n, out.contact.force_n.norm());
    // The twin → PLC array of the shipped layout: encoders at 4–6, pressures in bar at
    // 7–12, force at 13, the echo at 15 (the spec's appendix C.3).
    let layout = Layout::default_layout();
    let mut bufs = vec![Vec::new(); 2];
    layout.encode(&last, 1.0, &mut bufs);
    let real = |b: &[u8], k: usize| f32::from_le_bytes(b[4 * k..4 * k + 4].try_into().unwrap());
    let input = &bufs[0];
    assert_eq!(input.len(), 64);
    assert_eq!(real(input, 4), q.slew_angle_rad as f32);
    assert_eq!(real(input, 9), (luff.actuator_a_pressure_pa() / 1e5) as f32);
    assert_eq!(
        real(input, 10),
        (luff.actuator_b_pressure_pa() / 1e5) as f32
    );
    assert_eq!(real(input, 13), last.bumper_force_n as f32);
    assert_eq!(real(input, 15), 1.0);
    // The motion array: heave at 2, roll at 3.
    assert_eq!(real(&bufs[1], 2), out.vessel.dofs[2] as f32);
    assert_eq!(real(&bufs[1], 3), out.vessel.dofs[3] as f32);
    // The PLC → twin array: valve efforts at 6–8, the test bit at 15.
    let mut slots = vec![0u8; 64];
    for (k, v) in [(6, 0.25f32), (7, -0.5), (8, 1.0), (15, 1.0)] {
        slots[4 * k..4 * k + 4].copy_from_slice(&v.to_le_bytes());
    }
    let f = layout.decode(&[slots]);
    assert_eq!(f.efforts, PerAxis::new(0.25, -0.5, 1.0));
    assert_eq!(f.test_bit, 1.0);
}

fn calm_simulation() -> Simulation {
    let model = common::model();
    Simulation::new(
        &model,
        gangway::sim::plant::Backend::Equivalent,
        &JointPositions::default(),
        MotionSource::fixed(0.0, 0.0),
        Stepping::from_params(&model.params),
    )
    .unwrap()
}

/// Bad numbers through the library: a valve effort that is not a number in [−1, 1] is one
/// typed error naming the axis, the value and the time, and the simulation is left as it
/// was (the next good tick goes on from there, with nothing non-finite in it).
#[test]
fn a_bad_effort_given_to_the_simulation_is_a_typed_error_and_changes_nothing() {
    use gangway::base::error::{Error, SimulationError};
    let mut s = calm_simulation();
    for _ in 0..10 {
        s.tick(&PerAxis::new(0.2, 0.0, 0.0)).unwrap();
    }
    let state = |s: &Simulation| {
        (
            s.tick_count(),
            s.joints(),
            PerAxis::from_fn(|a| s.circuit(a).node_pressures()),
        )
    };
    let before = state(&s);
    for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY, 1.5, -3e38] {
        let e = s.tick(&PerAxis::new(0.0, bad, 0.0)).unwrap_err();
        match &e {
            Error::Simulation(SimulationError::BadEffort {
                axis,
                value,
                time_s,
            }) => {
                assert_eq!(*axis, "luff");
                assert!(value.to_bits() == bad.to_bits() || (value.is_nan() && bad.is_nan()));
                common::assert_abs("its time", *time_s, 0.010, 1e-12, "s");
            }
            other => panic!("{bad}: {other}"),
        }
        assert!(e.to_string().contains("luff valve effort"), "{e}");
        assert!(state(&s) == before, "{bad} changed the state");
    }
    for _ in 0..100 {
        s.tick(&PerAxis::new(0.2, 0.0, 0.0)).unwrap();
    }
    let j = s.joints();
    assert!(j.positions.as_vector().iter().all(|v| v.is_finite()));
}

/// A controller that answers NaN: the plant's valve guard holds that valve neutral, with
/// one alarm at the onset, and the run goes on.
#[test]
fn a_controller_that_writes_nan_gets_the_valve_held_neutral_with_one_alarm() {
    struct Nan;
    impl Controller for Nan {
        fn name(&self) -> &str {
            "nan"
        }
        fn cycle_s(&self) -> f64 {
            // The model's plant step (gangway.toml [simulation]).
            0.002
        }
        fn cycle(&mut self, _: &SensorFrame) -> Result<CommandFrame> {
            Ok(CommandFrame::valves(PerAxis::new(f64::NAN, 0.4, 0.0)))
        }
    }
    #[derive(Default)]
    struct Applied {
        alarms: Vec<gangway::control::Alarm>,
        valves: Vec<PerAxis<f64>>,
    }
    impl Sink for Applied {
        fn observe_control(
            &mut self,
            c: &CommandFrame,
            _: &[gangway::control::ModeEvent],
        ) -> Result<()> {
            self.valves.push(c.valves);
            Ok(())
        }
        fn observe_alarms(&mut self, a: &[gangway::control::Alarm]) -> Result<()> {
            self.alarms.extend_from_slice(a);
            Ok(())
        }
        fn observe(&mut self, _: &Outputs) -> Result<Flow> {
            Ok(Flow::Continue)
        }
    }
    let mut r = Runner::new(calm_simulation(), Box::new(Nan)).unwrap();
    let mut sink = Applied::default();
    let stop = AtomicBool::new(false);
    let end = r.run(2000, &mut [&mut sink], &stop).unwrap();
    assert_eq!(end.ticks, 2000);
    assert!(sink.valves.iter().all(|v| v.slew == 0.0 && v.luff == 0.4));
    let nan: Vec<_> = sink
        .alarms
        .iter()
        .filter(|a| a.message.contains("slew valve command not finite"))
        .collect();
    assert_eq!(nan.len(), 1, "{:?}", sink.alarms);
}

/// The external stepping API against the runner's own loop: the shipped luff step's valve
/// timeline, once as the scenario's controller and once set from outside every cycle from
/// the same timeline, ends in the same state bit for bit; reading the sensor frame between
/// cycles changes nothing, and it is the frame the next cycle sends.
#[test]
fn a_rig_stepped_from_outside_runs_as_its_own_controller_does() {
    let model = common::model();
    let mut o = gangway::scenario::Overrides::new();
    o.duration_s(2.0);
    let scenario = gangway::scenario::Scenario::load_with(&model, "luff-step", &o).unwrap();
    let end = scenario.end_tick();
    let mut own = scenario.runner(&model, scenario.backend()).unwrap();
    own.run(end, &mut [], &AtomicBool::new(false)).unwrap();
    let dt = scenario.stepping().mechanics_step_s;
    let mut outside = scenario
        .rig(&model, scenario.backend())
        .unwrap()
        .external(dt)
        .unwrap();
    assert_eq!(outside.controller_name(), "external");
    while outside.simulation().tick_count() < end {
        let frame = outside.sensor_frame();
        assert_eq!(frame, outside.sensor_frame(), "reading changes nothing");
        assert_eq!(frame.time_s, outside.time_s());
        let valves = scenario.timeline().at(frame.time_s);
        outside.set_commands(CommandFrame::valves(valves)).unwrap();
        outside.step_cycle().unwrap();
    }
    let (a, b) = (own.outputs(), outside.outputs());
    assert_eq!(a.tick, b.tick);
    assert_eq!(a.joints.positions, b.joints.positions);
    assert_eq!(
        a.port_pressures_pa.luff[0].to_bits(),
        b.port_pressures_pa.luff[0].to_bits()
    );
    // The boom did move: this is no comparison of two idle runs.
    assert!(
        b.joints.positions.luff_angle_rad > 0.01,
        "{:?}",
        b.joints.positions
    );
    // advance: whole ticks only; set_commands: only where nobody else sets them.
    let e = outside.advance(1e-5).unwrap_err().to_string();
    assert!(
        e.contains("duration_s = 0.00001") && e.contains("whole number"),
        "{e}"
    );
    let before = outside.time_s();
    outside.advance(0.1).unwrap();
    common::assert_abs("advanced", outside.time_s() - before, 0.1, 1e-12, "s");
    let e = own
        .set_commands(CommandFrame::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("set_commands = valves"), "{e}");
}

/// The operator's inputs set from outside reach the sensor frame, in place of the timeline.
#[test]
fn the_operator_set_from_outside_is_in_the_sensor_frame() {
    let model = common::model();
    let scenario = gangway::scenario::Scenario::load(&model, "luff-step").unwrap();
    let mut run = scenario
        .rig(&model, scenario.backend())
        .unwrap()
        .external(0.01)
        .unwrap();
    assert_eq!(run.sensor_frame().operator.buttons, 0);
    let operator = gangway::control::Operator {
        joystick: [0.0, 0.25, 0.0, 0.0],
        buttons: 1,
    };
    run.set_operator(operator);
    run.step_cycle().unwrap();
    common::assert_abs("one cycle", run.time_s(), 0.01, 1e-12, "s");
    assert_eq!(run.sensor_frame().operator, operator);
}
