//! The one stepping loop. Time counts in ticks of the hydraulic step; each tick reads top
//! to bottom:
//!
//! ```text
//! if the tick starts a controller cycle:  link.send_up(sensors(sim, operator(t)))
//!                                         frame = link.latest_up()  → commands = controller.cycle(frame)
//!                                         link.send_down(commands)
//! sim.tick(link.latest_down().valves)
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

use crate::base::axis::PerAxis;
use crate::base::error::{Error, Result};
use crate::control::{Alarm, CommandFrame, Controller, ModeEvent, OperatorTimeline, SensorFrame};
use crate::runtime::faults::FaultPlayer;
use crate::runtime::plant_alarms::PlantAlarms;
use crate::runtime::sensors::Sensors;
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

/// A controller's cycle must be at least one tick.
fn check_cycle(cycle_ticks: u64) -> Result<()> {
    if cycle_ticks == 0 {
        return Err(Error::Domain(
            "the controller cycle must be at least one tick".into(),
        ));
    }
    Ok(())
}

/// A simulation and the controller that sets its valves.
pub struct Runner {
    sim: Simulation,
    controller: Box<dyn Controller>,
    /// Controller cycle, in ticks.
    cycle_ticks: u64,
    link: Link,
    sensors: Sensors,
    /// The operator at the panel.
    operator: OperatorTimeline,
    events: Vec<ModeEvent>,
    alarms: Vec<Alarm>,
    /// Wall time spent in the controller's cycles.
    controller_wall: std::time::Duration,
    /// The scenario's faults.
    faults: FaultPlayer,
    /// The twin's own alarms (None: not watched).
    plant_alarms: Option<PlantAlarms>,
    /// The plant's watchdog: commands older than this (beyond the link's delay), in ticks,
    /// put the valves to neutral and apply the brakes (None: no watchdog).
    watchdog_ticks: Option<u64>,
    /// The watchdog has tripped.
    watchdog_tripped: bool,
    /// The commands the plant is under this tick (after the watchdog).
    applied: CommandFrame,
    /// A valve command was not finite (for its alarm at onset only).
    nan_seen: PerAxis<bool>,
    /// The send tick of the commands in `applied` (None: the watchdog's).
    applied_sent: Option<u64>,
}

/// What the plant does when the commands stop: valves neutral, brakes applied (they are
/// spring-applied and released by the control system).
fn fail_safe() -> CommandFrame {
    CommandFrame {
        brakes: PerAxis::new(true, true, true),
        ..CommandFrame::default()
    }
}

impl Runner {
    /// `cycle_ticks`: the controller's cycle in ticks (at least one).
    pub fn new(
        sim: Simulation,
        controller: Box<dyn Controller>,
        cycle_ticks: u64,
    ) -> Result<Runner> {
        check_cycle(cycle_ticks)?;
        Ok(Runner {
            sim,
            controller,
            cycle_ticks,
            link: Link::direct(),
            sensors: Sensors::default(),
            operator: OperatorTimeline::default(),
            events: Vec::new(),
            alarms: Vec::new(),
            controller_wall: std::time::Duration::ZERO,
            faults: FaultPlayer::default(),
            plant_alarms: None,
            watchdog_ticks: None,
            watchdog_tripped: false,
            applied: CommandFrame::default(),
            nan_seen: PerAxis::default(),
            applied_sent: None,
        })
    }

    /// The faults to play (default: none).
    pub fn with_faults(mut self, faults: FaultPlayer) -> Runner {
        self.faults = faults;
        self
    }

    /// The twin's own alarms (default: not watched).
    pub fn with_plant_alarms(mut self, alarms: PlantAlarms) -> Runner {
        self.plant_alarms = Some(alarms);
        self
    }

    /// The plant's watchdog on the command frames, in ticks beyond the link's delays.
    pub fn with_watchdog(mut self, ticks: u64) -> Runner {
        self.watchdog_ticks = Some(ticks);
        self
    }

    /// The twin's alarm word (the raised plant alarms as bits).
    pub fn plant_alarm_word(&self) -> u32 {
        self.plant_alarms.as_ref().map_or(0, PlantAlarms::word)
    }

    /// Another controller at another cycle (in ticks), over a direct link: a remote PLC
    /// in place of the scenario's own, whose link is real.
    pub fn with_controller(
        mut self,
        controller: Box<dyn Controller>,
        cycle_ticks: u64,
    ) -> Result<Runner> {
        check_cycle(cycle_ticks)?;
        self.controller = controller;
        self.cycle_ticks = cycle_ticks;
        self.link = Link::direct();
        Ok(self)
    }

    /// The link between plant and controller (default: direct).
    pub fn with_link(mut self, link: Link) -> Runner {
        self.link = link;
        self
    }

