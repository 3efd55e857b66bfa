//! What a run of a scenario is made of: its simulation, its rig (the plant side), its own
//! controller and the link that controller works over.

use crate::base::error::{Error, Result};
use crate::control::{Controller, Plc, PlcDesign};
use crate::model::Model;
use crate::runtime::faults::FaultPlayer;
use crate::runtime::plant_alarms::PlantAlarms;
use crate::runtime::rig::Rig;
use crate::runtime::runner::{Link, Runner};
use crate::runtime::sensors::Sensors;
use crate::scenario::{Control, Scenario};
use crate::sim::plant::Backend;
use crate::sim::simulation::Simulation;
use crate::sim::vessel_motion::MotionSource;

impl Scenario {
    /// A simulation of the scenario's start on `backend` (the scenario's own, or the other
    /// for a cross-check).
    pub fn simulation(&self, model: &Model, backend: Backend) -> Result<Simulation> {
        Simulation::new(
            model,
            backend,
            &self.initial,
            self.motion.clone(),
            self.stepping,
        )
    }

    /// The scenario with its vessel moved by `motion` in place of its sea, `label` saying
    /// by what: the one change a run makes after its scenario is checked, for a PLC that
    /// owns the waves (a HIL layout with vessel slots).
    pub fn moved_by(&self, motion: MotionSource, label: String) -> Scenario {
        Scenario {
            motion,
            vessel_label: label,
            ..self.clone()
        }
    }

    /// The controller the scenario names (`control`) and the link it works over: the
    /// valve timeline once a plant step over a direct link, the PLC at its `cycle_s` over
    /// `[link]`'s delays and jitter.
    pub fn controller(&self, model: &Model) -> Result<(Box<dyn Controller>, Link)> {
        let c = &self.control_params;
        Ok(match self.control {
            Control::Valves => (Box::new(self.timeline.clone()), Link::direct()),
            Control::Plc => {
                // The cycle in whole ticks, or an error naming the file.
                self.ticks(model, "cycle_s", c.cycle_s)?;
                let link = self.plc_link(model)?;
                let plc = Plc::new(self.control_params, PlcDesign::from_model(model)?);
                (Box::new(plc), link)
            }
        })
    }

    /// The in-process PLC's link: `[link]`'s delays and jitter (with the scenario's `[plc]`)
    /// in whole ticks.
    pub fn plc_link(&self, model: &Model) -> Result<Link> {
        let c = &self.control_params.link;
        Ok(Link::new(
            self.ticks(model, "link.sensor_delay_s", c.sensor_delay_s)?,
            self.ticks(model, "link.command_delay_s", c.command_delay_s)?,
            self.ticks(model, "link.jitter_s", c.jitter_s)?,
            c.seed,
        ))
    }

    /// A time of `control.toml` in whole ticks, or an error naming the file and field.
    fn ticks(&self, model: &Model, field: &str, s: f64) -> Result<u64> {
        self.whole_ticks(s)
            .map_err(|reason| Error::invalid(&model.control_file, field, s, reason))
    }

    /// The plant side of the scenario on `backend` (the scenario's own, or the other for a
    /// cross-check): the simulation, the encoders, the operator, the faults, the twin's
    /// alarms and its watchdog, waiting for a controller.
    pub fn rig(&self, model: &Model, backend: Backend) -> Result<Rig> {
        let c = &self.control_params;
        let watchdog = self.ticks(model, "link.watchdog_s", c.link.watchdog_s)?;
        Ok(Rig::new(self.simulation(model, backend)?)
            .with_operator(self.operator.clone())
            .with_sensors(Sensors::from_params(&c.encoders))
            .with_faults(FaultPlayer::new(
                &self.faults,
                model.params.fluid.density_kg_m3,
            ))
            .with_plant_alarms(PlantAlarms::new(model.params.plant_alarms))
            .with_watchdog(watchdog))
    }

    /// The scenario ready to run on `backend`: its rig with its own controller.
    pub fn runner(&self, model: &Model, backend: Backend) -> Result<Runner> {
        let (controller, link) = self.controller(model)?;
        self.rig(model, backend)?.runner(controller, link)
    }
}
