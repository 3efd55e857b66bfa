//! gangway: a digital twin of a 3D motion-compensated offshore gangway.
//!
//! The spec is the master's thesis in `../shared/seeds/000_fc3de8abb60f742c.txt`; doc
//! comments cite its equations (eq. 2.x), tables and appendices.
//!
//! The code lives in rooms, from the ground up; **a room imports only from rooms below it**,
//! and there are no import cycles (`tests/rooms.rs` checks both, in the test command):
//!
//! 1. [`base`]: errors, the axes ([`Axis`], [`PerAxis`]), units, the shipped inputs.
//! 2. [`params`]: every parameter table and its checks (`gangway.toml`, `control.toml`, the
//!    stepping, brakes and plant alarms).
//! 3. [`model`]: the mechanism read from the URDF, kinematics, the luff geometry, joint-space
//!    dynamics, the spec's equivalent inertias, the vessel's hull and the layouts; [`Model`]
//!    holds them with the parameters, placed by a layout.
//! 4. [`control`]: the controller boundary (sensor and command frames, [`control::Controller`]),
//!    the valve timeline and the gangway's control system. It knows frames, kinematics and
//!    the model's geometry, never the simulation.
//! 5. [`sim`]: the simulation (one tick: vessel → loads → contact → plant → hydraulics), the
//!    plant backends, contact, brakes, circuits, vessel motion and waves.
//! 6. [`runtime`]: the rig (the plant side of a run, for a controller or an outside caller
//!    to plug into), the runner on integer ticks and its external stepping API, the link,
//!    the plant's valve guard (every controller's commands pass it), the sensors, the
//!    twin's alarms, the faults.
//! 7. [`scenario`]: scenario files, the one way to change a run ([`scenario::Overrides`]),
//!    and what a run is made of.
//! 8. [`hil`]: the ADS link, a controller whose decisions come from a PLC.
//! 9. [`recording`]: the rerun sink (cargo feature `recording`).
//! 10. [`studies`]: a run and its summary, the cross-check, static, pressure feedback, fig.
//!     4.4, sizing, the inertia report, operability.

pub mod base;
pub mod control;
pub mod hil;
pub mod model;
pub mod params;
#[cfg(feature = "recording")]
pub mod recording;
pub mod runtime;
pub mod scenario;
pub mod sim;
pub mod studies;

pub use base::axis::{Axis, PerAxis};
pub use base::error::{Error, Result};
pub use model::joints::JointPositions;
pub use model::Model;
