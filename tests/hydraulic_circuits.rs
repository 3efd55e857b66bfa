//! The gangway's three circuits (model/gangway.toml) on fixed equivalent loads, against
//! hand values, eq. 2.76-2.77, a fine-step reference and the spec's explicit update.

mod common;

use common::{assert_abs, assert_rel};
use gangway::params::Params;
use gangway::sim::hydraulic_circuits::Circuits;
use hydraulics::mass_load::MassLoad;
use hydraulics::{ActuatorMotion, Circuit, CircuitLayout, Integrator};

const BAR: f64 = 1e5;

fn circuits(params: &Params) -> Circuits {
    Circuits::from_params(params, "gangway.toml").unwrap()
}

/// Luffing on the parked equivalent mass: gravity on the cylinder through eq. 2.32,
/// the cylinder mass of eq. 2.44 (mass matrix at the parked pose).
struct LuffRig {
    circuit: Circuit,
    mass: MassLoad,
    gravity_force_n: f64,
}

impl LuffRig {
    fn new(params: &Params) -> LuffRig {
        let model = common::model();
        let luff = model.luff_geometry();
        let q = gangway::JointPositions::default();
        let mm = gangway::model::joint_space_dynamics::mass_matrix(&model.mechanism, &q);
        let g = gangway::model::joint_space_dynamics::vessel_gravity(0.0, 0.0, 9.81);
        let torque =
            gangway::model::joint_space_dynamics::gravity_load(&model.mechanism, &q, &g)[1];
        let gravity_force_n = luff.force_from_torque(torque, 0.0);
        let stroke = luff.length(0.0) - params.luffing.cylinder.retracted_length_m;
        let mut circuit = circuits(params).luff;
        circuit.preload(gravity_force_n);
        LuffRig {
            circuit,
            mass: MassLoad::new(luff.equivalent_mass(mm[(1, 1)], 0.0), stroke),
            gravity_force_n,
        }
    }

    fn step(&mut self, command: f64, dt: f64) {
        let motion = ActuatorMotion {
            position: self.mass.position,
            velocity: self.mass.velocity,
        };
        let load = self.circuit.actuator_load(&motion);
        self.mass.step_with(&load, -self.gravity_force_n, dt);
        let motion = ActuatorMotion {
            position: self.mass.position,
            velocity: self.mass.velocity,
        };
        self.circuit.step(command, motion, dt).unwrap();
    }
}

/// The spec's luffing verification (fig. 4.5): from the parked load, half command from
/// 1 s to 4 s, then centred. Returns the piston-side pressure at each step, in bar.
fn luff_step_response(
    params: &Params,
    dt: f64,
    integrator: Integrator,
    duration_s: f64,
) -> Vec<f64> {
    let mut rig = LuffRig::new(params);
    rig.circuit.set_integrator(integrator);
    let n = (duration_s / dt).round() as usize;
    (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            rig.step(if (1.0..4.0).contains(&t) { 0.5 } else { 0.0 }, dt);
            rig.circuit.actuator_a_pressure_pa() / BAR
        })
        .collect()
}

#[test]
fn parked_luff_chamber_pressure_is_the_hand_value_and_the_load_is_held() {
    let params = common::model().params;
    let mut rig = LuffRig::new(&params);
    let x0 = rig.mass.position;
    for _ in 0..10_000 {
        rig.step(0.0, 1e-3);
    }
    // 717 297.5 N·m / (dl/dθ = 2.1252 m) on A_A = π/4·0.25² with 1 bar tank on A_B.
    let a_a = std::f64::consts::FRAC_PI_4 * 0.25f64.powi(2);
    let a_b = a_a - std::f64::consts::FRAC_PI_4 * 0.175f64.powi(2);
    let hand = (717_297.5 / 2.125_202 + 1.0 * BAR * a_b) / a_a / BAR;
    // The hand lever is given to seven figures (5e-7); the 1 bar on B to the pascal.
    assert_rel(
        "p_A",
        rig.circuit.actuator_a_pressure_pa() / BAR,
        hand,
        1e-5,
    );
    // Held: the preload is exact, and the oil's compression for the friction band is
    // well under a micrometre of stroke.
    assert!(
        (rig.mass.position - x0).abs() < 1e-6,
        "drift {} m",
        rig.mass.position - x0
    );
    // The static force is p_A A_A − p_B A_B.
    let load = rig.circuit.actuator_load(&ActuatorMotion {
        position: x0,
        velocity: 0.0,
    });
    let p = rig.circuit.pressures();
    assert_rel("force", load.pressure_effort, p[3] * a_a - p[4] * a_b, 1e-9);
}

