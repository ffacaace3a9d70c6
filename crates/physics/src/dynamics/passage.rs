//! The passage engine: the parts put together (module docs); the static start, one
//! Newmark step with the coupled contact solve, and the passage's accessors.

use super::assembly::TrackSystem;
use super::banded::{Banded, BandedLdl, FullBand4};
use super::compliance::Compliance;
use super::contact_solve::solve_contact;
use super::interface::{Interface, MAX_ACTIVE_SET_ITER};
use super::mesh::{Mesh, BW};
use super::newmark::{invert4, Newmark};
use super::peaks::Peaks;
use super::window::{couple_behind, integrated_dofs, Window};
use super::{HistorySample, PassageResult, SolverParams};
use crate::track::irregularity::catmull_rom;
use crate::track::Track;
use crate::vehicle::{VehicleMatrices, VehicleParams, SPEED};
use crate::{Error, Result};

/// Minimum rail length beyond the wheels at the start and end [m].
const END_MARGIN: f64 = 3.0;

/// Distance the leading wheel travels in one passage [m].
fn travel(track: &Track, vehicle: &VehicleParams, solver: &SolverParams) -> f64 {
    track.length() + solver.lead_in + solver.lead_out + vehicle.wheelbase
}

/// Internal steps of a passage of `duration` [s] at target step `time_step` [s].
fn steps_per_passage(duration: f64, time_step: f64) -> f64 {
    (duration / time_step).ceil().max(1.0)
}

/// The cost of one passage: `steps` internal steps, each integrating `dofs` track DOFs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassageWork {
    pub steps: f64,
    pub dofs: usize,
}

impl PassageWork {
    /// DOF-steps of one passage (what the time a passage takes is proportional to).
    pub fn dof_steps(&self) -> f64 {
        self.steps * self.dofs as f64
    }
}

/// One passage's time integration; reused passage after passage on the same track.
pub struct Passage {
    pub(super) track: Track,
    pub(super) vehicle: VehicleParams,
    pub(super) solver: SolverParams,
    pub(super) mesh: Mesh,
    /// K, M, C of the track and its supports.
    pub(super) sys: TrackSystem,
    /// M as full rows for the product in the time loop.
    pub(super) mfull: FullBand4,
    pub(super) keff: Banded,
    pub(super) fac: BandedLdl,
    pub(super) newmark: Newmark,
    pub(super) n_steps: usize,
    pub(super) vehicle_mat: VehicleMatrices,
    /// Inverse of the vehicle's effective stiffness.
    pub(super) kv_inv: [[f64; 4]; 4],
    // time and geometry of the passage in progress
    pub(super) speed: f64,
    pub(super) next_speed: f64,
    pub(super) settlement: Vec<f64>,
    pub(super) next_settlement: Vec<f64>,
    pub(super) step: usize,
    /// Position of the leading wheel at t = 0 [m].
    pub(super) x_lead0: f64,
    pub(super) win: Window,
    // track state
    pub(super) u: Vec<f64>,
    pub(super) v: Vec<f64>,
    pub(super) acc: Vec<f64>,
    // vehicle state
    pub(super) zu: [f64; 4],
    pub(super) zv: [f64; 4],
    pub(super) za: [f64; 4],
    pub(super) force: [f64; 2],
    pub(super) iface: Interface,
    // scratch (never reallocated in the time loop)
    pub(super) p: Vec<f64>,
    pub(super) rhs: Vec<f64>,
    pub(super) compliance: Compliance,
    pub(super) peaks: Peaks,
}

