//! The one stepping loop. Time counts in ticks of the hydraulic step; each tick reads top
//! to bottom:
//!
//! ```text
//! if the tick starts a controller cycle:  link.send_up(sensors(sim, operator(t)))
//!                                         frame = link.latest_up()  → commands = controller.cycle(frame)
//!                                         link.send_down(commands)
//! guard.pass(link.latest_down())         the valve guard: fail-safe when stale, a NaN valve neutral
//! sim.tick(guard.applied().valves)
//! if the tick ends a plant step:          every sink observes sim.outputs() and the commands
//! ```
//!
//! The link ([`Link`]) holds each frame for its transport delay (and a seeded jitter) and
//! hands on the newest that has arrived: sample-and-hold both ways, as over ADS.
//!
//! The controller's cycle is a whole number of ticks, so "is it time for X" is never a
//! float comparison. Sinks (the recorder, the summary, the cross-check, the static settling
//! test, a progress bar, a real-time pacer) see only [`Outputs`] and may end the run.

use std::sync::atomic::{AtomicBool, Ordering};

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::base::error::{Error, Result};
use crate::control::{
    Alarm, CommandFrame, Controller, ModeEvent, Operator, OperatorTimeline, SensorFrame,
};
use crate::runtime::faults::FaultPlayer;
use crate::runtime::plant_alarms::PlantAlarms;
use crate::runtime::sensors::Sensors;
use crate::runtime::valve_guard::{Offered, ValveGuard, Watchdog};
use crate::sim::simulation::{Outputs, Simulation};

/// Whether the run goes on after a sink has looked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    Continue,
    Stop,
}

/// Watches a run: after each plant step, and once at the start and the end.
pub trait Sink {
    /// The state before the first tick.
    fn start(&mut self, _out: &Outputs) -> Result<()> {
        Ok(())
    }
    /// The state after a plant step.
    fn observe(&mut self, out: &Outputs) -> Result<Flow>;
    /// Before [`Sink::observe`]: the commands the plant stepped under, and the controller's
    /// mode changes since the last plant step.
    fn observe_control(&mut self, _commands: &CommandFrame, _events: &[ModeEvent]) -> Result<()> {
        Ok(())
    }
    /// Alarms raised since the last plant step (called only when there are some), before
    /// [`Sink::observe`].
    fn observe_alarms(&mut self, _alarms: &[Alarm]) -> Result<()> {
        Ok(())
    }
    /// The run is over (also after an error, so that a recording keeps what it has).
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunEnd {
    /// Ticks done.
    pub ticks: u64,
    /// The stop flag was raised (Ctrl-C).
    pub interrupted: bool,
    /// A sink ended it.
    pub stopped: bool,
}

/// Between plant and controller: a transport delay each way, in ticks, plus a uniform
/// jitter of up to `jitter_ticks`; each side gets the newest frame that has arrived.
#[derive(Debug, Clone)]
pub struct Link {
    pub sensor_delay_ticks: u64,
    pub command_delay_ticks: u64,
    pub jitter_ticks: u64,
    rng: ChaCha8Rng,
    /// (arrival tick, frame) in flight, plant → controller.
    up: Vec<(u64, SensorFrame)>,
    /// (arrival tick, sent tick, frame) in flight, controller → plant.
    down: Vec<(u64, u64, CommandFrame)>,
    latest_up: Option<SensorFrame>,
    latest_down: (u64, CommandFrame),
}

impl Link {
    /// No delay: the controller sees the frame sampled this tick, the plant its answer.
    pub fn direct() -> Link {
        Link::new(0, 0, 0, 0)
    }

    pub fn new(
        sensor_delay_ticks: u64,
        command_delay_ticks: u64,
        jitter_ticks: u64,
        seed: u64,
    ) -> Link {
        Link {
            sensor_delay_ticks,
            command_delay_ticks,
            jitter_ticks,
            rng: ChaCha8Rng::seed_from_u64(seed),
            up: Vec::new(),
            down: Vec::new(),
            latest_up: None,
            latest_down: (0, CommandFrame::default()),
        }
    }

    fn jitter(&mut self) -> u64 {
        if self.jitter_ticks == 0 {
            0
        } else {
            self.rng.random_range(0..=self.jitter_ticks)
        }
    }

    fn send_up(&mut self, tick: u64, frame: SensorFrame) {
        if self.sensor_delay_ticks == 0 && self.jitter_ticks == 0 {
            self.latest_up = Some(frame);
            return;
        }
        let arrival = tick + self.sensor_delay_ticks + self.jitter();
        self.up.push((arrival, frame));
    }

