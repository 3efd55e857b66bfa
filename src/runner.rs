//! The one stepping loop. Time counts in ticks of the hydraulic step; each tick reads top
//! to bottom:
//!
//! ```text
//! if the tick starts a controller cycle:  frame = sensors(sim) → commands = controller.cycle(frame)
//! sim.tick(commands.valves)
//! if the tick ends a plant step:          every sink observes sim.outputs()
//! ```
//!
//! The controller's cycle is a whole number of ticks, so "is it time for X" is never a
//! float comparison. Sinks (the recorder, the summary, the cross-check, the static settling
//! test, a progress bar, a real-time pacer) see only [`Outputs`] and may end the run.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::control::{CommandFrame, Controller, Operator};
use crate::error::{Error, Result};
use crate::sensors;
use crate::simulation::{Outputs, Simulation};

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

/// A simulation and the controller that sets its valves.
pub struct Runner {
    sim: Simulation,
    controller: Box<dyn Controller>,
    /// Controller cycle, in ticks.
    cycle_ticks: u64,
    commands: CommandFrame,
    /// The operator's panel as the controller sees it.
    operator: Operator,
}

impl Runner {
    /// `cycle_ticks`: the controller's cycle in ticks (at least one).
    pub fn new(
        sim: Simulation,
        controller: Box<dyn Controller>,
        cycle_ticks: u64,
    ) -> Result<Runner> {
        if cycle_ticks == 0 {
            return Err(Error::Domain(
                "the controller cycle must be at least one tick".into(),
            ));
        }
        Ok(Runner {
            sim,
            controller,
            cycle_ticks,
            commands: CommandFrame::default(),
            operator: Operator::default(),
        })
    }

    /// A runner whose controller cycles once a plant step.
    pub fn per_plant_step(sim: Simulation, controller: Box<dyn Controller>) -> Result<Runner> {
        let ticks = sim.stepping().ticks_per_plant_step();
        Self::new(sim, controller, ticks)
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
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
            if tick.is_multiple_of(self.cycle_ticks) {
                let frame = sensors::sample(&self.sim.outputs(), self.operator);
                self.commands = self.controller.cycle(&frame)?;
            }
            self.sim.tick(&self.commands.valves)?;
            if self.sim.tick_count().is_multiple_of(plant_ticks) {
                let out = self.sim.outputs();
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
}
