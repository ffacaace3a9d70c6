//! The computational window travelling with the vehicle (module docs, "Computational
//! window"): the sleepers and DOFs integrated, how far they reach around the wheels, and
//! the static coupling of the window to the track outside it.

use super::banded::Banded;
use super::mesh::{Mesh, BW};
use super::SolverParams;
use crate::vehicle::VehicleParams;

/// Bays the window runs ahead of its requirement, so it is refactorised every few bays.
pub const WINDOW_SLACK: usize = 3;

/// The integrated part of the track: sleepers `first..=last` (global indices) and their
/// DOFs `d0..d1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Window {
    pub first: usize,
    pub last: usize,
    pub d0: usize,
    pub d1: usize,
}

impl Window {
    /// Sleepers `first..=last` and their DOFs.
    pub fn new(mesh: &Mesh, first: usize, last: usize) -> Self {
        let (d0, d1) = mesh.dof_range(first, last);
        Self {
            first,
            last,
            d0,
            d1: d1.min(mesh.n_dof),
        }
    }

    /// The whole track.
    pub fn whole(mesh: &Mesh) -> Self {
        Self {
            first: 0,
            last: mesh.n_sl - 1,
            d0: 0,
            d1: mesh.n_dof,
        }
    }

    /// DOFs in the window.
    #[inline]
    pub fn dofs(&self) -> usize {
        self.d1 - self.d0
    }

    /// The sleeper range the window must cover for these wheel positions.
    #[inline]
    pub fn required(mesh: &Mesh, solver: &SolverParams, xl: f64, xt: f64) -> (usize, usize) {
        let last = mesh.n_sl - 1;
        if !solver.window {
            return (0, last);
        }
        let a = mesh.a;
        let lo = ((xt - solver.window_behind - mesh.x0) / a).floor().max(0.0) as usize;
        let hi = ((xl + solver.window_ahead - mesh.x0) / a).ceil().max(0.0) as usize;
        (lo.min(last), hi.min(last))
    }

    /// Whether the window must move to cover sleepers `first..=last`.
    #[inline]
    pub fn must_move(&self, first: usize, last: usize) -> bool {
        first > self.first || last > self.last
    }

    /// The window advanced to cover `first..=last`, with some slack ahead (it never moves
    /// back).
    pub fn advanced(&self, mesh: &Mesh, first: usize, last: usize) -> Self {
        let end = mesh.n_sl - 1;
        let first = first.max(self.first);
        let last = if last > self.last {
            (last + WINDOW_SLACK).min(end)
        } else {
            self.last
        };
        Self::new(mesh, first, last)
    }
}

/// DOFs integrated per step: the largest window the run can need, or the whole track.
pub fn integrated_dofs(mesh: &Mesh, solver: &SolverParams, vehicle: &VehicleParams) -> usize {
    if !solver.window {
        return mesh.n_dof;
    }
    let bays = ((solver.window_ahead + solver.window_behind + vehicle.wheelbase) / mesh.a).ceil()
        as usize
        + WINDOW_SLACK
        + 4;
    let (d0, d1) = mesh.dof_range(0, bays.min(mesh.n_sl - 1));
    (d1 - d0).min(mesh.n_dof)
}

/// Frozen DOFs behind the window act on it through their static coupling:
/// rhs_i −= K_ij u_j for the window's first DOFs i and the DOFs j < d0 in the band.
#[inline]
pub fn couple_behind(k: &Banded, u: &[f64], rhs: &mut [f64], d0: usize, d1: usize) {
    for i in d0..(d0 + BW).min(d1) {
        for j in i.saturating_sub(BW)..d0 {
            rhs[i] -= k.get(i, j) * u[j];
        }
    }
}

/// The track ahead of the window acts on it through its static coupling:
/// rhs_i −= K_ij u_j for the window's last DOFs i and the DOFs j ≥ d1 in the band.
#[inline]
pub fn couple_ahead(k: &Banded, u: &[f64], rhs: &mut [f64], d0: usize, d1: usize) {
    let n = k.n;
    for i in d1.saturating_sub(BW).max(d0)..d1 {
        for j in d1..(i + BW + 1).min(n) {
            rhs[i] -= k.get(i, j) * u[j];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::Track;
    use crate::vehicle::VehiclePreset;

    #[test]
    fn the_window_only_advances_and_stays_within_its_capacity() {
        let track = Track::uniform(40, 100e6).unwrap();
        let vehicle = VehicleParams::preset(VehiclePreset::Class91);
        let solver = SolverParams::default();
        let mesh = Mesh::new(&track, &solver);
        let cap = integrated_dofs(&mesh, &solver, &vehicle);
        assert!(cap < mesh.n_dof);
        let start = -solver.lead_in;
        let (ws, we) = Window::required(&mesh, &solver, start, start - vehicle.wheelbase);
        let mut win = Window::new(&mesh, ws, we);
        let mut moves = 0;
        let end = track.length() + solver.lead_out + vehicle.wheelbase;
        let mut xl = start;
        while xl <= end {
            let (ws, we) = Window::required(&mesh, &solver, xl, xl - vehicle.wheelbase);
            if win.must_move(ws, we) {
                let next = win.advanced(&mesh, ws, we);
                assert!(next.first >= win.first && next.last >= win.last);
                assert!(next.first <= ws && next.last >= we);
                if we > win.last {
                    // the slack ahead
                    assert_eq!(next.last, (we + WINDOW_SLACK).min(mesh.n_sl - 1));
                }
                assert_eq!((next.d0, next.d1), mesh.dof_range(next.first, next.last));
                win = next;
                moves += 1;
            }
            assert!(win.dofs() <= cap, "{win:?} over {cap}");
            xl += 0.01;
        }
        // it moved with the wheels all the way to the end of the rail
        assert!(moves > 0);
        assert_eq!(win.last, mesh.n_sl - 1);
        let whole = SolverParams {
            window: false,
            ..solver
        };
        assert_eq!(
            Window::required(&mesh, &whole, 0.0, 0.0),
            (0, mesh.n_sl - 1)
        );
        assert_eq!(integrated_dofs(&mesh, &whole, &vehicle), mesh.n_dof);
    }
}