    /// The newest sensor frame (by sample time) that has arrived by `tick`.
    fn receive_up(&mut self, tick: u64) -> Option<SensorFrame> {
        if self.up.is_empty() {
            return self.latest_up;
        }
        let latest = &mut self.latest_up;
        self.up.retain(|(arrival, frame)| {
            if *arrival <= tick {
                if latest.is_none_or(|l| frame.time_s > l.time_s) {
                    *latest = Some(*frame);
                }
                false
            } else {
                true
            }
        });
        self.latest_up
    }

    fn send_down(&mut self, tick: u64, commands: CommandFrame) {
        if self.command_delay_ticks == 0 && self.jitter_ticks == 0 {
            self.latest_down = (tick, commands);
            return;
        }
        let arrival = tick + self.command_delay_ticks + self.jitter();
        self.down.push((arrival, tick, commands));
    }

    /// Takes in the command frames that have arrived by `tick`: [`Link::commands`] is then
    /// the newest by send time.
    fn receive_down(&mut self, tick: u64) {
        if self.down.is_empty() {
            return;
        }
        let latest = &mut self.latest_down;
        self.down.retain(|(arrival, sent, frame)| {
            if *arrival <= tick {
                if *sent >= latest.0 {
                    *latest = (*sent, *frame);
                }
                false
            } else {
                true
            }
        });
    }

    /// The commands the plant is under.
    fn commands(&self) -> &CommandFrame {
        &self.latest_down.1
    }

    /// Ticks since the commands the plant is under were sent.
    fn command_age(&self, tick: u64) -> u64 {
        tick.saturating_sub(self.latest_down.0)
    }
}

/// A controller's cycle as whole ticks of `sim` (at least one), or why it is not.
pub(crate) fn cycle_ticks(sim: &Simulation, cycle_s: f64) -> Result<u64> {
    let ticks = sim
        .stepping()
        .whole_ticks(cycle_s)
        .map_err(|reason| Error::argument("the controller's cycle_s", cycle_s, reason))?;
    if ticks == 0 {
        return Err(Error::argument(
            "the controller's cycle_s",
            cycle_s,
            "must be at least one hydraulic step",
        ));
    }
    Ok(ticks)
}

/// Who sets the commands.
enum Driver {
    /// A controller, each cycle.
    Controller(Box<dyn Controller>),
    /// A caller outside the runner ([`Runner::set_commands`]): the commands go down the link
    /// each cycle as they were last set.
    External {
        commands: CommandFrame,
        cycle_s: f64,
    },
}

/// What a stretch of stepping from outside raised ([`Runner::advance`]).
#[derive(Debug, Clone, Default)]
pub struct Advanced {
    /// The controller's mode changes.
    pub events: Vec<ModeEvent>,
    /// Alarms, the controller's and the twin's.
    pub alarms: Vec<Alarm>,
}

impl Sink for Advanced {
    fn observe(&mut self, _: &Outputs) -> Result<Flow> {
        Ok(Flow::Continue)
    }
    fn observe_control(&mut self, _: &CommandFrame, events: &[ModeEvent]) -> Result<()> {
        self.events.extend_from_slice(events);
        Ok(())
    }
    fn observe_alarms(&mut self, alarms: &[Alarm]) -> Result<()> {
        self.alarms.extend_from_slice(alarms);
        Ok(())
    }
}

/// The controller's wall time is measured on one cycle in this many: a clock read costs
/// about as much as a scripted timeline's whole cycle.
pub const CONTROLLER_TIMING_EVERY: u64 = 16;

/// The plant side of a run and what sets its valves: built by
/// [`Rig::runner`](crate::runtime::rig::Rig::runner) with a controller, or by
/// [`Rig::external`](crate::runtime::rig::Rig::external) for a caller that steps it.
pub struct Runner {
    sim: Simulation,
    driver: Driver,
    /// Controller cycle, in ticks.
    cycle_ticks: u64,
    link: Link,
    sensors: Sensors,
    /// The operator at the panel.
    operator: OperatorTimeline,
    events: Vec<ModeEvent>,
    alarms: Vec<Alarm>,
    /// Wall time spent in the controller's cycles (estimated from every
    /// [`CONTROLLER_TIMING_EVERY`]th cycle).
    controller_wall: std::time::Duration,
    /// Controller cycles run.
    cycles: u64,
    /// The scenario's faults.
    faults: FaultPlayer,
    /// The twin's own alarms (None: not watched).
    plant_alarms: Option<PlantAlarms>,
    /// The plant's valve guard: what the plant steps under this tick.
    guard: ValveGuard,
    /// The controller said at its last cycle that it has no fresh commands.
    silent: bool,
    /// The operator's inputs from outside, in place of the timeline ([`Runner::set_operator`]).
    operator_set: Option<Operator>,
}

/// The sensor frame at `out`: the sensors, the operator's inputs, the sensor faults and
/// the twin's alarm word.
fn sample(
    sensors: &Sensors,
    out: &Outputs,
    operator: Operator,
    faults: &mut FaultPlayer,
    plant_alarms: u32,
) -> SensorFrame {
    let mut frame = sensors.sample(out, operator);
    faults.apply_sensors(&mut frame);
    frame.plant_alarms = plant_alarms;
    frame
}

/// The plant side a runner is made of ([`crate::runtime::rig::Rig`]).
pub(crate) struct Plant {
    pub sim: Simulation,
    pub sensors: Sensors,
    pub operator: OperatorTimeline,
    pub faults: FaultPlayer,
    pub plant_alarms: Option<PlantAlarms>,
    pub watchdog_ticks: Option<u64>,
}

impl Plant {
    /// `sim` with exact sensors, hands off the panel, no faults, no alarms, no watchdog.
    pub fn new(sim: Simulation) -> Plant {
        Plant {
            sim,
            sensors: Sensors::default(),
            operator: OperatorTimeline::default(),
            faults: FaultPlayer::default(),
            plant_alarms: None,
            watchdog_ticks: None,
        }
    }
}

impl Runner {
    /// `controller` at its own cycle over `link` (see [`crate::runtime::rig::Rig`]).
    pub(crate) fn from_plant(
        plant: Plant,
        controller: Box<dyn Controller>,
        link: Link,
    ) -> Result<Runner> {
        let ticks = cycle_ticks(&plant.sim, controller.cycle_s())?;
        Ok(Self::assemble(
            plant,
            Driver::Controller(controller),
            ticks,
            link,
        ))
    }

