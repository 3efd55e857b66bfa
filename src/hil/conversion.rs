//! How a signal's value crosses in its slot: the wire's unit, a scale, an offset and a sign,
//! declared per slot in the layout file, so that a PLC project written in its own units
//! (the spec's degrees, kN, a negated joystick) fits without recompiling.
//!
//! On the wire, w = sign · scale · u(x) + offset, where x is the signal in the unit of its
//! name (`luff_angle_rad`: rad) and u converts it to the slot's `unit` (deg: x · 180/π).
//! The PLC's values come back by the inverse. A conversion is applied at the boundary, in
//! [`super::layout::Layout::encode`] and [`super::layout::Layout::decode`], and nowhere
//! else: inside the twin, SI as always.

/// What a signal measures, read from its name's unit suffix; it decides which units a slot
/// may give it in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Angle,
    AngularRate,
    Length,
    Velocity,
    Pressure,
    Force,
    Time,
    /// Efforts, joystick axes, bits and words: no unit.
    Plain,
}

impl Quantity {
    /// The quantity of a signal named `name` (`…_rad_s`, `…_rad`, `…_m_s`, `…_m`, `…_bar`,
    /// `…_n`, `…_s`; anything else is plain).
    pub fn of_name(name: &str) -> Quantity {
        [
            ("_rad_s", Quantity::AngularRate),
            ("_rad", Quantity::Angle),
            ("_m_s", Quantity::Velocity),
            ("_m", Quantity::Length),
            ("_bar", Quantity::Pressure),
            ("_n", Quantity::Force),
            ("_s", Quantity::Time),
        ]
        .into_iter()
        .find(|(suffix, _)| name.ends_with(suffix))
        .map_or(Quantity::Plain, |(_, q)| q)
    }

    /// The units a slot may name, each with its value per unit of the signal's name
    /// (deg per rad, Pa per bar, …); the first is the name's own.
    pub fn units(self) -> &'static [(&'static str, f64)] {
        const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;
        match self {
            Quantity::Angle => &[("rad", 1.0), ("deg", DEG_PER_RAD)],
            Quantity::AngularRate => &[("rad/s", 1.0), ("deg/s", DEG_PER_RAD)],
            Quantity::Length => &[("m", 1.0), ("mm", 1e3), ("cm", 1e2)],
            Quantity::Velocity => &[("m/s", 1.0), ("mm/s", 1e3)],
            Quantity::Pressure => &[("bar", 1.0), ("Pa", 1e5), ("kPa", 1e2), ("MPa", 0.1)],
            Quantity::Force => &[("N", 1.0), ("kN", 1e-3)],
            Quantity::Time => &[("s", 1.0), ("ms", 1e3)],
            Quantity::Plain => &[("1", 1.0)],
        }
    }
}

/// A slot's conversion: w = sign · scale · per_unit · x + offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conversion {
    /// The slot's unit, as the file names it.
    pub unit: &'static str,
    /// Its value per unit of the signal's name.
    pub per_unit: f64,
    pub scale: f64,
    pub offset: f64,
    /// +1 or −1.
    pub sign: f64,
}

impl Conversion {
    /// The signal as it is named: no change.
    pub fn none(quantity: Quantity) -> Conversion {
        let (unit, per_unit) = quantity.units()[0];
        Conversion {
            unit,
            per_unit,
            scale: 1.0,
            offset: 0.0,
            sign: 1.0,
        }
    }

    /// The value on the wire of `x`, in the unit of the signal's name.
    pub fn to_wire(&self, x: f64) -> f64 {
        self.sign * self.scale * (self.per_unit * x) + self.offset
    }

    /// The signal, in the unit of its name, of the value `w` on the wire.
    pub fn from_wire(&self, w: f64) -> f64 {
        (w - self.offset) / (self.sign * self.scale) / self.per_unit
    }
}