impl Passage {
    /// Assemble and factorise for `track` and `vehicle`; vehicle at the start, in static equilibrium.
    pub fn new(track: &Track, vehicle: &VehicleParams, solver: &SolverParams) -> Result<Self> {
        track.validate()?;
        vehicle.validate()?;
        solver.validate()?;
        let mesh = Mesh::new(track, solver);
        let (n_meas, n_in, a) = (mesh.n_meas, mesh.n_in, mesh.a);

        // Start and end positions must leave rail beyond the wheels.
        let x_lead0 = -solver.lead_in;
        let x_trail0 = x_lead0 - vehicle.wheelbase;
        if x_trail0 - mesh.x0 < END_MARGIN {
            let need = ((solver.lead_in + vehicle.wheelbase + END_MARGIN) / a).ceil() as usize;
            return Err(Error::invalid(
                "solver.runInSleepers",
                n_in,
                format!("at least {need} (leadIn + wheelbase + {END_MARGIN} m of rail behind the trailing wheel)"),
            ));
        }
        let x_end = track.length() + solver.run_out_sleepers as f64 * a;
        if x_end - (track.length() + solver.lead_out + vehicle.wheelbase) < END_MARGIN {
            let need = ((solver.lead_out + vehicle.wheelbase + END_MARGIN) / a).ceil() as usize;
            return Err(Error::invalid(
                "solver.runOutSleepers",
                solver.run_out_sleepers,
                format!("at least {need} (leadOut + wheelbase + {END_MARGIN} m of rail ahead of the leading wheel)"),
            ));
        }

        let sys = TrackSystem::assemble(track, &mesh);
        let iface = Interface::new(track, &mesh, &sys);
        let nd = mesh.n_dof;
        let mut p = Self {
            track: track.clone(),
            vehicle: vehicle.clone(),
            solver: solver.clone(),
            keff: Banded::zeros(nd, BW),
            fac: BandedLdl::with_capacity(nd, BW),
            mfull: FullBand4::from_banded(&sys.m),
            sys,
            newmark: Newmark::default(),
            n_steps: 0,
            vehicle_mat: vehicle.matrices(),
            kv_inv: [[0.0; 4]; 4],
            speed: vehicle.speed,
            next_speed: vehicle.speed,
            settlement: vec![0.0; n_meas],
            next_settlement: vec![0.0; n_meas],
            step: 0,
            x_lead0,
            win: Window::whole(&mesh),
            u: vec![0.0; nd],
            v: vec![0.0; nd],
            acc: vec![0.0; nd],
            zu: [0.0; 4],
            zv: [0.0; 4],
            za: [0.0; 4],
            force: [0.0; 2],
            iface,
            p: vec![0.0; nd],
            rhs: vec![0.0; nd],
            // Largest window the run can need (the columns are allocated once).
            compliance: Compliance::new(integrated_dofs(&mesh, solver, vehicle)),
            peaks: Peaks::default(),
            mesh,
        };
        p.set_time_step()?;
        p.restart()?;
        Ok(p)
    }

    /// dt, n_steps and the effective stiffnesses for the current speed.
    pub(super) fn set_time_step(&mut self) -> Result<()> {
        let dur = self.travel() / self.speed;
        let n = steps_per_passage(dur, self.solver.time_step);
        if n > 1e8 {
            return Err(Error::invalid(
                "solver.timeStep",
                self.solver.time_step,
                "a step giving at most 1e8 steps a passage",
            ));
        }
        self.n_steps = n as usize;
        self.newmark = Newmark::new(dur / n);
        let (newmark, sys) = (&self.newmark, &self.sys);
        for i in 0..self.keff.data.len() {
            self.keff.data[i] = newmark.effective(sys.k.data[i], sys.m.data[i], sys.c.data[i]);
        }
        let veh = &self.vehicle_mat;
        let mut kve = [[0.0; 4]; 4];
        for r in 0..4 {
            for s in 0..4 {
                kve[r][s] = veh.k[r][s] + newmark.c1 * veh.c[r][s];
            }
            kve[r][r] += newmark.c0 * veh.m[r];
        }
        self.kv_inv = invert4(kve)
            .ok_or_else(|| Error::Numerical("vehicle effective stiffness is singular".into()))?;
        Ok(())
    }

    /// Distance the leading wheel travels in one passage [m].
    fn travel(&self) -> f64 {
        travel(&self.track, &self.vehicle, &self.solver)
    }

