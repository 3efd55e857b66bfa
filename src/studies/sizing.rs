//! System sizing: Table 3.4 by the method of appendix D, with the components of Table 3.3.
//!
//! Appendix D is partial. Its missing inputs are reconstructed from section 3.1.3:
//! - joint speeds for a tip speed of 2 m/s along x, y and z at once, at the parked pose
//!   (D: `qd = (IK(pos + vMax·dt) − IK(pos))/dt`; here the exact limit, J⁻¹·v, eq. 2.28);
//! - joint accelerations from a 2 s ramp: q̈ = q̇·a_max/v_max with a_max = v_max/t_ramp;
//! - inertias and gravity levers with the telescope fully extended (D: `rMax − rMin`);
//! - tip loads of eq. 3.1 at maximum radius, with the dynamic amplification factor;
//! - slew: heel of 5° on the boom and telescope masses (D: `sind(heelAngle)`);
//! - telescope: gravity along the boom at the extreme luff angle plus the heel
//!   (D: `sind(boomAngleMax)`); 15° + 5° = 20° reproduces Table 3.4's 235 bar;
//! - luff: the two physical 175 mm cylinders of Table 3.3 (D: `Aluff = 2·π/4·dLuff²`).
//!
//! Where D measures every lever from the slew axis (`rBoom = 9.993`), the luff torque
//! here takes its levers from the luff pivot, as the physics asks; and D's
//! `Tboom = qdd(1)·Jboom` uses the slew acceleration, read here as the luff's (qdd(2)).
//! Each changes its figure by under 0.5 %.

use nalgebra::{Point3, Vector3};
use serde::Serialize;

use crate::base::error::Result;
use crate::base::units::pa_to_bar;
use crate::model::joint_space_dynamics::STANDARD_GRAVITY_M_S2;
use crate::model::joints::JointPositions;
use crate::model::Model;

/// Pressure and speed of one rotary axis.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RotaryAxis {
    pub delta_p_bar: f64,
    pub angular_speed_rad_s: f64,
    pub linear_speed_m_s: f64,
}

/// Pressure and speed of the telescope.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct LinearAxis {
    pub delta_p_bar: f64,
    pub linear_speed_m_s: f64,
}

/// The inputs that appendix D leaves out, as reconstructed.
#[derive(Debug, Clone, Serialize)]
pub struct Assumptions {
    pub tip_speed_m_s: f64,
    pub ramp_time_s: f64,
    pub tip_acceleration_m_s2: f64,
    pub heel_deg: f64,
    pub tip_load_n: [f64; 3],
    pub dynamic_amplification_factor: f64,
    pub gravity_m_s2: f64,
    pub min_radius_m: f64,
    pub max_radius_m: f64,
    pub joint_speed_pose: &'static str,
    pub joint_speeds_for_tip_speed: [f64; 3],
    pub joint_accelerations: [f64; 3],
    pub telescope_inclination_deg: f64,
    pub slew_inertia_kgm2: f64,
    pub luff_inertia_kgm2: f64,
    pub boom_lever_from_slew_axis_m: f64,
    pub telescope_lever_from_slew_axis_m: f64,
    pub boom_lever_from_luff_pivot_m: f64,
    pub telescope_lever_from_luff_pivot_m: f64,
    pub luff_cylinder_area_m2: f64,
    pub luff_cylinder_lever_m: f64,
    pub notes: Vec<&'static str>,
}

/// Table 3.4.
#[derive(Debug, Clone, Serialize)]
pub struct Sizing {
    pub slew: RotaryAxis,
    pub luffing: RotaryAxis,
    pub telescope: LinearAxis,
    pub assumptions: Assumptions,
}

