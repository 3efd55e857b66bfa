//! `gangway crosscheck`: one scenario on both backends with identical inputs, and where
//! their joint trajectories and pressures part.

use serde::Serialize;

use std::sync::atomic::AtomicBool;

use crate::base::error::Result;
use crate::model::Model;
use crate::runtime::runner::{Flow, Runner, Sink};
use crate::scenario::Scenario;
use crate::sim::plant::Backend;
use crate::sim::simulation::Outputs;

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

fn sample(s: &Outputs) -> [f64; 9] {
    let q = s.joints.positions;
    let bar = |p: f64| p / 1e5;
    let c = s.hydraulics();
    [
        q.slew_angle_rad.to_degrees(),
        q.luff_angle_rad.to_degrees(),
        q.telescope_extension_m,
        bar(c.slew.actuator_a_pressure_pa()),
        bar(c.slew.actuator_b_pressure_pa()),
        bar(c.luff.actuator_a_pressure_pa()),
        bar(c.luff.actuator_b_pressure_pa()),
        bar(c.telescope.actuator_a_pressure_pa()),
        bar(c.telescope.actuator_b_pressure_pa()),
    ]
}

/// Entity roots of the two backends in a cross-check recording.
pub const ROOTS: [&str; 2] = ["multibody/", "equivalent/"];

/// The series' colours per root: the multibody in blues, the equivalent backend in oranges,
/// so that each backend is recognised at a glance in an overlaid plot (rerun 0.36 draws no
/// dashed lines). A group's series take the shades in order.
pub const PALETTES: [&[[u8; 3]]; 2] = [
    &[
        [31, 119, 180],
        [23, 190, 207],
        [57, 59, 121],
        [107, 174, 214],
        [8, 69, 148],
        [158, 202, 225],
    ],
    &[
        [255, 127, 14],
        [214, 39, 40],
        [253, 174, 107],
        [140, 45, 4],
        [241, 105, 19],
        [253, 208, 162],
    ],
];

/// The multibody run's signals at every plant step, for the equivalent run to compare with.
struct Reference {
    samples: Vec<(f64, [f64; 9])>,
}

impl Sink for Reference {
    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        self.samples.push((out.time_s, sample(out)));
        Ok(Flow::Continue)
    }
}

/// The equivalent run against the reference: per signal, max |difference|, its time and
/// the sum of squares.
struct Comparison<'a> {
    reference: &'a [(f64, [f64; 9])],
    step: usize,
    stats: [(f64, f64, f64); 9],
}

impl Sink for Comparison<'_> {
    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        let (t, a) = self.reference[self.step];
        let b = sample(out);
        for k in 0..9 {
            let d = b[k] - a[k];
            if d.abs() > self.stats[k].0 {
                self.stats[k].0 = d.abs();
                self.stats[k].2 = t;
            }
            self.stats[k].1 += d * d;
        }
        self.step += 1;
        Ok(Flow::Continue)
    }
}

/// Runs `scenario` on both backends (whatever backend it names) with identical inputs, the
/// multibody first; `recorders` (multibody, equivalent) watch each run, e.g. recording both
/// into one recording under [`ROOTS`].
pub fn cross_check(
    model: &Model,
    scenario: &Scenario,
    recorders: Option<[&mut dyn Sink; 2]>,
) -> Result<CrossCheck> {
    let stepping = scenario.stepping();
    let runner = |backend| -> Result<Runner> { scenario.runner(model, backend) };
    let never = AtomicBool::new(false);
    let end = scenario.end_tick();
    let [mut rec_mb, mut rec_eq] = match recorders {
        Some([a, b]) => [Some(a), Some(b)],
        None => [None, None],
    };
    let mut reference = Reference {
        samples: Vec::with_capacity(end as usize),
    };
    let mut sinks: Vec<&mut dyn Sink> = vec![&mut reference];
    if let Some(r) = rec_mb.as_mut() {
        sinks.push(&mut **r);
    }
    runner(Backend::Multibody)?.run(end, &mut sinks, &never)?;
    drop(sinks);
    let mut comparison = Comparison {
        reference: &reference.samples,
        step: 0,
        stats: [(0.0, 0.0, 0.0); 9],
    };
    let mut sinks: Vec<&mut dyn Sink> = vec![&mut comparison];
    if let Some(r) = rec_eq.as_mut() {
        sinks.push(&mut **r);
    }
    runner(Backend::Equivalent)?.run(end, &mut sinks, &never)?;
    drop(sinks);
    let n = comparison.step;
    Ok(CrossCheck {
        scenario: scenario.name().to_string(),
        duration_s: scenario.duration_s(),
        mechanics_step_s: stepping.mechanics_step_s,
        hydraulic_substeps: stepping.hydraulic_substeps,
        differences: SIGNALS
            .iter()
            .zip(comparison.stats)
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
