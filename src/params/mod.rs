//! `model/gangway.toml`: every parameter that is not mechanism geometry or mass, typed.
//!
//! The file's names carry its units (bar, l/min, cm3/rev, degrees at this edge). Every
//! table is declared once with [`hydraulics::parameters!`] (the hydraulic ones in the
//! `hydraulics` crate, the gangway's own here and in `control.toml`'s [`ControlParams`]):
//! each field's type, its name and unit in the file and its one range, SI inside. Unknown
//! fields are rejected, and [`Params::validate`] checks every table, each error naming the
//! file, the field and the value in the file's unit. The sea states' lists of sinusoids are
//! the one exception, checked by [`validate::Checker`].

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

use hydraulics::ParamError;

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

hydraulics::parameters! {
    /// Table 2.1: the DH lengths (eq. 2.14-2.16).
    pub struct DhLengths {
        /// Slew bearing to luff pivot, vertical, in m.
        l1_m = "l1_m" in Si, NonNegative;
        /// Slew axis to luff pivot, horizontal, in m.
        l2_m = "l2_m" in Si, NonNegative;
        /// Luff pivot to tip along the boom with the telescope retracted, in m.
        l3_m = "l3_m" in Si, Positive;
        /// Boom axis to tip, normal to the boom, in m.
        l4_m = "l4_m" in Si, NonNegative;
    }
}

hydraulics::parameters! {
    /// Table 2.3 and fig. 2.7: the luff cylinder anchors, measured from the luff pivot.
    pub struct LuffCylinderAnchors {
        /// King anchor, outboard of the pivot, in m.
        l1_m = "l1_m" in Si, NonNegative;
        /// King anchor, below the pivot, in m.
        l2_m = "l2_m" in Si, Positive;
        /// Boom anchor, below the boom axis, in m.
        l3_m = "l3_m" in Si, NonNegative;
        /// Boom anchor, along the boom, in m.
        l4_m = "l4_m" in Si, Positive;
    }
}

hydraulics::parameters! {
    /// The slew and luff limits of the URDF as spring-dampers that act only beyond them, as
    /// appendix C.7 does for the telescope (values not given in the spec). A stop is then a
    /// load that can be read (`gangway static` reports it), where a rigid constraint's
    /// reaction could not: rapier does not write multibody limit impulses back.
    pub struct JointStops {
        /// Slew stop stiffness beyond a limit, in N·m/rad.
        slew_stiffness_n_m_per_rad = "slew_stiffness_n_m_per_rad" in Si, Positive;
        /// Slew stop damping beyond a limit, in N·m·s/rad.
        slew_damping_n_m_s_per_rad = "slew_damping_n_m_s_per_rad" in Si, NonNegative;
        /// Luff stop stiffness beyond a limit, in N·m/rad.
        luff_stiffness_n_m_per_rad = "luff_stiffness_n_m_per_rad" in Si, Positive;
        /// Luff stop damping beyond a limit, in N·m·s/rad.
        luff_damping_n_m_s_per_rad = "luff_damping_n_m_s_per_rad" in Si, NonNegative;
    }
}

hydraulics::parameters! {
    /// The tip-turbine contact, eq. 2.38-2.40.
    pub struct Contact {
        /// Contact spring k_s (eq. 2.38), in N/m.
        stiffness_n_per_m = "stiffness_n_per_m" in Si, Positive;
        /// Contact damping along the normal, in N·s/m.
        damping_n_s_per_m = "damping_n_s_per_m" in Si, NonNegative;
        /// Sliding friction coefficient (eq. 2.40 reads as coefficient 1).
        friction_coefficient = "friction_coefficient" in Si, NonNegative;
        /// Velocity scale v0 of the tanh friction (eq. 2.40), in m/s.
        friction_velocity_m_s = "friction_velocity_m_s" in Si, Positive;
        /// Radius of the bumper at the tip, in m.
        tip_radius_m = "tip_radius_m" in Si, Positive;
    }
}

hydraulics::parameters! {
    /// The wind turbine: a vertical cylinder in the world frame, its axis where the layout
    /// stands it (`crate::model::layout`).
    pub struct Turbine where bottom_below_top {
        /// Cylinder radius, in m.
        radius_m = "radius_m" in Si, Positive;
        /// World z of the cylinder's bottom, in m.
        bottom_z_m = "bottom_z_m" in Si, Finite;
        /// World z of the cylinder's top, in m.
        top_z_m = "top_z_m" in Si, Finite;
    }
}

impl Turbine {
    fn bottom_below_top(&self, table: &str) -> std::result::Result<(), ParamError> {
        smaller(
            table,
            ("bottom_z_m", self.bottom_z_m),
            ("top_z_m", self.top_z_m),
        )
    }
}

hydraulics::parameters! {
    /// Time stepping. The hydraulic step (the tick) is derived: the plant step over the
    /// substeps. Its ranges are [`Stepping::check`]'s, wherever a stepping is read from.
    pub struct Simulation where stepping_in_range {
        /// Step of the plant (multibody or equivalent), in s.
        mechanics_step_s = "mechanics_step_s" as f64;
        /// Hydraulic steps per plant step.
        hydraulic_substeps = "hydraulic_substeps" as usize;
        /// rapier solver iterations (substeps) per plant step.
        solver_iterations = "solver_iterations" as usize;
    }
}

impl Simulation {
    fn stepping_in_range(&self, table: &str) -> std::result::Result<(), ParamError> {
        let stepping = Stepping {
            mechanics_step_s: self.mechanics_step_s,
            hydraulic_substeps: self.hydraulic_substeps,
            solver_iterations: self.solver_iterations,
        };
        stepping
            .check()
            .map_err(|(field, value, reason)| ParamError::new(table, field, value, reason))
    }
}

