//! Active motion compensation: the setpoint in the world, the position loop on the joints
//! with the rate feed-forward (section 3.4.1, eq. 2.33-2.35, 3.2-3.3), and for the `pi`
//! controller the loop's integral.

use nalgebra::Vector3;

use super::frame::VesselFrame;
use super::Plc;
use crate::base::axis::{Axis, PerAxis};
use crate::control::status::CommandParts;
use crate::control::status::Mode;
use crate::control::SensorFrame;
use crate::model::joints::JointPositions;
use crate::model::kinematics::{cartesian_to_cylindrical, cylindrical_to_cartesian};
use crate::params::ControllerKind;

/// What a cycle has reckoned from its frame before the hover loop: the PLC's time and
/// cycle, the joints, the tip in the gangway frame and in the world, the vessel's frame.
pub(super) struct Reckoning<'a> {
    pub t: f64,
    pub dt: f64,
    pub q: &'a JointPositions,
    pub r_tip_g: &'a Vector3<f64>,
    pub r_tip_w: &'a Vector3<f64>,
    pub frame: &'a VesselFrame,
}

impl Plc {
    /// The hover loop: the valve commands and their parts, or why AMC must end.
    /// The share of the hover compensation at PLC time `t`: 0 at AMC entry, 1 after the
    /// entry ramp.
    pub(super) fn entry_weight(&self, t: f64) -> f64 {
        let ramp = self.p.setpoint.entry_ramp_s;
        if ramp > 0.0 {
            ((t - self.amc_since_s) / ramp).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    pub(super) fn hover(
        &mut self,
        f: &SensorFrame,
        now: &Reckoning,
    ) -> std::result::Result<(PerAxis<f64>, PerAxis<CommandParts>), String> {
        let (t, dt, q, r_tip_g, r_tip_w, frame) =
            (now.t, now.dt, now.q, now.r_tip_g, now.r_tip_w, now.frame);
        let j = f.operator.joystick;
        let s = &self.p.setpoint;
        // Setpoint generation (section 3.4.1, fig. 3.6): the joystick's rates in (ρ, φ, z)
        // about the slew axis; in bumper mode the force loop sets ρ̇ (section 3.4.3).
        let mut rates = Vector3::new(
            j[0] * s.radial_speed_m_s,
            j[1] * s.slew_speed_rad_s,
            j[2] * s.vertical_speed_m_s,
        );
        if self.mode == Mode::Disconnect {
            rates = self.disconnect_rates(t);
        }
        if self.mode == Mode::Bumper {
            rates.x = self.bumper_radial_rate(f);
        }
        let mut local_sp = frame.to_gangway(&self.setpoint_w);
        // A world-fixed point seen from the moving vessel moves at ṙ_v = −Rᵀ v_o − ω × r_v
        // (ω in the vessel frame); here in the gangway frame, at the setpoint.
        let m = &f.motion_reference;
        let v_o = Vector3::new(m.rates[0], m.rates[1], m.rates[2]);
        let omega = if self.p.position.compensate_rotations {
            Vector3::new(m.rates[3], m.rates[4], m.rates[5])
        } else {
            Vector3::zeros()
        };
        let r_sp_v = (frame.mounting * nalgebra::Point3::from(local_sp)).coords;
        let world_fixed_g = frame.mounting.rotation.inverse()
            * (-(frame.rotation.inverse() * v_o) - omega.cross(&r_sp_v));
        // Bumpless entry: over the entry ramp the setpoint is carried along with the vessel
        // by the fraction (1 − w) of its motion, so that the command grows from zero with w
        // instead of jumping to the whole compensation.
        let w = self.entry_weight(t);
        let mut sp_rate_g = Vector3::zeros();
        self.setpoint_moving = w < 1.0 || (!self.saturated && rates.norm() > 0.0);
        if w < 1.0 {
            local_sp -= (1.0 - w) * world_fixed_g * dt;
            self.setpoint_w = frame.to_world(&local_sp);
        }
        if !self.saturated && rates.norm() > 0.0 {
            let mut cyl = cartesian_to_cylindrical(&local_sp);
            cyl += rates * dt;
            let moved = cylindrical_to_cartesian(&cyl);
            sp_rate_g = (moved - local_sp) / dt;
            self.setpoint_w = frame.to_world(&moved);
        }
        // Eq. 2.33-2.35: r_sp,g = r_tip,g + Rᵀ r_err,w.
        let r_err_w = self.setpoint_w - r_tip_w;
        let r_sp_g = r_tip_g + frame.vector_to_gangway(&r_err_w);
        let q_sp = self.joint_setpoint(&r_sp_g)?;
        // The setpoint's velocity in the gangway frame: the joystick's, and the world-fixed
        // point's (its share w during the entry ramp) from the motion reference unit's rates.
        let mut v_sp_g = sp_rate_g;
        if self.p.position.rate_feed_forward {
            v_sp_g += w * world_fixed_g;
        }
        let q_dot_sp = self
            .design
            .dh
            .joint_velocity(&q_sp, &v_sp_g)
            .unwrap_or_else(|_| Vector3::zeros());
        let gains = if self.p.controller == ControllerKind::Pi {
            PerAxis::from_fn(|a| self.p.pi.position_gains[a.index()])
        } else {
            PerAxis::new(
                self.p.position.slew_gain_per_rad,
                self.p.position.luff_gain_per_rad,
                self.p.position.telescope_gain_per_m,
            )
        };
        let mut parts = PerAxis::<CommandParts>::default();
        let mut u = PerAxis::default();
        let pi = self.p.controller == ControllerKind::Pi;
        let moved_in_flight = self.moved_in_flight;
        for a in Axis::ALL {
            let k = a.index();
            let mut e = q_sp.as_vector()[k] - q.as_vector()[k];
            if a == Axis::Slew {
                e = (e + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
            }
            self.following_error[a] = e;
            if pi && self.p.pi.predictor_delay_s > 0.0 {
                // The Smith predictor: the error when this cycle's command arrives, the
                // setpoint moved ahead by its rate over the round trip, the joint by what the
                // commands in flight will have moved it.
                e += q_dot_sp[k] * self.p.pi.predictor_delay_s - moved_in_flight[a];
            }
            let part = &mut parts[a];
            part.proportional = gains[a] * e;
            let t_i = self.p.pi.integral_time_s[k];
            if pi && t_i > 0.0 {
                // The position loop's integral (in its proportional part): it stops while
                // a valve saturates (anti-windup) and grows with the entry ramp's weight.
                if !self.saturated {
                    self.integral[a] += w * e * dt;
                }
                part.proportional += gains[a] * self.integral[a] / t_i;
            }
            part.feed_forward = q_dot_sp[k] / self.design.joint_speed(a, q_dot_sp[k]);
            u[a] = part.proportional + part.feed_forward;
        }
        Ok((u, parts))
    }

    /// Remembers a cycle's command for the Smith predictor, as long as its round trip, and
    /// keeps the sum of their motions: each cycle adds the newest and drops the oldest, and
    /// each round trip the sum is taken afresh (no rounding accumulates).
    pub(super) fn remember_sent(&mut self, u: &PerAxis<f64>) {
        if self.p.controller != ControllerKind::Pi || self.p.pi.predictor_delay_s <= 0.0 {
            return;
        }
        let n = (self.p.pi.predictor_delay_s / self.p.cycle_s).round() as usize;
        let motion = self.motion_of(u);
        if self.in_flight.len() == n {
            if let Some(oldest) = self.in_flight.pop_front() {
                self.moved_in_flight = self.moved_in_flight.map(|a, m| m - oldest[a]);
            }
        }
        self.in_flight.push_back(motion);
        self.moved_in_flight = self.moved_in_flight.map(|a, m| m + motion[a]);
        self.sent_since_sum += 1;
        if self.sent_since_sum >= n {
            self.sent_since_sum = 0;
            self.moved_in_flight = PerAxis::default();
            for m in &self.in_flight {
                self.moved_in_flight = self.moved_in_flight.map(|a, s| s + m[a]);
            }
        }
    }

    /// How far a cycle's command moves each joint at its valve's nominal joint speed over
    /// the cycle (rad, rad, m).
    fn motion_of(&self, u: &PerAxis<f64>) -> PerAxis<f64> {
        u.map(|a, u| u * self.design.joint_speed(a, u) * self.p.cycle_s)
    }

    /// The joint setpoint for a local setpoint, or why there is none.
    pub(super) fn joint_setpoint(
        &self,
        r_sp_g: &Vector3<f64>,
    ) -> std::result::Result<JointPositions, String> {
        let q = self
            .design
            .dh
            .inverse(r_sp_g)
            .map_err(|e| format!("setpoint outside the workspace ({e})"))?;
        for a in Axis::ALL {
            let (lo, hi) = self.design.joint_limits[a];
            let v = q.as_vector()[a.index()];
            if !(lo..=hi).contains(&v) {
                return Err(format!(
                    "setpoint outside the workspace: {} {v:.4} beyond [{lo:.4}, {hi:.4}]",
                    a.name()
                ));
            }
        }
        Ok(q)
    }
}
