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
//!   `vessel/{translation,rotation}` (m, deg); for a controlled run `control/{mode,tip_error,
//!   bumper,commands,parts_<axis>}` and `world/setpoint`;
//! - `alarms`: a text log, one entry per alarm at its simulated time, with its severity.
//!
//! One timeline, `sim_time`, in seconds. Plots (every step) and 3D frames (at the scenario's
//! rate) are buffered and sent as columns once per send period (10 s of sim time for a file, 1 s
//! for one paced at real time, 0.1 s with a live viewer), each send followed by a flush, so a killed run leaves a file
//! readable up to about one period before the kill. The static scene is flushed at once.

mod blueprint;
mod file_writer;
mod hil;
mod scene;
pub mod signals;
mod sink;
mod worker;

pub use blueprint::{send as send_blueprint, LIVE_WINDOW_S};
pub use file_writer::Compression;
pub use hil::log_hil;
pub use scene::{CHAIN, LUFF_CYLINDER};
pub use sink::{open, to_file, Live};

pub use rerun::RecordingStream;

use crate::base::error::{Error, Result};
use crate::control::{Alarm, CommandFrame, ModeEvent};
use crate::model::Model;
use crate::runtime::runner::{Flow, Sink};
use crate::sim::simulation::Outputs;

/// Name of the simulation-time timeline.
pub const TIMELINE: &str = "sim_time";
/// Send period for a file: a killed run loses at most about this much sim time. Each send
/// is one chunk per entity; at 1 s, rerun's per-chunk cost (its encoding, its index) came to
/// more than the data's, and more than the physics on the equivalent backend.
pub const FILE_SEND_PERIOD_S: f64 = 10.0;
/// Send period for a file written at real time (`--realtime`), where rerun's cost does not
/// matter and a kill loses about a second.
pub const PACED_SEND_PERIOD_S: f64 = 1.0;
/// Send period with a live viewer, short enough to look continuous.
pub const LIVE_SEND_PERIOD_S: f64 = 0.1;

fn rerun_error(e: impl std::fmt::Display) -> Error {
    Error::Domain(format!("recording: {e}"))
}

/// `rec.send_columns(path, [time], columns)` for a time column in order (a run's steps): the
/// same chunk, its row ids made as rerun makes them, without rerun's stable sort of the rows
/// by time (its comparison looks the timeline up in a map), which took 38 % of the encoding
/// thread's instructions on a recorded equivalent run.
fn send_in_order(
    rec: &RecordingStream,
    path: impl Into<rerun::EntityPath>,
    time: rerun::TimeColumn,
    columns: impl IntoIterator<Item = rerun::SerializedComponentColumn>,
) -> Result<()> {
    use rerun::log::{Chunk, ChunkComponents, ChunkId, RowId};
    debug_assert!(time.times_raw().is_sorted(), "a time column out of order");
    let id = ChunkId::new();
    let row_ids: Vec<RowId> =
        std::iter::successors(Some(RowId::from_tuid((*id).next())), |r| Some(r.next()))
            .take(time.num_rows())
            .collect();
    let timelines = std::iter::once((*time.timeline().name(), time)).collect();
    let components: ChunkComponents = columns.into_iter().collect();
    let chunk =
        Chunk::from_native_row_ids(id, path.into(), Some(true), &row_ids, timelines, components)
            .map_err(rerun_error)?;
    rec.send_chunk(chunk);
    Ok(())
}

