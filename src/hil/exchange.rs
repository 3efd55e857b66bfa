//! The communication thread: it owns the ADS connection and trades frames with the
//! simulation thread through two triple buffers, so neither side ever waits for the other
//! and no frame is ever torn (the spec's section 2.3.3 used atomic floats for this).
//!
//! Its loop follows the simulation's controller cycles, which run on the wall clock from a
//! shared epoch: the simulation publishes cycle k's sensor frame and wakes this thread,
//! which writes it at once; half a cycle before cycle k + 1 (`READ_LEAD`) it reads the
//! PLC's commands, which cycle k + 1 applies. A PLC thus has about half a cycle to answer,
//! and the latency test's bit goes back in the very next write after the read that brought
//! it, however late the simulation thread woke (the spec's double peak came from reading
//! and writing out of step with the simulation thread, section 4.1.1).
//!
//! Any failed request (refused, broken pipe, timeout) drops the connection: a reply that
//! arrives after its timeout would leave the client one reply behind for good
//! (`../shared/notes/ads.md`). It then reconnects with a doubling backoff, and re-creates
//! its handles.

use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, OnceLock};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use ads::{AmsAddr, AmsNetId, Client, Source, Timeouts};
use hdrhistogram::Histogram;

use super::address::PlcAddress;
use super::layout::{Direction, Layout, PlcFrame};
use crate::base::error::{Error, Result};

/// How long before the next cycle the commands are read (fraction of the cycle): room for
/// a request that takes a third of a millisecond (pyads' server on this machine, paced).
const READ_LEAD: f64 = 0.5;
/// First and longest wait between reconnection attempts.
const BACKOFF_FIRST: Duration = Duration::from_millis(20);
const BACKOFF_MAX: Duration = Duration::from_secs(1);

/// How the link runs.
#[derive(Debug, Clone)]
pub struct LinkConfig {
    pub address: PlcAddress,
    pub layout: Layout,
    /// The exchange cycle (the controller's cycle).
    pub cycle: Duration,
    /// Each ADS request's timeout.
    pub timeout: Duration,
}

/// The twin → PLC side of one cycle.
#[derive(Debug, Clone, Default)]
pub struct OutFrame {
    /// One buffer per twin → PLC symbol.
    pub buffers: Vec<Vec<u8>>,
    /// The latency test echo it carries.
    pub echo: f64,
    /// The simulated time it was sampled at, in s.
    pub time_s: f64,
}

/// The PLC → twin side: what one read brought.
#[derive(Debug, Clone, Copy, Default)]
pub struct InFrame {
    pub frame: PlcFrame,
    /// Counts successful reads, across reconnections (0: none yet).
    pub seq: u64,
    /// When the read completed, in ns since the epoch.
    pub read_ns: u64,
}

/// What happened to the connection, for the alarms.
#[derive(Debug, Clone, PartialEq)]
pub enum LinkEvent {
    Lost {
        reason: String,
    },
    Restored {
        attempts: u32,
    },
    /// A frame whose PLC `sequence` is lower than one already taken: refused here, where
    /// every frame read is seen, so it never reaches the simulation however late it runs.
    OutOfOrder {
        sequence: f64,
        after: f64,
    },
}

/// The communication thread's measurements, handed back when it ends.
#[derive(Debug, Clone)]
pub struct LinkStats {
    /// Each exchange's round trips (its writes and its read), in µs.
    pub round_trip_us: Histogram<u64>,
    /// From the read that brought a new test bit to the write that carried its echo, in µs.
    pub echo_us: Histogram<u64>,
    pub exchanges: u64,
    pub toggles: u64,
    pub link_losses: u64,
    pub reconnects: u64,
    /// Reads that ended after the cycle they were meant for had started.
    pub overruns: u64,
    /// The last connection wrote the twin → PLC symbols in one ADS sum write (false: the
    /// PLC refused sums, one write per symbol).
    pub sum_write: bool,
}

