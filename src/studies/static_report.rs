//! `gangway static`: settle the gangway at a pose, held with the valves centred, and report
//! the steady pressures and joint loads.
//!
//! The gangway is alone by default: a turbine where the `landing` scenario needs it would
//! push a long telescope back and the report would be of another pose. A result counts as
//! settled only if it is at the pose asked (within [`POSE_TOLERANCE_M`] and
//! [`POSE_TOLERANCE_DEG`]) and no end stop carries load.

use std::sync::atomic::AtomicBool;

use serde::Serialize;

use crate::base::axis::{Axis, PerAxis};
use crate::base::error::Result;
use crate::base::units::pa_to_bar;
use crate::control::ValveTimeline;
use crate::model::joints::JointPositions;
use crate::model::Model;
use crate::runtime::runner::{Flow, Runner, Sink};
use crate::sim::plant::Backend;
use crate::sim::simulation::{Outputs, Simulation, Stepping};
use crate::sim::vessel_motion::MotionSource;

/// Longest settling run, in s.
pub const MAX_SETTLE_S: f64 = 60.0;
/// Settled when every joint moved slower than this over the last second (rad/s or m/s) …
const SETTLED_JOINT_RATE: f64 = 1e-5;
/// … and no actuator pressure varied by more than this over the last second, in Pa.
const SETTLED_PRESSURE_CHANGE_PA: f64 = 0.01e5;
/// A stop carries load above this (N or N·m): 1 N·m on the 1e10 N·m/rad slew and luff stops
/// is 1e-10 rad in, touching rather than resting.
pub const STOP_LOAD_FLOOR: f64 = 1.0;
/// How far the telescope may settle from the pose asked, in m.
pub const POSE_TOLERANCE_M: f64 = 1e-3;
/// How far slew and luff may settle from the pose asked, in degrees.
pub const POSE_TOLERANCE_DEG: f64 = 0.01;

