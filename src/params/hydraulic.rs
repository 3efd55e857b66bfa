//! The hydraulic sections of `gangway.toml` (section 2.2, Table 3.3, appendix C.5-C.7).

use serde::Deserialize;

use crate::error::Result;
use crate::units::{bar_to_pa, cm3_per_rev_to_m3_per_rad, l_min_to_m3_s, litre_to_m3};
use crate::validate::Checker;

/// Oil and power unit.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    /// Bulk modulus β (eq. 2.51), in Pa.
    pub bulk_modulus_pa: f64,
    /// Supply (HPU) pressure, in bar.
    pub supply_pressure_bar: f64,
    /// Tank pressure, in bar.
    pub tank_pressure_bar: f64,
    /// Volume fraction of free air at 1 bar (0: constant bulk modulus, as the spec).
    pub entrained_air_fraction: f64,
}

impl Fluid {
    pub fn supply_pressure_pa(&self) -> f64 {
        bar_to_pa(self.supply_pressure_bar)
    }
    pub fn tank_pressure_pa(&self) -> f64 {
        bar_to_pa(self.tank_pressure_bar)
    }
    pub(crate) fn validate(&self, c: &Checker) -> Result<()> {
        c.positive("bulk_modulus_pa", self.bulk_modulus_pa)?;
        c.non_negative("tank_pressure_bar", self.tank_pressure_bar)?;
        c.within(
            "entrained_air_fraction",
            self.entrained_air_fraction,
            0.0,
            0.3,
        )?;
        c.less(
            ("tank_pressure_bar", self.tank_pressure_bar),
            ("supply_pressure_bar", self.supply_pressure_bar),
        )
    }
}

/// Spool dynamics and lap of the 4/3 directional valves (eq. 2.52-2.56).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ValveDynamics {
    /// Bandwidth ω_bw / 2π, in Hz.
    pub bandwidth_hz: f64,
    /// Damping ratio ξ.
    pub damping_ratio: f64,
    /// Overlap of P-A, P-B and underlap of A-T, B-T, as a fraction of the stroke.
    pub lap: f64,
}

impl ValveDynamics {
    pub(crate) fn validate(&self, c: &Checker) -> Result<()> {
        c.positive("bandwidth_hz", self.bandwidth_hz)?;
        c.positive("damping_ratio", self.damping_ratio)?;
        c.within("lap", self.lap, 0.0, 0.5)
    }
}

/// A turbulent flow path sized by its nominal point (eq. 2.50).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NominalFlow {
    /// Flow at the nominal pressure drop, fully open, in l/min.
    pub nominal_flow_l_min: f64,
    /// Pressure drop at the nominal flow, in bar.
    pub nominal_pressure_drop_bar: f64,
}

impl NominalFlow {
    pub fn nominal_flow_m3_s(&self) -> f64 {
        l_min_to_m3_s(self.nominal_flow_l_min)
    }
    pub fn nominal_pressure_drop_pa(&self) -> f64 {
        bar_to_pa(self.nominal_pressure_drop_bar)
    }
    pub(crate) fn validate(&self, c: &Checker) -> Result<()> {
        c.positive("nominal_flow_l_min", self.nominal_flow_l_min)?;
        c.positive("nominal_pressure_drop_bar", self.nominal_pressure_drop_bar)
    }
}

/// Pressure compensator, eq. 2.60.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PressureCompensatorParams {
    pub nominal_flow_l_min: f64,
    pub nominal_pressure_drop_bar: f64,
    /// The directional valve Δp it holds, p*, in bar.
    pub setting_bar: f64,
    /// Spring band k_s: from open to closed, in bar.
    pub spring_band_bar: f64,
}

/// Counterbalance valve with its free-flow check, eq. 2.58-2.59.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CounterbalanceParams {
    pub nominal_flow_l_min: f64,
    pub nominal_pressure_drop_bar: f64,
    /// Opening pressure p_cr, in bar.
    pub cracking_pressure_bar: f64,
    /// Pilot area ratio ψ.
    pub pilot_area_ratio: f64,
    /// Limit on the pilot pressure, p_LS,max, in bar.
    pub pilot_pressure_limit_bar: f64,
    /// Spring band k_s, in bar.
    pub spring_band_bar: f64,
    /// Opening pressure of the free-flow check, p*, in bar.
    pub check_cracking_pressure_bar: f64,
    /// Spring band of the check, in bar.
    pub check_spring_band_bar: f64,
    /// Laminar seat leakage, in l/min per bar.
    pub leakage_l_min_per_bar: f64,
}

