//! What the control system checks of its inputs each cycle, on the sensor frame alone: the
//! link (a frame whose time stamp does not advance), each channel's plausibility (NaN, a
//! rate out of range, a motion reference unit whose positions disagree with its own
//! integrated rates: frozen, drifting), and the supply pressure. The following error of
//! the axes is checked in the hover loop ([`super::Plc`]).

use super::channel::{Channel, Instrument};
use super::SensorFrame;
use crate::params::SupervisionParams;

/// What one cycle's check found.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Findings {
    /// For how long the frames have not advanced, in s (0: a fresh frame).
    pub stale_s: f64,
    /// Channels that are not plausible now, and why.
    pub implausible: Vec<(Channel, String)>,
    /// The supply has been below its limit for `supply_low_s`.
    pub supply_low: bool,
}

/// The supervisor's memory.
#[derive(Debug, Clone)]
pub struct Supervisor {
    p: SupervisionParams,
    /// The last frame's time stamp, in s.
    last_time_s: Option<f64>,
    /// The last frame's channels, in the order of `Channel::ALL`.
    last_values: [f64; 23],
    stale_since_s: Option<f64>,
    /// Per motion-reference DOF: Σ (Δpose − rate·Δt), forgotten over the window.
    consistency: [f64; 6],
    supply_low_since_s: Option<f64>,
    /// Each channel's largest plausible rate, SI per s, in the order of `Channel::ALL`.
    rate_limits: [f64; 23],
    /// Channels found implausible, kept until they have been plausible for a window.
    bad_until_s: std::collections::BTreeMap<Channel, (f64, String)>,
}

/// A channel's largest plausible rate, SI per s.
fn rate_limit(p: &SupervisionParams, ch: Channel) -> f64 {
    match ch.instrument() {
        Instrument::Encoder(a) => p.encoder_rate_limit[a.index()],
        Instrument::Pressure => p.pressure_rate_limit_pa_s,
        Instrument::Force => f64::INFINITY,
        Instrument::MotionReference => match ch as usize - Channel::SurgeM as usize {
            0..=2 => p.mru_rate_limit_m_s,
            3..=5 => p.mru_angle_rate_limit_rad_s,
            // Rates of rates: accelerations, 10 g or 10 rad/s².
            6..=8 => 100.0,
            _ => 10.0,
        },
    }
}

impl Supervisor {
    pub fn new(p: SupervisionParams) -> Supervisor {
        Supervisor {
            rate_limits: Channel::ALL.map(|c| rate_limit(&p, c)),
            p,
            last_time_s: None,
            last_values: [0.0; 23],
            stale_since_s: None,
            consistency: [0.0; 6],
            supply_low_since_s: None,
            bad_until_s: Default::default(),
        }
    }

    /// Checks frame `f` at PLC time `t`.
    pub fn check(&mut self, t: f64, f: &SensorFrame) -> Findings {
        let mut found = Findings::default();
        let Some(last_time_s) = self.last_time_s else {
            self.last_time_s = Some(f.time_s);
            self.last_values = Channel::values(f);
            return found;
        };
        // Link: the same sample again (or an older one).
        if f.time_s <= last_time_s {
            let since = *self.stale_since_s.get_or_insert(t);
            found.stale_s = t - since;
            found.implausible = self.current(t);
            return found;
        }
        self.stale_since_s = None;
        let dt = if f.time_s.is_finite() {
            f.time_s - last_time_s
        } else {
            0.0
        };
        let p = &self.p;
        let (now, before) = (Channel::values(f), self.last_values);
        // One pass without branches finds whether any channel is suspect (it vectorises);
        // only then are the channels gone through one by one for their reasons.
        let mut suspect = false;
        for k in 0..now.len() {
            let (v, v0) = (now[k], before[k]);
            suspect |= !v.is_finite()
                | ((dt > 0.0) & v0.is_finite() & ((v - v0).abs() > self.rate_limits[k] * dt));
        }
        for (k, ch) in Channel::ALL.into_iter().enumerate().filter(|_| suspect) {
            let (v, v0) = (now[k], before[k]);
            let bad = !v.is_finite()
                || (dt > 0.0 && v0.is_finite() && (v - v0).abs() > self.rate_limits[k] * dt);
            if bad {
                let why = if !v.is_finite() {
                    format!("{} reads {v}", ch.name())
                } else {
                    let (rate, limit) = ((v - v0).abs() / dt, self.rate_limits[k]);
                    format!(
                        "{} changes at {:.3e} per s, beyond {:.3e}",
                        ch.name(),
                        rate / ch.si_per_unit(),
                        limit / ch.si_per_unit()
                    )
                };
                self.bad_until_s.insert(ch, (t + p.mru_window_s, why));
            }
        }
        // The motion reference unit against itself: its positions and angles must be the
        // integrals of its rates (angles to first order: body rates against Euler rates).
        if dt > 0.0 {
            let forget = (-dt / p.mru_window_s).exp();
            let (pose, rate) = (Channel::SurgeM as usize, Channel::SurgeRateMS as usize);
            for k in 0..6 {
                let (x, x0) = (now[pose + k], before[pose + k]);
                let (v, v0) = (now[rate + k], before[rate + k]);
                let step = x - x0 - 0.5 * (v + v0) * dt;
                if step.is_finite() {
                    self.consistency[k] = forget * self.consistency[k] + step;
                }
                let limit = if k < 3 {
                    p.mru_consistency_m
                } else {
                    p.mru_consistency_rad
                };
                if self.consistency[k].abs() > limit {
                    let ch = Channel::ALL[Channel::SurgeM as usize + k];
                    let why = format!(
                        "{} disagrees with its rate by {:.3} over {} s (frozen or drifting)",
                        ch.name(),
                        self.consistency[k],
                        p.mru_window_s
                    );
                    self.bad_until_s.insert(ch, (t + p.mru_window_s, why));
                }
            }
        }
        let low = f.supply_pressure_pa.is_nan() || f.supply_pressure_pa < p.supply_low_pa;
        if low {
            let since = *self.supply_low_since_s.get_or_insert(t);
            found.supply_low = t - since >= p.supply_low_s;
        } else {
            self.supply_low_since_s = None;
        }
        self.last_time_s = Some(f.time_s);
        self.last_values = now;
        found.implausible = self.current(t);
        found
    }

    /// The channels still held implausible at `t`.
    fn current(&mut self, t: f64) -> Vec<(Channel, String)> {
        if self.bad_until_s.is_empty() {
            return Vec::new();
        }
        self.bad_until_s.retain(|_, (until, _)| *until > t);
        self.bad_until_s
            .iter()
            .map(|(c, (_, why))| (*c, why.clone()))
            .collect()
    }
}