/// One simulation's stream into a recording.
pub struct Recorder {
    rec: RecordingStream,
    root: String,
    scene: scene::SceneColumns,
    plots: Option<signals::PlotColumns>,
    send_period_s: f64,
    /// The tick at which the next batch is due (0: not yet known), and the period in ticks.
    next_send_tick: u64,
    send_period_ticks: u64,
    /// The stream also goes to a live viewer: losing it is reported, not fatal.
    live: bool,
    /// Started at the first `record`, after the static data is logged.
    worker: Option<worker::Worker>,
    /// The control system's last commands, for a controlled run ([`Recorder::with_control`]).
    control: Option<CommandFrame>,
    /// Alarms not yet sent.
    alarms: Vec<Alarm>,
    /// Which plots, at what rate.
    plot_options: signals::PlotOptions,
    /// The series' colours (a cross-check gives each backend its own family).
    palette: Option<&'static [[u8; 3]]>,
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
            next_send_tick: 0,
            send_period_ticks: 0,
            live: false,
            worker: None,
            control: None,
            alarms: Vec::new(),
            plot_options: signals::PlotOptions::full(),
            palette: None,
        })
    }

    /// Records the control system too: its mode, hover error, bumper force and setpoint,
    /// commands and their parts as plots, the hover setpoint in 3D.
    pub fn with_control(mut self) -> Recorder {
        self.control = Some(CommandFrame::default());
        self
    }

    /// Records only the plot groups and at the rate of `options` (the summary's peaks are
    /// the simulation's own, at every step, whatever the recording keeps).
    pub fn with_plots(mut self, options: signals::PlotOptions) -> Recorder {
        self.plot_options = options;
        self
    }

    /// Draws the series in the colours of `palette` (one per series of a group, cycled).
    pub fn with_palette(mut self, palette: &'static [[u8; 3]]) -> Recorder {
        self.palette = Some(palette);
        self
    }

    /// Marks the stream as also going to a live viewer: if the viewer goes away (closed by
    /// its user), the run goes on and the file, if any, stays complete; one line on stderr
    /// says so.
    pub fn with_live_viewer(mut self) -> Recorder {
        self.live = true;
        self
    }

    /// Records the state after a plant step: plots every step, the 3D scene at its rate.
    fn record(&mut self, s: &Outputs) -> Result<()> {
        if self.plots.is_none() {
            self.plots = Some(signals::PlotColumns::new(
                &self.rec,
                &self.root,
                s,
                self.control.as_ref(),
                &self.plot_options,
                self.palette,
            )?);
            self.worker = Some(worker::Worker::start(&self.rec, &self.root, self.live)?);
        }
        if let Some(p) = &mut self.plots {
            p.push(s, self.control.as_ref());
        }
        let setpoint = self
            .control
            .and_then(|c| c.status)
            .and_then(|st| st.setpoint_w);
        self.scene.push(s, setpoint);
        if self.next_send_tick == 0 {
            self.send_period_ticks = s.ticks(self.send_period_s);
            self.next_send_tick = self.send_period_ticks;
        }
        if s.tick >= self.next_send_tick {
            self.next_send_tick += self.send_period_ticks;
            self.submit()?;
        }
        Ok(())
    }

    fn submit(&mut self) -> Result<()> {
        let batch = worker::Batch {
            plots: self.plots.as_mut().map(|p| p.take()),
            scene: self.scene.take(),
            alarms: std::mem::take(&mut self.alarms),
        };
        match &mut self.worker {
            Some(w) => w.submit(batch),
            None => Ok(()),
        }
    }

    /// Sends what is buffered and waits until everything is written.
    fn flush_all(&mut self) -> Result<()> {
        if let Some(p) = &mut self.plots {
            p.close_interval();
        }
        self.submit()?;
        match &mut self.worker {
            Some(w) => w.finish(),
            None => Ok(()),
        }
    }

    /// The plot groups, in order (empty before the first record).
    pub fn groups(&self) -> &[signals::Group] {
        self.plots.as_ref().map_or(&[], |p| p.groups())
    }
}

/// A sink: the initial state, every plant step, and everything written at the end.
impl Sink for Recorder {
    fn start(&mut self, out: &Outputs) -> Result<()> {
        self.record(out)
    }

    fn observe_control(&mut self, commands: &CommandFrame, _: &[ModeEvent]) -> Result<()> {
        if let Some(c) = &mut self.control {
            *c = *commands;
        }
        Ok(())
    }

    fn observe_alarms(&mut self, alarms: &[Alarm]) -> Result<()> {
        self.alarms.extend_from_slice(alarms);
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        self.record(out)?;
        Ok(Flow::Continue)
    }

    fn finish(&mut self) -> Result<()> {
        self.flush_all()
    }
}
