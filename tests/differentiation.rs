//! The spec's differentiator in use (section 2.3.2, fig. 4.4): a position through the link
//! differentiated the naive way and the spec's, against analytic bounds; and the PLC taking
//! its vessel rates from it (`mru_rates = "differentiated"`).

mod common;

use gangway::control::filters::MruDifferentiator;
use gangway::control::Channel;
use gangway::params::MruRates;
use gangway::scenario::{Overrides, Scenario};
use gangway::sim::vessel_motion::VesselState;
use gangway::studies::differentiation::compare;

/// The spec's normal sea's heave through a link with delay `delay_s` and jitter `jitter_s`.
fn heave(delay_s: f64, jitter_s: f64) -> gangway::studies::differentiation::Report {
    let model = common::model();
    let mut overrides = Overrides::new();
    overrides
        .duration_s(30.0)
        .delay_s(delay_s)
        .jitter_s(jitter_s);
    let s = Scenario::load_with(&model, "normal-waves", &overrides).unwrap();
    compare(&model, &s, Channel::HeaveM).unwrap().0
}

/// On a link of pure delay D the values arrive as regularly as the plant samples them
/// (every plant step Δ = 2 ms): the spec's secant over the last change is the rate at the
/// midpoint of the last two samples, within f''' Δ²/24, and that midpoint is at most
/// D + 3Δ/2 behind now (the delay, half the interval, and the hold until the next). For
/// heave A sin ωt that bounds the error by A ω² (D + 3Δ/2) + A ω³ Δ²/24; the 0.01 s low-pass
/// adds its time constant to the lag. The naive estimate, every 1 ms cycle over a value that
/// changes every other cycle, alternates between nothing and twice the rate: off by up to
/// the whole rate, A ω.
#[test]
fn the_specs_differentiator_on_a_delayed_link_is_within_its_analytic_bound() {
    let model = common::model();
    let w = &model.params.sea_states["normal"].heave_m[0];
    let (a, om) = (w.amplitude, w.frequency_rad_s);
    let step = model.params.simulation.mechanics_step_s;
    for delay_s in [0.0, 0.005, 0.02] {
        let r = heave(delay_s, 0.0);
        let lag = delay_s + 1.5 * step;
        let bound = a * om * om * lag + a * om.powi(3) * step * step / 24.0;
        assert!(
            r.spec.max <= bound,
            "{delay_s} s: the spec's error {} m/s, its bound {bound}",
            r.spec.max
        );
        let filtered =
            a * om * om * (lag + gangway::studies::differentiation::FIG_4_4_LOW_PASS_S) + bound;
        assert!(
            r.spec_filtered.max <= filtered,
            "{delay_s} s: low-passed {}, bound {filtered}",
            r.spec_filtered.max
        );
        assert!(
            r.naive.max >= 0.95 * a * om,
            "{delay_s} s: the naive estimate's worst {} against the rate's {}",
            r.naive.max,
            a * om
        );
    }
}

/// With jitter the values arrive irregularly and the spec's secant takes the arrival
/// times for the sample times (its known limit: section 4.1.2 suggests sending the time
/// with the data): no bound of its own, but fig. 4.4's order holds, naive worst, the spec's
/// better, low-passed best.
#[test]
fn on_a_jittered_link_the_naive_estimate_is_worst_and_the_low_passed_one_best() {
    let r = heave(0.005, 0.003);
    assert!(
        r.spec.rms < 0.7 * r.naive.rms && r.spec_filtered.rms < 0.6 * r.spec.rms,
        "naive {:?}, spec {:?}, low-passed {:?}",
        r.naive,
        r.spec,
        r.spec_filtered
    );
}

/// The PLC's differentiated rates are body rates: the Euler angles' rates of the local sea
/// (roll, pitch and yaw together) differentiated from its sampled angles and turned into
/// body rates agree with the vessel's own body rates, within the secant's lag of half a
/// sample interval times the angular acceleration.
#[test]
fn differentiated_angles_give_the_vessels_body_rates() {
    let model = common::model();
    let s = Scenario::load(&model, "local-waves").unwrap();
    let mut d = MruDifferentiator::new(0.1, 0.0);
    let dt = 0.002;
    let mut worst = [0.0f64; 6];
    let mut accel = [0.0f64; 6];
    for k in 0..10_000 {
        let t = k as f64 * dt;
        let m = s.motion().sample(t);
        let rates = d.rates(&m.value, t);
        let v = VesselState::from_motion(&m);
        let truth = [
            v.velocity_m_s.x,
            v.velocity_m_s.y,
            v.velocity_m_s.z,
            v.angular_velocity_rad_s.x,
            v.angular_velocity_rad_s.y,
            v.angular_velocity_rad_s.z,
        ];
        let acc = [
            v.acceleration_m_s2.x,
            v.acceleration_m_s2.y,
            v.acceleration_m_s2.z,
            v.angular_acceleration_rad_s2.x,
            v.angular_acceleration_rad_s2.y,
            v.angular_acceleration_rad_s2.z,
        ];
        if k > 1 {
            for i in 0..6 {
                worst[i] = worst[i].max((rates[i] - truth[i]).abs());
                accel[i] = accel[i].max(acc[i].abs());
            }
        }
    }
    for i in 0..6 {
        // Half a sample behind, plus the Euler-to-body conversion taken at the newest
        // angles: 1 % of a lag's worth for the products of small angles.
        let bound = 0.5 * dt * accel[i] * 1.01 + 1e-9;
        assert!(worst[i] <= bound, "dof {i}: {} against {bound}", worst[i]);
    }
}

/// The control system on differentiated rates: as good as on the MRU's own over a delayed
/// link (the README: 19.1 against 18.9 mm held at 5 ms each way), worse with jitter (31.5
/// against 23.5 mm at 5 ms and up to 5 ms of jitter), where the arrival times are not the
/// sample times.
#[test]
fn the_plc_on_differentiated_rates_hovers_as_on_measured_ones_over_a_delayed_link() {
    let model = common::model();
    let hold = |rates: MruRates, jitter_s: f64| {
        let mut overrides = Overrides::new();
        overrides
            .duration_s(60.0)
            .mru_rates(rates)
            .delay_s(0.005)
            .jitter_s(jitter_s);
        let s = Scenario::load_with(&model, "operation-normal", &overrides).unwrap();
        let stop = std::sync::atomic::AtomicBool::new(false);
        let summary = gangway::studies::run::run(
            &model,
            &s,
            gangway::studies::run::RunOptions {
                realtime: false,
                sinks: vec![],
                stop: &stop,
                controller: None,
            },
        )
        .unwrap();
        summary.control.unwrap().amc_hold.tip_error_mm.max
    };
    let (measured, differentiated) = (
        hold(MruRates::Measured, 0.0),
        hold(MruRates::Differentiated, 0.0),
    );
    common::assert_rel(
        "delayed: differentiated against measured",
        differentiated,
        measured,
        0.05,
    );
    let (measured, differentiated) = (
        hold(MruRates::Measured, 0.005),
        hold(MruRates::Differentiated, 0.005),
    );
    assert!(
        differentiated > measured && differentiated < 2.0 * measured,
        "jittered: differentiated {differentiated} mm, measured {measured} mm"
    );
}