    /// What one passage with these parameters would cost, without assembling anything (so
    /// it can refuse parameters whose passage would take days before memory is spent).
    pub fn work_estimate(
        track: &Track,
        vehicle: &VehicleParams,
        solver: &SolverParams,
    ) -> PassageWork {
        let mesh = Mesh::new(track, solver);
        PassageWork {
            steps: steps_per_passage(
                travel(track, vehicle, solver) / vehicle.speed,
                solver.time_step,
            ),
            dofs: integrated_dofs(&mesh, solver, vehicle),
        }
    }

    /// Sleeper levels (settlement, m, downwards positive, one per measured sleeper) used as
    /// geometry from the next [`Passage::restart`] on.
    pub fn set_settlement(&mut self, settlement: &[f64]) -> Result<()> {
        if settlement.len() != self.mesh.n_meas {
            return Err(Error::invalid(
                "settlement",
                format!("{} values", settlement.len()),
                format!("{} values (one per measured sleeper)", self.mesh.n_meas),
            ));
        }
        for (i, &s) in settlement.iter().enumerate() {
            if !(s.is_finite() && s.abs() <= 1.0) {
                return Err(Error::invalid(
                    format!("sleeper[{}].settlement", i + 1),
                    s,
                    "a finite number in [-1, 1] m",
                ));
            }
        }
        self.next_settlement.copy_from_slice(settlement);
        Ok(())
    }

    /// Change the speed (takes effect at the next restart; changes duration and dt).
    pub fn set_speed(&mut self, speed: f64) -> Result<()> {
        SPEED.check(speed)?;
        self.next_speed = speed;
        Ok(())
    }

    /// With the interface feedback: spring bases and the self-weight state for the
    /// settlement in effect.
    pub(super) fn self_weight_state(&mut self) -> Result<()> {
        self.iface.self_weight_state(
            &mut self.sys,
            &mut self.keff.data,
            &self.newmark,
            &self.mesh,
            &self.track.params,
            &self.settlement,
            &mut self.fac,
            &mut self.u,
            &mut self.rhs,
        )
    }

    /// Vehicle back to the start of the track in static equilibrium; peaks cleared.
    pub fn restart(&mut self) -> Result<()> {
        if self.next_speed != self.speed {
            self.speed = self.next_speed;
            self.set_time_step()?;
        }
        self.settlement.copy_from_slice(&self.next_settlement);
        self.step = 0;
        self.u.fill(0.0);
        self.v.fill(0.0);
        self.acc.fill(0.0);
        if self.iface.on {
            self.self_weight_state()?;
            self.u.copy_from_slice(&self.iface.u_sw);
        }
        let (xl, xt) = self.wheel_positions(0);
        let (ws, we) = Window::required(&self.mesh, &self.solver, xl, xt);
        self.win = Window::new(&self.mesh, ws, we);
        // Static track response to the two static wheel loads P (statically determinate half
        // bogie: each wheel carries P exactly); with the interface feedback, the self-weight
        // too and the tension-free springs iterated to a consistent active set.
        let pw = self.vehicle.static_wheel_load();
        let pts = [self.mesh.point(xl), self.mesh.point(xt)];
        let win = self.win;
        let (d0, d1) = (win.d0, win.d1);
        for iter in 0..MAX_ACTIVE_SET_ITER {
            self.fac.factor_block(&self.sys.k, d0, d1)?;
            self.rhs[d0..d1].fill(0.0);
            for pt in &pts {
                for i in 0..4 {
                    self.rhs[pt.dofs[i]] += pw * pt.n[i];
                }
            }
            if self.iface.on {
                self.iface
                    .add_static_loads(&self.sys, &self.mesh, win, &self.u, &mut self.rhs);
            }
            self.fac.solve(&mut self.rhs[d0..d1]);
            if !self.update_active_set(iter) {
                break;
            }
        }
        self.u[d0..d1].copy_from_slice(&self.rhs[d0..d1]);
        self.factor_window()?;
        // Vehicle static state.
        let delta0 = self.vehicle.contact.compression(pw);
        let mut zw = [0.0; 2];
        let x = [xl, xt];
        for j in 0..2 {
            zw[j] = pts[j].dot(&self.u) + self.profile(x[j]) + delta0;
        }
        self.zu = self.vehicle.static_state(zw);
        self.zv = [0.0; 4];
        self.za = [0.0; 4];
        self.force = [pw, pw];
        // Peaks from the initial state; their storage is reused from passage to passage.
        self.peaks.start(self.mesh.n_meas, pw, self.n_steps);
        self.update_peaks(xl, xt);
        Ok(())
    }