    /// Commands from outside, taken every `cycle_s`, over a direct link.
    pub(crate) fn external_plant(plant: Plant, cycle_s: f64) -> Result<Runner> {
        let ticks = cycle_ticks(&plant.sim, cycle_s)?;
        let driver = Driver::External {
            commands: CommandFrame::default(),
            cycle_s,
        };
        Ok(Self::assemble(plant, driver, ticks, Link::direct()))
    }

    fn assemble(plant: Plant, driver: Driver, cycle_ticks: u64, link: Link) -> Runner {
        // The watchdog's bound counts beyond the cycle and the link's delays.
        let bound_ticks = plant.watchdog_ticks.map(|w| {
            w + cycle_ticks
                + link.command_delay_ticks
                + link.sensor_delay_ticks
                + 2 * link.jitter_ticks
        });
        Runner {
            sim: plant.sim,
            driver,
            cycle_ticks,
            link,
            sensors: plant.sensors,
            operator: plant.operator,
            events: Vec::new(),
            alarms: Vec::new(),
            controller_wall: std::time::Duration::ZERO,
            cycles: 0,
            faults: plant.faults,
            plant_alarms: plant.plant_alarms,
            guard: ValveGuard::new(bound_ticks),
            silent: false,
            operator_set: None,
        }
    }

    /// `controller` at its own cycle on `sim` alone: exact sensors, no operator, faults,
    /// alarms or watchdog, a direct link.
    pub fn new(sim: Simulation, controller: Box<dyn Controller>) -> Result<Runner> {
        Self::from_plant(Plant::new(sim), controller, Link::direct())
    }

    /// The same run, to go on from here as this one would, bit for bit (an FMU's rollback);
    /// `None` when the controller's state is not all in the process (a PLC over a link).
    pub fn try_clone(&self) -> Option<Runner> {
        let driver = match &self.driver {
            Driver::Controller(c) => Driver::Controller(c.boxed_clone()?),
            Driver::External { commands, cycle_s } => Driver::External {
                commands: *commands,
                cycle_s: *cycle_s,
            },
        };
        Some(Runner {
            sim: self.sim.clone(),
            driver,
            cycle_ticks: self.cycle_ticks,
            link: self.link.clone(),
            sensors: self.sensors,
            operator: self.operator.clone(),
            events: self.events.clone(),
            alarms: self.alarms.clone(),
            controller_wall: self.controller_wall,
            cycles: self.cycles,
            faults: self.faults.clone(),
            plant_alarms: self.plant_alarms.clone(),
            guard: self.guard.clone(),
            silent: self.silent,
            operator_set: self.operator_set,
        })
    }

