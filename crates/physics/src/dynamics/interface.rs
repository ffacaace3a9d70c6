//! The sleeper–ballast interface feedback ([`FeedbackMode::SleeperBallast`], past the paper:
//! its Section 6): total displacements with self-weight, tension-free trackbed springs whose
//! base is at the sleeper's settlement. In the rail-irregularity mode it is off: all
//! springs active, base = 0, self-weight load 0, self-weight state 0.

use super::assembly::TrackSystem;
use super::banded::BandedLdl;
use super::mesh::{Mesh, BW};
use super::newmark::Newmark;
use super::window::{couple_ahead, couple_behind, Window};
use crate::track::{FeedbackMode, Track, TrackParams};
use crate::{Result, GRAVITY};

/// Attempts at a consistent active set of the tension-free trackbed (interface feedback).
pub const MAX_ACTIVE_SET_ITER: usize = 30;

/// State of the interface: which trackbed springs touch, where their bases are, and the
/// static self-weight state the vehicle-induced response is measured from.
#[derive(Debug, Clone)]
pub struct Interface {
    /// Whether the feedback mode is [`FeedbackMode::SleeperBallast`].
    pub on: bool,
    /// Trackbed springs in contact, per sleeper (all sleepers).
    pub active: Vec<bool>,
    /// Spring base per sleeper (settlement less the as-built pre-compression) [m].
    pub base: Vec<f64>,
    /// Self-weight load vector (consistent rail load, sleepers) [N, N·m].
    pub fg: Vec<f64>,
    /// Static self-weight state without the vehicle, per DOF [m, rad].
    pub u_sw: Vec<f64>,
    /// Trackbed force of that state, per sleeper [N].
    pub fb_sw: Vec<f64>,
    /// Sleeper diagonals of K and C without the trackbed.
    kdiag0: Vec<f64>,
    cdiag0: Vec<f64>,
}

impl Interface {
    pub fn new(track: &Track, mesh: &Mesh, sys: &TrackSystem) -> Self {
        let tp = &track.params;
        let nd = mesh.n_dof;
        let n_sl = mesh.n_sl;
        // Self-weight (used by the interface feedback only): consistent rail load, sleepers.
        let on = track.feedback == FeedbackMode::SleeperBallast;
        let mut fg = vec![0.0; nd];
        if on {
            let q = tp.rail_mass * GRAVITY;
            let le = mesh.le;
            for e in 0..mesh.n_nodes - 1 {
                let (o0, o1) = (mesh.off(e), mesh.off(e + 1));
                fg[o0] += 0.5 * q * le;
                fg[o0 + 1] += q * le * le / 12.0;
                fg[o1] += 0.5 * q * le;
                fg[o1 + 1] -= q * le * le / 12.0;
            }
            for sl in 0..n_sl {
                fg[mesh.dof_s(sl)] += tp.sleeper_mass * GRAVITY;
            }
        }
        let kb = &sys.supports.kb;
        let kdiag0 = (0..n_sl)
            .map(|sl| sys.k.get(mesh.dof_s(sl), mesh.dof_s(sl)) - kb[sl])
            .collect();
        let cdiag0 = (0..n_sl)
            .map(|sl| sys.c.get(mesh.dof_s(sl), mesh.dof_s(sl)) - sys.supports.cb)
            .collect();
        Self {
            on,
            active: vec![true; n_sl],
            base: vec![0.0; n_sl],
            fg,
            u_sw: vec![0.0; nd],
            fb_sw: vec![0.0; n_sl],
            kdiag0,
            cdiag0,
        }
    }

    /// Right-hand-side terms of the self-weight, the spring bases of the window's active
    /// sleepers and the coupling to the (frozen or resting) track outside the window.
    #[inline]
    pub fn add_static_loads(
        &self,
        sys: &TrackSystem,
        mesh: &Mesh,
        win: Window,
        u: &[f64],
        rhs: &mut [f64],
    ) {
        for i in win.d0..win.d1 {
            rhs[i] += self.fg[i];
        }
        for sl in win.first..=win.last {
            if self.active[sl] {
                rhs[mesh.dof_s(sl)] += sys.supports.kb[sl] * self.base[sl];
            }
        }
        couple_behind(&sys.k, u, rhs, win.d0, win.d1);
        couple_ahead(&sys.k, u, rhs, win.d0, win.d1);
    }

