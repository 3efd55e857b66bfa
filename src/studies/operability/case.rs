//! One operability case: a sea state, a seed and a controller mode, run on the twin with
//! the built-in control system from a template scenario (`model/operability/*.toml`), and
//! judged against the criteria over its measured time.

use std::sync::atomic::AtomicBool;

use serde::{Deserialize, Serialize};

use super::criteria::Criteria;
use crate::base::axis::PerAxis;
use crate::base::error::{Error, Result};
use crate::control::{Alarm, CommandFrame, Mode, ModeEvent};
use crate::model::Model;
use crate::runtime::runner::{Flow, Sink};
use crate::scenario::{Overrides, Scenario, SeaSpec, SpectrumKind};
use crate::sim::plant::Backend;
use crate::sim::simulation::Outputs;
use crate::studies::control_summary::{hover_error_m, Stat};
use crate::studies::run::{run, RunOptions};

/// What the control system does during a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CaseMode {
    /// AMC, the tip held at rest beside the turbine.
    Amc,
    /// The bumper pressed on the turbine under force control.
    Bumper,
}

impl CaseMode {
    pub fn name(self) -> &'static str {
        match self {
            CaseMode::Amc => "amc",
            CaseMode::Bumper => "bumper",
        }
    }

    /// The template scenario: its file's name and its text (embedded).
    pub fn template(self) -> (&'static str, &'static str) {
        match self {
            CaseMode::Amc => (
                "model/operability/amc.toml (embedded)",
                include_str!("../../../model/operability/amc.toml"),
            ),
            CaseMode::Bumper => (
                "model/operability/bumper.toml (embedded)",
                include_str!("../../../model/operability/bumper.toml"),
            ),
        }
    }

    /// The template's time before the case is measured, in s: AMC engages at 5 s, the
    /// tip is driven 0.7 m towards the turbine until 18 s and has settled by 30 s; the bumper, driven on at 10 s from 1.5 m telescope, touches by
    /// about 25 s and its force loop has settled by 60 s.
    pub fn warm_up_s(self) -> f64 {
        match self {
            CaseMode::Amc => 30.0,
            CaseMode::Bumper => 60.0,
        }
    }

    /// The control system's mode the case is measured in.
    fn control_mode(self) -> Mode {
        match self {
            CaseMode::Amc => Mode::Amc,
            CaseMode::Bumper => Mode::Bumper,
        }
    }
}

/// What every case's sea shares: the RAOs ("built-in" or a WAMIT .4 file) and the
/// directional spreading (None: long-crested).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaSettings {
    pub raos: String,
    pub spreading_s: Option<f64>,
}

impl SeaSettings {
    /// The built-in vessel in long-crested seas.
    pub fn built_in() -> SeaSettings {
        SeaSettings {
            raos: "built-in".into(),
            spreading_s: None,
        }
    }

    /// The sea of a case: DNV's JONSWAP of `hs_m`, `tp_s` (its γ from Tp/√Hs) from
    /// `heading_deg`, seeded by `seed`, through these RAOs and spreading.
    pub fn sea(&self, hs_m: f64, tp_s: f64, heading_deg: f64, seed: u64) -> SeaSpec {
        SeaSpec {
            spectrum: SpectrumKind::Jonswap,
            hs_m,
            tp_s,
            heading_deg,
            seed,
            gamma: None,
            components: crate::sim::waves::synthesis::DEFAULT_COMPONENTS,
            spreading_s: self.spreading_s,
            raos: self.raos.clone(),
        }
    }
}

/// How the cases of a study run: their measured time, backend, criteria and seas, and
/// when a failing one ends.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSettings {
    /// Measured time after the warm-up, in s.
    pub duration_s: f64,
    pub dynamics: Backend,
    pub criteria: Criteria,
    pub sea: SeaSettings,
    /// A failing case ends at its first violation (the study's way): every criterion only
    /// gets worse with time (a maximum, a minimum, a count, time outside the mode), so the
    /// verdict is known then. false: run to the end, for every metric.
    pub stop_at_first_violation: bool,
}

