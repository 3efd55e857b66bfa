//! Irregular seas: wave spectra (DNV-RP-C205 section 3.5.5) and seeded random-phase time
//! series of the surface elevation. The vessel's response through its RAOs builds on this
//! (issue 12); so far this is the spectrum and the record.

pub mod spectrum;
pub mod synthesis;

pub use spectrum::{Jonswap, Spectrum};
pub use synthesis::{Component, WaveRecord};