    /// The twin's alarm word (the raised plant alarms as bits).
    pub fn plant_alarm_word(&self) -> u32 {
        self.plant_alarms.as_ref().map_or(0, PlantAlarms::word)
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Wall time spent in the controller's cycles so far, in s.
    pub fn controller_wall_s(&self) -> f64 {
        self.controller_wall.as_secs_f64()
    }

    pub fn controller_name(&self) -> &str {
        match &self.driver {
            Driver::Controller(c) => c.name(),
            Driver::External { .. } => "external",
        }
    }

    /// The controller's cycle, in s.
    pub fn cycle_s(&self) -> f64 {
        match &self.driver {
            Driver::Controller(c) => c.cycle_s(),
            Driver::External { cycle_s, .. } => *cycle_s,
        }
    }

    /// The simulated time, in s.
    pub fn time_s(&self) -> f64 {
        self.sim.time_s()
    }

    /// The plant's state now.
    pub fn outputs(&self) -> Outputs<'_> {
        self.sim.outputs()
    }

    /// The sensor frame the plant would send now: what a controller cycle starting at this
    /// instant sees (reading it changes nothing).
    pub fn sensor_frame(&self) -> SensorFrame {
        let out = self.sim.outputs();
        let mut faults = self.faults.clone();
        let operator = self.operator_at(out.time_s);
        sample(
            &self.sensors,
            &out,
            operator,
            &mut faults,
            self.plant_alarm_word(),
        )
    }

    /// The operator's inputs at `t_s`: set from outside, or the timeline's.
    fn operator_at(&self, t_s: f64) -> Operator {
        match self.operator_set {
            Some(op) => op,
            None => self.operator.at(t_s),
        }
    }

    /// The commands from now on, for a runner built by
    /// [`Rig::external`](crate::runtime::rig::Rig::external): they go down the link at each
    /// cycle start, the plant's valve guard and watchdog on the way as for any controller.
    pub fn set_commands(&mut self, frame: CommandFrame) -> Result<()> {
        match &mut self.driver {
            Driver::External { commands, .. } => {
                *commands = frame;
                Ok(())
            }
            Driver::Controller(c) => Err(Error::argument(
                "set_commands",
                c.name(),
                "this runner's controller sets the commands; build it with Rig::external",
            )),
        }
    }

    /// The commands the plant steps under now: the last frame to arrive, as the valve guard
    /// passed it (neutral and braked when it went fail-safe).
    pub fn applied_commands(&self) -> &CommandFrame {
        self.guard.applied()
    }

    /// The vessel's motion now, set from outside (see [`Simulation::set_vessel_motion`]).
    pub fn set_vessel_motion(&mut self, value: [f64; 6], rate: [f64; 6]) -> Result<()> {
        self.sim.set_vessel_motion(value, rate)
    }

    /// The operator's joystick and buttons from now on, in place of the scenario's timeline.
    pub fn set_operator(&mut self, operator: Operator) {
        self.operator_set = Some(operator);
    }

    /// Steps to the start of the next controller cycle.
    pub fn step_cycle(&mut self) -> Result<Advanced> {
        let tick = self.sim.tick_count();
        let next = (tick / self.cycle_ticks + 1) * self.cycle_ticks;
        self.advance_ticks(next - tick)
    }

    /// Steps `duration_s`, a whole number of ticks (hydraulic steps).
    pub fn advance(&mut self, duration_s: f64) -> Result<Advanced> {
        let ticks = self
            .sim
            .stepping()
            .whole_ticks(duration_s)
            .map_err(|reason| Error::argument("duration_s", duration_s, reason))?;
        self.advance_ticks(ticks)
    }

    fn advance_ticks(&mut self, ticks: u64) -> Result<Advanced> {
        let mut raised = Advanced::default();
        let end = self.sim.tick_count() + ticks;
        self.run_inner(end, &mut [&mut raised], &AtomicBool::new(false))?;
        Ok(raised)
    }

    /// Runs until tick `end_tick`, a sink's stop or `stop`; the sinks finish in every case,
    /// an error's too.
    pub fn run(
        &mut self,
        end_tick: u64,
        sinks: &mut [&mut dyn Sink],
        stop: &AtomicBool,
    ) -> Result<RunEnd> {
        let result = self.run_inner(end_tick, sinks, stop);
        let mut finished = Ok(());
        for s in sinks.iter_mut() {
            let f = s.finish();
            if finished.is_ok() {
                finished = f;
            }
        }
        let end = result?;
        finished?;
        Ok(end)
    }

