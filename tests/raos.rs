//! The RAO reader (WAMIT .4) and the built-in vessel's RAOs, against the physics of long
//! waves and the hull's symmetry.

mod common;

use gangway::model::hull::{Hull, HullForm};
use gangway::sim::waves::rao::{Raos, BUILT_IN};

const HEAVE: usize = 2;
const SWAY: usize = 1;
const SURGE: usize = 0;
const ROLL: usize = 3;

/// Long waves (42 s, 2.7 km long against an 85 m hull): the vessel follows the surface:
/// heave 1 m/m at every heading, surge 1 m/m in head seas and sway 1 m/m in beam seas (the
/// orbital motion's amplitude equals the wave's in deep water), each with the long wave's
/// phase: heave in phase with the elevation, the horizontal motion a quarter period ahead
/// or behind.
#[test]
fn in_long_waves_the_vessel_follows_the_surface() {
    let r = Raos::built_in();
    let (lo, _) = r.omega_range_rad_s();
    for beta in [0.0, 45.0, 90.0, 135.0, 180.0] {
        let x = r.at(lo, beta).unwrap();
        assert!(
            (x[HEAVE].norm() - 1.0).abs() < 0.05,
            "heave {} at {beta}",
            x[HEAVE]
        );
        assert!(
            x[HEAVE].arg().abs() < 0.02,
            "heave phase {} at {beta}",
            x[HEAVE].arg()
        );
    }
    let head = r.at(lo, 180.0).unwrap();
    assert!(
        (head[SURGE].norm() - 1.0).abs() < 0.05,
        "surge {}",
        head[SURGE]
    );
    // Waves travelling −x: η = A cos(ωt + kx), the particles' x = A sin(ωt + kx): +90°.
    assert!((head[SURGE].arg() - std::f64::consts::FRAC_PI_2).abs() < 0.02);
    let beam = r.at(lo, 90.0).unwrap();
    assert!(
        (beam[SWAY].norm() - 1.0).abs() < 0.05,
        "sway {}",
        beam[SWAY]
    );
}

/// The hull is symmetric about its centre plane: sway and roll vanish in head and following
/// seas, and roll at 90° is larger than at 180° at every frequency (the heading
/// check).
#[test]
fn the_hulls_symmetry_shows_in_its_raos() {
    let r = Raos::built_in();
    for &w in &r.omega_rad_s {
        let (head, beam) = (r.at(w, 180.0).unwrap(), r.at(w, 90.0).unwrap());
        assert!(
            head[SWAY].norm() < 1e-9,
            "sway {} in head seas at {w}",
            head[SWAY]
        );
        assert!(
            head[ROLL].norm() < 1e-9,
            "roll {} in head seas at {w}",
            head[ROLL]
        );
        assert!(beam[ROLL].norm() > head[ROLL].norm());
        // Mirrored headings: sway, roll and yaw change sign.
        let (port, starboard) = (r.at(w, 60.0).unwrap(), r.at(w, 300.0).unwrap());
        for m in 0..6 {
            let sign = if matches!(m, 1 | 3 | 5) { -1.0 } else { 1.0 };
            assert_eq!(starboard[m], port[m] * sign, "mode {m} at {w}");
        }
    }
}

/// Interpolation: exact at the file's points, linear in Re and Im between them.
#[test]
fn raos_interpolate_linearly_between_the_files_points() {
    let r = Raos::built_in();
    let (w0, w1) = (r.omega_rad_s[10], r.omega_rad_s[11]);
    let (a, b) = (r.at(w0, 90.0).unwrap(), r.at(w1, 90.0).unwrap());
    let mid = r.at(0.5 * (w0 + w1), 90.0).unwrap();
    for m in 0..6 {
        let expect = (a[m] + b[m]) * 0.5;
        assert!(
            (mid[m] - expect).norm() <= 1e-12 * (1.0 + expect.norm()),
            "mode {m}"
        );
    }
    let (h, h2) = (r.at(w0, 90.0).unwrap(), r.at(w0, 105.0).unwrap());
    let between = r.at(w0, 97.5).unwrap();
    for m in 0..6 {
        assert!((between[m] - (h[m] + h2[m]) * 0.5).norm() <= 1e-12 * (1.0 + h[m].norm()));
    }
    let (lo, hi) = r.omega_range_rad_s();
    let e = r.at(hi * 1.5, 90.0).unwrap_err();
    assert!(
        e.contains("outside its frequencies") && e.contains("sov88.4"),
        "{e}"
    );
    assert!(r.at(lo * 0.5, 90.0).is_err());
}

