//! A vessel-motion experiment built in code: a swell from the quarter (heave, roll and a
//! slow yaw) on top of a 2 degree heel, the gangway slewed out 60 degrees with 4 m of
//! telescope, recorded to `vessel_motion.rrd` for the rerun viewer.
//!
//! `cargo run --release --example vessel_motion [-- --quick]`

use std::sync::atomic::AtomicBool;

use gangway::control::ValveTimeline;
use gangway::recording::{to_file, Recorder, FILE_SEND_PERIOD_S};
use gangway::runtime::rig::Rig;
use gangway::runtime::runner::{Flow, Link, Sink};
use gangway::sim::plant::Backend;
use gangway::sim::simulation::{Outputs, Simulation, Stepping};
use gangway::sim::vessel_motion::{MotionSource, Sinusoid, HEAVE, PITCH, ROLL, YAW};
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
    // The plant built in code (no scenario): the model's steps, the valves held centred.
    let stepping = Stepping::from_params(&model.params);
    let initial = JointPositions::new(60f64.to_radians(), 0.0, 4.0);
    let sim = Simulation::new(&model, Backend::Multibody, &initial, motion, stepping)?;
    let valves = ValveTimeline::neutral(stepping.mechanics_step_s);
    let mut runner = Rig::new(sim).runner(Box::new(valves), Link::direct())?;
    let out = std::path::PathBuf::from("vessel_motion.rrd");
    let rec = to_file("gangway", &out, &[""])?;
    let mut recorder = Recorder::new(rec, &model, "", 50.0, FILE_SEND_PERIOD_S)?;
    let mut peaks = Peaks::default();
    let duration_s = if quick { 2.0 } else { 40.0 };
    let started = std::time::Instant::now();
    runner.run(
        stepping.ticks(duration_s),
        &mut [&mut recorder, &mut peaks],
        &AtomicBool::new(false),
    )?;
    let wall_s = started.elapsed().as_secs_f64();
    println!(
        "{duration_s:.0} s simulated ({:.0}x real time); slew ranged {:.3}..{:.3} deg, luff A peak {:.1} bar; recorded to {}",
        duration_s / wall_s,
        peaks.slew_deg[0],
        peaks.slew_deg[1],
        peaks.luff_a_pa / 1e5,
        out.display()
    );
    Ok(())
}

/// The slew's range and the luff cylinder's peak A pressure.
struct Peaks {
    slew_deg: [f64; 2],
    luff_a_pa: f64,
}

impl Default for Peaks {
    fn default() -> Peaks {
        Peaks {
            slew_deg: [f64::INFINITY, f64::NEG_INFINITY],
            luff_a_pa: f64::NEG_INFINITY,
        }
    }
}

impl Sink for Peaks {
    fn observe(&mut self, out: &Outputs) -> gangway::Result<Flow> {
        let slew = out.joints.positions.slew_angle_rad.to_degrees();
        self.slew_deg = [self.slew_deg[0].min(slew), self.slew_deg[1].max(slew)];
        let a = out.port_pressures_pa.luff[0];
        self.luff_a_pa = self.luff_a_pa.max(a);
        Ok(Flow::Continue)
    }
}