pub(crate) fn histogram() -> Histogram<u64> {
    Histogram::new_with_bounds(1, 3_600_000_000, 3).expect("valid bounds")
}

/// A live connection: the client and its handles, per direction in layout order.
struct Connection {
    client: Client,
    target: AmsAddr,
    to_plc: Vec<u32>,
    from_plc: Vec<u32>,
    /// Writes all twin → PLC symbols in one ADS sum command (SUMUP_WRITE by handle).
    sum_write: bool,
}

impl Connection {
    /// Connects, checks every symbol against the layout and creates its handles. With more
    /// than one twin → PLC symbol it tries a sum write of them (zeros, before any run); a
    /// PLC that refuses it gets one write per symbol, on a fresh connection if the refusal
    /// broke this one.
    fn open(cfg: &LinkConfig, socket: SocketAddr) -> Result<Connection> {
        let mut c = Connection::open_plain(cfg, socket)?;
        if c.to_plc.len() < 2 {
            return Ok(c);
        }
        let zeros: Vec<Vec<u8>> = cfg
            .layout
            .symbols(Direction::ToPlc)
            .map(|s| vec![0u8; s.bytes()])
            .collect();
        c.sum_write = true;
        match c.write(&zeros) {
            Ok(()) => Ok(c),
            Err(ads::Error::Ads(..)) => {
                c.sum_write = false;
                Ok(c)
            }
            Err(_) => {
                drop(c);
                Connection::open_plain(cfg, socket)
            }
        }
    }

    fn open_plain(cfg: &LinkConfig, socket: SocketAddr) -> Result<Connection> {
        let peer = cfg.address.label();
        let client =
            Client::new(socket, Timeouts::new(cfg.timeout), Source::Auto).map_err(|e| {
                Error::Peer {
                    peer: peer.clone(),
                    message: format!("cannot connect: {e}"),
                }
            })?;
        let n = cfg.address.net_id;
        let target = AmsAddr::new(
            AmsNetId::new(n[0], n[1], n[2], n[3], n[4], n[5]),
            cfg.address.ams_port,
        );
        let mut c = Connection {
            client,
            target,
            to_plc: Vec::new(),
            from_plc: Vec::new(),
            sum_write: false,
        };
        for (i, s) in cfg.layout.symbols.iter().enumerate() {
            let dev = c.client.device(c.target);
            // The PLC answered the lookups of the symbols before this one: it is up and
            // routed, so silence here is most likely a symbol it lacks (a TwinCAT runtime
            // answers 0x710; some servers do not answer at all).
            let answered = &cfg.layout.symbols[..i];
            let symbol_error = |e: ads::Error| match e {
                ads::Error::Ads(_, _, 0x710) => Error::invalid(
                    &cfg.layout.file,
                    format!("symbol[{i}].name"),
                    &s.name,
                    format!("the {peer} has no such symbol (ADS error 0x710)"),
                ),
                ads::Error::Io(_, io)
                    if !answered.is_empty()
                        && matches!(
                            io.kind(),
                            std::io::ErrorKind::TimedOut | std::io::ErrorKind::WouldBlock
                        ) =>
                {
                    let names: Vec<String> =
                        answered.iter().map(|a| format!("`{}`", a.name)).collect();
                    Error::invalid(
                        &cfg.layout.file,
                        format!("symbol[{i}].name"),
                        &s.name,
                        format!(
                            "the {peer} answered the lookup of {} but not this one within \
                             {:.1} s: it most likely does not declare it (a TwinCAT PLC \
                             answers ADS error 0x710, symbol not found; this one did not \
                             answer)",
                            names.join(", "),
                            cfg.timeout.as_secs_f64()
                        ),
                    )
                }
                e => Error::Peer {
                    peer: peer.clone(),
                    message: format!("cannot look up `{}`: {e}", s.name),
                },
            };
            let mut info = [0u8; 512];
            let got = dev
                .write_read(
                    ads::index::GET_SYMINFO_BYNAME_EX,
                    0,
                    s.name.as_bytes(),
                    &mut info,
                )
                .map_err(symbol_error)?;
            let size = (got >= 16).then(|| u32::from_le_bytes(info[12..16].try_into().unwrap()));
            if size != Some(s.bytes() as u32) {
                return Err(Error::invalid(
                    &cfg.layout.file,
                    format!("symbol[{i}].length"),
                    s.length,
                    format!(
                        "`{}` is {} bytes on the {peer}; the layout's {} is {} bytes",
                        s.name,
                        size.map_or("?".into(), |b| b.to_string()),
                        s.plc_type(),
                        s.bytes()
                    ),
                ));
            }
            let mut h = [0u8; 4];
            dev.write_read_exact(
                ads::index::GET_SYMHANDLE_BYNAME,
                0,
                s.name.as_bytes(),
                &mut h,
            )
            .map_err(symbol_error)?;
            let h = u32::from_le_bytes(h);
            match s.direction {
                Direction::ToPlc => c.to_plc.push(h),
                Direction::FromPlc => c.from_plc.push(h),
            }
        }
        Ok(c)
    }

