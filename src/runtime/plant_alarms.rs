//! The twin's own alarms: what happens physically, seen from the plant's side (the
//! controller is not asked). Each condition is sampled every 10 ms, debounced (it must
//! hold for `on_delay_s` to raise and be gone for `off_delay_s` to clear), raised once, and
//! cleared with an info line; the watchdog's is raised at once. A circuit's own conditions
//! (relief, cavitation, over-pressure, end stop, valve, brake) are raised and cleared per
//! circuit, naming it; the contact, hover and watchdog once. Their word (one bit each, set
//! while any circuit has it, [`PlantAlarms::word`]) goes to a PLC over ADS.
//!
//! | bit | condition | source |
//! | --- | --- | --- |
//! | 0 | a cross-port relief valve passes flow | `plant.relief` |
//! | 1 | a node at the cavitation threshold | `plant.cavitation` |
//! | 2 | a node above the over-pressure limit | `plant.pressure` |
//! | 3 | an end stop loaded (joint or cylinder) | `plant.end_stop` |
//! | 4 | the bumper's load cell outside its band once bumper mode has settled, or the contact force above its maximum | `plant.contact` |
//! | 5 | the tip more than `hover_error_m` from the hover setpoint (AMC, bumper) | `plant.hover` |
//! | 6 | a valve command saturated | `plant.valve` |
//! | 7 | no command frame within the watchdog: valves neutral, brakes applied | `plant.watchdog` |
//! | 8 | a brake applied by the command that does not hold (a failed brake) | `plant.brake` |

use crate::base::axis::Axis;
use crate::control::{Alarm, CommandFrame, Mode, Severity};
use crate::sim::simulation::Outputs;

/// How often the conditions are looked at, in s: a tenth of the 0.1 s on-delay.
pub const SAMPLE_PERIOD_S: f64 = 0.01;

pub use crate::params::PlantAlarmParams;

/// The conditions, in bit order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Condition {
    Relief,
    Cavitation,
    OverPressure,
    EndStop,
    Contact,
    Hover,
    ValveSaturation,
    Watchdog,
    Brake,
}

impl Condition {
    pub const ALL: [Condition; 9] = [
        Condition::Relief,
        Condition::Cavitation,
        Condition::OverPressure,
        Condition::EndStop,
        Condition::Contact,
        Condition::Hover,
        Condition::ValveSaturation,
        Condition::Watchdog,
        Condition::Brake,
    ];

    pub fn source(self) -> &'static str {
        match self {
            Condition::Relief => "plant.relief",
            Condition::Cavitation => "plant.cavitation",
            Condition::OverPressure => "plant.pressure",
            Condition::EndStop => "plant.end_stop",
            Condition::Contact => "plant.contact",
            Condition::Hover => "plant.hover",
            Condition::ValveSaturation => "plant.valve",
            Condition::Watchdog => "plant.watchdog",
            Condition::Brake => "plant.brake",
        }
    }

    fn severity(self) -> Severity {
        match self {
            Condition::Relief | Condition::EndStop | Condition::ValveSaturation => {
                Severity::Warning
            }
            _ => Severity::Alarm,
        }
    }

    pub fn bit(self) -> u32 {
        1 << (self as u32)
    }
}

/// One debounced condition.
#[derive(Debug, Clone, Copy, Default)]
struct Latch {
    raised: bool,
    /// Since when the condition has differed from `raised`, in s.
    since_s: Option<f64>,
}

/// Where a condition holds: one latch per circuit (axis) for the circuit's own conditions,
/// one for the gangway's.
const SCOPES: usize = 3;

/// What holds now: per condition and scope.
type Holding = [[bool; SCOPES]; 9];

