//! Faults, alarms and the safety logic (issue 13): each shipped fault scenario raises its
//! alarms in order and within their bounds and ends in the safe state it promises; the
//! physics behind three of them against hand calculations; bad fault entries.

mod common;
mod readback;

use std::sync::atomic::AtomicBool;

use gangway::base::axis::{Axis, PerAxis};
use gangway::control::{Alarm, CommandFrame, Mode, ModeEvent};
use gangway::runtime::runner::{Flow, Sink};
use gangway::scenario::{Overrides, Scenario, EMBEDDED};
use gangway::sim::simulation::Outputs;
use gangway::studies::run::{run, RunOptions};
use gangway::Error;
use hydraulics::LinePoint;
use nalgebra::Vector3;
use readback::Readback;

/// One plant step, as the tests need it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Row {
    t: f64,
    mode: Option<Mode>,
    valves: PerAxis<f64>,
    brakes_commanded: PerAxis<bool>,
    brakes_engaged: PerAxis<bool>,
    q: [f64; 3],
    supply_pa: f64,
    luff_a_pa: f64,
    luff_stroke_m: f64,
    luff_stroke_rate_m_s: f64,
    leak_m3_s: f64,
    contact_n: Vector3<f64>,
    /// The contact force's moment about the slew axis (vessel z through the slew
    /// bearing), from the tip's position relative to the slew axis, in N·m.
    contact_slew_moment_n_m: f64,
    /// The tip's horizontal distance from the slew axis, in m.
    reach_m: f64,
    slew_hold_n_m: f64,
    /// The slew's whole pressure effort (motor, stops and brake), and its Coulomb friction
    /// bound, at the slew ring, in N·m.
    slew_effort_n_m: f64,
    slew_friction_n_m: f64,
    /// The plant's true hover error against the PLC's setpoint, in m.
    hover_error_m: Option<f64>,
    finite: bool,
}

#[derive(Default)]
struct Trace {
    rows: Vec<Row>,
    alarms: Vec<Alarm>,
    commands: CommandFrame,
}

impl Sink for Trace {
    fn observe_control(&mut self, commands: &CommandFrame, _: &[ModeEvent]) -> gangway::Result<()> {
        self.commands = *commands;
        Ok(())
    }
    fn observe_alarms(&mut self, alarms: &[Alarm]) -> gangway::Result<()> {
        self.alarms.extend_from_slice(alarms);
        Ok(())
    }
    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        let c = &self.commands;
        let luff = out.circuit(Axis::Luff);
        let q = out.joints.positions.as_vector();
        let tip = out.tip.position_m;
        let v = &out.vessel;
        // The slew axis: the vessel's z through the slew bearing, found from the mechanism's
        // first actuated joint at the vessel's pose.
        let poses = out.mechanism.link_poses(&out.joints.positions);
        let slew = out
            .mechanism
            .joint_frame(out.mechanism.actuated[0], &poses)
            .translation
            .vector;
        let origin = v.position_m + v.attitude * slew;
        let r = v.attitude.inverse() * (tip - origin);
        let f = v.attitude.inverse() * out.contact.force_n;
        let moment = r.cross(&f).z;
        self.rows.push(Row {
            t: out.time_s,
            mode: c.status.map(|s| s.mode),
            valves: c.valves,
            brakes_commanded: c.brakes,
            brakes_engaged: out.brakes_engaged,
            q: [q[0], q[1], q[2]],
            supply_pa: {
                // One power unit feeds the three circuits: each sees its supply.
                for (_, c) in out.hydraulics().iter() {
                    assert_eq!(c.supply_pressure_pa, out.supply_pressure_pa);
                }
                out.supply_pressure_pa
            },
            luff_a_pa: luff.actuator_a_pressure_pa(),
            luff_stroke_m: out.motions.luff.position,
            luff_stroke_rate_m_s: out.motions.luff.velocity,
            leak_m3_s: luff.leak_flow_m3_s(LinePoint::ActuatorA),
            contact_n: out.contact.force_n,
            contact_slew_moment_n_m: moment,
            reach_m: (r.x * r.x + r.y * r.y).sqrt(),
            slew_hold_n_m: out.hold_loads.slew,
            slew_effort_n_m: out.efforts.slew.pressure_effort,
            slew_friction_n_m: out.efforts.slew.coulomb_friction,
            hover_error_m: gangway::runtime::hover::hover_error_m(out, c),
            finite: q.iter().all(|x| x.is_finite())
                && Axis::ALL.iter().all(|a| c.valves[*a].is_finite()),
        });
        Ok(Flow::Continue)
    }
}

fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::model(), name).unwrap()
}

fn trace(s: &Scenario) -> Trace {
    trace_with(&common::model(), s)
}

fn trace_with(model: &gangway::Model, s: &Scenario) -> Trace {
    let mut t = Trace::default();
    let stop = AtomicBool::new(false);
    let summary = run(
        model,
        s,
        RunOptions {
            realtime: false,
            sinks: vec![&mut t],
            stop: &stop,
            controller: None,
        },
    )
    .unwrap();
    assert_eq!(
        summary.alarms, t.alarms,
        "the summary lists the alarms in order"
    );
    t
}

fn lines(alarms: &[Alarm]) -> String {
    alarms
        .iter()
        .map(|a| a.line())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The first alarm from `source` whose message holds `text`.
fn find<'a>(alarms: &'a [Alarm], source: &str, text: &str) -> Option<&'a Alarm> {
    alarms
        .iter()
        .find(|a| a.source == source && a.message.contains(text))
}

/// What a fault scenario must show: alarms (source, text, raised within [lo, hi] s), in
/// this order; the mode at the end; the brakes that hold at the end.
struct Expect {
    name: &'static str,
    alarms: &'static [(&'static str, &'static str, f64, f64)],
    end_mode: Mode,
    end_brakes: [bool; 3],
}

const EXPECTED: &[Expect] = &[
    // Supply: 250 → 150 bar abs at τ = 1 s takes ln(249/149) = 0.514 s, plus 0.1 s held.
    Expect {
        name: "fault-supply-loss",
        alarms: &[
            ("plc.supply", "supply lost", 20.60, 20.63),
            ("plc.safety", "safe state", 20.60, 20.63),
        ],
        end_mode: Mode::Safe,
        end_brakes: [true, false, true],
    },
    Expect {
        name: "fault-hose-burst",
        alarms: &[
            ("plant.hover", "hover error", 10.0, 11.0),
            ("plc.following", "luff not following", 10.0, 11.0),
            ("plc.safety", "safe state", 10.0, 11.0),
        ],
        end_mode: Mode::Safe,
        end_brakes: [true, false, true],
    },
    Expect {
        name: "fault-valve-stuck",
        alarms: &[
            // Stuck at the opening the operator drives out with: nothing to see until the
            // command changes at 20 s.
            ("plc.following", "telescope not following", 20.0, 21.0),
            ("plc.safety", "safe state", 20.0, 21.0),
        ],
        end_mode: Mode::Safe,
        end_brakes: [true, false, true],
    },
    // The NaN at once; the heave drift at 5 cm/s passes the 5 cm consistency limit of the
    // 2 s window after −2 ln(1 − 0.05/(0.05·2)) = 1.39 s.
    Expect {
        name: "fault-sensor",
        alarms: &[
            ("plc.sensor", "luff_a_pressure_bar reads NaN", 12.0, 12.002),
            ("plc.sensor", "luff_a_pressure_bar cleared", 14.0, 16.1),
            ("plc.sensor", "heave_m disagrees", 21.2, 21.6),
            ("plc.safety", "safe state", 21.2, 21.6),
        ],
        end_mode: Mode::Safe,
        end_brakes: [true, false, true],
    },
    Expect {
        name: "fault-telescope-jam",
        alarms: &[
            ("plc.following", "telescope not following", 17.0, 17.5),
            ("plc.safety", "safe state", 17.0, 17.5),
        ],
        end_mode: Mode::Safe,
        end_brakes: [true, false, true],
    },
    // The PLC's 20 ms without a new frame, then the plant's 50 ms watchdog (+ one cycle);
    // the link back at 22 s, the reset at 26 s.
    Expect {
        name: "fault-link-loss",
        alarms: &[
            ("plc.link", "link lost", 20.020, 20.023),
            ("plc.safety", "safe state", 20.020, 20.023),
            ("plant.watchdog", "no command frame", 20.050, 20.055),
            ("plc.link", "cleared", 22.0, 22.003),
            ("plant.watchdog", "cleared", 22.0, 22.003),
            ("plc.safety", "safe state cleared", 26.0, 26.002),
        ],
        end_mode: Mode::Manual,
        end_brakes: [false, false, false],
    },
    Expect {
        name: "fault-brake-fail",
        alarms: &[
            ("plc.supply", "supply lost", 10.2, 10.5),
            ("plc.safety", "safe state", 10.2, 10.5),
            (
                "plant.brake",
                "slew brake applied but not holding",
                10.2,
                10.6,
            ),
        ],
        end_mode: Mode::Safe,
        end_brakes: [false, false, true],
    },
    // The IMCA case: the jam at 80 s, the motion check's alarm within 1 s.
    Expect {
        name: "imca-telescope-jam",
        alarms: &[
            (
                "plc.following",
                "telescope not following in bumper mode",
                80.0,
                83.0,
            ),
            ("plc.safety", "safe state", 80.0, 83.0),
            ("plant.contact", "above", 80.0, 100.0),
        ],
        end_mode: Mode::Safe,
        end_brakes: [true, false, true],
    },
];