    fn write(&self, buffers: &[Vec<u8>]) -> std::result::Result<(), ads::Error> {
        let dev = self.client.device(self.target);
        if self.sum_write {
            let mut requests: Vec<ads::client::WriteRequest> = self
                .to_plc
                .iter()
                .zip(buffers)
                .map(|(h, b)| ads::client::WriteRequest::new(ads::index::RW_SYMVAL_BYHANDLE, *h, b))
                .collect();
            dev.write_multi(&mut requests)?;
            return requests.iter().try_for_each(|r| r.ensure());
        }
        for (h, b) in self.to_plc.iter().zip(buffers) {
            dev.write(ads::index::RW_SYMVAL_BYHANDLE, *h, b)?;
        }
        Ok(())
    }

    fn read(&self, buffers: &mut [Vec<u8>]) -> std::result::Result<(), ads::Error> {
        let dev = self.client.device(self.target);
        for (h, b) in self.from_plc.iter().zip(buffers.iter_mut()) {
            dev.read_exact(ads::index::RW_SYMVAL_BYHANDLE, *h, b)?;
        }
        Ok(())
    }

    /// Releases the handles (best effort: the PLC may be gone).
    fn close(self) {
        let dev = self.client.device(self.target);
        for h in self.to_plc.iter().chain(&self.from_plc) {
            let _ = dev.write(ads::index::RELEASE_SYMHANDLE, 0, &h.to_le_bytes());
        }
    }
}

/// The simulation thread's end of the link.
pub struct Exchange {
    pub to_plc: triple_buffer::Input<OutFrame>,
    pub from_plc: triple_buffer::Output<InFrame>,
    pub events: mpsc::Receiver<LinkEvent>,
    /// Whether the link is up now.
    pub up: Arc<AtomicBool>,
    /// The wall-clock instant of simulated time 0, set by the first controller cycle.
    pub epoch: Arc<OnceLock<Instant>>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<LinkStats>>,
}