/// A bad file: one line naming the file, the line and the field.
#[test]
fn a_bad_rao_file_names_the_file_line_and_field() {
    let lines: Vec<&str> = BUILT_IN.lines().collect();
    let first = lines.iter().position(|l| !l.starts_with('#')).unwrap();
    let with = |k: usize, text: &str| {
        let mut v = lines.clone();
        v[k] = text;
        v.join("\n")
    };
    let nan = lines[first].replacen("5.468805E-03", "NaN", 1);
    assert_ne!(nan, lines[first]);
    let e = Raos::parse("bad.4", &with(first, &nan)).unwrap_err();
    assert!(
        e.starts_with(&format!("bad.4:{}: Re(xi) = NaN", first + 1)),
        "{e}"
    );
    let e = Raos::parse("bad.4", &with(first, "1.0 2.0 3.0")).unwrap_err();
    assert!(e.contains("3 fields, expected 7"), "{e}");
    // A missing heading for one mode: the grid is incomplete.
    let e = Raos::parse("bad.4", &with(first, "")).unwrap_err();
    assert!(
        e.contains("no mode 1") && e.contains("every period needs every heading"),
        "{e}"
    );
    let e = Raos::parse(
        "bad.4",
        &with(first, &lines[first].replacen("     1 ", "     7 ", 1)),
    )
    .unwrap_err();
    assert!(e.contains("I = 7"), "{e}");
    let wrong = lines[first].replacen("1.383799E-02", "2.383799E-02", 1);
    let e = Raos::parse("bad.4", &with(first, &wrong)).unwrap_err();
    assert!(e.contains("do not agree"), "{e}");
    assert!(lines[first].contains("1.383799E-02"));
}

use gangway::sim::vessel_motion::MotionSource;
use gangway::sim::waves::synthesis::{Component, WaveRecord};
use gangway::sim::waves::{Jonswap, Spectrum};

/// A single-frequency sea moves each degree of freedom by its RAO: the amplitude and phase
/// found by projecting the motion on cos and sin over whole periods are the RAO's, and the
/// rate is the motion's derivative (by central differences).
#[test]
fn a_single_frequency_sea_reproduces_each_raos_amplitude_and_phase() {
    let raos = Raos::built_in();
    let (w, beta) = (0.7, 150.0);
    let record = WaveRecord {
        components: vec![Component {
            amplitude_m: 1.0,
            omega_rad_s: w,
            phase_rad: 0.0,
            direction_rad: 0.0,
        }],
    };
    let motion = MotionSource::irregular(&record, &raos, w, beta, 0.0, 0.0).unwrap();
    let expect = raos.at(w, beta).unwrap();
    let period = std::f64::consts::TAU / w;
    let n = 20_000;
    let dt = 4.0 * period / n as f64;
    for (dof, expect) in expect.iter().enumerate() {
        let (mut c, mut s) = (0.0, 0.0);
        for k in 0..n {
            let t = (k as f64 + 0.5) * dt;
            let x = motion.sample(t).value[dof];
            c += x * (w * t).cos() * dt;
            s += x * (w * t).sin() * dt;
        }
        let (c, s) = (2.0 * c / (4.0 * period), 2.0 * s / (4.0 * period));
        // x = Re(A e^{iωt}) = A_re cos ωt − A_im sin ωt.
        let scale = 1e-6 * (1.0 + expect.norm());
        assert!(
            (c - expect.re).abs() < scale,
            "dof {dof}: {c} vs {}",
            expect.re
        );
        assert!(
            (-s - expect.im).abs() < scale,
            "dof {dof}: {} vs {}",
            -s,
            expect.im
        );
        let h = 1e-4;
        let fd =
            (motion.sample(1.3 + h).value[dof] - motion.sample(1.3 - h).value[dof]) / (2.0 * h);
        let rate = motion.sample(1.3).rate[dof];
        assert!(
            (fd - rate).abs() < 1e-6 * (1.0 + rate.abs()),
            "dof {dof} rate {rate} vs {fd}"
        );
    }
}