#[test]
fn every_fault_scenario_raises_its_alarms_in_order_and_ends_in_its_safe_state() {
    let shipped: Vec<&str> = EMBEDDED.iter().map(|(n, _)| *n).collect();
    for kind in gangway::runtime::faults::fields::FAULT_KINDS {
        assert!(
            EXPECTED.iter().any(|e| {
                let s = scenario(e.name);
                s.faults().iter().any(|f| f.kind.name() == *kind)
            }),
            "no shipped scenario for fault kind {kind}"
        );
    }
    for e in EXPECTED {
        assert!(shipped.contains(&e.name), "{} is not shipped", e.name);
        let t = trace(&scenario(e.name));
        let all = lines(&t.alarms);
        let mut last = 0;
        for (source, text, lo, hi) in e.alarms {
            let k = t.alarms[last..]
                .iter()
                .position(|a| a.source == *source && a.message.contains(text))
                .map(|k| k + last)
                .unwrap_or_else(|| {
                    panic!(
                        "{}: no {source} \"{text}\" after alarm {last}:\n{all}",
                        e.name
                    )
                });
            let a = &t.alarms[k];
            assert!(
                (*lo..=*hi).contains(&a.time_s),
                "{}: {} at {} s, outside [{lo}, {hi}] s:\n{all}",
                e.name,
                a.message,
                a.time_s
            );
            last = k + 1;
        }
        let end = t.rows.last().unwrap();
        assert_eq!(
            end.mode,
            Some(e.end_mode),
            "{}: the mode at the end:\n{all}",
            e.name
        );
        assert_eq!(
            end.brakes_engaged.into_array(),
            e.end_brakes,
            "{}: the brakes at the end",
            e.name
        );
        if e.end_mode == Mode::Safe {
            assert_eq!(end.valves, PerAxis::default(), "{}: valves neutral", e.name);
        }
        assert!(
            t.rows.iter().all(|r| r.finite),
            "{}: something not finite",
            e.name
        );
    }
}

/// The supply line bleeds as exp(−t/τ) (the implicit Euler step within h/τ of it), and the
/// counterbalance valve holds the luffing once the safe state has closed its valve.
#[test]
fn a_lost_supply_decays_exponentially_and_the_luffing_is_held() {
    let s = scenario("fault-supply-loss");
    let t = trace(&s);
    let (p0, pt, tau, at) = (250.0e5, 1.0e5, 1.0, 20.0);
    let h = s.stepping().hydraulic_step_s();
    for r in t.rows.iter().filter(|r| r.t > at && r.t < at + 5.0) {
        let exact = pt + (p0 - pt) * (-(r.t - at) / tau).exp();
        // Implicit Euler's error after n steps of h: about n (h/τ)²/2 of the excess.
        let n = (r.t - at) / h;
        let allowed = (p0 - pt) * (n * (h / tau).powi(2) + 1e-9) + 1.0;
        common::assert_abs(
            &format!("supply at {:.3} s", r.t),
            r.supply_pa,
            exact,
            allowed,
            "Pa",
        );
    }
    let safe = t.rows.iter().find(|r| r.mode == Some(Mode::Safe)).unwrap();
    let end = t.rows.last().unwrap();
    common::assert_abs(
        "luff drift in the safe state",
        end.q[1] - safe.q[1],
        0.0,
        1e-3,
        "rad",
    );
}