#[derive(Debug, Clone, Serialize)]
pub struct LuffPressures {
    pub chamber_a_bar: f64,
    pub chamber_b_bar: f64,
    /// p_A − p_B/μ_c, eq. 2.78.
    pub load_pressure_bar: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct MotorPressures {
    pub port_a_bar: f64,
    pub port_b_bar: f64,
    pub delta_p_bar: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct JointLoads {
    pub slew_torque_nm: f64,
    pub luff_torque_nm: f64,
    pub telescope_force_n: f64,
}

/// What the end stops carry at the settled pose (zero off the stops).
#[derive(Debug, Clone, Serialize)]
pub struct StopLoads {
    /// The slew stops' torque, in N·m.
    pub slew_torque_nm: f64,
    /// The luff joint stops' torque, in N·m.
    pub luff_torque_nm: f64,
    /// The luff cylinder's end-of-stroke stops' force, in N.
    pub luff_cylinder_force_n: f64,
    /// The telescope stops' force, in N.
    pub telescope_force_n: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct StaticPose {
    pub slew_deg: f64,
    pub luff_deg: f64,
    pub telescope_m: f64,
    pub heel_deg: f64,
    pub trim_deg: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct StaticReport {
    pub backend: &'static str,
    /// The pose asked for.
    pub pose: StaticPose,
    /// Where it settled.
    pub settled_pose: StaticPose,
    pub luff: LuffPressures,
    pub slew: MotorPressures,
    pub telescope: MotorPressures,
    /// What the actuators carry (the stops' share left out).
    pub joint_loads: JointLoads,
    pub stop_loads: StopLoads,
    /// The turbine was in (`--turbine`).
    pub turbine: bool,
    /// The contact force on the tip at the end, in N (with the turbine only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_force_n: Option<f64>,
    pub settled: bool,
    /// Why not settled, if so.
    pub reason: Option<String>,
    pub settle_time_s: f64,
}

fn motor([a, b]: [f64; 2]) -> MotorPressures {
    MotorPressures {
        port_a_bar: pa_to_bar(a),
        port_b_bar: pa_to_bar(b),
        delta_p_bar: pa_to_bar(a - b),
    }
}

/// Settles at `q` with the vessel heeled and trimmed (rad); the turbine in or not.
pub fn settle(
    model: &Model,
    backend: Backend,
    q: &JointPositions,
    heel_rad: f64,
    trim_rad: f64,
    turbine: bool,
) -> Result<StaticReport> {
    let mut sim = Simulation::new(
        model,
        backend,
        q,
        MotionSource::fixed(heel_rad, trim_rad),
        Stepping::from_params(&model.params),
    )?;
    if !turbine {
        sim = sim.without_turbine();
    }
    let dt = sim.stepping().mechanics_step_s;
    let end = sim.stepping().ticks(MAX_SETTLE_S);
    // The valves centred: a timeline with no points.
    let mut runner = Runner::new(sim, Box::new(ValveTimeline::neutral(dt)))?;
    let mut settler = Settler {
        steps_per_second: (1.0 / dt).round() as u64,
        steps: 0,
        window: None,
        fastest: 0.0,
        settled: false,
    };
    runner.run(end, &mut [&mut settler], &AtomicBool::new(false))?;
    let out = runner.simulation().outputs();
    let joints = out.joints.positions;
    let lever = model
        .luff_geometry()
        .length_rate_per_angle(joints.luff_angle_rad);
    let stops = StopLoads {
        slew_torque_nm: out.stop_loads.slew,
        luff_torque_nm: out.stop_loads.luff,
        luff_cylinder_force_n: out.circuit(Axis::Luff).end_stop_force,
        telescope_force_n: out.stop_loads.telescope,
    };
    let mut reasons = Vec::new();
    if !settler.settled {
        reasons.push(format!("still moving after {MAX_SETTLE_S} s"));
    }
    reasons.extend(drift(q, &joints));
    reasons.extend(resting_on_stops(model, &stops));
    let settled = reasons.is_empty();
    let reason = (!settled).then(|| reasons.join("; "));
    let cyl = &model.params.luffing.cylinder;
    let mu = cyl.piston_area_m2() / cyl.annulus_area_m2();
    let [pa, pb] = out.port_pressures_pa.luff;
    let pose = |q: &JointPositions| StaticPose {
        slew_deg: q.slew_angle_rad.to_degrees(),
        luff_deg: q.luff_angle_rad.to_degrees(),
        telescope_m: q.telescope_extension_m,
        heel_deg: heel_rad.to_degrees(),
        trim_deg: trim_rad.to_degrees(),
    };
    let e = &out.efforts;
    Ok(StaticReport {
        backend: backend.name(),
        pose: pose(q),
        settled_pose: pose(&joints),
        luff: LuffPressures {
            chamber_a_bar: pa_to_bar(pa),
            chamber_b_bar: pa_to_bar(pb),
            load_pressure_bar: pa_to_bar(pa - pb / mu),
        },
        slew: motor(out.port_pressures_pa.slew),
        telescope: motor(out.port_pressures_pa.telescope),
        joint_loads: JointLoads {
            slew_torque_nm: e.slew.pressure_effort - stops.slew_torque_nm,
            luff_torque_nm: (e.luff.pressure_effort - stops.luff_cylinder_force_n) * lever
                - stops.luff_torque_nm,
            telescope_force_n: e.telescope.pressure_effort - stops.telescope_force_n,
        },
        stop_loads: stops,
        turbine,
        contact_force_n: turbine.then(|| out.contact.force_n.norm()),
        settled,
        reason,
        settle_time_s: out.time_s,
    })
}

/// Ends the run once a whole second has passed in which no actuator pressure varied by
/// more than [`SETTLED_PRESSURE_CHANGE_PA`] and no joint moved faster than
/// [`SETTLED_JOINT_RATE`]: over the window, not at one sample a second, which could land
/// on the same phase of a whole-hertz oscillation.
struct Settler {
    steps_per_second: u64,
    steps: u64,
    /// The window's lowest and highest pressure per actuator port.
    window: Option<Window>,
    fastest: f64,
    settled: bool,
}

/// (lowest, highest) pressure per actuator port over a window.
type Window = (PerAxis<[f64; 2]>, PerAxis<[f64; 2]>);

fn port_pressures(out: &Outputs) -> PerAxis<[f64; 2]> {
    out.port_pressures_pa
}

impl Sink for Settler {
    fn start(&mut self, out: &Outputs) -> Result<()> {
        let p = port_pressures(out);
        self.window = Some((p, p));
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        self.steps += 1;
        let now = port_pressures(out);
        let (low, high) = self.window.get_or_insert((now, now));
        for (axis, p) in now.iter() {
            for k in 0..2 {
                low[axis][k] = low[axis][k].min(p[k]);
                high[axis][k] = high[axis][k].max(p[k]);
            }
        }
        let rates = out.joints.velocities;
        self.fastest = rates.iter().fold(self.fastest, |m, v| m.max(v.abs()));
        if !self.steps.is_multiple_of(self.steps_per_second) {
            return Ok(Flow::Continue);
        }
        let range = Axis::ALL
            .iter()
            .flat_map(|&a| (0..2).map(move |k| (a, k)))
            .map(|(a, k)| high[a][k] - low[a][k])
            .fold(0.0, f64::max);
        if range < SETTLED_PRESSURE_CHANGE_PA && self.fastest < SETTLED_JOINT_RATE {
            self.settled = true;
            return Ok(Flow::Stop);
        }
        self.window = Some((now, now));
        self.fastest = 0.0;
        Ok(Flow::Continue)
    }
}

/// Each joint that settled away from the pose asked, as "telescope drifted 5.000 → 2.535 m".
fn drift(asked: &JointPositions, settled: &JointPositions) -> Vec<String> {
    let (a, s) = (asked.as_vector(), settled.as_vector());
    let mut out = Vec::new();
    for (i, name) in ["slew", "luff"].iter().enumerate() {
        let (from, to) = (a[i].to_degrees(), s[i].to_degrees());
        if (to - from).abs() > POSE_TOLERANCE_DEG {
            out.push(format!("{name} drifted {from:.3} → {to:.3} deg"));
        }
    }
    if (s[2] - a[2]).abs() > POSE_TOLERANCE_M {
        out.push(format!("telescope drifted {:.3} → {:.3} m", a[2], s[2]));
    }
    out
}

/// Each end stop that carries load, as "rests on the luff upper stop (15.000 deg): 1234 N·m".
fn resting_on_stops(model: &Model, stops: &StopLoads) -> Vec<String> {
    let limits = |i: usize| {
        let j = model.mechanism.actuated_joint(i);
        (j.lower, j.upper)
    };
    let stroke = model.params.luffing.cylinder.stroke_m;
    let (slew, luff, tel) = (limits(0), limits(1), limits(2));
    // A stop's load is positive when it pushes toward the upper limit: from the lower stop.
    let cases = [
        (
            "slew",
            stops.slew_torque_nm,
            "N·m",
            slew.0.to_degrees(),
            slew.1.to_degrees(),
            "deg",
        ),
        (
            "luff",
            stops.luff_torque_nm,
            "N·m",
            luff.0.to_degrees(),
            luff.1.to_degrees(),
            "deg",
        ),
        (
            "luff cylinder",
            stops.luff_cylinder_force_n,
            "N",
            0.0,
            stroke,
            "m stroke",
        ),
        ("telescope", stops.telescope_force_n, "N", tel.0, tel.1, "m"),
    ];
    cases
        .iter()
        .filter(|c| c.1.abs() > STOP_LOAD_FLOOR)
        .map(|&(name, load, unit, lower, upper, at_unit)| {
            let (side, at) = if load > 0.0 {
                ("lower", lower)
            } else {
                ("upper", upper)
            };
            format!("rests on the {name} {side} stop ({at:.3} {at_unit}): {load:.1} {unit}")
        })
        .collect()
}