#[test]
fn counterbalance_drift_is_bounded_by_its_leakage() {
    let mut params = common::model().params;
    params.luffing.counterbalance.leakage_m3_s_pa = 0.01 / 60_000.0 / BAR;
    let mut rig = LuffRig::new(&params);
    for _ in 0..2000 {
        rig.step(0.0, 1e-3);
    }
    let (x0, p_a, p_valve) = (
        rig.mass.position,
        rig.circuit.actuator_a_pressure_pa(),
        rig.circuit.pressures()[1],
    );
    for _ in 0..10_000 {
        rig.step(0.0, 1e-3);
    }
    // Leakage 0.01 l/min/bar across the seat at (p_A − p_valve) out of A_A.
    let a_a = std::f64::consts::FRAC_PI_4 * 0.25f64.powi(2);
    let rate = 0.01 / 60_000.0 / BAR * (p_a - p_valve) / a_a;
    let drift = (x0 - rig.mass.position) / 10.0;
    // The law is linear in the pressure drop, which the 2.3 mm of drift changes by 0.003 %
    // (measured): 0.1 % leaves room for that and nothing for a valve that does not leak.
    assert_rel("drift rate", drift, rate, 1e-3);
}

#[test]
fn luffing_step_has_converged_at_the_default_step() {
    let params = common::model().params;
    let sim = params.simulation;
    let dt = sim.mechanics_step_s / sim.hydraulic_substeps as f64;
    // 12 s: after the stop at 4 s the boom bounces on chamber A until the void that formed
    // in B has filled from tank through the valve's underlap (by about 9.5 s).
    let fine = luff_step_response(&params, dt / 16.0, Integrator::default(), 12.0);
    let coarse = luff_step_response(&params, dt, Integrator::default(), 12.0);
    let peak = fine.iter().cloned().fold(0.0, f64::max);
    let worst = coarse
        .iter()
        .enumerate()
        .map(|(k, p)| (p - fine[(k + 1) * 16 - 1]).abs())
        .fold(0.0, f64::max);
    // Measured: 0.56 bar of the 161 bar peak (0.35 %), the settled pressure within 1e-7;
    // allowed: 1 % and 3e-7.
    assert!(
        worst < 0.01 * peak,
        "max error {worst} bar of peak {peak} bar"
    );
    let (settled, settled_fine) = (coarse.last().unwrap(), fine.last().unwrap());
    assert_rel("settled p_A", *settled, *settled_fine, 3e-7);
    assert!(peak > 100.0, "the step excites the load: peak {peak} bar");
}

#[test]
fn implicit_update_agrees_with_the_spec_explicit_update_at_a_tiny_step() {
    let params = common::model().params;
    let explicit = luff_step_response(&params, 1e-6, Integrator::Explicit, 1.6);
    let implicit = luff_step_response(&params, 1e-4, Integrator::default(), 1.6);
    let peak = explicit.iter().cloned().fold(0.0, f64::max);
    let worst = implicit
        .iter()
        .enumerate()
        .map(|(k, p)| (p - explicit[(k + 1) * 100 - 1]).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 0.01 * peak,
        "max difference {worst} bar of peak {peak} bar"
    );
}

#[test]
fn luffing_natural_frequency_matches_eq_2_76() {
    // Both chambers closed (zero lap), no friction, B preloaded so neither cavitates.
    let mut params = common::model().params;
    params.directional_valve.lap = 0.0;
    params.luffing.cylinder.pressure_friction_fraction = 0.0;
    params.luffing.cylinder.static_friction_pressure_pa = 0.0;
    let mut rig = LuffRig::new(&params);
    let cyl = &params.luffing.cylinder;
    let (a_a, a_b) = (cyl.piston_area_m2(), cyl.annulus_area_m2());
    let p_b = 20.0 * BAR;
    rig.circuit.set_all_pressures(p_b);
    rig.circuit
        .preload(rig.gravity_force_n + p_b * a_b - 1.0 * BAR * a_b); // A side for the load with B at p_b
    let mut circuit_p = rig.circuit.clone();
    circuit_p.set_all_pressures(p_b);
    rig.mass.velocity = 0.01;
    let dt = 1e-4;
    let mut crossings = vec![];
    let mut last = rig.mass.velocity;
    for k in 0..30_000 {
        rig.step(0.0, dt);
        let v = rig.mass.velocity;
        if last > 0.0 && v <= 0.0 {
            crossings.push(k as f64 * dt);
        }
        last = v;
    }
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // Eq. 2.76-2.77 with the chamber volumes plus dead volume at the parked stroke; line B
    // has no counterbalance valve, so its node also holds the valve block's volume.
    let x = rig.mass.position;
    let v_a = a_a * x + cyl.dead_volume_m3;
    let v_b = a_b * (cyl.stroke_m - x) + cyl.dead_volume_m3 + params.luffing.node_volume_m3;
    let beta = params.fluid.bulk_modulus_pa;
    let k_x = beta * a_a * a_a / v_a + beta * a_b * a_b / v_b;
    let f_hand = (k_x / rig.mass.mass).sqrt() / (2.0 * std::f64::consts::PI);
    // The capacitances are exactly those volumes over β: measured 0.18 % high at this step
    // (0.12 % at a quarter of it; the mass's explicit update lags the implicit pressures).
    assert_rel("f_mh", 1.0 / period, f_hand, 0.005);
    assert!(
        (2.5..3.5).contains(&f_hand),
        "about 3 Hz, as section 4.3 says: {f_hand}"
    );
}

