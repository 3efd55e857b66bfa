//! The PLC's signal processing (section 2.3): first-order low- and high-pass filters
//! (eq. 2.83-2.85) and the differentiator for uncertain sample times (section 2.3.2).

/// First-order low-pass, y_k = β x_k + (1 − β) y_{k−1}, β = dt/(τ + dt) (eq. 2.83-2.84).
/// The first sample sets the state, so that a filter switched on under a steady signal
/// starts settled (the spec leaves y_0 open; 0 would make a pressure filter jump by the
/// whole load pressure).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowPass {
    pub time_constant_s: f64,
    y: Option<f64>,
}

impl LowPass {
    pub fn new(time_constant_s: f64) -> LowPass {
        LowPass {
            time_constant_s,
            y: None,
        }
    }

    /// The output after input `x`, `dt_s` after the last.
    pub fn step(&mut self, x: f64, dt_s: f64) -> f64 {
        let y = match self.y {
            None => x,
            Some(prev) => {
                let beta = dt_s / (self.time_constant_s + dt_s);
                beta * x + (1.0 - beta) * prev
            }
        };
        self.y = Some(y);
        y
    }

    pub fn output(&self) -> f64 {
        self.y.unwrap_or(0.0)
    }
}

/// First-order high-pass, the input less its low-pass (eq. 2.85).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HighPass {
    low: LowPass,
}

impl HighPass {
    pub fn new(time_constant_s: f64) -> HighPass {
        HighPass {
            low: LowPass::new(time_constant_s),
        }
    }

    pub fn step(&mut self, x: f64, dt_s: f64) -> f64 {
        x - self.low.step(x, dt_s)
    }
}

/// A lead, (1 + s a T)/(1 + s T) = a + (1 − a)/(1 + s T): the input times a, less a − 1
/// times its low-pass (backward Euler, as [`LowPass`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lead {
    ratio: f64,
    low: LowPass,
}

impl Lead {
    /// Its largest phase advance, asin((a − 1)/(a + 1)), at `frequency_hz` = 1/(2π T √a).
    pub fn new(ratio: f64, frequency_hz: f64) -> Lead {
        let t = 1.0 / (std::f64::consts::TAU * frequency_hz * ratio.sqrt());
        Lead {
            ratio,
            low: LowPass::new(t),
        }
    }

    pub fn step(&mut self, x: f64, dt_s: f64) -> f64 {
        self.ratio * x + (1.0 - self.ratio) * self.low.step(x, dt_s)
    }
}

/// The differentiator for uncertain sample times (section 2.3.2): a new derivative only
/// when the input changes, over the time since it last changed; held otherwise, and zero
/// once the input has not changed for `timeout_s` (the link has stopped).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Differentiator {
    pub timeout_s: f64,
    last: Option<(f64, f64)>,
    derivative: f64,
}

impl Differentiator {
    pub fn new(timeout_s: f64) -> Differentiator {
        Differentiator {
            timeout_s,
            last: None,
            derivative: 0.0,
        }
    }

    /// The derivative estimate after reading `input` at time `t_s`.
    pub fn update(&mut self, input: f64, t_s: f64) -> f64 {
        match self.last {
            None => self.last = Some((input, t_s)),
            Some((previous, since)) => {
                // Exact comparison on purpose: the value is held until a new one arrives.
                #[allow(clippy::float_cmp)]
                if input != previous {
                    let dt = t_s - since;
                    if dt > 0.0 {
                        self.derivative = (input - previous) / dt;
                    }
                    self.last = Some((input, t_s));
                } else if t_s - since > self.timeout_s {
                    self.derivative = 0.0;
                }
            }
        }
        self.derivative
    }

    pub fn derivative(&self) -> f64 {
        self.derivative
    }
}

/// The vessel's rates from the motion reference unit's positions and angles alone, as the
/// spec's PLC had to take them over ADS (section 2.3.2): each of the six differentiated by
/// the [`Differentiator`], the Euler angles' rates (roll φ, pitch θ, yaw ψ, applied in that
/// order) turned into the body rates the MRU itself would report,
/// ω = (φ̇ − ψ̇ sin θ, θ̇ cos φ + ψ̇ cos θ sin φ, ψ̇ cos θ cos φ − θ̇ sin φ).
/// Each derivative then passes a first-order low-pass (fig. 4.4 shows the spec's with
/// 0.01 s), unless its time constant is zero.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MruDifferentiator {
    d: [Differentiator; 6],
    filter: Option<[LowPass; 6]>,
    last_s: Option<f64>,
}

impl MruDifferentiator {
    pub fn new(timeout_s: f64, filter_s: f64) -> MruDifferentiator {
        MruDifferentiator {
            d: [Differentiator::new(timeout_s); 6],
            filter: (filter_s > 0.0).then(|| [LowPass::new(filter_s); 6]),
            last_s: None,
        }
    }

    /// The rates (surge, sway, heave in m/s; body rates about x, y, z in rad/s) after
    /// reading `pose` (m, m, m, rad, rad, rad) at time `t_s`.
    pub fn rates(&mut self, pose: &[f64; 6], t_s: f64) -> [f64; 6] {
        let dt = t_s - self.last_s.unwrap_or(t_s);
        self.last_s = Some(t_s);
        let mut dot = [0.0; 6];
        for (k, (d, x)) in self.d.iter_mut().zip(pose).enumerate() {
            dot[k] = d.update(*x, t_s);
            if let Some(f) = &mut self.filter {
                dot[k] = f[k].step(dot[k], dt);
            }
        }
        let (sf, cf) = pose[3].sin_cos();
        let (st, ct) = pose[4].sin_cos();
        let [phi, theta, psi] = [dot[3], dot[4], dot[5]];
        [
            dot[0],
            dot[1],
            dot[2],
            phi - psi * st,
            theta * cf + psi * ct * sf,
            psi * ct * cf - theta * sf,
        ]
    }
}
