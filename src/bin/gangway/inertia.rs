//! `gangway inertia`: the joint-space mass matrix and gravity load at a pose.

use clap::Args;

use gangway::studies::inertia_report::{inertia_report, InertiaReport};
use gangway::{Model, Result};

use crate::args::PoseArgs;

#[derive(Args)]
pub struct InertiaArgs {
    #[command(flatten)]
    pose: PoseArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn main(model: &Model, a: InertiaArgs) -> Result<()> {
    let (q, heel, trim) = a.pose.checked(model)?;
    let r = inertia_report(model, &q, heel, trim)?;
    crate::print_report(&r, a.json, print_inertia);
    Ok(())
}

fn print_inertia(r: &InertiaReport) {
    let p = &r.pose;
    println!(
        "pose: slew {} deg, luff {} deg, telescope {} m, heel {} deg, trim {} deg",
        p.slew_deg, p.luff_deg, p.telescope_m, p.heel_deg, p.trim_deg
    );
    println!("joint-space mass matrix (slew, luff, telescope; kg m2, kg m, kg):");
    for row in &r.mass_matrix {
        println!("  [{:14.1} {:14.1} {:14.1}]", row[0], row[1], row[2]);
    }
    let g = &r.gravity_load;
    println!(
        "gravity load to hold the pose: slew {:.1} N m, luff {:.1} N m, telescope {:.1} N",
        g[0], g[1], g[2]
    );
    let e = &r.equivalent;
    let d = &r.relative_difference;
    println!("spec hand model (appendix C.4)          value   vs mass matrix");
    println!(
        "  slew inertia        {:14.1} kg m2   {:+.3} %",
        e.slew_inertia_kgm2,
        100.0 * d.slew_inertia
    );
    println!(
        "  luff inertia        {:14.1} kg m2   {:+.3} %",
        e.luff_inertia_kgm2,
        100.0 * d.luff_inertia
    );
    println!(
        "  luff cylinder mass  {:14.1} kg      {:+.3} %",
        e.luff_cylinder_mass_kg,
        100.0 * d.luff_cylinder_mass
    );
    println!(
        "  telescope mass      {:14.1} kg      {:+.3} %",
        e.telescope_mass_kg,
        100.0 * d.telescope_mass
    );
    println!(
        "  winch inertia       {:14.2} kg m2 (at the drum, eq. 2.47)",
        e.telescope_winch_inertia_kgm2
    );
}
