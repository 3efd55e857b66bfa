//! A PLC over ADS in the controller's place: [`RemotePlc`] is a [`Controller`] like the
//! in-process PLC, at the same boundary. Each cycle it waits for the wall clock (the
//! simulation thread is paced to real time here), hands the sensor frame to the
//! communication thread and takes the newest commands it has read, without waiting for
//! the network.
//!
//! What is particular to the link (each raised once per onset, at the simulated time):
//! - **link lost** (the thread reports a failed request) or **no fresh command** for one
//!   exchange cycle plus the timeout: the PLC is [`Controller::silent`], alarm; the plant's
//!   valve guard ([`crate::runtime::valve_guard`]) then goes fail-safe;
//! - an effort **outside [−1, 1]**: clamped to it, warning;
//! - a frame whose PLC `sequence` is lower than one already taken on this connection:
//!   refused by the communication thread, which sees every frame read, warning.
//!
//! A NaN or infinite effort passes on (counted here): the plant's valve guard holds that
//! valve neutral and raises the alarm, as it does for any controller.
//!
//! With a layout whose slots move the vessel, each new frame's pose is offered to the
//! vessel's [`MotionFeed`], which holds it, checks it and differentiates it
//! ([`crate::sim::motion_feed`]); a refused pose is alarmed once per onset (`hil.motion`),
//! and its end too. On link loss no frame comes: the vessel rests at its last pose.

use std::sync::atomic::Ordering;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use hdrhistogram::Histogram;

use super::exchange::{histogram, Exchange, LinkEvent, LinkStats};
use super::layout::{Layout, Signal};
use crate::base::axis::{Axis, PerAxis};
use crate::base::error::Result;
use crate::control::{Alarm, CommandFrame, Controller, SensorFrame, Severity};
use crate::sim::motion_feed::{FeedStats, MotionFeed, Offer, DOF_NAMES};

const EFFORTS: [Signal; 3] = [
    Signal::Effort(Axis::Slew),
    Signal::Effort(Axis::Luff),
    Signal::Effort(Axis::Telescope),
];

/// What the simulation thread measured of its own pacing and of the PLC's commands.
#[derive(Debug, Clone)]
pub struct PacingStats {
    /// How late each controller cycle started after its wall-clock time, in µs.
    pub lateness_us: Histogram<u64>,
    /// Cycles that started more than one cycle late.
    pub missed_deadlines: u64,
    /// PLC frames applied.
    pub frames_applied: u64,
    /// Frames refused for a sequence lower than one applied.
    pub frames_out_of_order: u64,
    /// Frames applied with a NaN or infinite effort (the plant's valve guard holds that
    /// valve neutral).
    pub non_finite_commands: u64,
    /// Cycles with an effort clamped to [−1, 1].
    pub clamped_commands: u64,
    /// Cycles spent silent (the plant fail-safe) because the link was down or silent.
    pub neutral_cycles: u64,
    /// The longest time from the last command read to the cycle that went neutral, in µs.
    pub max_neutral_delay_us: u64,
}

/// The remote PLC.
pub struct RemotePlc {
    exchange: Exchange,
    layout: Layout,
    cycle: Duration,
    /// The bound after which silence means loss: one cycle plus the request timeout.
    stale_after: Duration,
    name: String,
    commands: CommandFrame,
    last_seq: u64,
    last_read_ns: u64,
    test_bit: f64,
    neutral: bool,
    /// The neutral state was alarmed (link lost or silent): its end is reported.
    neutral_alarmed: bool,
    /// Per effort: clamped (for its warning at the onset only).
    bad: PerAxis<bool>,
    /// Where the PLC's vessel poses go, if its layout sends them.
    vessel: Option<MotionFeed>,
    alarms: Vec<Alarm>,
    stats: PacingStats,
    /// Where the measurements go when the controller is dropped (at the run's end).
    report: Arc<Mutex<Option<HilReport>>>,
}

/// Both threads' measurements, once the run is over.
#[derive(Debug, Clone)]
pub struct HilReport {
    pub pacing: PacingStats,
    /// What became of the PLC's vessel poses, if it sent them.
    pub vessel: Option<FeedStats>,
    pub link: Option<LinkStats>,
}

