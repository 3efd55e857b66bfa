//! Layouts (`model/layouts/*.toml`): where the gangway's tower stands on the vessel, where the
//! turbine stands beside it, and the landing the tip is brought to.
//!
//! ```toml
//! description = "..."
//! hull = "sov88"                    # the built-in hull, a hull file, or "none"
//! [tower]                           # optional: without it, the URDF's joint "mount"
//! position_m = [0.0, -6.0, 2.35]    # the tower's foot in the vessel frame
//! parked_heading_deg = 0.0          # the gangway's heading at slew 0, from the bow to port
//! [turbine]                         # its axis from the vessel's reference point (mean pose)
//! distance_m = 33.0
//! bearing_deg = -90.0               # from the bow towards port: -90 = abeam to starboard
//! [landing]
//! height_m = 24.0                   # above the still waterline
//! start_clearance_m = 1.2           # the bumper's gap to the turbine in the working pose
//! ```
//!
//! The *working pose* is where the tip starts a walk-to-work case: slewed to face the
//! turbine's axis, at the landing's height, its bumper `start_clearance_m` from the
//! turbine's surface (`crate::Model::working_pose`). A layout whose turbine reaches into the
//! hull, whose tower stands off the deck, or whose working pose is beyond a joint's limits
//! is refused when it is applied ([`crate::Model::with_layout`]).

use std::path::Path;

use nalgebra::Vector3;
use serde::Deserialize;

use crate::base::error::{Error, Result};
use crate::model::hull::{self, Hull};

/// The layouts compiled in, by name.
pub const EMBEDDED: &[(&str, &str)] = &[
    ("spec", include_str!("../../model/layouts/spec.toml")),
    (
        "walk-to-work",
        include_str!("../../model/layouts/walk-to-work.toml"),
    ),
];

/// The layout the spec's scenarios were written for.
pub const SPEC: &str = "spec";
/// The walk-to-work layout: the operability study's default.
pub const WALK_TO_WORK: &str = "walk-to-work";

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct LayoutFile {
    description: String,
    hull: String,
    tower: Option<TowerSection>,
    turbine: TurbineSection,
    landing: LandingSection,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct TowerSection {
    position_m: [f64; 3],
    parked_heading_deg: f64,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct TurbineSection {
    distance_m: f64,
    bearing_deg: f64,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct LandingSection {
    height_m: f64,
    start_clearance_m: f64,
}

/// Where the tower stands on the vessel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tower {
    /// The tower's foot (the URDF's joint "mount") in the vessel frame, in m.
    pub position_m: Vector3<f64>,
    /// The gangway's heading at slew 0, from the bow towards port, in rad.
    pub parked_heading_rad: f64,
}

/// A checked layout, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// "spec", "walk-to-work" or the file's stem.
    pub name: String,
    /// The file, for messages.
    pub file: String,
    pub description: String,
    /// The hull the vessel is (None: the vessel is only its prescribed motion, as in the spec).
    pub hull: Option<Hull>,
    /// None: the URDF's mount.
    pub tower: Option<Tower>,
    /// The turbine's axis as the file gives it: distance (m) and bearing (rad).
    pub turbine_distance_m: f64,
    pub turbine_bearing_rad: f64,
    /// The landing's height above the still waterline, in m.
    pub landing_height_m: f64,
    /// The bumper's gap to the turbine's surface in the working pose, in m.
    pub start_clearance_m: f64,
}

impl Layout {
    /// The spec's layout.
    pub fn spec() -> Layout {
        Layout::load(SPEC).expect("the shipped layouts are valid")
    }

    /// A shipped layout by name, or a file by path.
    pub fn load(name_or_file: &str) -> Result<Layout> {
        let s = crate::base::shipped::shipped_or_file(
            name_or_file,
            EMBEDDED,
            "model/layouts",
            "layout",
            "--layout",
        )?;
        Layout::parse(&s.name, &s.file, &s.text, s.dir.as_deref())
    }

    /// Parses and checks a layout's text (read from `file`); a hull file resolves against `dir`.
    pub fn parse(name: &str, file: &str, text: &str, dir: Option<&Path>) -> Result<Layout> {
        let f: LayoutFile = toml::from_str(text).map_err(|e| Error::toml(file, text, &e))?;
        let bad =
            |field: &str, v: &dyn std::fmt::Display, why: &str| Error::invalid(file, field, v, why);
        let hull = match f.hull.as_str() {
            "none" => None,
            hull::BUILT_IN_NAME => Some(Hull::built_in()),
            other => {
                let path = dir.map_or_else(|| Path::new(other).to_path_buf(), |d| d.join(other));
                let shown = path.display().to_string();
                let text = std::fs::read_to_string(&path).map_err(|_| {
                    bad(
                        "hull",
                        &other,
                        &format!(
                            "no such hull file ({shown}); built in: {}, or \"none\"",
                            hull::BUILT_IN_NAME
                        ),
                    )
                })?;
                Some(Hull::parse(&shown, &text)?)
            }
        };
        let finite = |field: &str, v: f64, max: f64| {
            if v.is_finite() && v.abs() <= max {
                Ok(v)
            } else {
                Err(bad(field, &v, &format!("must be finite and within ±{max}")))
            }
        };
        let tower = match f.tower {
            None => None,
            Some(t) => {
                for (k, v) in t.position_m.iter().enumerate() {
                    finite(&format!("tower.position_m[{k}]"), *v, 1e3)?;
                }
                Some(Tower {
                    position_m: Vector3::from(t.position_m),
                    parked_heading_rad: finite(
                        "tower.parked_heading_deg",
                        t.parked_heading_deg,
                        360.0,
                    )?
                    .to_radians(),
                })
            }
        };
        let distance_m = f.turbine.distance_m;
        if !(distance_m.is_finite() && distance_m > 0.0 && distance_m <= 1e3) {
            return Err(bad(
                "turbine.distance_m",
                &distance_m,
                "must be within (0, 1000] m",
            ));
        }
        let bearing_rad = finite("turbine.bearing_deg", f.turbine.bearing_deg, 360.0)?.to_radians();
        let landing_height_m = finite("landing.height_m", f.landing.height_m, 1e3)?;
        let start_clearance_m = f.landing.start_clearance_m;
        if !(start_clearance_m.is_finite() && (0.0..=100.0).contains(&start_clearance_m)) {
            return Err(bad(
                "landing.start_clearance_m",
                &start_clearance_m,
                "must be within [0, 100] m",
            ));
        }
        Ok(Layout {
            name: name.to_string(),
            file: file.to_string(),
            description: f.description,
            hull,
            tower,
            turbine_distance_m: distance_m,
            turbine_bearing_rad: bearing_rad,
            landing_height_m,
            start_clearance_m,
        })
    }

    /// The turbine's axis in the world frame (the vessel frame at its mean pose), x and y,
    /// in m: its distance along its bearing.
    pub fn turbine_axis_m(&self) -> [f64; 2] {
        let (d, b) = (self.turbine_distance_m, self.turbine_bearing_rad);
        [d * b.cos(), d * b.sin()]
    }

    /// The vessel frame's origin above the still waterline, in m: the hull's centre of
    /// gravity, or the waterline itself without a hull (the URDF's vessel frame).
    pub fn reference_above_waterline_m(&self) -> f64 {
        self.hull
            .as_ref()
            .map_or(0.0, |h| h.form.cog_above_waterline_m())
    }

    /// The landing's height in the world frame, in m.
    pub fn landing_z_m(&self) -> f64 {
        self.landing_height_m - self.reference_above_waterline_m()
    }
}
