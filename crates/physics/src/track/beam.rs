//! Euler–Bernoulli beam element with Hermite cubic shape functions (two nodes, DOFs
//! w and θ = dw/dx at each; w downwards positive). Standard matrices, e.g. Przemieniecki,
//! "Theory of Matrix Structural Analysis" (1968), or any FE text.

/// Element stiffness, DOF order [w1, θ1, w2, θ2] [N/m, N, N·m].
pub fn stiffness(ei: f64, l: f64) -> [[f64; 4]; 4] {
    let c = ei / (l * l * l);
    let l2 = l * l;
    [
        [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
        [6.0 * l * c, 4.0 * l2 * c, -6.0 * l * c, 2.0 * l2 * c],
        [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
        [6.0 * l * c, 2.0 * l2 * c, -6.0 * l * c, 4.0 * l2 * c],
    ]
}

/// Consistent element mass, DOF order [w1, θ1, w2, θ2].
pub fn mass(m_per_len: f64, l: f64) -> [[f64; 4]; 4] {
    let c = m_per_len * l / 420.0;
    let l2 = l * l;
    [
        [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
        [22.0 * l * c, 4.0 * l2 * c, 13.0 * l * c, -3.0 * l2 * c],
        [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
        [-13.0 * l * c, -3.0 * l2 * c, -22.0 * l * c, 4.0 * l2 * c],
    ]
}

/// Hermite shape functions at ξ = x/l ∈ [0, 1]: w(x) = N·[w1, θ1, w2, θ2].
#[inline]
pub fn shape(xi: f64, l: f64) -> [f64; 4] {
    let x2 = xi * xi;
    let x3 = x2 * xi;
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        l * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        l * (x3 - x2),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_partition_and_rigid_modes() {
        let l = 0.15;
        for i in 0..=10 {
            let xi = i as f64 / 10.0;
            let n = shape(xi, l);
            // rigid translation w = 1, θ = 0
            assert!((n[0] + n[2] - 1.0).abs() < 1e-14);
            // rigid rotation about node 1: w = x, θ = 1
            let w = n[1] + n[2] * l + n[3];
            assert!((w - xi * l).abs() < 1e-14);
        }
        let k = stiffness(6.4e6, l);
        // rigid modes give zero force
        for r in 0..4 {
            let f = k[r][0] + k[r][2];
            let g = k[r][1] + k[r][2] * l + k[r][3];
            assert!(f.abs() < 1e-6 * k[0][0] && g.abs() < 1e-6 * k[0][0]);
        }
        let m = mass(60.3, l);
        let total: f64 = [0, 2].iter().map(|&i| m[i][0] + m[i][2]).sum();
        assert!((total - 60.3 * l).abs() < 1e-12);
    }
}