/// A JONSWAP sea (Hs 2.5 m, Tp 8 s, from 150°) through the RAOs: each degree of freedom's
/// variance is ∫ |RAO(ω)|² S(ω) dω, integrated here by quadrature of the spectrum and the
/// RAOs (the long-wave limit below the RAOs' frequencies, nothing above them).
///
/// One record's variance is Σ |A_k|²/2 over its components, and three hours of it in time
/// show that variance; over seeds (each band's frequency drawn anew) its mean is the
/// integral. One record alone scatters about it: roll's sharp resonance at 11.7 s, beyond
/// the spectrum's peak, is met by one or two components, so a single record's roll variance
/// can be off by a factor of two.
#[test]
fn the_response_variance_is_the_rao_weighted_spectrum() {
    let raos = Raos::built_in();
    let (hs, tp, beta) = (2.5, 8.0, 150.0);
    let s = Jonswap::new(hs, tp, 3.3).unwrap();
    let motion_of = |seed: u64| {
        let record = WaveRecord::new(&s, 200, seed);
        MotionSource::irregular(&record, &raos, s.peak_rad_s(), beta, 0.0, 0.0).unwrap()
    };
    let record_variance = |m: &MotionSource, dof: usize| match m {
        MotionSource::Irregular { components, .. } => components
            .iter()
            .map(|c| 0.5 * c.amplitude[dof].norm_sqr())
            .sum::<f64>(),
        _ => unreachable!(),
    };
    // Three hours in time against the record's own variance.
    let motion = motion_of(3);
    let dt = 0.5;
    let n = (3.0 * 3600.0 / dt) as usize;
    let mut sums = [0.0; 6];
    for k in 0..n {
        let v = motion.sample(k as f64 * dt).value;
        for d in 0..6 {
            sums[d] += v[d] * v[d];
        }
    }
    for (dof, sum) in sums.iter().enumerate() {
        let exact = record_variance(&motion, dof);
        let measured = sum / n as f64;
        assert!(
            (measured / exact - 1.0).abs() < 0.03 || exact < 1e-20,
            "dof {dof}: 3 h variance {measured} vs the record's {exact}"
        );
    }
    // Over 400 seeds, the mean record variance against the integral.
    let (lo, hi) = raos.omega_range_rad_s();
    let (a, b) = s.band_rad_s();
    let steps = 40_000;
    for dof in [0, 2, 3, 4] {
        let mut integral = 0.0;
        let du = (hi.min(b).ln() - a.ln()) / steps as f64;
        for k in 0..steps {
            let w = (a.ln() + (k as f64 + 0.5) * du).exp();
            let r = raos.at(w.max(lo), beta).unwrap()[dof].norm();
            integral += r * r * s.density(w) * w * du;
        }
        let seeds = 400;
        let mean = (0..seeds)
            .map(|k| record_variance(&motion_of(k), dof))
            .sum::<f64>()
            / seeds as f64;
        assert!(
            (mean / integral - 1.0).abs() < 0.03,
            "dof {dof}: mean variance {mean} over {seeds} seeds vs {integral}"
        );
    }
}

