//! The gangway twin as FMI 2.0 co-simulation FMUs: one library, three model identifiers.
//!
//! - `gangway-plant.fmu` ([`Kind::Plant`]): the plant alone. Valve efforts and brakes in (and
//!   the vessel's motion, when `vessel_motion_from_inputs`); the sensor frame's channels,
//!   the tip, the contact force and the twin's alarm word out.
//! - `gangway-controller.fmu` ([`Kind::Controller`]): the twin's PLC alone. The sensor
//!   frame and the operator's panel in; the command frame out.
//! - `gangway.fmu` ([`Kind::Twin`]): both, the operator's panel in, everything out.
//!
//! The variables are declared once ([`variables`]): the model description is generated
//! from that declaration ([`model_description`]), and the exported functions ([`ffi`])
//! read and write through it. [`instance::Instance`] is the FMU's state in Rust, on the
//! library's stepping API ([`gangway::runtime::rig`]); [`package`] writes the `.fmu` files.

pub mod ffi;
pub mod instance;
pub mod kind;
pub mod model_description;
pub mod osp;
pub mod package;
pub mod table;
pub mod variables;

pub use instance::Instance;
pub use kind::Kind;
