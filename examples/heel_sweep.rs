//! Steady pressures of each circuit for heel angles of 0 to 5 degrees, the gangway parked
//! and held with the valves centred, on the multibody backend.
//!
//! `cargo run --release --example heel_sweep [-- --quick]`

use gangway::sim::plant::Backend;
use gangway::studies::static_report::settle;
use gangway::{JointPositions, Model};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let quick = std::env::args().any(|a| a == "--quick");
    let model = Model::embedded()?;
    println!("heel (deg)   luff load (bar)   slew dp (bar)   telescope dp (bar)   settled");
    let heels: &[f64] = if quick {
        &[0.0, 5.0]
    } else {
        &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    };
    for &heel in heels {
        let r = settle(
            &model,
            Backend::Multibody,
            &JointPositions::default(),
            heel.to_radians(),
            0.0,
            false,
        )?;
        println!(
            "{heel:10.1} {:17.2} {:15.2} {:20.2}   {}",
            r.luff.load_pressure_bar, r.slew.delta_p_bar, r.telescope.delta_p_bar, r.settled
        );
    }
    Ok(())
}
