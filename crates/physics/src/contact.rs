//! Hertzian wheel–rail contact (paper Section 4.1): F = C·δ^1.5 for δ > 0, F = 0 otherwise
//! (the wheel may lose contact; the engine counts the steps in which it does).

use serde::{Deserialize, Serialize};

use crate::param;
use crate::params::{check_all, ParamSpec, Range};
use crate::Result;

/// Contact parameters.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct ContactParams {
    /// Hertz constant C in F = C·δ^1.5 [N/m^1.5].
    /// Default 8.7e10 N/m^1.5: the usual value for a ≈0.46 m radius wheel on a UIC60 rail
    /// head (PAPER-NOTES; the order of the constants used in VTI studies, e.g. Zhai's
    /// coupled-dynamics model).
    pub hertz_constant: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            hertz_constant: 8.7e10,
        }
    }
}

impl ContactParams {
    /// Every contact parameter (the FMU's `contact.*`).
    pub const SPEC: &'static [ParamSpec<Self>] = &[param!(
        "contact.hertzConstant",
        "N/m1.5",
        Range::Closed(1e8, 1e13),
        "Hertz constant C of F = C*delta^1.5",
        "8.7e10 N/m^1.5 for a ~0.46 m wheel on a UIC60 rail (contact module)",
        |c| c.hertz_constant,
        |c, x| c.hertz_constant = x
    )];

    /// Ranges from [`Self::SPEC`].
    pub fn validate(&self) -> Result<()> {
        check_all(Self::SPEC, self)
    }

    /// Contact force \[N\] at compression δ \[m\].
    #[inline]
    pub fn force(&self, delta: f64) -> f64 {
        hertz_force(self.hertz_constant, delta)
    }

    /// Compression \[m\] that carries force F \[N\] (F ≥ 0).
    pub fn compression(&self, force: f64) -> f64 {
        (force.max(0.0) / self.hertz_constant).powf(2.0 / 3.0)
    }

    /// Linearised contact stiffness at force F [N/m]: dF/dδ = 1.5·C^(2/3)·F^(1/3).
    pub fn linear_stiffness(&self, force: f64) -> f64 {
        1.5 * self.hertz_constant.powf(2.0 / 3.0) * force.max(0.0).cbrt()
    }
}

/// F = C·δ^1.5 for δ > 0, else 0.
#[inline]
pub fn hertz_force(c: f64, delta: f64) -> f64 {
    if delta > 0.0 {
        c * delta * delta.sqrt()
    } else {
        0.0
    }
}

/// dF/dδ = 1.5·C·δ^0.5 for δ > 0, else 0.
#[inline]
pub fn hertz_slope(c: f64, delta: f64) -> f64 {
    if delta > 0.0 {
        1.5 * c * delta.sqrt()
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn hertz_roundtrip_and_slope() {
        let c = ContactParams::default();
        let d = c.compression(98e3);
        assert!((c.force(d) - 98e3).abs() < 1e-6);
        assert_eq!(c.force(-1e-5), 0.0);
        let h = 1e-9;
        let num = (c.force(d + h) - c.force(d - h)) / (2.0 * h);
        assert!((num / c.linear_stiffness(98e3) - 1.0).abs() < 1e-6);
        assert!((hertz_slope(c.hertz_constant, d) / c.linear_stiffness(98e3) - 1.0).abs() < 1e-12);
    }
}
