//! Second-order spool dynamics of the directional valve (eq. 2.52):
//! G(s) = ω²/(s² + 2ξωs + ω²), ω = 2π·bandwidth.
//!
//! Integrated exactly for a command held over the step: x_{n+1} = x* + Φ(x_n − x*) with
//! Φ = e^{A·dt}, so the spool is right at any step size. The spool stops at ±1.

crate::parameters! {
    /// Spool dynamics and lap of every 4/3 directional valve (eq. 2.52-2.56):
    /// `[directional_valve]`.
    pub struct ValveDynamics {
        /// Bandwidth ω_bw / 2π, in Hz.
        bandwidth_hz = "bandwidth_hz" in Si, Within(0.1, 1000.0);
        /// Damping ratio ξ.
        damping_ratio = "damping_ratio" in Si, Within(0.05, 10.0);
        /// Overlap of P-A, P-B and underlap of A-T, B-T, as a fraction of the stroke;
        /// at 0.5 a centred spool would open nothing and a full stroke half.
        lap = "lap" in Si, Below(0.5);
    }
}

/// Spool position and velocity, normalised to the stroke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spool {
    /// Natural frequency ω, in rad/s.
    pub omega_rad_s: f64,
    /// Damping ratio ξ.
    pub damping_ratio: f64,
    /// Position in [−1, 1].
    pub position: f64,
    /// Velocity, in stroke/s.
    pub velocity: f64,
    phi: [[f64; 2]; 2],
    phi_dt: f64,
}

impl Spool {
    /// A centred spool (the bandwidth and damping checked by [`ValveDynamics`]).
    pub fn new(bandwidth_hz: f64, damping_ratio: f64) -> Spool {
        debug_assert!(bandwidth_hz > 0.0 && damping_ratio > 0.0);
        Spool {
            omega_rad_s: 2.0 * std::f64::consts::PI * bandwidth_hz,
            damping_ratio,
            position: 0.0,
            velocity: 0.0,
            phi: [[1.0, 0.0], [0.0, 1.0]],
            phi_dt: 0.0,
        }
    }

    /// e^{A·dt} for A = [[0, 1], [−ω², −2ξω]], in closed form for any ξ.
    fn transition(&self, dt: f64) -> [[f64; 2]; 2] {
        let (w, z) = (self.omega_rad_s, self.damping_ratio);
        let s = -z * w; // half the trace
        let q2 = s * s - w * w; // discriminant
                                // e^{At} = e^{st} [c(t) I + g(t) (A − sI)], with c = cosh(qt), g = sinh(qt)/q
        let (c, g) = if q2 > 1e-12 * w * w {
            let q = q2.sqrt();
            ((q * dt).cosh(), (q * dt).sinh() / q)
        } else if q2 < -1e-12 * w * w {
            let q = (-q2).sqrt();
            ((q * dt).cos(), (q * dt).sin() / q)
        } else {
            (1.0, dt)
        };
        let e = (s * dt).exp();
        [
            [e * (c - g * s), e * g],
            [e * g * (-w * w), e * (c + g * (-2.0 * z * w - s))],
        ]
    }

    /// The step the transition matrix was last made for, in s.
    pub(crate) fn transition_step_s(&self) -> f64 {
        self.phi_dt
    }

    /// Advances the spool by `dt` with the command `command` (clamped to [−1, 1]) held.
    #[inline]
    pub fn advance(&mut self, command: f64, dt: f64) {
        if dt != self.phi_dt {
            self.phi = self.transition(dt);
            self.phi_dt = dt;
        }
        let u = command.clamp(-1.0, 1.0);
        let (dx, dv) = (self.position - u, self.velocity);
        // Arrived: snap onto the target. The decay would otherwise run into subnormal
        // floats, which cost a hundred times more per operation.
        if dx.abs() < 1e-12 && (dv * self.omega_rad_s.recip()).abs() < 1e-12 {
            self.position = u;
            self.velocity = 0.0;
            return;
        }
        let p = &self.phi;
        self.position = u + p[0][0] * dx + p[0][1] * dv;
        self.velocity = p[1][0] * dx + p[1][1] * dv;
        if self.position.abs() > 1.0 {
            self.position = self.position.clamp(-1.0, 1.0);
            self.velocity = 0.0;
        }
    }
}
