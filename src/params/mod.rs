//! `model/gangway.toml`: every parameter that is not mechanism geometry or mass, typed.
//!
//! The file's names carry its units (bar, l/min, cm3/rev, degrees at this edge). The
//! hydraulic tables are declared once, in the `hydraulics` crate ([`hydraulics::parameters!`]):
//! SI fields read from the file's names and units, each with one range. Unknown fields are
//! rejected, and [`Params::validate`] checks ranges with errors that name file, field and
//! value in the file's unit.

mod brakes;
mod control;
mod hydraulic;
mod plant_alarms;
mod stepping;
pub mod validate;

pub use brakes::BrakeParams;
pub use control::*;
pub use hydraulic::*;
pub use plant_alarms::PlantAlarmParams;
pub use stepping::{Stepping, SteppingError};

use serde::Deserialize;

use crate::base::error::{Error, Result};
use crate::params::validate::Checker;

/// The whole parameter file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    pub kinematics: DhLengths,
    pub luff_cylinder_geometry: LuffCylinderAnchors,
    pub fluid: FluidParams,
    pub directional_valve: ValveDynamics,
    pub slew: SlewCircuit,
    pub luffing: LuffingCircuit,
    pub telescope: TelescopeCircuit,
    pub joint_stops: JointStops,
    pub brakes: BrakeParams,
    pub plant_alarms: PlantAlarmParams,
    pub turbine: Turbine,
    pub contact: Contact,
    pub simulation: Simulation,
    pub sizing: SizingRequirements,
    /// Named vessel motions (sums of sinusoids).
    pub sea_states: std::collections::BTreeMap<String, SeaState>,
}

/// One sinusoid: amplitude · sin(frequency · t + phase).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wave {
    /// In m (surge, sway, heave) or degrees (roll, pitch, yaw), as the key says.
    pub amplitude: f64,
    /// Angular frequency, in rad/s.
    pub frequency_rad_s: f64,
    /// Phase, in rad.
    #[serde(default)]
    pub phase_rad: f64,
}

/// A vessel motion: sinusoids per degree of freedom (fig. 2.3 axes, z up).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaState {
    #[serde(default)]
    pub surge_m: Vec<Wave>,
    #[serde(default)]
    pub sway_m: Vec<Wave>,
    #[serde(default)]
    pub heave_m: Vec<Wave>,
    #[serde(default)]
    pub roll_deg: Vec<Wave>,
    #[serde(default)]
    pub pitch_deg: Vec<Wave>,
    #[serde(default)]
    pub yaw_deg: Vec<Wave>,
}

impl SeaState {
    /// The six lists in degree-of-freedom order, with their key names.
    pub fn dofs(&self) -> [(&'static str, &[Wave]); 6] {
        [
            ("surge_m", &self.surge_m),
            ("sway_m", &self.sway_m),
            ("heave_m", &self.heave_m),
            ("roll_deg", &self.roll_deg),
            ("pitch_deg", &self.pitch_deg),
            ("yaw_deg", &self.yaw_deg),
        ]
    }

    pub(crate) fn validate(&self, c: &Checker) -> Result<()> {
        for (key, waves) in self.dofs() {
            for (i, w) in waves.iter().enumerate() {
                let t = c.table(&format!("{key}[{i}]"));
                t.finite("amplitude", w.amplitude)?;
                t.non_negative("frequency_rad_s", w.frequency_rad_s)?;
                t.finite("phase_rad", w.phase_rad)?;
                if key.ends_with("_deg") {
                    t.within("amplitude", w.amplitude, -45.0, 45.0)?;
                }
            }
        }
        Ok(())
    }
}

/// Time stepping. The hydraulic step (the tick) is derived: the plant step over the
/// substeps.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Step of the plant (multibody or equivalent), in s.
    pub mechanics_step_s: f64,
    /// Hydraulic steps per plant step.
    pub hydraulic_substeps: usize,
    /// rapier solver iterations (substeps) per plant step.
    pub solver_iterations: usize,
}

/// Table 2.1: the DH lengths (eq. 2.14-2.16).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DhLengths {
    /// Slew bearing to luff pivot, vertical, in m.
    pub l1_m: f64,
    /// Slew axis to luff pivot, horizontal, in m.
    pub l2_m: f64,
    /// Luff pivot to tip along the boom with the telescope retracted, in m.
    pub l3_m: f64,
    /// Boom axis to tip, normal to the boom, in m.
    pub l4_m: f64,
}

/// Table 2.3 and fig. 2.7: the luff cylinder anchors, measured from the luff pivot.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LuffCylinderAnchors {
    /// King anchor, outboard of the pivot, in m.
    pub l1_m: f64,
    /// King anchor, below the pivot, in m.
    pub l2_m: f64,
    /// Boom anchor, below the boom axis, in m.
    pub l3_m: f64,
    /// Boom anchor, along the boom, in m.
    pub l4_m: f64,
}

