//! Parameters declared once: each field is SI inside, read from a parameter file under a
//! name that carries the file's unit, and checked against one range.
//!
//! [`parameters!`](crate::parameters) declares a struct from lines like
//! `setting_pa = "setting_bar" in Bar, Within(0.0, 1000.0);`. It gives the struct, its
//! `Deserialize` (the file names, the file's units converted to SI, unknown fields
//! refused) and `check(table)`, which tests every field's range and reports the first
//! failure by its file name and file-unit value. The components check their parameter
//! struct when they are built; nothing else checks it again.

use crate::error::ParamError;

/// The unit a parameter has in a file; SI inside.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// Already SI (m, Pa, rad/s, N/m, a ratio …).
    Si,
    Bar,
    LitrePerMinute,
    Litre,
    /// Displacement per revolution, cm³/rev, to m³/rad (so that T = Δp·D).
    Cm3PerRev,
    /// Laminar leakage, l/min per bar, to m³/s per Pa.
    LitrePerMinutePerBar,
}

impl Unit {
    /// The unit as the reference writes it; `Si` is the unit the field's name carries.
    pub fn name(self) -> &'static str {
        match self {
            Unit::Si => "SI (as named)",
            Unit::Bar => "bar",
            Unit::LitrePerMinute => "l/min",
            Unit::Litre => "l",
            Unit::Cm3PerRev => "cm³/rev",
            Unit::LitrePerMinutePerBar => "l/min/bar",
        }
    }

    #[inline]
    pub fn to_si(self, v: f64) -> f64 {
        match self {
            Unit::Si => v,
            Unit::Bar => v * 1.0e5,
            Unit::LitrePerMinute => v / 60_000.0,
            Unit::Litre => v * 1.0e-3,
            Unit::Cm3PerRev => v * 1.0e-6 / (2.0 * std::f64::consts::PI),
            Unit::LitrePerMinutePerBar => v / 60_000.0 / 1.0e5,
        }
    }

    /// The file's value of an SI value, rounded to 12 significant digits so that an error
    /// quotes the number the file holds.
    pub fn from_si(self, v: f64) -> f64 {
        let file = match self {
            Unit::Si => return v,
            Unit::Bar => v / 1.0e5,
            Unit::LitrePerMinute => v * 60_000.0,
            Unit::Litre => v * 1.0e3,
            Unit::Cm3PerRev => v * (2.0 * std::f64::consts::PI) / 1.0e-6,
            Unit::LitrePerMinutePerBar => v * 60_000.0 * 1.0e5,
        };
        if file.is_finite() && file != 0.0 {
            format!("{file:.11e}").parse().unwrap_or(file)
        } else {
            file
        }
    }
}

/// The largest magnitude a parameter may have in its file's unit when its range gives no
/// tighter bound: a larger number is a typo, not a gangway.
pub const MAX_MAGNITUDE: f64 = 1e12;

/// The values a parameter may take. Every range refuses NaN and infinities, and every one
/// has physical bounds: beyond them a value is a typo, not a machine, and would take the
/// simulation out of the numbers it can represent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// [0.01, 1]: an efficiency (one of a hundredth is no machine, and a divisor).
    Fraction,
    /// [0, upper), in the file's unit.
    Below(f64),
    /// [lo, hi], in the file's unit.
    Within(f64, f64),
    /// A positive normal number up to [`MAX_MAGNITUDE`] in the file's unit (a divisor, a
    /// stiffness).
    Positive,
    /// Zero, or a positive normal number up to [`MAX_MAGNITUDE`].
    NonNegative,
    /// Any finite number within ±[`MAX_MAGNITUDE`] (a coordinate).
    Finite,
}

impl Range {
    /// Whether the SI value `si` of a parameter in `unit` in its file is in range.
    pub fn contains(self, unit: Unit, si: f64) -> bool {
        si.is_finite()
            && match self {
                Range::Fraction => (0.01..=1.0).contains(&si),
                Range::Below(upper) => (0.0..unit.to_si(upper)).contains(&si),
                Range::Within(lo, hi) => (unit.to_si(lo)..=unit.to_si(hi)).contains(&si),
                Range::Positive => si.is_normal() && si > 0.0 && si <= unit.to_si(MAX_MAGNITUDE),
                Range::NonNegative => {
                    si == 0.0 || si.is_normal() && si > 0.0 && si <= unit.to_si(MAX_MAGNITUDE)
                }
                Range::Finite => si.abs() <= unit.to_si(MAX_MAGNITUDE),
            }
    }

