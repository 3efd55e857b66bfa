//! The control system against independent values: the filters' analytic responses, the
//! differentiator's truncation bound, the bumper's setpoint, and the link's determinism
//! (the hover loop's feed-forward and the operational cycle: tests/operation.rs).

mod common;

use gangway::control::filters::{Differentiator, HighPass, LowPass};
use gangway::control::plc::{deadband_compensation, load_pressure_pa};
use gangway::control::PlcDesign;
use gangway::params::ControlParams;
use gangway::scenario::Scenario;
use gangway::studies::run::{run, RunOptions, Summary};
use gangway::Model;
use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use std::sync::atomic::AtomicBool;

fn run_text(model: &Model, name: &str, text: &str) -> Summary {
    let scenario = Scenario::parse(model, name, &format!("{name}.toml"), text, None).unwrap();
    let stop = AtomicBool::new(false);
    run(
        model,
        &scenario,
        RunOptions {
            realtime: false,
            sinks: Vec::new(),
            stop: &stop,
            controller: None,
        },
    )
    .unwrap()
}

#[test]
fn low_pass_step_response_is_the_discrete_exponential_and_close_to_the_continuous_one() {
    // Eq. 2.83-2.84 on a unit step from rest: y_k = 1 − (1 − β)^k exactly, and within
    // O(dt/τ) of 1 − exp(−t/τ).
    let (tau, dt) = (0.2, 1e-3);
    let mut f = LowPass::new(tau);
    f.step(0.0, dt);
    let beta = dt / (tau + dt);
    for k in 1..=1000 {
        let y = f.step(1.0, dt);
        let exact = 1.0 - (1.0 - beta).powi(k);
        assert!((y - exact).abs() < 1e-12, "k = {k}: {y} vs {exact}");
        let continuous = 1.0 - (-(k as f64) * dt / tau).exp();
        assert!(
            (y - continuous).abs() < dt / tau,
            "k = {k}: {y} vs {continuous}"
        );
    }
    // The high-pass is the input less the low-pass (eq. 2.85): its step response decays as
    // (1 − β)^k.
    let mut h = HighPass::new(tau);
    h.step(0.0, dt);
    for k in 1..=500 {
        let y = h.step(1.0, dt);
        assert!((y - (1.0 - beta).powi(k)).abs() < 1e-12);
    }
}

#[test]
fn differentiator_on_a_sine_sampled_at_random_intervals_is_the_secant_of_the_new_samples() {
    // Values arrive at random times and are held between; the estimate is the secant over
    // the last change, within f'''·Δt²/24 of the derivative at the interval's midpoint.
    let (a, w) = (2.0, 3.0);
    let f = |t: f64| a * (w * t).sin();
    let mut d = Differentiator::new(0.1);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let (mut t, mut last_sample_t) = (0.0, 0.0);
    let mut held = f(0.0);
    d.update(held, 0.0);
    let mut checked = 0;
    while t < 5.0 {
        t += 1e-3;
        if rng.random_range(0.0..1.0) < 0.3 {
            let dt = t - last_sample_t;
            held = f(t);
            let est = d.update(held, t);
            let mid = 0.5 * (t + last_sample_t);
            let bound = a * w.powi(3) * dt * dt / 24.0 + 1e-9;
            assert!(
                (est - a * w * (w * mid).cos()).abs() <= bound,
                "t = {t}: {est}"
            );
            last_sample_t = t;
            checked += 1;
        } else {
            d.update(held, t);
        }
    }
    assert!(checked > 1000);
    // The input stops changing: the estimate holds, then drops to zero after the timeout.
    let held_est = d.derivative();
    assert_eq!(d.update(held, t + 0.05), held_est);
    assert_eq!(d.update(held, t + 0.2), 0.0);
}

#[test]
fn deadband_compensation_jumps_the_overlap_and_keeps_the_full_stroke() {
    let lap = 0.01;
    assert_eq!(deadband_compensation(0.0, lap), 0.0);
    assert!((deadband_compensation(1e-3, lap) - (lap + (1.0 - lap) * 1e-3)).abs() < 1e-15);
    assert!((deadband_compensation(-1e-3, lap) + (lap + (1.0 - lap) * 1e-3)).abs() < 1e-15);
    assert_eq!(deadband_compensation(1.0, lap), 1.0);
    assert_eq!(deadband_compensation(-1.0, lap), -1.0);
    // Eq. 2.78: the load pressure is the force over the piston area.
    let (a_a, a_b, p_a, p_b) = (0.049, 0.025, 120e5, 30e5);
    let f = p_a * a_a - p_b * a_b;
    assert!((load_pressure_pa(p_a, p_b, a_a / a_b) - f / a_a).abs() < 1e-6);
}

