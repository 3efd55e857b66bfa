//! The vessel's motion fed by a PLC (src/sim/motion_feed.rs): the pose held as sent, its
//! rate and acceleration fitted, against analytic motions; its safeguards.

use gangway::sim::motion_feed::{FeedParams, MotionFeed, Offer};

fn params(fit_window_s: f64) -> FeedParams {
    FeedParams {
        max_speed_m_s: 10.0,
        max_rate_rad_s: 1.0,
        fit_window_s,
    }
}

/// A uniform number in [-1, 1) from a counter (a fixed sequence: the test is the same each
/// run).
fn jitter(k: u64) -> f64 {
    let mut x = k.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03;
    x ^= x >> 31;
    x = x.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x ^= x >> 27;
    (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// A cubic motion is followed exactly, whatever the sample times: at each arrival, the
/// pose is the sample, the rate and acceleration the cubic's derivatives there.
#[test]
fn a_cubic_motion_is_followed_exactly_at_uneven_arrivals() {
    let feed = MotionFeed::new(params(0.5));
    // x(t) = a + bt + ct² + dt³ per degree of freedom (m, rad; slow enough to be plausible).
    let coef: [[f64; 4]; 6] = std::array::from_fn(|k| {
        let k = k as f64;
        [
            0.1 * k - 0.2,
            0.3 - 0.05 * k,
            0.02 * k - 0.04,
            0.01 - 0.003 * k,
        ]
    });
    let x = |t: f64, k: usize| {
        let [a, b, c, d] = coef[k];
        a + t * (b + t * (c + t * d))
    };
    let mut t = 2.0;
    for step in 0..1500u64 {
        t += 0.001 * (1.0 + 0.4 * jitter(step));
        let pose: [f64; 6] = std::array::from_fn(|k| x(t, k));
        assert_eq!(feed.offer(t, pose), Offer::Taken);
        let m = feed.motion(t);
        assert_eq!(m.value, pose);
        if step < 600 {
            continue;
        }
        for (k, &[_, b, c, d]) in coef.iter().enumerate() {
            let rate = b + t * (2.0 * c + 3.0 * t * d);
            let acceleration = 2.0 * c + 6.0 * d * t;
            assert!(
                (m.rate[k] - rate).abs() < 1e-7,
                "dof {k} at {t}: rate {} vs {rate}",
                m.rate[k]
            );
            assert!(
                (m.acceleration[k] - acceleration).abs() < 1e-5,
                "dof {k} at {t}: acceleration {} vs {acceleration}",
                m.acceleration[k]
            );
        }
    }
}

/// A sea's waves of 1 m, sampled each millisecond and arriving up to 0.3 ms early or late:
/// eq. 4.2's heave (ω = 0.05π) and a 4 s wave (ω = π/2), each to 1 % of its rate amplitude
/// and to its acceleration within the fit window's bias, about (ωT)²/10 of the amplitude
/// (bounded here by (ωT)²/8), and 0.01 m/s² of the jitter's noise (a thousandth of g: the
/// share of the gangway's weight its inertial loads could miss). Second differences of the
/// same samples miss by a hundred times the acceleration: why the fit.
#[test]
fn waves_arriving_with_jitter_are_followed_to_their_rates_and_accelerations() {
    let window_s = 0.5;
    for omega in [0.05 * std::f64::consts::PI, 0.5 * std::f64::consts::PI] {
        let feed = MotionFeed::new(params(window_s));
        let acceleration_bound = (omega * window_s).powi(2) / 8.0 * omega * omega + 0.01;
        let (mut worst_rate, mut worst_acceleration, mut worst_difference) =
            (0.0f64, 0.0f64, 0.0f64);
        let mut previous: Vec<(f64, f64)> = Vec::new();
        for step in 0..20_000u64 {
            let sent_s = 1.0 + step as f64 * 0.001;
            let arrived_s = sent_s + 0.0003 * jitter(step);
            let heave = (omega * sent_s).sin();
            feed.offer(arrived_s, [0.0, 0.0, heave, 0.0, 0.0, 0.0]);
            let m = feed.motion(arrived_s);
            previous.push((arrived_s, heave));
            if step < 1000 {
                continue;
            }
            worst_rate = worst_rate.max((m.rate[2] - omega * (omega * sent_s).cos()).abs());
            let truth = -omega * omega * heave;
            worst_acceleration = worst_acceleration.max((m.acceleration[2] - truth).abs());
            let [(t0, x0), (t1, x1), (t2, x2)] = [
                previous[previous.len() - 3],
                previous[previous.len() - 2],
                previous[previous.len() - 1],
            ];
            let second = ((x2 - x1) / (t2 - t1) - (x1 - x0) / (t1 - t0)) / (0.5 * (t2 - t0));
            worst_difference = worst_difference.max((second - truth).abs());
        }
        assert!(
            worst_rate < 0.01 * omega,
            "ω {omega}: rate off by {worst_rate}"
        );
        assert!(
            worst_acceleration < acceleration_bound,
            "ω {omega}: acceleration off by {worst_acceleration} (bound {acceleration_bound}) of {}",
            omega * omega
        );
        assert!(
            worst_difference > 100.0 * omega * omega,
            "ω {omega}: second differences off by only {worst_difference}"
        );
    }
}

/// A NaN, or a step further than the largest plausible rate allows since the last good
/// sample, is refused and the vessel holds its last good motion; a repeat is held, not
/// fitted; a jump made on purpose is followed once the time since would allow it; with no
/// new sample for a window, the vessel rests at its last pose.
#[test]
fn a_nan_or_an_implausible_step_holds_the_last_good_motion() {
    let feed = MotionFeed::new(params(0.5));
    // The first sample is where the PLC's waves were: taken as it is.
    assert_eq!(
        feed.offer(0.001, [0.0, 0.0, 0.7, 0.0, 0.0, 0.0]),
        Offer::Taken
    );
    for k in 2..100 {
        let t = k as f64 * 0.001;
        let heave = 0.7 + 0.5 * (t - 0.001);
        assert_eq!(
            feed.offer(t, [0.0, 0.0, heave, 0.0, 0.0, 0.0]),
            Offer::Taken
        );
    }
    let good = feed.motion(0.099);
    assert!((good.rate[2] - 0.5).abs() < 1e-9, "{}", good.rate[2]);
    assert_eq!(feed.offer(0.0995, good.value), Offer::Repeated);
    assert_eq!(feed.motion(0.0995), good);
    let mut nan = good.value;
    nan[3] = f64::NAN;
    assert!(matches!(
        feed.offer(0.1, nan),
        Offer::NonFinite { dof: 3, value } if value.is_nan()
    ));
    assert_eq!(feed.motion(0.1), good);
    // 1 m of heave in 2 ms is 500 m/s: refused, with the step and its bound.
    let mut jump = good.value;
    jump[2] += 1.0;
    let Offer::Implausible { dof, step, bound } = feed.offer(0.101, jump) else {
        panic!("a 1 m jump in 2 ms was taken");
    };
    assert_eq!(dof, 2);
    assert!((step - 1.0).abs() < 1e-12);
    assert!((bound - 10.0 * 0.002).abs() < 1e-5, "{bound}");
    assert_eq!(feed.motion(0.101), good);
    // A roll of 0.1 rad in 2 ms is 50 rad/s: refused too.
    let mut roll = good.value;
    roll[3] = 0.1;
    assert!(matches!(
        feed.offer(0.101, roll),
        Offer::Implausible { dof: 3, .. }
    ));
    // Held at the jump for 0.1 s, it is followed: 1 m in 0.1 s is the 10 m/s allowed.
    assert!(matches!(feed.offer(0.15, jump), Offer::Implausible { .. }));
    assert_eq!(feed.offer(0.1 + 0.1001, jump), Offer::Taken);
    let after = feed.motion(0.2001);
    assert_eq!(after.value, jump);
    // The fit starts afresh: one sample is rest, not the jump's 10 m/s.
    assert_eq!((after.rate, after.acceleration), ([0.0; 6], [0.0; 6]));
    // No new sample for more than the window: at rest where it was.
    let rest = feed.motion(0.2001 + 0.51);
    assert_eq!(rest.value, jump);
    assert_eq!((rest.rate, rest.acceleration), ([0.0; 6], [0.0; 6]));
    let stats = feed.stats();
    assert_eq!(
        (
            stats.taken,
            stats.repeated,
            stats.non_finite,
            stats.implausible
        ),
        (100, 1, 1, 3)
    );
}