impl RemotePlc {
    /// The controller, and where its measurements will be when the run has dropped it;
    /// `vessel`: where the PLC's vessel poses go, if its layout sends them.
    pub fn new(
        exchange: Exchange,
        layout: Layout,
        cycle: Duration,
        timeout: Duration,
        name: String,
        vessel: Option<MotionFeed>,
    ) -> (RemotePlc, Arc<Mutex<Option<HilReport>>>) {
        let report = Arc::new(Mutex::new(None));
        let plc = RemotePlc {
            exchange,
            layout,
            cycle,
            stale_after: cycle + timeout,
            name,
            commands: CommandFrame::default(),
            last_seq: 0,
            last_read_ns: 0,
            test_bit: 0.0,
            neutral: false,
            neutral_alarmed: false,
            bad: PerAxis::default(),
            vessel,
            alarms: Vec::new(),
            stats: PacingStats {
                lateness_us: histogram(),
                missed_deadlines: 0,
                frames_applied: 0,
                frames_out_of_order: 0,
                non_finite_commands: 0,
                clamped_commands: 0,
                neutral_cycles: 0,
                max_neutral_delay_us: 0,
            },
            report: report.clone(),
        };
        (plc, report)
    }

    fn alarm(&mut self, time_s: f64, severity: Severity, source: &'static str, message: String) {
        self.alarms
            .push(Alarm::new(time_s, severity, source, message));
    }

    /// Waits for the cycle's wall-clock time (the epoch is the first cycle's).
    fn pace(&mut self, time_s: f64) -> Instant {
        let epoch = *self
            .exchange
            .epoch
            .get_or_init(|| Instant::now() - Duration::from_secs_f64(time_s));
        let due = epoch + Duration::from_secs_f64(time_s);
        let now = Instant::now();
        if due > now {
            std::thread::sleep(due - now);
        }
        let late = Instant::now().saturating_duration_since(due);
        self.stats
            .lateness_us
            .saturating_record(late.as_micros() as u64);
        if late > self.cycle {
            self.stats.missed_deadlines += 1;
        }
        epoch
    }

    /// The alarms for what the communication thread reported.
    fn link_events(&mut self, time_s: f64) {
        while let Ok(e) = self.exchange.events.try_recv() {
            match e {
                LinkEvent::Lost { reason, .. } => {
                    self.neutral_alarmed = true;
                    self.alarm(
                        time_s,
                        Severity::Alarm,
                        "hil.link",
                        format!("PLC link lost ({reason}); reconnecting"),
                    )
                }
                LinkEvent::Restored { attempts, .. } => self.alarm(
                    time_s,
                    Severity::Info,
                    "hil.link",
                    format!("PLC link restored after {attempts} attempt(s); handles re-created"),
                ),
                LinkEvent::OutOfOrder { sequence, after } => {
                    self.stats.frames_out_of_order += 1;
                    self.alarm(
                        time_s,
                        Severity::Warning,
                        "hil.command",
                        format!("PLC frame with sequence {sequence} after {after}: refused"),
                    );
                }
            }
        }
    }

    /// Takes in the newest PLC frame, if it is new, by the rules in the module docs.
    fn take_commands(&mut self, time_s: f64) {
        let f = *self.exchange.from_plc.read();
        if f.seq <= self.last_seq {
            return;
        }
        self.last_seq = f.seq;
        self.last_read_ns = f.read_ns;
        let mut efforts = f.frame.efforts;
        for (k, a) in Axis::ALL.into_iter().enumerate() {
            let v = efforts[a];
            let was_clamped = self.bad[a];
            let name = EFFORTS[k].name();
            let nan = !v.is_finite();
            let clamped = !nan && v.abs() > 1.0;
            if nan {
                self.stats.non_finite_commands += 1;
            } else if clamped {
                efforts[a] = v.clamp(-1.0, 1.0);
                self.stats.clamped_commands += 1;
                if !was_clamped {
                    self.alarm(
                        time_s,
                        Severity::Warning,
                        "hil.command",
                        format!("{name} = {v} from the PLC: clamped to {}", efforts[a]),
                    );
                }
            }
            self.bad[a] = clamped;
        }
        self.commands = f.frame.commands(efforts);
        self.test_bit = f.frame.test_bit;
        self.stats.frames_applied += 1;
        self.take_vessel(time_s, f.frame.vessel);
    }