/// One case's sea and controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Case {
    pub mode: CaseMode,
    pub hs_m: f64,
    pub tp_s: f64,
    pub heading_deg: f64,
    pub seed: u64,
}

/// What a case did over its measured time, and the verdict.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    #[serde(flatten)]
    pub case: Case,
    pub pass: bool,
    /// The criteria that failed, in the order of the criteria file (empty: pass).
    pub failed: Vec<String>,
    pub hover_error_max_mm: f64,
    pub hover_error_rms_mm: f64,
    /// Peak |valve command| per axis.
    pub valve_utilisation: ValveUtilisation,
    /// The bumper force's band (its load cell: the contact force along the telescope, what
    /// the force loop holds), in N (0 and 0 when never in contact).
    pub bumper_force_min_n: f64,
    pub bumper_force_max_n: f64,
    pub relief_openings: u32,
    pub end_stop_hits: u32,
    /// Time outside the case's control mode (safe state, a refused mode, the bumper not
    /// engaged), in s.
    pub off_mode_s: f64,
    pub measured_s: f64,
    /// The twin stopped with an error (a solver that did not converge): the case fails,
    /// with what was measured up to then, and the tables count it.
    pub error: Option<String>,
    /// The case ended at its first violation, at this simulated time, in s: its metrics
    /// are those up to then (None: it ran to its end).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stopped_at_s: Option<f64>,
    /// The same error, typed (the circuit, node, pressure and time of a non-convergence),
    /// for a caller in this process; not in the tables or a shard's file.
    #[serde(skip)]
    pub simulation_error: Option<crate::base::error::SimulationError>,
}

/// Peak |valve command| per axis (1: the spool at its stop).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ValveUtilisation {
    pub slew: f64,
    pub luff: f64,
    pub telescope: f64,
}

/// The scenario of `case`: its mode's template with the sea, the dynamics and the length
/// replaced.
pub fn scenario(
    model: &Model,
    case: &Case,
    duration_s: f64,
    dynamics: Backend,
    sea: &SeaSettings,
) -> Result<Scenario> {
    let (file, text) = case.mode.template();
    let total_s = case.mode.warm_up_s() + duration_s;
    let sea = sea.sea(case.hs_m, case.tp_s, case.heading_deg, case.seed);
    let mut overrides = Overrides::new();
    overrides
        .duration_s(total_s)
        .backend(dynamics)
        .sea(sea.to_table());
    let name = format!(
        "{}-hs{}-tp{}-heading{}-seed{}",
        case.mode.name(),
        case.hs_m,
        case.tp_s,
        case.heading_deg,
        case.seed
    );
    Scenario::parse_with(model, &name, file, text, None, &overrides)
}

/// Runs `case` for `settings.duration_s` of measured time (or to its first violation) and
/// judges it.
pub fn run_case(
    model: &Model,
    case: &Case,
    settings: &CaseSettings,
    stop: &AtomicBool,
) -> Result<CaseResult> {
    let s = settings;
    let scenario = match scenario(model, case, s.duration_s, s.dynamics, &s.sea) {
        Ok(scenario) => scenario,
        Err(Error::StartsInTurbine { depth_m, .. }) => {
            return Ok(starts_in_the_turbine(case, &s.criteria, depth_m))
        }
        Err(e) => return Err(e),
    };
    let mut metrics = Metrics::new(case.mode);
    if s.stop_at_first_violation {
        metrics.stop_at_first_violation = Some(s.criteria);
    }
    let opts = RunOptions {
        realtime: false,
        sinks: vec![&mut metrics],
        stop,
        controller: None,
    };
    let error = match run(model, &scenario, opts) {
        Ok(summary) if summary.interrupted => {
            return Err(crate::base::error::SimulationError::Interrupted {
                scenario: scenario.name().to_string(),
                time_s: summary.sim_time_s,
            }
            .into())
        }
        Ok(_) => None,
        Err(e) => Some(e),
    };
    let mut r = metrics.judge(*case, &s.criteria);
    if let Some(e) = error {
        r.fail_with(e);
    }
    Ok(r)
}

