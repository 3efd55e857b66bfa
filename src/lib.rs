//! gangway: a digital twin of a 3D motion-compensated offshore gangway.
//!
//! The spec is the master's thesis in `../shared/seeds/000_fc3de8abb60f742c.txt`; doc
//! comments cite its equations (eq. 2.x), tables and appendices.
//!
//! - [`model`]: the mechanism (`model/gangway.urdf`) and parameters (`model/gangway.toml`).
//! - [`kinematics`], [`luff_geometry`]: chapter 2.1.1.
//! - [`joint_space_dynamics`]: mass matrix and gravity load from the URDF, independent of
//!   any physics engine.
//! - [`equivalent_inertia`]: the spec's hand model (appendix C.4).
//! - [`sizing`]: Table 3.4 (appendix D).

pub mod axis;
pub mod brakes;
pub mod contact;
pub mod control;
pub mod control_summary;
pub mod crosscheck;
pub mod differentiation;
pub mod equivalent_inertia;
pub mod error;
pub mod faults;
pub mod hil;
pub mod hydraulic_circuits;
pub mod inertia_report;
pub mod joint_space_dynamics;
pub mod joints;
pub mod kinematics;
pub mod luff_geometry;
pub mod mechanism;
pub mod model;
pub mod operability;
pub mod params;
pub mod plant;
pub mod plant_alarms;
pub mod plot_groups;
pub mod pressure_feedback;
#[cfg(feature = "recording")]
pub mod recording;
pub mod run;
pub mod runner;
pub mod scenario;
pub mod sensors;
pub mod simulation;
pub mod sizing;
pub mod static_report;
pub mod units;
pub mod validate;
pub mod vessel_motion;
pub mod waves;

pub use axis::{Axis, PerAxis};
pub use error::{Error, Result};
pub use joints::JointPositions;
pub use model::Model;