    fn run_inner(
        &mut self,
        end_tick: u64,
        sinks: &mut [&mut dyn Sink],
        stop: &AtomicBool,
    ) -> Result<RunEnd> {
        if self.sim.tick_count() == 0 {
            let out = self.sim.outputs();
            for s in sinks.iter_mut() {
                s.start(&out)?;
            }
        }
        let mut end = RunEnd {
            ticks: self.sim.tick_count(),
            interrupted: false,
            stopped: false,
        };
        // The tick within the controller's cycle, counted rather than divided out each tick.
        let mut cycle_phase = self.sim.tick_count() % self.cycle_ticks;
        while self.sim.tick_count() < end_tick {
            let tick = self.sim.tick_count();
            let cycle_starts = cycle_phase == 0;
            cycle_phase = if cycle_phase + 1 == self.cycle_ticks {
                0
            } else {
                cycle_phase + 1
            };
            if self.sim.at_plant_step() && stop.load(Ordering::Relaxed) {
                end.interrupted = true;
                break;
            }
            let t = self.sim.time_s();
            self.faults.apply_plant(t, &mut self.sim);
            self.sim.step_supply();
            // A lost link passes no frame either way: each side keeps the newest it had.
            let link_up = !self.faults.link_lost(t);
            if cycle_starts {
                let out = self.sim.outputs();
                let operator = self.operator_at(out.time_s);
                let word = self.plant_alarm_word();
                let frame = sample(&self.sensors, &out, operator, &mut self.faults, word);
                if link_up {
                    self.link.send_up(tick, frame);
                }
                if let Some(frame) = self.link.receive_up(tick) {
                    let commands = match &mut self.driver {
                        Driver::Controller(controller) => {
                            // One cycle in CONTROLLER_TIMING_EVERY is timed and counts for
                            // all of them: two clock reads a cycle cost more than a scripted
                            // timeline's cycle.
                            let timed = self.cycles.is_multiple_of(CONTROLLER_TIMING_EVERY);
                            self.cycles += 1;
                            let started = timed.then(std::time::Instant::now);
                            let commands = controller.cycle(&frame)?;
                            if let Some(started) = started {
                                self.controller_wall +=
                                    started.elapsed() * CONTROLLER_TIMING_EVERY as u32;
                            }
                            self.silent = controller.silent();
                            self.events.extend(controller.events());
                            self.alarms.extend(controller.alarms());
                            commands
                        }
                        Driver::External { commands, .. } => *commands,
                    };
                    if link_up {
                        self.link.send_down(tick, commands);
                    }
                }
            }
            self.link.receive_down(tick);
            let brakes = self.guard.applied().brakes;
            self.watch(tick);
            // The brakes engage where the joints are when they are applied (and a fault may
            // have failed or mended one).
            if self.guard.applied().brakes != brakes || !self.faults.is_empty() {
                self.sim.command_brakes(&self.guard.applied().brakes);
            }
            self.sim.tick(&self.guard.applied().valves)?;
            if self.sim.at_plant_step() {
                let out = self.sim.outputs();
                if let Some(p) = &mut self.plant_alarms {
                    p.observe(&out, self.guard.applied(), &mut self.alarms);
                }
                for s in sinks.iter_mut() {
                    s.observe_control(self.guard.applied(), &self.events)?;
                }
                self.events.clear();
                if !self.alarms.is_empty() {
                    for s in sinks.iter_mut() {
                        s.observe_alarms(&self.alarms)?;
                    }
                    self.alarms.clear();
                }
                for s in sinks.iter_mut() {
                    if s.observe(&out)? == Flow::Stop {
                        end.stopped = true;
                    }
                }
                if end.stopped {
                    break;
                }
            }
        }
        end.ticks = self.sim.tick_count();
        Ok(end)
    }

    /// The plant's valve guard: the commands it steps under this tick.
    fn watch(&mut self, tick: u64) {
        let offered = Offered {
            frame: self.link.commands(),
            sent_tick: self.link.latest_down.0,
            age_ticks: self.link.command_age(tick),
            silent: self.silent,
        };
        let sim = &self.sim;
        let clock = || (sim.time_s(), sim.stepping().hydraulic_step_s());
        if let Some(change) = self.guard.pass(offered, clock, &mut self.alarms) {
            if let Some(p) = &mut self.plant_alarms {
                p.set_watchdog(match change {
                    Watchdog::Tripped(why) => Some(why),
                    Watchdog::Cleared => None,
                });
            }
        }
    }
}