/// The slew at full command on its parked inertia until steady; returns the circuit and
/// the output speed (rad/s).
fn steady_slew(params: &Params) -> (Circuit, f64) {
    let model = common::model();
    let inertia =
        gangway::model::joint_space_dynamics::mass_matrix(&model.mechanism, &Default::default())
            [(0, 0)];
    let mut c = circuits(params).slew;
    let mut m = MassLoad::new(inertia, 0.0);
    for _ in 0..15_000 {
        let load = c.actuator_load(&ActuatorMotion {
            position: m.position,
            velocity: m.velocity,
        });
        m.step_with(&load, 0.0, 1e-3);
        c.step(
            1.0,
            ActuatorMotion {
                position: m.position,
                velocity: m.velocity,
            },
            1e-3,
        )
        .unwrap();
    }
    (c, m.velocity)
}

#[test]
fn compensator_keeps_the_slew_speed_across_supply_pressures() {
    let mut speeds = vec![];
    for supply in [150.0, 200.0, 250.0, 300.0] {
        let mut params = common::model().params;
        params.fluid.supply_pressure_pa = supply * BAR;
        let (c, w) = steady_slew(&params);
        let p = c.pressures();
        let valve_dp = p[0] - p[1];
        assert!(
            (5.0 * BAR..=6.05 * BAR).contains(&valve_dp),
            "supply {supply}: valve dp {} bar",
            valve_dp / BAR
        );
        speeds.push(w);
    }
    let spread = speeds.iter().cloned().fold(0.0, f64::max)
        / speeds.iter().cloned().fold(f64::INFINITY, f64::min)
        - 1.0;
    assert!(spread < 0.02, "speed varies by {spread}: {speeds:?}");
}

#[test]
fn motor_steady_speed_is_flow_times_volumetric_efficiency_over_displacement() {
    let params = common::model().params;
    let (c, w) = steady_slew(&params);
    let m = &params.slew.motor;
    let shaft = w * params.slew.gear_ratio;
    let q = c.flows().actuator_a;
    // Q η_v / D exactly, less the smoothing that joins motoring and pumping (motor.rs):
    // 4e-4 at this speed; allowed 2e-3.
    assert_rel(
        "motor speed",
        shaft,
        q * m.volumetric_efficiency / m.displacement_m3_rad,
        0.002,
    );
    // Table 3.4 sizing speed, scaled by the compensator's Δp over the nominal 5 bar and by
    // the valve's opening at full command, 1 − λ (eq. 2.53). Measured 0.04 %: the motor's
    // turnaround smoothing (as above); allowed 0.2 %.
    let p = c.pressures();
    let scale = ((p[0] - p[1]) / (5.0 * BAR)).sqrt() * (1.0 - params.directional_valve.lap);
    assert_rel("slew speed", w, 0.113_278 * scale, 2e-3);
}

/// The luffing counterbalance (appendix C.5: 650 l/min at 16 bar, 200 bar cracking, ψ = 4,
/// pilot limited to 50 bar, 295 bar band) passes flow `q` out of chamber A: the opening
/// that takes (eq. 2.50), α = q / (K √(p_A − p_valve)), is the one eq. 2.59 as we read it
/// gives, (p_A + ψ min(p_B, 50 bar) − 200 bar)/295 bar, to 0.1 % of the stroke. Returns α.
fn assert_counterbalance_passes(q: f64, p_a: f64, p_valve: f64, p_b: f64) -> f64 {
    let k = 650.0 / 60_000.0 / (16.0 * BAR).sqrt();
    let alpha = q / (k * (p_a - p_valve).sqrt());
    let opening = (p_a + 4.0 * p_b.min(50.0 * BAR) - 200.0 * BAR) / (295.0 * BAR);
    assert_abs(
        "counterbalance opening",
        opening,
        alpha,
        1e-3,
        "of its stroke",
    );
    alpha
}