/// In the safe state the only way out of the burst chamber is the hole: the volume the
/// piston gives up is what C_d A √(2Δp/ρ), by hand, lets out, less what the oil's
/// compression gives back.
#[test]
fn a_burst_hose_empties_the_chamber_at_the_orifice_flow() {
    let t = trace(&scenario("fault-hose-burst"));
    let (d, cd, rho, tank) = (8.0e-3, 0.61, 870.0, 1.0e5);
    let hole = cd * std::f64::consts::PI * d * d / 4.0;
    let piston = std::f64::consts::PI * 0.25f64.powi(2) / 4.0;
    let safe = t
        .rows
        .iter()
        .position(|r| r.mode == Some(Mode::Safe))
        .unwrap();
    // A second into the safe state, for a second, while the boom sinks.
    let t0 = t.rows[safe].t + 1.0;
    let window: Vec<&Row> = t
        .rows
        .iter()
        .filter(|r| r.t >= t0 && r.t < t0 + 1.0 && r.luff_stroke_rate_m_s < 0.0)
        .collect();
    assert!(
        window.len() > 100,
        "the boom sinks after the safe state: {} steps",
        window.len()
    );
    let dt = t.rows[1].t - t.rows[0].t;
    let hand: f64 = window
        .iter()
        .map(|r| hole * (2.0 * (r.luff_a_pa - tank).max(0.0) / rho).sqrt() * dt)
        .sum();
    let piston_volume: f64 = window
        .iter()
        .map(|r| -piston * r.luff_stroke_rate_m_s * dt)
        .sum();
    let (first, last) = (window[0], window[window.len() - 1]);
    // The chamber's oil decompressing: V/β Δp with V ≤ A × (stroke + 0.1 m of lines).
    let volume = piston * (first.luff_stroke_m + 0.1);
    let decompression = volume / 875e6 * (first.luff_a_pa - last.luff_a_pa);
    common::assert_rel(
        "volume out of the hole against the piston's",
        hand,
        piston_volume + decompression,
        0.05,
    );
    assert!(
        decompression.abs() < 0.1 * hand,
        "the compression term is small: {decompression} of {hand} m³"
    );
    // The circuit's own hole agrees with the hand formula where the law is turbulent.
    let r = window[window.len() / 2];
    common::assert_rel(
        "leak flow against C_d A sqrt(2 dp / rho)",
        r.leak_m3_s,
        hole * (2.0 * (r.luff_a_pa - tank) / rho).sqrt(),
        0.01,
    );
}

/// IMCA 23/25: with the telescope jammed against the tower and the slew braked, the slew
/// brake carries the contact force's moment about the slew axis (its friction on the lever
/// of the reach), and the slew does not drift: it moves by at most that moment over the
/// brake's stiffness.
#[test]
fn the_imca_jam_loads_the_slew_brake_with_the_friction_lever_and_the_slew_holds() {
    let model = common::model();
    let t = trace(&scenario("imca-telescope-jam"));
    let safe = t
        .rows
        .iter()
        .position(|r| r.mode == Some(Mode::Safe))
        .unwrap();
    let braked: Vec<&Row> = t.rows[safe + 500..]
        .iter()
        .filter(|r| r.brakes_engaged.slew)
        .collect();
    assert!(braked.len() > 5000, "{} braked steps", braked.len());
    let peak_force = braked
        .iter()
        .map(|r| r.contact_n.norm())
        .fold(0.0, f64::max);
    assert!(
        peak_force > 6000.0,
        "the jammed tip is pressed: {peak_force} N"
    );
    // The moment balance of the braked slew: brake torque = −(r × F)·z, to within the
    // vessel's accelerations on the slew's inertia (RMS over the braked stretch).
    let rms = |f: &dyn Fn(&Row) -> f64| {
        (braked.iter().map(|r| f(r).powi(2)).sum::<f64>() / braked.len() as f64).sqrt()
    };
    let moment = rms(&|r| r.contact_slew_moment_n_m);
    let residual = rms(&|r| r.slew_effort_n_m + r.contact_slew_moment_n_m);
    let friction = rms(&|r| r.slew_friction_n_m);
    let brake = rms(&|r| r.slew_hold_n_m);
    assert!(
        moment > 1.0e3,
        "the contact turns the slew: {moment} N·m RMS"
    );
    // The brake and the locked motor share the moment (measured: 161 of 224 kN·m RMS on the
    // brake); what is left is the slew's Coulomb friction (19 kN·m RMS), and the vessel's
    // small accelerations on the slew's inertia.
    assert!(
        residual < friction + 0.05 * moment,
        "slew effort against the contact's moment: residual {residual} N·m RMS, friction {friction}, moment {moment}"
    );
    assert!(
        brake > 0.5 * moment,
        "the brake carries most of it: {brake} of {moment} N·m"
    );
    // The friction lever: the moment never exceeds μ F_n R (R the tip's horizontal reach).
    let mu = model.params.contact.friction_coefficient;
    for r in &braked {
        assert!(
            r.contact_slew_moment_n_m.abs() <= mu * r.contact_n.norm() * r.reach_m * 1.001 + 1.0,
            "at {} s: {} N·m beyond μ F R = {mu} × {} N × {} m",
            r.t,
            r.contact_slew_moment_n_m,
            r.contact_n.norm(),
            r.reach_m
        );
    }
    // No free drift: the slew moves by at most the peak moment over the brake's stiffness.
    let k = model.params.brakes.slew_stiffness_n_m_per_rad;
    let peak_moment = braked
        .iter()
        .map(|r| r.contact_slew_moment_n_m.abs())
        .fold(0.0, f64::max);
    let drift = braked
        .iter()
        .map(|r| (r.q[0] - braked[0].q[0]).abs())
        .fold(0.0, f64::max);
    assert!(
        drift <= 2.0 * peak_moment / k + 1e-5,
        "slew drift {drift} rad against {peak_moment} N·m / {k} N·m/rad"
    );
}

