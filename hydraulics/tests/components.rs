//! Each component against an independent value: its nominal point, a limit case, an
//! analytic response or a finite difference. Generic parameters, not the gangway's.

use hydraulics::check_valve::CheckValve;
use hydraulics::counterbalance_valve::{CounterbalanceParams, CounterbalanceValve};
use hydraulics::cylinder::{Cylinder, CylinderParams};
use hydraulics::directional_valve::{DirectionalValve, LoadSense};
use hydraulics::end_stop::EndStops;
use hydraulics::fluid::{Fluid, ATMOSPHERIC_PA};
use hydraulics::motor::{Motor, MotorParams};
use hydraulics::orifice::{NominalFlow, Orifice};
use hydraulics::pressure_compensator::{CompensatorParams, PressureCompensator};
use hydraulics::relief_valve::{ReliefParams, ReliefValve};
use hydraulics::spool::{Spool, ValveDynamics};

const BAR: f64 = 1e5;
const L_MIN: f64 = 1.0 / 60_000.0;

fn nominal(q_l_min: f64, dp_bar: f64) -> NominalFlow {
    NominalFlow {
        nominal_flow_m3_s: q_l_min * L_MIN,
        nominal_pressure_drop_pa: dp_bar * BAR,
    }
}

fn orifice(q_l_min: f64, dp_bar: f64) -> Orifice {
    Orifice::from_nominal("test", &nominal(q_l_min, dp_bar)).unwrap()
}

#[test]
fn orifice_passes_its_nominal_flow_at_its_nominal_pressure_drop() {
    let o = orifice(100.0, 10.0);
    let q = o.flow(1.0, 10.0 * BAR).flow_m3_s;
    // The laminar transition costs p_cr²/(4 Δp²) = 2.5e-5 at the nominal point.
    assert!((q / (100.0 * L_MIN) - 1.0).abs() < 3e-5, "{q}");
    // Turbulent: four times the pressure drop, twice the flow; half opening, half flow.
    let q4 = o.flow(1.0, 40.0 * BAR).flow_m3_s;
    assert!((q4 / q - 2.0).abs() < 1e-4);
    assert!((o.flow(0.5, 10.0 * BAR).flow_m3_s / q - 0.5).abs() < 1e-12);
    // Reversed pressure, reversed flow.
    assert_eq!(o.flow(1.0, -10.0 * BAR).flow_m3_s, -q);
}

#[test]
fn orifice_is_laminar_near_zero_with_a_finite_slope_equal_to_its_derivative() {
    let o = orifice(100.0, 10.0);
    let f0 = o.flow(1.0, 0.0);
    assert_eq!(f0.flow_m3_s, 0.0);
    // Laminar limit: slope K_v/√p_cr.
    let kv = 100.0 * L_MIN / (10.0 * BAR).sqrt();
    assert!((f0.conductance / (kv / o.laminar_pressure_pa.sqrt()) - 1.0).abs() < 1e-12);
    for dp in [-3e5f64, -2e3, 0.0, 500.0, 1e4, 7e5, 3e7] {
        let h = 1e-3 * (dp.abs() + 100.0);
        let fd = (o.flow(0.7, dp + h).flow_m3_s - o.flow(0.7, dp - h).flow_m3_s) / (2.0 * h);
        assert!(
            (o.flow(0.7, dp).conductance / fd - 1.0).abs() < 1e-5,
            "dp {dp}"
        );
    }
}

#[test]
fn entrained_air_bulk_modulus_equals_minus_v_dp_dv_of_oil_and_isothermal_air() {
    let beta = 1.5e9;
    let eps0 = 0.01;
    let fluid = Fluid::with_air(beta, eps0);
    // 1 m³ at 1 bar: oil compresses at β (ln V = −Δp/β), air isothermally (pV constant).
    let volume =
        |p: f64| (1.0 - eps0) * (-(p - ATMOSPHERIC_PA) / beta).exp() + eps0 * ATMOSPHERIC_PA / p;
    for p in [2.0 * BAR, 10.0 * BAR, 100.0 * BAR, 300.0 * BAR] {
        let h = 1e-4 * p;
        let dv_dp = (volume(p + h) - volume(p - h)) / (2.0 * h);
        let expected = -volume(p) / dv_dp;
        let got = fluid.effective_bulk_modulus(p);
        assert!(
            (got / expected - 1.0).abs() < 2e-3,
            "p {p}: {got} vs {expected}"
        );
    }
    assert!(fluid.effective_bulk_modulus(300.0 * BAR) > fluid.effective_bulk_modulus(10.0 * BAR));
    assert_eq!(Fluid::new(beta).effective_bulk_modulus(5.0 * BAR), beta);
}