#[test]
fn relief_caps_the_pressure_in_every_circuit() {
    // Slew and telescope: the cross-port relief (eq. 2.61, 250 bar, 5 bar band) on a stalled
    // motor at full command with the supply raised to 320 bar.
    let mut params = common::model().params;
    params.fluid.supply_pressure_pa = 320.0 * BAR;
    let cs = circuits(&params);
    for mut c in [cs.slew, cs.telescope] {
        for _ in 0..5000 {
            c.step(1.0, ActuatorMotion::default(), 1e-3).unwrap();
        }
        let dp = (c.actuator_a_pressure_pa() - c.actuator_b_pressure_pa()) / BAR;
        assert!(
            (250.0..=255.0).contains(&dp),
            "{}: motor dp {dp} bar",
            c.name()
        );
        assert!(c.flows().relief_a_to_b > 0.0, "{}", c.name());
    }
    // Luffing: no relief in the spec (appendix C.5); its counterbalance valve is the load
    // side's, opening on p_A + ψ p_pilot > 200 bar. The piston pushed in at 1 cm/s with the
    // valve centred: Q = A_A v leaves through the counterbalance, whose opening for it
    // (α = Q / (650 l/min · √((p_A − p_valve)/16 bar))) needs p_A + ψ p_B = 200 + 295 α bar.
    let params = common::model().params;
    let mut c = circuits(&params).luff;
    c.preload(0.0);
    let cyl = &params.luffing.cylinder;
    let (v, dt) = (-0.01, 1e-3);
    let mut x = 1.0;
    for _ in 0..3000 {
        x += v * dt;
        c.step(
            0.0,
            ActuatorMotion {
                position: x,
                velocity: v,
            },
            dt,
        )
        .unwrap();
    }
    let p = c.node_pressures();
    let (p_a, p_valve_a, p_b) = (c.actuator_a_pressure_pa(), p[1], c.actuator_b_pressure_pa());
    let q = cyl.piston_area_m2() * -v;
    assert_counterbalance_passes(q, p_a, p_valve_a, p_b);
    assert!(
        (200.0..215.0).contains(&(p_a / BAR)),
        "p_A {} bar",
        p_a / BAR
    );
}

#[test]
fn motor_friction_reaches_the_output_through_the_gear_and_drum() {
    // What the mechanics get (production path: Circuit::actuator_load): the motor's
    // Coulomb torque (1 − η_mh)|Δp| D + Δp_creep D and viscous (Δp_max − Δp_creep) D / ω_max
    // (eq. 2.63-2.66), times the gear over the drum radius, the viscous term squared.
    let params = common::model().params;
    let cs = circuits(&params);
    for (mut c, m, gear, drum) in [
        (cs.slew, &params.slew.motor, params.slew.gear_ratio, 1.0),
        (
            cs.telescope,
            &params.telescope.motor,
            params.telescope.gear_ratio,
            params.telescope_drum_radius_m(),
        ),
    ] {
        let dp = 100.0 * BAR;
        let d = m.displacement_m3_rad;
        c.preload(dp * d * gear / drum);
        let load = c.actuator_load(&ActuatorMotion::default());
        let ratio = gear / drum;
        let coulomb = ((1.0 - m.mechanical_efficiency) * dp + m.creep_pressure_drop_pa) * d;
        let viscous =
            (m.max_speed_pressure_drop_pa - m.creep_pressure_drop_pa) * d / m.max_speed_rad_s;
        assert_rel(
            "pressure effort",
            load.pressure_effort,
            dp * d * ratio,
            1e-9,
        );
        assert_rel("coulomb", load.coulomb_friction, coulomb * ratio, 1e-9);
        assert_rel(
            "viscous",
            load.viscous_friction,
            viscous * ratio * ratio,
            1e-9,
        );
        // The tanh's speed scale (eq. 2.66: 0.001 rad/s at the shaft) at the output.
        assert_rel(
            "friction speed",
            load.friction_velocity,
            0.001 / ratio,
            1e-12,
        );
    }
}

#[test]
fn counterbalance_meters_a_lowering_load_and_holds_it_after_the_stop() {
    // Lowering the parked boom at half command: the pump feeds the annulus (B), whose
    // pressure pilots the counterbalance on A open just enough to let A_A v out.
    let params = common::model().params;
    let mut rig = LuffRig::new(&params);
    let cyl = &params.luffing.cylinder;
    let (a_a, a_b) = (cyl.piston_area_m2(), cyl.annulus_area_m2());
    let dt = 1e-3;
    for _ in 0..3000 {
        rig.step(-0.5, dt);
    }
    let p = rig.circuit.node_pressures();
    let (p_out, p_va, p_b) = (p[0], p[1], rig.circuit.actuator_b_pressure_pa());
    let p_a = rig.circuit.actuator_a_pressure_pa();
    let v = rig.mass.velocity;
    assert!(v < -0.01, "lowering: {v} m/s");
    // Metered speed: the compensator holds the valve's drop; P→B opens |s| − λ = 0.49 of
    // 650 l/min at 5 bar, into the annulus: v = −Q/A_B.
    let q = 650.0 / 60_000.0 * 0.49 * ((p_out - p_b) / (5.0 * BAR)).sqrt();
    // The orifice's laminar transition costs p_cr²/(4 Δp²) ≈ 2.5e-5 here (measured 1.9e-5).
    assert_rel("metered speed", -v, q / a_b, 1e-4);
    // The opening that passes A_A|v| (eq. 2.50): α = A_A|v| / (K √(p_A − p_valve)); eq. 2.59
    // as we read it opens the valve by (p_A + ψ min(p_B, 50 bar) − 200 bar)/295 bar. At this
    // speed the pilot is past its 50 bar limit, so the load pressure opens the rest: the
    // holdback that keeps an overrunning load from running away.
    let alpha = assert_counterbalance_passes(a_a * -v, p_a, p_va, p_b);
    assert!(
        p_b > 50.0 * BAR,
        "the pilot limit is reached: {} bar",
        p_b / BAR
    );
    // Without the limit the same pilot would open it by (p_A + ψ p_B − p_cr)/k_s instead.
    let unlimited = (p_a + 4.0 * p_b - 200.0 * BAR) / (295.0 * BAR);
    assert!(unlimited > 1.5 * alpha, "{unlimited} vs {alpha}");
    // Stopped: the counterbalance closes and holds the load where it stopped.
    for _ in 0..2000 {
        rig.step(0.0, dt);
    }
    let x_stop = rig.mass.position;
    for _ in 0..5000 {
        rig.step(0.0, dt);
    }
    assert_abs("drift after the stop", rig.mass.position, x_stop, 1e-6, "m");
    assert_abs("speed after the stop", rig.mass.velocity, 0.0, 1e-6, "m/s");
}