    /// Switch every window sleeper whose spring state disagrees with the displacement `x`
    /// (compression ⇔ active). Returns whether any changed (never when the interface is
    /// off). After `MAX_ACTIVE_SET_ITER − 1` attempts the state is accepted as it is (no
    /// chattering).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn update_active_set(
        &mut self,
        sys: &mut TrackSystem,
        keff: &mut [f64],
        newmark: &Newmark,
        mesh: &Mesh,
        win: Window,
        x: &[f64],
        iter: usize,
    ) -> bool {
        if !self.on || iter + 1 >= MAX_ACTIVE_SET_ITER {
            return false;
        }
        let mut changed = false;
        for sl in win.first..=win.last {
            let s = mesh.dof_s(sl);
            let on = x[s] > self.base[sl];
            if on != self.active[sl] {
                self.set_bed(sys, keff, newmark, mesh, sl, on);
                changed = true;
            }
        }
        changed
    }

    /// Trackbed spring and damper of sleeper `sl` on or off, in K, C and K_eff (`keff`: its
    /// band storage).
    pub fn set_bed(
        &mut self,
        sys: &mut TrackSystem,
        keff: &mut [f64],
        newmark: &Newmark,
        mesh: &Mesh,
        sl: usize,
        on: bool,
    ) {
        self.active[sl] = on;
        let s = mesh.dof_s(sl);
        let i = s * (BW + 1);
        sys.k.data[i] = self.kdiag0[sl] + if on { sys.supports.kb[sl] } else { 0.0 };
        sys.c.data[i] = self.cdiag0[sl] + if on { sys.supports.cb } else { 0.0 };
        keff[i] = newmark.effective(sys.k.data[i], sys.m.data[i], sys.c.data[i]);
    }

    /// Spring bases from the settlement (below the as-built level) and the static
    /// self-weight state of the whole track without the vehicle (active set iterated), into
    /// `u_sw` and `fb_sw`. `fac`, `u` and `rhs` are scratch (`u` is left at zero).
    #[allow(clippy::too_many_arguments)]
    pub fn self_weight_state(
        &mut self,
        sys: &mut TrackSystem,
        keff: &mut [f64],
        newmark: &Newmark,
        mesh: &Mesh,
        tp: &TrackParams,
        settlement: &[f64],
        fac: &mut BandedLdl,
        u: &mut [f64],
        rhs: &mut [f64],
    ) -> Result<()> {
        let n_in = mesh.n_in;
        let nm_meas = mesh.n_meas;
        // As built (no settlement) the track is level under its own weight: each spring is
        // pre-compressed by the weight an interior sleeper carries on a level rail, one bay
        // of rail plus the half sleeper (exact for interior supports of a continuous beam on
        // equally spaced level supports; the end effect dies out within the run-in/run-out).
        let w_seat = (tp.rail_mass * tp.sleeper_spacing + tp.sleeper_mass) * GRAVITY;
        for sl in 0..mesh.n_sl {
            let i = sl.saturating_sub(n_in).min(nm_meas - 1);
            self.base[sl] = settlement[i] - w_seat / sys.supports.kb[sl];
        }
        for sl in 0..mesh.n_sl {
            self.set_bed(sys, keff, newmark, mesh, sl, true);
        }
        let nd = mesh.n_dof;
        let whole = Window::whole(mesh);
        u.fill(0.0);
        for iter in 0..MAX_ACTIVE_SET_ITER {
            fac.factor_block(&sys.k, 0, nd)?;
            rhs.fill(0.0);
            self.add_static_loads(sys, mesh, whole, u, rhs);
            fac.solve(rhs);
            if !self.update_active_set(sys, keff, newmark, mesh, whole, rhs, iter) {
                break;
            }
        }
        self.u_sw.copy_from_slice(rhs);
        for sl in 0..mesh.n_sl {
            let s = mesh.dof_s(sl);
            self.fb_sw[sl] = if self.active[sl] {
                sys.supports.kb[sl] * (self.u_sw[s] - self.base[sl])
            } else {
                0.0
            };
        }
        Ok(())
    }

    /// Total trackbed force of sleeper `sl` [N] (spring + damper, none when separated) for
    /// the track state `u`, `v`.
    #[inline]
    pub fn bed_force(
        &self,
        sys: &TrackSystem,
        mesh: &Mesh,
        sl: usize,
        u: &[f64],
        v: &[f64],
    ) -> f64 {
        if self.active[sl] {
            let s = mesh.dof_s(sl);
            sys.supports.kb[sl] * (u[s] - self.base[sl]) + sys.supports.cb * v[s]
        } else {
            0.0
        }
    }
}