/// A spread sea from ahead moves the vessel sideways, where a long-crested one cannot (the
/// hull's symmetry): the sway and roll variances grow from nothing, and heave's lies between
/// the long-crested head sea's and beam sea's (the 85 m hull filters short waves from ahead,
/// not from the side).
#[test]
fn a_spread_head_sea_sways_and_rolls_the_vessel() {
    use gangway::sim::waves::Spreading;
    let raos = Raos::built_in();
    let s = Jonswap::new(2.5, 8.0, 3.3).unwrap();
    let variance_from = |spreading: Option<&Spreading>, dof: usize, heading: f64| {
        let record = WaveRecord::directional(&s, 200, 4, spreading);
        match MotionSource::irregular(&record, &raos, s.peak_rad_s(), heading, 0.0, 0.0).unwrap() {
            MotionSource::Irregular { components, .. } => components
                .iter()
                .map(|c| 0.5 * c.amplitude[dof].norm_sqr())
                .sum::<f64>(),
            _ => unreachable!(),
        }
    };
    let variance = |spreading: Option<&Spreading>, dof: usize| variance_from(spreading, dof, 180.0);
    let spread = Spreading::new(2.0).unwrap();
    assert!(variance(None, SWAY) < 1e-20 && variance(None, ROLL) < 1e-20);
    assert!(variance(Some(&spread), SWAY) > 1e-3 * variance(None, HEAVE));
    assert!(variance(Some(&spread), ROLL) > 0.0);
    let (head, spread_heave, beam) = (
        variance(None, HEAVE),
        variance(Some(&spread), HEAVE),
        variance_from(None, HEAVE, 90.0),
    );
    assert!(
        head < spread_heave && spread_heave < beam,
        "heave: head {head}, spread {spread_heave}, beam {beam}"
    );
}

/// The number after `key = ` in the RAO file's header (what Capytaine computed of the hull).
fn header_value(key: &str) -> f64 {
    let line = BUILT_IN
        .lines()
        .take_while(|l| l.starts_with('#'))
        .find(|l| l.contains(&format!("{key} = ")))
        .unwrap_or_else(|| panic!("the header has no {key}"));
    header_values(line, key)[0]
}

/// The numbers of `key = x` or `key = [x, y, z]` in a header line.
fn header_values(line: &str, key: &str) -> Vec<f64> {
    let rest = &line[line.find(&format!("{key} = ")).unwrap() + key.len() + 3..];
    let value = if let Some(list) = rest.strip_prefix('[') {
        &list[..list.find(']').unwrap()]
    } else {
        rest.split([',', ' ']).next().unwrap()
    };
    value
        .split(',')
        .map(|v| {
            v.trim()
                .parse()
                .unwrap_or_else(|e| panic!("{key}: {v}: {e}"))
        })
        .collect()
}

/// The centre of buoyancy's z in Capytaine's frame (the waterline at 0).
fn header_cob_z_m() -> f64 {
    let line = BUILT_IN.lines().find(|l| l.contains("cob_m = ")).unwrap();
    header_values(line, "cob_m")[2]
}

/// The hull's hydrostatics by hand: its sections integrated in closed form (a rectangle less
/// the bilge's corners, each r²(1 − π/4) with its centroid r (5/6 − π/4)/(1 − π/4) above the
/// keel) and along the length by Simpson's rule, against what Capytaine's panel integrals gave.
struct Hydrostatics {
    volume_m3: f64,
    /// The centre of buoyancy below the waterline, in m.
    kb_below_waterline_m: f64,
    gm_m: f64,
}

fn hand_hydrostatics(h: &HullForm) -> Hydrostatics {
    let corner = 1.0 - std::f64::consts::FRAC_PI_4;
    let corner_centroid = (5.0 / 6.0 - std::f64::consts::FRAC_PI_4) / corner;
    let section = |x: f64| {
        (
            h.half_breadth_m(x),
            h.keel_depth_m(x),
            h.bilge_radius_at_m(x),
        )
    };
    let along = |f: &dyn Fn(f64, f64, f64) -> f64| {
        common::simpson(
            |x| {
                let (b, t, r) = section(x);
                f(b, t, r)
            },
            h.stern_x_m,
            h.bow_x_m,
            4000,
        )
    };
    let volume = along(&|b, t, r| 2.0 * (b * t - corner * r * r));
    // The section's area times its centroid's depth (positive down).
    let moment =
        along(&|b, t, r| 2.0 * (b * t * t / 2.0 - corner * r * r * (t - corner_centroid * r)));
    let inertia = along(&|b, _, _| 2.0 / 3.0 * b * b * b);
    let kb_below = moment / volume;
    let g_above = h.cog_above_waterline_m();
    Hydrostatics {
        volume_m3: volume,
        kb_below_waterline_m: kb_below,
        gm_m: inertia / volume - kb_below - g_above,
    }
}

