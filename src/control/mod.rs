//! The controller boundary: a controller reads a [`SensorFrame`] and writes a
//! [`CommandFrame`], once per cycle, and sees nothing else of the gangway. The scripted
//! valve timeline ([`ValveTimeline`]) is one; the PLC control system and a remote PLC over
//! ADS are others. Nothing here knows the simulation: the runner ties the two together.

pub mod alarm;
pub mod channel;
pub mod design;
pub mod filters;
pub mod frames;
pub mod operator_timeline;
pub mod plc;
pub mod status;
pub mod supervision;
pub mod valve_timeline;

pub use alarm::{Alarm, AlarmBoard, Severity};
pub use channel::Channel;
pub use design::PlcDesign;
pub use frames::{CommandFrame, MotionReference, Operator, SensorFrame};
pub use operator_timeline::OperatorTimeline;
pub use plc::Plc;
pub use status::{Mode, ModeEvent, Status};
pub use valve_timeline::ValveTimeline;

use crate::base::error::Result;

/// Whoever sets the valves.
pub trait Controller: Send {
    /// A name for summaries ("valves", "plc", …).
    fn name(&self) -> &str;
    /// The controller's cycle, in s. The runner turns it into whole ticks of the plant once,
    /// and refuses a cycle that is not a whole number of them.
    fn cycle_s(&self) -> f64;
    /// One cycle: the frame sampled at its start in, the commands for the cycle out.
    fn cycle(&mut self, frame: &SensorFrame) -> Result<CommandFrame>;
    /// Mode changes and refused requests since the last call (none for a scripted one).
    fn events(&mut self) -> Vec<ModeEvent> {
        Vec::new()
    }
    /// Alarms raised since the last call.
    fn alarms(&mut self) -> Vec<Alarm> {
        Vec::new()
    }
    /// After a cycle: the controller has no fresh commands to give (a PLC over a link that
    /// is down or silent beyond its bound). The plant's valve guard then goes fail-safe.
    fn silent(&self) -> bool {
        false
    }
    /// The same controller, to go on from here as this one would (a clone of the run);
    /// `None` for one whose state is not all in the process (a PLC over a link).
    fn boxed_clone(&self) -> Option<Box<dyn Controller>> {
        None
    }
}