/// Watches the plant after each plant step.
#[derive(Debug, Clone)]
pub struct PlantAlarms {
    p: PlantAlarmParams,
    latches: [[Latch; SCOPES]; 9],
    /// The watchdog is the runner's ([`PlantAlarms::set_watchdog`]).
    watchdog: Option<String>,
    /// The watchdog changed since the last look: look now.
    watchdog_changed: bool,
    /// When the conditions are looked at next, in s.
    next_s: f64,
    /// Since when the controller has been in bumper mode, in s.
    bumper_since_s: Option<f64>,
}

impl Condition {
    /// Raised and cleared per circuit (the axis's own hydraulics, stops, valve and brake),
    /// or once for the gangway.
    pub fn per_circuit(self) -> bool {
        !matches!(
            self,
            Condition::Contact | Condition::Hover | Condition::Watchdog
        )
    }

    /// What a per-circuit condition's messages name: "luffing circuit", "slew relief valve".
    fn subject(self, a: Axis) -> String {
        match self {
            Condition::Relief => format!("{} relief valve", a.name()),
            Condition::Cavitation | Condition::OverPressure => format!("{} circuit", a.circuit()),
            Condition::EndStop => format!("{} end stop", a.name()),
            Condition::ValveSaturation => format!("{} valve", a.name()),
            Condition::Brake => format!("{} brake", a.name()),
            Condition::Contact | Condition::Hover | Condition::Watchdog => String::new(),
        }
    }
}

impl PlantAlarms {
    pub fn new(p: PlantAlarmParams) -> PlantAlarms {
        PlantAlarms {
            p,
            latches: [[Latch::default(); SCOPES]; 9],
            watchdog: None,
            watchdog_changed: false,
            next_s: 0.0,
            bumper_since_s: None,
        }
    }

    /// The runner's watchdog: tripped (with its message) or not.
    pub fn set_watchdog(&mut self, tripped: Option<String>) {
        self.watchdog = tripped;
        self.watchdog_changed = true;
    }

    /// The raised conditions as bits (a condition's bit is set while any circuit has it).
    pub fn word(&self) -> u32 {
        Condition::ALL
            .iter()
            .filter(|c| self.latches[**c as usize].iter().any(|l| l.raised))
            .fold(0, |w, c| w | c.bit())
    }

    /// What holds now, per condition and scope; and the message of `write` (a condition
    /// and scope), written only when asked: a held condition costs no formatting.
    fn conditions(
        &self,
        out: &Outputs,
        commands: &CommandFrame,
        write: Option<(Condition, usize)>,
    ) -> (Holding, Option<String>) {
        let p = &self.p;
        let mut now = [[false; SCOPES]; 9];
        let mut message = None;
        let mut hold = |c: Condition, scope: usize, text: &dyn Fn() -> String| {
            if !now[c as usize][scope] && write == Some((c, scope)) {
                message = Some(text());
            }
            now[c as usize][scope] = true;
        };
        let bar = |pa: f64| pa / 1e5;
        for a in Axis::ALL {
            // The snapshot's fields read here, by value: the rest is never made.
            let c = out.circuit(a);
            let (relief_open, void_m3) = (c.relief_open(p.relief_flow_m3_s), c.void_m3);
            let (low, high) = (c.lowest_pressure_pa, c.highest_pressure_pa);
            let end_stop_force = c.end_stop_force;
            let k = a.index();
            if relief_open {
                hold(Condition::Relief, k, &|| {
                    format!("{} relief valve open", a.name())
                });
            }
            if low <= p.cavitation_pa {
                hold(Condition::Cavitation, k, &|| {
                    let void_ml = void_m3 * 1e6;
                    format!(
                        "{} circuit cavitates: {:.2} bar, {void_ml:.1} ml of void",
                        a.circuit(),
                        bar(low)
                    )
                });
            }
            if high > p.over_pressure_pa {
                hold(Condition::OverPressure, k, &|| {
                    format!(
                        "{} circuit over-pressure: {:.0} bar > {:.0} bar",
                        a.circuit(),
                        bar(high),
                        bar(p.over_pressure_pa)
                    )
                });
            }
            if out.stop_loads[a] != 0.0 || end_stop_force != 0.0 {
                hold(Condition::EndStop, k, &|| {
                    format!("{} end stop hit", a.name())
                });
            }
            // The luffing has no brake: a command to it holds nothing.
            if a != Axis::Luff && commands.brakes[a] && !out.brakes_engaged[a] {
                hold(Condition::Brake, k, &|| {
                    format!("{} brake applied but not holding", a.name())
                });
            }
            if commands.valves[a].abs() >= 1.0 - 1e-9 {
                hold(Condition::ValveSaturation, k, &|| {
                    format!("{} valve saturated", a.name())
                });
            }
        }
        // The force's size for the structure's limit; the load cell's reading (what the
        // force loop holds) for the band.
        let force = out.contact.force_n.norm();
        let load_cell = out.contact.load_cell_force_n;
        let [lo, hi] = p.contact_band_n;
        if force > p.contact_max_n {
            hold(Condition::Contact, 0, &|| {
                format!("bumper force {force:.0} N above {:.0} N", p.contact_max_n)
            });
        } else if self
            .bumper_since_s
            .is_some_and(|since| out.time_s - since >= p.contact_settle_s)
            && !(lo..=hi).contains(&load_cell)
        {
            hold(Condition::Contact, 0, &|| {
                format!("bumper force {load_cell:.0} N outside [{lo:.0}, {hi:.0}] N")
            });
        }
        if let Some(e) = crate::runtime::hover::hover_error_m(out, commands) {
            if e > p.hover_error_m {
                hold(Condition::Hover, 0, &|| {
                    format!(
                        "hover error {:.0} mm beyond {:.0} mm",
                        e * 1e3,
                        p.hover_error_m * 1e3
                    )
                });
            }
        }
        if let Some(w) = &self.watchdog {
            hold(Condition::Watchdog, 0, &|| w.clone());
        }
        (now, message)
    }

