//! The vessel's prescribed 6-DOF motion: position, attitude, and their first and second
//! derivatives, from a static heel and trim, sums of sinusoids (eq. 4.1, 4.2, appendix C.3)
//! or a CSV time series.
//!
//! Axes (fig. 2.3, with z up as the gangway frame): surge along x (forward), sway along y
//! (port), heave along z (up); roll, pitch and yaw are the zyx Euler angles, so the attitude
//! (world ← vessel) is R = Rz(yaw)·Ry(pitch)·Rx(roll). Positive roll (heel) puts starboard
//! down, positive pitch (trim) the bow down.

use std::path::Path;

use nalgebra::{Rotation3, UnitQuaternion, Vector3};

use crate::base::error::{Error, Result};
use crate::params::SeaState;
use crate::sim::motion_feed::MotionFeed;
use crate::sim::motion_inputs::MotionInputs;

pub use crate::sim::motion6::Motion6;

/// Where the vessel is and how it moves, at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VesselState {
    /// Position of the vessel origin in the world frame, in m.
    pub position_m: Vector3<f64>,
    /// Attitude, world ← vessel.
    pub attitude: UnitQuaternion<f64>,
    /// Velocity of the vessel origin in the world frame, in m/s.
    pub velocity_m_s: Vector3<f64>,
    /// Acceleration of the vessel origin in the world frame, in m/s².
    pub acceleration_m_s2: Vector3<f64>,
    /// Angular velocity in the vessel frame, in rad/s.
    pub angular_velocity_rad_s: Vector3<f64>,
    /// Angular acceleration in the vessel frame, in rad/s².
    pub angular_acceleration_rad_s2: Vector3<f64>,
    /// Surge, sway, heave (m) and roll, pitch, yaw (rad).
    pub dofs: [f64; 6],
}

impl VesselState {
    /// Builds the state from the six degrees of freedom and their derivatives.
    pub fn from_motion(m: &Motion6) -> VesselState {
        let [x, y, z, phi, theta, psi] = m.value;
        let [_, _, _, dphi, dtheta, dpsi] = m.rate;
        let [_, _, _, ddphi, ddtheta, ddpsi] = m.acceleration;
        let (sf, cf) = phi.sin_cos();
        let (st, ct) = theta.sin_cos();
        // Body rates from zyx Euler rates (Fossen, eq. 2.41 inverted).
        let w = Vector3::new(
            dphi - dpsi * st,
            dtheta * cf + dpsi * ct * sf,
            -dtheta * sf + dpsi * ct * cf,
        );
        let dw = Vector3::new(
            ddphi - ddpsi * st - dpsi * dtheta * ct,
            ddtheta * cf - dtheta * dphi * sf + ddpsi * ct * sf - dpsi * dtheta * st * sf
                + dpsi * dphi * ct * cf,
            -ddtheta * sf - dtheta * dphi * cf + ddpsi * ct * cf
                - dpsi * dtheta * st * cf
                - dpsi * dphi * ct * sf,
        );
        VesselState {
            position_m: Vector3::new(x, y, z),
            attitude: UnitQuaternion::from_rotation_matrix(&Rotation3::from_euler_angles(
                phi, theta, psi,
            )),
            velocity_m_s: Vector3::new(m.rate[0], m.rate[1], m.rate[2]),
            acceleration_m_s2: Vector3::new(
                m.acceleration[0],
                m.acceleration[1],
                m.acceleration[2],
            ),
            angular_velocity_rad_s: w,
            angular_acceleration_rad_s2: dw,
            dofs: m.value,
        }
    }

    /// Gravity in the vessel frame, in m/s².
    pub fn gravity_in_vessel(&self, g_m_s2: f64) -> Vector3<f64> {
        self.attitude.inverse() * Vector3::new(0.0, 0.0, -g_m_s2)
    }

    /// Acceleration of the vessel origin in the vessel frame, in m/s².
    pub fn acceleration_in_vessel(&self) -> Vector3<f64> {
        self.attitude.inverse() * self.acceleration_m_s2
    }
}