/// A failed slew brake does not hold: the safe state applies it, it carries nothing and the
/// locked slew motor carries the heel's gravity torque; in the same run with a working brake
/// the brake takes its share.
#[test]
fn a_failed_brake_carries_nothing_where_a_working_one_takes_the_load() {
    let model = common::model();
    let (_, text) = EMBEDDED
        .iter()
        .find(|(n, _)| *n == "fault-brake-fail")
        .unwrap();
    let working = text.replace(
        "[[faults]]\nat_s = 1.0\nkind = \"brake_fail\"\naxis = \"slew\"\n",
        "",
    );
    assert_ne!(&working, text);
    let hold = |text: &str| {
        let s = Scenario::parse(&model, "brake", "brake.toml", text, None).unwrap();
        let t = trace(&s);
        let end = *t.rows.last().unwrap();
        assert!(
            end.brakes_commanded.slew,
            "the safe state applies the slew brake"
        );
        (end.brakes_engaged.slew, end.slew_hold_n_m.abs(), t.alarms)
    };
    let (failed_engaged, failed_hold, failed_alarms) = hold(text);
    let (working_engaged, _, working_alarms) = hold(&working);
    assert!(
        !failed_engaged && failed_hold == 0.0,
        "{failed_hold} N·m on a failed brake"
    );
    assert!(working_engaged, "a working brake engages");
    assert!(find(&failed_alarms, "plant.brake", "not holding").is_some());
    assert!(
        find(&working_alarms, "plant.brake", "").is_none(),
        "{}",
        lines(&working_alarms)
    );
}

/// The IMCA bound: wherever in the surge's period (0.07π rad/s, 28.6 s: the surge is what
/// the force loop's telescope follows) the telescope jams in bumper mode, the control
/// system alarms within 4 s; measured over eight phases an eighth of the period apart,
/// the slowest where the vessel's surge turns and the commands are small (the motion check
/// judges only windows that ask for at least 0.05 of the telescope's full speed).
#[test]
fn the_imca_jam_alarms_within_its_bound_at_every_phase_of_the_wave() {
    let model = common::model();
    let (_, text) = EMBEDDED
        .iter()
        .find(|(n, _)| *n == "imca-telescope-jam")
        .unwrap();
    let surge = &model.params.sea_states["normal"].surge_m[0];
    let period = std::f64::consts::TAU / surge.frequency_rad_s;
    let mut delays = Vec::new();
    for k in 0..8 {
        let at = 70.0 + k as f64 * period / 8.0;
        let jammed = text.replace("at_s = 80.0", &format!("at_s = {at}"));
        assert_ne!(&jammed, text);
        let s = Scenario::parse(&model, "imca", "imca.toml", &jammed, None).unwrap();
        let t = trace(&s);
        let a = find(
            &t.alarms,
            "plc.following",
            "telescope not following in bumper mode",
        )
        .unwrap_or_else(|| panic!("jam at {at} s:\n{}", lines(&t.alarms)));
        delays.push(a.time_s - at);
    }
    eprintln!("IMCA jam: alarm after {delays:.2?} s over eight phases");
    // 0.48-3.87 s: the slowest two where the jam comes 1.4 s before the surge turns, when
    // the force loop's commands stay below the motion check's 0.05 of full speed.
    assert!(delays.iter().all(|d| (0.0..=4.0).contains(d)), "{delays:?}");
}

