//! What the control engineer computes from the gangway's data sheet before commissioning:
//! the numbers the PLC is configured with. Computed once from the model (the geometry, the
//! valves' nominal flows, the cylinder), never read from the running plant.

use nalgebra::Isometry3;

use crate::base::axis::PerAxis;
use crate::base::error::Result;
use crate::model::equivalent_inertia::HandModel;
use crate::model::joints::JointPositions;
use crate::model::kinematics::DhChain;
use crate::model::Model;

/// The PLC's fixed configuration.
#[derive(Debug, Clone, Copy)]
pub struct PlcDesign {
    pub dh: DhChain,
    /// Where the gangway frame (DH frame 0, at the slew bearing) sits on the vessel: vessel ←
    /// gangway. The motion reference unit reports the vessel frame's origin.
    pub mounting: Isometry3<f64>,
    /// Joint speed at full valve opening, q̇_max (rad/s, rad/s, m/s): K_ff = 1/q̇_max
    /// (eq. 3.3). The pressure compensator holds the valves at their nominal drop, so the
    /// full-open flow is the nominal flow.
    pub max_joint_speed: PerAxis<f64>,
    /// The same for negative speeds. The luffing cylinder meters in on the rod side when
    /// it lowers, so it is faster by A_a/A_b there.
    pub max_joint_speed_negative: PerAxis<f64>,
    /// The joints' travel (lower, upper), in rad or m.
    pub joint_limits: PerAxis<(f64, f64)>,
    /// Cylinder area ratio μ_c = A_a/A_b (eq. 2.78).
    pub luff_area_ratio: f64,
    /// Mechanical-hydraulic natural frequency of the luffing at the parked pose, ω_mh
    /// (eq. 2.76-2.77), in rad/s.
    pub luff_natural_frequency_rad_s: f64,
    /// The heave the luffing can compensate: the tip's travel from level to the luff's
    /// limit with the telescope in, L3 sin(θ_max) (Table 2.1, appendix B), in m.
    pub heave_capacity_m: f64,
}

impl PlcDesign {
    /// The joint speed at full valve opening in the direction of `v` (a command or a
    /// speed; the lowering's, A_a/A_b faster on the luffing, for v < 0).
    pub fn joint_speed(&self, a: crate::base::axis::Axis, v: f64) -> f64 {
        if v >= 0.0 {
            self.max_joint_speed[a]
        } else {
            self.max_joint_speed_negative[a]
        }
    }

    pub fn from_model(model: &Model) -> Result<PlcDesign> {
        let p = &model.params;
        let luff = model.luff_geometry();
        let parked = JointPositions::new(0.0, 0.0, 0.0);
        // Slew and telescope: Q η_v / (D · gear) (× drum for the telescope).
        let motor_speed = |c: &hydraulics::MotorCircuitParams| {
            c.directional_valve.nominal_flow_m3_s * c.motor.volumetric_efficiency
                / c.motor.displacement_m3_rad
                / c.gear_ratio
        };
        let cyl = &p.luffing.cylinder;
        let (a_a, a_b) = (cyl.piston_area_m2(), cyl.annulus_area_m2());
        let max_joint_speed = PerAxis::new(
            motor_speed(&p.slew),
            p.luffing.directional_valve.nominal_flow_m3_s
                / a_a
                / luff.length_rate_per_angle(parked.luff_angle_rad),
            motor_speed(&p.telescope) * p.telescope_drum_radius_m(),
        );
        let mut max_joint_speed_negative = max_joint_speed;
        max_joint_speed_negative.luff *= a_a / a_b;
        // Eq. 2.77: k_x = β A_a²/V_a + β A_b²/V_b, each chamber with its line (the node the
        // counterbalance closes off);
        // eq. 2.76 with the luff inertia on the cylinder (eq. 2.44).
        let x = luff.length(parked.luff_angle_rad) - cyl.retracted_length_m;
        let line = p.luffing.node_volume_m3;
        let v_a = a_a * x + cyl.dead_volume_m3 + line;
        let v_b = a_b * (cyl.stroke_m - x) + cyl.dead_volume_m3 + line;
        let beta = p.fluid.bulk_modulus_pa;
        let k_x = beta * a_a * a_a / v_a + beta * a_b * a_b / v_b;
        let m_eq = HandModel::from_mechanism(&model.mechanism)?
            .at(&parked, &luff, p.telescope_drum_radius_m())
            .luff_cylinder_mass_kg;
        let mech = &model.mechanism;
        let poses = mech.link_poses(&parked);
        Ok(PlcDesign {
            dh: model.dh(),
            mounting: mech.joint_frame(mech.actuated[0], &poses),
            max_joint_speed,
            max_joint_speed_negative,
            joint_limits: PerAxis::from_fn(|a| {
                let j = mech.actuated_joint(a.index());
                (j.lower, j.upper)
            }),
            luff_area_ratio: a_a / a_b,
            luff_natural_frequency_rad_s: (k_x / m_eq).sqrt(),
            heave_capacity_m: p.kinematics.l3_m
                * mech
                    .actuated_joint(1)
                    .upper
                    .min(-mech.actuated_joint(1).lower)
                    .sin(),
        })
    }
}
