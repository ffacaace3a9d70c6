//! The discrete supports under the rail (paper Section 4.1): at each sleeper a rail pad
//! (spring + damper) between the rail node and the half-sleeper mass, and the trackbed
//! (spring + damper, stiffness per sleeper) from the half sleeper to ground. Run-in and
//! run-out sleepers before and after the measured ones take the measured sleepers' mean
//! trackbed stiffness.

use super::Track;
use crate::dynamics::banded::Banded;

/// Pad and trackbed of every sleeper (run-in + measured + run-out), one rail seat each.
#[derive(Debug, Clone, PartialEq)]
pub struct Supports {
    /// Trackbed stiffness per sleeper, all sleepers [N/m].
    pub kb: Vec<f64>,
    /// Trackbed damping [N·s/m].
    pub cb: f64,
    /// Rail-pad stiffness [N/m] and damping [N·s/m].
    pub kp: f64,
    pub cp: f64,
    /// Half-sleeper mass \[kg\].
    pub sleeper_mass: f64,
}

impl Supports {
    /// The supports of `track` with `run_in` sleepers before and `n_sleepers` in total.
    pub fn new(track: &Track, run_in: usize, n_sleepers: usize) -> Self {
        let tp = &track.params;
        // Trackbed stiffness: run-in/run-out at the measured mean.
        let kmean = track.mean_stiffness();
        let mut kb = vec![kmean; n_sleepers];
        kb[run_in..run_in + track.n_sleepers()].copy_from_slice(&track.stiffness);
        Self {
            kb,
            cb: tp.ballast_damping,
            kp: tp.pad_stiffness,
            cp: tp.pad_damping,
            sleeper_mass: tp.sleeper_mass,
        }
    }

    /// Adds every sleeper's pad, trackbed and sleeper mass to K, C and M; `dofs(sl)` gives
    /// sleeper `sl`'s rail DOF w (the rail node on it) and its sleeper DOF s.
    pub fn assemble(
        &self,
        k: &mut Banded,
        c: &mut Banded,
        m: &mut Banded,
        dofs: impl Fn(usize) -> (usize, usize),
    ) {
        for (sl, &kbs) in self.kb.iter().enumerate() {
            let (w, s) = dofs(sl);
            k.add(w, w, self.kp);
            k.add(s, s, self.kp + kbs);
            k.add(s, w, -self.kp);
            c.add(w, w, self.cp);
            c.add(s, s, self.cp + self.cb);
            c.add(s, w, -self.cp);
            m.add(s, s, self.sleeper_mass);
        }
    }

    /// Rail-pad force \[N\] (spring + damper, compression positive) for rail and sleeper
    /// displacements `w`, `s` \[m\] and velocities `vw`, `vs` [m/s].
    #[inline]
    pub fn pad_force(&self, w: f64, s: f64, vw: f64, vs: f64) -> f64 {
        self.kp * (w - s) + self.cp * (vw - vs)
    }
}