    /// Simulation time one passage takes \[s\] (= n_steps · dt).
    pub fn duration(&self) -> f64 {
        self.n_steps as f64 * self.newmark.dt
    }
    /// Internal time step \[s\].
    pub fn dt(&self) -> f64 {
        self.newmark.dt
    }
    pub fn n_steps(&self) -> usize {
        self.n_steps
    }
    /// Steps taken in this passage so far.
    pub fn steps_done(&self) -> usize {
        self.step
    }
    /// Number of track DOFs (whole track) and of the current window.
    pub fn n_dofs(&self) -> (usize, usize) {
        (self.mesh.n_dof, self.win.dofs())
    }
    /// Positions of the leading and trailing wheel now \[m\], from the first measured sleeper.
    pub fn wheel_x(&self) -> [f64; 2] {
        let (a, b) = self.wheel_positions(self.step);
        [a, b]
    }
    /// Vehicle displacements [z_b, φ, z_1, z_2] now (absolute, downwards positive) [m, rad].
    pub fn vehicle_displacement(&self) -> [f64; 4] {
        self.zu
    }
    /// Vehicle accelerations now.
    pub fn vehicle_acceleration(&self) -> [f64; 4] {
        self.za
    }
    /// Rail deflection (vehicle-induced) at x now \[m\].
    pub fn rail_deflection(&self, x: f64) -> f64 {
        let pt = self.mesh.point(x);
        pt.dot(&self.u) - pt.dot(&self.iface.u_sw)
    }
    /// Elastic deflection of measured sleeper i now \[m\].
    pub fn sleeper_deflection(&self, sleeper: usize) -> f64 {
        self.deflection_of(sleeper + self.mesh.n_in)
    }
    /// Largest |acceleration| over the track DOFs now [m/s², rad/s²] (static checks).
    pub fn max_track_acceleration(&self) -> f64 {
        self.acc.iter().fold(0.0f64, |m, a| m.max(a.abs()))
    }
    /// Parameters this passage was built with.
    pub fn track(&self) -> &Track {
        &self.track
    }
    pub fn vehicle(&self) -> &VehicleParams {
        &self.vehicle
    }
    pub fn solver(&self) -> &SolverParams {
        &self.solver
    }
    /// Speed of the passage in progress [m/s].
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// One internal time step.
    pub fn step(&mut self) -> Result<()> {
        if self.step >= self.n_steps {
            return Err(Error::invalid(
                "passage.step",
                self.step,
                format!(
                    "fewer than n_steps = {} steps: call restart() to begin the next passage",
                    self.n_steps
                ),
            ));
        }
        let (xl, xt) = self.wheel_positions(self.step + 1);
        let (ws, we) = Window::required(&self.mesh, &self.solver, xl, xt);
        if self.win.must_move(ws, we) {
            self.move_window(ws, we)?;
        }
        for iter in 0..MAX_ACTIVE_SET_ITER {
            if self.step_once(xl, xt, iter)? {
                break;
            }
        }
        Ok(())
    }