/// The slew and luff limits of the URDF as spring-dampers that act only beyond them, as
/// appendix C.7 does for the telescope (values not given in the spec). A stop is then a load
/// that can be read (`gangway static` reports it), where a rigid constraint's reaction could
/// not: rapier does not write multibody limit impulses back.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointStops {
    /// Slew stop stiffness beyond a limit, in N·m/rad.
    pub slew_stiffness_n_m_per_rad: f64,
    /// Slew stop damping beyond a limit, in N·m·s/rad.
    pub slew_damping_n_m_s_per_rad: f64,
    /// Luff stop stiffness beyond a limit, in N·m/rad.
    pub luff_stiffness_n_m_per_rad: f64,
    /// Luff stop damping beyond a limit, in N·m·s/rad.
    pub luff_damping_n_m_s_per_rad: f64,
}

/// The tip-turbine contact, eq. 2.38-2.40.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contact {
    /// Contact spring k_s (eq. 2.38), in N/m.
    pub stiffness_n_per_m: f64,
    /// Contact damping along the normal, in N·s/m.
    pub damping_n_s_per_m: f64,
    /// Sliding friction coefficient (eq. 2.40 reads as coefficient 1).
    pub friction_coefficient: f64,
    /// Velocity scale v0 of the tanh friction (eq. 2.40), in m/s.
    pub friction_velocity_m_s: f64,
    /// Radius of the bumper at the tip, in m.
    pub tip_radius_m: f64,
}

/// The wind turbine: a vertical cylinder in the world frame.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Turbine {
    /// World x, y of the cylinder axis, in m.
    pub axis_position_m: [f64; 2],
    /// Cylinder radius, in m.
    pub radius_m: f64,
    /// World z of the cylinder's bottom, in m.
    pub bottom_z_m: f64,
    /// World z of the cylinder's top, in m.
    pub top_z_m: f64,
}

/// Section 3.1.3 and appendix D: the design requirements behind Table 3.4.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SizingRequirements {
    /// Tip speed required along each axis, in m/s.
    pub tip_speed_m_s: f64,
    /// Time from zero to full speed, in s.
    pub ramp_time_s: f64,
    /// Maximum heel, in degrees.
    pub heel_deg: f64,
    /// External tip load in the gangway frame (eq. 3.1), in N.
    pub tip_load_n: [f64; 3],
    /// Dynamic amplification factor (eq. 3.1).
    pub dynamic_amplification_factor: f64,
    /// The physical luffing cylinders (Table 3.3).
    pub luffing_cylinders: PhysicalCylinders,
}

/// A set of identical cylinders acting in parallel.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalCylinders {
    pub count: u32,
    /// Bore diameter of each cylinder, in m.
    pub bore_diameter_m: f64,
    /// Rod diameter of each cylinder, in m.
    pub rod_diameter_m: f64,
}

impl PhysicalCylinders {
    /// Total piston-side area of all cylinders, in m².
    pub fn piston_area_m2(&self) -> f64 {
        self.count as f64 * std::f64::consts::FRAC_PI_4 * self.bore_diameter_m.powi(2)
    }
}

impl Params {
    /// The telescope winch's drum radius, in m (present: checked when the model loads).
    pub fn telescope_drum_radius_m(&self) -> f64 {
        self.telescope.drum_radius_m.unwrap_or(1.0)
    }

    /// Parses and validates `text`, read from `file` (the name is used in errors).
    pub fn from_toml(file: &str, text: &str) -> Result<Params> {
        let params: Params = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        params.validate(file)?;
        Ok(params)
    }