#[test]
fn assembled_circuit_jacobian_equals_the_finite_difference_of_its_balance() {
    let params = common::model().params;
    let cs = circuits(&params);
    let mut moving = Vec::new();
    // Each circuit mid-move, with valves, compensator, counterbalances and reliefs open.
    for (mut c, command, motion) in [
        (
            cs.slew,
            0.6,
            ActuatorMotion {
                position: 0.0,
                velocity: 0.05,
            },
        ),
        (
            cs.luff,
            -0.4,
            ActuatorMotion {
                position: 0.8,
                velocity: -0.03,
            },
        ),
        (
            cs.telescope,
            0.8,
            ActuatorMotion {
                position: 3.0,
                velocity: 0.5,
            },
        ),
    ] {
        c.preload(0.0);
        for _ in 0..400 {
            c.step(command, motion, 1e-3).unwrap();
        }
        moving.push(c);
    }
    for c in &moving {
        let p = c.node_pressures();
        let bal = c.balance_at(&p);
        for j in 0..c.node_count() {
            // Small against the compensator's 1 bar spring band and its rounded corners.
            let h = 1e-6 * p[j].abs().max(1e5);
            let (mut up, mut down) = (p, p);
            up[j] += h;
            down[j] -= h;
            let (bu, bd) = (c.balance_at(&up), c.balance_at(&down));
            for i in 0..c.node_count() {
                let fd = (bu.net[i] - bd.net[i]) / (2.0 * h);
                // Central differences: truncation O(h²) and round-off ε·|net|/h, both far
                // below 1e-4 of the row's largest slope (which scales terms that vanish).
                let scale = (0..c.node_count())
                    .map(|k| bal.jacobian[i][k].abs())
                    .fold(0.0, f64::max);
                assert!(
                    (bal.jacobian[i][j] - fd).abs() <= 1e-4 * scale,
                    "{} ∂net[{i}]/∂p[{j}]: {} vs {fd}",
                    c.name(),
                    bal.jacobian[i][j]
                );
            }
        }
    }
}

#[test]
fn no_circuit_goes_unstable_anywhere_in_the_operating_range() {
    let params = common::model().params;
    let model = common::model();
    let mm =
        gangway::model::joint_space_dynamics::mass_matrix(&model.mechanism, &Default::default());
    let supply = params.fluid.supply_pressure_pa;
    for dt in [2.5e-4, 1e-3, 2e-3] {
        for u in [-1.0, -0.5, -0.05, 0.0, 0.02, 0.5, 1.0] {
            let cs = circuits(&params);
            for (mut c, mass, load) in [(cs.slew, mm[(0, 0)], 0.0), (cs.telescope, mm[(2, 2)], 5e3)]
            {
                let mut m = MassLoad::new(mass, 0.0);
                for k in 0..(3.0 / dt) as usize {
                    let cmd = if k as f64 * dt < 2.0 { u } else { 0.0 };
                    let l = c.actuator_load(&ActuatorMotion {
                        position: m.position,
                        velocity: m.velocity,
                    });
                    m.step_with(&l, -load, dt);
                    c.step(
                        cmd,
                        ActuatorMotion {
                            position: m.position,
                            velocity: m.velocity,
                        },
                        dt,
                    )
                    .unwrap_or_else(|e| panic!("{} u {u} dt {dt}: {e}", c.name()));
                    for p in c.pressures() {
                        assert!(
                            p <= 1.1 * supply + 10.0 * BAR,
                            "{} u {u} dt {dt}: {} bar",
                            c.name(),
                            p / BAR
                        );
                    }
                }
            }
            let mut rig = LuffRig::new(&params);
            for k in 0..(3.0 / dt) as usize {
                rig.step(if k as f64 * dt < 2.0 { u } else { 0.0 }, dt);
                assert!(rig
                    .circuit
                    .pressures()
                    .iter()
                    .all(|p| *p <= 1.1 * supply + 10.0 * BAR));
            }
        }
    }
}

