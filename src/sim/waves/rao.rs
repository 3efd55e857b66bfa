//! Vessel response amplitude operators (RAOs) from a WAMIT `.4` file (WAMIT v7 manual,
//! section 4.2): the six motions' complex response to a unit wave amplitude, per wave
//! period and heading.
//!
//! ```text
//! # comment lines start with '#'
//! PER  BETA  I  |xi|  PHASE  Re(xi)  Im(xi)
//! ```
//!
//! - PER: wave period, in s. BETA: heading, in degrees: the direction the waves travel,
//!   measured from +x (the bow) towards +y (port); 180 = head seas.
//! - I: mode 1-6: surge, sway, heave in m per m of amplitude; roll, pitch, yaw in rad per m
//!   (dimensional, ULEN = 1).
//! - Phase: the motion is Re(ξ e^{iωt}) for a wave whose elevation at the reference point
//!   is Re(A e^{iωt}); Re and Im are read, |ξ| and PHASE are checked against them.
//! - Reference point: the file's (the shipped `model/vessel/sov88.4`: the centre of gravity).
//!
//! Between the file's frequencies and headings the RAOs are interpolated linearly in Re and
//! Im. Headings given over 0-180° only are mirrored for 180-360° (a vessel symmetric about
//! its centre plane: sway, roll and yaw change sign).

use nalgebra::Complex;

/// A set of RAOs on a grid of frequencies (ascending) and headings (ascending, degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct Raos {
    /// Wave frequencies, in rad/s, ascending.
    pub omega_rad_s: Vec<f64>,
    /// Headings, in degrees, ascending, within [0, 360).
    pub headings_deg: Vec<f64>,
    /// Per frequency, per heading: the six motions per m of wave amplitude.
    values: Vec<Vec<[Complex<f64>; 6]>>,
    /// The file, for messages.
    pub file: String,
}

/// One line of the file as read.
struct Row {
    line: usize,
    period_s: f64,
    heading_deg: f64,
    mode: usize,
    value: Complex<f64>,
}

fn parse_row(file: &str, line: usize, text: &str) -> Result<Row, String> {
    let fields: Vec<&str> = text.split_whitespace().collect();
    if fields.len() != 7 {
        return Err(format!(
            "{file}:{line}: {} fields, expected 7 (PER BETA I |xi| PHASE Re Im)",
            fields.len()
        ));
    }
    const NAMES: [&str; 7] = ["PER", "BETA", "I", "|xi|", "PHASE", "Re(xi)", "Im(xi)"];
    let mut v = [0.0; 7];
    for (k, f) in fields.iter().enumerate() {
        v[k] = f
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{file}:{line}: {} = {f}: not a finite number", NAMES[k]))?;
    }
    if v[0] <= 0.0 {
        return Err(format!("{file}:{line}: PER = {}: must be positive", v[0]));
    }
    if !(0.0..360.0).contains(&v[1]) {
        return Err(format!(
            "{file}:{line}: BETA = {}: must be within [0, 360)",
            v[1]
        ));
    }
    let mode = v[2] as usize;
    if v[2] != mode as f64 || !(1..=6).contains(&mode) {
        return Err(format!("{file}:{line}: I = {}: must be a mode 1-6", v[2]));
    }
    let value = Complex::new(v[5], v[6]);
    // |xi| and PHASE must agree with Re and Im (to the file's printed precision).
    let (modulus, phase) = (value.norm(), value.arg().to_degrees());
    let dphase = ((phase - v[4] + 540.0).rem_euclid(360.0) - 180.0).abs();
    if (modulus - v[3]).abs() > 1e-4 * v[3].max(1e-9) + 1e-12
        || (v[3] > 1e-6 * modulus.max(1e-300) && modulus > 1e-9 && dphase > 0.01)
    {
        return Err(format!(
            "{file}:{line}: |xi| = {}, PHASE = {} do not agree with Re = {}, Im = {}",
            v[3], v[4], v[5], v[6]
        ));
    }
    Ok(Row {
        line,
        period_s: v[0],
        heading_deg: v[1],
        mode,
        value,
    })
}

