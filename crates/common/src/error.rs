//! One error type for the library, the CLI and (mapped to fmi2Error) the FMU.
//! Every message names the offending value and what would have been accepted.

use std::fmt::{self, Display};

/// Errors raised anywhere in the library.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A parameter or input outside its physical or documented range.
    #[error("{name} = {value} is out of range: expected {expected}")]
    InvalidParameter {
        name: String,
        value: String,
        expected: String,
    },
    /// A file (track, profile, configuration, FMU) that cannot be read or parsed.
    #[error("{path}: {message}")]
    Input { path: String, message: String },
    /// The numerical solution failed (blow-up, non-finite values, factorisation failure).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// A settlement law reached a state it cannot continue from (e.g. σ ≥ σu).
    #[error("settlement failure: {0}")]
    Settlement(String),
    /// Anything from the FMI import side (the master).
    #[error("FMU: {0}")]
    Fmu(String),
    /// The run was asked to stop (SIGINT) and stopped cleanly: where it stands and how to go on.
    #[error("interrupted {0}")]
    Interrupted(String),
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

pub type Result<T> = std::result::Result<T, Error>;

/// A number as every message prints it: Rust's `{}` (the shortest digits that read back
/// to the same f64) for magnitudes in [1e-5, 1e16), else `{:e}` (equally shortest, in
/// scientific notation), so that 1e308 does not print as 309 digits nor 5e-324 as 324
/// zeros. Ordinary values print exactly as `{}` prints them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// A value as an error message shows it: numbers through [`Num`], anything else as
/// `Display` does.
pub trait Shown {
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn shown(&self) -> String {
        Num(*self).to_string()
    }
}

impl Shown for f32 {
    fn shown(&self) -> String {
        Num(f64::from(*self)).to_string()
    }
}

impl<T: Shown + ?Sized> Shown for &T {
    fn shown(&self) -> String {
        (**self).shown()
    }
}

macro_rules! shown_as_displayed {
    ($($t:ty),*) => {
        $(impl Shown for $t {
            fn shown(&self) -> String {
                self.to_string()
            }
        })*
    };
}

shown_as_displayed!(str, String, Num, i32, i64, u32, u64, usize, bool, char);

impl Error {
    pub fn invalid(
        name: impl Into<String>,
        value: impl Shown,
        expected: impl Into<String>,
    ) -> Self {
        Error::InvalidParameter {
            name: name.into(),
            value: value.shown(),
            expected: expected.into(),
        }
    }
    pub fn input(path: impl Display, message: impl Into<String>) -> Self {
        Error::Input {
            path: path.to_string(),
            message: message.into(),
        }
    }
}

/// `value` must be finite and > 0.
pub fn ensure_positive(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(name, value, "a finite number > 0"))
    }
}

/// `value` must be finite and ≥ 0.
pub fn ensure_non_negative(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(name, value, "a finite number >= 0"))
    }
}

/// `value` must be finite and within [lo, hi].
pub fn ensure_in_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<()> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(Error::invalid(
            name,
            value,
            format!("a finite number in [{lo}, {hi}]"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_shortest_and_never_with_hundreds_of_digits() {
        for (x, shown) in [
            (1e308, "1e308"),
            (-1e300, "-1e300"),
            (f64::MAX, "1.7976931348623157e308"),
            (5e-324, "5e-324"),
            (1.5e-10, "1.5e-10"),
            (1e21, "1e21"),
            (1e16, "1e16"),
            (9999999999999998.0, "9999999999999998"),
            (0.1, "0.1"),
            (1e-5, "0.00001"),
            (1000.0, "1000"),
            (20_000.0, "20000"),
            (123456.789, "123456.789"),
            (0.0, "0"),
            (-2.5, "-2.5"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Num(x).to_string(), shown, "{x:e}");
            assert_eq!(x.shown(), shown);
            if x.is_finite() {
                // Shortest round-trip either way: it reads back to the same bits.
                assert_eq!(shown.parse::<f64>().unwrap().to_bits(), x.to_bits());
            }
        }
        let e = Error::invalid("x", 1e308, "a finite number in [0, 1]");
        assert_eq!(
            e.to_string(),
            "x = 1e308 is out of range: expected a finite number in [0, 1]"
        );
    }
}