#[test]
fn a_non_finite_state_is_an_error_naming_node_and_time() {
    let params = common::model().params;
    let mut c = circuits(&params).luff;
    for _ in 0..10 {
        c.step(0.0, ActuatorMotion::default(), 1e-3).unwrap();
    }
    let e = c
        .step(
            0.0,
            ActuatorMotion {
                position: 0.5,
                velocity: f64::NAN,
            },
            1e-3,
        )
        .unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with("luffing: node actuator_a pressure = ")
            && msg.ends_with("Pa at t = 0.011000 s: its net inflow is not finite (m³/s)"),
        "{msg}"
    );
}

#[test]
fn a_bad_circuit_parameter_names_its_component() {
    let mut params = common::model().params;
    params.slew.node_volume_m3 = 0.0;
    let e = Circuits::from_params(&params, "gangway.toml")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "gangway.toml: slew.node_volume_l = 0: must be within [0.001, 10000]"
    );
}

#[test]
fn every_circuit_names_each_output_once_with_its_unit() {
    let params = common::model().params;
    let cs = circuits(&params);
    for (c, nodes) in [(&cs.slew, 5), (&cs.luff, 4), (&cs.telescope, 5)] {
        let mut names = vec![];
        let snapshot = c.snapshot(&hydraulics::ActuatorMotion::default());
        snapshot.for_each_signal(|name, quantity, value| {
            assert!(value.is_finite());
            let suffix = match quantity {
                hydraulics::circuit::Quantity::Pressure => "_pressure_pa",
                hydraulics::circuit::Quantity::Flow => "_m3_s",
                hydraulics::circuit::Quantity::Void => "_void_m3",
                hydraulics::circuit::Quantity::Valve => "",
            };
            assert!(name.ends_with(suffix), "{name} is not a {quantity:?}");
            names.push(name);
        });
        let pressures = names.iter().filter(|n| n.ends_with("_pressure_pa")).count();
        assert_eq!(pressures, nodes, "{}: {names:?}", c.name());
        let mut unique = names.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), names.len(), "{names:?}");
        assert!(names.contains(&"spool_position") && names.contains(&"actuator_a_flow_m3_s"));
    }
}

#[test]
fn oil_is_conserved_across_cavitation_in_a_closed_chamber() {
    // The luffing cylinder with counterbalance valves on both lines, centred: both chambers
    // are closed. Drawing the piston out 5 mm empties chamber A below the cavitation floor;
    // pushing it back must give the pressure it started with. A floor that made oil would
    // leave A higher by β·(what it made)/V_A, tens of bar here.
    let params = common::model().params;
    let mut luff = gangway::sim::hydraulic_circuits::circuit_params(&params).luff;
    match &mut luff.layout {
        CircuitLayout::Cylinder(c) => c.counterbalance_b = Some(c.counterbalance),
        CircuitLayout::Motor(_) => unreachable!("the luffing circuit drives a cylinder"),
    }
    let mut c = Circuit::new(&luff).unwrap();
    c.set_all_pressures(20.0 * BAR);
    let (x0, stroke, dt) = (0.5, 0.005, 1e-3);
    let at = |x: f64, v: f64| ActuatorMotion {
        position: x,
        velocity: v,
    };
    for _ in 0..500 {
        c.step(0.0, at(x0, 0.0), dt).unwrap();
    }
    let start = [c.actuator_a_pressure_pa(), c.actuator_b_pressure_pa()];
    let speed = 0.005; // m/s: 1 s out, 1 s back
    let mut x = x0;
    let mut deepest_void: f64 = 0.0;
    for k in 0..2000 {
        let v = if k < 1000 { speed } else { -speed };
        x += v * dt;
        c.step(0.0, at(x, v), dt).unwrap();
        deepest_void = deepest_void.max(c.cavities_m3().iter().cloned().fold(0.0, f64::max));
    }
    for _ in 0..500 {
        c.step(0.0, at(x0, 0.0), dt).unwrap();
    }
    assert!((x - x0).abs() < 1e-12);
    // The void at full stroke: A_A·Δx less what A's oil gave by expanding from its start
    // down to the floor, C_A (p₀ − p_floor), C_A = V_A/β at the mean volume.
    let cyl = &params.luffing.cylinder;
    let a_a = cyl.piston_area_m2();
    let v_a = a_a * (x0 + 0.5 * stroke) + cyl.dead_volume_m3;
    let expected_void = a_a * stroke - v_a / params.fluid.bulk_modulus_pa * (start[0] - 0.05 * BAR);
    // C_A taken at the mean volume: A_A Δx/2 of V_A, 0.5 %.
    assert!(
        (deepest_void - expected_void).abs() < 0.02 * expected_void,
        "void {deepest_void} m³, expected {expected_void} m³"
    );
    // Back where it started, to 0.01 bar: the step that closes the void ends it within one
    // Newton tolerance (100 Pa); a floor that made oil would be tens of bar off.
    let end = [c.actuator_a_pressure_pa(), c.actuator_b_pressure_pa()];
    for (k, name) in ["A", "B"].iter().enumerate() {
        assert!(
            (end[k] - start[k]).abs() < 0.01 * BAR,
            "chamber {name}: {} bar at the start, {} bar after",
            start[k] / BAR,
            end[k] / BAR
        );
    }
    assert!(c.cavities_m3().iter().all(|v| *v == 0.0));
}