/// Relief valve, eq. 2.61.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReliefParams {
    pub nominal_flow_l_min: f64,
    pub nominal_pressure_drop_bar: f64,
    /// Opening pressure p*, in bar.
    pub cracking_pressure_bar: f64,
    /// Spring band k_s, in bar.
    pub spring_band_bar: f64,
}

/// Hydraulic motor, eq. 2.62-2.66.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorParams {
    /// Displacement, in cm³/rev.
    pub displacement_cm3_per_rev: f64,
    /// Volumetric efficiency η_v.
    pub volumetric_efficiency: f64,
    /// Hydraulic-mechanical efficiency η_mh.
    pub mechanical_efficiency: f64,
    /// Pressure drop at creep speed (eq. 2.64), in bar.
    pub creep_pressure_drop_bar: f64,
    /// Pressure drop at maximum speed (eq. 2.65), in bar.
    pub max_speed_pressure_drop_bar: f64,
    /// Maximum motor speed (eq. 2.65), in rad/s.
    pub max_speed_rad_s: f64,
}

impl MotorParams {
    /// Displacement per radian D (so that T = Δp·D), in m³/rad.
    pub fn displacement_m3_per_rad(&self) -> f64 {
        cm3_per_rev_to_m3_per_rad(self.displacement_cm3_per_rev)
    }
}

/// Double-acting cylinder, eq. 2.67-2.75.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CylinderParams {
    pub bore_diameter_m: f64,
    pub rod_diameter_m: f64,
    pub stroke_m: f64,
    /// Anchor-to-anchor length at zero stroke, in m.
    pub retracted_length_m: f64,
    /// Dead (line and end) volume of each chamber, in l.
    pub dead_volume_l: f64,
    /// k_pf of eq. 2.73.
    pub pressure_friction_fraction: f64,
    /// k_sf of eq. 2.74, in bar.
    pub static_friction_pressure_bar: f64,
    /// Velocity scale of the tanh in eq. 2.75, in m/s.
    pub friction_velocity_m_s: f64,
    /// End-of-stroke stiffness, in N/m.
    pub end_stop_stiffness_n_per_m: f64,
    /// End-of-stroke damping, in N·s/m.
    pub end_stop_damping_n_s_per_m: f64,
}

impl CylinderParams {
    pub fn piston_area_m2(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * self.bore_diameter_m.powi(2)
    }
    pub fn annulus_area_m2(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.bore_diameter_m.powi(2) - self.rod_diameter_m.powi(2))
    }
    pub fn dead_volume_m3(&self) -> f64 {
        litre_to_m3(self.dead_volume_l)
    }
}

/// Telescope end stops, appendix C.7.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndStopParams {
    pub stiffness_n_per_m: f64,
    pub damping_n_s_per_m: f64,
}

/// A motor-driven circuit: slew (appendix C.6) or telescope (appendix C.7).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorCircuit {
    /// Motor speed over output speed.
    pub gear_ratio: f64,
    /// Winch drum radius (telescope only), in m.
    pub drum_radius_m: Option<f64>,
    /// Volume of every small node (section 3.2.2), in l.
    pub node_volume_l: f64,
    pub directional_valve: NominalFlow,
    pub pressure_compensator: PressureCompensatorParams,
    pub counterbalance: CounterbalanceParams,
    pub relief: ReliefParams,
    pub motor: MotorParams,
    /// End stops (telescope only).
    pub end_stop: Option<EndStopParams>,
}

pub type SlewCircuit = MotorCircuit;
pub type TelescopeCircuit = MotorCircuit;

/// The luffing circuit, appendix C.5.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LuffingCircuit {
    pub node_volume_l: f64,
    pub directional_valve: NominalFlow,
    pub pressure_compensator: PressureCompensatorParams,
    pub counterbalance: CounterbalanceParams,
    pub cylinder: CylinderParams,
}

fn validate_compensator(c: &Checker, p: &PressureCompensatorParams) -> Result<()> {
    c.positive("nominal_flow_l_min", p.nominal_flow_l_min)?;
    c.positive("nominal_pressure_drop_bar", p.nominal_pressure_drop_bar)?;
    c.non_negative("setting_bar", p.setting_bar)?;
    c.positive("spring_band_bar", p.spring_band_bar)
}

fn validate_counterbalance(c: &Checker, p: &CounterbalanceParams) -> Result<()> {
    c.positive("nominal_flow_l_min", p.nominal_flow_l_min)?;
    c.positive("nominal_pressure_drop_bar", p.nominal_pressure_drop_bar)?;
    c.positive("cracking_pressure_bar", p.cracking_pressure_bar)?;
    c.positive("pilot_area_ratio", p.pilot_area_ratio)?;
    c.non_negative("pilot_pressure_limit_bar", p.pilot_pressure_limit_bar)?;
    c.positive("spring_band_bar", p.spring_band_bar)?;
    c.non_negative("check_cracking_pressure_bar", p.check_cracking_pressure_bar)?;
    c.positive("check_spring_band_bar", p.check_spring_band_bar)?;
    c.non_negative("leakage_l_min_per_bar", p.leakage_l_min_per_bar)
}

