//! The two frames between the gangway and whoever controls it: what a PLC reads each cycle
//! (the [`SensorFrame`]) and what it writes (the [`CommandFrame`]). Plain data, SI inside.
//!
//! The runner samples the sensor frame at each controller cycle's start and applies the
//! command frame through the plant's valve guard and watchdog
//! ([`crate::runtime::runner`]); a caller outside the crate reads and writes them through
//! the same runner ([`crate::runtime::rig`]). On the wire (ADS) they map onto the PLC's
//! arrays by a layout file: see `crate::hil::layout`, `model/hil/twin.toml` and
//! `model/hil/spec.toml` (the spec's appendix C.1/C.3).

use super::status::Status;
use crate::base::axis::PerAxis;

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
    /// The power unit's supply pressure, in Pa.
    pub supply_pressure_pa: f64,
    /// The bumper's load cell: the contact force along the telescope's axis, positive
    /// pushing the tip back (appendix C.3: `-contactForce.x` in the tip frame), in N.
    pub bumper_force_n: f64,
    pub motion_reference: MotionReference,
    pub operator: Operator,
    /// The twin's own alarm word ([`crate::runtime::plant_alarms`]): for a PLC over ADS, which
    /// shows it beside its own; the in-process control system does not read it (it finds
    /// faults out from the measurements, as a real one must).
    pub plant_alarms: u32,
}

/// What the controller writes once per cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CommandFrame {
    /// Valve efforts, each in [−1, 1].
    pub valves: PerAxis<f64>,
    /// Brakes applied: spring-applied, released by the control system (the plant's
    /// watchdog applies them when the frames stop).
    pub brakes: PerAxis<bool>,
    /// The control system's alarm word ([`crate::control::alarm::bits`]).
    pub alarms: u32,
    /// What the control system publishes (None: a scripted controller).
    pub status: Option<Status>,
}

impl CommandFrame {
    /// Valve efforts only, the rest at rest.
    pub fn valves(valves: PerAxis<f64>) -> CommandFrame {
        CommandFrame {
            valves,
            ..CommandFrame::default()
        }
    }
}
