//! The two frames between the gangway and whoever controls it: what a PLC reads each cycle
//! (the [`SensorFrame`]) and what it writes (the [`CommandFrame`]). Plain data, SI inside.
//!
//! On the wire they map onto the spec's two arrays of 16 REAL (appendix C.1, C.3; see
//! `../shared/notes/ads.md`), in bar and degrees-free SI as the spec has them:
//!
//! | slot | twin → PLC ([`SensorFrame::to_slots`]) | PLC → twin ([`CommandFrame::from_slots`]) |
//! | --- | --- | --- |
//! | 0–3 | joystick axes 1–4, each in [−1, 1] | (vessel motion in the spec: unused) |
//! | 4–6 | slew angle (rad), luff angle (rad), telescope extension (m) | |
//! | 6–8 | | valve efforts slew, luff, telescope, each in [−1, 1] |
//! | 7–12 | pressures slew A/B, luff A/B, telescope A/B (bar) | |
//! | 9–11 | | brakes slew, luff, telescope (1 = applied) |
//! | 13 | bumper (contact) force (N) | alarm word |
//! | 14 | mode buttons (bit field) | |
//! | 15 | latency test echo | latency test bit |
//!
//! The spec's PLC generated the vessel motion itself, so its array has no motion reference
//! unit; ours sends it in a second array ([`MotionReference::to_slots`]): surge, sway,
//! heave (m), roll, pitch, yaw (rad), then their rates (m/s, rad/s), then the four slots
//! 12–15 unused.

use super::status::Status;
use crate::axis::PerAxis;

/// The operator's panel: the four joystick axes and the mode buttons.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Operator {
    /// Joystick axes, each in [−1, 1].
    pub joystick: [f64; 4],
    /// Mode buttons as a bit field (bit 0: AMC, bit 1: bumper; the control system defines
    /// the rest).
    pub buttons: u32,
}

/// The vessel's motion reference unit: 6-DOF position and attitude and their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionReference {
    /// Surge, sway, heave (m) and roll, pitch, yaw (rad).
    pub pose: [f64; 6],
    /// Their rates (m/s, rad/s).
    pub rates: [f64; 6],
}

/// What the controller sees once per cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SensorFrame {
    /// Time of the sample, in s.
    pub time_s: f64,
    /// Joint encoders: slew and luff angles (rad), telescope extension (m).
    pub encoders: PerAxis<f64>,
    /// Actuator port pressures [A, B] of each circuit, in Pa.
    pub pressures_pa: PerAxis<[f64; 2]>,
    /// The bumper's contact force, in N.
    pub bumper_force_n: f64,
    pub motion_reference: MotionReference,
    pub operator: Operator,
}

/// What the controller writes once per cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CommandFrame {
    /// Valve efforts, each in [−1, 1].
    pub valves: PerAxis<f64>,
    /// Brakes applied (room for the control system; the plant has none yet).
    pub brakes: PerAxis<bool>,
    /// Alarm bits (room for the safety logic).
    pub alarms: u32,
    /// What the control system publishes (None: a scripted controller).
    pub status: Option<Status>,
}

impl SensorFrame {
    /// The twin → PLC array (table above), as REAL.
    pub fn to_slots(&self) -> [f32; 16] {
        let mut s = [0.0f32; 16];
        for (k, v) in self.operator.joystick.iter().enumerate() {
            s[k] = *v as f32;
        }
        for (k, (_, v)) in self.encoders.iter().enumerate() {
            s[4 + k] = *v as f32;
        }
        for (k, (_, [a, b])) in self.pressures_pa.iter().enumerate() {
            s[7 + 2 * k] = (a / 1e5) as f32;
            s[8 + 2 * k] = (b / 1e5) as f32;
        }
        s[13] = self.bumper_force_n as f32;
        s[14] = self.operator.buttons as f32;
        s
    }
}

impl MotionReference {
    /// The motion reference unit's array (module docs), as REAL.
    pub fn to_slots(&self) -> [f32; 16] {
        let mut s = [0.0f32; 16];
        for k in 0..6 {
            s[k] = self.pose[k] as f32;
            s[6 + k] = self.rates[k] as f32;
        }
        s
    }
}

impl CommandFrame {
    /// Valve efforts only, the rest at rest.
    pub fn valves(valves: PerAxis<f64>) -> CommandFrame {
        CommandFrame {
            valves,
            ..CommandFrame::default()
        }
    }

    /// The PLC → twin array (table above).
    pub fn from_slots(s: &[f32; 16]) -> CommandFrame {
        CommandFrame {
            valves: PerAxis::new(f64::from(s[6]), f64::from(s[7]), f64::from(s[8])),
            brakes: PerAxis::new(s[9] >= 0.5, s[10] >= 0.5, s[11] >= 0.5),
            alarms: s[13].max(0.0) as u32,
            status: None,
        }
    }
}