#[test]
fn the_plc_feed_forward_speed_is_the_nominal_flow_through_the_luff_geometry_eq_3_3() {
    let model = common::model();
    let d = PlcDesign::from_model(&model).unwrap();
    // q̇_max of the luff: nominal flow over piston area over dL/dθ, by hand at parked.
    let p = &model.params;
    let cyl = &p.luffing.cylinder;
    let area = std::f64::consts::FRAC_PI_4 * cyl.bore_diameter_m.powi(2);
    let luff = model.luff_geometry();
    let h = 1e-6;
    let dl = (luff.length(h) - luff.length(-h)) / (2.0 * h);
    let q = 650.0 / 60_000.0;
    common::assert_rel(
        "luff q_dot_max",
        d.max_joint_speed.luff,
        q / area / dl,
        1e-6,
    );
}

/// A calm-sea or heave-only hold: AMC from 1 s, `extra` operator entries after.
fn hold(sea: &str, duration_s: f64, extra: &str) -> String {
    format!(
        r#"
duration_s = {duration_s}
dynamics = "multibody"
control = "plc"
[vessel]
{sea}
[initial]
telescope_m = 1.5
[[operator]]
time_s = 1.0
buttons = ["amc"]
{extra}
"#
    )
}

#[test]
fn bumper_on_a_calm_sea_holds_the_force_setpoint_within_1_percent_on_average() {
    let model = common::model();
    let text = hold(
        "sea_state = \"calm\"",
        60.0,
        r#"[[operator]]
time_s = 2.0
joystick = [0.4, 0.0, 0.0, 0.0]
buttons = ["amc", "bumper"]
[[operator]]
time_s = 30.0
joystick = [0.0, 0.0, 0.0, 0.0]
"#,
    );
    let s = run_text(&model, "calm-bumper", &text);
    let c = s.control.unwrap();
    let set = model.control.bumper.force_setpoint_n;
    assert!(
        c.bumper.duration_s > 30.0,
        "bumper for {} s",
        c.bumper.duration_s
    );
    // From 2 s after contact the force loop holds the load cell on its setpoint: its mean
    // within 1 % (3995 N), what is left of the landing's transient included (3627-4109 N).
    let settled = &c.bumper_settled.bumper_force_n;
    assert!(c.bumper_settled.duration_s > 25.0);
    common::assert_rel(
        "mean force from 2 s after contact",
        settled.mean(),
        set,
        0.01,
    );
    assert!(c.modes.iter().any(|m| m.mode == "bumper"));
}

#[test]
fn the_same_seed_gives_the_same_run_with_jitter_and_delay() {
    let model = common::model();
    let text = hold("sea_state = \"normal\"", 8.0, "")
        + "[plc]\nsensor_delay_s = 0.005\ncommand_delay_s = 0.005\njitter_s = 0.003\n";
    // The whole summary, every number and the mode log, bit for bit (its wall-clock
    // fields aside: they time the machine, not the run).
    let whole = |s: &Summary| {
        let mut v = serde_json::to_value(s).unwrap();
        for wall in ["wall_time_s", "real_time_factor", "controller_wall_time_s"] {
            v.as_object_mut().unwrap().remove(wall);
        }
        serde_json::to_string(&v).unwrap()
    };
    let (a, b) = (
        run_text(&model, "jitter", &text),
        run_text(&model, "jitter", &text),
    );
    assert_eq!(whole(&a), whole(&b));
    let direct = run_text(&model, "jitter", &hold("sea_state = \"normal\"", 8.0, ""));
    assert_ne!(
        whole(&a),
        whole(&direct),
        "the link's delay must change the run"
    );
    assert_ne!(
        a.control.unwrap().amc.tip_error_mm.rms().to_bits(),
        direct.control.unwrap().amc.tip_error_mm.rms().to_bits(),
        "the link's delay must change the hover"
    );
}

