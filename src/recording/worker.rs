//! The thread that turns buffered batches into rerun chunks and sends them, so a simulation
//! step never waits for arrow encoding: the simulating thread only copies values into
//! buffers and hands each batch over.

use std::sync::mpsc;
use std::thread::JoinHandle;

use rerun::RecordingStream;

use crate::base::error::{Error, Result};

use crate::control::Alarm;

use super::scene::SceneBatch;
use super::signals::PlotBatch;
use super::{rerun_error, TIMELINE};

/// One send period's data.
pub struct Batch {
    pub plots: Option<PlotBatch>,
    pub scene: SceneBatch,
    /// Alarms raised in the period, for the text log at `<root>alarms`.
    pub alarms: Vec<Alarm>,
}

/// The sending thread; its first error ends it and is returned by [`Worker::finish`].
pub struct Worker {
    tx: Option<mpsc::Sender<Batch>>,
    handle: Option<JoinHandle<Result<()>>>,
}

/// Flush results: with a live viewer, its loss is reported once and tolerated.
struct Flusher {
    live: bool,
    live_lost: bool,
}

impl Flusher {
    fn check(&mut self, r: std::result::Result<(), impl std::fmt::Display>) -> Result<()> {
        match r {
            Ok(()) => Ok(()),
            Err(e) if self.live => {
                if !self.live_lost {
                    self.live_lost = true;
                    eprintln!("warning: live viewer lost ({e}); the run and its file go on");
                }
                Ok(())
            }
            Err(e) => Err(rerun_error(e)),
        }
    }
}

impl Worker {
    /// Starts the thread on a clone of `rec`. `live`: the stream also goes to a viewer.
    pub fn start(rec: &RecordingStream, root: &str, live: bool) -> Result<Worker> {
        let rec = rec.clone();
        let alarms_path = format!("{root}alarms");
        let (tx, rx) = mpsc::channel::<Batch>();
        let handle = std::thread::Builder::new()
            .name("gangway-recording".into())
            .spawn(move || {
                let mut flusher = Flusher {
                    live,
                    live_lost: false,
                };
                // The static scene and the series names are on disk before the first batch.
                flusher.check(rec.flush_blocking())?;
                for batch in rx {
                    if let Some(p) = &batch.plots {
                        p.send(&rec)?;
                    }
                    batch.scene.send(&rec)?;
                    for a in &batch.alarms {
                        rec.set_duration_secs(TIMELINE, a.time_s);
                        rec.log(
                            alarms_path.as_str(),
                            &rerun::TextLog::new(a.line()).with_level(a.severity.level()),
                        )
                        .map_err(rerun_error)?;
                    }
                    // Each batch reaches the file about at once: a kill loses at most one.
                    flusher.check(rec.flush_async())?;
                }
                flusher.check(rec.flush_blocking())
            })
            .map_err(|e| Error::Domain(format!("recording: cannot start its thread: {e}")))?;
        Ok(Worker {
            tx: Some(tx),
            handle: Some(handle),
        })
    }

    /// Hands a batch over; if the thread has stopped on an error, returns that error.
    pub fn submit(&mut self, batch: Batch) -> Result<()> {
        let sent = self.tx.as_ref().is_some_and(|tx| tx.send(batch).is_ok());
        if sent {
            Ok(())
        } else {
            self.finish()
        }
    }

    /// Waits until everything handed over is sent and written; the thread's first error.
    pub fn finish(&mut self) -> Result<()> {
        self.tx = None;
        match self.handle.take() {
            Some(h) => h
                .join()
                .unwrap_or_else(|_| Err(Error::Domain("recording: its thread panicked".into()))),
            None => Ok(()),
        }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        // A recorder dropped without `finish` (an error elsewhere) still completes its file.
        let _ = self.finish();
    }
}
