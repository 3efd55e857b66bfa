//! The hydraulic power unit that feeds every circuit: the pump's supply at its rated
//! pressure (appendix C.4, `hpuPressure`), and its trip.
//!
//! A tripped unit's supply line bleeds to tank: its compliance C through a laminar
//! conductance G, C dp/dt = −G (p − p_t), τ = C/G, stepped by implicit Euler (so p decays
//! as exp(−t/τ) to within h/τ). A restarted unit is back at its rated pressure at once.
//!
//! Its outlet check valve: a unit that delivers its rated pressure is an ideal source (its
//! line's accumulator and relief take what flows back); one below its rating (tripped,
//! bleeding) has stopped, and lets nothing flow back into it from the circuits.

use crate::fluid::FluidParams;

/// The power unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerUnit {
    rated_pa: f64,
    tank_pa: f64,
    supply_pa: f64,
    /// Tripped: the supply line's time constant to tank, in s.
    trip_time_constant_s: Option<f64>,
    /// The supply changed since the last step (a restart).
    changed: bool,
}

/// The unit's outlet, as a circuit sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outlet {
    /// The supply pressure, in Pa.
    pub pressure_pa: f64,
    /// The outlet check valve lets nothing back into the unit.
    pub check_closed: bool,
}

/// One step of `h_s` of a tripped unit's supply line bleeding to tank with time constant
/// `tau_s` (implicit Euler), in Pa.
pub fn bleed_supply_pa(p_pa: f64, p_t_pa: f64, tau_s: f64, h_s: f64) -> f64 {
    p_t_pa + (p_pa - p_t_pa) / (1.0 + h_s / tau_s)
}

impl PowerUnit {
    /// Running at `[fluid]`'s supply pressure.
    pub fn new(fluid: &FluidParams) -> PowerUnit {
        PowerUnit::with_pressures(fluid.supply_pressure_pa, fluid.tank_pressure_pa)
    }

    /// Running at `rated_pa`, bleeding to `tank_pa` when tripped.
    pub fn with_pressures(rated_pa: f64, tank_pa: f64) -> PowerUnit {
        PowerUnit {
            rated_pa,
            tank_pa,
            supply_pa: rated_pa,
            trip_time_constant_s: None,
            changed: false,
        }
    }

    /// The rated supply pressure, in Pa.
    pub fn rated_pressure_pa(&self) -> f64 {
        self.rated_pa
    }

    /// The supply pressure now, in Pa.
    pub fn supply_pressure_pa(&self) -> f64 {
        self.supply_pa
    }

    /// What the circuits are fed now: the supply pressure, and whether the outlet check
    /// valve is closed to flow back into the unit.
    pub fn outlet(&self) -> Outlet {
        Outlet {
            pressure_pa: self.supply_pa,
            check_closed: self.supply_pa < self.rated_pa,
        }
    }

    pub fn is_tripped(&self) -> bool {
        self.trip_time_constant_s.is_some()
    }

    /// Trips the unit, its supply line bleeding with time constant `Some(τ)` in s, or
    /// restarts it (`None`: back at the rated pressure).
    pub fn set_tripped(&mut self, time_constant_s: Option<f64>) {
        if time_constant_s.is_none() && self.trip_time_constant_s.is_some() {
            self.supply_pa = self.rated_pa;
            self.changed = true;
        }
        self.trip_time_constant_s = time_constant_s;
    }

    /// One step of `h_s`: a tripped unit's supply bleeds. Whether the supply changed (the
    /// circuits then take the new one).
    pub fn step(&mut self, h_s: f64) -> bool {
        if let Some(tau) = self.trip_time_constant_s {
            self.supply_pa = bleed_supply_pa(self.supply_pa, self.tank_pa, tau, h_s);
            self.changed = true;
        }
        std::mem::take(&mut self.changed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the continuous solution p_t + (p_0 − p_t) exp(−t/τ): implicit Euler's
    /// (1 + h/τ)^−n is within n (h/τ)²/2 of exp(−n h/τ) relative to p_0 − p_t.
    #[test]
    fn a_tripped_unit_bleeds_as_its_time_constant_says_and_a_restart_is_at_its_rating() {
        let (rated, tank, tau, h) = (250e5, 1e5, 1.0, 5e-4);
        let mut unit = PowerUnit::with_pressures(rated, tank);
        assert!(!unit.step(h), "a running unit's supply does not change");
        assert!(
            !unit.outlet().check_closed,
            "a running unit takes flow back"
        );
        unit.set_tripped(Some(tau));
        let n = 2000; // 1 s
        for _ in 0..n {
            assert!(unit.step(h));
        }
        let exact = tank + (rated - tank) * (-(n as f64) * h / tau).exp();
        let bound = n as f64 * (h / tau).powi(2) / 2.0 * (rated - tank);
        let p = unit.supply_pressure_pa();
        assert!((p - exact).abs() <= bound, "{p} against {exact} ± {bound}");
        assert!(p > tank && p < rated);
        assert!(
            unit.outlet().check_closed,
            "a tripped unit lets nothing back in"
        );
        unit.set_tripped(None);
        assert!(unit.step(h), "the circuits take the restored supply");
        assert_eq!(unit.supply_pressure_pa(), rated);
        assert!(!unit.step(h));
    }
}