    /// The range as an interval in the file's unit, for the reference.
    pub fn bounds(self) -> String {
        let d = self.describe();
        d.strip_prefix("must be ").unwrap_or(&d).to_string()
    }

    pub fn describe(self) -> String {
        match self {
            Range::Fraction => "must be within [0.01, 1]".into(),
            Range::Below(upper) => format!("must be within [0, {upper})"),
            Range::Within(lo, hi) => format!("must be within [{lo}, {hi}]"),
            Range::Positive => format!("must be a positive number up to {MAX_MAGNITUDE:e}"),
            Range::NonNegative => {
                format!("must be zero or a positive number up to {MAX_MAGNITUDE:e}")
            }
            Range::Finite => format!("must be a finite number within ±{MAX_MAGNITUDE:e}"),
        }
    }

    /// Checks the SI value `si` of the field `file_name` (in `unit` in the file) of `table`.
    pub fn check(
        self,
        table: &str,
        file_name: &str,
        unit: Unit,
        si: f64,
    ) -> Result<(), ParamError> {
        if self.contains(unit, si) {
            Ok(())
        } else {
            Err(ParamError::new(
                table,
                file_name,
                unit.from_si(si),
                self.describe(),
            ))
        }
    }
}

/// The dotted path of a sub-table, for errors.
pub fn sub_table(table: &str, name: &str) -> String {
    if table.is_empty() {
        name.to_string()
    } else {
        format!("{table}.{name}")
    }
}

/// One field of a parameter file, for the generated reference (`reference()` of a struct
/// declared with [`parameters!`](crate::parameters)).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldDoc {
    /// The dotted key, as the file names it (`slew.node_volume_l`).
    pub key: String,
    /// What the value is: "number", "number, optional", an array, or a Rust type.
    pub kind: String,
    /// The unit in the file.
    pub unit: Option<&'static str>,
    /// The range, in the file's unit.
    pub range: Option<String>,
    /// The field's doc comment.
    pub doc: String,
}

impl FieldDoc {
    #[doc(hidden)]
    pub fn number(
        prefix: &str,
        name: &str,
        kind: &str,
        unit: Unit,
        range: Range,
        doc: String,
    ) -> FieldDoc {
        FieldDoc {
            key: format!("{prefix}{name}"),
            kind: kind.to_string(),
            unit: Some(unit.name()),
            range: Some(range.bounds()),
            doc,
        }
    }

    #[doc(hidden)]
    pub fn plain(prefix: &str, name: &str, ty: &str, doc: String) -> FieldDoc {
        FieldDoc {
            key: format!("{prefix}{name}"),
            kind: ty.replace(' ', ""),
            unit: None,
            range: None,
            doc,
        }
    }
}

/// A field's doc comment from its attributes as `stringify!` writes them
/// (`doc = " The cycle, in s."` or `doc = r" …"`); other attributes are left out.
pub fn doc_text(attributes: &[&str]) -> String {
    let mut lines = Vec::new();
    for a in attributes {
        let Some(rest) = a.trim().strip_prefix("doc") else {
            continue;
        };
        let rest = rest.trim_start().trim_start_matches('=').trim();
        let rest = rest.trim_start_matches('r').trim_matches('#');
        let text = rest
            .strip_prefix('"')
            .and_then(|r| r.strip_suffix('"'))
            .unwrap_or(rest);
        lines.push(text.replace("\\\"", "\"").trim().to_string());
    }
    lines.join(" ").trim().to_string()
}

