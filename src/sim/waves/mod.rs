//! Irregular seas: wave spectra (DNV-RP-C205 section 3.5.5) and seeded random-phase time
//! series of the surface elevation. The vessel's response through its RAOs builds on this
//! (issue 12); so far: the spectrum, the record, and the RAOs of a WAMIT `.4` file with a
//! built-in service operation vessel.

pub mod rao;
pub mod spectrum;
pub mod spreading;
pub mod steepness;
pub mod synthesis;

pub use rao::Raos;
pub use spectrum::{Jonswap, Spectrum};
pub use spreading::Spreading;
pub use synthesis::{Component, WaveRecord};