impl Exchange {
    /// Connects (an unreachable PLC or a layout it does not match is an error here, before
    /// anything runs) and starts the communication thread.
    pub fn start(cfg: LinkConfig) -> Result<Exchange> {
        let socket = cfg.address.socket()?;
        let conn = Connection::open(&cfg, socket)?;
        let out = OutFrame {
            buffers: cfg
                .layout
                .symbols(Direction::ToPlc)
                .map(|s| vec![0u8; s.bytes()])
                .collect(),
            ..OutFrame::default()
        };
        let (to_plc, to_plc_rx) = triple_buffer::triple_buffer(&out);
        let (from_plc_tx, from_plc) = triple_buffer::triple_buffer(&InFrame::default());
        let (events_tx, events) = mpsc::channel();
        let up = Arc::new(AtomicBool::new(true));
        let epoch = Arc::new(OnceLock::new());
        let stop = Arc::new(AtomicBool::new(false));
        let mut comm = Comm {
            cfg,
            socket,
            conn: Some(conn),
            rx: to_plc_rx,
            tx: from_plc_tx,
            events: events_tx,
            up: up.clone(),
            epoch: epoch.clone(),
            stop: stop.clone(),
        };
        let thread = std::thread::Builder::new()
            .name("gangway-ads".into())
            .spawn(move || comm.run())
            .map_err(|e| Error::Domain(format!("hil: cannot start the ADS thread: {e}")))?;
        Ok(Exchange {
            to_plc,
            from_plc,
            events,
            up,
            epoch,
            stop,
            thread: Some(thread),
        })
    }

    /// Publishes the sensor frame being written in [`Exchange::to_plc`] and wakes the
    /// communication thread to send it.
    pub fn publish(&mut self) {
        self.to_plc.publish();
        if let Some(t) = &self.thread {
            t.thread().unpark();
        }
    }

    /// Stops the thread (closing the connection) and returns its measurements.
    pub fn finish(&mut self) -> Option<LinkStats> {
        self.stop.store(true, Ordering::Relaxed);
        let t = self.thread.take()?;
        t.thread().unpark();
        t.join().ok()
    }
}

impl Drop for Exchange {
    fn drop(&mut self) {
        self.finish();
    }
}

/// The communication thread's state.
struct Comm {
    cfg: LinkConfig,
    socket: SocketAddr,
    conn: Option<Connection>,
    rx: triple_buffer::Output<OutFrame>,
    tx: triple_buffer::Input<InFrame>,
    events: mpsc::Sender<LinkEvent>,
    up: Arc<AtomicBool>,
    epoch: Arc<OnceLock<Instant>>,
    stop: Arc<AtomicBool>,
}

fn nanos_since(epoch: Instant, t: Instant) -> u64 {
    t.saturating_duration_since(epoch).as_nanos() as u64
}

/// Sleeps until `t`, waking at least every 10 ms to look at `stop`.
fn sleep_until(t: Instant, stop: &AtomicBool) {
    loop {
        let now = Instant::now();
        if now >= t || stop.load(Ordering::Relaxed) {
            return;
        }
        std::thread::sleep((t - now).min(Duration::from_millis(10)));
    }
}