    /// Offers the frame's vessel pose to the feed, and alarms a refusal's onset and end.
    fn take_vessel(&mut self, time_s: f64, pose: [f64; 6]) {
        let Some(feed) = &self.vessel else {
            return;
        };
        let was_holding = feed.holding();
        let refused = match feed.offer(time_s, pose) {
            Offer::Taken | Offer::Repeated => None,
            Offer::NonFinite { dof, value } => Some(format!(
                "vessel {} = {value} from the PLC: the vessel holds its last good motion",
                DOF_NAMES[dof]
            )),
            Offer::Implausible { dof, step, bound } => Some(format!(
                "vessel {} stepped {step:.4} from the last good value, more than the {bound:.4} \
                 its largest plausible rate allows: the vessel holds its last good motion",
                DOF_NAMES[dof]
            )),
        };
        match refused {
            Some(message) if !was_holding => {
                self.alarm(time_s, Severity::Alarm, "hil.motion", message);
            }
            None if was_holding => {
                self.alarm(
                    time_s,
                    Severity::Info,
                    "hil.motion",
                    "the PLC's vessel motion is followed again".into(),
                );
            }
            _ => {}
        }
    }
}

impl Controller for RemotePlc {
    fn name(&self) -> &str {
        &self.name
    }

    fn cycle_s(&self) -> f64 {
        self.cycle.as_secs_f64()
    }

    fn cycle(&mut self, frame: &SensorFrame) -> Result<CommandFrame> {
        let t = frame.time_s;
        let epoch = self.pace(t);
        self.link_events(t);
        self.take_commands(t);
        // The sensor frame out, returning the test bit just taken in (the latency test's
        // path is the control data's: read, this cycle, the next write).
        let out = self.exchange.to_plc.input_buffer_mut();
        self.layout.encode(frame, self.test_bit, &mut out.buffers);
        out.echo = self.test_bit;
        out.time_s = t;
        self.exchange.publish();
        // The watchdog: a link down, no command yet, or none fresh within the bound (the
        // age counts from the epoch until the first read).
        let age = epoch
            .elapsed()
            .saturating_sub(Duration::from_nanos(self.last_read_ns));
        let up = self.exchange.up.load(Ordering::Relaxed);
        let stale = age > self.stale_after;
        let neutral = !up || self.last_seq == 0 || stale;
        if up && stale && !self.neutral_alarmed {
            self.neutral_alarmed = true;
            self.alarm(
                t,
                Severity::Alarm,
                "hil.link",
                format!(
                    "no command from the PLC for {:.1} ms (bound {:.1} ms); the plant goes fail-safe",
                    age.as_secs_f64() * 1e3,
                    self.stale_after.as_secs_f64() * 1e3
                ),
            );
        }
        if !neutral && self.neutral_alarmed {
            self.neutral_alarmed = false;
            self.alarm(t, Severity::Info, "hil.link", "PLC commands resumed".into());
        }
        if neutral && !self.neutral && self.last_seq > 0 {
            let delay = age.as_micros() as u64;
            self.stats.max_neutral_delay_us = self.stats.max_neutral_delay_us.max(delay);
        }
        self.neutral = neutral;
        if neutral {
            self.stats.neutral_cycles += 1;
        }
        Ok(self.commands)
    }

    fn silent(&self) -> bool {
        self.neutral
    }

    fn alarms(&mut self) -> Vec<Alarm> {
        std::mem::take(&mut self.alarms)
    }
}

impl Drop for RemotePlc {
    /// Ends the link (the handles released) and leaves both threads' measurements.
    fn drop(&mut self) {
        let link = self.exchange.finish();
        if let Ok(mut r) = self.report.lock() {
            *r = Some(HilReport {
                pacing: self.stats.clone(),
                vessel: self.vessel.as_ref().map(MotionFeed::stats),
                link,
            });
        }
    }
}