#[test]
fn amc_outside_the_workspace_is_refused_and_logged() {
    // Parked at the luff's upper limit, a +1 m vertical setpoint move is out of reach: AMC
    // ends, with its reason, and is not re-entered while the button stays held.
    let model = common::model();
    let text = r#"
duration_s = 6.0
dynamics = "multibody"
control = "plc"
[vessel]
sea_state = "calm"
[initial]
luff_deg = 14.9
telescope_m = 1.0
[[operator]]
time_s = 0.5
buttons = ["amc"]
[[operator]]
time_s = 1.0
joystick = [0.0, 0.0, 1.0, 0.0]
"#;
    let c = run_text(&model, "reach", text).control.unwrap();
    let ended: Vec<_> = c
        .modes
        .iter()
        .filter(|m| {
            m.reason
                .as_deref()
                .is_some_and(|r| r.contains("outside the workspace"))
        })
        .collect();
    assert_eq!(ended.len(), 1, "{:?}", c.modes);
    assert_eq!(ended[0].mode, "manual");
}

#[test]
fn bad_control_input_is_one_line_naming_file_field_and_value() {
    let text = include_str!("../model/control.toml");
    let e = ControlParams::from_toml(
        "control.toml",
        &text.replace("cycle_s = 0.001", "cycle_s = 0"),
    )
    .unwrap_err()
    .to_string();
    assert_eq!(e, "control.toml: cycle_s = 0: must be within [0.0001, 0.1]");
    let e = ControlParams::from_toml(
        "control.toml",
        &text.replace("luff_gain_per_rad = 30.0", "luff_gain_per_rad = nan"),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("control.toml: position.luff_gain_per_rad = NaN"),
        "{e}"
    );
    // An array's element by its index, in the file's unit.
    let tolerance = text
        .lines()
        .find(|l| l.starts_with("tolerance = "))
        .unwrap();
    let e = ControlParams::from_toml(
        "control.toml",
        &text.replace(tolerance, "tolerance = [0.01, -2.0, 0.05]"),
    )
    .unwrap_err()
    .to_string();
    assert_eq!(
        e,
        "control.toml: park.tolerance[1] = -2: must be a positive number up to 1e12"
    );
    // A pressure in bar in the file, in Pa inside: named and quoted as the file has it.
    let p = ControlParams::from_toml("control.toml", text).unwrap();
    let bar = |key| common::toml_number(text, key);
    assert_eq!(p.supervision.supply_low_pa, bar("supply_low_bar") * 1e5);
    assert_eq!(
        p.supervision.pressure_rate_limit_pa_s,
        bar("pressure_rate_limit_bar_s") * 1e5
    );
    let e = ControlParams::from_toml(
        "control.toml",
        &text.replace("supply_low_bar = 150.0", "supply_low_bar = -150.0"),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("control.toml: supervision.supply_low_bar = -150:"),
        "{e}"
    );
    // An operator timeline out of order names its entry.
    let model = common::model();
    let bad = hold(
        "sea_state = \"calm\"",
        5.0,
        "[[operator]]\ntime_s = 0.5\nbuttons = []\n",
    );
    let e = Scenario::parse(&model, "bad", "bad.toml", &bad, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("bad.toml:")
            && e.contains("operator entry 2: time_s = 0.5: must not be before the entry before it"),
        "{e}"
    );
    let bad = hold(
        "sea_state = \"calm\"",
        5.0,
        "[[operator]]\ntime_s = 2.0\nbuttons = [\"hover\"]\n",
    );
    let e = Scenario::parse(&model, "bad", "bad.toml", &bad, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown button \"hover\""), "{e}");
}

/// The luff A pressure's oscillation in the slow lowering: (frequency Hz, amplitude bar).
fn lowering_oscillation(model: &Model, pressure_feedback: bool, valve_hz: f64) -> (f64, f64) {
    let c = gangway::studies::pressure_feedback::case(
        model,
        "pressure-feedback",
        valve_hz,
        pressure_feedback,
    )
    .unwrap();
    (c.frequency_hz, c.amplitude_bar)
}

#[test]
fn the_slowly_lowered_boom_rings_at_the_mechanical_hydraulic_frequency_of_eq_2_76() {
    // Without pressure feedback the boom on its oil column oscillates while lowering slowly
    // (section 4.3: "about 3 Hz"); the PLC's ω_mh (eq. 2.76-2.77, from the data sheet)
    // predicts the multibody's frequency.
    let model = common::model();
    let (f, amplitude) = lowering_oscillation(&model, false, 5.0);
    let d = PlcDesign::from_model(&model).unwrap();
    let f_mh = d.luff_natural_frequency_rad_s / std::f64::consts::TAU;
    assert!(
        amplitude > 10.0,
        "no oscillation to speak of: {amplitude} bar"
    );
    // Measured 3.20 Hz against ω_mh's 2.89 Hz at the parked pose: 10.7 % apart (the
    // lowering boom is below parked, and the lines add compliance); allowed 15 %.
    common::assert_rel("oscillation frequency, Hz", f, f_mh, 0.15);
}

