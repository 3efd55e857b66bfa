//! Directional spreading (DNV-RP-C205 3.5.8): the cos-2s law,
//! D(θ) = C(s) cos^{2s}((θ − θ0)/2) over |θ − θ0| ≤ π, ∫ D dθ = 1.
//!
//! C(s) is found by quadrature when the law is made (Γ(s+1)/(2√π Γ(s+½)) in closed form).
//! Its mean resultant length is ∫ cos(θ − θ0) D dθ = s/(s + 1): s = 1 spreads widely, s = 15
//! is a swell.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// The cos-2s spreading law about the mean heading.
#[derive(Debug, Clone, PartialEq)]
pub struct Spreading {
    pub s: f64,
    /// The cumulative distribution of the offset from the mean heading on a grid over
    /// [−π, π], for drawing directions.
    grid_rad: Vec<f64>,
    cumulative: Vec<f64>,
    normalisation: f64,
}

const GRID: usize = 4000;

impl Spreading {
    /// The exponent's range: from nearly omnidirectional to nearly long-crested.
    pub const S_RANGE: (f64, f64) = (0.5, 100.0);

    /// The law with exponent `s` (within [`Self::S_RANGE`]), or why not.
    pub fn new(s: f64) -> Result<Spreading, String> {
        let (lo, hi) = Self::S_RANGE;
        if !(s.is_finite() && (lo..=hi).contains(&s)) {
            return Err(format!("spreading_s = {s}: must be within [{lo}, {hi}]"));
        }
        let shape = |t: f64| (0.5 * t).cos().max(0.0).powf(2.0 * s);
        let h = std::f64::consts::TAU / GRID as f64;
        let mut grid_rad = Vec::with_capacity(GRID + 1);
        let mut cumulative = Vec::with_capacity(GRID + 1);
        let mut total = 0.0;
        for k in 0..=GRID {
            let t = -std::f64::consts::PI + k as f64 * h;
            if k > 0 {
                total += 0.5 * (shape(t - h) + shape(t)) * h;
            }
            grid_rad.push(t);
            cumulative.push(total);
        }
        for c in &mut cumulative {
            *c /= total;
        }
        Ok(Spreading {
            s,
            grid_rad,
            cumulative,
            normalisation: 1.0 / total,
        })
    }

    /// D(θ − θ0) at an offset from the mean heading, in 1/rad.
    pub fn density(&self, offset_rad: f64) -> f64 {
        let t = (offset_rad + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        self.normalisation * (0.5 * t).cos().max(0.0).powf(2.0 * self.s)
    }

    /// An offset from the mean heading drawn from the law, in rad.
    pub fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        let u = rng.random::<f64>();
        let k = self.cumulative.partition_point(|c| *c < u).clamp(1, GRID);
        let (c0, c1) = (self.cumulative[k - 1], self.cumulative[k]);
        let f = if c1 > c0 { (u - c0) / (c1 - c0) } else { 0.0 };
        self.grid_rad[k - 1] + f * (self.grid_rad[k] - self.grid_rad[k - 1])
    }
}
