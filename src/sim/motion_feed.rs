//! The vessel's motion sent from outside the twin, once per exchange: a PLC that owns the
//! waves, as the spec's did (appendix C.3: the PLC generates eq. 4.1/4.2 and sends the six
//! degrees of freedom in `adsOutput[0..5]`, metres and radians).
//!
//! The PLC sends poses only; the plant needs rates and accelerations too (its inertial
//! loads are the vessel's acceleration, angular velocity and angular acceleration in the
//! vessel frame). So, per degree of freedom:
//!
//! - **the pose is held** between samples, exactly as sent (the vessel is where the PLC
//!   last said it was, never an extrapolation of it);
//! - **its rate and acceleration** are those of a least-squares cubic through the samples
//!   of the last [`FeedParams::fit_window_s`], by the simulated time each arrived, evaluated
//!   at the newest. A cubic is followed exactly; a wave of frequency ω over a window T to
//!   about (ωT)²/10 of its acceleration amplitude (a quadratic's error would be ωT/2: its
//!   fit lags). Differences of successive samples would not do: a sample's arrival jitters
//!   by a fraction of a cycle, and a second difference over a 1 ms cycle turns 0.1 mm of
//!   that into 100 m/s² (tested);
//! - a sample equal to the last one is a repeat (a PLC slower than the exchange), not a
//!   vessel at rest: it is not fitted. With no new sample for a window, the vessel rests at
//!   its last pose (rates and accelerations zero): a PLC that stopped moving it, or a link
//!   that was lost, leaves it where it was.
//!
//! **Safeguards.** A sample with a NaN or infinite value, or one that moved a degree of
//! freedom further than its largest plausible rate allows in the time since the last good
//! sample ([`FeedParams::max_speed_m_s`], [`FeedParams::max_rate_rad_s`]), is refused: the
//! vessel holds its last good motion, and the offer says which degree of freedom and why,
//! for one alarm per onset. Since the allowance grows with the time since the last good
//! sample, a PLC that jumped on purpose is followed again once that time would allow the
//! jump; the fit then starts afresh. The first sample is taken as it is: it is where the
//! PLC's waves were when the twin connected.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, MutexGuard};

use nalgebra::{Matrix4, Vector4};

use crate::sim::motion6::Motion6;

hydraulics::parameters! {
    /// `[vessel_motion]` of a HIL layout that takes the vessel's motion from the PLC.
    pub struct FeedParams {
        /// The largest plausible speed of surge, sway or heave, in m/s.
        max_speed_m_s = "max_speed_m_s" in Si, Within(0.01, 100.0);
        /// The largest plausible rate of roll, pitch or yaw, in rad/s.
        max_rate_rad_s = "max_rate_rad_s" in Si, Within(0.001, 10.0);
        /// The samples the rates and accelerations are fitted through, in s.
        fit_window_s = "fit_window_s" in Si, Within(0.005, 10.0);
    }
}

/// The degrees of freedom's names, for messages.
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// What became of one sample offered.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Offer {
    /// Taken: the vessel moves to it.
    Taken,
    /// The same as the last sample: held, not fitted.
    Repeated,
    /// Refused: `dof` is NaN or infinite.
    NonFinite { dof: usize, value: f64 },
    /// Refused: `dof` moved `step` from the last good sample, more than `bound` allows.
    Implausible { dof: usize, step: f64, bound: f64 },
}

/// What the feed saw over a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct FeedStats {
    pub taken: u64,
    pub repeated: u64,
    pub non_finite: u64,
    pub implausible: u64,
}

/// A vessel motion fed from outside, shared by whoever offers the samples (the remote PLC)
/// and the simulation that moves the vessel by it. Two feeds are equal when they are the
/// same feed.
#[derive(Debug, Clone)]
pub struct MotionFeed(Arc<Mutex<Feed>>);

impl PartialEq for MotionFeed {
    fn eq(&self, other: &MotionFeed) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

#[derive(Debug)]
struct Feed {
    params: FeedParams,
    /// The motion now: the last good pose, its fitted rate and acceleration.
    motion: Motion6,
    /// The last good sample's time, in s (`None`: none yet).
    last_good_s: Option<f64>,
    /// The last sample offered was refused: the vessel holds its last good motion.
    holding: bool,
    /// The good samples within the fit window: (arrival time in s, pose).
    window: VecDeque<(f64, [f64; 6])>,
    stats: FeedStats,
}

impl MotionFeed {
    /// A feed that has had no sample yet: the vessel at rest at the origin.
    pub fn new(params: FeedParams) -> MotionFeed {
        MotionFeed(Arc::new(Mutex::new(Feed {
            params,
            motion: Motion6::default(),
            last_good_s: None,
            holding: false,
            window: VecDeque::new(),
            stats: FeedStats::default(),
        })))
    }

