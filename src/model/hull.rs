//! The vessel's hull form (`model/vessel/sov88.toml`): the sections its RAOs were solved
//! for (`model/vessel/make_raos.py`), read here for the hull's outline in the vessel frame
//! (a layout's clearances, the recording) and the hydrostatics' hand check.
//!
//! A section at x is a flat bottom at the keel's depth t(x), a bilge of radius
//! r = min(R, b, t) and a vertical side up to the deck, of half-breadth b(x):
//! - b = B/2 along the parallel midbody; forward of the fore shoulder
//!   b = B/2 (1 − s²), s from 0 at the shoulder to 1 at the stem; aft of the aft shoulder
//!   b = B/2 (1 − (1 − f_b) s²), f_b the transom's fraction of the half-beam;
//! - t = T forward of the aft shoulder, rising linearly aft of it to f_t T at the transom.
//!
//! The vessel frame's origin is the centre of gravity, `kg_m` above the keel, on the centre
//! plane, at x = 0 (the centre of buoyancy's x: the stations are placed for it).

use crate::base::error::{Error, Result};

/// The built-in hull.
pub const BUILT_IN: &str = include_str!("../../model/vessel/sov88.toml");
pub const BUILT_IN_FILE: &str = "model/vessel/sov88.toml (embedded)";
pub const BUILT_IN_NAME: &str = "sov88";

hydraulics::parameters! {
    /// A hull form and its mass properties, as `sov88.toml` gives them (SI).
    pub struct HullForm where ordered {
        beam_m = "beam_m" in Si, Within(0.001, 10000.0);
        draft_m = "draft_m" in Si, Within(0.001, 10000.0);
        /// Keel to the main deck.
        depth_m = "depth_m" in Si, Within(0.001, 10000.0);
        bilge_radius_m = "bilge_radius_m" in Si, Within(0.001, 10000.0);
        /// The transom.
        stern_x_m = "stern_x_m" in Si, Within(-10000.0, 10000.0);
        /// Where the stern's narrowing starts.
        aft_shoulder_x_m = "aft_shoulder_x_m" in Si, Within(-10000.0, 10000.0);
        /// Where the bow's starts.
        fore_shoulder_x_m = "fore_shoulder_x_m" in Si, Within(-10000.0, 10000.0);
        /// The stem.
        bow_x_m = "bow_x_m" in Si, Within(-10000.0, 10000.0);
        transom_half_breadth_fraction = "transom_half_breadth_fraction" in Si, Within(0.0, 1.0);
        transom_draft_fraction = "transom_draft_fraction" in Si, Within(0.0, 1.0);
        /// The centre of gravity above the keel.
        kg_m = "kg_m" in Si, Within(0.001, 10000.0);
        roll_radius_of_gyration_m = "roll_radius_of_gyration_m" in Si, Within(0.001, 10000.0);
        pitch_radius_of_gyration_m = "pitch_radius_of_gyration_m" in Si, Within(0.001, 10000.0);
        yaw_radius_of_gyration_m = "yaw_radius_of_gyration_m" in Si, Within(0.001, 10000.0);
        /// Roll damping, as a fraction of critical.
        roll_damping_fraction = "roll_damping_fraction" in Si, Within(0.0, 1.0);
        water_density_kg_m3 = "water_density_kg_m3" in Si, Within(0.001, 10000.0);
    }
}

impl HullForm {
    /// The stations run from the stern forward, and the deck is above the waterline.
    fn ordered(&self, table: &str) -> std::result::Result<(), hydraulics::ParamError> {
        let xs = [
            ("stern_x_m", self.stern_x_m),
            ("aft_shoulder_x_m", self.aft_shoulder_x_m),
            ("fore_shoulder_x_m", self.fore_shoulder_x_m),
            ("bow_x_m", self.bow_x_m),
        ];
        for w in xs.windows(2) {
            crate::params::smaller(table, w[0], w[1])?;
        }
        crate::params::smaller(table, ("draft_m", self.draft_m), ("depth_m", self.depth_m))
    }
}

/// A hull: its name, the file it came from and its form.
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    pub name: String,
    /// The file it was read from, for messages.
    pub file: String,
    pub form: HullForm,
}

impl Hull {
    /// The built-in hull (`sov88`).
    pub fn built_in() -> Hull {
        Hull::parse(BUILT_IN_FILE, BUILT_IN).expect("the shipped hull is valid")
    }

    /// Reads and checks a hull file's text; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Hull> {
        let mut table: toml::Table =
            toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        let name = match table.remove("name") {
            Some(toml::Value::String(name)) => name,
            other => {
                let shown = other.map_or_else(|| "(none)".to_string(), |v| v.to_string());
                return Err(Error::invalid(
                    file,
                    "name",
                    shown,
                    "must be the hull's name",
                ));
            }
        };
        // The form without the name: its own unknown fields refused, by the line they are on.
        let form: HullForm = table.try_into().map_err(|e: toml::de::Error| {
            let key = e.message().split('`').nth(1).unwrap_or_default();
            let line = text
                .lines()
                .position(|l| !key.is_empty() && l.trim_start().starts_with(key))
                .map_or(1, |k| k + 1);
            Error::Syntax {
                file: file.to_string(),
                line,
                message: crate::base::error::one_line(e.message()),
            }
        })?;
        form.check("").map_err(|e| Error::parameter(file, e))?;
        Ok(Hull {
            name,
            file: file.to_string(),
            form,
        })
    }
}

