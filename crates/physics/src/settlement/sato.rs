//! Sato's law (paper Eqs. 5 and 6, Table 2, Table 3; Sato 1997, ref. \[42\]).
//!
//! * Eq. 5, power form: S_N = a · F^b · c · N, F the peak ballast force of the sleeper end.
//! * Eq. 6, threshold form: S_N = d · (P − P_th)² · e · N for P > P_th (else 0), P the peak
//!   ballast pressure (Eq. 14) and P_th, e per ballast depth (Table 2).
//!
//! Units (not stated in the paper; inferred, PAPER-NOTES): **F in kN, P in kPa, S in mm**.
//! Table 3's "a = 4.365, b = 4" (no units, no c) is read as the product a·c = 4.365·10⁻¹³
//! mm/kN⁴ per cycle: Table 2's b = 4 row gives a·c = 1.839·10⁻¹³ · 2.50 = 4.6·10⁻¹³, and
//! 4.365·10⁻¹³ · 55⁴ kN⁴ · 500 000 ≈ 2.0 mm, the paper's "up to about 2 mm" (Section 5.1).
//! So the default keeps c = 1 and a = 4.365·10⁻¹³; [`SatoParams::table2_row`] gives Table 2's
//! own (a, b, c) rows. Conversions N → kN, Pa → kPa and mm → m are done here only.

use serde::{Deserialize, Serialize};

use crate::{Error, Result};

/// Table 2, upper part: (b, a, c) for Eq. 5.
pub const TABLE2_POWER: [(f64, f64, f64); 4] = [
    (1.0, 1.403e-6, 0.33),
    (2.0, 9.411e-9, 0.66),
    (3.0, 4.382e-11, 1.40),
    (4.0, 1.839e-13, 2.50),
];

/// Table 2, lower part: d for Eq. 6 (one value for all depths).
pub const TABLE2_D: f64 = 2.70e-10;

/// Table 2, lower part: (ballast depth h_b \[m\], P_th \[Pa\], e \[1\]) for Eq. 6.
pub const TABLE2_THRESHOLD: [(f64, f64, f64); 4] = [
    (0.15, 37.5e3, 1.30),
    (0.20, 38.6e3, 1.14),
    (0.25, 39.6e3, 1.00),
    (0.30, 40.6e3, 0.88),
];

/// Which of Sato's two forms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum SatoForm {
    /// Eq. 5, S = a·F^b·c·N (code 0; the form of Table 3 used in the paper's VTI runs).
    #[default]
    Power = 0,
    /// Eq. 6, S = d·(P − P_th)²·e·N for P > P_th (code 1).
    Threshold = 1,
}

impl SatoForm {
    pub fn from_code(code: i32) -> Result<Self> {
        match code {
            0 => Ok(SatoForm::Power),
            1 => Ok(SatoForm::Threshold),
            _ => Err(Error::invalid(
                "settlement.sato.form",
                code,
                "0 (Eq. 5, power form) or 1 (Eq. 6, threshold form)",
            )),
        }
    }
}

/// Sato's constants.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct SatoParams {
    /// Form used (default Eq. 5, as in Table 3).
    pub form: SatoForm,
    /// a of Eq. 5 [mm per cycle per kN^b, with c]; default 4.365·10⁻¹³ (Table 3's a read as a·c).
    pub a: f64,
    /// b of Eq. 5 \[1\]; default 4 (Table 3).
    pub b: f64,
    /// c of Eq. 5 \[1\]; default 1 (Table 3 has no c: its a is the product a·c).
    pub c: f64,
    /// d of Eq. 6 [mm per cycle per kPa²]; default 2.70·10⁻¹⁰ (Table 2).
    pub d: f64,
    /// Ballast depth h_b \[m\] selecting P_th and e of Eq. 6 (Table 2, linear interpolation
    /// between its rows, 0.15–0.30 m); default 0.30 m (UK standard ballast depth under the
    /// sleeper, the deepest row of Table 2).
    pub ballast_depth: f64,
}

impl Default for SatoParams {
    fn default() -> Self {
        Self {
            form: SatoForm::Power,
            a: 4.365e-13,
            b: 4.0,
            c: 1.0,
            d: TABLE2_D,
            ballast_depth: 0.30,
        }
    }
}

impl SatoParams {
    /// Eq. 5 with Table 2's own (a, b, c) row for `b` ∈ {1, 2, 3, 4}.
    pub fn table2_row(b: u32) -> Result<Self> {
        let row = TABLE2_POWER
            .iter()
            .find(|r| r.0 == b as f64)
            .ok_or_else(|| Error::invalid("settlement.sato.b", b, "1, 2, 3 or 4 (Table 2 rows)"))?;
        Ok(Self {
            form: SatoForm::Power,
            a: row.1,
            b: row.0,
            c: row.2,
            ..Self::default()
        })
    }

    /// Eq. 6 for ballast depth `depth` \[m\].
    pub fn threshold_form(depth: f64) -> Self {
        Self {
            form: SatoForm::Threshold,
            ballast_depth: depth,
            ..Self::default()
        }
    }
}

/// (P_th \[Pa\], e \[1\]) at ballast depth `depth` \[m\]: Table 2 interpolated linearly, clamped
/// to its 0.15–0.30 m range (validate() rejects depths outside it).
pub fn threshold_row(depth: f64) -> (f64, f64) {
    let t = &TABLE2_THRESHOLD;
    if depth <= t[0].0 {
        return (t[0].1, t[0].2);
    }
    for w in t.windows(2) {
        let (h0, p0, e0) = w[0];
        let (h1, p1, e1) = w[1];
        if depth <= h1 {
            let s = (depth - h0) / (h1 - h0);
            return (p0 + s * (p1 - p0), e0 + s * (e1 - e0));
        }
    }
    let l = t[t.len() - 1];
    (l.1, l.2)
}

/// Settlement rate dS/dN [m per cycle] for peak ballast force `force` \[N\] (Eq. 5) or peak
/// ballast pressure `pressure` \[Pa\] (Eq. 6).
pub fn rate(p: &SatoParams, force: f64, pressure: f64) -> f64 {
    let rate_mm = match p.form {
        SatoForm::Power => {
            // Unit conversion at the edge: Eq. 5 takes F in kN and gives S in mm.
            let f_kn = force.max(0.0) * 1e-3;
            p.a * f_kn.powf(p.b) * p.c
        }
        SatoForm::Threshold => {
            // Eq. 6 takes P and P_th in kPa and gives S in mm.
            let (pth, e) = threshold_row(p.ballast_depth);
            let excess_kpa = (pressure - pth).max(0.0) * 1e-3;
            p.d * excess_kpa * excess_kpa * e
        }
    };
    rate_mm * 1e-3
}

/// Settlement increment \[m\] of `delta_cycles` cycles: both forms are linear in N, so the
/// increment is the rate times ΔN, independent of the cycles before.
pub fn increment(p: &SatoParams, force: f64, pressure: f64, delta_cycles: f64) -> f64 {
    rate(p, force, pressure) * delta_cycles
}