/// A power unit that trips while the valve is open: its outlet check valve lets nothing
/// back in, the counterbalance valve's check holds the raised load, and the chamber's
/// pressure, now far above ten times the lost supply, is no runaway.
#[test]
fn a_lost_supply_takes_nothing_back_and_the_raised_load_is_held() {
    let params = common::model().params;
    let mut rig = LuffRig::new(&params);
    for _ in 0..1000 {
        rig.step(0.5, 1e-3);
    }
    let (rated, tank) = (
        rig.circuit.supply_pressure_pa(),
        rig.circuit.tank_pressure_pa(),
    );
    let mut unit = hydraulics::PowerUnit::with_pressures(rated, tank);
    unit.set_tripped(Some(1e-6));
    for _ in 0..5 {
        unit.step(1e-3);
    }
    assert!(unit.outlet().check_closed && unit.supply_pressure_pa() < tank + 1.0);
    rig.circuit.set_supply(unit.outlet());
    let mut x = Vec::new();
    for _ in 0..5000 {
        rig.step(0.5, 1e-3);
        let supply = rig.circuit.flows().supply;
        assert!(supply >= 0.0, "{supply} m³/s back into the pump");
        x.push(rig.mass.position);
    }
    assert!(
        rig.circuit.actuator_a_pressure_pa() > 10.0 * rig.circuit.supply_pressure_pa(),
        "the held chamber is above ten times the lost supply"
    );
    // It coasts to a stop and rings on its column of oil; the ringing's mean does not sink
    // (the counterbalance valve's seat leakage is zero in gangway.toml).
    let mean = |r: std::ops::Range<usize>| x[r.clone()].iter().sum::<f64>() / r.len() as f64;
    assert_abs(
        "sinking from 2-3 s to 4-5 s",
        mean(4000..5000) - mean(2000..3000),
        0.0,
        2e-4,
        "m",
    );
}

/// The work guard's "usual": no shipped scenario takes any circuit more Newton iterations
/// in a simulated second than `USUAL_ITERATIONS_PER_S` (measured 2595 at most, on both
/// backends; here on the multibody).
#[test]
fn no_shipped_scenario_takes_the_hydraulics_more_than_the_usual_work_a_second() {
    use gangway::runtime::runner::{Flow, Sink};
    use gangway::sim::simulation::{Outputs, USUAL_ITERATIONS_PER_S};
    #[derive(Default)]
    struct Work {
        last: [u64; 3],
        second: u64,
        most: [u64; 3],
    }
    impl Sink for Work {
        fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
            let second = (out.time_s + 1e-9).floor() as u64;
            if second != self.second {
                for (k, (_, c)) in out.hydraulics().iter().enumerate() {
                    let done = c.work.iterations;
                    self.most[k] = self.most[k].max(done - self.last[k]);
                    self.last[k] = done;
                }
                self.second = second;
            }
            Ok(Flow::Continue)
        }
    }
    let model = common::model();
    let mut most = [0u64; 3];
    for (name, _) in gangway::scenario::EMBEDDED {
        let s = gangway::scenario::Scenario::load(&model, name).unwrap();
        let mut w = Work::default();
        let stop = std::sync::atomic::AtomicBool::new(false);
        gangway::studies::run::run(
            &model,
            &s,
            gangway::studies::run::RunOptions {
                realtime: false,
                sinks: vec![&mut w],
                stop: &stop,
                controller: None,
            },
        )
        .unwrap();
        for (m, w) in most.iter_mut().zip(w.most) {
            *m = (*m).max(w);
        }
    }
    assert!(
        most.iter().all(|m| *m <= USUAL_ITERATIONS_PER_S),
        "{most:?} against {USUAL_ITERATIONS_PER_S}"
    );
    // And it is the shipped scenarios' own figure, not a loose one: the busiest second
    // comes within 5 % of it.
    assert!(
        most.iter()
            .any(|m| *m as f64 >= 0.95 * USUAL_ITERATIONS_PER_S as f64),
        "{most:?}"
    );
}

