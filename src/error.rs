//! One error type for the library, the CLI and (mapped to fmi2Error) the FMU.
//! Every message names the offending value and what would have been accepted.

use std::fmt::Display;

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

impl Error {
    pub fn invalid(
        name: impl Into<String>,
        value: impl Display,
        expected: impl Into<String>,
    ) -> Self {
        Error::InvalidParameter {
            name: name.into(),
            value: value.to_string(),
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
