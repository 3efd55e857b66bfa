//! `gangway run`: one scenario, recorded; its summary.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use serde::Serialize;

use crate::error::Result;
use crate::model::Model;
use crate::recording::Recorder;
use crate::scenario::Scenario;
use crate::simulation::Simulation;

/// Peak and mean of one pressure over the run, in bar.
#[derive(Debug, Clone, Serialize, Default)]
pub struct PressureStats {
    pub peak_bar: f64,
    pub mean_bar: f64,
}

/// Per circuit: the two actuator ports.
#[derive(Debug, Clone, Serialize, Default)]
pub struct CircuitStats {
    pub port_a: PressureStats,
    pub port_b: PressureStats,
}

/// A joint's range over the run.
#[derive(Debug, Clone, Serialize)]
pub struct Range {
    pub min: f64,
    pub max: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct JointRanges {
    pub slew_deg: Range,
    pub luff_deg: Range,
    pub telescope_m: Range,
}

/// What a run did.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub backend: &'static str,
    pub vessel: String,
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    /// Simulated seconds per wall second.
    pub real_time_factor: f64,
    pub mechanics_step_s: f64,
    pub hydraulic_substeps: usize,
    pub slew: CircuitStats,
    pub luffing: CircuitStats,
    pub telescope: CircuitStats,
    pub joint_ranges: JointRanges,
    pub peak_contact_force_n: f64,
    /// Stopped by Ctrl-C before the scenario's end.
    pub interrupted: bool,
    /// With --realtime: steps that finished after their wall-clock deadline.
    pub missed_deadlines: u64,
}

/// How to run.
pub struct RunOptions<'a> {
    pub recorder: Option<&'a mut Recorder>,
    /// Pace simulated time to wall time.
    pub realtime: bool,
    /// Show a progress bar on stderr (hidden when it is not a terminal).
    pub progress: bool,
    /// Set to stop early (Ctrl-C).
    pub stop: &'a AtomicBool,
}

fn range() -> Range {
    Range {
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    }
}

fn widen(r: &mut Range, v: f64) {
    r.min = r.min.min(v);
    r.max = r.max.max(v);
}

/// Runs `scenario` to its end (or until `stop`), recording if asked.
pub fn run(model: &Model, scenario: &Scenario, mut opts: RunOptions) -> Result<Summary> {
    let mut sim = Simulation::new(
        model,
        scenario.backend,
        &scenario.initial,
        scenario.motion.clone(),
        scenario.stepping,
    )?;
    if let Some(r) = opts.recorder.as_deref_mut() {
        r.record(&sim)?;
    }
    let bar = if opts.progress && scenario.duration_s > 1.0 {
        let b = indicatif::ProgressBar::new((scenario.duration_s * 10.0).round() as u64);
        // Positions count tenths of a simulated second.
        let sim = |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.1}", st.pos() as f64 / 10.0);
        };
        let total = |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.1}", st.len().unwrap_or(0) as f64 / 10.0);
        };
        let rtf = |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.0}", st.per_sec() / 10.0);
        };
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} {msg} [{bar:40}] {sim}/{total} s simulated, {rtf}x real time, eta {eta}",
            )
            .expect("a valid template")
            .with_key("sim", sim)
            .with_key("total", total)
            .with_key("rtf", rtf)
            .progress_chars("=> "),
        );
        b.set_message(scenario.name.clone());
        Some(b)
    } else {
        None
    };
    let start = Instant::now();
    let dt = scenario.stepping.mechanics_step_s;
    let mut sums = [[0.0f64; 2]; 3];
    let mut peaks = [[f64::NEG_INFINITY; 2]; 3];
    let mut ranges = [range(), range(), range()];
    let mut peak_contact: f64 = 0.0;
    let (mut n, mut missed) = (0u64, 0u64);
    let mut interrupted = false;
    while sim.time_s < scenario.duration_s - 1e-9 {
        if opts.stop.load(Ordering::Relaxed) {
            interrupted = true;
            break;
        }
        if let Err(e) = sim.step(scenario.commands_at(sim.time_s)) {
            // Keep what was simulated: the recording is complete up to the failed step.
            if let Some(r) = opts.recorder.as_deref_mut() {
                let _ = r.finish();
            }
            return Err(e);
        }
        n += 1;
        for (k, c) in [
            &sim.circuits.slew,
            &sim.circuits.luffing,
            &sim.circuits.telescope,
        ]
        .iter()
        .enumerate()
        {
            for (side, p) in [c.actuator_a_pressure_pa(), c.actuator_b_pressure_pa()]
                .iter()
                .enumerate()
            {
                sums[k][side] += p;
                peaks[k][side] = peaks[k][side].max(*p);
            }
        }
        let q = sim.plant.joints().positions;
        widen(&mut ranges[0], q.slew_angle_rad.to_degrees());
        widen(&mut ranges[1], q.luff_angle_rad.to_degrees());
        widen(&mut ranges[2], q.telescope_extension_m);
        peak_contact = peak_contact.max(sim.contact_state.force_n.norm());
        if let Some(r) = opts.recorder.as_deref_mut() {
            r.record(&sim)?;
        }
        if opts.realtime {
            let due = start + Duration::from_secs_f64(sim.time_s);
            let now = Instant::now();
            if now > due + Duration::from_secs_f64(dt) {
                missed += 1;
            } else if due > now {
                std::thread::sleep(due - now);
            }
        }
        if let Some(b) = &bar {
            b.set_position((sim.time_s * 10.0) as u64);
        }
    }
    if let Some(r) = opts.recorder.as_deref_mut() {
        r.finish()?;
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let wall = start.elapsed().as_secs_f64();
    let stats = |k: usize| CircuitStats {
        port_a: PressureStats {
            peak_bar: peaks[k][0] / 1e5,
            mean_bar: sums[k][0] / n.max(1) as f64 / 1e5,
        },
        port_b: PressureStats {
            peak_bar: peaks[k][1] / 1e5,
            mean_bar: sums[k][1] / n.max(1) as f64 / 1e5,
        },
    };
    let [slew_deg, luff_deg, telescope_m] = ranges;
    Ok(Summary {
        scenario: scenario.name.clone(),
        backend: scenario.backend.name(),
        vessel: scenario.vessel_label.clone(),
        sim_time_s: sim.time_s,
        wall_time_s: wall,
        real_time_factor: sim.time_s / wall.max(1e-9),
        mechanics_step_s: dt,
        hydraulic_substeps: scenario.stepping.hydraulic_substeps,
        slew: stats(0),
        luffing: stats(1),
        telescope: stats(2),
        joint_ranges: JointRanges {
            slew_deg,
            luff_deg,
            telescope_m,
        },
        peak_contact_force_n: peak_contact,
        interrupted,
        missed_deadlines: missed,
    })
}
