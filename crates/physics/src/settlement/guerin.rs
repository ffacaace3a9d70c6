//! Guérin's law (paper Eq. 4, Table 3; Guérin 1996, ref. \[28\]).
//!
//! dS/dN = i · d^j with the peak elastic sleeper deflection d. The published constants
//! (i = 1.44·10⁻⁶, j = 2.51) assume **d and S in millimetres** (inferred from the paper's
//! magnitudes, PAPER-NOTES: d ≈ 0.38 mm gives ≈ 0.06 mm after 500 000 cycles, "less than
//! 10 % of Fröhling"). The conversion m → mm and back is done here and nowhere else.

use serde::{Deserialize, Serialize};

/// Guérin's constants.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct GuerinParams {
    /// i of Eq. 4 [mm^(1−j) per cycle]; default 1.44·10⁻⁶ (Eq. 4, Table 3).
    pub coefficient: f64,
    /// j of Eq. 4 \[1\]; default 2.51 (Eq. 4, Table 3).
    pub exponent: f64,
}

impl Default for GuerinParams {
    fn default() -> Self {
        Self {
            coefficient: 1.44e-6,
            exponent: 2.51,
        }
    }
}

/// Settlement rate dS/dN [m per cycle] for a peak elastic sleeper deflection `deflection` \[m\]
/// (downwards positive; an upward or zero peak gives zero).
pub fn rate(p: &GuerinParams, deflection: f64) -> f64 {
    if deflection <= 0.0 {
        return 0.0;
    }
    // Unit conversion at the law's edge: Eq. 4 takes d in mm and gives S in mm.
    let d_mm = deflection * 1e3;
    let rate_mm = p.coefficient * d_mm.powf(p.exponent);
    rate_mm * 1e-3
}

/// Settlement increment \[m\] of `delta_cycles` cycles at constant deflection: Eq. 4 is a rate
/// law, so the increment is the rate times ΔN (independent of the cycles before).
pub fn increment(p: &GuerinParams, deflection: f64, delta_cycles: f64) -> f64 {
    rate(p, deflection) * delta_cycles
}