    /// One attempt at the step; false if the interface's active set changed (and the window
    /// was refactorised), so the step must be redone.
    fn step_once(&mut self, xl: f64, xt: f64, iter: usize) -> Result<bool> {
        let win = self.win;
        let (d0, d1) = (win.d0, win.d1);
        let newmark = self.newmark;
        // Right-hand side: M·(c0 u + c2 v + c3 a) + C·(c1 u + c4 v + c5 a), block d0..d1.
        for i in d0..d1 {
            self.p[i] = newmark.inertia(self.u[i], self.v[i], self.acc[i]);
        }
        self.mfull.mul_block(&self.p, &mut self.rhs, d0, d1);
        // Dampers: the pad between rail node and sleeper, the trackbed under the sleeper.
        let ne = self.mesh.ne;
        let sup = &self.sys.supports;
        for sl in win.first..=win.last {
            let s = self.mesh.dof_s(sl);
            let w = s - 2;
            debug_assert_eq!(w, self.mesh.dof_w(sl * ne));
            let qs = newmark.damping(self.u[s], self.v[s], self.acc[s]);
            let qw = newmark.damping(self.u[w], self.v[w], self.acc[w]);
            let fp = sup.cp * (qw - qs);
            let cb = if self.iface.active[sl] { sup.cb } else { 0.0 };
            self.rhs[w] += fp;
            self.rhs[s] += cb * qs - fp;
        }
        if self.iface.on {
            // self-weight, spring bases, and the (non-zero) track outside the window
            self.iface
                .add_static_loads(&self.sys, &self.mesh, win, &self.u, &mut self.rhs);
        } else {
            couple_behind(&self.sys.k, &self.u, &mut self.rhs, d0, d1);
        }
        self.fac.solve4(&mut self.rhs[d0..d1]);
        // Contact points and the inverse's columns for their element DOFs.
        let pts = [self.mesh.point(xl), self.mesh.point(xt)];
        let e = [self.mesh.locate(xl).0, self.mesh.locate(xt).0];
        let nodes = [e[0], e[0] + 1, e[1], e[1] + 1];
        let mut slot = [0usize; 4];
        for m in 0..4 {
            slot[m] = self
                .compliance
                .ensure_node(nodes[m], &nodes, self.step, &self.fac, &self.mesh, d0, d1);
        }
        // Column of the inverse for wheel k's local DOF b (w1, θ1, w2, θ2 of its element).
        let mut offs = [0usize; 8];
        for k in 0..2 {
            for b in 0..4 {
                offs[4 * k + b] = self.compliance.offset(slot[2 * k + b / 2], b % 2);
            }
        }
        let gm = self.compliance.point_matrix(&pts, &offs, d0);
        let wp = [pts[0].dot(&self.rhs), pts[1].dot(&self.rhs)];
        // Vehicle prediction without contact forces.
        let veh = &self.vehicle_mat;
        let mut rv = veh.f;
        for r in 0..4 {
            rv[r] += veh.m[r] * newmark.inertia(self.zu[r], self.zv[r], self.za[r]);
            for s in 0..4 {
                rv[r] += veh.c[r][s] * newmark.damping(self.zu[s], self.zv[s], self.za[s]);
            }
        }
        let mut zp = [0.0; 4];
        for r in 0..4 {
            zp[r] = (0..4).map(|s| self.kv_inv[r][s] * rv[s]).sum();
        }
        // Contact: δ_j = δp_j − Σ_k A_jk F_k, F_j = C·max(δ_j, 0)^1.5.
        let prof = [self.profile(xl), self.profile(xt)];
        let dp = [zp[2] - wp[0] - prof[0], zp[3] - wp[1] - prof[1]];
        let mut am = [[0.0; 2]; 2];
        for j in 0..2 {
            for kk in 0..2 {
                am[j][kk] = gm[j][kk] + self.kv_inv[2 + j][2 + kk];
            }
        }
        let f = solve_contact(
            self.vehicle.contact.hertz_constant,
            1e-10 * self.vehicle.static_wheel_load(),
            self.force,
            dp,
            am,
        )
        .ok_or_else(|| {
            Error::Numerical(format!(
                "contact Newton iteration did not converge at step {}",
                self.step + 1
            ))
        })?;
        // Track displacement: prediction plus the contact loads' responses, one pass over
        // the 8 columns (same operation order per entry as 8 separate axpys).
        let nw = d1 - d0;
        let mut coef = [0.0; 8];
        for k in 0..2 {
            for b in 0..4 {
                coef[4 * k + b] = f[k] * pts[k].n[b];
            }
        }
        {
            let cols = self.compliance.columns();
            let cl: [&[f64]; 8] = std::array::from_fn(|m| &cols[offs[m]..offs[m] + nw]);
            for (i, r) in self.rhs[d0..d1].iter_mut().enumerate() {
                let mut x = *r;
                for m in 0..8 {
                    x += coef[m] * cl[m][i];
                }
                *r = x;
            }
        }
        if self.update_active_set(iter) {
            self.factor_window()?;
            return Ok(false);
        }
        let u = &mut self.u[d0..d1];
        let v = &mut self.v[d0..d1];
        let acc = &mut self.acc[d0..d1];
        for (((un, ui), vi), ai) in self.rhs[d0..d1]
            .iter()
            .zip(u.iter_mut())
            .zip(v.iter_mut())
            .zip(acc.iter_mut())
        {
            newmark.advance(*un, ui, vi, ai);
        }
        for r in 0..4 {
            let zn = zp[r] - self.kv_inv[r][2] * f[0] - self.kv_inv[r][3] * f[1];
            newmark.advance(zn, &mut self.zu[r], &mut self.zv[r], &mut self.za[r]);
        }
        self.force = f;
        self.step += 1;
        if !(self.zu.iter().all(|z| z.is_finite()) && f[0].is_finite() && f[1].is_finite()) {
            return Err(Error::Numerical(format!(
                "non-finite state at step {}",
                self.step
            )));
        }
        self.update_peaks(xl, xt);
        Ok(true)
    }

