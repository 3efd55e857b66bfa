//! Plays a scenario's faults into a run: at each tick on the plant and the link, at each
//! sample on the sensor frame.

use hydraulics::orifice::Orifice;
use hydraulics::LinePoint;
use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{Fault, FaultKind, Line, SensorMode, Side};
use crate::base::axis::{Axis, PerAxis};
use crate::control::SensorFrame;
use crate::sim::simulation::Simulation;

/// Oil density for a burst hose's orifice, in kg/m³ (a mineral hydraulic oil, ISO VG 46 at
/// 40 °C; the spec gives none).
pub const OIL_DENSITY_KG_M3: f64 = 870.0;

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
    /// The supply pressure before any supply loss, per circuit, in Pa.
    supply_pa: Option<PerAxis<f64>>,
}

fn point(line: Line, side: Side) -> LinePoint {
    match (line, side) {
        (Line::A, Side::Valve) => LinePoint::ValveA,
        (Line::B, Side::Valve) => LinePoint::ValveB,
        (Line::A, Side::Actuator) => LinePoint::ActuatorA,
        (Line::B, Side::Actuator) => LinePoint::ActuatorB,
    }
}

/// One tick of a tripped power unit's supply line: its compliance C bleeding to tank
/// through a laminar conductance G, C dp/dt = −G (p − p_t), τ = C/G, by implicit Euler
/// over `h_s` (so p decays as exp(−t/τ) to within h/τ).
pub fn bleed_supply_pa(p_pa: f64, p_t_pa: f64, tau_s: f64, h_s: f64) -> f64 {
    p_t_pa + (p_pa - p_t_pa) / (1.0 + h_s / tau_s)
}

impl FaultPlayer {
    pub fn new(faults: &[Fault]) -> FaultPlayer {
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
            supply_pa: None,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.faults.is_empty()
    }

    /// Before the tick at `t` (of length `h`): switches plant faults on and off, and bleeds
    /// a lost supply.
    pub fn apply_plant(&mut self, t: f64, sim: &mut Simulation) {
        let h = sim.stepping().hydraulic_step_s();
        if self.faults.is_empty() {
            return;
        }
        let nominal = *self
            .supply_pa
            .get_or_insert_with(|| PerAxis::from_fn(|a| sim.circuit(a).supply_pressure_pa()));
        for p in &mut self.faults {
            let active = p.fault.active(t);
            let switched = active != p.on;
            p.on = active;
            match &p.fault.kind {
                FaultKind::SupplyLoss { time_constant_s } => {
                    for a in Axis::ALL {
                        let c = sim.circuit_mut(a);
                        let ps = if active {
                            let tank = c.tank_pressure_pa();
                            bleed_supply_pa(c.supply_pressure_pa(), tank, *time_constant_s, h)
                        } else {
                            nominal[a]
                        };
                        if active || switched {
                            c.set_supply_pressure_pa(ps);
                        }
                    }
                }
                _ if !switched => {}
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
                            OIL_DENSITY_KG_M3,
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