/// The emergency disconnect: the warning at the press, no retraction during the 5 s
/// warning, then the radius in at 0.3 m/s (2.35 m of telescope in 7.8 s) with the tip still
/// compensated, and AMC hovering clear at the end.
#[test]
fn the_emergency_disconnect_warns_then_retracts_and_hovers_clear() {
    let model = common::model();
    let s = scenario("emergency-disconnect");
    let sf = model.control.safety;
    let t = trace(&s);
    let all = lines(&t.alarms);
    let press = 85.0;
    let warn = find(&t.alarms, "plc.safety", "retraction in 5.0 s, stand clear").expect(&all);
    common::assert_abs("warning at the press", warn.time_s, press, 1e-3, "s");
    let retract = find(&t.alarms, "plc.safety", "retracting").expect(&all);
    common::assert_abs(
        "retraction after the warning",
        retract.time_s,
        press + sf.pre_warning_s,
        2e-3,
        "s",
    );
    let done = find(&t.alarms, "plc.safety", "retracted").expect(&all);
    let at = |time: f64| {
        *t.rows
            .iter()
            .min_by(|a, b| (a.t - time).abs().total_cmp(&(b.t - time).abs()))
            .unwrap()
    };
    // The warning holds the tip where it is, landed: the contact holds throughout (the
    // telescope moves only to compensate the vessel's surge); the retraction lifts it off.
    let (before, started) = (at(press), at(retract.time_s));
    let warning: Vec<&Row> = t
        .rows
        .iter()
        .filter(|r| r.t >= press && r.t < retract.time_s)
        .collect();
    let least = warning
        .iter()
        .map(|r| r.contact_n.norm())
        .fold(f64::INFINITY, f64::min);
    assert!(
        least > 0.0 && before.contact_n.norm() > 0.0,
        "landed through the warning: {least} N"
    );
    let off = t
        .rows
        .iter()
        .find(|r| r.t > retract.time_s && r.contact_n.norm() == 0.0)
        .unwrap();
    assert!(
        off.t - retract.time_s < 1.0,
        "off the tower {} s into the retraction",
        off.t - retract.time_s
    );
    // The retraction: the telescope in to its end at about the retraction speed (the
    // vessel's surge, 0.25 m at 20 s, rides on it).
    let end = at(done.time_s);
    assert!(
        end.q[2] <= sf.retracted_m + 1e-3,
        "telescope {} m at the end",
        end.q[2]
    );
    let speed = (started.q[2] - end.q[2]) / (done.time_s - retract.time_s);
    common::assert_rel("retraction speed", speed, sf.retract_speed_m_s, 0.25);
    assert!(
        find(&t.alarms, "plant.hover", "").is_none(),
        "the tip stays compensated:\n{all}"
    );
    let last = t.rows.last().unwrap();
    assert_eq!(last.mode, Some(Mode::Amc));
    assert_eq!(last.contact_n.norm(), 0.0, "clear of the tower");
}

