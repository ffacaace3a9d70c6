//! Analytical references for the engine tests (beside the tests, not in the physics
//! crate's API): the linearised vehicle–track model in the frequency domain, an
//! independent check of the time integration (tests/engine/dynamics.rs) and the definition
//! of the P2 resonance used there.
//!
//! Built from the engine's own parts (mesh, assembled track, vehicle matrices) for the
//! as-built track: every trackbed spring in contact, rail-irregularity feedback.

#![allow(clippy::needless_range_loop)] // index loops read like the formulas here

use tracksettle::dynamics::assembly::TrackSystem;
use tracksettle::dynamics::mesh::{Mesh, BW};
use tracksettle::dynamics::Passage;
use tracksettle::vehicle::VehicleParams;
use tracksettle::{Error, Result};

/// Complex numbers for the frequency-domain twin.
pub type C64 = nalgebra::Complex<f64>;

/// Receptance matrix of the whole track (no window) of passage `p` between the points x[0],
/// x[1] at circular frequency ω [m/N]: α_jk = N_jᵀ (K − ω²M + iωC)⁻¹ N_k.
pub fn track_receptance(p: &Passage, x: [f64; 2], omega: f64) -> Result<[[C64; 2]; 2]> {
    let mesh = Mesh::new(p.track(), p.solver());
    let sys = TrackSystem::assemble(p.track(), &mesh);
    let n = mesh.n_dof;
    let w = BW + 1;
    let mut d: Vec<C64> = (0..n * w)
        .map(|i| {
            C64::new(
                sys.k.data[i] - omega * omega * sys.m.data[i],
                omega * sys.c.data[i],
            )
        })
        .collect();
    // complex-symmetric LDLᵀ (no pivoting), same layout as BandedLdl
    for i in 0..n {
        let jmin = i.saturating_sub(BW);
        for j in jmin..i {
            let mut s = d[i * w + (i - j)];
            for k in jmin.max(j.saturating_sub(BW))..j {
                s -= d[i * w + (i - k)] * d[j * w + (j - k)] / d[k * w];
            }
            d[i * w + (i - j)] = s * d[j * w];
        }
        let mut dd = d[i * w];
        for k in jmin..i {
            let l = d[i * w + (i - k)];
            dd -= l * l / d[k * w];
        }
        if !(dd.norm() > 0.0 && dd.re.is_finite() && dd.im.is_finite()) {
            return Err(Error::Numerical(format!(
                "singular dynamic stiffness at ω = {omega}"
            )));
        }
        d[i * w] = C64::new(1.0, 0.0) / dd;
    }
    let solve = |rhs: &mut [C64]| {
        for i in 0..n {
            for k in 1..=BW.min(i) {
                let t = d[i * w + k] * rhs[i - k];
                rhs[i] -= t;
            }
        }
        for i in 0..n {
            rhs[i] *= d[i * w];
        }
        for i in (0..n).rev() {
            for k in 1..=BW.min(n - 1 - i) {
                let t = d[(i + k) * w + k] * rhs[i + k];
                rhs[i] -= t;
            }
        }
    };
    let pts = [mesh.point(x[0]), mesh.point(x[1])];
    let mut out = [[C64::new(0.0, 0.0); 2]; 2];
    let mut g = vec![C64::new(0.0, 0.0); n];
    for kk in 0..2 {
        g.fill(C64::new(0.0, 0.0));
        for b in 0..4 {
            g[pts[kk].dofs[b]] += C64::new(pts[kk].n[b], 0.0);
        }
        solve(&mut g);
        for j in 0..2 {
            out[j][kk] = (0..4).map(|a| g[pts[j].dofs[a]] * pts[j].n[a]).sum();
        }
    }
    Ok(out)
}

/// Receptance of the vehicle at the two wheels for upward contact forces [m/N]
/// (displacement downwards per unit upward force on the wheel, sign included).
pub fn vehicle_receptance(vehicle: &VehicleParams, omega: f64) -> Result<[[C64; 2]; 2]> {
    let vm = vehicle.matrices();
    // Dynamic stiffness D = K − ω²M + iωC (4×4 complex), invert by Gauss–Jordan.
    let mut a = [[C64::new(0.0, 0.0); 4]; 4];
    for r in 0..4 {
        for s in 0..4 {
            a[r][s] = C64::new(vm.k[r][s], omega * vm.c[r][s]);
        }
        a[r][r] -= C64::new(omega * omega * vm.m[r], 0.0);
    }
    let mut inv = [[C64::new(0.0, 0.0); 4]; 4];
    for (i, row) in inv.iter_mut().enumerate() {
        row[i] = C64::new(1.0, 0.0);
    }
    for col in 0..4 {
        let piv = (col..4)
            .max_by(|&x, &y| a[x][col].norm().total_cmp(&a[y][col].norm()))
            .unwrap_or(col);
        if a[piv][col].norm() == 0.0 {
            return Err(Error::Numerical(
                "singular vehicle dynamic stiffness".into(),
            ));
        }
        a.swap(col, piv);
        inv.swap(col, piv);
        let dv = a[col][col];
        for k in 0..4 {
            a[col][k] /= dv;
            inv[col][k] /= dv;
        }
        for r in 0..4 {
            if r != col {
                let f = a[r][col];
                for k in 0..4 {
                    let t = a[col][k];
                    a[r][k] -= f * t;
                    let t = inv[col][k];
                    inv[r][k] -= f * t;
                }
            }
        }
    }
    // Upward force F on wheel j is −F in the downward-positive load vector.
    Ok([[-inv[2][2], -inv[2][3]], [-inv[3][2], -inv[3][3]]])
}

/// Linearised contact-force amplitudes [N per m of irregularity] of passage `p` for a
/// vertical profile r(x) = cos(κx) (downwards positive), leading wheel at `x_lead`, at the
/// passage's speed: the complex amplitude F̂_j such that F_j − P ≈ Re(F̂_j·e^{iκ·x_lead(t)}),
/// from (I/k_H + α_vehicle + α_track)·F̂ = −r̂, r̂ = [1, e^{−iκ·wheelbase}], k_H the Hertz
/// stiffness linearised at the static wheel load.
pub fn linear_contact_response(p: &Passage, x_lead: f64, kappa: f64) -> Result<[C64; 2]> {
    let vehicle = p.vehicle();
    let omega = kappa * p.speed();
    let at = track_receptance(p, [x_lead, x_lead - vehicle.wheelbase], omega)?;
    let av = vehicle_receptance(vehicle, omega)?;
    let kh = vehicle
        .contact
        .linear_stiffness(vehicle.static_wheel_load());
    let mut m = [[C64::new(0.0, 0.0); 2]; 2];
    for j in 0..2 {
        for kk in 0..2 {
            m[j][kk] = at[j][kk] - av[j][kk];
        }
        m[j][j] += C64::new(1.0 / kh, 0.0);
    }
    // δ = z − w − r with z = αv·F (αv from vehicle_receptance, sign included) and
    // w = αt·F; F = kH·δ gives (I/kH + αt − αv)·F = −r.
    let r = [
        C64::new(1.0, 0.0),
        C64::from_polar(1.0, -kappa * vehicle.wheelbase),
    ];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let f0 = -(m[1][1] * r[0] - m[0][1] * r[1]) / det;
    let f1 = -(-m[1][0] * r[0] + m[0][0] * r[1]) / det;
    Ok([f0, f1])
}