    /// The sensors' resolution (default: exact).
    pub fn with_sensors(mut self, sensors: Sensors) -> Runner {
        self.sensors = sensors;
        self
    }

    /// The operator's timeline (default: hands off, no buttons).
    pub fn with_operator(mut self, operator: OperatorTimeline) -> Runner {
        self.operator = operator;
        self
    }

    /// A runner whose controller cycles once a plant step.
    pub fn per_plant_step(sim: Simulation, controller: Box<dyn Controller>) -> Result<Runner> {
        let ticks = sim.stepping().ticks_per_plant_step();
        Self::new(sim, controller, ticks)
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Wall time spent in the controller's cycles so far, in s.
    pub fn controller_wall_s(&self) -> f64 {
        self.controller_wall.as_secs_f64()
    }

    pub fn controller_name(&self) -> &str {
        self.controller.name()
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
        let plant_ticks = self.sim.stepping().ticks_per_plant_step();
        let mut end = RunEnd {
            ticks: self.sim.tick_count(),
            interrupted: false,
            stopped: false,
        };
        while self.sim.tick_count() < end_tick {
            let tick = self.sim.tick_count();
            if tick.is_multiple_of(plant_ticks) && stop.load(Ordering::Relaxed) {
                end.interrupted = true;
                break;
            }
            let t = self.sim.time_s();
            self.faults.apply_plant(t, &mut self.sim);
            // A lost link passes no frame either way: each side keeps the newest it had.
            let link_up = !self.faults.link_lost(t);
            if tick.is_multiple_of(self.cycle_ticks) {
                let out = self.sim.outputs();
                let mut frame = self.sensors.sample(&out, self.operator.at(out.time_s));
                self.faults.apply_sensors(&mut frame);
                frame.plant_alarms = self.plant_alarm_word();
                if link_up {
                    self.link.send_up(tick, frame);
                }
                if let Some(frame) = self.link.receive_up(tick) {
                    let started = std::time::Instant::now();
                    let commands = self.controller.cycle(&frame)?;
                    self.controller_wall += started.elapsed();
                    self.events.extend(self.controller.events());
                    self.alarms.extend(self.controller.alarms());
                    if link_up {
                        self.link.send_down(tick, commands);
                    }
                }
            }
            self.link.receive_down(tick);
            let brakes = self.applied.brakes;
            self.watch(tick);
            // The brakes engage where the joints are when they are applied (and a fault may
            // have failed or mended one).
            if self.applied.brakes != brakes || !self.faults.is_empty() {
                self.sim.command_brakes(&self.applied.brakes);
            }
            self.sim.tick(&self.applied.valves)?;
            if self.sim.tick_count().is_multiple_of(plant_ticks) {
                let out = self.sim.outputs();
                if let Some(p) = &mut self.plant_alarms {
                    p.observe(&out, &self.applied, &mut self.alarms);
                }
                for s in sinks.iter_mut() {
                    s.observe_control(&self.applied, &self.events)?;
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

    /// The plant's watchdog: the commands it steps under this tick.
    fn watch(&mut self, tick: u64) {
        let allowed = self.watchdog_ticks.map(|w| {
            w + self.cycle_ticks
                + self.link.command_delay_ticks
                + self.link.sensor_delay_ticks
                + 2 * self.link.jitter_ticks
        });
        let stale = allowed.is_some_and(|a| self.link.command_age(tick) > a);
        // Nothing new: the same frame as last tick, the watchdog as it was.
        let sent = self.link.latest_down.0;
        if stale == self.watchdog_tripped && Some(sent) == self.applied_sent {
            return;
        }
        self.applied_sent = (!stale).then_some(sent);
        if stale != self.watchdog_tripped {
            self.watchdog_tripped = stale;
            if let Some(p) = &mut self.plant_alarms {
                p.set_watchdog(stale.then(|| {
                    format!(
                        "no command frame for {:.0} ms: valves neutral, brakes applied",
                        self.sim.stepping().time_s(self.link.command_age(tick)) * 1e3
                    )
                }));
            }
        }
        self.applied = if stale {
            fail_safe()
        } else {
            *self.link.commands()
        };
        // A valve driver does not pass what is not a number: that valve is held neutral.
        for (a, v) in self.applied.valves.iter_mut() {
            if !v.is_finite() {
                *v = 0.0;
                if !self.nan_seen[a] {
                    self.nan_seen[a] = true;
                    self.alarms.push(Alarm::new(
                        self.sim.time_s(),
                        crate::control::Severity::Alarm,
                        "plant.valve",
                        format!("{} valve command not finite: held neutral", a.name()),
                    ));
                }
            } else {
                self.nan_seen[a] = false;
            }
        }
    }
}