    /// Range and consistency checks.
    pub fn validate(&self, file: &str) -> Result<()> {
        let c = Checker::new(file);
        let k = c.table("kinematics");
        let dh = &self.kinematics;
        k.non_negative("l1_m", dh.l1_m)?;
        k.non_negative("l2_m", dh.l2_m)?;
        k.positive("l3_m", dh.l3_m)?;
        k.non_negative("l4_m", dh.l4_m)?;
        let g = c.table("luff_cylinder_geometry");
        let a = &self.luff_cylinder_geometry;
        for (name, value) in [
            ("l1_m", a.l1_m),
            ("l2_m", a.l2_m),
            ("l3_m", a.l3_m),
            ("l4_m", a.l4_m),
        ] {
            g.non_negative(name, value)?;
        }
        g.positive("l4_m", a.l4_m)?;
        g.positive("l2_m", a.l2_m)?;

        let hydraulic = |e| Error::parameter(file, e);
        self.fluid.check("fluid").map_err(hydraulic)?;
        self.directional_valve
            .check("directional_valve")
            .map_err(hydraulic)?;
        self.slew.check("slew").map_err(hydraulic)?;
        self.luffing.check("luffing").map_err(hydraulic)?;
        self.telescope.check("telescope").map_err(hydraulic)?;

        let js = c.table("joint_stops");
        let stops = &self.joint_stops;
        js.positive(
            "slew_stiffness_n_m_per_rad",
            stops.slew_stiffness_n_m_per_rad,
        )?;
        js.non_negative(
            "slew_damping_n_m_s_per_rad",
            stops.slew_damping_n_m_s_per_rad,
        )?;
        js.positive(
            "luff_stiffness_n_m_per_rad",
            stops.luff_stiffness_n_m_per_rad,
        )?;
        js.non_negative(
            "luff_damping_n_m_s_per_rad",
            stops.luff_damping_n_m_s_per_rad,
        )?;

        let b = c.table("brakes");
        let br = &self.brakes;
        for (name, v) in [
            ("slew_capacity_n_m", br.slew_capacity_n_m),
            ("slew_stiffness_n_m_per_rad", br.slew_stiffness_n_m_per_rad),
            ("telescope_capacity_n", br.telescope_capacity_n),
            (
                "telescope_stiffness_n_per_m",
                br.telescope_stiffness_n_per_m,
            ),
        ] {
            b.positive(name, v)?;
        }
        b.non_negative("slew_damping_n_m_s_per_rad", br.slew_damping_n_m_s_per_rad)?;
        b.non_negative(
            "telescope_damping_n_s_per_m",
            br.telescope_damping_n_s_per_m,
        )?;

        let pa = c.table("plant_alarms");
        let al = &self.plant_alarms;
        pa.non_negative("relief_flow_l_min", al.relief_flow_l_min)?;
        pa.non_negative("cavitation_bar", al.cavitation_bar)?;
        pa.positive("over_pressure_bar", al.over_pressure_bar)?;
        pa.non_negative("contact_band_n[0]", al.contact_band_n[0])?;
        pa.less(
            ("contact_band_n[0]", al.contact_band_n[0]),
            ("contact_band_n[1]", al.contact_band_n[1]),
        )?;
        pa.positive("contact_max_n", al.contact_max_n)?;
        pa.within("contact_settle_s", al.contact_settle_s, 0.0, 60.0)?;
        pa.positive("hover_error_m", al.hover_error_m)?;
        pa.within("on_delay_s", al.on_delay_s, 0.0, 10.0)?;
        pa.within("off_delay_s", al.off_delay_s, 0.0, 60.0)?;

        let t = c.table("turbine");
        t.finite("axis_position_m[0]", self.turbine.axis_position_m[0])?;
        t.finite("axis_position_m[1]", self.turbine.axis_position_m[1])?;
        t.positive("radius_m", self.turbine.radius_m)?;
        t.finite("bottom_z_m", self.turbine.bottom_z_m)?;
        t.less(
            ("bottom_z_m", self.turbine.bottom_z_m),
            ("top_z_m", self.turbine.top_z_m),
        )?;

        let ct = c.table("contact");
        ct.positive("stiffness_n_per_m", self.contact.stiffness_n_per_m)?;
        ct.non_negative("damping_n_s_per_m", self.contact.damping_n_s_per_m)?;
        ct.non_negative("friction_coefficient", self.contact.friction_coefficient)?;
        ct.positive("friction_velocity_m_s", self.contact.friction_velocity_m_s)?;
        ct.positive("tip_radius_m", self.contact.tip_radius_m)?;

        for (name, sea) in &self.sea_states {
            sea.validate(&c.table(&format!("sea_states.{name}")))?;
        }
        let sim = &self.simulation;
        let stepping = Stepping {
            mechanics_step_s: sim.mechanics_step_s,
            hydraulic_substeps: sim.hydraulic_substeps,
            solver_iterations: sim.solver_iterations,
        };
        if let Err((field, value, reason)) = stepping.check() {
            return Err(c.table("simulation").fail(field, value, reason));
        }

        let s = c.table("sizing");
        let z = &self.sizing;
        s.positive("tip_speed_m_s", z.tip_speed_m_s)?;
        s.positive("ramp_time_s", z.ramp_time_s)?;
        s.within("heel_deg", z.heel_deg, 0.0, 45.0)?;
        for (i, f) in z.tip_load_n.iter().enumerate() {
            s.finite(&format!("tip_load_n[{i}]"), *f)?;
        }
        s.within(
            "dynamic_amplification_factor",
            z.dynamic_amplification_factor,
            1.0,
            10.0,
        )?;
        let lc = s.table("luffing_cylinders");
        let cyl = &z.luffing_cylinders;
        if cyl.count == 0 {
            return Err(lc.fail("count", 0.0, "must be at least 1"));
        }
        lc.positive("bore_diameter_m", cyl.bore_diameter_m)?;
        lc.positive("rod_diameter_m", cyl.rod_diameter_m)?;
        lc.less(
            ("rod_diameter_m", cyl.rod_diameter_m),
            ("bore_diameter_m", cyl.bore_diameter_m),
        )?;
        Ok(())
    }
}
