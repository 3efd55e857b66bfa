//! `[initial]`: the pose at t = 0, within the joints' limits and clear of the turbine.

use crate::base::error::{Error, Result};
use crate::model::joints::JointPositions;
use crate::model::Model;
use crate::scenario::check::Source;
use crate::scenario::file::{InitialPose, ScenarioFile};
use crate::sim::contact::TurbineContact;
use crate::sim::vessel_motion::MotionSource;

/// How deep the tip's bumper starts inside the turbine at pose `q` and the vessel's pose at
/// t = 0, in m (≤ 0: clear of it).
pub fn initial_penetration(model: &Model, motion: &MotionSource, q: &JointPositions) -> f64 {
    let mech = &model.mechanism;
    let tip_link = mech
        .link_index(crate::model::TIP_LINK)
        .expect("checked at load");
    let tip = mech.link_poses(q)[tip_link].translation.vector;
    let vessel = motion.state(0.0);
    let tip_world = vessel.position_m + vessel.attitude * tip;
    let p = &model.params;
    let state = TurbineContact::new(&p.turbine, model.turbine_axis_m(), &p.contact).evaluate(
        &tip_world,
        &nalgebra::Vector3::zeros(),
        None,
    );
    -state.distance_m
}

impl Source<'_> {
    /// `[initial]`: within the joints' limits, and clear of the turbine where the vessel
    /// motion starts the vessel.
    pub(super) fn initial(
        &self,
        f: &ScenarioFile,
        motion: &MotionSource,
        label: &str,
    ) -> Result<JointPositions> {
        let i = f.initial;
        let initial = match i.pose {
            Some(InitialPose::Layout) => {
                if (i.slew_deg, i.luff_deg, i.telescope_m) != (0.0, 0.0, 0.0) {
                    return Err(self.bad(
                        "initial",
                        "pose",
                        &"\"layout\"",
                        "the layout's working pose is the whole pose: leave out slew_deg, luff_deg and telescope_m",
                    ));
                }
                self.model.working_pose
            }
            None => JointPositions::new(
                i.slew_deg.to_radians(),
                i.luff_deg.to_radians(),
                i.telescope_m,
            ),
        };
        for (k, (key, shown, per_si)) in [
            ("slew_deg", i.slew_deg, 180.0 / std::f64::consts::PI),
            ("luff_deg", i.luff_deg, 180.0 / std::f64::consts::PI),
            ("telescope_m", i.telescope_m, 1.0),
        ]
        .iter()
        .enumerate()
        {
            let j = self.model.mechanism.actuated_joint(k);
            let v = initial.as_vector()[k];
            if !v.is_finite() || v < j.lower - 1e-12 || v > j.upper + 1e-12 {
                return Err(self.bad(
                    "initial",
                    key,
                    shown,
                    &format!(
                        "must be within the {} joint's limits [{:.6}, {:.6}]",
                        j.name,
                        j.lower * per_si,
                        j.upper * per_si
                    ),
                ));
            }
        }
        let penetration_m = initial_penetration(self.model, motion, &initial);
        if penetration_m > 0.0 {
            let key = if i.telescope_m > 0.0 {
                "telescope_m"
            } else {
                "luff_deg"
            };
            let shown = if i.telescope_m > 0.0 {
                i.telescope_m
            } else {
                i.luff_deg
            };
            let error = self.bad("initial", key, &shown, &{
                let d = motion.sample(0.0).value;
                format!(
                        "the pose (slew {} deg, luff {} deg, telescope {} m) starts the tip {penetration_m:.3} m inside the turbine, with the vessel where {label} starts it (surge {:.2} m, sway {:.2} m, yaw {:.2} deg)",
                        round6(initial.slew_angle_rad.to_degrees()),
                        round6(initial.luff_angle_rad.to_degrees()),
                        round6(initial.telescope_extension_m),
                        d[0],
                        d[1],
                        d[5].to_degrees()
                    )
            });
            return Err(Error::StartsInTurbine {
                depth_m: penetration_m,
                error: Box::new(error),
            });
        }
        Ok(initial)
    }
}

fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}
