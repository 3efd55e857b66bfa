//! Wave spectra (DNV-RP-C205 3.5.5) and their seeded records, against closed forms.

mod common;

use common::assert_rel;
use gangway::sim::waves::spectrum::Jonswap;
use gangway::sim::waves::synthesis::{WaveRecord, DEFAULT_COMPONENTS};

/// Γ(3/4), to 16 figures (Abramowitz & Stegun table 6.1).
const GAMMA_3_4: f64 = 1.225_416_702_465_177_6;

/// Pierson–Moskowitz's moments in closed form: with x = 5/4 (ωp/ω)⁴,
/// m_n = Hs²/16 · ωpⁿ (5/4)^(n/4) Γ(1 − n/4).
#[test]
fn pierson_moskowitz_moments_are_the_closed_forms() {
    let (hs, tp) = (2.5, 8.0);
    let s = Jonswap::new(hs, tp, 1.0).unwrap();
    let wp = std::f64::consts::TAU / tp;
    let m0 = hs * hs / 16.0;
    assert_rel("m0", s.moment(0), m0, 1e-9);
    assert_rel(
        "m1",
        s.moment(1),
        m0 * wp * 1.25f64.powf(0.25) * GAMMA_3_4,
        1e-4,
    );
    // Γ(1/2) = √π; the ω⁻³ tail beyond 60 ωp (3.5e-4 of m2) is cut.
    let m2 = m0 * wp * wp * (1.25 * std::f64::consts::PI).sqrt();
    assert_rel("m2", s.moment(2), m2, 5e-4);
    // Tz = 2π √(m0/m2) = Tp (4/(5π))^¼ = 0.7104 Tp.
    let tz = std::f64::consts::TAU * (s.moment(0) / s.moment(2)).sqrt();
    assert_rel(
        "Tz/Tp",
        tz / tp,
        (4.0 / (5.0 * std::f64::consts::PI)).powf(0.25),
        3e-4,
    );
    // DNV's A_γ is 1 at γ = 1: the exact scale is 1 too.
    assert_rel("scale", s.scale(), 1.0, 1e-6);
}

/// JONSWAP's mean and zero-crossing periods against DNV-RP-C205's fits (3.5.5.4):
/// T1/Tp = 0.7303 + 0.04936 γ − 0.006556 γ² + 0.000361 γ³,
/// Tz/Tp = 0.6673 + 0.05037 γ − 0.006230 γ² + 0.0003341 γ³; and DNV's A_γ against the exact
/// normalisation.
#[test]
fn jonswap_periods_match_dnvs_fits_for_gamma_1_3_3_and_7() {
    for gamma in [1.0, 3.3, 7.0] {
        let (hs, tp) = (3.0, 10.0);
        let s = Jonswap::new(hs, tp, gamma).unwrap();
        let (m0, m1, m2) = (s.moment(0), s.moment(1), s.moment(2));
        assert_rel(
            &format!("4 sqrt(m0), gamma {gamma}"),
            4.0 * m0.sqrt(),
            hs,
            1e-9,
        );
        let t1 = std::f64::consts::TAU * m0 / m1;
        let tz = std::f64::consts::TAU * (m0 / m2).sqrt();
        let g = gamma;
        let t1_fit = 0.7303 + 0.04936 * g - 0.006556 * g * g + 0.000361 * g.powi(3);
        let tz_fit = 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g.powi(3);
        assert_rel(&format!("T1/Tp, gamma {gamma}"), t1 / tp, t1_fit, 5e-3);
        assert_rel(&format!("Tz/Tp, gamma {gamma}"), tz / tp, tz_fit, 5e-3);
        // A_γ = 1 − 0.287 ln γ holds 4√m0 = Hs to within a few per cent.
        assert_rel(
            &format!("A_gamma, gamma {gamma}"),
            Jonswap::dnv_normalising_factor(gamma),
            s.scale(),
            0.03,
        );
    }
}

#[test]
fn the_default_gamma_follows_tp_over_root_hs() {
    assert_eq!(Jonswap::default_gamma(4.0, 6.0), 5.0); // Tp/√Hs = 3
    assert_eq!(Jonswap::default_gamma(1.0, 8.0), 1.0); // 8
    assert_rel(
        "gamma at 4",
        Jonswap::default_gamma(4.0, 8.0),
        (5.75f64 - 4.6).exp(),
        1e-12,
    );
    for (hs, tp, field) in [
        (0.0, 8.0, "hs_m"),
        (2.0, f64::NAN, "tp_s"),
        (2.0, 8.0, "gamma"),
    ] {
        let gamma = if field == "gamma" { 12.0 } else { 3.3 };
        let e = Jonswap::new(hs, tp, gamma).unwrap_err();
        assert!(e.starts_with(field), "{e}");
    }
}