#[test]
fn pressure_feedback_removes_the_lowering_oscillation_with_the_15_hz_valve_and_halves_it_at_5_hz() {
    // Section 4.3, fig. 4.8: with the 15 Hz valve the oscillation is "virtually eliminated",
    // with 5 Hz it is "marginal".
    let model = common::model();
    let (_, off_5) = lowering_oscillation(&model, false, 5.0);
    let (_, on_5) = lowering_oscillation(&model, true, 5.0);
    let (_, off_15) = lowering_oscillation(&model, false, 15.0);
    let (_, on_15) = lowering_oscillation(&model, true, 15.0);
    assert!(
        on_15 < 0.01 * off_15,
        "15 Hz: {on_15} bar with, {off_15} bar without"
    );
    assert!(
        on_5 < 0.5 * off_5,
        "5 Hz: {on_5} bar with, {off_5} bar without"
    );
    assert!(
        on_5 > 10.0 * on_15,
        "5 Hz is marginal: {on_5} bar against {on_15} bar"
    );
}

#[test]
fn pressure_feedback_adds_damping_the_ring_down_decays_faster() {
    // Once the lowering stops, the boom rings down; the logarithmic decrement of the luff
    // pressure's peaks is the damping. Pressure feedback must triple it, near enough (2.5x).
    let model = common::model();
    let case = |pf| {
        gangway::studies::pressure_feedback::case(&model, "pressure-feedback", 5.0, pf).unwrap()
    };
    let off = case(false)
        .log_decrement
        .expect("without feedback it rings for several periods");
    // With the spec's 5 Hz valve the feedback's ring-down still has peaks to measure: the
    // README's 1.30 against 0.45, "triples" it.
    let on = case(true)
        .log_decrement
        .expect("with the 5 Hz valve the feedback's ring-down has peaks to measure");
    assert!(off > 0.0, "a decaying ring-down: {off}");
    assert!(
        on > 2.5 * off,
        "log decrement {on} with feedback, {off} without"
    );
}

/// The luff's AMC command (P + feed-forward) after each plant step, with the mode.
#[derive(Default)]
struct LuffCommand {
    commands: gangway::control::CommandFrame,
    rows: Vec<(f64, gangway::control::Mode, f64)>,
}

impl gangway::runtime::runner::Sink for LuffCommand {
    fn observe_control(
        &mut self,
        c: &gangway::control::CommandFrame,
        _: &[gangway::control::ModeEvent],
    ) -> gangway::Result<()> {
        self.commands = *c;
        Ok(())
    }

    fn observe(
        &mut self,
        out: &gangway::sim::simulation::Outputs,
    ) -> gangway::Result<gangway::runtime::runner::Flow> {
        if let Some(st) = self.commands.status {
            let p = st.parts.luff;
            self.rows
                .push((out.time_s, st.mode, p.proportional + p.feed_forward));
        }
        Ok(gangway::runtime::runner::Flow::Continue)
    }
}

#[test]
fn amc_is_entered_without_a_jump_in_the_valve_command() {
    // Entered at mid-wave in severe heave, where the vessel moves fastest (0.94 m/s): the
    // whole compensation would be a luff command near 0.4 at once; the entry ramp starts it
    // from zero and grows it no faster than the ramp allows.
    let model = common::model();
    let text = hold("sea_state = \"severe\"", 14.0, "").replace("time_s = 1.0", "time_s = 10.0");
    let scenario = Scenario::parse(&model, "entry", "entry.toml", &text, None).unwrap();
    let mut sink = LuffCommand::default();
    common::run_with(&model, &scenario, &mut sink);
    let amc: Vec<_> = sink
        .rows
        .iter()
        .filter(|r| r.1 == gangway::control::Mode::Amc)
        .collect();
    let entry_s = amc[0].0;
    let full = amc.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
    assert!(full > 0.2, "the compensation is large here: {full}");
    let ramp_s = model.control.setpoint.entry_ramp_s;
    assert!(
        amc[0].2.abs() < 0.01 * full,
        "first AMC command {}",
        amc[0].2
    );
    for w in amc.windows(2) {
        let (dt, du) = (w[1].0 - w[0].0, (w[1].2 - w[0].2).abs());
        assert!(
            du <= 2.0 * full * dt / ramp_s + 0.01,
            "a jump of {du} at {} s (entry at {entry_s} s)",
            w[1].0
        );
    }
}
