//! The ground every room stands on: errors, the three axes and one value per axis, units,
//! and the inputs that ship compiled in.

pub mod axis;
pub mod declare_fields;
pub mod error;
pub mod field;
pub mod shipped;
pub mod units;