/// Three hours of a 200-component record: its variance is m0 within its statistical error,
/// and it does not repeat (its autocorrelation stays small at every lag from 10 min to 3 h).
#[test]
fn a_three_hour_record_has_the_spectrums_variance_and_does_not_repeat() {
    let (hs, tp) = (2.5, 8.0);
    let s = Jonswap::new(hs, tp, 3.3).unwrap();
    let r = WaveRecord::new(&s, DEFAULT_COMPONENTS, 1);
    assert_eq!(r.components.len(), 200);
    let dt = 0.5;
    let n = (3.0 * 3600.0 / dt) as usize;
    let eta: Vec<f64> = (0..n).map(|k| r.elevation_m(k as f64 * dt)).collect();
    let mean = eta.iter().sum::<f64>() / n as f64;
    let var = eta.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n as f64;
    let m0 = hs * hs / 16.0;
    // The components are distinct frequencies: over 3 h their cross terms average out to
    // about 1/(Δω T) of m0 each; 3 % holds it.
    assert_rel("variance", var, m0, 0.03);
    // The record's own autocorrelation, exactly: ρ(τ) = Σ a²/2 cos(ω τ) / m0.
    let worst = |r: &WaveRecord| {
        let rho = |tau: f64| {
            r.components
                .iter()
                .map(|c| 0.5 * c.amplitude_m * c.amplitude_m * (c.omega_rad_s * tau).cos())
                .sum::<f64>()
                / m0
        };
        assert_rel("rho(0)", rho(0.0), 1.0, 1e-9);
        (600..10_800)
            .map(|k| rho(k as f64).abs())
            .fold(0.0, f64::max)
    };
    let randomised = worst(&r);
    assert!(
        randomised < 0.3,
        "autocorrelation {randomised} at some lag in 10 min-3 h"
    );
    // The check can fail: the same amplitudes at equally spaced frequencies (multiples of
    // Δω = 2π/1800 s) repeat after 30 min.
    let dw = std::f64::consts::TAU / 1800.0;
    let k0 = (0.5 * s.peak_rad_s() / dw).round();
    let mut spaced = r.clone();
    for (k, c) in spaced.components.iter_mut().enumerate() {
        c.omega_rad_s = (k0 + k as f64) * dw;
    }
    let repeating = worst(&spaced);
    assert!(repeating > 0.99, "an equally spaced record: {repeating}");
}

#[test]
fn the_same_seed_gives_the_same_record_and_another_seed_another() {
    let s = Jonswap::new(2.0, 7.0, 3.3).unwrap();
    let (a, b, c) = (
        WaveRecord::new(&s, 200, 7),
        WaveRecord::new(&s, 200, 7),
        WaveRecord::new(&s, 200, 8),
    );
    assert_eq!(a, b);
    assert_ne!(a, c);
    // Frequencies ascend, one per band of equal energy.
    assert!(a
        .components
        .windows(2)
        .all(|w| w[0].omega_rad_s < w[1].omega_rad_s));
}

/// cos-2s spreading: it integrates to one, its peak is the closed form
/// C(s) = Γ(s+1)/(2√π Γ(s+½)) (for whole s: s! 2^{2s} s! / (2π (2s)!)), and the directions it
/// draws have the mean resultant length s/(s+1).
#[test]
fn cos_2s_spreading_is_normalised_peaks_at_its_closed_form_and_draws_its_mean_length() {
    use gangway::sim::waves::Spreading;
    use rand_chacha::rand_core::SeedableRng;
    for s in [1u32, 5, 15] {
        let d = Spreading::new(f64::from(s)).unwrap();
        let n = 20_000;
        let h = std::f64::consts::TAU / n as f64;
        let total: f64 = (0..n)
            .map(|k| d.density(-std::f64::consts::PI + (k as f64 + 0.5) * h) * h)
            .sum();
        assert_rel(&format!("integral, s {s}"), total, 1.0, 1e-6);
        let fact = |k: u32| (1..=k).map(f64::from).product::<f64>();
        let c = fact(s) * 4f64.powi(s as i32) * fact(s) / (std::f64::consts::TAU * fact(2 * s));
        assert_rel(&format!("C(s), s {s}"), d.density(0.0), c, 1e-5);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let draws = 200_000;
        let mean = (0..draws).map(|_| d.draw(&mut rng).cos()).sum::<f64>() / draws as f64;
        let expect = f64::from(s) / (f64::from(s) + 1.0);
        assert!(
            (mean - expect).abs() < 0.005,
            "s {s}: mean length {mean} vs {expect}"
        );
    }
    assert!(Spreading::new(0.0)
        .unwrap_err()
        .starts_with("spreading_s = 0"));
}