    fn lock(&self) -> MutexGuard<'_, Feed> {
        // A panic elsewhere cannot leave a feed half-written: each offer writes it whole.
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Offers the pose `pose` (m, rad) that arrived at simulated time `t_s`.
    pub fn offer(&self, t_s: f64, pose: [f64; 6]) -> Offer {
        let mut f = self.lock();
        // A repeat of the last sample taken; a repeat of a refused one is judged again (its
        // allowance has grown).
        let repeated = !f.holding && f.last_good_s.is_some() && f.motion.value == pose;
        f.holding = true;
        if let Some(dof) = pose.iter().position(|v| !v.is_finite()) {
            f.stats.non_finite += 1;
            return Offer::NonFinite {
                dof,
                value: pose[dof],
            };
        }
        if repeated {
            f.stats.repeated += 1;
            f.holding = false;
            return Offer::Repeated;
        }
        if let Some(last_s) = f.last_good_s {
            let elapsed = (t_s - last_s).max(0.0);
            let last = f.motion.value;
            for (dof, (&x, &before)) in pose.iter().zip(&last).enumerate() {
                let largest = if dof < 3 {
                    f.params.max_speed_m_s
                } else {
                    f.params.max_rate_rad_s
                };
                // A REAL's rounding of the value is never a step.
                let bound = largest * elapsed + 1e-6 * (1.0 + before.abs());
                let step = (x - before).abs();
                if step > bound {
                    f.stats.implausible += 1;
                    // The fit restarts when the feed is followed again.
                    f.window.clear();
                    return Offer::Implausible { dof, step, bound };
                }
            }
        }
        f.stats.taken += 1;
        f.holding = false;
        f.last_good_s = Some(t_s);
        let window_s = f.params.fit_window_s;
        f.window.push_back((t_s, pose));
        while f.window.front().is_some_and(|(t, _)| *t < t_s - window_s) {
            f.window.pop_front();
        }
        let (rate, acceleration) = fit(&f.window);
        f.motion = Motion6 {
            value: pose,
            rate,
            acceleration,
        };
        Offer::Taken
    }

    /// The vessel's motion at simulated time `t_s`: the last good pose and its fitted
    /// derivatives, or at rest there once no new sample has come for a fit window.
    pub fn motion(&self, t_s: f64) -> Motion6 {
        let f = self.lock();
        match f.last_good_s {
            Some(last) if t_s - last > f.params.fit_window_s => Motion6 {
                value: f.motion.value,
                ..Motion6::default()
            },
            _ => f.motion,
        }
    }

    /// Whether the last sample offered was refused (the vessel holds its last good motion).
    pub fn holding(&self) -> bool {
        self.lock().holding
    }

    pub fn stats(&self) -> FeedStats {
        self.lock().stats
    }
}

/// The rate and acceleration at the newest sample of the least-squares cubic
/// x(τ) = c₀ + c₁τ + c₂τ² + c₃τ³ through `window` (τ: time relative to the newest sample):
/// (c₁, 2c₂). Fewer than four samples give the line through the last two, or rest.
fn fit(window: &VecDeque<(f64, [f64; 6])>) -> ([f64; 6], [f64; 6]) {
    let Some(&(t0, newest)) = window.back() else {
        return ([0.0; 6], [0.0; 6]);
    };
    if window.len() < 4 {
        let mut rate = [0.0; 6];
        if let Some(&(t1, older)) = window.iter().rev().nth(1) {
            let dt = t0 - t1;
            if dt > 0.0 {
                rate = std::array::from_fn(|k| (newest[k] - older[k]) / dt);
            }
        }
        return (rate, [0.0; 6]);
    }
    // The normal equations: Σ τ^(i+j) · c_j = Σ τ^i x, the same matrix for all six.
    let mut s = [0.0f64; 7];
    let mut rhs = [[0.0f64; 4]; 6];
    for &(t, x) in window {
        let tau = t - t0;
        let mut p = [1.0f64; 7];
        for k in 1..7 {
            p[k] = p[k - 1] * tau;
        }
        for (k, sk) in s.iter_mut().enumerate() {
            *sk += p[k];
        }
        for (dof, r) in rhs.iter_mut().enumerate() {
            // Relative to the newest value: the sums stay small, the fit well conditioned.
            let y = x[dof] - newest[dof];
            for (i, ri) in r.iter_mut().enumerate() {
                *ri += p[i] * y;
            }
        }
    }
    let m = Matrix4::from_fn(|i, j| s[i + j]);
    let lu = m.lu();
    let mut rate = [0.0; 6];
    let mut acceleration = [0.0; 6];
    for dof in 0..6 {
        if let Some(c) = lu.solve(&Vector4::from(rhs[dof])) {
            if c.iter().all(|v| v.is_finite()) {
                rate[dof] = c[1];
                acceleration[dof] = 2.0 * c[2];
            }
        }
    }
    (rate, acceleration)
}
