//! The scenario's own controller with a residual added to its valve efforts: the
//! Gymnasium environment's residual mode. With a zero residual it is the controller itself,
//! bit for bit.

use std::sync::{Arc, Mutex};

use gangway::control::{Alarm, CommandFrame, Controller, ModeEvent, SensorFrame};
use gangway::{Axis, PerAxis};

/// The residual the caller sets between cycles, shared with the controller in the runner.
pub type Shared = Arc<Mutex<PerAxis<f64>>>;

pub struct Residual {
    pub inner: Box<dyn Controller>,
    pub residual: Shared,
}

impl Controller for Residual {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn cycle_s(&self) -> f64 {
        self.inner.cycle_s()
    }

    fn cycle(&mut self, frame: &SensorFrame) -> gangway::Result<CommandFrame> {
        let mut commands = self.inner.cycle(frame)?;
        let r = *self.residual.lock().unwrap_or_else(|e| e.into_inner());
        for a in Axis::ALL {
            if r[a] != 0.0 {
                commands.valves[a] = (commands.valves[a] + r[a]).clamp(-1.0, 1.0);
            }
        }
        Ok(commands)
    }

    fn events(&mut self) -> Vec<ModeEvent> {
        self.inner.events()
    }

    fn alarms(&mut self) -> Vec<Alarm> {
        self.inner.alarms()
    }

    fn silent(&self) -> bool {
        self.inner.silent()
    }
}
