//! The `.rrd` file's writer: rerun's encoder on a thread of its own, as rerun's `FileSink`,
//! but with the compression chosen ([`Compression`]) and its first error kept and returned
//! by the next flush rather than only logged.
//!
//! rerun's own file sink always compresses with lz4. On the equivalent backend lz4 alone
//! took more CPU than the simulation (18.7 % of a recorded 300 s `severe-waves` run's
//! samples against 42 % for the simulating thread, the rest of the writer and our encoding
//! thread 39 %), so on two cores the run went at the compressor's speed.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use rerun::external::re_build_info::CrateVersion;
use rerun::external::re_log_encoding::{self, Encoder, EncodingOptions, Serializer};
use rerun::log::LogMsg;
use rerun::sink::{LogSink, SinkFlushError};

use crate::sim::plant::Backend;

/// How a `.rrd` file is encoded. Either is read by every rerun tool; the values are the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compression {
    /// lz4, as rerun's own file sink: about half the size (74 MB against 136 MB for the main
    /// job), at about 0.5 s of CPU per 100 MB written.
    Lz4,
    /// Uncompressed: the writer keeps pace with the fastest run.
    Off,
}

impl Compression {
    /// The default for an unpaced run on `backend`: lz4 where the writer keeps pace with the
    /// simulation anyway (the multibody's recording adds 5–10 % with or without it), none
    /// where it would not (on the equivalent backend lz4 alone costs more than the physics).
    pub fn default_for(backend: Backend) -> Compression {
        match backend {
            Backend::Multibody => Compression::Lz4,
            Backend::Equivalent => Compression::Off,
        }
    }

    fn options(self) -> EncodingOptions {
        EncodingOptions {
            compression: match self {
                Compression::Lz4 => re_log_encoding::Compression::LZ4,
                Compression::Off => re_log_encoding::Compression::Off,
            },
            serializer: Serializer::Protobuf,
        }
    }
}

enum Command {
    Send(Box<LogMsg>),
    Flush(mpsc::SyncSender<Result<(), String>>),
}

/// A log sink that encodes into one file on a thread of its own.
pub struct FileWriter {
    /// Taken (closed) on drop, which ends the writer after its footer.
    tx: Option<mpsc::SyncSender<Command>>,
    handle: Option<std::thread::JoinHandle<()>>,
    path: PathBuf,
}

/// The writer's loop: encode and write each message, answer flushes with the first error.
/// The stream's footer is written when the channel closes.
fn write_all<W: std::io::Write>(mut encoder: Encoder<W>, rx: mpsc::Receiver<Command>) {
    let mut failed: Option<String> = None;
    for cmd in rx {
        match cmd {
            Command::Send(msg) => {
                if failed.is_none() {
                    failed = encoder.append(&msg).err().map(|e| e.to_string());
                }
            }
            Command::Flush(done) => {
                if failed.is_none() {
                    failed = encoder.flush_blocking().err().map(|e| e.to_string());
                }
                let _ = done.send(failed.clone().map_or(Ok(()), Err));
            }
        }
    }
    if failed.is_none() {
        let _ = encoder.finish();
    }
}

impl FileWriter {
    /// Creates `path` and starts its writer.
    pub fn create(path: &Path, compression: Compression) -> std::io::Result<FileWriter> {
        // Unbuffered, as rerun's: each message (a send period's chunk of one entity) is one
        // large write, and on disk when the next is encoded.
        let file = std::fs::File::create(path)?;
        let encoder = Encoder::new_eager(CrateVersion::LOCAL, compression.options(), file)
            .map_err(std::io::Error::other)?;
        let (tx, rx) = mpsc::sync_channel::<Command>(1024);
        let handle = std::thread::Builder::new()
            .name("gangway-file".into())
            .spawn(move || write_all(encoder, rx))?;
        Ok(FileWriter {
            tx: Some(tx),
            handle: Some(handle),
            path: path.to_path_buf(),
        })
    }

    fn stopped(&self) -> SinkFlushError {
        SinkFlushError::failed(format!("{}: its writer has stopped", self.path.display()))
    }
}

impl LogSink for FileWriter {
    fn send(&self, msg: LogMsg) {
        if let Some(tx) = &self.tx {
            let _ = tx.send(Command::Send(Box::new(msg)));
        }
    }

    fn flush_blocking(&self, timeout: Duration) -> Result<(), SinkFlushError> {
        let (done_tx, done_rx) = mpsc::sync_channel(1);
        let sent = self
            .tx
            .as_ref()
            .is_some_and(|tx| tx.send(Command::Flush(done_tx)).is_ok());
        if !sent {
            return Err(self.stopped());
        }
        match done_rx.recv_timeout(timeout) {
            Ok(Ok(())) => Ok(()),
            Ok(Err(e)) => Err(SinkFlushError::failed(format!(
                "{}: {e}",
                self.path.display()
            ))),
            Err(mpsc::RecvTimeoutError::Timeout) => Err(SinkFlushError::Timeout),
            Err(mpsc::RecvTimeoutError::Disconnected) => Err(self.stopped()),
        }
    }

    fn defers_finalization_to_shutdown(&self) -> bool {
        true
    }
}

impl Drop for FileWriter {
    fn drop(&mut self) {
        // Closing the channel ends the writer after its footer; wait for that.
        self.tx = None;
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}