    /// After a plant step: the alarms raised and cleared. The conditions are looked at
    /// every [`SAMPLE_PERIOD_S`] (a tenth of the debounce), the watchdog at once.
    pub fn observe(&mut self, out: &Outputs, commands: &CommandFrame, alarms: &mut Vec<Alarm>) {
        if out.time_s + 1e-12 < self.next_s && !self.watchdog_changed {
            return;
        }
        self.next_s = out.time_s + SAMPLE_PERIOD_S;
        self.watchdog_changed = false;
        let bumper = commands.status.is_some_and(|s| s.mode == Mode::Bumper);
        self.bumper_since_s = match (bumper, self.bumper_since_s) {
            (true, None) => Some(out.time_s),
            (true, since) => since,
            (false, _) => None,
        };
        let (now, _) = self.conditions(out, commands, None);
        let t = out.time_s;
        for c in Condition::ALL {
            let scopes = if c.per_circuit() { SCOPES } else { 1 };
            for (scope, &holds) in now[c as usize].iter().enumerate().take(scopes) {
                let latch = &mut self.latches[c as usize][scope];
                if holds == latch.raised {
                    latch.since_s = None;
                    continue;
                }
                let since = *latch.since_s.get_or_insert(t);
                // The watchdog acts at once; the others are debounced.
                let delay = match (c, holds) {
                    (Condition::Watchdog, _) => 0.0,
                    (_, true) => self.p.on_delay_s,
                    (_, false) => self.p.off_delay_s,
                };
                if t - since + 1e-12 < delay {
                    continue;
                }
                latch.raised = holds;
                latch.since_s = None;
                if holds {
                    let (_, message) = self.conditions(out, commands, Some((c, scope)));
                    let message = message.unwrap_or_default();
                    alarms.push(Alarm::new(t, c.severity(), c.source(), message));
                } else {
                    let message = if c.per_circuit() {
                        format!("{}: cleared", c.subject(Axis::ALL[scope]))
                    } else {
                        "cleared".into()
                    };
                    alarms.push(Alarm::new(t, Severity::Info, c.source(), message));
                }
            }
        }
    }
}
