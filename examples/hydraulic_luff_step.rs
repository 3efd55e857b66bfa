//! A luffing step on a fixed equivalent mass, with the `hydraulics` crate alone: the spec's
//! luffing circuit (appendix C.5) lifting the parked boom's load, valve at half command.
//!
//! `cargo run --release --example hydraulic_luff_step [-- --quick]`

const BAR: f64 = 1e5;

use hydraulics::mass_load::MassLoad;
use hydraulics::{
    ActuatorMotion, Circuit, CircuitLayout, CircuitParams, CylinderCircuitParams, FluidParams,
    ValveDynamics,
};

/// Appendix C.5, in the parameter file's units: 650 l/min valve and compensator, a
/// counterbalance valve on the piston side, the 250/175 mm equivalent cylinder with a
/// 1.7 m stroke.
const LUFFING: &str = r#"
node_volume_l = 1.0
[directional_valve]
nominal_flow_l_min = 650.0
nominal_pressure_drop_bar = 5.0
[pressure_compensator]
nominal_flow_l_min = 650.0
nominal_pressure_drop_bar = 5.0
setting_bar = 5.0
spring_band_bar = 1.0
[counterbalance]
nominal_flow_l_min = 650.0
nominal_pressure_drop_bar = 16.0
cracking_pressure_bar = 200.0
pilot_area_ratio = 4.0
pilot_pressure_limit_bar = 50.0
spring_band_bar = 295.0
check_cracking_pressure_bar = 1.0
check_spring_band_bar = 1.0
leakage_l_min_per_bar = 0.0
[cylinder]
bore_diameter_m = 0.250
rod_diameter_m = 0.175
stroke_m = 1.700
retracted_length_m = 2.285
dead_volume_l = 1.0
pressure_friction_fraction = 0.02
static_friction_pressure_bar = 2.0
friction_velocity_m_s = 0.001
end_stop_stiffness_n_per_m = 1.0e8
end_stop_damping_n_s_per_m = 1.0e6
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let quick = std::env::args().any(|a| a == "--quick");
    let fluid: FluidParams = toml::from_str(
        "bulk_modulus_pa = 875.0e6\nsupply_pressure_bar = 250.0\ntank_pressure_bar = 1.0\nentrained_air_fraction = 0.0\ndensity_kg_m3 = 870.0",
    )?;
    let valve_dynamics: ValveDynamics =
        toml::from_str("bandwidth_hz = 5.0\ndamping_ratio = 0.8\nlap = 0.01")?;
    let luffing: CylinderCircuitParams = toml::from_str(LUFFING)?;
    let params = CircuitParams {
        name: "luffing".into(),
        fluid,
        valve_dynamics,
        layout: CircuitLayout::Cylinder(luffing),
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