impl Comm {
    fn run(&mut self) -> LinkStats {
        let mut stats = LinkStats {
            round_trip_us: histogram(),
            echo_us: histogram(),
            exchanges: 0,
            toggles: 0,
            link_losses: 0,
            reconnects: 0,
            overruns: 0,
            sum_write: self.conn.as_ref().is_some_and(|c| c.sum_write),
        };
        let cycle = self.cfg.cycle;
        let mut read_buffers: Vec<Vec<u8>> = self
            .cfg
            .layout
            .symbols(Direction::FromPlc)
            .map(|s| vec![0u8; s.bytes()])
            .collect();
        // The simulation's first cycle sets the epoch; until then, nothing to exchange.
        let epoch = loop {
            if let Some(e) = self.epoch.get() {
                break *e;
            }
            if self.stop.load(Ordering::Relaxed) {
                return self.close(stats);
            }
            std::thread::sleep(Duration::from_micros(200));
        };
        let mut seq = 0u64;
        let mut last_bit: Option<f64> = None;
        // The highest PLC sequence taken on this connection (a restarted PLC counts anew).
        let mut last_sequence: Option<f64> = None;
        // (the test bit, when the read that brought it ended)
        let mut pending_echo: Option<(f64, Instant)> = None;
        while !self.stop.load(Ordering::Relaxed) {
            if self.conn.is_none() {
                self.reconnect(&mut stats);
                pending_echo = None;
                last_sequence = None;
                continue;
            }
            // Wait for the simulation's next sensor frame (it wakes this thread), or a
            // cycle at most, so that a stalled simulation still keeps the link alive.
            let deadline = Instant::now() + cycle;
            while !self.rx.updated() && !self.stop.load(Ordering::Relaxed) {
                let now = Instant::now();
                if now >= deadline {
                    break;
                }
                std::thread::park_timeout(deadline - now);
            }
            let out = self.rx.read();
            let (echo, frame_s) = (out.echo, out.time_s);
            let t0 = Instant::now();
            let written = self.conn.as_ref().expect("connected").write(&out.buffers);
            let t1 = Instant::now();
            if let Err(e) = written {
                self.lost(&mut stats, format!("write failed: {e}"));
                continue;
            }
            if let Some((bit, read_at)) = pending_echo {
                if echo == bit {
                    stats
                        .echo_us
                        .saturating_record((t1 - read_at).as_micros() as u64);
                    pending_echo = None;
                }
            }
            // Read the commands just before the frame's next cycle.
            let next_cycle = epoch + Duration::from_secs_f64(frame_s) + cycle;
            sleep_until(next_cycle - cycle.mul_f64(READ_LEAD), &self.stop);
            let t2 = Instant::now();
            let read = self
                .conn
                .as_ref()
                .expect("connected")
                .read(&mut read_buffers);
            let t3 = Instant::now();
            if let Err(e) = read {
                self.lost(&mut stats, format!("read failed: {e}"));
                continue;
            }
            if t3 > next_cycle {
                stats.overruns += 1;
            }
            let frame = self.cfg.layout.decode(&read_buffers);
            match (frame.sequence, last_sequence) {
                (Some(s), Some(last)) if s < last => {
                    let _ = self.events.send(LinkEvent::OutOfOrder {
                        sequence: s,
                        after: last,
                    });
                }
                _ => {
                    last_sequence = frame.sequence.or(last_sequence);
                    seq += 1;
                    self.tx.write(InFrame {
                        frame,
                        seq,
                        read_ns: nanos_since(epoch, t3),
                    });
                }
            }
            if last_bit.is_some_and(|b| b != frame.test_bit) {
                stats.toggles += 1;
                pending_echo = Some((frame.test_bit, t3));
            }
            last_bit = Some(frame.test_bit);
            stats
                .round_trip_us
                .saturating_record(((t1 - t0) + (t3 - t2)).as_micros() as u64);
            stats.exchanges += 1;
        }
        self.close(stats)
    }

    fn close(&mut self, stats: LinkStats) -> LinkStats {
        if let Some(c) = self.conn.take() {
            c.close();
        }
        stats
    }

    fn lost(&mut self, stats: &mut LinkStats, reason: String) {
        // Dropped, not closed: after a failure the client may be out of step.
        self.conn = None;
        self.up.store(false, Ordering::Relaxed);
        stats.link_losses += 1;
        let _ = self.events.send(LinkEvent::Lost { reason });
    }

    /// Tries again with a doubling backoff until connected or stopped.
    fn reconnect(&mut self, stats: &mut LinkStats) {
        let mut wait = BACKOFF_FIRST;
        let mut attempts = 0u32;
        while !self.stop.load(Ordering::Relaxed) {
            sleep_until(Instant::now() + wait, &self.stop);
            if self.stop.load(Ordering::Relaxed) {
                return;
            }
            attempts += 1;
            if let Ok(c) = Connection::open(&self.cfg, self.socket) {
                stats.sum_write = c.sum_write;
                self.conn = Some(c);
                self.up.store(true, Ordering::Relaxed);
                stats.reconnects += 1;
                let _ = self.events.send(LinkEvent::Restored { attempts });
                return;
            }
            wait = (wait * 2).min(BACKOFF_MAX);
        }
    }
}