/// Declares a parameter struct once. Each line is one field:
///
/// - `name = "file_name" in Unit, Range;`: an `f64`, SI inside, `Unit` in the file;
/// - `name ?= "file_name" in Unit, Range;`: an optional `f64`;
/// - `name[N] = "file_name" in Unit, Range;`: an array `[f64; N]`, each element in range
///   (an error names it `file_name[i]`);
/// - `name = "file_name" as Type;`: a value that is not a number (a flag, a choice, a seed),
///   read as it is;
/// - `name: Type = "table";`: a sub-table with a `check(table)` (one declared with this
///   macro);
/// - `name ?: Type = "table";`: an optional sub-table.
///
/// `Unit` is a [`Unit`] and `Range` a [`Range`] variant, without their paths. The struct
/// gets `Deserialize` from the file's names and units (unknown fields are refused) and
/// `check(table)`, which tests every range, sub-tables included, then the method named
/// after `where` (`pub struct X where consistent { … }`), for rules between fields.
#[macro_export]
macro_rules! parameters {
    (
        $(#[$meta:meta])*
        pub struct $name:ident $(where $rule:ident)? { $($body:tt)* }
    ) => {
        $crate::__parameters_munch! { [$(#[$meta])*] $name [$($rule)?] [] [] $($body)* }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __parameters_munch {
    // Scalar.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*] [$($entries:tt)*]
     $(#[$fm:meta])* $field:ident = $fname:literal in $unit:ident, $range:ident $(($($arg:expr),+))? ;
     $($tail:tt)*) => {
        $crate::__parameters_munch! {
            [$($m)*] $name [$($rule)?]
            [$($fields)* $(#[$fm])* pub $field: f64,]
            [$($entries)* (scalar $field $fname f64 [$($fm),*] ; , $unit, $crate::parameters::Range::$range $(($($arg),+))?)]
            $($tail)*
        }
    };
    // Optional scalar.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*] [$($entries:tt)*]
     $(#[$fm:meta])* $field:ident ?= $fname:literal in $unit:ident, $range:ident $(($($arg:expr),+))? ;
     $($tail:tt)*) => {
        $crate::__parameters_munch! {
            [$($m)*] $name [$($rule)?]
            [$($fields)* $(#[$fm])* pub $field: Option<f64>,]
            [$($entries)* (optional $field $fname Option<f64> [$($fm),*] ; , $unit, $crate::parameters::Range::$range $(($($arg),+))?)]
            $($tail)*
        }
    };
    // Array of scalars.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*] [$($entries:tt)*]
     $(#[$fm:meta])* $field:ident [$n:literal] = $fname:literal in $unit:ident, $range:ident $(($($arg:expr),+))? ;
     $($tail:tt)*) => {
        $crate::__parameters_munch! {
            [$($m)*] $name [$($rule)?]
            [$($fields)* $(#[$fm])* pub $field: [f64; $n],]
            [$($entries)* (array $field $fname [f64; $n] [$($fm),*] ; , $unit, $crate::parameters::Range::$range $(($($arg),+))?)]
            $($tail)*
        }
    };
    // Not a number.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*] [$($entries:tt)*]
     $(#[$fm:meta])* $field:ident = $fname:literal as $ty:ty ;
     $($tail:tt)*) => {
        $crate::__parameters_munch! {
            [$($m)*] $name [$($rule)?]
            [$($fields)* $(#[$fm])* pub $field: $ty,]
            [$($entries)* (plain $field $fname $ty [$($fm),*] ;)]
            $($tail)*
        }
    };
    // Sub-table.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*] [$($entries:tt)*]
     $(#[$fm:meta])* $field:ident : $ty:ident = $fname:literal ;
     $($tail:tt)*) => {
        $crate::__parameters_munch! {
            [$($m)*] $name [$($rule)?]
            [$($fields)* $(#[$fm])* pub $field: $ty,]
            [$($entries)* (table $field $fname $ty [$($fm),*] ;)]
            $($tail)*
        }
    };
    // Optional sub-table.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*] [$($entries:tt)*]
     $(#[$fm:meta])* $field:ident ?: $ty:ident = $fname:literal ;
     $($tail:tt)*) => {
        $crate::__parameters_munch! {
            [$($m)*] $name [$($rule)?]
            [$($fields)* $(#[$fm])* pub $field: Option<$ty>,]
            [$($entries)* (optional_table $field $fname Option<$ty> [$($fm),*] ; , $ty)]
            $($tail)*
        }
    };
    // Done.
    ([$($m:tt)*] $name:ident [$($rule:ident)?] [$($fields:tt)*]
     [$(($kind:ident $field:ident $fname:literal $fty:ty [$($doc:meta),*] ; $($extra:tt)*))*]) => {
        $($m)*
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $name {
            $($fields)*
        }

        impl<'de> ::serde::Deserialize<'de> for $name {
            fn deserialize<D: ::serde::Deserializer<'de>>(
                deserializer: D,
            ) -> ::core::result::Result<Self, D::Error> {
                #[derive(::serde::Deserialize)]
                #[serde(deny_unknown_fields)]
                struct File {
                    $( #[serde(rename = $fname)] $field: $fty, )*
                }
                let f = <File as ::serde::Deserialize>::deserialize(deserializer)?;
                Ok($name { $( $field: $crate::__parameter_to_si!($kind, f.$field $($extra)*), )* })
            }
        }

        impl $name {
            /// Checks every field's range (sub-tables too); an error names `table`, the
            /// field's file name and its value in the file's unit.
            pub fn check(&self, table: &str) -> ::core::result::Result<(), $crate::ParamError> {
                $( $crate::__parameter_check!($kind, self.$field, table, $fname $($extra)*)?; )*
                $( self.$rule(table)?; )?
                Ok(())
            }

            /// Every field as the file names it (`prefix` before each key), with its
            /// unit, range and doc comment, sub-tables' fields included: the generated
            /// reference of the parameter files.
            pub fn reference(prefix: &str) -> ::std::vec::Vec<$crate::parameters::FieldDoc> {
                let mut fields = ::std::vec::Vec::new();
                $(
                    let doc = $crate::parameters::doc_text(&[$(stringify!($doc)),*]);
                    $crate::__parameter_doc!(fields, prefix, doc, $kind, $fname, $fty $($extra)*);
                )*
                fields
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __parameter_doc {
    ($v:ident, $prefix:expr, $doc:expr, scalar, $fname:literal, $fty:ty, $unit:ident, $range:expr) => {
        $v.push($crate::parameters::FieldDoc::number(
            $prefix,
            $fname,
            "number",
            $crate::parameters::Unit::$unit,
            $range,
            $doc,
        ))
    };
    ($v:ident, $prefix:expr, $doc:expr, optional, $fname:literal, $fty:ty, $unit:ident, $range:expr) => {
        $v.push($crate::parameters::FieldDoc::number(
            $prefix,
            $fname,
            "number, optional",
            $crate::parameters::Unit::$unit,
            $range,
            $doc,
        ))
    };
    ($v:ident, $prefix:expr, $doc:expr, array, $fname:literal, $fty:ty, $unit:ident, $range:expr) => {
        $v.push($crate::parameters::FieldDoc::number(
            $prefix,
            $fname,
            stringify!($fty),
            $crate::parameters::Unit::$unit,
            $range,
            $doc,
        ))
    };
    ($v:ident, $prefix:expr, $doc:expr, plain, $fname:literal, $fty:ty) => {
        $v.push($crate::parameters::FieldDoc::plain(
            $prefix,
            $fname,
            stringify!($fty),
            $doc,
        ))
    };
    // A sub-table's own doc comment is its struct's; its fields carry theirs.
    ($v:ident, $prefix:expr, $doc:expr, table, $fname:literal, $fty:ty) => {{
        let _ = $doc;
        $v.extend(<$fty>::reference(&format!("{}{}.", $prefix, $fname)))
    }};
    ($v:ident, $prefix:expr, $doc:expr, optional_table, $fname:literal, $fty:ty, $inner:ty) => {{
        let _ = $doc;
        $v.extend(<$inner>::reference(&format!("{}{}.", $prefix, $fname)))
    }};
}

#[doc(hidden)]
#[macro_export]
macro_rules! __parameter_to_si {
    (scalar, $v:expr, $unit:ident, $range:expr) => {
        $crate::parameters::Unit::$unit.to_si($v)
    };
    (optional, $v:expr, $unit:ident, $range:expr) => {
        $v.map(|v| $crate::parameters::Unit::$unit.to_si(v))
    };
    (array, $v:expr, $unit:ident, $range:expr) => {
        $v.map(|v| $crate::parameters::Unit::$unit.to_si(v))
    };
    (plain, $v:expr) => {
        $v
    };
    (table, $v:expr) => {
        $v
    };
    (optional_table, $v:expr, $inner:ty) => {
        $v
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __parameter_check {
    (scalar, $v:expr, $table:expr, $fname:literal, $unit:ident, $range:expr) => {
        $range.check($table, $fname, $crate::parameters::Unit::$unit, $v)
    };
    (optional, $v:expr, $table:expr, $fname:literal, $unit:ident, $range:expr) => {
        match $v {
            Some(v) => $range.check($table, $fname, $crate::parameters::Unit::$unit, v),
            None => Ok(()),
        }
    };
    (array, $v:expr, $table:expr, $fname:literal, $unit:ident, $range:expr) => {
        $v.iter().enumerate().try_for_each(|(i, v)| {
            $range.check(
                $table,
                &format!("{}[{i}]", $fname),
                $crate::parameters::Unit::$unit,
                *v,
            )
        })
    };
    (plain, $v:expr, $table:expr, $fname:literal) => {
        ::core::result::Result::<(), $crate::ParamError>::Ok(())
    };
    (table, $v:expr, $table:expr, $fname:literal) => {
        $v.check(&$crate::parameters::sub_table($table, $fname))
    };
    (optional_table, $v:expr, $table:expr, $fname:literal, $inner:ty) => {
        match &$v {
            Some(t) => t.check(&$crate::parameters::sub_table($table, $fname)),
            None => Ok(()),
        }
    };
}