/// One sinusoid a·sin(ωt + φ) on one degree of freedom (SI: m or rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sinusoid {
    pub dof: usize,
    pub amplitude: f64,
    pub frequency_rad_s: f64,
    pub phase_rad: f64,
}

/// A time series of the six degrees of freedom, interpolated by cubic Hermite splines with
/// Catmull-Rom tangents (continuous velocity).
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    pub times_s: Vec<f64>,
    /// Samples: surge, sway, heave (m), roll, pitch, yaw (rad).
    pub samples: Vec<[f64; 6]>,
}

/// What moves the vessel.
#[derive(Debug, Clone, PartialEq)]
pub enum MotionSource {
    /// Constant offsets (heel, trim, …) plus sinusoids.
    Sinusoids {
        offset: [f64; 6],
        waves: Vec<Sinusoid>,
    },
    /// A recorded or generated time series; held at its ends.
    TimeSeries(TimeSeries),
    /// Sinusoids on top of a heel that changes at a constant rate (a heel sweep).
    HeelRamp {
        offset: [f64; 6],
        waves: Vec<Sinusoid>,
        heel_rate_rad_s: f64,
    },
    /// An irregular sea through the vessel's RAOs: each wave component moves all six
    /// degrees of freedom ([`MotionSource::irregular`]).
    Irregular {
        offset: [f64; 6],
        components: Vec<Response>,
    },
    /// Sent from outside, once per exchange: a PLC over ADS that owns the waves, as the
    /// spec's did ([`MotionFeed`]).
    Fed(MotionFeed),
    /// Set from outside at each communication point: an FMU's inputs ([`MotionInputs`]).
    Inputs(MotionInputs),
}

/// One wave component's motion of the six degrees of freedom:
/// x_i(t) = Re(amplitude_i e^{i(ωt + φ)}) (m or rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    pub omega_rad_s: f64,
    pub phase_rad: f64,
    pub amplitude: [nalgebra::Complex<f64>; 6],
}

impl Response {
    /// Its angle ωt + φ at `t_s`, in rad.
    pub fn angle_rad(&self, t_s: f64) -> f64 {
        self.omega_rad_s * t_s + self.phase_rad
    }

    /// Adds its motion at the angle whose sine and cosine are `s`, `c` to `m`:
    /// Re(A e^{iθ}) = A_re cos θ − A_im sin θ, its rate ω Re(i A e^{iθ}), its acceleration
    /// −ω² Re(A e^{iθ}).
    #[inline]
    pub fn add_to(&self, m: &mut Motion6, s: f64, c: f64) {
        let om = self.omega_rad_s;
        for (i, a) in self.amplitude.iter().enumerate() {
            let x = a.re * c - a.im * s;
            m.value[i] += x;
            m.rate[i] -= om * (a.re * s + a.im * c);
            m.acceleration[i] -= om * om * x;
        }
    }
}

/// Degree-of-freedom indices.
pub const SURGE: usize = 0;
pub const SWAY: usize = 1;
pub const HEAVE: usize = 2;
pub const ROLL: usize = 3;
pub const PITCH: usize = 4;
pub const YAW: usize = 5;

impl MotionSource {
    /// A vessel at rest with a heel (roll) and trim (pitch), in rad.
    pub fn fixed(heel_rad: f64, trim_rad: f64) -> MotionSource {
        let mut offset = [0.0; 6];
        offset[ROLL] = heel_rad;
        offset[PITCH] = trim_rad;
        MotionSource::Sinusoids {
            offset,
            waves: vec![],
        }
    }

    /// A sea state from the parameters, on top of a heel and trim (rad).
    pub fn sea_state(sea: &SeaState, heel_rad: f64, trim_rad: f64) -> MotionSource {
        let MotionSource::Sinusoids { offset, .. } = Self::fixed(heel_rad, trim_rad) else {
            unreachable!()
        };
        let mut waves = vec![];
        for (dof, (key, list)) in sea.dofs().iter().enumerate() {
            let scale = if key.ends_with("_deg") {
                std::f64::consts::PI / 180.0
            } else {
                1.0
            };
            waves.extend(list.iter().map(|w| Sinusoid {
                dof,
                amplitude: w.amplitude * scale,
                frequency_rad_s: w.frequency_rad_s,
                phase_rad: w.phase_rad,
            }));
        }
        MotionSource::Sinusoids { offset, waves }
    }

