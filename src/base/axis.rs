//! The gangway's three axes and a container with one value per axis.
//!
//! One place for their names: the axis (and its joint) is "slew", "luff" or "telescope";
//! the luff's hydraulic circuit is "luffing", as the spec and `gangway.toml` call it
//! (appendix C.5), and the other two circuits are named after their axes.

use serde::{Serialize, Serializer};

/// One of the three actuated axes, in coordinate order (Table 2.2: θ_slew, θ_boom, d_boom).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// The king's rotation about the vertical, driven by the slew motor through its gear.
    Slew,
    /// The boom's rotation about the luff pivot, driven by the luffing cylinder.
    Luff,
    /// The telescope's extension along the boom, driven by the winch.
    Telescope,
}

impl Axis {
    /// All three, in coordinate order.
    pub const ALL: [Axis; 3] = [Axis::Slew, Axis::Luff, Axis::Telescope];

    /// Position in coordinate order (0, 1, 2).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The axis and joint name: "slew", "luff", "telescope" (the URDF's joint names).
    pub const fn name(self) -> &'static str {
        match self {
            Axis::Slew => "slew",
            Axis::Luff => "luff",
            Axis::Telescope => "telescope",
        }
    }

    /// The name of the axis's hydraulic circuit: "slew", "luffing", "telescope".
    pub const fn circuit(self) -> &'static str {
        match self {
            Axis::Slew => "slew",
            Axis::Luff => "luffing",
            Axis::Telescope => "telescope",
        }
    }
}

/// One `T` per axis. Serialized as a map keyed by circuit name (`slew`, `luffing`,
/// `telescope`), as the summaries and reports have it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PerAxis<T> {
    pub slew: T,
    pub luff: T,
    pub telescope: T,
}

impl<T> PerAxis<T> {
    pub const fn new(slew: T, luff: T, telescope: T) -> PerAxis<T> {
        PerAxis {
            slew,
            luff,
            telescope,
        }
    }

    /// Each axis's value from `f`.
    pub fn from_fn(mut f: impl FnMut(Axis) -> T) -> PerAxis<T> {
        PerAxis::new(f(Axis::Slew), f(Axis::Luff), f(Axis::Telescope))
    }

    pub fn map<U>(self, mut f: impl FnMut(Axis, T) -> U) -> PerAxis<U> {
        PerAxis::new(
            f(Axis::Slew, self.slew),
            f(Axis::Luff, self.luff),
            f(Axis::Telescope, self.telescope),
        )
    }

    pub fn as_ref(&self) -> PerAxis<&T> {
        PerAxis::new(&self.slew, &self.luff, &self.telescope)
    }

    pub fn as_mut(&mut self) -> PerAxis<&mut T> {
        PerAxis::new(&mut self.slew, &mut self.luff, &mut self.telescope)
    }

    /// (axis, value) in coordinate order.
    pub fn iter(&self) -> impl Iterator<Item = (Axis, &T)> {
        [
            (Axis::Slew, &self.slew),
            (Axis::Luff, &self.luff),
            (Axis::Telescope, &self.telescope),
        ]
        .into_iter()
    }

    pub fn iter_mut(&mut self) -> impl Iterator<Item = (Axis, &mut T)> {
        [
            (Axis::Slew, &mut self.slew),
            (Axis::Luff, &mut self.luff),
            (Axis::Telescope, &mut self.telescope),
        ]
        .into_iter()
    }

    /// The values in coordinate order.
    pub fn into_array(self) -> [T; 3] {
        [self.slew, self.luff, self.telescope]
    }

    pub fn from_array([slew, luff, telescope]: [T; 3]) -> PerAxis<T> {
        PerAxis::new(slew, luff, telescope)
    }
}

impl<T> std::ops::Index<Axis> for PerAxis<T> {
    type Output = T;
    fn index(&self, axis: Axis) -> &T {
        match axis {
            Axis::Slew => &self.slew,
            Axis::Luff => &self.luff,
            Axis::Telescope => &self.telescope,
        }
    }
}

impl<T> std::ops::IndexMut<Axis> for PerAxis<T> {
    fn index_mut(&mut self, axis: Axis) -> &mut T {
        match axis {
            Axis::Slew => &mut self.slew,
            Axis::Luff => &mut self.luff,
            Axis::Telescope => &mut self.telescope,
        }
    }
}

impl<T: Serialize> Serialize for PerAxis<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(3))?;
        for (axis, v) in self.iter() {
            m.serialize_entry(axis.circuit(), v)?;
        }
        m.end()
    }
}