    /// Interface feedback: switch the window's trackbed springs to agree with the
    /// displacement now in `rhs`; whether any changed (never in the rail-irregularity mode).
    fn update_active_set(&mut self, iter: usize) -> bool {
        self.iface.update_active_set(
            &mut self.sys,
            &mut self.keff.data,
            &self.newmark,
            &self.mesh,
            self.win,
            &self.rhs,
            iter,
        )
    }

    /// All remaining steps of this passage, then its result.
    pub fn run(&mut self) -> Result<PassageResult> {
        while self.step < self.n_steps {
            self.step()?;
        }
        Ok(self.peaks.result.clone())
    }

    /// Record a time-history sample every `every` steps (0: none, the default), from the next
    /// [`Passage::restart`] on. The buffer is reserved at restart, so recording allocates
    /// nothing in the time loop. The history is output only, not part of
    /// [`PassageState`](super::PassageState).
    pub fn set_history(&mut self, every: usize) {
        self.peaks.set_history(every);
    }

    /// Samples recorded so far in this passage (t = 0 included).
    pub fn history(&self) -> &[HistorySample] {
        self.peaks.history()
    }

    /// Peaks so far in this passage.
    pub fn result(&self) -> &PassageResult {
        &self.peaks.result
    }

    /// Contact force of wheel j (0 leading or 1 trailing) now \[N\].
    pub fn contact_force(&self, wheel: usize) -> f64 {
        self.force.get(wheel).copied().unwrap_or(0.0)
    }

    /// Force from measured sleeper i into the ballast now, vehicle-induced \[N\].
    pub fn sleeper_force(&self, sleeper: usize) -> f64 {
        if sleeper >= self.mesh.n_meas {
            return 0.0;
        }
        self.ballast_force_of(sleeper + self.mesh.n_in)
    }

    /// Sum of the ballast forces of all sleepers (run-in and run-out included) now \[N\].
    pub fn total_ballast_force(&self) -> f64 {
        (0..self.mesh.n_sl)
            .map(|sl| self.ballast_force_of(sl))
            .sum()
    }

    /// Rail-pad force of measured sleeper i now \[N\].
    pub fn pad_force(&self, sleeper: usize) -> f64 {
        if sleeper >= self.mesh.n_meas {
            return 0.0;
        }
        self.pad_force_of(sleeper + self.mesh.n_in)
    }

    // ---- internals ----

    /// Vehicle-induced trackbed force of sleeper `sl` (global index) now [N].
    #[inline]
    fn ballast_force_of(&self, sl: usize) -> f64 {
        self.iface
            .bed_force(&self.sys, &self.mesh, sl, &self.u, &self.v)
            - self.iface.fb_sw[sl]
    }