/// The stow advisory, each of its three causes: a roll beyond 5° (at once, in any mode); a
/// heave beyond 80 % of what the luffing can compensate, L3 sin(15°) = 5.17 m (the spec's
/// severe sea, 3 m, its own design case, does not advise); and the measured hover error
/// beyond 70 mm for 1 s in AMC.
#[test]
fn a_sea_beyond_the_limits_advises_stowing() {
    let model = common::model();
    let text = "duration_s = 2.0\ndynamics = \"equivalent\"\ncontrol = \"plc\"\n[vessel]\nsea_state = \"calm\"\nheel_deg = 6.0\n";
    let s = Scenario::parse(&model, "heeled", "heeled.toml", text, None).unwrap();
    let t = trace(&s);
    let a = find(&t.alarms, "plc.safety", "stow advised: roll 6.0 deg")
        .unwrap_or_else(|| panic!("{}", lines(&t.alarms)));
    assert!(a.time_s < 0.01, "at {} s", a.time_s);
    let level = text.replace("heel_deg = 6.0", "heel_deg = 4.0");
    let s = Scenario::parse(&model, "level", "level.toml", &level, None).unwrap();
    assert!(find(&trace(&s).alarms, "plc.safety", "stow").is_none());

    // Heave: the limit by hand from Table 2.1 and the URDF's luff limit.
    let limit = 0.8 * 19.960 * 15f64.to_radians().sin();
    let heave = |amplitude: f64| {
        let mut m = common::model();
        m.params.sea_states.insert(
            "swell".into(),
            toml::from_str(&format!(
                "heave_m = [{{ amplitude = {amplitude}, frequency_rad_s = 0.2 }}]"
            ))
            .unwrap(),
        );
        let text = "duration_s = 12.0\ndynamics = \"equivalent\"\ncontrol = \"plc\"\n[vessel]\nsea_state = \"swell\"\n";
        let s = Scenario::parse(&m, "swell", "swell.toml", text, None).unwrap();
        trace_with(&m, &s).alarms
    };
    let high = heave(limit + 0.3);
    let a = find(&high, "plc.safety", "stow advised: heave")
        .unwrap_or_else(|| panic!("{}", lines(&high)));
    // sin(0.2 t) passes limit / (limit + 0.3) at t = asin(...)/0.2; the PLC sees it in the
    // cycle that reads the plant step it falls in (the plant steps at its first tick).
    let crossing = (limit / (limit + 0.3)).asin() / 0.2;
    assert!(
        (crossing - 0.002..crossing + 0.01).contains(&a.time_s),
        "{} (the heave passes {limit:.2} m at {crossing:.3} s)",
        a.line()
    );
    assert!(a.message.contains(&format!("{limit:.2} m")), "{}", a.line());
    assert!(find(&heave(3.0), "plc.safety", "stow").is_none());

    // Hover: the luff valve stuck in AMC on the spec's normal waves, the following check
    // set out of the way: the measured error passes 70 mm and, a second later, advises.
    // The spec's controller, whose error passes 70 mm once (under the shipped one the
    // advisory came 1.2 s after the plant's error first passed 70 mm: the PLC's measure
    // dipped under it in between, and the 1 s hold started again).
    let mut m = common::spec_model();
    m.control.supervision.following_error = [1.0, 1.0, 10.0];
    let text = "duration_s = 12.0\ndynamics = \"multibody\"\ncontrol = \"plc\"\n[vessel]\nsea_state = \"normal\"\n[initial]\ntelescope_m = 1.5\n[[operator]]\ntime_s = 1.0\nbuttons = [\"amc\"]\n[[faults]]\nat_s = 5.0\nkind = \"valve_stuck\"\naxis = \"luff\"\n";
    let s = Scenario::parse(&m, "stuck", "stuck.toml", text, None).unwrap();
    let t = trace_with(&m, &s);
    let a = find(&t.alarms, "plc.safety", "stow advised: hover error")
        .unwrap_or_else(|| panic!("{}", lines(&t.alarms)));
    // When the plant's true error (the PLC's measure differs by its encoders' rounding)
    // first passed 70 mm.
    let passed = t
        .rows
        .iter()
        .find(|r| r.t > 5.0 && r.hover_error_m.is_some_and(|e| e > 0.07))
        .expect("the error passes 70 mm")
        .t;
    assert!(
        (passed + 1.0 - 0.01..passed + 1.0 + 0.02).contains(&a.time_s),
        "{} (70 mm passed at {passed} s)",
        a.line()
    );
    assert_eq!(a.severity, gangway::control::Severity::Warning);
}

/// The recordings of the fault scenarios read back complete: every alarm at its time in
/// the text log at `alarms`, and the plots to the scenario's end.
#[test]
fn the_fault_scenarios_recordings_read_back_complete() {
    let model = common::model();
    let names = EXPECTED
        .iter()
        .map(|e| e.name)
        .chain(["emergency-disconnect"]);
    for name in names {
        // Plots at 20 Hz: a minimum and a maximum every 50 plant steps of 2 ms.
        let s = Scenario::load_with(&model, name, Overrides::new().plots_hz(20.0)).unwrap();
        assert_eq!(s.plots().every_steps, 50);
        let out = std::env::temp_dir().join(format!("gangway-faults-{name}.rrd"));
        let (r, summary) = readback::record(&model, &s, &out);
        drop(r);
        let rec = Readback::open(&out);
        // Each alarm, in order, on the timeline at its simulated time, with its severity as
        // the text log's level, and its source and message in the text.
        let texts = rec.rows::<rerun::components::Text>("/alarms", "text");
        let levels = rec.rows::<rerun::components::TextLogLevel>("/alarms", "level");
        assert_eq!(texts.len(), summary.alarms.len(), "{name}: {texts:?}");
        assert_eq!(levels.len(), texts.len(), "{name}");
        for ((a, (t, text)), (tl, level)) in summary.alarms.iter().zip(&texts).zip(&levels) {
            common::assert_abs(&format!("{name}: {}", a.line()), *t, a.time_s, 1e-9, "s");
            assert_eq!(t, tl);
            assert_eq!(
                level[0].as_str(),
                a.severity.level(),
                "{name}: {}",
                a.line()
            );
            let text = text[0].0.to_string();
            assert!(
                text.contains(a.source) && text.contains(&a.message),
                "{name}: {text} for {}",
                a.line()
            );
        }
        let mode = rec.series("/control/mode", 0);
        let last = mode.last().map_or(0.0, |(t, _)| *t);
        assert!(
            last >= s.duration_s() - 0.1 - 1e-9,
            "{name}: the plots end at {last} s of {} s",
            s.duration_s()
        );
        let _ = std::fs::remove_file(&out);
    }
}

