//! The parameter specification: one entry per parameter (name as the FMU shows it, unit,
//! range, description, where the default comes from, accessors into the part's struct).
//!
//! Each part holds its own table (`VehicleParams::SPEC`, `ContactParams::SPEC`,
//! `TrackParams::SPEC`, `Track::SPEC`, `SolverParams::SPEC`, `ModelParams::SPEC`, the laws'
//! [`crate::settlement::law_parameters`]); its `validate()` checks every entry with
//! [`check_all`], and the FMU builds its variables, modelDescription.xml and documentation
//! from the same entries. Plain data: nothing here knows about FMI.

use crate::{Error, Result};

/// The values a parameter accepts. Integer and Boolean parameters are read and written as
/// `f64` (a whole number; 0 or 1) by their accessors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Any finite number.
    Finite,
    /// Finite and > 0 (the XML says min="0": FMI ranges are inclusive).
    Positive,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite and within [lo, hi].
    Closed(f64, f64),
    /// Finite and within lo..hi, each end open or closed (infinite ends allowed).
    Interval {
        lo: f64,
        hi: f64,
        lo_open: bool,
        hi_open: bool,
    },
    /// Integer within [lo, hi].
    Int(i32, i32),
    /// Either Boolean value.
    Bool,
    /// Not settable (outputs, calculated parameters).
    None,
}

impl Range {
    /// (min, max) for the XML.
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Range::Positive | Range::NonNegative => (Some(0.0), None),
            Range::Closed(lo, hi) => (Some(lo), Some(hi)),
            Range::Interval { lo, hi, .. } => {
                (lo.is_finite().then_some(lo), hi.is_finite().then_some(hi))
            }
            Range::Int(lo, hi) => (Some(lo as f64), Some(hi as f64)),
            Range::Finite | Range::Bool | Range::None => (None, None),
        }
    }

    /// Human-readable description of what is accepted.
    pub fn describe(self) -> String {
        match self {
            Range::Finite => "a finite number".into(),
            Range::Positive => "a finite number > 0".into(),
            Range::NonNegative => "a finite number >= 0".into(),
            Range::Closed(lo, hi) => format!("a finite number in [{lo}, {hi}]"),
            Range::Interval {
                lo,
                hi,
                lo_open,
                hi_open,
            } => {
                let l = if lo == f64::NEG_INFINITY {
                    "(-inf".to_string()
                } else {
                    format!("{}{lo}", if lo_open { "(" } else { "[" })
                };
                let h = if hi == f64::INFINITY {
                    "inf)".to_string()
                } else {
                    format!("{hi}{}", if hi_open { ")" } else { "]" })
                };
                format!("a finite number in {l}, {h}")
            }
            Range::Int(lo, hi) => format!("an integer in [{lo}, {hi}]"),
            Range::Bool => "true or false".into(),
            Range::None => "nothing (not settable)".into(),
        }
    }

    pub fn accepts_real(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Finite => true,
                Range::Positive => v > 0.0,
                Range::NonNegative => v >= 0.0,
                Range::Closed(lo, hi) => v >= lo && v <= hi,
                Range::Interval {
                    lo,
                    hi,
                    lo_open,
                    hi_open,
                } => {
                    (if lo_open { v > lo } else { v >= lo })
                        && (if hi_open { v < hi } else { v <= hi })
                }
                Range::Int(..) | Range::Bool | Range::None => false,
            }
    }

    pub fn accepts_integer(self, v: i32) -> bool {
        matches!(self, Range::Int(lo, hi) if v >= lo && v <= hi)
    }

    /// `v` (an `f64` as the accessors give it) is allowed: for Int a whole number in range,
    /// for Bool 0 or 1.
    pub fn accepts(self, v: f64) -> bool {
        match self {
            Range::Int(lo, hi) => v.fract() == 0.0 && v >= lo as f64 && v <= hi as f64,
            Range::Bool => v == 0.0 || v == 1.0,
            _ => self.accepts_real(v),
        }
    }
}

/// One parameter of the part `P`.
#[derive(Debug)]
pub struct ParamSpec<P> {
    /// Structured FMU name, e.g. `vehicle.bogieMass`.
    pub name: &'static str,
    /// Unit as the FMU shows it for a Real (SI; "1" for numbers; "" for a Boolean).
    pub unit: &'static str,
    pub description: &'static str,
    /// Default, where it is the same for every configuration (the law constants); `None`
    /// where it comes from a preset or the packaged track.
    pub default: Option<f64>,
    /// Allowed values; Int makes it an Integer, Bool a Boolean.
    pub range: Range,
    /// May change while running (from the next passage on); set through
    /// [`crate::model::Model::set_tunable`].
    pub tunable: bool,
    /// Where the default comes from.
    pub source: &'static str,
    pub get: fn(&P) -> f64,
    pub set: fn(&mut P, f64),
}

impl<P> ParamSpec<P> {
    /// A whole number (codes, counts).
    pub fn integer(&self) -> bool {
        matches!(self.range, Range::Int(..))
    }

    /// The allowed values in words, with the unit (used in error messages).
    pub fn expected(&self) -> String {
        if self.unit.is_empty() {
            self.range.describe()
        } else {
            format!("{} ({})", self.range.describe(), self.unit)
        }
    }

    /// Ok if `value` is allowed.
    pub fn check(&self, value: f64) -> Result<()> {
        if self.range.accepts(value) {
            Ok(())
        } else {
            Err(Error::invalid(self.name, value, self.expected()))
        }
    }

    /// Checks `value`, then sets it.
    pub fn set_checked(&self, part: &mut P, value: f64) -> Result<()> {
        self.check(value)?;
        (self.set)(part, value);
        Ok(())
    }
}

/// Checks every entry of `spec` against `part`'s value (the first refusal is returned).
pub fn check_all<P>(spec: &[ParamSpec<P>], part: &P) -> Result<()> {
    spec.iter().try_for_each(|s| s.check((s.get)(part)))
}

/// The entry named `name`.
pub fn find<'a, P>(spec: &'a [ParamSpec<P>], name: &str) -> Option<&'a ParamSpec<P>> {
    spec.iter().find(|s| s.name == name)
}

/// A fixed Real entry with no preset-independent default (the common case).
#[macro_export]
#[doc(hidden)]
macro_rules! param {
    ($name:expr, $unit:expr, $range:expr, $desc:expr, $src:expr, $get:expr, $set:expr) => {
        $crate::params::ParamSpec {
            name: $name,
            unit: $unit,
            description: $desc,
            default: None,
            range: $range,
            tunable: false,
            source: $src,
            get: $get,
            set: $set,
        }
    };
}
