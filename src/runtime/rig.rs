//! The plant side of a run: the simulation, the sensors that make its sensor frame, the
//! operator at the panel, the faults, the twin's own alarms and its watchdog on the command
//! frames. A controller plugs into it and makes a [`Runner`]:
//!
//! - the scenario's own ([`crate::scenario::Scenario::runner`]), over the scenario's link;
//! - a remote PLC (`gangway hil`), over a direct link (the real one is ADS);
//! - or a caller outside the crate ([`Rig::external`]), which sets the command frame and
//!   steps the run itself, as an FMU or the Python package does:
//!
//! ```no_run
//! use gangway::control::CommandFrame;
//! use gangway::scenario::{Overrides, Scenario};
//! use gangway::{Model, PerAxis};
//!
//! let model = Model::embedded()?;
//! let scenario = Scenario::load_with(&model, "luff-step", Overrides::new().duration_s(2.0))?;
//! let mut run = scenario.rig(&model, scenario.backend())?.external(0.01)?;
//! run.set_commands(CommandFrame::valves(PerAxis::new(0.0, 0.5, 0.0)))?;
//! run.step_cycle()?;
//! println!("luff encoder {} rad", run.sensor_frame().encoders.luff);
//! # Ok::<(), gangway::Error>(())
//! ```

use crate::base::error::Result;
use crate::control::{Controller, OperatorTimeline};
use crate::runtime::faults::FaultPlayer;
use crate::runtime::plant_alarms::PlantAlarms;
use crate::runtime::runner::{Link, Plant, Runner};
use crate::runtime::sensors::Sensors;
use crate::sim::simulation::Simulation;

/// The plant side of a run, waiting for what sets its valves.
pub struct Rig {
    plant: Plant,
}

impl Rig {
    /// `sim` with exact sensors, hands off the panel, no faults, no alarms, no watchdog.
    pub fn new(sim: Simulation) -> Rig {
        Rig {
            plant: Plant::new(sim),
        }
    }

    /// The sensors' resolution.
    pub fn with_sensors(mut self, sensors: Sensors) -> Rig {
        self.plant.sensors = sensors;
        self
    }

    /// The operator's timeline.
    pub fn with_operator(mut self, operator: OperatorTimeline) -> Rig {
        self.plant.operator = operator;
        self
    }

    /// The faults to play.
    pub fn with_faults(mut self, faults: FaultPlayer) -> Rig {
        self.plant.faults = faults;
        self
    }

    /// The twin's own alarms.
    pub fn with_plant_alarms(mut self, alarms: PlantAlarms) -> Rig {
        self.plant.plant_alarms = Some(alarms);
        self
    }

    /// The plant's watchdog: commands older than this many ticks beyond the cycle and the
    /// link's delays put the valves to neutral and apply the brakes.
    pub fn with_watchdog(mut self, ticks: u64) -> Rig {
        self.plant.watchdog_ticks = Some(ticks);
        self
    }

    pub fn simulation(&self) -> &Simulation {
        &self.plant.sim
    }

    /// `controller` sets the valves at its own cycle ([`Controller::cycle_s`], which must be
    /// a whole number of ticks), over `link`.
    pub fn runner(self, controller: Box<dyn Controller>, link: Link) -> Result<Runner> {
        Runner::from_plant(self.plant, controller, link)
    }

    /// A caller outside sets the commands ([`Runner::set_commands`]) and steps the run
    /// ([`Runner::step_cycle`], [`Runner::advance`]); the commands are taken every
    /// `cycle_s`, over a direct link.
    pub fn external(self, cycle_s: f64) -> Result<Runner> {
        Runner::external_plant(self.plant, cycle_s)
    }
}
