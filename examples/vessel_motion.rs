//! A vessel-motion experiment built in code: a swell from the quarter (heave, roll and a
//! slow yaw) on top of a 2 degree heel, the gangway slewed out 60 degrees with 4 m of
//! telescope, recorded to `vessel_motion.rrd` for the rerun viewer.
//!
//! `cargo run --release --example vessel_motion [-- --quick]`

use std::sync::atomic::AtomicBool;

use gangway::recording::{to_file, Recorder, FILE_SEND_PERIOD_S};
use gangway::scenario::Scenario;
use gangway::sim::plant::Backend;
use gangway::sim::vessel_motion::{MotionSource, Sinusoid, HEAVE, PITCH, ROLL, YAW};
use gangway::studies::run::{run, RunOptions};
use gangway::{JointPositions, Model};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let quick = std::env::args().any(|a| a == "--quick");
    let model = Model::embedded()?;
    let wave = |dof, amplitude: f64, period_s: f64| Sinusoid {
        dof,
        amplitude,
        frequency_rad_s: 2.0 * std::f64::consts::PI / period_s,
        phase_rad: 0.0,
    };
    let mut offset = [0.0; 6];
    offset[ROLL] = 2f64.to_radians();
    let motion = MotionSource::Sinusoids {
        offset,
        waves: vec![
            wave(HEAVE, 1.2, 9.0),
            wave(ROLL, 3f64.to_radians(), 11.0),
            wave(PITCH, 1f64.to_radians(), 7.0),
            wave(YAW, 0.5f64.to_radians(), 30.0),
        ],
    };
    // Start from a shipped scenario for its steps, then make it ours.
    let mut scenario = Scenario::load(&model, "severe-waves")?;
    scenario.name = "vessel-motion".into();
    scenario.motion = motion;
    scenario.backend = Backend::Multibody;
    scenario.initial = JointPositions::new(60f64.to_radians(), 0.0, 4.0);
    scenario.duration_s = if quick { 2.0 } else { 40.0 };
    scenario.vessel_label = "built in code".into();
    let out = std::path::PathBuf::from("vessel_motion.rrd");
    let rec = to_file("gangway", &out, &[""])?;
    let mut recorder = Recorder::new(rec, &model, "", scenario.transforms_hz, FILE_SEND_PERIOD_S)?;
    let stop = AtomicBool::new(false);
    let summary = run(
        &model,
        &scenario,
        RunOptions {
            realtime: false,
            sinks: vec![&mut recorder],
            stop: &stop,
            controller: None,
            link: None,
        },
    )?;
    println!(
        "{:.0} s simulated ({:.0}x real time); slew ranged {:.3}..{:.3} deg, luff A peak {:.1} bar; recorded to {}",
        summary.sim_time_s, summary.real_time_factor, summary.joint_ranges.slew_deg.min, summary.joint_ranges.slew_deg.max,
        summary.luffing.port_a.peak_bar, out.display()
    );
    Ok(())
}
