//! Streams a simulation to a rerun recording: the 3D scene (vessel, tower, king, boom and
//! telescope with their meshes and parent-relative transforms, the luff cylinder, the
//! turbine, the tip trail and the contact force) and every signal as a plot.
//!
//! Entity tree (under an optional root such as `multibody/`):
//! - `world/vessel/tower/king/boom/telescope` (meshes under `…/mesh`),
//!   `world/vessel/luff_cylinder`, `world/turbine`, `world/tip_trail`, `world/contact_force`;
//! - plot groups, one entity each with one series per instance (see [`signals`]):
//!   `pressures/<circuit>` (bar), `valves/<circuit>`, `flows/<circuit>` (l/min),
//!   `joints/{angles,rates,telescope}`, `forces/{slew,luff,telescope,contact}` (kN, kN·m),
//!   `vessel/{translation,rotation}` (m, deg).
//!
//! One timeline, `sim_time`, in seconds. Plots (every step) and 3D frames (at the scenario's
//! rate) are buffered and sent as columns once per send period (1 s of sim time for a file,
//! 0.1 s with a live viewer), each send followed by a flush, so a killed run leaves a file
//! readable up to about a second before the kill. The static scene is flushed at once.

mod blueprint;
mod scene;
pub mod signals;
mod sink;

pub use blueprint::blueprint;
pub use scene::{CHAIN, LUFF_CYLINDER};
pub use sink::{open, to_file, Live};

use rerun::RecordingStream;

use crate::error::{Error, Result};
use crate::model::Model;
use crate::simulation::Simulation;

/// Name of the simulation-time timeline.
pub const TIMELINE: &str = "sim_time";
/// Send period for a file: a killed run loses at most about this much sim time.
pub const FILE_SEND_PERIOD_S: f64 = 1.0;
/// Send period with a live viewer, short enough to look continuous.
pub const LIVE_SEND_PERIOD_S: f64 = 0.1;

fn rerun_error(e: impl std::fmt::Display) -> Error {
    Error::Domain(format!("recording: {e}"))
}

/// One simulation's stream into a recording.
pub struct Recorder {
    rec: RecordingStream,
    root: String,
    scene: scene::SceneColumns,
    plots: Option<signals::PlotColumns>,
    send_period_s: f64,
    next_send_s: f64,
}

impl Recorder {
    /// A recorder writing into `rec` under `root` ("" or e.g. "multibody/"), 3D frames at
    /// `transforms_hz`, sending every `send_period_s` of sim time. Logs the static scene.
    pub fn new(
        rec: RecordingStream,
        model: &Model,
        root: &str,
        transforms_hz: f64,
        send_period_s: f64,
    ) -> Result<Recorder> {
        Ok(Recorder {
            scene: scene::SceneColumns::new(&rec, model, root, transforms_hz)?,
            rec,
            root: root.to_string(),
            plots: None,
            send_period_s,
            next_send_s: send_period_s,
        })
    }

    /// Records the state after a step: plots every step, the 3D scene at its rate.
    pub fn record(&mut self, s: &Simulation) -> Result<()> {
        let plots = match &mut self.plots {
            Some(p) => p,
            None => self
                .plots
                .insert(signals::PlotColumns::new(&self.rec, &self.root, s)?),
        };
        plots.push(s);
        self.scene.push(s);
        if s.time_s + 1e-12 >= self.next_send_s {
            self.next_send_s += self.send_period_s;
            self.send()?;
            self.rec.flush_async().map_err(rerun_error)?;
        }
        Ok(())
    }

    fn send(&mut self) -> Result<()> {
        if let Some(p) = &mut self.plots {
            p.send(&self.rec)?;
        }
        self.scene.send(&self.rec)
    }

    /// Sends what is buffered and waits until it is written.
    pub fn finish(&mut self) -> Result<()> {
        self.send()?;
        self.rec.flush_blocking().map_err(rerun_error)
    }

    /// The plot groups, in order (empty before the first `record`).
    pub fn groups(&self) -> &[signals::Group] {
        self.plots.as_ref().map_or(&[], |p| p.groups())
    }
}