    /// Reads `time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg` (a header line, then
    /// rows with increasing times).
    pub fn from_csv(path: &Path) -> Result<MotionSource> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            file: file.clone(),
            source,
        })?;
        Self::parse_csv(&file, &text)
    }

    pub fn parse_csv(file: &str, text: &str) -> Result<MotionSource> {
        const HEADER: [&str; 7] = [
            "time_s",
            "surge_m",
            "sway_m",
            "heave_m",
            "roll_deg",
            "pitch_deg",
            "yaw_deg",
        ];
        let syntax = |line: usize, message: String| Error::Syntax {
            file: file.to_string(),
            line,
            message,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or_else(|| syntax(1, "empty file".into()))?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        if names != HEADER {
            return Err(syntax(1, format!("header must be {}", HEADER.join(","))));
        }
        let mut series = TimeSeries {
            times_s: vec![],
            samples: vec![],
        };
        for (i, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != 7 {
                return Err(syntax(
                    i + 1,
                    format!("expected 7 fields, found {}", cells.len()),
                ));
            }
            let mut row = [0.0; 7];
            for (k, cell) in cells.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| {
                    syntax(i + 1, format!("{} = {cell:?} is not a number", HEADER[k]))
                })?;
                // A vessel's motion: within 100 m of its mean position and 45° of level
                // (the yaw 180°), over at most a day; beyond, a typo.
                let limit = match k {
                    0 => 86_400.0,
                    1..=3 => 100.0,
                    6 => 180.0,
                    _ => 45.0,
                };
                if !(v.is_finite() && v.abs() <= limit) {
                    return Err(syntax(
                        i + 1,
                        format!(
                            "{} = {}: must be a finite number within ±{limit}",
                            HEADER[k],
                            hydraulics::shown(v)
                        ),
                    ));
                }
                row[k] = if k >= 4 { v.to_radians() } else { v };
            }
            if let Some(&last) = series.times_s.last() {
                if row[0] <= last {
                    return Err(syntax(
                        i + 1,
                        format!("time_s = {} does not increase", row[0]),
                    ));
                }
            }
            series.times_s.push(row[0]);
            series
                .samples
                .push([row[1], row[2], row[3], row[4], row[5], row[6]]);
        }
        if series.times_s.len() < 2 {
            return Err(syntax(1, "needs at least two rows".into()));
        }
        Ok(MotionSource::TimeSeries(series))
    }

    /// The six degrees of freedom and their derivatives at time `t_s`.
    pub fn sample(&self, t_s: f64) -> Motion6 {
        match self {
            MotionSource::Sinusoids { offset, waves } => {
                let mut m = Motion6 {
                    value: *offset,
                    ..Motion6::default()
                };
                for w in waves {
                    let (s, c) = (w.frequency_rad_s * t_s + w.phase_rad).sin_cos();
                    let om = w.frequency_rad_s;
                    m.value[w.dof] += w.amplitude * s;
                    m.rate[w.dof] += w.amplitude * om * c;
                    m.acceleration[w.dof] -= w.amplitude * om * om * s;
                }
                m
            }
            MotionSource::TimeSeries(ts) => ts.sample(t_s),
            MotionSource::Fed(feed) => feed.motion(t_s),
            MotionSource::Inputs(inputs) => inputs.sample(t_s),
            MotionSource::Irregular { offset, components } => {
                let mut m = Motion6 {
                    value: *offset,
                    ..Motion6::default()
                };
                // One sine and cosine per component for all six degrees of freedom.
                for r in components {
                    let (s, c) = r.angle_rad(t_s).sin_cos();
                    r.add_to(&mut m, s, c);
                }
                m
            }
            MotionSource::HeelRamp {
                offset,
                waves,
                heel_rate_rad_s,
            } => {
                let mut m = MotionSource::Sinusoids {
                    offset: *offset,
                    waves: waves.clone(),
                }
                .sample(t_s);
                m.value[ROLL] += heel_rate_rad_s * t_s;
                m.rate[ROLL] += heel_rate_rad_s;
                m
            }
        }
    }

    pub fn state(&self, t_s: f64) -> VesselState {
        VesselState::from_motion(&self.sample(t_s))
    }

    /// An irregular sea: each component η_k = a_k cos(ω_k t + φ_k) of `record`, from
    /// `heading_deg` (the direction the waves travel, from the bow towards port) plus its
    /// own direction's offset (a spread sea), moves
    /// the vessel by its RAOs: x_i = Re(a_k RAO_i(ω_k, β) e^{i(ω_k t + φ_k)}), about a
    /// static heel and trim. The RAOs' reference point is the vessel frame's origin.
    ///
    /// Components above the RAOs' highest frequency are dropped (waves too short to move
    /// the hull); below its lowest they take its lowest frequency's RAOs (the long-wave
    /// limit, where the vessel follows the surface). The peak must lie within the RAOs'
    /// frequencies.
    pub fn irregular(
        record: &crate::sim::waves::WaveRecord,
        raos: &crate::sim::waves::Raos,
        peak_rad_s: f64,
        heading_deg: f64,
        heel_rad: f64,
        trim_rad: f64,
    ) -> std::result::Result<MotionSource, String> {
        let (lo, hi) = raos.omega_range_rad_s();
        if !(lo..=hi).contains(&peak_rad_s) {
            return Err(format!(
                "the peak {peak_rad_s:.3} rad/s (Tp {:.2} s) is outside the RAOs' frequencies [{lo:.3}, {hi:.3}] rad/s of {}",
                std::f64::consts::TAU / peak_rad_s,
                raos.file
            ));
        }
        let mut components = Vec::with_capacity(record.components.len());
        for c in &record.components {
            if c.omega_rad_s > hi {
                continue;
            }
            let rao = raos.at(
                c.omega_rad_s.max(lo),
                heading_deg + c.direction_rad.to_degrees(),
            )?;
            components.push(Response {
                omega_rad_s: c.omega_rad_s,
                phase_rad: c.phase_rad,
                amplitude: rao.map(|r| r * c.amplitude_m),
            });
        }
        let MotionSource::Sinusoids { offset, .. } = Self::fixed(heel_rad, trim_rad) else {
            unreachable!()
        };
        Ok(MotionSource::Irregular { offset, components })
    }
}

