//! Hydraulic motor (eq. 2.62-2.66) behind a gear and, optionally, a winch drum.
//!
//! - Flow: the motor needs Q = ω D/η_v when it drives its load. Eq. 2.62 prints
//!   Q = ω D η_v, but the sizing (appendix D: speed = Q η_v/D) and the test "steady speed is
//!   Q·η_v/D" need the quotient. When the load drives the motor (pumping) the loss turns
//!   around: Q = ω D η_v. The two are joined smoothly by s = σ(ω/ω_s)·σ(Δp/p_s) ∈ [−1, 1],
//!   σ(x) = x/√(1 + x²): Q = ω D f(1/η_v, s), f linear in s from 1 at s = 0 (standstill) to
//!   1/η_v at s = 1 and η_v at s = −1, so the volumetric loss always dissipates.
//! - Torque: the hydraulic-mechanical loss is friction proportional to the pressure (as
//!   the cylinder's, eq. 2.73): T = Δp D − [(1 − η_mh) |Δp| D + T_f] sign(ω). Motoring
//!   that is eq. 2.63, T = Δp D η_mh − T_f; pumping it dissipates too; at rest it can hold
//!   anything in that band. As friction it is taken implicitly by the mechanics (a
//!   speed-dependent efficiency applied explicitly makes a stalled motor chatter).
//! - Friction (eq. 2.64-2.66): μ_s = Δp_creep D, μ_d = (Δp_max − Δp_creep) D/ω_max (eq. 2.65
//!   prints the difference the other way round, which would be negative), and
//!   T_f = μ_s tanh(ω/0.001) + μ_d ω.
//!
//! D is the displacement per radian (the spec's V_g), so that T = Δp·D.

use crate::error::ParamError;
use crate::flow::PortFlow;
use crate::parameters::Unit;

/// Speed scale of the tanh that joins motoring and pumping, in rad/s.
const TURNAROUND_SPEED_RAD_S: f64 = 0.01;
/// Pressure scale of the same tanh, in Pa.
const TURNAROUND_PRESSURE_PA: f64 = 1.0e5;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motor {
    /// Displacement per radian D, in m³/rad.
    pub displacement_m3_rad: f64,
    pub volumetric_efficiency: f64,
    pub mechanical_efficiency: f64,
    /// Static friction torque μ_s, in N·m.
    pub static_friction_nm: f64,
    /// Viscous friction μ_d, in N·m·s/rad.
    pub viscous_friction_nm_s: f64,
    /// Velocity scale of the friction's tanh (eq. 2.66: 0.001), in rad/s.
    pub friction_velocity_rad_s: f64,
}

/// Motor shaft per output unit: output position = shaft angle / ratio × drum radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transmission {
    /// Motor speed over gear output speed.
    pub gear_ratio: f64,
    /// Winch drum radius, in m, or None for a rotary output.
    pub drum_radius_m: Option<f64>,
}

impl Transmission {
    /// Motor shaft speed for an output speed (rad/s or m/s).
    #[inline]
    pub fn shaft_speed(&self, output_speed: f64) -> f64 {
        self.gear_ratio * output_speed / self.drum_radius_m.unwrap_or(1.0)
    }

    /// Output torque (N·m) or force (N) for a shaft torque.
    #[inline]
    pub fn output_effort(&self, shaft_torque_nm: f64) -> f64 {
        self.gear_ratio * shaft_torque_nm / self.drum_radius_m.unwrap_or(1.0)
    }
}

crate::parameters! {
    /// `[<circuit>.motor]`, eq. 2.62-2.66.
    pub struct MotorParams where drops_ordered {
        /// Displacement per radian D (so that T = Δp·D), in m³/rad.
        displacement_m3_rad = "displacement_cm3_per_rev" in Cm3PerRev, Within(0.01, 100000.0);
        /// Volumetric efficiency η_v.
        volumetric_efficiency = "volumetric_efficiency" in Si, Fraction;
        /// Hydraulic-mechanical efficiency η_mh.
        mechanical_efficiency = "mechanical_efficiency" in Si, Fraction;
        /// Δp at creep speed (eq. 2.64), in Pa.
        creep_pressure_drop_pa = "creep_pressure_drop_bar" in Bar, Within(0.0, 1000.0);
        /// Δp at maximum speed (eq. 2.65), in Pa; not below the creep Δp.
        max_speed_pressure_drop_pa = "max_speed_pressure_drop_bar" in Bar, Within(0.0, 1000.0);
        /// Maximum motor speed (eq. 2.65), in rad/s.
        max_speed_rad_s = "max_speed_rad_s" in Si, Within(0.01, 10000.0);
    }
}