/// The same faults (noise included) give the same run, bit for bit.
#[test]
fn a_fault_run_is_deterministic() {
    let model = common::model();
    let (_, text) = EMBEDDED.iter().find(|(n, _)| *n == "fault-sensor").unwrap();
    let noisy = format!(
        "{text}\n[[faults]]\nat_s = 6.0\nuntil_s = 9.0\nkind = \"sensor\"\nchannel = \"slew_a_pressure_bar\"\nmode = \"noise\"\nnoise_std = 0.5\nseed = 7\n"
    );
    let s = Scenario::parse(&model, "noisy", "noisy.toml", &noisy, None).unwrap();
    let (a, b) = (trace(&s), trace(&s));
    assert_eq!(a.alarms, b.alarms);
    assert_eq!(a.rows, b.rows);
    assert!(
        find(&a.alarms, "plc.sensor", "slew_a_pressure_bar").is_none(),
        "0.5 bar of noise is plausible:\n{}",
        lines(&a.alarms)
    );
}

fn error(text: &str) -> String {
    let model = common::model();
    match Scenario::parse(&model, "bad", "bad.toml", text, None) {
        Err(e @ Error::Syntax { .. }) => e.to_string(),
        other => panic!(
            "expected a syntax error, got {:?}",
            other.map(|s| s.name().to_string())
        ),
    }
}

#[test]
fn bad_fault_entries_name_the_file_line_and_field() {
    let head = "duration_s = 30.0\ndynamics = \"multibody\"\ncontrol = \"plc\"\n[vessel]\nsea_state = \"calm\"\n";
    let case = |faults: &str, expect: &[&str]| {
        let text = format!("{head}{faults}");
        let e = error(&text);
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(e.starts_with("bad.toml:"), "{e}");
        for x in expect {
            assert!(e.contains(x), "{e:?} lacks {x:?}");
        }
        e
    };
    // Line 6 is the entry's header.
    let e = case(
        "[[faults]]\nat_s = 1.0\nkind = \"meteor\"\n",
        &["faults entry 1", "meteor"],
    );
    assert!(e.starts_with("bad.toml:6:"), "{e}");
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"supply_loss\"\ntime_constant_s = 1.0\ncolour = 3\n",
        &["colour"],
    );
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"supply_loss\"\n",
        &["time_constant_s"],
    );
    case(
        "[[faults]]\nat_s = 5.0\nuntil_s = 4.0\nkind = \"link_loss\"\n",
        &["until_s = 4", "after at_s = 5"],
    );
    case(
        "[[faults]]\nat_s = 40.0\nkind = \"link_loss\"\n",
        &["at_s = 40", "duration_s"],
    );
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"supply_loss\"\ntime_constant_s = -1.0\n",
        &["time_constant_s = -1"],
    );
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"brake_fail\"\naxis = \"luff\"\n",
        &["axis", "no brake"],
    );
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"sensor\"\nchannel = \"heave_m\"\nmode = \"drift\"\n",
        &["drift_per_s"],
    );
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"sensor\"\nchannel = \"heave_ft\"\nmode = \"nan\"\n",
        &["heave_ft"],
    );
    case(
        "[[faults]]\nat_s = 1.0\nkind = \"hose_burst\"\ncircuit = \"luff\"\nline = \"a\"\ndiameter_mm = nan\n",
        &["diameter_mm = NaN"],
    );
    // Two on one component that overlap: refused, naming both entries; apart: accepted.
    let e = case(
        "[[faults]]\nat_s = 1.0\nuntil_s = 5.0\nkind = \"valve_stuck\"\naxis = \"slew\"\n[[faults]]\nat_s = 4.0\nkind = \"valve_stuck\"\naxis = \"slew\"\n",
        &["faults entry 2", "overlaps entry 1", "slew valve"],
    );
    assert!(e.starts_with("bad.toml:11:"), "{e}");
    let apart = format!("{head}[[faults]]\nat_s = 1.0\nuntil_s = 5.0\nkind = \"valve_stuck\"\naxis = \"slew\"\n[[faults]]\nat_s = 5.0\nkind = \"valve_stuck\"\naxis = \"slew\"\n[[faults]]\nat_s = 2.0\nkind = \"valve_stuck\"\naxis = \"luff\"\n");
    let s = Scenario::parse(&common::model(), "ok", "ok.toml", &apart, None).unwrap();
    assert_eq!(s.faults().len(), 3);
}