impl HullForm {
    /// The waterline's (and the deck's: the sides are vertical) half-breadth at x, in m; 0
    /// outside the hull.
    pub fn half_breadth_m(&self, x: f64) -> f64 {
        let half = 0.5 * self.beam_m;
        if x < self.stern_x_m || x > self.bow_x_m {
            0.0
        } else if x >= self.fore_shoulder_x_m {
            let s = (x - self.fore_shoulder_x_m) / (self.bow_x_m - self.fore_shoulder_x_m);
            half * (1.0 - s * s)
        } else if x <= self.aft_shoulder_x_m {
            let s = (self.aft_shoulder_x_m - x) / (self.aft_shoulder_x_m - self.stern_x_m);
            half * (1.0 - (1.0 - self.transom_half_breadth_fraction) * s * s)
        } else {
            half
        }
    }

    /// The keel's depth below the waterline at x, in m.
    pub fn keel_depth_m(&self, x: f64) -> f64 {
        if x >= self.aft_shoulder_x_m {
            self.draft_m
        } else {
            let s = (self.aft_shoulder_x_m - x) / (self.aft_shoulder_x_m - self.stern_x_m);
            self.draft_m * (1.0 - (1.0 - self.transom_draft_fraction) * s)
        }
    }

    /// The bilge's radius at x, in m.
    pub fn bilge_radius_at_m(&self, x: f64) -> f64 {
        self.bilge_radius_m
            .min(self.half_breadth_m(x))
            .min(self.keel_depth_m(x))
    }

    /// The centre of gravity's height above the still waterline, in m.
    pub fn cog_above_waterline_m(&self) -> f64 {
        self.kg_m - self.draft_m
    }

    /// The deck's height in the vessel frame, in m.
    pub fn deck_z_m(&self) -> f64 {
        self.depth_m - self.kg_m
    }

    /// The deck's outline in the vessel frame (x, y), counter-clockwise from the transom's
    /// starboard corner: the waterline's, the sides being vertical. `stations` per side.
    pub fn outline_m(&self, stations: usize) -> Vec<[f64; 2]> {
        let n = stations.max(2);
        let x_at =
            |k: usize| self.stern_x_m + (self.bow_x_m - self.stern_x_m) * k as f64 / n as f64;
        let starboard = (0..=n).map(|k| [x_at(k), -self.half_breadth_m(x_at(k))]);
        let port = (0..n)
            .rev()
            .map(|k| [x_at(k), self.half_breadth_m(x_at(k))]);
        starboard.chain(port).collect()
    }

    /// How far the point (x, y) of the vessel frame is from the deck's edge, in m: positive
    /// outside the hull, negative inside (the waterline's outline, finely sampled).
    pub fn signed_distance_m(&self, x: f64, y: f64) -> f64 {
        let outline = self.outline_m(400);
        let mut d = f64::INFINITY;
        for k in 0..outline.len() {
            let (a, b) = (outline[k], outline[(k + 1) % outline.len()]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let len2 = ex * ex + ey * ey;
            let t = if len2 > 0.0 {
                (((x - a[0]) * ex + (y - a[1]) * ey) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (px, py) = (a[0] + t * ex - x, a[1] + t * ey - y);
            d = d.min((px * px + py * py).sqrt());
        }
        let inside = x > self.stern_x_m && x < self.bow_x_m && y.abs() < self.half_breadth_m(x);
        if inside {
            -d
        } else {
            d
        }
    }
}

impl HullForm {
    /// The hull's surface from the keel to the deck in the vessel frame, as triangles with
    /// outward (or, on the deck, upward) winding: for drawing. `stations` along the length.
    pub fn surface_triangles(&self, stations: usize) -> Vec<[[f64; 3]; 3]> {
        let n = stations.max(2);
        let z_wl = -self.cog_above_waterline_m();
        let z_deck = self.deck_z_m();
        // One ring per station: the starboard deck edge, down the side, round the bilge,
        // across the bottom, and up the port side to its deck edge.
        let ring = |x: f64| -> Vec<[f64; 3]> {
            let (b, t) = (self.half_breadth_m(x), self.keel_depth_m(x));
            let r = self.bilge_radius_at_m(x);
            let mut half = vec![[b, z_deck], [b, z_wl - t + r]];
            for k in 1..=6 {
                let a = -std::f64::consts::FRAC_PI_2 * k as f64 / 6.0;
                half.push([b - r + r * a.cos(), z_wl - t + r + r * a.sin()]);
            }
            let starboard = half.iter().map(|&[y, z]| [x, -y, z]);
            let port = half.iter().rev().map(|&[y, z]| [x, y, z]);
            starboard.chain(port).collect()
        };
        let xs: Vec<f64> = (0..=n)
            .map(|k| self.stern_x_m + (self.bow_x_m - self.stern_x_m) * k as f64 / n as f64)
            .collect();
        let rings: Vec<Vec<[f64; 3]>> = xs.iter().map(|&x| ring(x)).collect();
        let mut tris = Vec::new();
        for w in rings.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let m = a.len();
            // Round the ring, and across the deck from its port edge back to its starboard one.
            for k in 0..m {
                let k1 = (k + 1) % m;
                tris.push([a[k], b[k], b[k1]]);
                tris.push([a[k], b[k1], a[k1]]);
            }
        }
        // The transom: a fan from its centre.
        let t = &rings[0];
        let c = [
            self.stern_x_m,
            0.0,
            0.5 * (z_deck + z_wl - self.keel_depth_m(self.stern_x_m)),
        ];
        for k in 0..t.len() {
            tris.push([c, t[(k + 1) % t.len()], t[k]]);
        }
        tris
    }
}
