//! Fluid-power component library.