/// Displacement, centre of buoyancy and GM of the built-in hull by hand, against the
/// RAO file's (Capytaine's panels: the bilge's arcs as 4 chords, 47 stations), and the GM
/// inside the 1.5-2.5 m of a loaded SOV.
#[test]
fn the_hulls_hydrostatics_match_a_hand_integration() {
    let hull = Hull::built_in();
    let hand = hand_hydrostatics(&hull.form);
    // The chords cut 0.02 r² from each bilge: 0.5 % of the section.
    common::assert_rel(
        "displacement volume",
        header_value("volume_m3"),
        hand.volume_m3,
        0.01,
    );
    // cob_m is Capytaine's z of the centre of buoyancy, the waterline at 0.
    common::assert_abs(
        "centre of buoyancy below the waterline",
        -header_cob_z_m(),
        hand.kb_below_waterline_m,
        0.03,
        "m",
    );
    common::assert_abs("GM", header_value("gm_m"), hand.gm_m, 0.05, "m");
    assert!((1.5..=2.5).contains(&hand.gm_m), "GM {} m", hand.gm_m);
    // The README's table: 7842 m³, KB 3.26 m, GM 2.00 m (by hand, to its rounding and the
    // panels' 1 %).
    common::assert_rel("the manual's displacement", hand.volume_m3, 7842.0, 0.01);
    common::assert_abs(
        "the manual's KB",
        hull.form.draft_m - hand.kb_below_waterline_m,
        3.26,
        0.03,
        "m",
    );
    common::assert_abs("the manual's GM", hand.gm_m, 2.00, 0.05, "m");
    // C44 = ρ g ∇ GM.
    common::assert_rel(
        "C44",
        header_value("c44_n_m"),
        hull.form.water_density_kg_m3 * 9.81 * hand.volume_m3 * hand.gm_m,
        0.02,
    );
}

/// The roll resonance: the beam-sea roll RAO peaks at 2π k/√(g GM) (k the radius of
/// gyration, GM by hand) stretched by the added inertia, √(1 + A44/I44), between 8 and 14 s,
/// with at least 3 of the file's frequencies inside its half-power band.
#[test]
fn the_roll_resonance_lies_between_8_and_14_s_and_the_grid_resolves_it() {
    let hull = Hull::built_in();
    let gm = hand_hydrostatics(&hull.form).gm_m;
    let r = Raos::built_in();
    let roll: Vec<f64> = r
        .omega_rad_s
        .iter()
        .map(|&w| r.at(w, 90.0).unwrap()[ROLL].norm())
        .collect();
    let k = (0..roll.len())
        .max_by(|&a, &b| roll[a].total_cmp(&roll[b]))
        .unwrap();
    assert!(k > 0 && k + 1 < roll.len());
    // The peak between the grid's points: the parabola through the three around it.
    let (w0, w1, w2) = (r.omega_rad_s[k - 1], r.omega_rad_s[k], r.omega_rad_s[k + 1]);
    let (y0, y1, y2) = (roll[k - 1], roll[k], roll[k + 1]);
    let num = (w1 - w0).powi(2) * (y1 - y2) - (w1 - w2).powi(2) * (y1 - y0);
    let den = (w1 - w0) * (y1 - y2) - (w1 - w2) * (y1 - y0);
    let peak_period_s = 2.0 * std::f64::consts::PI / (w1 - 0.5 * num / den);
    let dry_s =
        2.0 * std::f64::consts::PI * hull.form.roll_radius_of_gyration_m / (9.81 * gm).sqrt();
    let added = header_value("a44_kg_m2") / header_value("i44_kg_m2");
    assert!((0.05..0.4).contains(&added), "A44/I44 = {added}");
    common::assert_rel(
        "roll peak period",
        peak_period_s,
        dry_s * (1.0 + added).sqrt(),
        0.015,
    );
    assert!(
        (8.0..=14.0).contains(&peak_period_s),
        "roll resonance at {peak_period_s} s"
    );
    let peak2 = roll[k] * roll[k];
    let inside = roll.iter().filter(|&&x| x * x >= 0.5 * peak2).count();
    assert!(inside >= 3, "{inside} frequencies in the half-power band");
    // The README's figures: the peak at 11.6 s, 10.8 s dry, A44/I44 0.168, 5 grid points.
    common::assert_abs("the manual's roll peak", peak_period_s, 11.6, 0.05, "s");
    common::assert_abs("the manual's dry roll period", dry_s, 10.8, 0.05, "s");
    common::assert_abs("the manual's A44/I44", added, 0.168, 0.0005, "");
    assert_eq!(
        inside, 5,
        "the manual's 5 frequencies in the half-power band"
    );
}

