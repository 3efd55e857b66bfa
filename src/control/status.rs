//! What a control system publishes beside its commands: its mode, its setpoint and the
//! parts of its commands (to an HMI, a logger, the recording), and its mode log.

use crate::base::axis::PerAxis;

/// Mode buttons (bits of [`super::Operator::buttons`]).
pub const BUTTON_AMC: u32 = 1;
pub const BUTTON_BUMPER: u32 = 2;
/// The emergency disconnect: warn, then retract.
pub const BUTTON_DISCONNECT: u32 = 4;
/// Leaves the safe state once its cause has cleared.
pub const BUTTON_RESET: u32 = 8;
/// In manual, held: back to the parked pose (the one found at the first cycle).
pub const BUTTON_PARK: u32 = 16;

/// What the control system is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mode {
    /// The joystick drives the valves.
    #[default]
    Manual = 0,
    /// Active motion compensation: the tip holds its world position.
    Amc = 1,
    /// AMC with the radius set by the contact force.
    Bumper = 2,
    /// The emergency disconnect: AMC holds while the warning sounds, then the radius
    /// retracts.
    Disconnect = 3,
    /// The safe state: valves neutral, brakes applied, until reset.
    Safe = 4,
    /// Back to the parked pose, each joint on its position loop.
    Park = 5,
}

impl Mode {
    pub fn name(self) -> &'static str {
        match self {
            Mode::Manual => "manual",
            Mode::Amc => "amc",
            Mode::Bumper => "bumper",
            Mode::Disconnect => "disconnect",
            Mode::Safe => "safe",
            Mode::Park => "park",
        }
    }
}

/// The parts of one axis's command, for the recording.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CommandParts {
    /// K_p e.
    pub proportional: f64,
    /// q̇_sp / q̇_max.
    pub feed_forward: f64,
    /// −K_pf HP(p_L) (luffing only).
    pub pressure_feedback: f64,
    /// What the deadband compensation added.
    pub deadband: f64,
}

/// What the PLC publishes beside its commands (to an HMI, a logger, the recording).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Status {
    pub mode: Mode,
    /// The hover setpoint in the world frame, in m (AMC and bumper).
    pub setpoint_w: Option<[f64; 3]>,
    /// The setpoint moved this cycle (the joystick, the force loop, the entry ramp, the
    /// disconnect's retraction): the hover is not holding still.
    pub setpoint_moving: bool,
    /// The tip in the world frame as the PLC reckons it, in m.
    pub tip_w: [f64; 3],
    /// The bumper's force setpoint, in N (bumper mode).
    pub force_setpoint_n: Option<f64>,
    pub parts: PerAxis<CommandParts>,
}

/// A mode change or a refused request, for the run's log.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeEvent {
    pub time_s: f64,
    pub mode: Mode,
    /// Why a request was refused, or why a mode was left (None: as the operator asked).
    pub reason: Option<String>,
}
