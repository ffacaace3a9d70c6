//! The two contact forces of a step (module docs, "Integration"): Newton's method on
//! F = h(δp − A·F), h the Hertz law ([`crate::contact`]), δp the wheels' predicted
//! compressions without contact forces, A the contact-point compliances of track and
//! vehicle together.

use crate::contact::{hertz_force, hertz_slope};

/// Newton's method on F = h(δp − A·F), 2 unknowns, from `f` (the forces of the last step),
/// Hertz constant `ch`, until the forces change by at most `tol` [N]; None if it does not
/// converge in 100 iterations.
#[inline]
pub fn solve_contact(
    ch: f64,
    tol: f64,
    mut f: [f64; 2],
    dp: [f64; 2],
    am: [[f64; 2]; 2],
) -> Option<[f64; 2]> {
    for _ in 0..100 {
        let d = [
            dp[0] - am[0][0] * f[0] - am[0][1] * f[1],
            dp[1] - am[1][0] * f[0] - am[1][1] * f[1],
        ];
        let r = [f[0] - hertz_force(ch, d[0]), f[1] - hertz_force(ch, d[1])];
        let s = [hertz_slope(ch, d[0]), hertz_slope(ch, d[1])];
        // J = I + diag(s)·A
        let j00 = 1.0 + s[0] * am[0][0];
        let j01 = s[0] * am[0][1];
        let j10 = s[1] * am[1][0];
        let j11 = 1.0 + s[1] * am[1][1];
        let det = j00 * j11 - j01 * j10;
        let df0 = -(j11 * r[0] - j01 * r[1]) / det;
        let df1 = -(-j10 * r[0] + j00 * r[1]) / det;
        let n0 = (f[0] + df0).max(0.0);
        let n1 = (f[1] + df1).max(0.0);
        let change = (n0 - f[0]).abs().max((n1 - f[1]).abs());
        f = [n0, n1];
        if change <= tol {
            return Some(f);
        }
    }
    None
}
