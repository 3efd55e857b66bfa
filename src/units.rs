//! Unit conversions at the edges (files, command line, plots). SI inside.

use std::f64::consts::PI;

pub const PA_PER_BAR: f64 = 1.0e5;

pub fn bar_to_pa(bar: f64) -> f64 {
    bar * PA_PER_BAR
}

pub fn pa_to_bar(pa: f64) -> f64 {
    pa / PA_PER_BAR
}

pub fn l_min_to_m3_s(l_min: f64) -> f64 {
    l_min / 60_000.0
}

pub fn m3_s_to_l_min(m3_s: f64) -> f64 {
    m3_s * 60_000.0
}

pub fn litre_to_m3(l: f64) -> f64 {
    l * 1.0e-3
}

/// Displacement per revolution in cm³ to displacement per radian in m³ (T = Δp·D).
pub fn cm3_per_rev_to_m3_per_rad(cm3: f64) -> f64 {
    cm3 * 1.0e-6 / (2.0 * PI)
}
