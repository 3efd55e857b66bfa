//! Where a recording goes: a `.rrd` file, a live viewer, or both.

use std::path::Path;

use rerun::external::re_uri::ProxyUri;
use rerun::sink::{LogSink, MultiSink};
use rerun::RecordingStream;

use crate::base::error::{Error, Result};

use super::blueprint;
use super::file_writer::{Compression, FileWriter};

/// Where a live copy of the stream goes.
#[derive(Debug, Clone)]
pub enum Live {
    /// Start a rerun viewer (the `rerun` on PATH) and stream to it.
    Spawn,
    /// Stream to a viewer already running at this URL (`rerun+http://host:port/proxy`).
    Connect(String),
}

/// The address of a reachable viewer for `live`: a spawned one, or the given one after
/// checking that something listens there (a missing peer is an error, not a silent retry loop).
fn live_uri(live: &Live) -> Result<ProxyUri> {
    match live {
        Live::Spawn => {
            let info = rerun::spawn(&rerun::SpawnOptions::default()).map_err(|e| {
                // rerun's message goes on with install advice over many lines: keep the
                // first, and give the advice in one line.
                let e = e.to_string();
                let first = e.lines().next().unwrap_or_default().trim();
                Error::argument(
                    "--spawn",
                    "rerun",
                    format!(
                        "cannot start a viewer: {first} (install it with `pip install rerun-sdk==0.36.3`)"
                    ),
                )
            })?;
            let url = format!("rerun+http://127.0.0.1:{}/proxy", info.port);
            url.parse::<ProxyUri>()
                .map_err(|e| Error::argument("--spawn", url, e.to_string()))
        }
        Live::Connect(url) => {
            let uri = url.parse::<ProxyUri>().map_err(|e| {
                Error::argument("--connect", url, format!("not a rerun proxy URL: {e}"))
            })?;
            let host = uri.origin.format_host();
            let addr = std::net::ToSocketAddrs::to_socket_addrs(&(
                host.trim_start_matches('[').trim_end_matches(']'),
                uri.origin.port,
            ))
            .ok()
            .and_then(|mut a| a.next())
            .ok_or_else(|| Error::argument("--connect", url, "cannot resolve the host"))?;
            std::net::TcpStream::connect_timeout(&addr, std::time::Duration::from_secs(2))
                .map_err(|e| Error::argument("--connect", url, format!("no viewer there: {e}")))?;
            Ok(uri)
        }
    }
}

/// A recording stream with the blueprint for `roots`, to the file `out` (encoded as
/// `compression` says), to a live viewer, or to both (each gets everything). At least one
/// of them must be given.
pub fn open(
    app: &'static str,
    out: Option<&Path>,
    compression: Compression,
    live: Option<&Live>,
    roots: &[&str],
) -> Result<RecordingStream> {
    let file_error = |path: &Path, e: &dyn std::fmt::Display| Error::Write {
        file: path.display().to_string(),
        source: std::io::Error::other(e.to_string()),
    };
    let uri = live.map(live_uri).transpose()?;
    let builder = rerun::RecordingStreamBuilder::new(app);
    let file = |path: &Path| -> Result<Box<dyn LogSink>> {
        let writer = FileWriter::create(path, compression).map_err(|e| file_error(path, &e))?;
        Ok(Box::new(writer))
    };
    let rec = match (out, uri) {
        (Some(path), None) => {
            let rec = builder.buffered().map_err(|e| file_error(path, &e))?;
            rec.set_sink(file(path)?);
            rec
        }
        (None, Some(uri)) => builder
            .connect_grpc_opts(uri.to_string())
            .map_err(|e| Error::argument("--connect", uri, e.to_string()))?,
        (Some(path), Some(uri)) => {
            let rec = builder.buffered().map_err(|e| file_error(path, &e))?;
            let both: Vec<Box<dyn LogSink>> =
                vec![file(path)?, Box::new(rerun::sink::GrpcSink::new(uri))];
            rec.set_sink(Box::new(MultiSink::new(both)));
            rec
        }
        (None, None) => {
            return Err(Error::Domain(
                "recording: neither a file nor a live viewer to record to".into(),
            ))
        }
    };
    rec.set_log_time_enabled(false);
    blueprint::send(&rec, app, roots, live.is_some())?;
    Ok(rec)
}

/// A recording stream to the `.rrd` file `out` (lz4), with the blueprint for `roots`.
pub fn to_file(app: &'static str, out: &Path, roots: &[&str]) -> Result<RecordingStream> {
    open(app, Some(out), Compression::Lz4, None, roots)
}
