//! Wave spectra of DNV-RP-C205 section 3.5.5: Pierson–Moskowitz and JONSWAP.
//!
//! ```text
//! S_PM(ω) = 5/16 · Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ω/ωp)⁻⁴)                         (3.5.5.1)
//! S_J(ω)  = A_γ S_PM(ω) γ^exp(−(ω − ωp)² / (2 σ² ωp²))                     (3.5.5.2)
//! σ = 0.07 for ω ≤ ωp, 0.09 above; ωp = 2π/Tp
//! ```
//!
//! **Normalisation.** DNV's A_γ = 1 − 0.287 ln γ makes 4√m0 ≈ Hs to within about 1 % for
//! 1 ≤ γ ≤ 7. We scale the spectrum instead so that 4√m0 = Hs exactly (the factor found
//! once, by quadrature, when the spectrum is made): a sea state given by Hs then has that
//! Hs. [`Jonswap::dnv_normalising_factor`] gives DNV's A_γ for comparison.
//!
//! **Peak enhancement by default** (section 3.5.5.5): γ = 5 for Tp/√Hs ≤ 3.6,
//! exp(5.75 − 1.15 Tp/√Hs) up to 5, and 1 above it (Tp in s, Hs in m).

/// A wave spectrum: the one-sided variance density of the surface elevation, in m²·s/rad.
pub trait Spectrum {
    /// S(ω), in m²·s/rad, at ω in rad/s.
    fn density(&self, omega_rad_s: f64) -> f64;
}

/// JONSWAP (γ = 1: Pierson–Moskowitz), scaled so that 4√m0 = Hs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jonswap {
    pub hs_m: f64,
    pub tp_s: f64,
    pub gamma: f64,
    /// Makes 4√m0 = Hs exactly.
    scale: f64,
}

/// The frequency band the spectrum's moments are integrated over, as multiples of ωp:
/// the ω⁻⁵ tail beyond 12 ωp holds under 1e-5 of m0 and m2's integrand is cut at 60 ωp.
const BAND: (f64, f64) = (0.2, 60.0);

/// Simpson's rule with `n` (even) intervals on a logarithmic grid of ω.
fn integrate_log(f: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    let (a, b) = (lo.ln(), hi.ln());
    let h = (b - a) / n as f64;
    // ∫ f(ω) dω = ∫ f(e^u) e^u du.
    let g = |u: f64| {
        let w = u.exp();
        f(w) * w
    };
    let mut sum = g(a) + g(b);
    for k in 1..n {
        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * g(a + k as f64 * h);
    }
    sum * h / 3.0
}

impl Jonswap {
    /// A JONSWAP spectrum with peak enhancement `gamma` (1: Pierson–Moskowitz), or why not.
    /// The peak enhancement's range: 1 is Pierson-Moskowitz, DNV's γ reaches 5.
    pub const GAMMA_RANGE: (f64, f64) = (1.0, 10.0);

    pub fn new(hs_m: f64, tp_s: f64, gamma: f64) -> Result<Jonswap, String> {
        if !(hs_m.is_finite() && hs_m > 0.0) {
            return Err(format!("hs_m = {hs_m}: must be positive"));
        }
        if !(tp_s.is_finite() && tp_s > 0.0) {
            return Err(format!("tp_s = {tp_s}: must be positive"));
        }
        let (lo, hi) = Self::GAMMA_RANGE;
        if !(gamma.is_finite() && (lo..=hi).contains(&gamma)) {
            return Err(format!("gamma = {gamma}: must be within [{lo}, {hi}]"));
        }
        let mut s = Jonswap {
            hs_m,
            tp_s,
            gamma,
            scale: 1.0,
        };
        let m0 = s.moment(0);
        s.scale = hs_m * hs_m / 16.0 / m0;
        Ok(s)
    }

    /// DNV's γ from Tp/√Hs.
    pub fn default_gamma(hs_m: f64, tp_s: f64) -> f64 {
        let r = tp_s / hs_m.sqrt();
        if r <= 3.6 {
            5.0
        } else if r < 5.0 {
            (5.75 - 1.15 * r).exp()
        } else {
            1.0
        }
    }

    /// DNV's normalising factor A_γ = 1 − 0.287 ln γ.
    pub fn dnv_normalising_factor(gamma: f64) -> f64 {
        1.0 - 0.287 * gamma.ln()
    }

    /// The factor that makes 4√m0 = Hs (DNV's A_γ approximates it).
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The peak frequency ωp = 2π/Tp, in rad/s.
    pub fn peak_rad_s(&self) -> f64 {
        std::f64::consts::TAU / self.tp_s
    }

    /// The band the record's components are drawn from, in rad/s.
    pub fn band_rad_s(&self) -> (f64, f64) {
        let wp = self.peak_rad_s();
        (BAND.0 * wp, BAND.1 * wp)
    }

    /// The spectral moment m_n = ∫ ωⁿ S(ω) dω, in m²·(rad/s)ⁿ.
    pub fn moment(&self, n: i32) -> f64 {
        let (lo, hi) = self.band_rad_s();
        integrate_log(|w| w.powi(n) * self.density(w), lo, hi, 20_000)
    }
}

impl Spectrum for Jonswap {
    fn density(&self, w: f64) -> f64 {
        if w <= 0.0 {
            return 0.0;
        }
        let wp = self.peak_rad_s();
        let pm = 5.0 / 16.0
            * self.hs_m
            * self.hs_m
            * wp.powi(4)
            * w.powi(-5)
            * (-1.25 * (w / wp).powi(-4)).exp();
        let sigma = if w <= wp { 0.07 } else { 0.09 };
        let peak = self
            .gamma
            .powf((-(w - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp());
        self.scale * pm * peak
    }
}
