//! The gangway's three circuits, built from the hydraulic sections of `gangway.toml`:
//! one [`hydraulics::Circuit`] type, three parameter sets (appendix C.5-C.7).
//!
//! - Slew: motor through the slew gear, counterbalance valves on both lines, cross-port
//!   reliefs, pressure compensator. Output: slew angle (rad) and torque (N·m).
//! - Luffing: cylinder (250/175 mm equivalent), counterbalance valve on the piston side,
//!   pressure compensator. Output: cylinder stroke (m) and force (N).
//! - Telescope: motor through its gear and winch drum, counterbalance valves, reliefs,
//!   pressure compensator. Output: telescope extension (m) and force (N).

use hydraulics::circuit::{
    CompensatorParams, CounterbalanceParams, DirectionalValveParams, NominalFlow, ReliefParams,
};
use hydraulics::cylinder::CylinderParams;
use hydraulics::motor::{MotorParams, Transmission};
use hydraulics::{ActuatorParams, Circuit, CircuitParams, Fluid, ParamError};

use crate::axis::PerAxis;
use crate::error::{Error, Result};
use crate::params::{self, Params};
use crate::units::{bar_to_pa, l_min_to_m3_s};

/// The three circuits, one per axis (the luff's is the luffing circuit).
pub type Circuits = PerAxis<Circuit>;

fn nominal(flow_l_min: f64, drop_bar: f64) -> NominalFlow {
    NominalFlow {
        nominal_flow_m3_s: l_min_to_m3_s(flow_l_min),
        nominal_pressure_drop_pa: bar_to_pa(drop_bar),
    }
}

fn compensator(p: &params::PressureCompensatorParams) -> CompensatorParams {
    CompensatorParams {
        nominal: nominal(p.nominal_flow_l_min, p.nominal_pressure_drop_bar),
        setting_pa: bar_to_pa(p.setting_bar),
        spring_band_pa: bar_to_pa(p.spring_band_bar),
    }
}

fn counterbalance(p: &params::CounterbalanceParams) -> CounterbalanceParams {
    CounterbalanceParams {
        nominal: nominal(p.nominal_flow_l_min, p.nominal_pressure_drop_bar),
        cracking_pressure_pa: bar_to_pa(p.cracking_pressure_bar),
        pilot_area_ratio: p.pilot_area_ratio,
        pilot_limit_pa: bar_to_pa(p.pilot_pressure_limit_bar),
        spring_band_pa: bar_to_pa(p.spring_band_bar),
        check_cracking_pressure_pa: bar_to_pa(p.check_cracking_pressure_bar),
        check_spring_band_pa: bar_to_pa(p.check_spring_band_bar),
        leakage_m3_s_pa: l_min_to_m3_s(p.leakage_l_min_per_bar) / bar_to_pa(1.0),
    }
}

fn valve(p: &Params, v: &params::NominalFlow) -> DirectionalValveParams {
    DirectionalValveParams {
        nominal: nominal(v.nominal_flow_l_min, v.nominal_pressure_drop_bar),
        bandwidth_hz: p.directional_valve.bandwidth_hz,
        damping_ratio: p.directional_valve.damping_ratio,
        lap: p.directional_valve.lap,
    }
}

fn fluid(p: &Params) -> std::result::Result<Fluid, ParamError> {
    Fluid::with_air(p.fluid.bulk_modulus_pa, p.fluid.entrained_air_fraction)
}

/// A motor circuit (slew or telescope).
fn motor_circuit(
    p: &Params,
    name: &str,
    c: &params::MotorCircuit,
) -> std::result::Result<CircuitParams, ParamError> {
    let m = &c.motor;
    Ok(CircuitParams {
        name: name.to_string(),
        fluid: fluid(p)?,
        supply_pressure_pa: p.fluid.supply_pressure_pa(),
        tank_pressure_pa: p.fluid.tank_pressure_pa(),
        node_volume_m3: c.node_volume_l * 1e-3,
        directional_valve: valve(p, &c.directional_valve),
        compensator: compensator(&c.pressure_compensator),
        counterbalance_a: Some(counterbalance(&c.counterbalance)),
        counterbalance_b: Some(counterbalance(&c.counterbalance)),
        cross_relief: Some(ReliefParams {
            nominal: nominal(
                c.relief.nominal_flow_l_min,
                c.relief.nominal_pressure_drop_bar,
            ),
            cracking_pressure_pa: bar_to_pa(c.relief.cracking_pressure_bar),
            spring_band_pa: bar_to_pa(c.relief.spring_band_bar),
        }),
        actuator: ActuatorParams::Motor {
            motor: MotorParams {
                displacement_m3_rad: m.displacement_m3_per_rad(),
                volumetric_efficiency: m.volumetric_efficiency,
                mechanical_efficiency: m.mechanical_efficiency,
                creep_pressure_drop_pa: bar_to_pa(m.creep_pressure_drop_bar),
                max_speed_pressure_drop_pa: bar_to_pa(m.max_speed_pressure_drop_bar),
                max_speed_rad_s: m.max_speed_rad_s,
            },
            transmission: Transmission {
                gear_ratio: c.gear_ratio,
                drum_radius_m: c.drum_radius_m,
            },
        },
    })
}

/// The luffing circuit.
fn luffing_circuit(p: &Params) -> std::result::Result<CircuitParams, ParamError> {
    let l = &p.luffing;
    let cyl = &l.cylinder;
    Ok(CircuitParams {
        name: "luffing".to_string(),
        fluid: fluid(p)?,
        supply_pressure_pa: p.fluid.supply_pressure_pa(),
        tank_pressure_pa: p.fluid.tank_pressure_pa(),
        node_volume_m3: l.node_volume_l * 1e-3,
        directional_valve: valve(p, &l.directional_valve),
        compensator: compensator(&l.pressure_compensator),
        counterbalance_a: Some(counterbalance(&l.counterbalance)),
        counterbalance_b: None,
        cross_relief: None,
        actuator: ActuatorParams::Cylinder(CylinderParams {
            bore_diameter_m: cyl.bore_diameter_m,
            rod_diameter_m: cyl.rod_diameter_m,
            stroke_m: cyl.stroke_m,
            dead_volume_m3: cyl.dead_volume_m3(),
            pressure_friction_fraction: cyl.pressure_friction_fraction,
            static_friction_pressure_pa: bar_to_pa(cyl.static_friction_pressure_bar),
            friction_velocity_m_s: cyl.friction_velocity_m_s,
            end_stop_stiffness_n_m: cyl.end_stop_stiffness_n_per_m,
            end_stop_damping_n_s_m: cyl.end_stop_damping_n_s_per_m,
        }),
    })
}

/// Parameters of each circuit, in SI.
pub fn circuit_params(p: &Params) -> std::result::Result<[CircuitParams; 3], ParamError> {
    Ok([
        motor_circuit(p, "slew", &p.slew)?,
        luffing_circuit(p)?,
        motor_circuit(p, "telescope", &p.telescope)?,
    ])
}

impl Circuits {
    /// Builds the three circuits; `file` names the parameter file in errors.
    pub fn from_params(p: &Params, file: &str) -> Result<Circuits> {
        let wrap = |e: ParamError| {
            Error::invalid(
                file,
                format!("{}.{}", e.component, e.parameter),
                e.value,
                e.reason,
            )
        };
        let [slew, luffing, telescope] = circuit_params(p).map_err(wrap)?;
        Ok(PerAxis::new(
            Circuit::new(&slew).map_err(wrap)?,
            Circuit::new(&luffing).map_err(wrap)?,
            Circuit::new(&telescope).map_err(wrap)?,
        ))
    }
}
