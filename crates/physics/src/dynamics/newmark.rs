//! Newmark average acceleration (β = 1/4, γ = 1/2: unconditionally stable, no numerical
//! damping), displacement form: the constants of one time step and the update of a DOF.

/// Newmark average acceleration.
pub const BETA: f64 = 0.25;
pub const GAMMA: f64 = 0.5;

/// The step dt and the constants of the displacement form:
/// M·a + C·v + K·u = F with a_{n+1} = c0 (u_{n+1} − u_n) − c2 v_n − c3 a_n.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Newmark {
    pub dt: f64,
    pub c0: f64,
    pub c1: f64,
    pub c2: f64,
    pub c3: f64,
    pub c4: f64,
    pub c5: f64,
}

impl Newmark {
    pub fn new(dt: f64) -> Self {
        Self {
            dt,
            c0: 1.0 / (BETA * dt * dt),
            c1: GAMMA / (BETA * dt),
            c2: 1.0 / (BETA * dt),
            c3: 1.0 / (2.0 * BETA) - 1.0,
            c4: GAMMA / BETA - 1.0,
            c5: 0.5 * dt * (GAMMA / BETA - 2.0),
        }
    }

    /// Effective stiffness entry K + c0·M + c1·C.
    #[inline]
    pub fn effective(&self, k: f64, m: f64, c: f64) -> f64 {
        k + self.c0 * m + self.c1 * c
    }

    /// What the mass multiplies on the right-hand side: c0·u + c2·v + c3·a.
    #[inline]
    pub fn inertia(&self, u: f64, v: f64, a: f64) -> f64 {
        self.c0 * u + self.c2 * v + self.c3 * a
    }

    /// What the damping multiplies on the right-hand side: c1·u + c4·v + c5·a.
    #[inline]
    pub fn damping(&self, u: f64, v: f64, a: f64) -> f64 {
        self.c1 * u + self.c4 * v + self.c5 * a
    }

    /// One DOF to its new displacement `un`: acceleration and velocity from the Newmark
    /// relations.
    #[inline]
    pub fn advance(&self, un: f64, u: &mut f64, v: &mut f64, a: &mut f64) {
        let an = self.c0 * (un - *u) - self.c2 * *v - self.c3 * *a;
        *v += self.dt * ((1.0 - GAMMA) * *a + GAMMA * an);
        *a = an;
        *u = un;
    }
}

/// Inverse of a 4×4 matrix by Gauss–Jordan with partial pivoting (the vehicle's effective
/// stiffness).
pub fn invert4(mut a: [[f64; 4]; 4]) -> Option<[[f64; 4]; 4]> {
    let mut inv = [[0.0; 4]; 4];
    for (i, row) in inv.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for col in 0..4 {
        let piv = (col..4).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
        if a[piv][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, piv);
        inv.swap(col, piv);
        let d = a[col][col];
        for k in 0..4 {
            a[col][k] /= d;
            inv[col][k] /= d;
        }
        for r in 0..4 {
            if r != col {
                let f = a[r][col];
                if f != 0.0 {
                    for k in 0..4 {
                        a[r][k] -= f * a[col][k];
                        inv[r][k] -= f * inv[col][k];
                    }
                }
            }
        }
    }
    Some(inv)
}
