//! `gangway sizing`: Table 3.4 by the method of appendix D.

use clap::Args;

use gangway::studies::sizing::{size, Sizing};
use gangway::{Model, Result};

#[derive(Args)]
pub struct SizingArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn main(model: &Model, a: SizingArgs) -> Result<()> {
    let s = size(model)?;
    crate::print_report(&s, a.json, print_sizing);
    Ok(())
}

fn print_sizing(s: &Sizing) {
    println!("Table 3.4 by the method of appendix D (spec values in brackets)");
    println!(
        "  slew       dp {:7.1} bar [244]  {:.4} rad/s [0.113]  {:.3} m/s [2.27]",
        s.slew.delta_p_bar, s.slew.angular_speed_rad_s, s.slew.linear_speed_m_s
    );
    println!(
        "  luffing    dp {:7.1} bar [235]  {:.4} rad/s [0.106]  {:.3} m/s [2.12]",
        s.luffing.delta_p_bar, s.luffing.angular_speed_rad_s, s.luffing.linear_speed_m_s
    );
    println!(
        "  telescope  dp {:7.1} bar [235]                      {:.3} m/s [2.15]",
        s.telescope.delta_p_bar, s.telescope.linear_speed_m_s
    );
    let a = &s.assumptions;
    println!("Assumptions (appendix D is partial; section 3.1.3):");
    println!(
        "  tip speed {} m/s per axis, ramp {} s -> {} m/s2; heel {} deg; daf {}; g {} m/s2",
        a.tip_speed_m_s,
        a.ramp_time_s,
        a.tip_acceleration_m_s2,
        a.heel_deg,
        a.dynamic_amplification_factor,
        a.gravity_m_s2
    );
    println!(
        "  tip load (x, y, z) = ({}, {}, {}) N at max radius {:.3} m (min {:.3} m)",
        a.tip_load_n[0], a.tip_load_n[1], a.tip_load_n[2], a.max_radius_m, a.min_radius_m
    );
    println!(
        "  joint speeds {:.5?} and accelerations {:.5?} at the {} pose",
        a.joint_speeds_for_tip_speed, a.joint_accelerations, a.joint_speed_pose
    );
    println!(
        "  slew inertia {:.0} kg m2, luff inertia {:.0} kg m2 (telescope extended)",
        a.slew_inertia_kgm2, a.luff_inertia_kgm2
    );
    println!("  levers: boom {:.3} m / telescope {:.3} m from the slew axis, {:.3} / {:.3} m from the luff pivot",
        a.boom_lever_from_slew_axis_m, a.telescope_lever_from_slew_axis_m,
        a.boom_lever_from_luff_pivot_m, a.telescope_lever_from_luff_pivot_m);
    println!(
        "  telescope inclination {:.1} deg; luff cylinders {:.5} m2, lever {:.4} m",
        a.telescope_inclination_deg, a.luff_cylinder_area_m2, a.luff_cylinder_lever_m
    );
    for n in &a.notes {
        println!("  - {n}");
    }
}
