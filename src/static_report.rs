//! `gangway static`: settle the gangway at a pose, held with the valves centred, and report
//! the steady pressures and joint loads.

use serde::Serialize;

use crate::error::Result;
use crate::joints::JointPositions;
use crate::model::Model;
use crate::plant::Backend;
use crate::simulation::{Simulation, Stepping};
use crate::units::pa_to_bar;
use crate::vessel_motion::MotionSource;

/// Longest settling run, in s.
pub const MAX_SETTLE_S: f64 = 60.0;
/// Settled when every joint moves slower than this (rad/s or m/s) …
const SETTLED_JOINT_RATE: f64 = 1e-5;
/// … and no actuator pressure changed by more than this over the last second, in Pa.
const SETTLED_PRESSURE_CHANGE_PA: f64 = 0.01e5;

#[derive(Debug, Clone, Serialize)]
pub struct LuffPressures {
    pub chamber_a_bar: f64,
    pub chamber_b_bar: f64,
    /// p_A − p_B/μ_c, eq. 2.78.
    pub load_pressure_bar: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct MotorPressures {
    pub port_a_bar: f64,
    pub port_b_bar: f64,
    pub delta_p_bar: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct JointLoads {
    pub slew_torque_nm: f64,
    pub luff_torque_nm: f64,
    pub telescope_force_n: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct StaticPose {
    pub slew_deg: f64,
    pub luff_deg: f64,
    pub telescope_m: f64,
    pub heel_deg: f64,
    pub trim_deg: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct StaticReport {
    pub backend: &'static str,
    /// The pose asked for.
    pub pose: StaticPose,
    /// Where it settled.
    pub settled_pose: StaticPose,
    pub luff: LuffPressures,
    pub slew: MotorPressures,
    pub telescope: MotorPressures,
    pub joint_loads: JointLoads,
    pub settled: bool,
    /// Why not settled, if so.
    pub reason: Option<String>,
    pub settle_time_s: f64,
}

fn motor(c: &hydraulics::Circuit) -> MotorPressures {
    let (a, b) = (c.actuator_a_pressure_pa(), c.actuator_b_pressure_pa());
    MotorPressures {
        port_a_bar: pa_to_bar(a),
        port_b_bar: pa_to_bar(b),
        delta_p_bar: pa_to_bar(a - b),
    }
}

/// Settles at `q` with the vessel heeled and trimmed (rad).
pub fn settle(
    model: &Model,
    backend: Backend,
    q: &JointPositions,
    heel_rad: f64,
    trim_rad: f64,
) -> Result<StaticReport> {
    let mut sim = Simulation::new(
        model,
        backend,
        q,
        MotionSource::fixed(heel_rad, trim_rad),
        Stepping::from_model(model),
    )?;
    let dt = sim.stepping.mechanics_step_s;
    let per_second = (1.0 / dt).round() as usize;
    let pressures = |s: &Simulation| {
        [&s.circuits.slew, &s.circuits.luffing, &s.circuits.telescope]
            .map(|c| [c.actuator_a_pressure_pa(), c.actuator_b_pressure_pa()])
    };
    let mut last = pressures(&sim);
    let mut settled = false;
    let mut steps = 0;
    while sim.time_s < MAX_SETTLE_S {
        sim.step([0.0; 3])?;
        steps += 1;
        if steps % per_second == 0 {
            let now = pressures(&sim);
            let change = now
                .iter()
                .flatten()
                .zip(last.iter().flatten())
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let rate = sim
                .plant
                .joints()
                .velocities
                .iter()
                .map(|v| v.abs())
                .fold(0.0, f64::max);
            last = now;
            if change < SETTLED_PRESSURE_CHANGE_PA && rate < SETTLED_JOINT_RATE {
                settled = true;
                break;
            }
        }
    }
    let joints = sim.plant.joints().positions;
    let mut reason = (!settled).then(|| format!("still moving after {MAX_SETTLE_S} s"));
    for (i, name) in ["slew", "luff"].iter().enumerate() {
        let j = model.mechanism.actuated_joint(i);
        let v = joints.as_vector()[i];
        if (v - j.lower).abs() < 1e-6 || (v - j.upper).abs() < 1e-6 {
            settled = false;
            reason = Some(format!(
                "the {name} joint rests on its limit ({:.3} deg)",
                v.to_degrees()
            ));
        }
    }
    let cyl = &model.params.luffing.cylinder;
    let mu = cyl.piston_area_m2() / cyl.annulus_area_m2();
    let (pa, pb) = (
        sim.circuits.luffing.actuator_a_pressure_pa(),
        sim.circuits.luffing.actuator_b_pressure_pa(),
    );
    let lever = model
        .luff_geometry()
        .length_rate_per_angle(joints.luff_angle_rad);
    let pose = |q: &JointPositions| StaticPose {
        slew_deg: q.slew_angle_rad.to_degrees(),
        luff_deg: q.luff_angle_rad.to_degrees(),
        telescope_m: q.telescope_extension_m,
        heel_deg: heel_rad.to_degrees(),
        trim_deg: trim_rad.to_degrees(),
    };
    Ok(StaticReport {
        backend: backend.name(),
        pose: pose(q),
        settled_pose: pose(&joints),
        luff: LuffPressures {
            chamber_a_bar: pa_to_bar(pa),
            chamber_b_bar: pa_to_bar(pb),
            load_pressure_bar: pa_to_bar(pa - pb / mu),
        },
        slew: motor(&sim.circuits.slew),
        telescope: motor(&sim.circuits.telescope),
        joint_loads: JointLoads {
            slew_torque_nm: sim.efforts.slew.pressure_effort,
            luff_torque_nm: sim.efforts.luff.pressure_effort * lever,
            telescope_force_n: sim.efforts.telescope.pressure_effort,
        },
        settled,
        reason,
        settle_time_s: sim.time_s,
    })
}
