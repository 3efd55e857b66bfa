//! The hover error, computed in one place for the summary, the recording, the plant's
//! alarm and the operability criteria.

use crate::control::CommandFrame;
use crate::sim::simulation::Outputs;

/// The hover error |r_sp,w − r_tip,w| (eq. 2.34) between the controller's world setpoint
/// and the plant's true tip, in m; None when the controller holds no setpoint (outside
/// AMC, or a scripted controller).
pub fn hover_error_m(out: &Outputs, commands: &CommandFrame) -> Option<f64> {
    let sp = commands.status?.setpoint_w?;
    Some((nalgebra::Vector3::from(sp) - out.tip.position_m).norm())
}
