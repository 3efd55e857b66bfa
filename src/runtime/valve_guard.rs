//! The plant's valve guard: every command frame on its way to the valve drivers passes it,
//! whoever wrote it (the in-process controller, a PLC over ADS, a scripted timeline or a
//! caller from outside), by two rules:
//!
//! - **stale**: no fresh frame within the watchdog's bound (the frame's age beyond the
//!   cycle and the link's delays), or a controller that says it has none (a PLC over ADS
//!   whose link is down or silent beyond its own bound, [`Controller::silent`]): fail-safe,
//!   valves neutral and brakes applied, until a fresh frame arrives;
//! - **not a number**: that valve neutral, with one alarm at the onset.
//!
//! What is particular to a link (a PLC's sequence order, clamping an overdriven effort)
//! stays with the link.
//!
//! [`Controller::silent`]: crate::control::Controller::silent

use crate::base::axis::PerAxis;
use crate::control::{Alarm, CommandFrame, Severity};

/// What the plant does when the commands stop: valves neutral, brakes applied (they are
/// spring-applied and released by the control system).
pub fn fail_safe() -> CommandFrame {
    CommandFrame {
        brakes: PerAxis::new(true, true, true),
        ..CommandFrame::default()
    }
}

/// The guard's state between ticks.
#[derive(Debug, Clone)]
pub struct ValveGuard {
    /// The oldest a frame may be, in ticks (None: no watchdog).
    bound_ticks: Option<u64>,
    /// Fail-safe now.
    tripped: bool,
    /// The commands the plant is under.
    applied: CommandFrame,
    /// The send tick of the frame in `applied` (None: the fail-safe's).
    applied_sent: Option<u64>,
    /// A valve command was not finite (for its alarm at the onset only).
    nan_seen: PerAxis<bool>,
}

/// A change of the guard's fail-safe state, for the twin's alarms.
#[derive(Debug, Clone, PartialEq)]
pub enum Watchdog {
    /// Tripped, and why.
    Tripped(String),
    /// Cleared: a fresh frame.
    Cleared,
}

/// The frame the guard is offered at one tick.
#[derive(Debug, Clone, Copy)]
pub struct Offered<'a> {
    /// The newest frame that arrived.
    pub frame: &'a CommandFrame,
    /// The tick it was sent at, and its age now, in ticks.
    pub sent_tick: u64,
    pub age_ticks: u64,
    /// The controller has no fresh frame (a remote PLC's verdict).
    pub silent: bool,
}

impl ValveGuard {
    /// A guard whose watchdog trips on frames older than `bound_ticks` (None: only a
    /// silent controller trips it).
    pub fn new(bound_ticks: Option<u64>) -> ValveGuard {
        ValveGuard {
            bound_ticks,
            tripped: false,
            applied: CommandFrame::default(),
            applied_sent: None,
            nan_seen: PerAxis::default(),
        }
    }

    /// The commands the plant steps under.
    pub fn applied(&self) -> &CommandFrame {
        &self.applied
    }

    /// Passes the frame `offered` (`clock` gives the time now and the tick's length, in s,
    /// for an alarm): the commands the plant steps under are then [`ValveGuard::applied`];
    /// a valve alarm goes to `alarms`, and a change of the fail-safe state is returned.
    #[inline(always)]
    pub fn pass(
        &mut self,
        offered: Offered,
        clock: impl Fn() -> (f64, f64),
        alarms: &mut Vec<Alarm>,
    ) -> Option<Watchdog> {
        let too_old = self.bound_ticks.is_some_and(|b| offered.age_ticks > b);
        let stale = too_old || offered.silent;
        // Nothing new: the same frame as last tick, the watchdog as it was.
        if stale == self.tripped && Some(offered.sent_tick) == self.applied_sent {
            return None;
        }
        let (time_s, tick_s) = clock();
        self.take(offered, stale, too_old, time_s, tick_s, alarms)
    }

