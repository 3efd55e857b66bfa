//! Plays a scenario's faults into a run: at each tick on the plant and the link, at each
//! sample on the sensor frame.

use hydraulics::orifice::Orifice;
use hydraulics::LinePoint;
use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{Fault, FaultKind, Line, SensorMode, Side};
use crate::base::axis::Axis;
use crate::control::SensorFrame;
use crate::sim::simulation::Simulation;

/// One fault with what it needs while it plays.
#[derive(Debug, Clone)]
struct Playing {
    fault: Fault,
    /// It acts now (as last applied).
    on: bool,
    /// A sensor fault's value at its start, and its noise.
    frozen: Option<f64>,
    rng: ChaCha8Rng,
}

/// The faults of a run.
#[derive(Debug, Clone, Default)]
pub struct FaultPlayer {
    faults: Vec<Playing>,
    /// The oil's density (`[fluid]`), for a burst hose's orifice, in kg/m³.
    oil_density_kg_m3: f64,
}

fn point(line: Line, side: Side) -> LinePoint {
    match (line, side) {
        (Line::A, Side::Valve) => LinePoint::ValveA,
        (Line::B, Side::Valve) => LinePoint::ValveB,
        (Line::A, Side::Actuator) => LinePoint::ActuatorA,
        (Line::B, Side::Actuator) => LinePoint::ActuatorB,
    }
}

impl FaultPlayer {
    /// `faults` in an oil of `oil_density_kg_m3` (`[fluid]`).
    pub fn new(faults: &[Fault], oil_density_kg_m3: f64) -> FaultPlayer {
        FaultPlayer {
            faults: faults
                .iter()
                .map(|f| Playing {
                    rng: ChaCha8Rng::seed_from_u64(match f.kind {
                        FaultKind::Sensor { seed, .. } => seed,
                        _ => 0,
                    }),
                    fault: f.clone(),
                    on: false,
                    frozen: None,
                })
                .collect(),
            oil_density_kg_m3,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.faults.is_empty()
    }

    /// Before the tick at `t`: switches plant faults on and off (a supply loss trips the
    /// power unit, which bleeds its supply line).
    pub fn apply_plant(&mut self, t: f64, sim: &mut Simulation) {
        if self.faults.is_empty() {
            return;
        }
        for p in &mut self.faults {
            let active = p.fault.active(t);
            let switched = active != p.on;
            p.on = active;
            match &p.fault.kind {
                _ if !switched => {}
                FaultKind::SupplyLoss { time_constant_s } => {
                    sim.set_supply_tripped(active.then_some(*time_constant_s));
                }
                FaultKind::HoseBurst {
                    circuit,
                    line,
                    side,
                    diameter_mm,
                    discharge_coefficient,
                } => {
                    let hole = active.then(|| {
                        Orifice::hole(
                            diameter_mm * 1e-3,
                            *discharge_coefficient,
                            self.oil_density_kg_m3,
                        )
                    });
                    sim.circuit_mut((*circuit).into())
                        .set_leak(point(*line, *side), hole);
                }
                FaultKind::ValveStuck { axis } => {
                    sim.circuit_mut((*axis).into()).set_spool_stuck(active);
                }
                FaultKind::TelescopeJam {} => sim.set_jammed(Axis::Telescope, active),
                FaultKind::BrakeFail { axis } => sim.set_brake_failed((*axis).into(), active),
                FaultKind::Sensor { .. } | FaultKind::LinkLoss {} => {}
            }
        }
    }

    /// The sensor frame as the failing sensors report it.
    pub fn apply_sensors(&mut self, frame: &mut SensorFrame) {
        let t = frame.time_s;
        for p in &mut self.faults {
            let FaultKind::Sensor {
                channel,
                mode,
                drift_per_s,
                noise_std,
                ..
            } = p.fault.kind
            else {
                continue;
            };
            if !p.fault.active(t) {
                p.frozen = None;
                continue;
            }
            let scale = channel.si_per_unit();
            let v = channel.get_mut(frame);
            match mode {
                SensorMode::Freeze => *v = *p.frozen.get_or_insert(*v),
                SensorMode::Drift => {
                    *v += drift_per_s.unwrap_or(0.0) * scale * (t - p.fault.at_s);
                }
                SensorMode::Noise => {
                    // Box-Muller: one standard normal from two uniforms in (0, 1].
                    let u1: f64 = 1.0 - p.rng.random::<f64>();
                    let u2: f64 = p.rng.random::<f64>();
                    let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
                    *v += noise_std.unwrap_or(0.0) * scale * z;
                }
                SensorMode::Nan => *v = f64::NAN,
            }
        }
    }

    /// Whether the link is down at `t`: no frame passes either way.
    pub fn link_lost(&self, t: f64) -> bool {
        self.faults
            .iter()
            .any(|p| matches!(p.fault.kind, FaultKind::LinkLoss {}) && p.fault.active(t))
    }
}