hydraulics::parameters! {
    /// Section 3.1.3 and appendix D: the design requirements behind Table 3.4.
    pub struct SizingRequirements {
        /// Tip speed required along each axis, in m/s.
        tip_speed_m_s = "tip_speed_m_s" in Si, Positive;
        /// Time from zero to full speed, in s.
        ramp_time_s = "ramp_time_s" in Si, Positive;
        /// Maximum heel, in degrees.
        heel_deg = "heel_deg" in Si, Within(0.0, 45.0);
        /// External tip load in the gangway frame (eq. 3.1), in N.
        tip_load_n[3] = "tip_load_n" in Si, Finite;
        /// Dynamic amplification factor (eq. 3.1).
        dynamic_amplification_factor = "dynamic_amplification_factor" in Si, Within(1.0, 10.0);
        /// The physical luffing cylinders (Table 3.3).
        luffing_cylinders: PhysicalCylinders = "luffing_cylinders";
    }
}

hydraulics::parameters! {
    /// A set of identical cylinders acting in parallel.
    pub struct PhysicalCylinders where one_or_more_with_a_rod_inside_the_bore {
        /// How many cylinders (at least one).
        count = "count" as u32;
        /// Bore diameter of each cylinder, in m.
        bore_diameter_m = "bore_diameter_m" in Si, Positive;
        /// Rod diameter of each cylinder, in m.
        rod_diameter_m = "rod_diameter_m" in Si, Positive;
    }
}

impl PhysicalCylinders {
    fn one_or_more_with_a_rod_inside_the_bore(
        &self,
        table: &str,
    ) -> std::result::Result<(), ParamError> {
        if self.count == 0 {
            return Err(ParamError::new(table, "count", 0.0, "must be at least 1"));
        }
        smaller(
            table,
            ("rod_diameter_m", self.rod_diameter_m),
            ("bore_diameter_m", self.bore_diameter_m),
        )
    }
}

/// `small < large`, two fields of `table`: the rule between them.
pub(crate) fn smaller(
    table: &str,
    small: (&str, f64),
    large: (&str, f64),
) -> std::result::Result<(), ParamError> {
    if small.1 < large.1 {
        Ok(())
    } else {
        Err(ParamError::new(
            table,
            small.0,
            small.1,
            format!(
                "must be smaller than {} = {}",
                hydraulics::parameters::sub_table(table, large.0),
                large.1
            ),
        ))
    }
}

impl PhysicalCylinders {
    /// Total piston-side area of all cylinders, in m².
    pub fn piston_area_m2(&self) -> f64 {
        self.count as f64 * std::f64::consts::FRAC_PI_4 * self.bore_diameter_m.powi(2)
    }
}

impl Params {
    /// Every field of `gangway.toml`, each table's from its declaration (the generated
    /// reference, `docs/parameters.md`); the sea states, lists of sinusoids, are the one
    /// table the reference describes by hand. `tests/cli.rs` checks that these tables are
    /// the shipped file's.
    pub fn reference() -> Vec<hydraulics::parameters::FieldDoc> {
        let mut f = Vec::new();
        f.extend(DhLengths::reference("kinematics."));
        f.extend(LuffCylinderAnchors::reference("luff_cylinder_geometry."));
        f.extend(FluidParams::reference("fluid."));
        f.extend(ValveDynamics::reference("directional_valve."));
        f.extend(SlewCircuit::reference("slew."));
        f.extend(LuffingCircuit::reference("luffing."));
        f.extend(TelescopeCircuit::reference("telescope."));
        f.extend(JointStops::reference("joint_stops."));
        f.extend(BrakeParams::reference("brakes."));
        f.extend(PlantAlarmParams::reference("plant_alarms."));
        f.extend(Turbine::reference("turbine."));
        f.extend(Contact::reference("contact."));
        f.extend(Simulation::reference("simulation."));
        f.extend(SizingRequirements::reference("sizing."));
        f.push(hydraulics::parameters::FieldDoc {
            key: "sea_states.NAME.{surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg}".into(),
            kind: "list of { amplitude, frequency_rad_s, phase_rad }".into(),
            unit: Some("m or deg; rad/s; rad"),
            range: None,
            doc: "A named vessel motion: per degree of freedom, a sum of sinusoids \
                  amplitude · sin(frequency · t + phase)."
                .into(),
        });
        f
    }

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

    /// Range and consistency checks, each table its own ([`hydraulics::parameters!`]); the
    /// sea states' lists of sinusoids here.
    pub fn validate(&self, file: &str) -> Result<()> {
        let named = |e| Error::parameter(file, e);
        self.kinematics.check("kinematics").map_err(named)?;
        (self.luff_cylinder_geometry)
            .check("luff_cylinder_geometry")
            .map_err(named)?;
        self.fluid.check("fluid").map_err(named)?;
        (self.directional_valve)
            .check("directional_valve")
            .map_err(named)?;
        self.slew.check("slew").map_err(named)?;
        self.luffing.check("luffing").map_err(named)?;
        self.telescope.check("telescope").map_err(named)?;
        self.joint_stops.check("joint_stops").map_err(named)?;
        self.brakes.check("brakes").map_err(named)?;
        self.plant_alarms.check("plant_alarms").map_err(named)?;
        self.turbine.check("turbine").map_err(named)?;
        self.contact.check("contact").map_err(named)?;
        self.simulation.check("simulation").map_err(named)?;
        self.sizing.check("sizing").map_err(named)?;
        let c = Checker::new(file);
        for (name, sea) in &self.sea_states {
            sea.validate(&c.table(&format!("sea_states.{name}")))?;
        }
        Ok(())
    }
}
