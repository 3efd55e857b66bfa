//! `gangway crosscheck`: one scenario on both backends with identical inputs, and where
//! their joint trajectories and pressures part.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::joints::JointPositions;
use crate::model::Model;
use crate::plant::Backend;
use crate::simulation::{Simulation, Stepping};
use crate::vessel_motion::MotionSource;

/// A built-in scenario: vessel motion, duration and valve commands over time (until the
/// scenario files of `model/scenarios/` arrive).
pub struct BuiltIn {
    pub name: &'static str,
    pub description: &'static str,
    pub duration_s: f64,
    pub sea_state: Option<&'static str>,
    /// (start s, end s, slew, luff, telescope commands).
    pub commands: &'static [(f64, f64, [f64; 3])],
}

/// The spec's verification tests from the parked position (figs. 4.5-4.7), and the
/// parked gangway in the appendix C.3 waves.
pub const SCENARIOS: &[BuiltIn] = &[
    BuiltIn {
        name: "luff-step",
        description: "luffing step from parked, half command 1-4 s (fig. 4.5)",
        duration_s: 10.0,
        sea_state: None,
        commands: &[(1.0, 4.0, [0.0, 0.5, 0.0])],
    },
    BuiltIn {
        name: "slew-step",
        description: "slew step from parked, half command 1-11 s (fig. 4.6)",
        duration_s: 20.0,
        sea_state: None,
        commands: &[(1.0, 11.0, [0.5, 0.0, 0.0])],
    },
    BuiltIn {
        name: "telescope-step",
        description: "telescope step from parked, half command 1-6 s (fig. 4.7)",
        duration_s: 12.0,
        sea_state: None,
        commands: &[(1.0, 6.0, [0.0, 0.0, 0.5])],
    },
    BuiltIn {
        name: "local-waves",
        description:
            "parked in the appendix C.3 waves with roll, pitch and yaw, with a luff and slew move",
        duration_s: 30.0,
        sea_state: Some("local"),
        commands: &[(5.0, 8.0, [0.3, 0.4, 0.0]), (15.0, 18.0, [-0.3, -0.3, 0.0])],
    },
];

impl BuiltIn {
    pub fn find(name: &str) -> Result<&'static BuiltIn> {
        SCENARIOS.iter().find(|s| s.name == name).ok_or_else(|| {
            let names: Vec<&str> = SCENARIOS.iter().map(|s| s.name).collect();
            Error::argument(
                "--scenario",
                name,
                format!("unknown; built-in scenarios are {}", names.join(", ")),
            )
        })
    }

    pub fn commands_at(&self, t: f64) -> [f64; 3] {
        self.commands
            .iter()
            .find(|(a, b, _)| (*a..*b).contains(&t))
            .map_or([0.0; 3], |c| c.2)
    }

    pub fn motion(&self, model: &Model) -> MotionSource {
        match self.sea_state {
            Some(name) => MotionSource::sea_state(&model.params.sea_states[name], 0.0, 0.0),
            None => MotionSource::fixed(0.0, 0.0),
        }
    }
}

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
    pub scenario: &'static str,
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

/// Runs `scenario` on both backends from the parked pose.
pub fn cross_check(model: &Model, scenario: &BuiltIn) -> Result<CrossCheck> {
    let stepping = Stepping::from_model(model);
    let q = JointPositions::default();
    let mut mb = Simulation::new(
        model,
        Backend::Multibody,
        &q,
        scenario.motion(model),
        stepping,
    )?;
    let mut eq = Simulation::new(
        model,
        Backend::Equivalent,
        &q,
        scenario.motion(model),
        stepping,
    )?;
    let mut stats = [(0.0f64, 0.0f64, 0.0f64); 9]; // max, sum of squares, time of max
    let mut n = 0usize;
    while mb.time_s < scenario.duration_s - 1e-9 {
        let u = scenario.commands_at(mb.time_s);
        mb.step(u)?;
        eq.step(u)?;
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
    Ok(CrossCheck {
        scenario: scenario.name,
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