/// Analytic unit-step response of a second-order system.
fn second_order_step(w: f64, z: f64, t: f64) -> f64 {
    let wd = w * (1.0 - z * z).sqrt();
    1.0 - (-z * w * t).exp() * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin())
}

#[test]
fn spool_step_has_the_overshoot_and_rise_time_of_a_second_order_system() {
    let (f, z) = (5.0, 0.8);
    let w = 2.0 * std::f64::consts::PI * f;
    for dt in [1e-4, 1e-3, 2e-3] {
        let mut s = Spool::new(f, z);
        let mut peak: f64 = 0.0;
        let (mut t10, mut t90) = (None, None);
        let n = (1.0 / dt) as usize;
        for k in 1..=n {
            s.advance(0.5, dt);
            let t = k as f64 * dt;
            // Exact discretisation: the samples lie on the analytic response.
            assert!(
                (s.position - 0.5 * second_order_step(w, z, t)).abs() < 1e-12,
                "dt {dt} t {t}"
            );
            peak = peak.max(s.position);
            if t10.is_none() && s.position >= 0.05 {
                t10 = Some(t);
            }
            if t90.is_none() && s.position >= 0.45 {
                t90 = Some(t);
            }
        }
        // Overshoot e^(−πξ/√(1−ξ²)) = 1.516 % for ξ = 0.8.
        let overshoot = (peak / 0.5 - 1.0) * 100.0;
        let expected = 100.0 * (-std::f64::consts::PI * z / (1.0 - z * z).sqrt()).exp();
        assert!(
            (overshoot - expected).abs() < 0.02 + 2.0 * (w * dt).powi(2) * 100.0,
            "dt {dt}: {overshoot} %"
        );
        // Rise time 10-90 % from bisection of the analytic response.
        let crossing = |level: f64| {
            let (mut lo, mut hi) = (0.0, std::f64::consts::PI / (w * (1.0 - z * z).sqrt()));
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if second_order_step(w, z, mid) < level {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            lo
        };
        let rise = crossing(0.9) - crossing(0.1);
        let measured = t90.unwrap() - t10.unwrap();
        assert!(
            (measured - rise).abs() <= dt,
            "dt {dt}: rise {measured} vs {rise}"
        );
    }
}

#[test]
fn spool_stops_at_its_ends() {
    let mut s = Spool::new(15.0, 0.3);
    for _ in 0..2000 {
        s.advance(1.0, 1e-4);
        assert!(s.position <= 1.0);
    }
    assert!((s.position - 1.0).abs() < 1e-9);
}

/// Equilibrium inlet pressure at which a valve passes flow `q` (bisection).
fn pressure_for_flow(flow: impl Fn(f64) -> f64, q: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, hi);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if flow(mid) < q {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

#[test]
fn relief_valve_holds_its_setting_within_its_spring_band() {
    let r = ReliefValve::new(
        "relief",
        &ReliefParams {
            nominal_flow_m3_s: 150.0 * L_MIN,
            nominal_pressure_drop_pa: 5.0 * BAR,
            cracking_pressure_pa: 250.0 * BAR,
            spring_band_pa: 5.0 * BAR,
        },
    )
    .unwrap();
    assert_eq!(
        r.flow(249.0 * BAR, 0.0).flow_m3_s,
        0.0,
        "closed below its setting"
    );
    // Any flow up to what it passes fully open at its band's top stays within the band.
    let full = r.orifice.flow(1.0, 255.0 * BAR).flow_m3_s;
    for fraction in [0.01, 0.1, 0.5, 0.9, 0.99] {
        let p = pressure_for_flow(|p| r.flow(p, 0.0).flow_m3_s, fraction * full, 400.0 * BAR);
        assert!(
            (249.95 * BAR..=255.05 * BAR).contains(&p),
            "{fraction}: {} bar",
            p / BAR
        );
    }
}

#[test]
fn check_valve_passes_only_forward_above_its_cracking_pressure() {
    let c = CheckValve::new(orifice(100.0, 5.0), 1.0 * BAR, 1.0 * BAR);
    assert_eq!(c.flow(0.0, 50.0 * BAR).flow_m3_s, 0.0);
    assert_eq!(c.flow(10.8 * BAR, 10.0 * BAR).flow_m3_s, 0.0);
    // Fully open beyond cracking + band: the plain orifice.
    let f = c.flow(20.0 * BAR, 10.0 * BAR);
    assert_eq!(f.opening, 1.0);
    assert_eq!(f.flow_m3_s, c.orifice.flow(1.0, 10.0 * BAR).flow_m3_s);
}

#[test]
fn counterbalance_valve_opens_on_load_plus_area_ratio_times_limited_pilot() {
    let cbv = CounterbalanceValve::new(
        "cbv",
        &CounterbalanceParams {
            nominal_flow_m3_s: 650.0 * L_MIN,
            nominal_pressure_drop_pa: 16.0 * BAR,
            cracking_pressure_pa: 200.0 * BAR,
            pilot_area_ratio: 4.0,
            pilot_limit_pa: 50.0 * BAR,
            spring_band_pa: 295.0 * BAR,
            check_cracking_pressure_pa: 1.0 * BAR,
            check_spring_band_pa: 1.0 * BAR,
            leakage_m3_s_pa: 0.0,
        },
    )
    .unwrap();
    // Load 70 bar, no pilot: 70 < 200, closed: an overrunning load is held.
    assert_eq!(
        cbv.flow(70.0 * BAR, 1.0 * BAR, 1.0 * BAR).main.flow_m3_s,
        0.0
    );
    // Pilot 40 bar: 70 + 4·40 − 200 = 30 bar of 295: α = 0.1017.
    let f = cbv.flow(70.0 * BAR, 1.0 * BAR, 40.0 * BAR).main;
    assert!((f.opening - 30.0 / 295.0).abs() < 1e-12);
    // Above the pilot limit the pilot no longer opens it further.
    let a = cbv.flow(70.0 * BAR, 1.0 * BAR, 60.0 * BAR).main.opening;
    let b = cbv.flow(70.0 * BAR, 1.0 * BAR, 200.0 * BAR).main.opening;
    assert_eq!(a, b);
    assert!((a - 70.0 / 295.0).abs() < 1e-12);
    // Flow into the actuator passes the check, fully open at 20 bar (1 bar cracking, 1 bar
    // band): the orifice's 650 l/min at 16 bar scaled by √(20/16); the main stage stays shut.
    let fill = cbv.flow(70.0 * BAR, 90.0 * BAR, 1.0 * BAR);
    let q = fill.check.flow_m3_s;
    assert!(
        (q / (650.0 * L_MIN * (20.0f64 / 16.0).sqrt()) - 1.0).abs() < 1e-3,
        "{q}"
    );
    assert_eq!(fill.main.opening, 0.0);
    // Below its cracking pressure the check is shut too: nothing flows either way.
    let held = cbv.flow(70.0 * BAR, 70.5 * BAR, 1.0 * BAR);
    assert_eq!((held.check.flow_m3_s, held.main.flow_m3_s), (0.0, 0.0));
    // With a seat leakage, the held load leaks back at that conductance times the drop.
    let leaky = CounterbalanceValve {
        leakage_m3_s_pa: 1e-12,
        ..cbv
    };
    let leak = leaky.flow(70.0 * BAR, 1.0 * BAR, 1.0 * BAR).main.flow_m3_s;
    assert!((leak / (1e-12 * 69.0 * BAR) - 1.0).abs() < 1e-12, "{leak}");
}

#[test]
fn directional_valve_meters_flow_by_opening_beyond_its_lap_and_senses_the_open_port() {
    // 650 l/min at 5 bar per path, lap 1 % (eq. 2.53-2.57).
    let dynamics = ValveDynamics {
        bandwidth_hz: 5.0,
        damping_ratio: 0.8,
        lap: 0.01,
    };
    let mut v = DirectionalValve::new("dv", &nominal(650.0, 5.0), &dynamics).unwrap();
    let turbulent = |opening: f64, dp_bar: f64| 650.0 * L_MIN * opening * (dp_bar / 5.0).sqrt();
    for s in [1.0, 0.5, 0.2] {
        v.spool.position = s;
        let f = v.flows(250.0 * BAR, 1.0 * BAR, 100.0 * BAR, 20.0 * BAR);
        // P→A opens s − λ, B→T s + λ; P→B and A→T stay shut.
        assert!((f.pa.flow_m3_s / turbulent(s - 0.01, 150.0) - 1.0).abs() < 1e-4);
        assert!((f.bt.flow_m3_s / turbulent((s + 0.01).min(1.0), 19.0) - 1.0).abs() < 1e-4);
        assert_eq!((f.pb.flow_m3_s, f.at.flow_m3_s), (0.0, 0.0));
        assert_eq!(v.load_sense(), LoadSense::A);
        // Mirrored.
        v.spool.position = -s;
        let f = v.flows(250.0 * BAR, 1.0 * BAR, 20.0 * BAR, 100.0 * BAR);
        assert!((f.pb.flow_m3_s / turbulent(s - 0.01, 150.0) - 1.0).abs() < 1e-4);
        assert!((f.at.flow_m3_s / turbulent((s + 0.01).min(1.0), 19.0) - 1.0).abs() < 1e-4);
        assert_eq!(v.load_sense(), LoadSense::B);
    }
    // Inside the overlap: P is shut, both lines vent to tank through the underlap
    // (λ − |s|), and the load sense reads tank.
    v.spool.position = 0.004;
    let f = v.flows(250.0 * BAR, 1.0 * BAR, 21.0 * BAR, 21.0 * BAR);
    assert_eq!((f.pa.flow_m3_s, f.pb.flow_m3_s), (0.0, 0.0));
    assert!((f.at.flow_m3_s / turbulent(0.006, 20.0) - 1.0).abs() < 1e-4);
    assert!((f.bt.flow_m3_s / turbulent(0.014, 20.0) - 1.0).abs() < 1e-4);
    assert_eq!(v.load_sense(), LoadSense::Tank);
}

#[test]
fn compensator_holds_the_valve_pressure_drop_between_its_setting_and_band() {
    let pc = PressureCompensator::new(
        "pc",
        &CompensatorParams {
            nominal_flow_m3_s: 650.0 * L_MIN,
            nominal_pressure_drop_pa: 5.0 * BAR,
            setting_pa: 5.0 * BAR,
            spring_band_pa: 1.0 * BAR,
        },
    )
    .unwrap();
    let valve = orifice(650.0, 5.0);
    // Outlet node between the compensator and a half-open valve to a 70 bar load: the
    // equilibrium outlet pressure, for several supplies.
    let mut flows = vec![];
    for supply in [120.0, 200.0, 250.0, 350.0] {
        let balance = |p: f64| {
            pc.flow(supply * BAR, p, 70.0 * BAR).flow_m3_s
                - valve.flow(0.5, p - 70.0 * BAR).flow_m3_s
        };
        let (mut lo, mut hi) = (70.0 * BAR, supply * BAR);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if balance(mid) > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        let dp_valve = lo - 70.0 * BAR;
        assert!(
            (5.0 * BAR..=6.0 * BAR).contains(&dp_valve),
            "supply {supply}: valve dp {} bar",
            dp_valve / BAR
        );
        flows.push(valve.flow(0.5, dp_valve).flow_m3_s);
    }
    let spread = flows.iter().cloned().fold(0.0, f64::max)
        / flows.iter().cloned().fold(f64::INFINITY, f64::min)
        - 1.0;
    // The spring band bounds it by √((p* + k_s)/p*) − 1 = 9.5 %; without a compensator the
    // same valve would pass √((350 − 70)/(120 − 70)) = 2.4 times more at 350 than at 120 bar.
    assert!(spread < 0.02, "flow varies by {spread} across supplies");
}

fn motor() -> Motor {
    Motor::new(
        "motor",
        &MotorParams {
            displacement_m3_rad: 100e-6 / (2.0 * std::f64::consts::PI),
            volumetric_efficiency: 0.9,
            mechanical_efficiency: 0.95,
            creep_pressure_drop_pa: 5.0 * BAR,
            max_speed_pressure_drop_pa: 10.0 * BAR,
            max_speed_rad_s: 200.0,
        },
    )
    .unwrap()
}

#[test]
fn motor_flow_speed_torque_and_friction_follow_eq_2_62_to_2_66() {
    let m = motor();
    let d = 100e-6 / (2.0 * std::f64::consts::PI);
    // Motoring at 100 rad/s against 100 bar: Q = ω D / η_v, T = Δp D η_mh.
    let q = m.flow(100.0, 100.0 * BAR).flow_m3_s;
    assert!((q / (100.0 * d / 0.9) - 1.0).abs() < 1e-3);
    // Motoring torque Δp D η_mh − T_f: the ideal torque less the pressure-proportional loss.
    let motoring =
        m.pressure_torque(100.0 * BAR) - (m.coulomb_torque(100.0 * BAR) - m.static_friction_nm);
    assert!((motoring / (100.0 * BAR * d * 0.95) - 1.0).abs() < 1e-12);
    // Pumping (load drives it against the pressure): the losses turn around.
    let qp = m.flow(-100.0, 100.0 * BAR).flow_m3_s;
    assert!((qp / (-100.0 * d * 0.9) - 1.0).abs() < 1e-3);
    // Friction: μ_s = Δp_creep D, μ_d = (Δp_max − Δp_creep) D / ω_max.
    let friction = m.friction_torque(200.0);
    assert!((friction - (5.0 * BAR * d + 5.0 * BAR * d)).abs() < 1e-9 * friction);
    assert_eq!(m.friction_torque(0.0), 0.0);
    // The flow's slope is its derivative.
    let h = 10.0;
    for dp in [-3.0 * BAR, 0.2 * BAR, 40.0 * BAR] {
        let fd = (m.flow(0.03, dp + h).flow_m3_s - m.flow(0.03, dp - h).flow_m3_s) / (2.0 * h);
        assert!((m.flow(0.03, dp).d_from - fd).abs() <= 1e-6 * fd.abs().max(1e-15));
    }
}

#[test]
fn cylinder_static_force_and_chamber_volumes() {
    let c = Cylinder::new(
        "cylinder",
        &CylinderParams {
            bore_diameter_m: 0.2,
            rod_diameter_m: 0.1,
            stroke_m: 1.5,
            retracted_length_m: 2.0,
            dead_volume_m3: 1e-3,
            pressure_friction_fraction: 0.02,
            static_friction_pressure_pa: 2.0 * BAR,
            friction_velocity_m_s: 1e-3,
            end_stop_stiffness_n_per_m: 1e8,
            end_stop_damping_n_s_per_m: 1e6,
        },
    )
    .unwrap();
    let (aa, ab) = (
        std::f64::consts::PI * 0.01,
        std::f64::consts::PI * (0.01 - 0.0025),
    );
    assert!(
        (c.pressure_force(100.0 * BAR, 20.0 * BAR) - (100.0 * BAR * aa - 20.0 * BAR * ab)).abs()
            < 1e-6
    );
    let (va, vb) = c.volumes(0.5);
    assert!((va - (aa * 0.5 + 1e-3)).abs() < 1e-15 && (vb - (ab * 1.0 + 1e-3)).abs() < 1e-15);
    // Friction scale k_pf |F| + k_sf A_A.
    assert!((c.friction_scale(-1e5) - (0.02 * 1e5 + 2.0 * BAR * aa)).abs() < 1e-9);
    // End of stroke pushes back, never pulls.
    assert!(c.end_stops.force(1.51, 0.0) < 0.0 && c.end_stops.force(-0.01, 0.0) > 0.0);
    assert_eq!(c.end_stops.force(1.51, -10.0), 0.0);
    assert_eq!(c.end_stops.force(0.7, 3.0), 0.0);
}

#[test]
fn end_stops_are_a_spring_and_damper_beyond_the_limits() {
    let e = EndStops::new(0.0, 10.0, 1e6, 1e5);
    assert!((e.force(10.01, 0.1) - (-1e6 * 0.01 - 1e5 * 0.1)).abs() < 1e-6);
    assert!((e.force(-0.02, -0.1) - (1e6 * 0.02 + 1e5 * 0.1)).abs() < 1e-6);
}

#[test]
fn bad_parameters_are_refused_naming_the_parameter_and_value() {
    // Errors quote the file's name and unit, whatever built the parameters.
    let e =
        Orifice::from_nominal("luffing.directional_valve", &nominal(f64::NAN, 5.0)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "luffing.directional_valve.nominal_flow_l_min = NaN: must be within [0.001, 100000]"
    );
    let e = Orifice::from_nominal("x", &nominal(-0.01, 5.0)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "x.nominal_flow_l_min = -0.01: must be within [0.001, 100000]"
    );
    let mut p = CylinderParams {
        bore_diameter_m: 0.2,
        rod_diameter_m: 0.2,
        stroke_m: 1.0,
        retracted_length_m: 2.0,
        dead_volume_m3: 1e-3,
        pressure_friction_fraction: 0.0,
        static_friction_pressure_pa: 0.0,
        friction_velocity_m_s: 1e-3,
        end_stop_stiffness_n_per_m: 1e8,
        end_stop_damping_n_s_per_m: 0.0,
    };
    assert_eq!(
        Cylinder::new("luffing.cylinder", &p)
            .unwrap_err()
            .to_string(),
        "luffing.cylinder.rod_diameter_m = 0.2: must be smaller than bore_diameter_m = 0.2"
    );
    p.rod_diameter_m = 0.1;
    p.dead_volume_m3 = -1e-3;
    assert_eq!(
        Cylinder::new("c", &p).unwrap_err().to_string(),
        "c.dead_volume_l = -1: must be within [0.001, 10000]"
    );
    // A bound above too: 1e308 l is no line volume (and would take the oil's balance out of
    // the representable numbers).
    p.dead_volume_m3 = 1e305;
    assert_eq!(
        Cylinder::new("c", &p).unwrap_err().to_string(),
        "c.dead_volume_l = 1e308: must be within [0.001, 10000]"
    );
    p.dead_volume_m3 = 1e-3;
    p.pressure_friction_fraction = 0.5;
    assert_eq!(
        Cylinder::new("c", &p).unwrap_err().to_string(),
        "c.pressure_friction_fraction = 0.5: must be within [0, 0.5)"
    );
    let dynamics = ValveDynamics {
        bandwidth_hz: 5.0,
        damping_ratio: 0.8,
        lap: 0.5,
    };
    assert_eq!(
        DirectionalValve::new("v", &nominal(100.0, 5.0), &dynamics)
            .unwrap_err()
            .to_string(),
        "directional_valve.lap = 0.5: must be within [0, 0.5)"
    );
}

#[test]
fn a_table_read_from_a_file_is_converted_to_si_and_checked_in_the_files_units() {
    // Hand conversions: 1 l/min = 1e-3/60 m³/s, 1 bar = 1e5 Pa, 1 cm³/rev = 1e-6/(2π) m³/rad.
    let m: MotorParams = toml::from_str(
        "displacement_cm3_per_rev = 200.0\nvolumetric_efficiency = 0.9\nmechanical_efficiency = 0.9\n\
         creep_pressure_drop_bar = 5.0\nmax_speed_pressure_drop_bar = 10.0\nmax_speed_rad_s = 78.0",
    )
    .unwrap();
    assert!((m.displacement_m3_rad / (200e-6 / std::f64::consts::TAU) - 1.0).abs() < 1e-15);
    assert_eq!(m.creep_pressure_drop_pa, 5.0e5);
    assert_eq!(m.max_speed_pressure_drop_pa, 10.0e5);
    let c: CounterbalanceParams = toml::from_str(
        "nominal_flow_l_min = 650.0\nnominal_pressure_drop_bar = 16.0\ncracking_pressure_bar = 200.0\n\
         pilot_area_ratio = 4.0\npilot_pressure_limit_bar = 50.0\nspring_band_bar = 295.0\n\
         check_cracking_pressure_bar = 1.0\ncheck_spring_band_bar = 1.0\nleakage_l_min_per_bar = 0.6",
    )
    .unwrap();
    assert!((c.nominal_flow_m3_s / (650.0e-3 / 60.0) - 1.0).abs() < 1e-15);
    assert_eq!(c.pilot_limit_pa, 50.0e5);
    assert!((c.leakage_m3_s_pa / (0.6e-3 / 60.0 / 1e5) - 1.0).abs() < 1e-15);
    // A bad value is reported in the file's unit, as the file has it.
    let bad = MotorParams {
        max_speed_pressure_drop_pa: 4.0e5,
        ..m
    };
    assert_eq!(
        Motor::new("slew.motor", &bad).unwrap_err().to_string(),
        "slew.motor.max_speed_pressure_drop_bar = 4: must not be below creep_pressure_drop_bar = 5 \
         (eq. 2.65 would give negative viscous friction)"
    );
    let thin = CounterbalanceParams {
        nominal_flow_m3_s: 0.0,
        ..c
    };
    assert_eq!(
        thin.check("telescope.counterbalance")
            .unwrap_err()
            .to_string(),
        "telescope.counterbalance.nominal_flow_l_min = 0: must be within [0.001, 100000]"
    );
    // Unknown and missing fields are refused by name.
    let e = toml::from_str::<NominalFlow>("nominal_flow_l_min = 1.0\nnominal_pressure_drop = 5.0")
        .unwrap_err()
        .to_string();
    assert!(e.contains("nominal_pressure_drop"), "{e}");
    let e = toml::from_str::<NominalFlow>("nominal_flow_l_min = 1.0")
        .unwrap_err()
        .to_string();
    assert!(e.contains("nominal_pressure_drop_bar"), "{e}");
}