impl MotorParams {
    /// Δp_max ≥ Δp_creep (eq. 2.65 would give negative viscous friction).
    fn drops_ordered(&self, table: &str) -> Result<(), ParamError> {
        if self.max_speed_pressure_drop_pa < self.creep_pressure_drop_pa {
            return Err(ParamError::new(
                table,
                "max_speed_pressure_drop_bar",
                Unit::Bar.from_si(self.max_speed_pressure_drop_pa),
                format!(
                    "must not be below creep_pressure_drop_bar = {} (eq. 2.65 would give negative viscous friction)",
                    Unit::Bar.from_si(self.creep_pressure_drop_pa)
                ),
            ));
        }
        Ok(())
    }
}

impl Motor {
    /// A motor; errors name `table`.
    pub fn new(table: &str, p: &MotorParams) -> Result<Motor, ParamError> {
        p.check(table)?;
        let d = p.displacement_m3_rad;
        Ok(Motor {
            displacement_m3_rad: d,
            volumetric_efficiency: p.volumetric_efficiency,
            mechanical_efficiency: p.mechanical_efficiency,
            static_friction_nm: p.creep_pressure_drop_pa * d,
            viscous_friction_nm_s: (p.max_speed_pressure_drop_pa - p.creep_pressure_drop_pa) * d
                / p.max_speed_rad_s,
            friction_velocity_rad_s: 0.001,
        })
    }

    /// Motoring (+1) or pumping (−1), smoothly, and ∂s/∂Δp.
    #[inline]
    fn sense(speed_rad_s: f64, dp_pa: f64) -> (f64, f64) {
        let smooth_sign = |x: f64| x / (1.0 + x * x).sqrt();
        let ts = smooth_sign(speed_rad_s / TURNAROUND_SPEED_RAD_S);
        let x = dp_pa / TURNAROUND_PRESSURE_PA;
        let r = 1.0 / (1.0 + x * x).sqrt();
        (ts * x * r, ts * r * r * r / TURNAROUND_PRESSURE_PA)
    }

    /// `motoring` at s = 1, 1 at s = 0, `1/motoring` at s = −1, linear in between.
    #[inline]
    fn loss_factor(motoring: f64, s: f64) -> f64 {
        if s >= 0.0 {
            1.0 + s * (motoring - 1.0)
        } else {
            1.0 - s * (1.0 / motoring - 1.0)
        }
    }

    /// ∂(loss_factor)/∂s.
    #[inline]
    fn loss_slope(motoring: f64, s: f64) -> f64 {
        if s >= 0.0 {
            motoring - 1.0
        } else {
            1.0 - 1.0 / motoring
        }
    }

    /// Flow through the motor from port A to port B at shaft speed ω and Δp = p_A − p_B.
    #[inline]
    pub fn flow(&self, speed_rad_s: f64, dp_pa: f64) -> PortFlow {
        let (s, ds) = Self::sense(speed_rad_s, dp_pa);
        let eta = self.volumetric_efficiency;
        let wd = speed_rad_s * self.displacement_m3_rad;
        let q = wd * Self::loss_factor(1.0 / eta, s);
        let dq = wd * Self::loss_slope(1.0 / eta, s) * ds;
        PortFlow {
            flow_m3_s: q,
            d_from: dq,
            d_to: -dq,
            d_pilot: 0.0,
            opening: 1.0,
        }
    }

    /// Ideal torque from the pressures, Δp D, in N·m.
    #[inline]
    pub fn pressure_torque(&self, dp_pa: f64) -> f64 {
        dp_pa * self.displacement_m3_rad
    }

    /// Coulomb friction magnitude: the hydraulic-mechanical loss (1 − η_mh)|Δp| D plus the
    /// static friction μ_s (eq. 2.64), in N·m.
    #[inline]
    pub fn coulomb_torque(&self, dp_pa: f64) -> f64 {
        (1.0 - self.mechanical_efficiency) * dp_pa.abs() * self.displacement_m3_rad
            + self.static_friction_nm
    }

    /// Friction torque T_f (eq. 2.66), opposing ω, in N·m.
    #[inline]
    pub fn friction_torque(&self, speed_rad_s: f64) -> f64 {
        self.static_friction_nm * (speed_rad_s / self.friction_velocity_rad_s).tanh()
            + self.viscous_friction_nm_s * speed_rad_s
    }
}
