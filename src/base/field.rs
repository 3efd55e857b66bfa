//! A field of an input file declared once, for the check that reads it and the reference
//! that documents it (`docs/scenario-file.md`): its table, its name, what it holds, its
//! unit, its default and the values it may take.

/// The values a number may take. Every one refuses NaN and infinities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bounds {
    /// [lo, hi].
    Within(f64, f64),
    /// (lo, hi].
    AboveUpTo(f64, f64),
    /// Positive.
    Positive,
    /// Zero or positive.
    NonNegative,
    /// Any finite number.
    Finite,
    /// Checked by `control.toml`'s declaration of this key (`docs/parameters.md`).
    ControlToml(&'static str),
    /// Checked against other values, by the rule in words.
    Rule(&'static str),
}

impl Bounds {
    /// Whether `v` is in range; a rule or another file's declaration is checked elsewhere.
    pub fn contains(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Bounds::Within(lo, hi) => (lo..=hi).contains(&v),
                Bounds::AboveUpTo(lo, hi) => v > lo && v <= hi,
                Bounds::Positive => v > 0.0,
                Bounds::NonNegative => v >= 0.0,
                Bounds::Finite | Bounds::ControlToml(_) | Bounds::Rule(_) => true,
            }
    }

    /// The range in words, with the unit (`[-45, 45] deg`).
    pub fn text(self, unit: &str) -> String {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        match self {
            Bounds::Within(lo, hi) => format!("within [{lo}, {hi}]{unit}"),
            Bounds::AboveUpTo(lo, hi) => format!("within ({lo}, {hi}]{unit}"),
            Bounds::Positive => "positive".into(),
            Bounds::NonNegative => "zero or positive".into(),
            Bounds::Finite => "finite".into(),
            Bounds::ControlToml(key) => format!("as control.toml's `{key}`"),
            Bounds::Rule(rule) => rule.into(),
        }
    }
}

/// What a field holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    Number,
    Integer,
    Flag,
    Text,
    /// One of these names.
    Choice(&'static [&'static str]),
    /// A channel of the sensor frame (`control::Channel`).
    Channel,
    /// An array, as written.
    Array(&'static str),
    /// A table (`[name]`), or an array of tables (`[[name]]`).
    Table,
    Tables,
}

/// One field of a file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Its table, dotted ("" at the top, "vessel.sea").
    pub table: &'static str,
    /// Where one table holds fields by kind (`[[faults]]`): the kind it belongs to.
    pub variant: &'static str,
    pub name: &'static str,
    pub kind: Kind,
    /// Its unit in the file ("" for none).
    pub unit: &'static str,
    /// Its value when left out ("required": it may not be).
    pub default: &'static str,
    pub bounds: Option<Bounds>,
    pub doc: &'static str,
}

impl Field {
    /// The fields' common part, for `..Field::BLANK`.
    pub const BLANK: Field = Field {
        table: "",
        variant: "",
        name: "",
        kind: Kind::Number,
        unit: "",
        default: "required",
        bounds: None,
        doc: "",
    };

    /// Its dotted key (`vessel.heel_deg`).
    pub fn key(&self) -> String {
        if self.table.is_empty() {
            self.name.to_string()
        } else {
            format!("{}.{}", self.table, self.name)
        }
    }

    /// `v` checked against its bounds: why it is refused (`must be within [-45, 45] deg`).
    pub fn check(&self, v: f64) -> Result<(), String> {
        match self.bounds {
            Some(b) if !b.contains(v) => Err(format!("must be {}", b.text(self.unit))),
            _ => Ok(()),
        }
    }

    /// `check`, the refusal as `name = v: why`.
    pub fn check_named(&self, v: f64) -> Result<(), String> {
        self.check(v)
            .map_err(|why| format!("{} = {v}: {why}", self.name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_hold_their_edges_and_refuse_nan() {
        let b = Bounds::AboveUpTo(0.0, 2.0);
        assert!(!b.contains(0.0) && b.contains(1e-300) && b.contains(2.0) && !b.contains(2.0001));
        let w = Bounds::Within(-1.0, 1.0);
        assert!(w.contains(-1.0) && w.contains(1.0) && !w.contains(1.0 + 1e-15));
        for b in [Bounds::Positive, Bounds::NonNegative, Bounds::Finite, w] {
            assert!(!b.contains(f64::NAN) && !b.contains(f64::INFINITY), "{b:?}");
        }
        assert!(!Bounds::Positive.contains(0.0) && Bounds::NonNegative.contains(0.0));
        let f = Field {
            name: "heel_deg",
            unit: "deg",
            bounds: Some(Bounds::Within(-45.0, 45.0)),
            ..Field::BLANK
        };
        assert_eq!(
            f.check_named(90.0).unwrap_err(),
            "heel_deg = 90: must be within [-45, 45] deg"
        );
    }
}