impl Raos {
    /// Reads a WAMIT `.4` text; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Raos, String> {
        let mut rows = Vec::new();
        for (k, l) in text.lines().enumerate() {
            let t = l.trim();
            if t.is_empty() || t.starts_with('#') {
                continue;
            }
            rows.push(parse_row(file, k + 1, t)?);
        }
        let mut periods: Vec<f64> = rows.iter().map(|r| r.period_s).collect();
        let mut headings: Vec<f64> = rows.iter().map(|r| r.heading_deg).collect();
        for v in [&mut periods, &mut headings] {
            v.sort_by(f64::total_cmp);
            v.dedup();
        }
        if periods.len() < 2 || headings.is_empty() {
            return Err(format!(
                "{file}: {} periods and {} headings: at least two periods and one heading",
                periods.len(),
                headings.len()
            ));
        }
        let (np, nh) = (periods.len(), headings.len());
        let mut grid: Vec<Vec<[Option<Complex<f64>>; 6]>> = vec![vec![[None; 6]; nh]; np];
        for r in &rows {
            let i = periods.partition_point(|p| *p < r.period_s);
            let j = headings.partition_point(|h| *h < r.heading_deg);
            let cell = &mut grid[i][j][r.mode - 1];
            if cell.is_some() {
                return Err(format!(
                    "{file}:{}: PER {} BETA {} I {} is given twice",
                    r.line, r.period_s, r.heading_deg, r.mode
                ));
            }
            *cell = Some(r.value);
        }
        // Ascending frequency = descending period.
        let mut values = Vec::with_capacity(np);
        for i in (0..np).rev() {
            let mut row = Vec::with_capacity(nh);
            for j in 0..nh {
                let mut six = [Complex::new(0.0, 0.0); 6];
                for (m, v) in six.iter_mut().enumerate() {
                    *v = grid[i][j][m].ok_or_else(|| {
                        format!(
                            "{file}: no mode {} at PER {} s, BETA {} deg: every period needs every heading and mode",
                            m + 1,
                            periods[i],
                            headings[j]
                        )
                    })?;
                }
                row.push(six);
            }
            values.push(row);
        }
        Ok(Raos {
            omega_rad_s: periods
                .iter()
                .rev()
                .map(|p| std::f64::consts::TAU / p)
                .collect(),
            headings_deg: headings,
            values,
            file: file.to_string(),
        })
    }

    /// Reads a file.
    pub fn load(path: &std::path::Path) -> Result<Raos, String> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| format!("{file}: {e}"))?;
        Self::parse(&file, &text)
    }

    /// The frequency range, in rad/s.
    pub fn omega_range_rad_s(&self) -> (f64, f64) {
        (
            self.omega_rad_s[0],
            *self.omega_rad_s.last().expect("two or more"),
        )
    }

    /// The six RAOs at `omega_rad_s` (within the file's range) and `heading_deg` (any).
    pub fn at(&self, omega_rad_s: f64, heading_deg: f64) -> Result<[Complex<f64>; 6], String> {
        let (lo, hi) = self.omega_range_rad_s();
        if !(omega_rad_s >= lo && omega_rad_s <= hi) {
            return Err(format!(
                "{}: omega = {omega_rad_s} rad/s is outside its frequencies [{lo}, {hi}] rad/s",
                self.file
            ));
        }
        let mut beta = heading_deg.rem_euclid(360.0);
        let (h0, h1) = (self.headings_deg[0], *self.headings_deg.last().unwrap());
        // Mirror about the centre plane when the file covers one side only.
        let mirrored = beta > h1 && h1 <= 180.0 && 360.0 - beta >= h0;
        if mirrored {
            beta = 360.0 - beta;
        }
        if !(h0..=h1).contains(&beta) {
            return Err(format!(
                "{}: heading {heading_deg} deg is outside its headings [{h0}, {h1}] deg",
                self.file
            ));
        }
        let bracket = |xs: &[f64], x: f64| {
            let k = xs
                .partition_point(|v| *v <= x)
                .clamp(1, xs.len().max(2) - 1);
            if xs.len() == 1 {
                return (0, 0, 0.0);
            }
            let (a, b) = (xs[k - 1], xs[k]);
            (k - 1, k, ((x - a) / (b - a)).clamp(0.0, 1.0))
        };
        let (i0, i1, s) = bracket(&self.omega_rad_s, omega_rad_s);
        let (j0, j1, u) = bracket(&self.headings_deg, beta);
        let v = &self.values;
        let mut out = [Complex::new(0.0, 0.0); 6];
        for (m, o) in out.iter_mut().enumerate() {
            let f = |i: usize, j: usize| v[i][j][m];
            *o = (f(i0, j0) * (1.0 - s) + f(i1, j0) * s) * (1.0 - u)
                + (f(i0, j1) * (1.0 - s) + f(i1, j1) * s) * u;
            if mirrored && matches!(m, 1 | 3 | 5) {
                *o = -*o;
            }
        }
        Ok(out)
    }
}

/// The built-in service operation vessel (85 × 19 × 6 m box hull, Capytaine 3.0;
/// `model/vessel/make_raos.py`).
pub const BUILT_IN: &str = include_str!("../../../model/vessel/sov88.4");
/// Its name in messages.
pub const BUILT_IN_FILE: &str = "model/vessel/sov88.4";

impl Raos {
    /// The built-in vessel's RAOs.
    pub fn built_in() -> Raos {
        Raos::parse(BUILT_IN_FILE, BUILT_IN).expect("the shipped RAOs are valid")
    }
}
