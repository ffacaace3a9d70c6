//! Mesh and DOF numbering of the rail and sleepers (paper Section 4.1: the rail a beam of
//! Hermite elements, `elements_per_bay` per sleeper bay, on a support at every sleeper).
//!
//! DOFs are numbered node-wise, [w, θ] per rail node and the sleeper's own DOF s after the
//! rail node on it, so the matrices have half-bandwidth [`BW`].

use super::SolverParams;
use crate::track::{beam, Track};

/// Half-bandwidth with node-wise numbering [w, θ, (s)] per node.
pub const BW: usize = 4;

/// Mesh and DOF numbering of the rail + sleepers.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Elements per bay.
    pub ne: usize,
    /// Sleepers in total (run-in + measured + run-out).
    pub n_sl: usize,
    /// Run-in sleepers (index of the first measured sleeper).
    pub n_in: usize,
    /// Measured sleepers.
    pub n_meas: usize,
    pub n_nodes: usize,
    pub n_dof: usize,
    /// Sleeper spacing, element length \[m\].
    pub a: f64,
    pub le: f64,
    /// x of node 0 (the first run-in sleeper), from the first measured sleeper \[m\].
    pub x0: f64,
}

/// A point on the rail: its element's DOFs [w1, θ1, w2, θ2] and the shape-function values
/// there (the rail's deflection at the point is `n·u[dofs]`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Point {
    pub dofs: [usize; 4],
    pub n: [f64; 4],
}

impl Point {
    /// Value of the field `v` (one value per DOF) at the point.
    #[inline]
    pub fn dot(&self, v: &[f64]) -> f64 {
        (0..4).map(|i| self.n[i] * v[self.dofs[i]]).sum()
    }
}

impl Mesh {
    pub fn new(track: &Track, solver: &SolverParams) -> Self {
        let ne = solver.elements_per_bay;
        let n_in = solver.run_in_sleepers;
        let n_meas = track.n_sleepers();
        let n_sl = n_in + n_meas + solver.run_out_sleepers;
        let n_nodes = (n_sl - 1) * ne + 1;
        let a = track.params.sleeper_spacing;
        Mesh {
            ne,
            n_sl,
            n_in,
            n_meas,
            n_nodes,
            n_dof: 2 * n_nodes + n_sl,
            a,
            le: a / ne as f64,
            x0: -(n_in as f64) * a,
        }
    }

    /// First DOF (w) of rail node `node`.
    #[inline]
    pub fn off(&self, node: usize) -> usize {
        2 * node + node.div_ceil(self.ne)
    }
    /// Deflection DOF of rail node `node`.
    #[inline]
    pub fn dof_w(&self, node: usize) -> usize {
        self.off(node)
    }
    /// DOF of sleeper `sl` (global index).
    #[inline]
    pub fn dof_s(&self, sl: usize) -> usize {
        self.off(sl * self.ne) + 2
    }
    /// Element index and local coordinate ξ of position x (clamped to the rail).
    #[inline]
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let s = ((x - self.x0) / self.le).max(0.0);
        let e = (s.floor() as usize).min(self.n_nodes - 2);
        (e, (s - e as f64).clamp(0.0, 1.0))
    }
    /// First DOF of sleeper `sl_first`'s node and one past the last DOF of sleeper
    /// `sl_last`'s node.
    #[inline]
    pub fn dof_range(&self, sl_first: usize, sl_last: usize) -> (usize, usize) {
        (
            self.off(sl_first * self.ne),
            self.off(sl_last * self.ne) + 3,
        )
    }
    /// The point of the rail at x \[m\] from the first measured sleeper.
    #[inline]
    pub fn point(&self, x: f64) -> Point {
        let (e, xi) = self.locate(x);
        let o0 = self.off(e);
        let o1 = self.off(e + 1);
        Point {
            dofs: [o0, o0 + 1, o1, o1 + 1],
            n: beam::shape(xi, self.le),
        }
    }
    /// Measured sleeper (0-based) nearest to x, if x is within half a bay of one.
    #[inline]
    pub fn nearest_measured(&self, x: f64) -> Option<usize> {
        let sl = ((x - self.x0) / self.a).round();
        if sl >= self.n_in as f64 && sl < (self.n_in + self.n_meas) as f64 {
            Some(sl as usize - self.n_in)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh() -> Mesh {
        let solver = SolverParams {
            elements_per_bay: 3,
            run_in_sleepers: 4,
            run_out_sleepers: 2,
            ..SolverParams::default()
        };
        Mesh::new(&Track::uniform(5, 100e6).unwrap(), &solver)
    }

    #[test]
    fn dofs_number_every_node_and_sleeper_once_within_the_band() {
        let m = mesh();
        assert_eq!((m.n_sl, m.n_nodes), (11, 31));
        let mut seen = vec![0; m.n_dof];
        for node in 0..m.n_nodes {
            seen[m.dof_w(node)] += 1;
            seen[m.dof_w(node) + 1] += 1;
        }
        for sl in 0..m.n_sl {
            seen[m.dof_s(sl)] += 1;
            // the sleeper couples to its rail node's w within the band
            assert!(m.dof_s(sl) - m.dof_w(sl * m.ne) <= BW);
        }
        assert!(seen.iter().all(|&n| n == 1), "{seen:?}");
        // an element's DOFs lie within the band
        for e in 0..m.n_nodes - 1 {
            assert!(m.off(e + 1) + 1 - m.off(e) <= BW, "element {e}");
        }
        assert_eq!(m.dof_range(0, m.n_sl - 1), (0, m.n_dof));
    }

    #[test]
    fn points_and_nearest_sleepers() {
        let m = mesh();
        // measured sleeper 2 is at x = 2a, on node (n_in + 2)·ne
        let x = 2.0 * m.a;
        let pt = m.point(x);
        let w = m.dof_w((m.n_in + 2) * m.ne);
        let at_node: f64 = (0..4).filter(|&i| pt.dofs[i] == w).map(|i| pt.n[i]).sum();
        assert!((at_node - 1.0).abs() < 1e-12, "{pt:?}");
        let mut u = vec![0.0; m.n_dof];
        u[w] = 2.5;
        assert!((pt.dot(&u) - 2.5).abs() < 1e-12);
        assert_eq!(m.nearest_measured(x + 0.4 * m.a), Some(2));
        assert_eq!(m.nearest_measured(x + 0.6 * m.a), Some(3));
        assert_eq!(m.nearest_measured(-0.6 * m.a), None);
        assert_eq!(m.nearest_measured(4.6 * m.a), None);
    }
}
