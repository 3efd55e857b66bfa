//! A seeded random-phase record of the surface elevation from a spectrum:
//! η(t) = Σ a_k cos(ω_k t + φ_k), a_k = √(2 S(ω_k) Δω_k).
//!
//! The band is cut into `n` bands of equal energy (each holds m0/n), and each component's
//! frequency is drawn at random inside its band, by energy (its energy quantile uniform), so
//! that the record does not repeat and a response Σ a_k² |H(ω_k)|²/2 is an unbiased
//! estimate of ∫ |H|² S dω whatever H is: a sum of
//! equally spaced frequencies repeats after 2π/Δω (a few minutes at 200 components), a sum
//! of randomised ones does not. Each band's amplitude is from its own energy,
//! a_k = √(2 m0/n), so the record's variance is m0 exactly (for the record's mean over
//! phases). The phases are uniform in [0, 2π). The same seed gives the same record, bit for
//! bit.

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::spectrum::{Jonswap, Spectrum};

/// One sinusoid of the record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Amplitude, in m.
    pub amplitude_m: f64,
    /// Frequency, in rad/s.
    pub omega_rad_s: f64,
    /// Phase, in rad.
    pub phase_rad: f64,
    /// Its direction's offset from the sea's mean heading, in rad (0: long-crested).
    pub direction_rad: f64,
}

/// A seeded record of the surface elevation.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveRecord {
    pub components: Vec<Component>,
}

/// The default number of components.
pub const DEFAULT_COMPONENTS: usize = 200;

impl WaveRecord {
    /// `n` components of equal energy from `spectrum`, seeded by `seed`, long-crested.
    pub fn new(spectrum: &Jonswap, n: usize, seed: u64) -> WaveRecord {
        Self::directional(spectrum, n, seed, None)
    }

    /// The same, each component's direction drawn from `spreading` (after its frequency
    /// and phase, so that the long-crested record's are unchanged).
    pub fn directional(
        spectrum: &Jonswap,
        n: usize,
        seed: u64,
        spreading: Option<&super::Spreading>,
    ) -> WaveRecord {
        let n = n.max(1);
        let (lo, hi) = spectrum.band_rad_s();
        // The cumulative energy on a fine logarithmic grid, to cut the band into n bands
        // of equal energy.
        let grid = 40 * n.max(100);
        let (a, b) = (lo.ln(), hi.ln());
        let du = (b - a) / grid as f64;
        let mut omega = Vec::with_capacity(grid + 1);
        let mut cumulative = Vec::with_capacity(grid + 1);
        let mut total = 0.0;
        let f = |u: f64| {
            let w = u.exp();
            spectrum.density(w) * w
        };
        for k in 0..=grid {
            let u = a + k as f64 * du;
            if k > 0 {
                total += 0.5 * (f(u - du) + f(u)) * du; // trapezoids in ln ω
            }
            omega.push(u.exp());
            cumulative.push(total);
        }
        // ω where the cumulative energy reaches `e` (linear between grid points).
        let at = |e: f64| {
            let k = cumulative.partition_point(|c| *c < e).clamp(1, grid);
            let (c0, c1) = (cumulative[k - 1], cumulative[k]);
            let s = if c1 > c0 { (e - c0) / (c1 - c0) } else { 0.0 };
            omega[k - 1] + s * (omega[k] - omega[k - 1])
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let m0 = spectrum.hs_m * spectrum.hs_m / 16.0;
        let amplitude_m = (2.0 * m0 / n as f64).sqrt();
        let components = (0..n)
            .map(|k| {
                // Drawn by energy within the band (its quantile uniform): each component
                // is then an unbiased sample of its band, for any response weighting.
                let u = rng.random::<f64>();
                let omega_rad_s = at(total * (k as f64 + u) / n as f64);
                let phase_rad = rng.random::<f64>() * std::f64::consts::TAU;
                let direction_rad = spreading.map_or(0.0, |d| d.draw(&mut rng));
                Component {
                    amplitude_m,
                    omega_rad_s,
                    phase_rad,
                    direction_rad,
                }
            })
            .collect();
        WaveRecord { components }
    }

    /// The elevation at `t`, in m.
    pub fn elevation_m(&self, t: f64) -> f64 {
        self.components
            .iter()
            .map(|c| c.amplitude_m * (c.omega_rad_s * t + c.phase_rad).cos())
            .sum()
    }
}
