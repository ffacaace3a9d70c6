//! What every crate of the workspace shares (tracksettle-common), and nothing of the FMI or
//! the physics: the one [`error`] type with its range checks, and the settlement statistics
//! both the model (the FMU's `settlementMean/Max/Std`) and the master (its outputs) report.

#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub mod error;

pub use error::{Error, Result};

/// Mean, maximum and population standard deviation of `v` (zeros for an empty slice).
pub fn stats(v: &[f64]) -> (f64, f64, f64) {
    if v.is_empty() {
        return (0.0, 0.0, 0.0);
    }
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let var = v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    (mean, max, var.sqrt())
}
