//! The ground every room stands on: errors, the three axes and one value per axis, units.

pub mod axis;
pub mod error;
pub mod units;
