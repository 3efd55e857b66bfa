//! Table 3.4 reproduced by the method of appendix D, within 1 %.

mod common;

use common::assert_rel;
use gangway::studies::sizing::size;

#[test]
fn sizing_reproduces_table_3_4_within_one_percent() {
    let s = size(&common::model()).unwrap();
    // Table 3.4 of the spec, given to three figures; 1 % is the manual's claim for a
    // reconstruction of appendix D's partial script (measured: 0.46 % at most, slew dp).
    assert_rel("slew dp", s.slew.delta_p_bar, 244.0, 0.01);
    assert_rel("slew speed", s.slew.angular_speed_rad_s, 0.113, 0.01);
    assert_rel("slew tip speed", s.slew.linear_speed_m_s, 2.27, 0.01);
    assert_rel("luff dp", s.luffing.delta_p_bar, 235.0, 0.01);
    assert_rel("luff speed", s.luffing.angular_speed_rad_s, 0.106, 0.01);
    assert_rel("luff tip speed", s.luffing.linear_speed_m_s, 2.12, 0.01);
    assert_rel("telescope dp", s.telescope.delta_p_bar, 235.0, 0.01);
    assert_rel("telescope speed", s.telescope.linear_speed_m_s, 2.15, 0.01);
}

#[test]
fn sizing_speeds_match_hand_calculations_from_table_3_3() {
    let s = size(&common::model()).unwrap();
    use std::f64::consts::PI;
    // Closed forms of the same arithmetic in another order: round-off, 1e-12.
    // Slew: 150 l/min · 0.9 / (200 cm³ / 2π) / 624.
    assert_rel(
        "slew",
        s.slew.angular_speed_rad_s,
        150.0 / 60000.0 * 0.9 / (200e-6 / (2.0 * PI)) / 624.0,
        1e-12,
    );
    // Telescope: 200 l/min · 0.9 / (100 cm³ / 2π) / 13.6 · 0.155 m.
    let v = 200.0 / 60000.0 * 0.9 / (100e-6 / (2.0 * PI)) / 13.6 * 0.155;
    assert_rel("telescope", s.telescope.linear_speed_m_s, v, 1e-12);
    // Assumptions are stated.
    assert_eq!(s.assumptions.heel_deg, 5.0);
    assert_rel(
        "inclination",
        s.assumptions.telescope_inclination_deg,
        20.0,
        1e-12,
    );
}