/// A case whose sea, at t = 0, moves the vessel so far that the template's start (the
/// layout's working pose) puts the tip `depth_m` into the turbine fails: its sea moves the
/// vessel more than the layout's start clearance (a larger sea only moves it further).
fn starts_in_the_turbine(case: &Case, criteria: &Criteria, depth_m: f64) -> CaseResult {
    let mut r = Metrics::new(case.mode).judge(*case, criteria);
    r.pass = false;
    r.failed = vec![format!(
        "start: the sea at t = 0 puts the tip {depth_m:.3} m into the turbine from the layout's working pose"
    )];
    r.stopped_at_s = Some(0.0);
    r
}

impl CaseResult {
    /// The twin stopped with `e`: the case fails, the error first among its reasons.
    fn fail_with(&mut self, e: crate::base::error::Error) {
        let text = e.to_string();
        self.pass = false;
        self.failed.insert(0, format!("simulation error: {text}"));
        self.error = Some(text);
        if let crate::base::error::Error::Simulation(s) = e {
            self.simulation_error = Some(s);
        }
    }
}

/// The sink that measures a case after its warm-up.
struct Metrics {
    mode: CaseMode,
    from_s: f64,
    commands: CommandFrame,
    hover_error_mm: Stat,
    force_n: Stat,
    valves: PerAxis<f64>,
    relief: u32,
    end_stops: u32,
    off_mode_s: f64,
    measured_s: f64,
    last_s: Option<f64>,
    /// Stop at the first violation of these criteria.
    stop_at_first_violation: Option<Criteria>,
    /// When it did.
    stopped_at_s: Option<f64>,
}

impl Metrics {
    fn new(mode: CaseMode) -> Metrics {
        Metrics {
            mode,
            from_s: mode.warm_up_s(),
            commands: CommandFrame::default(),
            hover_error_mm: Stat::default(),
            force_n: Stat::default(),
            valves: PerAxis::default(),
            relief: 0,
            end_stops: 0,
            off_mode_s: 0.0,
            measured_s: 0.0,
            last_s: None,
            stop_at_first_violation: None,
            stopped_at_s: None,
        }
    }

    fn judge(self, case: Case, c: &Criteria) -> CaseResult {
        let failed = self.failures(c);
        let hover_max = self.hover_error_mm.max;
        let (fmin, fmax) = self.force_band_n();
        CaseResult {
            case,
            pass: failed.is_empty(),
            failed,
            simulation_error: None,
            hover_error_max_mm: hover_max,
            hover_error_rms_mm: self.hover_error_mm.rms(),
            valve_utilisation: ValveUtilisation {
                slew: self.valves.slew,
                luff: self.valves.luff,
                telescope: self.valves.telescope,
            },
            bumper_force_min_n: fmin,
            bumper_force_max_n: fmax,
            relief_openings: self.relief,
            end_stop_hits: self.end_stops,
            off_mode_s: self.off_mode_s,
            measured_s: self.measured_s,
            error: None,
            stopped_at_s: self.stopped_at_s,
        }
    }

    /// The bumper force's band so far, in N (0 and 0 without a sample).
    fn force_band_n(&self) -> (f64, f64) {
        match self.force_n.samples {
            0 => (0.0, 0.0),
            _ => (self.force_n.min, self.force_n.max),
        }
    }