/// Reproduces Table 3.4 from the model.
pub fn size(model: &Model) -> Result<Sizing> {
    let p = &model.params;
    let req = &p.sizing;
    let mech = &model.mechanism;
    let dh = model.dh();
    let luff = model.luff_geometry();
    let g = STANDARD_GRAVITY_M_S2;
    let daf = req.dynamic_amplification_factor;

    // Joint speeds and accelerations for the tip requirement, at the parked pose.
    let home = JointPositions::default();
    let v_max = req.tip_speed_m_s;
    let a_max = v_max / req.ramp_time_s;
    let qd = dh.joint_velocity(&home, &Vector3::repeat(v_max))?;
    let qdd = qd * (a_max / v_max);

    // Levers: centres of mass with the telescope fully extended.
    let stroke_m = mech.actuated_joint(2).upper;
    let extended = JointPositions::new(0.0, 0.0, stroke_m);
    let poses = mech.link_poses(&extended);
    let king = mech.link_index("king")?;
    let boom = mech.link_index("boom")?;
    let tele = mech.link_index("telescope")?;
    let centre_in_king = |l: usize| {
        let c = poses[king].inverse() * poses[l] * Point3::from(mech.links[l].com_m);
        c.coords
    };
    let pivot_x = mech.actuated_joint(1).origin.translation.x;
    let (r_boom, r_tele) = (centre_in_king(boom).x, centre_in_king(tele).x);
    let (x_boom, x_tele) = (r_boom - pivot_x, r_tele - pivot_x);
    let (m_boom, m_tele) = (mech.links[boom].mass_kg, mech.links[tele].mass_kg);
    let principal = |l: usize, axis: usize| mech.links[l].inertia_kgm2[(axis, axis)];
    let r_min = dh.tip_position(&home).xy().norm();
    let r_max = dh.tip_position(&extended).xy().norm();
    let heel = req.heel_deg.to_radians();
    let [fx, fy, fz] = req.tip_load_n;

    // Slew (D: jKing about z; boom and telescope "in Y axis (Z is almost equal)").
    let slew = &p.slew;
    let j_slew = principal(king, 2)
        + principal(boom, 1)
        + m_boom * r_boom * r_boom
        + principal(tele, 1)
        + m_tele * r_tele * r_tele;
    let t_slew =
        (qdd[0] * j_slew + (m_boom * r_boom + m_tele * r_tele) * g * heel.sin() + r_max * fy) * daf
            / slew.motor.mechanical_efficiency;
    let d_slew = slew.motor.displacement_m3_rad;
    let dp_slew = t_slew / slew.gear_ratio / d_slew;
    let w_slew = slew.directional_valve.nominal_flow_m3_s * slew.motor.volumetric_efficiency
        / d_slew
        / slew.gear_ratio;
    let jac = dh.jacobian(&home);

    // Luffing, through the cylinder lever of eq. 2.32 at the parked angle.
    let j_luff = principal(boom, 1)
        + m_boom * x_boom * x_boom
        + principal(tele, 1)
        + m_tele * x_tele * x_tele;
    let t_luff = qdd[1] * j_luff + (m_boom * x_boom + m_tele * x_tele) * g + r_max * fz;
    let f_luff = luff.force_from_torque(t_luff, 0.0) * daf;
    let area = req.luffing_cylinders.piston_area_m2();
    let dp_luff = f_luff / area;
    let w_luff =
        p.luffing.directional_valve.nominal_flow_m3_s / area / luff.length_rate_per_angle(0.0);

    // Telescope, through the winch drum.
    let tel = &p.telescope;
    let inclination = mech.actuated_joint(1).upper + heel;
    let f_tele = qdd[2] * m_tele + m_tele * g * inclination.sin() + fx;
    let drum = p.telescope_drum_radius_m();
    let t_tele = f_tele * drum * daf / tel.motor.mechanical_efficiency;
    let d_tele = tel.motor.displacement_m3_rad;
    let dp_tele = t_tele / tel.gear_ratio / d_tele;
    let v_tele = tel.directional_valve.nominal_flow_m3_s * tel.motor.volumetric_efficiency
        / d_tele
        / tel.gear_ratio
        * drum;

    Ok(Sizing {
        slew: RotaryAxis {
            delta_p_bar: pa_to_bar(dp_slew),
            angular_speed_rad_s: w_slew,
            linear_speed_m_s: jac.column(0).norm() * w_slew,
        },
        luffing: RotaryAxis {
            delta_p_bar: pa_to_bar(dp_luff),
            angular_speed_rad_s: w_luff,
            linear_speed_m_s: jac.column(1).norm() * w_luff,
        },
        telescope: LinearAxis {
            delta_p_bar: pa_to_bar(dp_tele),
            linear_speed_m_s: v_tele,
        },
        assumptions: Assumptions {
            tip_speed_m_s: v_max,
            ramp_time_s: req.ramp_time_s,
            tip_acceleration_m_s2: a_max,
            heel_deg: req.heel_deg,
            tip_load_n: req.tip_load_n,
            dynamic_amplification_factor: daf,
            gravity_m_s2: g,
            min_radius_m: r_min,
            max_radius_m: r_max,
            joint_speed_pose: "parked: slew 0, luff 0, telescope retracted",
            joint_speeds_for_tip_speed: qd.into(),
            joint_accelerations: qdd.into(),
            telescope_inclination_deg: inclination.to_degrees(),
            slew_inertia_kgm2: j_slew,
            luff_inertia_kgm2: j_luff,
            boom_lever_from_slew_axis_m: r_boom,
            telescope_lever_from_slew_axis_m: r_tele,
            boom_lever_from_luff_pivot_m: x_boom,
            telescope_lever_from_luff_pivot_m: x_tele,
            luff_cylinder_area_m2: area,
            luff_cylinder_lever_m: luff.length_rate_per_angle(0.0),
            notes: vec![
                "joint speeds: J^-1 (v, v, v) at the parked pose (appendix D's finite-difference IK, exact)",
                "joint accelerations: joint speeds x a_max / v_max, a_max = tip speed / ramp time",
                "inertias and levers: telescope fully extended; tip loads at maximum radius",
                "slew: heel on boom and telescope weight, side load Fy at maximum radius, / eta_mh",
                "luff: levers from the luff pivot, uses the luff acceleration, two physical cylinders, no eta",
                "telescope: gravity along the boom at extreme luff angle + heel, axial load Fx, / eta_mh",
                "speeds: valve nominal flow; motors x eta_v; tip speed = |Jacobian column| x joint speed",
            ],
        },
    })
}
