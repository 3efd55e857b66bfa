//! A luffing step on a fixed equivalent mass, with the `hydraulics` crate alone: the spec's
//! luffing circuit (appendix C.5) lifting the parked boom's load, valve at half command.
//!
//! `cargo run --release --example hydraulic_luff_step [-- --quick]`

use hydraulics::circuit::{
    CompensatorParams, CounterbalanceParams, DirectionalValveParams, NominalFlow,
};
use hydraulics::cylinder::CylinderParams;
use hydraulics::mass_load::MassLoad;
use hydraulics::{ActuatorMotion, ActuatorParams, Circuit, CircuitParams, Fluid};

const BAR: f64 = 1e5;

fn flow(l_min: f64, bar: f64) -> NominalFlow {
    NominalFlow {
        nominal_flow_m3_s: l_min / 60_000.0,
        nominal_pressure_drop_pa: bar * BAR,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let quick = std::env::args().any(|a| a == "--quick");
    // Appendix C.5: 650 l/min valve and compensator, counterbalance valve on the piston side,
    // the 250/175 mm equivalent cylinder with a 1.7 m stroke.
    let params = CircuitParams {
        name: "luffing".into(),
        fluid: Fluid::new(875e6)?,
        supply_pressure_pa: 250.0 * BAR,
        tank_pressure_pa: 1.0 * BAR,
        node_volume_m3: 1e-3,
        directional_valve: DirectionalValveParams {
            nominal: flow(650.0, 5.0),
            bandwidth_hz: 5.0,
            damping_ratio: 0.8,
            lap: 0.01,
        },
        compensator: CompensatorParams {
            nominal: flow(650.0, 5.0),
            setting_pa: 5.0 * BAR,
            spring_band_pa: 1.0 * BAR,
        },
        counterbalance_a: Some(CounterbalanceParams {
            nominal: flow(650.0, 16.0),
            cracking_pressure_pa: 200.0 * BAR,
            pilot_area_ratio: 4.0,
            pilot_limit_pa: 50.0 * BAR,
            spring_band_pa: 295.0 * BAR,
            check_cracking_pressure_pa: 1.0 * BAR,
            check_spring_band_pa: 1.0 * BAR,
            leakage_m3_s_pa: 0.0,
        }),
        counterbalance_b: None,
        cross_relief: None,
        actuator: ActuatorParams::Cylinder(CylinderParams {
            bore_diameter_m: 0.25,
            rod_diameter_m: 0.175,
            stroke_m: 1.7,
            dead_volume_m3: 1e-3,
            pressure_friction_fraction: 0.02,
            static_friction_pressure_pa: 2.0 * BAR,
            friction_velocity_m_s: 1e-3,
            end_stop_stiffness_n_m: 1e8,
            end_stop_damping_n_s_m: 1e6,
        }),
    };
    let mut circuit = Circuit::new(&params)?;
    // The parked boom on the cylinder: 717 kN·m through a 2.125 m lever, 227 t equivalent mass
    // (eq. 2.44), at 0.77 m of stroke.
    let load_n = 717_297.5 / 2.1252;
    circuit.preload(load_n);
    let mut mass = MassLoad::new(227_000.0, 0.7705);
    let dt = 1e-3;
    let duration = if quick { 2.0 } else { 12.0 };
    println!("   t (s)   command   p_A (bar)   p_B (bar)   stroke (m)   speed (m/s)");
    for k in 0..(duration / dt) as usize {
        let t = k as f64 * dt;
        let command = if (1.0..4.0).contains(&t) { 0.5 } else { 0.0 };
        // Mechanics first, on the last pressures; then the hydraulics with the new motion.
        let load = circuit.actuator_load(&ActuatorMotion {
            position: mass.position,
            velocity: mass.velocity,
        });
        mass.step_with(&load, -load_n, dt);
        circuit.step(
            command,
            ActuatorMotion {
                position: mass.position,
                velocity: mass.velocity,
            },
            dt,
        )?;
        if k % 250 == 0 {
            println!(
                "{t:8.2} {command:9.2} {:11.1} {:11.1} {:12.4} {:13.4}",
                circuit.actuator_a_pressure_pa() / BAR,
                circuit.actuator_b_pressure_pa() / BAR,
                mass.position,
                mass.velocity
            );
        }
    }
    Ok(())
}
