//! The steepest sea state there is: DNV-RP-C205 section 3.5.5.4's limit on the average
//! steepness S_p = 2π Hs / (g Tp²), 1/15 for Tp ≤ 8 s, 1/25 for Tp ≥ 15 s, linear in Tp
//! between. A steeper sea breaks: it is not a sea state, and a study does not run it.

use crate::model::joint_space_dynamics::STANDARD_GRAVITY_M_S2;

/// The limiting steepness S_p at peak period `tp_s`.
pub fn steepness_limit(tp_s: f64) -> f64 {
    let (short, long) = (1.0 / 15.0, 1.0 / 25.0);
    if tp_s <= 8.0 {
        short
    } else if tp_s >= 15.0 {
        long
    } else {
        short + (long - short) * (tp_s - 8.0) / 7.0
    }
}

/// The highest Hs at peak period `tp_s` that does not break, in m.
pub fn breaking_hs_m(tp_s: f64) -> f64 {
    steepness_limit(tp_s) * STANDARD_GRAVITY_M_S2 * tp_s * tp_s / (2.0 * std::f64::consts::PI)
}

/// Whether (Hs, Tp) is a sea state: no steeper than the limit (a rounding's margin given,
/// so that a grid value on the limit itself counts).
pub fn is_sea_state(hs_m: f64, tp_s: f64) -> bool {
    hs_m <= breaking_hs_m(tp_s) * (1.0 + 1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand values: Hs = S_p g Tp² / 2π with g = 9.81 m/s² (DNV's and the model's).
    #[test]
    fn the_limit_is_dnvs_one_fifteenth_to_one_twenty_fifth() {
        let g = 9.81;
        let hand = |sp: f64, tp: f64| sp * g * tp * tp / (2.0 * std::f64::consts::PI);
        // 9.81 × 16 / 15 / 2π = 1.66540 m.
        assert!(
            (breaking_hs_m(4.0) - 1.6654).abs() < 1e-4,
            "{}",
            breaking_hs_m(4.0)
        );
        assert!((breaking_hs_m(8.0) - hand(1.0 / 15.0, 8.0)).abs() < 1e-12);
        assert!((breaking_hs_m(15.0) - hand(1.0 / 25.0, 15.0)).abs() < 1e-12);
        // Halfway in Tp, halfway in steepness: (1/15 + 1/25)/2 = 4/75.
        assert!((steepness_limit(11.5) - 4.0 / 75.0).abs() < 1e-15);
        assert!((breaking_hs_m(20.0) - hand(1.0 / 25.0, 20.0)).abs() < 1e-12);
        assert!(is_sea_state(1.5, 4.0) && !is_sea_state(2.0, 4.0));
        assert!(is_sea_state(4.0, 7.0) && !is_sea_state(2.7, 5.0));
    }
}