    /// The criteria failed so far, in the criteria file's order (empty: none). Each only
    /// gets worse with time, so a failure now is a failure at the end.
    fn failures(&self, c: &Criteria) -> Vec<String> {
        let mut failed = Vec::new();
        let hover_max = self.hover_error_mm.max;
        if self.off_mode_s > 0.0 {
            failed.push(format!(
                "mode: {:.2} s outside {}",
                self.off_mode_s,
                self.mode.name()
            ));
        }
        // In bumper mode the radius follows the force, so the hover error is not judged.
        let hover_ok = hover_max < c.hover_error_max_mm; // NaN fails
        if self.mode == CaseMode::Amc && !hover_ok {
            failed.push(format!(
                "hover_error_max_mm: {hover_max:.1} >= {}",
                c.hover_error_max_mm
            ));
        }
        for (axis, u) in self.valves.iter() {
            let ok = *u < c.valve_utilisation_max;
            if !ok {
                failed.push(format!(
                    "valve_utilisation_max: {} {u:.3} >= {}",
                    axis.name(),
                    c.valve_utilisation_max
                ));
            }
        }
        let (fmin, fmax) = self.force_band_n();
        if self.mode == CaseMode::Bumper {
            let (low_ok, high_ok) = (fmin >= c.bumper_force_min_n, fmax <= c.bumper_force_max_n);
            if !low_ok {
                failed.push(format!(
                    "bumper_force_min_n: {fmin:.0} < {}",
                    c.bumper_force_min_n
                ));
            }
            if !high_ok {
                failed.push(format!(
                    "bumper_force_max_n: {fmax:.0} > {}",
                    c.bumper_force_max_n
                ));
            }
        }
        if self.end_stops > c.end_stop_hits_max {
            failed.push(format!(
                "end_stop_hits_max: {} > {}",
                self.end_stops, c.end_stop_hits_max
            ));
        }
        if self.relief > c.relief_openings_max {
            failed.push(format!(
                "relief_openings_max: {} > {}",
                self.relief, c.relief_openings_max
            ));
        }
        failed
    }
}

impl Sink for Metrics {
    fn observe_control(&mut self, commands: &CommandFrame, _events: &[ModeEvent]) -> Result<()> {
        self.commands = *commands;
        Ok(())
    }

    fn observe_alarms(&mut self, alarms: &[Alarm]) -> Result<()> {
        use crate::control::Severity;
        use crate::runtime::plant_alarms::Condition;
        for a in alarms
            .iter()
            .filter(|a| a.time_s >= self.from_s && a.severity != Severity::Info)
        {
            if a.source == Condition::Relief.source() {
                self.relief += 1;
            } else if a.source == Condition::EndStop.source() {
                self.end_stops += 1;
            }
        }
        Ok(())
    }

    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        let dt = out.time_s - self.last_s.unwrap_or(out.time_s);
        self.last_s = Some(out.time_s);
        if out.time_s < self.from_s {
            return Ok(Flow::Continue);
        }
        self.measured_s += dt;
        let mode = self.commands.status.map(|s| s.mode);
        if mode != Some(self.mode.control_mode()) {
            self.off_mode_s += dt;
        }
        if let Some(e) = hover_error_m(out, &self.commands) {
            self.hover_error_mm.add(e * 1e3);
        }
        self.force_n.add(out.contact.load_cell_force_n);
        for (a, v) in self.commands.valves.iter() {
            self.valves[a] = self.valves[a].max(v.abs());
        }
        if let Some(c) = &self.stop_at_first_violation {
            if !self.failures(c).is_empty() {
                self.stopped_at_s = Some(out.time_s);
                return Ok(Flow::Stop);
            }
        }
        Ok(Flow::Continue)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::base::error::{Error, SimulationError};

    #[test]
    fn a_case_that_stops_on_a_simulation_error_fails_and_keeps_the_error_typed() {
        let case = Case {
            mode: CaseMode::Amc,
            hs_m: 2.0,
            tp_s: 8.0,
            heading_deg: 90.0,
            seed: 1,
        };
        let mut r = Metrics::new(CaseMode::Amc).judge(case, &Criteria::embedded());
        let e = SimulationError::NotFinite {
            backend: "multibody",
            time_s: 3.5,
            q: [1e300, 0.0, 0.0],
        };
        r.fail_with(Error::Simulation(e.clone()));
        assert!(!r.pass);
        assert_eq!(r.simulation_error, Some(e.clone()));
        assert!(r.failed[0].starts_with("simulation error: multibody plant state is not finite"));
        assert_eq!(r.error.as_deref(), Some(e.to_string().as_str()));
        // A file error is no simulation error: reported, not typed as one.
        let mut r2 = r.clone();
        r2.simulation_error = None;
        r2.fail_with(Error::Peer {
            peer: "x".into(),
            message: "y".into(),
        });
        assert_eq!(r2.simulation_error, None);
    }
}