    /// A new frame, or a new state: what [`ValveGuard::pass`] does past its fast path.
    fn take(
        &mut self,
        offered: Offered,
        stale: bool,
        too_old: bool,
        time_s: f64,
        tick_s: f64,
        alarms: &mut Vec<Alarm>,
    ) -> Option<Watchdog> {
        self.applied_sent = (!stale).then_some(offered.sent_tick);
        let change = (stale != self.tripped).then(|| {
            self.tripped = stale;
            if !stale {
                Watchdog::Cleared
            } else if too_old {
                Watchdog::Tripped(format!(
                    "no command frame for {:.0} ms: valves neutral, brakes applied",
                    offered.age_ticks as f64 * tick_s * 1e3
                ))
            } else {
                Watchdog::Tripped(
                    "the controller has no fresh commands: valves neutral, brakes applied".into(),
                )
            }
        });
        self.applied = if stale { fail_safe() } else { *offered.frame };
        // A valve driver does not pass what is not a number: that valve is held neutral.
        for (a, v) in self.applied.valves.iter_mut() {
            if !v.is_finite() {
                *v = 0.0;
                if !self.nan_seen[a] {
                    self.nan_seen[a] = true;
                    alarms.push(Alarm::new(
                        time_s,
                        Severity::Alarm,
                        "plant.valve",
                        format!("{} valve command not finite: held neutral", a.name()),
                    ));
                }
            } else {
                self.nan_seen[a] = false;
            }
        }
        change
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn offered(frame: &CommandFrame, sent_tick: u64, age_ticks: u64) -> Offered<'_> {
        Offered {
            frame,
            sent_tick,
            age_ticks,
            silent: false,
        }
    }

    #[test]
    fn a_frame_older_than_the_bound_goes_fail_safe_and_a_fresh_one_clears_it() {
        let mut g = ValveGuard::new(Some(10));
        let mut alarms = vec![];
        let mut f = CommandFrame::default();
        f.valves.luff = 0.5;
        assert_eq!(
            g.pass(offered(&f, 0, 10), || (0.0, 1e-3), &mut alarms),
            None
        );
        assert_eq!(g.applied().valves.luff, 0.5);
        let Some(Watchdog::Tripped(why)) = g.pass(offered(&f, 0, 11), || (0.0, 1e-3), &mut alarms)
        else {
            panic!("not tripped at 11 ticks")
        };
        assert!(why.contains("11 ms"), "{why}");
        assert_eq!(*g.applied(), fail_safe());
        assert_eq!(
            g.pass(offered(&f, 12, 0), || (0.0, 1e-3), &mut alarms),
            Some(Watchdog::Cleared)
        );
        assert_eq!(g.applied().valves.luff, 0.5);
        assert!(alarms.is_empty());
    }

    #[test]
    fn a_silent_controller_goes_fail_safe_without_a_watchdog() {
        let mut g = ValveGuard::new(None);
        let f = CommandFrame::default();
        let mut o = offered(&f, 0, 1_000_000);
        assert_eq!(g.pass(o, || (0.0, 1e-3), &mut vec![]), None);
        o.silent = true;
        assert!(matches!(
            g.pass(o, || (0.0, 1e-3), &mut vec![]),
            Some(Watchdog::Tripped(_))
        ));
        assert!(g.applied().brakes.slew && g.applied().valves.slew == 0.0);
    }

    #[test]
    fn a_nan_valve_is_held_neutral_with_one_alarm_at_its_onset() {
        let mut g = ValveGuard::new(None);
        let mut alarms = vec![];
        let mut f = CommandFrame::default();
        f.valves.slew = f64::NAN;
        f.valves.telescope = -0.25;
        for tick in 0..3 {
            g.pass(offered(&f, tick, 0), || (0.0, 1e-3), &mut alarms);
            assert_eq!(g.applied().valves.slew, 0.0);
            assert_eq!(g.applied().valves.telescope, -0.25);
        }
        assert_eq!(alarms.len(), 1);
        f.valves.slew = 0.1;
        g.pass(offered(&f, 3, 0), || (0.0, 1e-3), &mut alarms);
        f.valves.slew = f64::INFINITY;
        g.pass(offered(&f, 4, 0), || (0.0, 1e-3), &mut alarms);
        assert_eq!(alarms.len(), 2, "a new onset, a new alarm");
    }
}