/// Long waves tilt the vessel with the surface: pitch in head seas → the wave slope k A,
/// k = ω²/g, and roll in beam seas likewise (the hull is short against a 2.7 km wave).
#[test]
fn in_long_waves_the_vessel_tilts_with_the_wave_slope() {
    let r = Raos::built_in();
    let (lo, _) = r.omega_range_rad_s();
    let slope = lo * lo / 9.81;
    common::assert_rel(
        "pitch, head seas",
        r.at(lo, 180.0).unwrap()[4].norm(),
        slope,
        0.1,
    );
    common::assert_rel(
        "roll, beam seas",
        r.at(lo, 90.0).unwrap()[ROLL].norm(),
        slope,
        0.1,
    );
}

/// Mirroring: the file's headings over 0-180° give those over 180-360° by the centre plane's
/// symmetry; Capytaine solved 195-345° as such (tests/data/sov88-mirrored.4) and agrees to
/// the files' printed digits, in head seas (195° against 165°) as at every other heading.
#[test]
fn mirrored_headings_match_the_solver_at_those_headings() {
    let r = Raos::built_in();
    let solved = Raos::parse(
        "tests/data/sov88-mirrored.4",
        include_str!("data/sov88-mirrored.4"),
    )
    .unwrap();
    assert!(solved.headings_deg.contains(&195.0));
    let mut compared = 0;
    for &w in &solved.omega_rad_s {
        for &beta in &solved.headings_deg {
            let (got, want) = (r.at(w, beta).unwrap(), solved.at(w, beta).unwrap());
            for m in 0..6 {
                let scale = want[m].norm().max(1e-6);
                assert!(
                    (got[m] - want[m]).norm() <= 2e-4 * scale + 1e-8,
                    "mode {m} at {w} rad/s, {beta} deg: mirrored {} solved {}",
                    got[m],
                    want[m]
                );
                compared += 1;
            }
        }
    }
    assert!(compared >= 6 * 6 * 15, "{compared}");
}

/// Beam seas of Hs 3 m, Tp 9 s (JONSWAP, DNV's γ = 1 there) roll the built-in vessel about
/// 2.1° RMS, √∫|RAO|²S dω over the file's frequencies (the manual's figure; the box of
/// before rolled 0.25°, the measurement).
#[test]
fn beam_seas_of_hs_3_m_roll_the_sov_about_2_degrees_rms() {
    use gangway::sim::waves::{Jonswap, Spectrum};
    let r = Raos::built_in();
    let s = Jonswap::new(3.0, 9.0, Jonswap::default_gamma(3.0, 9.0)).unwrap();
    let (lo, hi) = r.omega_range_rad_s();
    let n = 20_000;
    let dw = (hi - lo) / n as f64;
    let variance: f64 = (0..n)
        .map(|k| {
            let w = lo + dw * (k as f64 + 0.5);
            r.at(w, 90.0).unwrap()[ROLL].norm_sqr() * s.density(w) * dw
        })
        .sum();
    common::assert_abs("roll RMS", variance.sqrt().to_degrees(), 2.1, 0.1, "deg");
}