    /// Vehicle-induced rail-pad force of sleeper `sl` (global index) now [N].
    #[inline]
    fn pad_force_of(&self, sl: usize) -> f64 {
        let s = self.mesh.dof_s(sl);
        let w = self.mesh.dof_w(sl * self.mesh.ne);
        let u_sw = &self.iface.u_sw;
        self.sys.supports.pad_force(
            self.u[w] - u_sw[w],
            self.u[s] - u_sw[s],
            self.v[w],
            self.v[s],
        )
    }

    /// Elastic deflection of sleeper `sl` (global index) now [m].
    #[inline]
    fn deflection_of(&self, sl: usize) -> f64 {
        let s = self.mesh.dof_s(sl);
        self.u[s] - self.iface.u_sw[s]
    }

    /// Leading and trailing wheel position after `step` steps.
    #[inline]
    fn wheel_positions(&self, step: usize) -> (f64, f64) {
        let xl = self.x_lead0 + self.speed * (step as f64 * self.newmark.dt);
        (xl, xl - self.vehicle.wheelbase)
    }

    /// Advance the window to cover (ws, we) with some slack ahead; freeze what drops out.
    fn move_window(&mut self, ws: usize, we: usize) -> Result<()> {
        let old_d0 = self.win.d0;
        self.win = self.win.advanced(&self.mesh, ws, we);
        for i in old_d0..self.win.d0 {
            self.v[i] = 0.0;
            self.acc[i] = 0.0;
        }
        self.factor_window()
    }

    /// Factorise the effective stiffness of the window; the column cache starts empty.
    pub(super) fn factor_window(&mut self) -> Result<()> {
        if self.win.dofs() > self.compliance.capacity() {
            return Err(Error::Numerical(format!(
                "window of {} DOFs exceeds its capacity {}",
                self.win.dofs(),
                self.compliance.capacity()
            )));
        }
        self.compliance.clear();
        self.fac.factor_block(&self.keff, self.win.d0, self.win.d1)
    }

    /// Vertical profile the wheel runs on at x: scaled initial irregularity plus settlement
    /// (Catmull–Rom between sleepers, constant beyond the measured ones) [m], down positive.
    /// With the interface feedback the settlement is in the track itself, not the profile.
    fn profile(&self, x: f64) -> f64 {
        if self.iface.on {
            self.track.irregularity_at(x)
        } else {
            self.track.irregularity_at(x) + self.settlement_at(x)
        }
    }

    fn settlement_at(&self, x: f64) -> f64 {
        let s = &self.settlement;
        let n = s.len();
        let t = x / self.mesh.a;
        if t <= 0.0 {
            return s[0];
        }
        if t >= (n - 1) as f64 {
            return s[n - 1];
        }
        let i = (t.floor() as usize).min(n - 2);
        let f = t - i as f64;
        let p0 = s[i.saturating_sub(1)];
        let p3 = s[(i + 2).min(n - 1)];
        catmull_rom(p0, s[i], s[i + 1], p3, f)
    }

    /// Running peaks (and the history sample, if due) after the step to (xl, xt).
    fn update_peaks(&mut self, xl: f64, xt: f64) {
        let n_in = self.mesh.n_in;
        let lo = self.win.first.max(n_in);
        let hi = self.win.last.min(n_in + self.mesh.n_meas - 1);
        let half_as = 0.5 * self.track.params.soffit_area;
        for sl in lo..=hi {
            let fb = self.ballast_force_of(sl);
            let fp = self.pad_force_of(sl);
            let defl = self.deflection_of(sl);
            self.peaks.sleeper(sl - n_in, fb, defl, fp, half_as);
        }
        let xs = [xl, xt];
        let mut lost = false;
        for j in 0..2 {
            let near = self.mesh.nearest_measured(xs[j]);
            if self.peaks.wheel(j, self.force[j], near) {
                lost = true;
            }
        }
        self.peaks.end_step(self.step, lost);
        if self.peaks.wants_sample(self.step) {
            let sample = HistorySample {
                t: self.step as f64 * self.newmark.dt,
                x_lead: xl,
                contact_force: self.force,
                rail_deflection: [self.rail_deflection(xl), self.rail_deflection(xt)],
                vehicle: self.zu,
            };
            self.peaks.record(sample);
        }
    }
}