impl TimeSeries {
    fn tangent(&self, i: usize, dof: usize) -> f64 {
        let n = self.times_s.len();
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        (self.samples[b][dof] - self.samples[a][dof]) / (self.times_s[b] - self.times_s[a])
    }

    fn sample(&self, t: f64) -> Motion6 {
        let n = self.times_s.len();
        if t <= self.times_s[0] || t >= self.times_s[n - 1] {
            let i = if t <= self.times_s[0] { 0 } else { n - 1 };
            return Motion6 {
                value: self.samples[i],
                ..Motion6::default()
            };
        }
        let i = self.times_s.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (self.times_s[i], self.times_s[i + 1]);
        let h = t1 - t0;
        let s = (t - t0) / h;
        let mut m = Motion6::default();
        for dof in 0..6 {
            let (p0, p1) = (self.samples[i][dof], self.samples[i + 1][dof]);
            let (m0, m1) = (self.tangent(i, dof) * h, self.tangent(i + 1, dof) * h);
            let (s2, s3) = (s * s, s * s * s);
            m.value[dof] = (2.0 * s3 - 3.0 * s2 + 1.0) * p0
                + (s3 - 2.0 * s2 + s) * m0
                + (-2.0 * s3 + 3.0 * s2) * p1
                + (s3 - s2) * m1;
            m.rate[dof] = ((6.0 * s2 - 6.0 * s) * p0
                + (3.0 * s2 - 4.0 * s + 1.0) * m0
                + (-6.0 * s2 + 6.0 * s) * p1
                + (3.0 * s2 - 2.0 * s) * m1)
                / h;
            m.acceleration[dof] = ((12.0 * s - 6.0) * p0
                + (6.0 * s - 4.0) * m0
                + (-12.0 * s + 6.0) * p1
                + (6.0 * s - 2.0) * m1)
                / (h * h);
        }
        m
    }
}