/// The model's stepping and the built-in vessel's motion in JONSWAP (Hs, Tp, γ) seeded by
/// `seed`, from `heading_deg`, about a heel of `heel_rad`.
fn sea_and_stepping(
    (hs, tp, gamma): (f64, f64, f64),
    seed: u64,
    heading_deg: f64,
    heel_rad: f64,
) -> (gangway::params::Stepping, MotionSource) {
    let model = common::walk_to_work();
    let s = Jonswap::new(hs, tp, gamma).unwrap();
    let record = WaveRecord::new(&s, 200, seed);
    let raos = Raos::built_in();
    let motion =
        MotionSource::irregular(&record, &raos, s.peak_rad_s(), heading_deg, heel_rad, 0.0)
            .unwrap();
    (
        gangway::params::Stepping::from_params(&model.params),
        motion,
    )
}

/// The sampler a simulation steps the vessel with rotates each component's phasor by one
/// plant step's e^{iωh} between exact evaluations every `ANCHOR_STEPS` steps: over three
/// anchors' spans it stays within 1e-12 of the exact sum of sines and cosines (scaled by
/// the sum of the amplitudes), on every degree of freedom, its rate and its acceleration;
/// at an anchor it is the exact sum, bit for bit.
#[test]
fn the_rotated_phasors_follow_the_exact_sum_of_sines() {
    use gangway::sim::motion_sampler::{MotionSampler, ANCHOR_STEPS};
    let (stepping, motion) = sea_and_stepping((2.5, 8.0, 2.0), 7, 90.0, 0.01);
    let MotionSource::Irregular { components, .. } = &motion else {
        unreachable!()
    };
    let scale = |f: &dyn Fn(f64, f64) -> f64| -> [f64; 6] {
        std::array::from_fn(|i| {
            components
                .iter()
                .map(|c| f(c.amplitude[i].norm(), c.omega_rad_s))
                .sum()
        })
    };
    let scales = [
        scale(&|a, _| a),
        scale(&|a, w| a * w),
        scale(&|a, w| a * w * w),
    ];
    let mut sampler = MotionSampler::new(motion.clone(), stepping);
    let per_step = stepping.ticks_per_plant_step();
    let mut worst: f64 = 0.0;
    for step in 0..3 * ANCHOR_STEPS + 17 {
        let tick = step * per_step;
        let got = sampler.sample(tick);
        let exact = motion.sample(stepping.time_s(tick));
        if step % ANCHOR_STEPS == 0 {
            assert_eq!(got, exact, "step {step}: an anchor is the exact sum");
        }
        for (k, (g, e)) in [
            (got.value, exact.value),
            (got.rate, exact.rate),
            (got.acceleration, exact.acceleration),
        ]
        .iter()
        .enumerate()
        {
            for i in 0..6 {
                worst = worst.max((g[i] - e[i]).abs() / scales[k][i]);
            }
        }
    }
    assert!(worst < 1e-12, "worst relative departure {worst:e}");
    assert!(
        worst > 0.0,
        "the rotation is exercised (not the exact sum throughout)"
    );
}

/// A step's motion depends on that step alone: asked out of order, or again, each step
/// gives the same bits as in sequence (a run is deterministic whatever asks the sampler).
#[test]
fn a_step_asked_out_of_order_gives_the_same_bits_as_in_sequence() {
    use gangway::sim::motion_sampler::MotionSampler;
    let (stepping, motion) = sea_and_stepping((3.0, 10.0, 1.5), 3, 150.0, 0.0);
    let per_step = stepping.ticks_per_plant_step();
    let mut in_sequence = MotionSampler::new(motion.clone(), stepping);
    let sequence: Vec<_> = (0..700).map(|k| in_sequence.sample(k * per_step)).collect();
    let mut scattered = MotionSampler::new(motion, stepping);
    for step in [
        699, 3, 300, 257, 256, 255, 0, 511, 512, 513, 300, 699, 1, 650,
    ] {
        assert_eq!(
            scattered.sample(step * per_step),
            sequence[step as usize],
            "step {step}"
        );
    }
}
