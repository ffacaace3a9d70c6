//! The track's global matrices K, M, C (paper Section 4.1): the rail's beam elements
//! ([`crate::track::beam`]) and the supports ([`crate::track::supports`]), DOFs numbered
//! by the [`Mesh`].

use super::banded::Banded;
use super::mesh::{Mesh, BW};
use crate::track::supports::Supports;
use crate::track::{beam, Track};

/// The assembled track: supports and the banded stiffness, mass and damping matrices.
#[derive(Debug, Clone)]
pub struct TrackSystem {
    pub supports: Supports,
    pub k: Banded,
    pub m: Banded,
    pub c: Banded,
}

impl TrackSystem {
    /// Assemble `track` on `mesh`: rail elements first, then every sleeper's supports.
    pub fn assemble(track: &Track, mesh: &Mesh) -> Self {
        let tp = &track.params;
        let supports = Supports::new(track, mesh.n_in, mesh.n_sl);
        let nd = mesh.n_dof;
        let mut k = Banded::zeros(nd, BW);
        let mut m = Banded::zeros(nd, BW);
        let mut c = Banded::zeros(nd, BW);
        let ke = beam::stiffness(tp.rail_bending_stiffness, mesh.le);
        let me = beam::mass(tp.rail_mass, mesh.le);
        for e in 0..mesh.n_nodes - 1 {
            let d = [
                mesh.off(e),
                mesh.off(e) + 1,
                mesh.off(e + 1),
                mesh.off(e + 1) + 1,
            ];
            for r in 0..4 {
                for s in 0..=r {
                    k.add(d[r], d[s], ke[r][s]);
                    m.add(d[r], d[s], me[r][s]);
                }
            }
        }
        supports.assemble(&mut k, &mut c, &mut m, |sl| {
            (mesh.dof_w(sl * mesh.ne), mesh.dof_s(sl))
        });
        Self { supports, k, m, c }
    }
}