/// The last guard trips: a luffing circuit whose Newton iteration may take only one step
/// (so that every moving step splits down to its finest, 2⁸ sub-steps) works far beyond the
/// bound within the first simulated second, and the run ends with the error naming the
/// circuit, its count, the bound and the time, instead of crawling on.
#[test]
fn hydraulics_working_far_beyond_the_usual_stop_the_run_with_the_work_guard() {
    use gangway::base::axis::{Axis, PerAxis};
    use gangway::base::error::{Error, SimulationError};
    use gangway::sim::simulation::{Simulation, Stepping, WORK_BOUND_ITERATIONS_PER_S};
    let model = common::model();
    let mut s = Simulation::new(
        &model,
        gangway::sim::plant::Backend::Equivalent,
        &gangway::JointPositions::default(),
        gangway::sim::vessel_motion::MotionSource::fixed(0.0, 0.0),
        Stepping::from_params(&model.params),
    )
    .unwrap();
    s.circuit_mut(Axis::Luff)
        .set_integrator(Integrator::Implicit {
            max_iterations: 1,
            tolerance_pa: 1e-3,
            max_splits: 8,
        });
    let started = std::time::Instant::now();
    let err = loop {
        if let Err(e) = s.tick(&PerAxis::new(0.0, 0.5, 0.0)) {
            break e;
        }
        assert!(s.time_s() < 1.5, "no guard by {} s", s.time_s());
    };
    match &err {
        Error::Simulation(SimulationError::Overworked {
            circuit,
            iterations,
            bound,
            time_s,
            ..
        }) => {
            assert_eq!(*circuit, "luffing");
            assert_eq!(*bound, WORK_BOUND_ITERATIONS_PER_S);
            assert!(iterations > bound, "{iterations}");
            assert_abs("stopped at the first second's end", *time_s, 1.0, 1e-9, "s");
        }
        other => panic!("not the work guard: {other}"),
    }
    let line = err.to_string();
    eprintln!("{line}");
    assert!(
        line.starts_with("luffing circuit: ") && line.contains("beyond the bound of 52000"),
        "{line}"
    );
    // Bounded in wall time too: the guarded second, not hours.
    assert!(started.elapsed().as_secs_f64() < 60.0);
}

/// A circuit at rest skips its steps (the same inputs on a state the last step left as it
/// found it), and that changes nothing: against the same circuit made to step in full every
/// time (setting its integrator forgets the rest point), the pressures, the spool, the flows
/// and the work counts are equal bit for bit. From rest, each of a valve
/// command, an actuator motion, a burst hose, a supply drop and a stuck spool with a command
/// ends the rest at 0.5 s and moves the circuit. The shortcut is taken: the test fails if the
/// circuit does not rest before the change.
#[test]
fn a_circuit_at_rest_skips_its_steps_bit_for_bit() {
    type Change = fn(&mut Circuit, &mut f64, &mut ActuatorMotion);
    let changes: [(&str, Change); 5] = [
        ("a command", |_, command, _| *command = 0.3),
        ("a motion", |_, _, motion| motion.velocity = 0.01),
        ("a burst hose", |c, _, _| {
            let hole = hydraulics::orifice::Orifice::hole(2e-3, 0.6, 870.0);
            c.set_leak(hydraulics::LinePoint::ActuatorA, Some(hole));
        }),
        ("a supply drop", |c, _, _| {
            c.set_supply(hydraulics::power_unit::Outlet {
                pressure_pa: 0.0,
                check_closed: false,
            })
        }),
        ("a stuck spool", |c, command, _| {
            c.set_spool_stuck(true);
            *command = 0.3;
        }),
    ];
    let params = common::model().params;
    let dt = 1e-3;
    // A held load on the cylinder (100 kN). The motors' circuits do not rest: their
    // leakage keeps the pressures moving, if ever more slowly.
    let mut start = circuits(&params).luff;
    start.preload(1e5);
    for (what, change) in changes {
        let (mut short, mut full) = (start.clone(), start.clone());
        let mut command = 0.0;
        let mut motion = ActuatorMotion::default();
        let mut skipped = 0;
        let mut rest = None;
        for k in 0..1000 {
            if k == 500 {
                rest = Some(short.snapshot(&motion));
                let (mut c, mut m) = (command, motion);
                change(&mut short, &mut command, &mut motion);
                change(&mut full, &mut c, &mut m);
            }
            full.set_integrator(Integrator::default());
            skipped += usize::from(short.at_rest());
            short.step(command, motion, dt).unwrap();
            full.step(command, motion, dt).unwrap();
            let (a, b) = (short.snapshot(&motion), full.snapshot(&motion));
            assert!(
                format!("{a:?}") == format!("{b:?}"),
                "{} after {what}, step {k}: {a:?} against {b:?}",
                short.name()
            );
        }
        let name = short.name();
        assert!(
            skipped > 400,
            "{name}: {skipped} steps skipped before {what}"
        );
        let moved = short.snapshot(&motion);
        assert!(
            format!("{:?}", rest.unwrap()) != format!("{moved:?}"),
            "{name}: {what} changed nothing"
        );
    }
}