fn validate_relief(c: &Checker, p: &ReliefParams) -> Result<()> {
    c.positive("nominal_flow_l_min", p.nominal_flow_l_min)?;
    c.positive("nominal_pressure_drop_bar", p.nominal_pressure_drop_bar)?;
    c.positive("cracking_pressure_bar", p.cracking_pressure_bar)?;
    c.positive("spring_band_bar", p.spring_band_bar)
}

fn validate_motor(c: &Checker, p: &MotorParams) -> Result<()> {
    c.positive("displacement_cm3_per_rev", p.displacement_cm3_per_rev)?;
    c.within("volumetric_efficiency", p.volumetric_efficiency, 0.01, 1.0)?;
    c.within("mechanical_efficiency", p.mechanical_efficiency, 0.01, 1.0)?;
    c.non_negative("creep_pressure_drop_bar", p.creep_pressure_drop_bar)?;
    c.non_negative("max_speed_pressure_drop_bar", p.max_speed_pressure_drop_bar)?;
    if p.max_speed_pressure_drop_bar < p.creep_pressure_drop_bar {
        return Err(c.fail(
            "max_speed_pressure_drop_bar",
            p.max_speed_pressure_drop_bar,
            format!(
                "must not be below creep_pressure_drop_bar = {} (eq. 2.65 would give negative viscous friction)",
                p.creep_pressure_drop_bar
            ),
        ));
    }
    c.positive("max_speed_rad_s", p.max_speed_rad_s)
}

impl MotorCircuit {
    pub(crate) fn validate(&self, c: &Checker) -> Result<()> {
        c.positive("gear_ratio", self.gear_ratio)?;
        c.positive("node_volume_l", self.node_volume_l)?;
        self.directional_valve
            .validate(&c.table("directional_valve"))?;
        validate_compensator(&c.table("pressure_compensator"), &self.pressure_compensator)?;
        validate_counterbalance(&c.table("counterbalance"), &self.counterbalance)?;
        validate_relief(&c.table("relief"), &self.relief)?;
        validate_motor(&c.table("motor"), &self.motor)?;
        if let Some(r) = self.drum_radius_m {
            c.positive("drum_radius_m", r)?;
        }
        if let Some(e) = &self.end_stop {
            let t = c.table("end_stop");
            t.positive("stiffness_n_per_m", e.stiffness_n_per_m)?;
            t.non_negative("damping_n_s_per_m", e.damping_n_s_per_m)?;
        }
        Ok(())
    }

    /// The winch drum radius; present for the telescope (checked at load).
    pub fn drum_radius(&self) -> f64 {
        self.drum_radius_m.unwrap_or(1.0)
    }
}

impl LuffingCircuit {
    pub(crate) fn validate(&self, c: &Checker) -> Result<()> {
        c.positive("node_volume_l", self.node_volume_l)?;
        self.directional_valve
            .validate(&c.table("directional_valve"))?;
        validate_compensator(&c.table("pressure_compensator"), &self.pressure_compensator)?;
        validate_counterbalance(&c.table("counterbalance"), &self.counterbalance)?;
        let k = c.table("cylinder");
        let cyl = &self.cylinder;
        k.positive("bore_diameter_m", cyl.bore_diameter_m)?;
        k.positive("rod_diameter_m", cyl.rod_diameter_m)?;
        k.less(
            ("rod_diameter_m", cyl.rod_diameter_m),
            ("bore_diameter_m", cyl.bore_diameter_m),
        )?;
        k.positive("stroke_m", cyl.stroke_m)?;
        k.positive("retracted_length_m", cyl.retracted_length_m)?;
        k.positive("dead_volume_l", cyl.dead_volume_l)?;
        k.within(
            "pressure_friction_fraction",
            cyl.pressure_friction_fraction,
            0.0,
            0.5,
        )?;
        k.non_negative(
            "static_friction_pressure_bar",
            cyl.static_friction_pressure_bar,
        )?;
        k.positive("friction_velocity_m_s", cyl.friction_velocity_m_s)?;
        k.positive("end_stop_stiffness_n_per_m", cyl.end_stop_stiffness_n_per_m)?;
        k.non_negative("end_stop_damping_n_s_per_m", cyl.end_stop_damping_n_s_per_m)
    }
}
