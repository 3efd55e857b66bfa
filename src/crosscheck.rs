//! `gangway crosscheck`: one scenario on both backends with identical inputs, and where
//! their joint trajectories and pressures part.

use serde::Serialize;

use crate::error::Result;
use crate::model::Model;
use crate::plant::Backend;
use crate::recording::Recorder;
use crate::scenario::Scenario;
use crate::simulation::Simulation;

/// The difference of one signal between the backends (equivalent − multibody).
#[derive(Debug, Clone, Serialize)]
pub struct Difference {
    pub signal: &'static str,
    pub unit: &'static str,
    pub max_abs: f64,
    pub rms: f64,
    pub time_of_max_s: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct CrossCheck {
    pub scenario: String,
    pub duration_s: f64,
    pub mechanics_step_s: f64,
    pub hydraulic_substeps: usize,
    pub differences: Vec<Difference>,
}

const SIGNALS: [(&str, &str); 9] = [
    ("slew_angle", "deg"),
    ("luff_angle", "deg"),
    ("telescope_extension", "m"),
    ("slew_port_a_pressure", "bar"),
    ("slew_port_b_pressure", "bar"),
    ("luff_chamber_a_pressure", "bar"),
    ("luff_chamber_b_pressure", "bar"),
    ("telescope_port_a_pressure", "bar"),
    ("telescope_port_b_pressure", "bar"),
];

fn sample(s: &Simulation) -> [f64; 9] {
    let q = s.plant.joints().positions;
    let bar = |p: f64| p / 1e5;
    let c = &s.circuits;
    [
        q.slew_angle_rad.to_degrees(),
        q.luff_angle_rad.to_degrees(),
        q.telescope_extension_m,
        bar(c.slew.actuator_a_pressure_pa()),
        bar(c.slew.actuator_b_pressure_pa()),
        bar(c.luffing.actuator_a_pressure_pa()),
        bar(c.luffing.actuator_b_pressure_pa()),
        bar(c.telescope.actuator_a_pressure_pa()),
        bar(c.telescope.actuator_b_pressure_pa()),
    ]
}

/// Entity roots of the two backends in a cross-check recording.
pub const ROOTS: [&str; 2] = ["multibody/", "equivalent/"];

/// Runs `scenario` on both backends (whatever backend it names) with identical inputs;
/// with `recorders` (multibody, equivalent), records both into one recording.
pub fn cross_check(
    model: &Model,
    scenario: &Scenario,
    mut recorders: Option<[&mut Recorder; 2]>,
) -> Result<CrossCheck> {
    let stepping = scenario.stepping;
    let q = scenario.initial;
    let mut mb = Simulation::new(
        model,
        Backend::Multibody,
        &q,
        scenario.motion.clone(),
        stepping,
    )?;
    let mut eq = Simulation::new(
        model,
        Backend::Equivalent,
        &q,
        scenario.motion.clone(),
        stepping,
    )?;
    if let Some(rs) = recorders.as_mut() {
        for (r, s) in rs.iter_mut().zip([&mb, &eq]) {
            r.record(s)?;
        }
    }
    let mut stats = [(0.0f64, 0.0f64, 0.0f64); 9]; // max, sum of squares, time of max
    let mut n = 0usize;
    while mb.time_s < scenario.duration_s - 1e-9 {
        let u = scenario.commands_at(mb.time_s);
        mb.step(u)?;
        eq.step(u)?;
        if let Some(rs) = recorders.as_mut() {
            for (r, s) in rs.iter_mut().zip([&mb, &eq]) {
                r.record(s)?;
            }
        }
        let (a, b) = (sample(&mb), sample(&eq));
        for k in 0..9 {
            let d = b[k] - a[k];
            if d.abs() > stats[k].0 {
                stats[k].0 = d.abs();
                stats[k].2 = mb.time_s;
            }
            stats[k].1 += d * d;
        }
        n += 1;
    }
    if let Some(rs) = recorders.as_mut() {
        for r in rs.iter_mut() {
            r.finish()?;
        }
    }
    Ok(CrossCheck {
        scenario: scenario.name.clone(),
        duration_s: scenario.duration_s,
        mechanics_step_s: stepping.mechanics_step_s,
        hydraulic_substeps: stepping.hydraulic_substeps,
        differences: SIGNALS
            .iter()
            .zip(stats)
            .map(|((signal, unit), (max, ss, t))| Difference {
                signal,
                unit,
                max_abs: max,
                rms: (ss / n.max(1) as f64).sqrt(),
                time_of_max_s: t,
            })
            .collect(),
    })
}
