//! `gangway static`: settle at a pose with the valves centred.

use clap::Args;

use gangway::studies::static_report::{settle, StaticReport};
use gangway::{Model, Result};

use crate::args::{Dynamics, PoseArgs};

#[derive(Args)]
pub struct StaticArgs {
    #[command(flatten)]
    pose: PoseArgs,
    /// Which mechanics.
    #[arg(long, value_enum, default_value = "multibody")]
    dynamics: Dynamics,
    /// Put the turbine in (the gangway is alone by default); the JSON then has the contact
    /// force.
    #[arg(long)]
    turbine: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn main(model: &Model, a: StaticArgs) -> Result<()> {
    let (q, heel, trim) = a.pose.checked(model)?;
    let r = settle(model, a.dynamics.into(), &q, heel, trim, a.turbine)?;
    crate::print_report(&r, a.json, print_static);
    Ok(())
}

fn print_static(r: &StaticReport) {
    let p = &r.settled_pose;
    println!(
        "{} backend, settled {} after {:.1} s{}",
        r.backend,
        r.settled,
        r.settle_time_s,
        r.reason
            .as_ref()
            .map(|x| format!(" ({x})"))
            .unwrap_or_default()
    );
    println!(
        "pose: slew {:.4} deg, luff {:.4} deg, telescope {:.4} m, heel {} deg, trim {} deg",
        p.slew_deg, p.luff_deg, p.telescope_m, p.heel_deg, p.trim_deg
    );
    println!(
        "luff      chamber A {:7.2} bar  chamber B {:7.2} bar  load pressure {:7.2} bar (eq. 2.78)",
        r.luff.chamber_a_bar, r.luff.chamber_b_bar, r.luff.load_pressure_bar
    );
    for (name, m) in [("slew", &r.slew), ("telescope", &r.telescope)] {
        println!(
            "{name:9} port A    {:7.2} bar  port B    {:7.2} bar  delta p       {:7.2} bar",
            m.port_a_bar, m.port_b_bar, m.delta_p_bar
        );
    }
    let j = &r.joint_loads;
    println!(
        "joint loads: slew {:.1} N m, luff {:.1} N m, telescope {:.1} N",
        j.slew_torque_nm, j.luff_torque_nm, j.telescope_force_n
    );
    let s = &r.stop_loads;
    println!(
        "end stops:   slew {:.1} N m, luff {:.1} N m, luff cylinder {:.1} N, telescope {:.1} N",
        s.slew_torque_nm, s.luff_torque_nm, s.luff_cylinder_force_n, s.telescope_force_n
    );
    if let Some(f) = r.contact_force_n {
        println!("turbine contact: {f:.1} N");
    }
}
