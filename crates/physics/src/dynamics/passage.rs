//! The passage engine: assembly, static start, Newmark stepping with Newton contact, peaks.

use super::banded::{Banded, BandedLdl, FullBand4};
use super::{HistorySample, PassageResult, PassageState, SleeperPeaks, SolverParams, WheelPeaks};
use crate::contact::{hertz_force, hertz_slope};
use crate::track::irregularity::catmull_rom;
use crate::track::{beam, FeedbackMode, Track};
use crate::vehicle::{VehicleParams, SPEED};
use crate::{Error, Result, GRAVITY};

/// Newmark average acceleration.
const BETA: f64 = 0.25;
const GAMMA: f64 = 0.5;
/// Half-bandwidth with node-wise numbering [w, θ, (s)] per node.
const BW: usize = 4;
/// Bays the window runs ahead of its requirement, so it is refactorised every few bays.
const WINDOW_SLACK: usize = 3;
/// Attempts at a consistent active set of the tension-free trackbed (interface feedback).
const MAX_ACTIVE_SET_ITER: usize = 30;
/// Minimum rail length beyond the wheels at the start and end [m].
const END_MARGIN: f64 = 3.0;

/// Mesh and DOF numbering of the rail + sleepers.
#[derive(Debug, Clone)]
struct Mesh {
    /// Elements per bay.
    ne: usize,
    /// Sleepers in total (run-in + measured + run-out).
    n_sl: usize,
    /// Run-in sleepers (index of the first measured sleeper).
    n_in: usize,
    /// Measured sleepers.
    n_meas: usize,
    n_nodes: usize,
    n_dof: usize,
    /// Sleeper spacing, element length [m].
    a: f64,
    le: f64,
    /// x of node 0 (the first run-in sleeper), from the first measured sleeper [m].
    x0: f64,
}

impl Mesh {
    fn new(track: &Track, solver: &SolverParams) -> Self {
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

    /// DOFs integrated per step: the largest window the run can need, or the whole track.
    fn integrated_dofs(&self, solver: &SolverParams, vehicle: &VehicleParams) -> usize {
        if !solver.window {
            return self.n_dof;
        }
        let bays = ((solver.window_ahead + solver.window_behind + vehicle.wheelbase) / self.a)
            .ceil() as usize
            + WINDOW_SLACK
            + 4;
        let (d0, d1) = self.dof_range(0, bays.min(self.n_sl - 1));
        (d1 - d0).min(self.n_dof)
    }

    #[inline]
    fn off(&self, node: usize) -> usize {
        2 * node + node.div_ceil(self.ne)
    }
    #[inline]
    fn dof_w(&self, node: usize) -> usize {
        self.off(node)
    }
    #[inline]
    fn dof_s(&self, sl: usize) -> usize {
        self.off(sl * self.ne) + 2
    }
    /// Element index and local coordinate ξ of position x (clamped to the rail).
    #[inline]
    fn locate(&self, x: f64) -> (usize, f64) {
        let s = ((x - self.x0) / self.le).max(0.0);
        let e = (s.floor() as usize).min(self.n_nodes - 2);
        (e, (s - e as f64).clamp(0.0, 1.0))
    }
    /// First DOF of sleeper `sl`'s node and one past the last DOF of that node.
    #[inline]
    fn dof_range(&self, sl_first: usize, sl_last: usize) -> (usize, usize) {
        (
            self.off(sl_first * self.ne),
            self.off(sl_last * self.ne) + 3,
        )
    }
}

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

/// Contact point: element DOFs and shape-function values.
#[derive(Debug, Clone, Copy, Default)]
struct Point {
    dofs: [usize; 4],
    n: [f64; 4],
}

/// One passage's time integration; reused passage after passage on the same track.
pub struct Passage {
    track: Track,
    vehicle: VehicleParams,
    solver: SolverParams,
    mesh: Mesh,
    /// Trackbed stiffness and damping per sleeper (all sleepers) [N/m, N·s/m].
    kb: Vec<f64>,
    cb: f64,
    kp: f64,
    cp: f64,
    k: Banded,
    m: Banded,
    /// M as full rows for the product in the time loop.
    mfull: FullBand4,
    c: Banded,
    keff: Banded,
    fac: BandedLdl,
    // Newmark constants
    dt: f64,
    n_steps: usize,
    c0: f64,
    c1: f64,
    c2: f64,
    c3: f64,
    c4: f64,
    c5: f64,
    // time and geometry of the passage in progress
    speed: f64,
    next_speed: f64,
    settlement: Vec<f64>,
    next_settlement: Vec<f64>,
    step: usize,
    /// Position of the leading wheel at t = 0 [m].
    x_lead0: f64,
    // window (global sleeper indices, inclusive) and its DOF range
    ws: usize,
    we: usize,
    d0: usize,
    d1: usize,
    // track state
    u: Vec<f64>,
    v: Vec<f64>,
    acc: Vec<f64>,
    // vehicle
    mv: [f64; 4],
    kv: [[f64; 4]; 4],
    cv: [[f64; 4]; 4],
    kv_inv: [[f64; 4]; 4],
    fv: [f64; 4],
    zu: [f64; 4],
    zv: [f64; 4],
    za: [f64; 4],
    force: [f64; 2],
    // Sleeper–ballast interface feedback (FeedbackMode::SleeperBallast): total displacements
    // with self-weight, tension-free trackbed springs whose base is at the sleeper's
    // settlement. In the rail-irregularity mode: interface = false, all springs active,
    // base = 0, fg = 0, u_sw = 0.
    interface: bool,
    active: Vec<bool>,
    base: Vec<f64>,
    fg: Vec<f64>,
    u_sw: Vec<f64>,
    fb_sw: Vec<f64>,
    kdiag0: Vec<f64>,
    cdiag0: Vec<f64>,
    // scratch (never reallocated in the time loop)
    p: Vec<f64>,
    rhs: Vec<f64>,
    /// Cached columns of the factorised window's inverse for the beam DOFs of the nodes the
    /// wheels are on: slot k holds the (w, θ) columns of node `slot_node[k]`.
    cols: Vec<f64>,
    col_cap: usize,
    slot_node: [usize; N_SLOTS],
    slot_used: [usize; N_SLOTS],
    result: PassageResult,
    history_every: usize,
    history: Vec<HistorySample>,
}

/// Column-cache slots (4 nodes are in use at any time).
const N_SLOTS: usize = 6;
const NO_NODE: usize = usize::MAX;

impl Passage {
    /// Assemble and factorise for `track` and `vehicle`; vehicle at the start, in static equilibrium.
    pub fn new(track: &Track, vehicle: &VehicleParams, solver: &SolverParams) -> Result<Self> {
        track.validate()?;
        vehicle.validate()?;
        solver.validate()?;
        let tp = &track.params;
        let mesh = Mesh::new(track, solver);
        let (ne, n_meas, n_in, n_sl, n_nodes, a) = (
            mesh.ne,
            mesh.n_meas,
            mesh.n_in,
            mesh.n_sl,
            mesh.n_nodes,
            mesh.a,
        );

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

        // Trackbed stiffness: run-in/run-out at the measured mean.
        let kmean = track.mean_stiffness();
        let mut kb = vec![kmean; n_sl];
        kb[n_in..n_in + n_meas].copy_from_slice(&track.stiffness);

        // Assembly.
        let nd = mesh.n_dof;
        let mut k = Banded::zeros(nd, BW);
        let mut m = Banded::zeros(nd, BW);
        let mut c = Banded::zeros(nd, BW);
        let ke = beam::stiffness(tp.rail_bending_stiffness, mesh.le);
        let me = beam::mass(tp.rail_mass, mesh.le);
        for e in 0..n_nodes - 1 {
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
        for (sl, &kbs) in kb.iter().enumerate() {
            let w = mesh.dof_w(sl * ne);
            let s = mesh.dof_s(sl);
            k.add(w, w, tp.pad_stiffness);
            k.add(s, s, tp.pad_stiffness + kbs);
            k.add(s, w, -tp.pad_stiffness);
            c.add(w, w, tp.pad_damping);
            c.add(s, s, tp.pad_damping + tp.ballast_damping);
            c.add(s, w, -tp.pad_damping);
            m.add(s, s, tp.sleeper_mass);
        }

        // Self-weight (used by the interface feedback only): consistent rail load, sleepers.
        let interface = track.feedback == FeedbackMode::SleeperBallast;
        let mut fg = vec![0.0; nd];
        if interface {
            let q = tp.rail_mass * GRAVITY;
            let le = mesh.le;
            for e in 0..n_nodes - 1 {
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
        let kdiag0: Vec<f64> = (0..n_sl)
            .map(|sl| k.get(mesh.dof_s(sl), mesh.dof_s(sl)) - kb[sl])
            .collect();
        let cdiag0: Vec<f64> = (0..n_sl)
            .map(|sl| c.get(mesh.dof_s(sl), mesh.dof_s(sl)) - tp.ballast_damping)
            .collect();

        // Vehicle matrices: DOFs [z_b, φ, z_1, z_2]; spring i stretch e_i = z_b + l_i φ − z_i.
        let l = [0.5 * vehicle.wheelbase, -0.5 * vehicle.wheelbase];
        let mut kv = [[0.0; 4]; 4];
        let mut cv = [[0.0; 4]; 4];
        for (i, &li) in l.iter().enumerate() {
            let b = {
                let mut b = [1.0, li, 0.0, 0.0];
                b[2 + i] = -1.0;
                b
            };
            for r in 0..4 {
                for s in 0..4 {
                    kv[r][s] += vehicle.primary_stiffness * b[r] * b[s];
                    cv[r][s] += vehicle.primary_damping * b[r] * b[s];
                }
            }
        }
        let mw = vehicle.wheel_mass();
        let mv = [vehicle.bogie_mass, vehicle.bogie_pitch_inertia, mw, mw];
        let fv = [
            vehicle.body_force() + vehicle.bogie_mass * GRAVITY,
            0.0,
            mw * GRAVITY,
            mw * GRAVITY,
        ];

        let mut p = Self {
            track: track.clone(),
            vehicle: vehicle.clone(),
            solver: solver.clone(),
            kb,
            cb: tp.ballast_damping,
            kp: tp.pad_stiffness,
            cp: tp.pad_damping,
            keff: Banded::zeros(nd, BW),
            fac: BandedLdl::with_capacity(nd, BW),
            mfull: FullBand4::from_banded(&m),
            k,
            m,
            c,
            dt: 0.0,
            n_steps: 0,
            c0: 0.0,
            c1: 0.0,
            c2: 0.0,
            c3: 0.0,
            c4: 0.0,
            c5: 0.0,
            speed: vehicle.speed,
            next_speed: vehicle.speed,
            settlement: vec![0.0; n_meas],
            next_settlement: vec![0.0; n_meas],
            step: 0,
            x_lead0,
            ws: 0,
            we: n_sl - 1,
            d0: 0,
            d1: nd,
            u: vec![0.0; nd],
            v: vec![0.0; nd],
            acc: vec![0.0; nd],
            mv,
            kv,
            cv,
            kv_inv: [[0.0; 4]; 4],
            fv,
            zu: [0.0; 4],
            zv: [0.0; 4],
            za: [0.0; 4],
            force: [0.0; 2],
            p: vec![0.0; nd],
            rhs: vec![0.0; nd],
            interface,
            active: vec![true; n_sl],
            base: vec![0.0; n_sl],
            fg,
            u_sw: vec![0.0; nd],
            fb_sw: vec![0.0; n_sl],
            kdiag0,
            cdiag0,
            cols: Vec::new(),
            col_cap: 0,
            slot_node: [NO_NODE; N_SLOTS],
            slot_used: [0; N_SLOTS],
            history_every: 0,
            history: Vec::new(),
            result: PassageResult::default(),
            mesh,
        };
        // Largest window the run can need (the columns are allocated once).
        p.col_cap = p.mesh.integrated_dofs(solver, vehicle);
        p.cols = vec![0.0; 2 * N_SLOTS * p.col_cap];
        p.set_time_step()?;
        p.restart()?;
        Ok(p)
    }

    /// dt, n_steps and the effective stiffnesses for the current speed.
    fn set_time_step(&mut self) -> Result<()> {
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
        self.dt = dur / n;
        let dt = self.dt;
        self.c0 = 1.0 / (BETA * dt * dt);
        self.c1 = GAMMA / (BETA * dt);
        self.c2 = 1.0 / (BETA * dt);
        self.c3 = 1.0 / (2.0 * BETA) - 1.0;
        self.c4 = GAMMA / BETA - 1.0;
        self.c5 = 0.5 * dt * (GAMMA / BETA - 2.0);
        for i in 0..self.keff.data.len() {
            self.keff.data[i] =
                self.k.data[i] + self.c0 * self.m.data[i] + self.c1 * self.c.data[i];
        }
        let mut kve = [[0.0; 4]; 4];
        for r in 0..4 {
            for s in 0..4 {
                kve[r][s] = self.kv[r][s] + self.c1 * self.cv[r][s];
            }
            kve[r][r] += self.c0 * self.mv[r];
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
            dofs: mesh.integrated_dofs(solver, vehicle),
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
        if self.interface {
            self.self_weight_state()?;
            let (usw, u) = (&self.u_sw, &mut self.u);
            u.copy_from_slice(usw);
        }
        let (xl, xt) = self.wheel_positions(0);
        let (ws, we) = self.window_for(xl, xt);
        self.set_window(ws, we);
        // Static track response to the two static wheel loads P (statically determinate half
        // bogie: each wheel carries P exactly); with the interface feedback, the self-weight
        // too and the tension-free springs iterated to a consistent active set.
        let pw = self.vehicle.static_wheel_load();
        let pts = [self.point(xl), self.point(xt)];
        let (d0, d1) = (self.d0, self.d1);
        for iter in 0..MAX_ACTIVE_SET_ITER {
            self.fac.factor_block(&self.k, d0, d1)?;
            self.rhs[d0..d1].fill(0.0);
            for pt in &pts {
                for i in 0..4 {
                    self.rhs[pt.dofs[i]] += pw * pt.n[i];
                }
            }
            if self.interface {
                self.add_static_loads(d0, d1);
            }
            self.fac.solve(&mut self.rhs[d0..d1]);
            if !(self.interface && self.update_active_set(iter)) {
                break;
            }
        }
        self.u[d0..d1].copy_from_slice(&self.rhs[d0..d1]);
        self.factor_window()?;
        // Vehicle static state.
        let delta0 = self.vehicle.contact.compression(pw);
        let q = 0.5 * self.fv[0];
        let e = q / self.vehicle.primary_stiffness;
        let mut zw = [0.0; 2];
        let x = [xl, xt];
        for j in 0..2 {
            zw[j] = self.dot(&pts[j], 0) + self.profile(x[j]) + delta0;
        }
        let zb1 = zw[0] + e;
        let zb2 = zw[1] + e;
        self.zu = [
            0.5 * (zb1 + zb2),
            (zb1 - zb2) / self.vehicle.wheelbase,
            zw[0],
            zw[1],
        ];
        self.zv = [0.0; 4];
        self.za = [0.0; 4];
        self.force = [pw, pw];
        // Peaks from the initial state.
        // Reuse the peaks' storage from passage to passage.
        self.result.sleepers.clear();
        self.result
            .sleepers
            .resize(self.mesh.n_meas, SleeperPeaks::default());
        self.result.wheels = [WheelPeaks {
            max_force: pw,
            min_force: pw,
        }; 2];
        self.result.loss_of_contact_steps = 0;
        self.result.steps = 0;
        self.history.clear();
        if let Some(n) = self.n_steps.checked_div(self.history_every) {
            self.history.reserve_exact(n + 1);
        }
        self.update_peaks(xl, xt);
        Ok(())
    }

    /// Simulation time one passage takes [s] (= n_steps · dt).
    pub fn duration(&self) -> f64 {
        self.n_steps as f64 * self.dt
    }
    /// Internal time step [s].
    pub fn dt(&self) -> f64 {
        self.dt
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
        (self.mesh.n_dof, self.d1 - self.d0)
    }
    /// Positions of the leading and trailing wheel now [m], from the first measured sleeper.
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
    /// Rail deflection (vehicle-induced) at x now [m].
    pub fn rail_deflection(&self, x: f64) -> f64 {
        let pt = self.point(x);
        self.dot(&pt, 0) - self.dot_vec(&pt, &self.u_sw)
    }
    /// Elastic deflection of measured sleeper i now [m].
    pub fn sleeper_deflection(&self, sleeper: usize) -> f64 {
        let s = self.mesh.dof_s(sleeper + self.mesh.n_in);
        self.u[s] - self.u_sw[s]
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
        let (ws, we) = self.window_for(xl, xt);
        if ws > self.ws || we > self.we {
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
        let (d0, d1) = (self.d0, self.d1);
        let (c0, c1, c2, c3, c4, c5) = (self.c0, self.c1, self.c2, self.c3, self.c4, self.c5);
        // Right-hand side: M·(c0 u + c2 v + c3 a) + C·(c1 u + c4 v + c5 a), block d0..d1.
        for i in d0..d1 {
            self.p[i] = c0 * self.u[i] + c2 * self.v[i] + c3 * self.acc[i];
        }
        self.mfull.mul_block(&self.p, &mut self.rhs, d0, d1);
        // Dampers: the pad between rail node and sleeper, the trackbed under the sleeper.
        let ne = self.mesh.ne;
        for sl in self.ws..=self.we {
            let s = self.mesh.dof_s(sl);
            let w = s - 2;
            debug_assert_eq!(w, self.mesh.dof_w(sl * ne));
            let qs = c1 * self.u[s] + c4 * self.v[s] + c5 * self.acc[s];
            let qw = c1 * self.u[w] + c4 * self.v[w] + c5 * self.acc[w];
            let fp = self.cp * (qw - qs);
            let cb = if self.active[sl] { self.cb } else { 0.0 };
            self.rhs[w] += fp;
            self.rhs[s] += cb * qs - fp;
        }
        if self.interface {
            // self-weight, spring bases, and the (non-zero) track outside the window
            self.add_static_loads(d0, d1);
        } else {
            // Frozen DOFs behind the window act through their static coupling.
            for i in d0..(d0 + BW).min(d1) {
                for j in i.saturating_sub(BW)..d0 {
                    self.rhs[i] -= self.k.get(i, j) * self.u[j];
                }
            }
        }
        self.fac.solve4(&mut self.rhs[d0..d1]);
        // Contact points and the inverse's columns for their element DOFs.
        let pts = [self.point(xl), self.point(xt)];
        let e = [self.mesh.locate(xl).0, self.mesh.locate(xt).0];
        let nodes = [e[0], e[0] + 1, e[1], e[1] + 1];
        let mut slot = [0usize; 4];
        for m in 0..4 {
            slot[m] = self.ensure_node(nodes[m], &nodes);
        }
        let cap = self.col_cap;
        // Column of the inverse for wheel k's local DOF b (w1, θ1, w2, θ2 of its element).
        let col_off = |k: usize, b: usize| (2 * slot[2 * k + b / 2] + b % 2) * cap;
        let mut gm = [[0.0; 2]; 2];
        for j in 0..2 {
            for kk in 0..2 {
                let mut g = 0.0;
                for b in 0..4 {
                    let off = col_off(kk, b);
                    let mut t = 0.0;
                    for a in 0..4 {
                        t += pts[j].n[a] * self.cols[off + pts[j].dofs[a] - d0];
                    }
                    g += pts[kk].n[b] * t;
                }
                gm[j][kk] = g;
            }
        }
        let wp = [
            self.dot_vec(&pts[0], &self.rhs),
            self.dot_vec(&pts[1], &self.rhs),
        ];
        // Vehicle prediction without contact forces.
        let mut rv = self.fv;
        for r in 0..4 {
            rv[r] += self.mv[r] * (c0 * self.zu[r] + c2 * self.zv[r] + c3 * self.za[r]);
            for s in 0..4 {
                rv[r] += self.cv[r][s] * (c1 * self.zu[s] + c4 * self.zv[s] + c5 * self.za[s]);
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
        let f = self.solve_contact(dp, am)?;
        // Track displacement: prediction plus the contact loads' responses, one pass over
        // the 8 columns (same operation order per entry as 8 separate axpys).
        let nw = d1 - d0;
        let mut coef = [0.0; 8];
        let mut offs = [0usize; 8];
        for k in 0..2 {
            for b in 0..4 {
                coef[4 * k + b] = f[k] * pts[k].n[b];
                offs[4 * k + b] = col_off(k, b);
            }
        }
        {
            let cl: [&[f64]; 8] = std::array::from_fn(|m| &self.cols[offs[m]..offs[m] + nw]);
            for (i, r) in self.rhs[d0..d1].iter_mut().enumerate() {
                let mut x = *r;
                for m in 0..8 {
                    x += coef[m] * cl[m][i];
                }
                *r = x;
            }
        }
        if self.interface && self.update_active_set(iter) {
            self.factor_window()?;
            return Ok(false);
        }
        let dt = self.dt;
        let u = &mut self.u[d0..d1];
        let v = &mut self.v[d0..d1];
        let acc = &mut self.acc[d0..d1];
        for (((un, ui), vi), ai) in self.rhs[d0..d1]
            .iter()
            .zip(u.iter_mut())
            .zip(v.iter_mut())
            .zip(acc.iter_mut())
        {
            let an = c0 * (un - *ui) - c2 * *vi - c3 * *ai;
            *vi += dt * ((1.0 - GAMMA) * *ai + GAMMA * an);
            *ai = an;
            *ui = *un;
        }
        for r in 0..4 {
            let zn = zp[r] - self.kv_inv[r][2] * f[0] - self.kv_inv[r][3] * f[1];
            let an = c0 * (zn - self.zu[r]) - c2 * self.zv[r] - c3 * self.za[r];
            self.zv[r] += self.dt * ((1.0 - GAMMA) * self.za[r] + GAMMA * an);
            self.za[r] = an;
            self.zu[r] = zn;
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

    /// Interface feedback: right-hand-side terms of the self-weight, the spring bases of the
    /// active sleepers and the coupling to the (frozen or resting) track outside d0..d1.
    fn add_static_loads(&mut self, d0: usize, d1: usize) {
        for i in d0..d1 {
            self.rhs[i] += self.fg[i];
        }
        for sl in self.ws..=self.we {
            if self.active[sl] {
                self.rhs[self.mesh.dof_s(sl)] += self.kb[sl] * self.base[sl];
            }
        }
        let n = self.mesh.n_dof;
        for i in d0..(d0 + BW).min(d1) {
            for j in i.saturating_sub(BW)..d0 {
                self.rhs[i] -= self.k.get(i, j) * self.u[j];
            }
        }
        for i in d1.saturating_sub(BW).max(d0)..d1 {
            for j in d1..(i + BW + 1).min(n) {
                self.rhs[i] -= self.k.get(i, j) * self.u[j];
            }
        }
    }

    /// Interface feedback: switch every window sleeper whose spring state disagrees with the
    /// displacement now in `rhs` (compression ⇔ active). Returns whether any changed. After
    /// `MAX_ACTIVE_SET_ITER − 1` attempts the state is accepted as it is (no chattering).
    fn update_active_set(&mut self, iter: usize) -> bool {
        if iter + 1 >= MAX_ACTIVE_SET_ITER {
            return false;
        }
        let mut changed = false;
        for sl in self.ws..=self.we {
            let s = self.mesh.dof_s(sl);
            let on = self.rhs[s] > self.base[sl];
            if on != self.active[sl] {
                self.set_bed(sl, on);
                changed = true;
            }
        }
        changed
    }

    /// Trackbed spring and damper of sleeper `sl` on or off, in K, C and K_eff.
    fn set_bed(&mut self, sl: usize, on: bool) {
        self.active[sl] = on;
        let s = self.mesh.dof_s(sl);
        let i = s * (BW + 1);
        self.k.data[i] = self.kdiag0[sl] + if on { self.kb[sl] } else { 0.0 };
        self.c.data[i] = self.cdiag0[sl] + if on { self.cb } else { 0.0 };
        self.keff.data[i] = self.k.data[i] + self.c0 * self.m.data[i] + self.c1 * self.c.data[i];
    }

    /// Interface feedback: spring bases from the settlement (below the as-built level) and the
    /// static self-weight state
    /// of the whole track without the vehicle (active set iterated), into u_sw and fb_sw.
    fn self_weight_state(&mut self) -> Result<()> {
        let n_in = self.mesh.n_in;
        let nm = self.mesh.n_meas;
        // As built (no settlement) the track is level under its own weight: each spring is
        // pre-compressed by the weight an interior sleeper carries on a level rail, one bay
        // of rail plus the half sleeper (exact for interior supports of a continuous beam on
        // equally spaced level supports; the end effect dies out within the run-in/run-out).
        let tp = &self.track.params;
        let w_seat = (tp.rail_mass * tp.sleeper_spacing + tp.sleeper_mass) * GRAVITY;
        for sl in 0..self.mesh.n_sl {
            let i = sl.saturating_sub(n_in).min(nm - 1);
            self.base[sl] = self.settlement[i] - w_seat / self.kb[sl];
        }
        for sl in 0..self.mesh.n_sl {
            self.set_bed(sl, true);
        }
        let nd = self.mesh.n_dof;
        let (ws, we) = (self.ws, self.we);
        self.ws = 0;
        self.we = self.mesh.n_sl - 1;
        self.u.fill(0.0);
        for iter in 0..MAX_ACTIVE_SET_ITER {
            self.fac.factor_block(&self.k, 0, nd)?;
            self.rhs.fill(0.0);
            self.add_static_loads(0, nd);
            self.fac.solve(&mut self.rhs);
            if !self.update_active_set(iter) {
                break;
            }
        }
        self.ws = ws;
        self.we = we;
        self.u_sw.copy_from_slice(&self.rhs);
        for sl in 0..self.mesh.n_sl {
            let s = self.mesh.dof_s(sl);
            self.fb_sw[sl] = if self.active[sl] {
                self.kb[sl] * (self.u_sw[s] - self.base[sl])
            } else {
                0.0
            };
        }
        Ok(())
    }

    /// Total trackbed force of sleeper `sl` now [N] (spring + damper, none when separated).
    #[inline]
    fn bed_force(&self, sl: usize) -> f64 {
        if self.active[sl] {
            let s = self.mesh.dof_s(sl);
            self.kb[sl] * (self.u[s] - self.base[sl]) + self.cb * self.v[s]
        } else {
            0.0
        }
    }

    /// Newton's method on F = h(δp − A·F), 2 unknowns.
    fn solve_contact(&self, dp: [f64; 2], am: [[f64; 2]; 2]) -> Result<[f64; 2]> {
        let ch = self.vehicle.contact.hertz_constant;
        let tol = 1e-10 * self.vehicle.static_wheel_load();
        let mut f = self.force;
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
                return Ok(f);
            }
        }
        Err(Error::Numerical(format!(
            "contact Newton iteration did not converge at step {}",
            self.step + 1
        )))
    }

    /// All remaining steps of this passage, then its result.
    pub fn run(&mut self) -> Result<PassageResult> {
        while self.step < self.n_steps {
            self.step()?;
        }
        Ok(self.result.clone())
    }

    /// Record a time-history sample every `every` steps (0: none, the default), from the next
    /// [`Passage::restart`] on. The buffer is reserved at restart, so recording allocates
    /// nothing in the time loop. The history is output only, not part of [`PassageState`].
    pub fn set_history(&mut self, every: usize) {
        self.history_every = every;
    }

    /// Samples recorded so far in this passage (t = 0 included).
    pub fn history(&self) -> &[HistorySample] {
        &self.history
    }

    /// Peaks so far in this passage.
    pub fn result(&self) -> &PassageResult {
        &self.result
    }

    /// Contact force of wheel j (0 leading or 1 trailing) now [N].
    pub fn contact_force(&self, wheel: usize) -> f64 {
        self.force.get(wheel).copied().unwrap_or(0.0)
    }

    /// Force from measured sleeper i into the ballast now, vehicle-induced [N].
    pub fn sleeper_force(&self, sleeper: usize) -> f64 {
        if sleeper >= self.mesh.n_meas {
            return 0.0;
        }
        let sl = sleeper + self.mesh.n_in;
        self.bed_force(sl) - self.fb_sw[sl]
    }

    /// Sum of the ballast forces of all sleepers (run-in and run-out included) now [N].
    pub fn total_ballast_force(&self) -> f64 {
        (0..self.mesh.n_sl)
            .map(|sl| self.bed_force(sl) - self.fb_sw[sl])
            .sum()
    }

    /// Rail-pad force of measured sleeper i now [N].
    pub fn pad_force(&self, sleeper: usize) -> f64 {
        if sleeper >= self.mesh.n_meas {
            return 0.0;
        }
        let sl = sleeper + self.mesh.n_in;
        let s = self.mesh.dof_s(sl);
        let w = self.mesh.dof_w(sl * self.mesh.ne);
        self.kp * ((self.u[w] - self.u_sw[w]) - (self.u[s] - self.u_sw[s]))
            + self.cp * (self.v[w] - self.v[s])
    }

    pub fn state(&self) -> PassageState {
        PassageState {
            speed: self.speed,
            next_speed: self.next_speed,
            settlement: self.settlement.clone(),
            next_settlement: self.next_settlement.clone(),
            step: self.step,
            window: [self.ws, self.we],
            u: self.u.clone(),
            v: self.v.clone(),
            a: self.acc.clone(),
            vehicle_u: self.zu,
            vehicle_v: self.zv,
            vehicle_a: self.za,
            force: self.force,
            result: self.result.clone(),
            active: self.active.clone(),
        }
    }

    pub fn set_state(&mut self, st: &PassageState) -> Result<()> {
        let nd = self.mesh.n_dof;
        let nm = self.mesh.n_meas;
        if st.u.len() != nd || st.v.len() != nd || st.a.len() != nd {
            return Err(Error::invalid(
                "passage state",
                format!("{} track DOFs", st.u.len()),
                format!("{nd} (a state of this track)"),
            ));
        }
        if st.settlement.len() != nm
            || st.next_settlement.len() != nm
            || st.result.sleepers.len() != nm
        {
            return Err(Error::invalid(
                "passage state",
                format!("{} sleepers", st.settlement.len()),
                format!("{nm} (a state of this track)"),
            ));
        }
        for (name, v) in [
            ("passage state speed", st.speed),
            ("passage state next speed", st.next_speed),
        ] {
            if !SPEED.range.accepts(v) {
                return Err(Error::invalid(name, v, SPEED.range.describe()));
            }
        }
        if st.window[0] > st.window[1] || st.window[1] >= self.mesh.n_sl {
            return Err(Error::invalid(
                "passage state window",
                format!("{:?}", st.window),
                format!("sleepers within 0..{}", self.mesh.n_sl),
            ));
        }
        let speed_changed = st.speed != self.speed;
        self.speed = st.speed;
        if speed_changed || self.dt == 0.0 {
            self.set_time_step()?;
        }
        if st.step > self.n_steps {
            return Err(Error::invalid(
                "passage state step",
                st.step,
                format!("at most n_steps = {}", self.n_steps),
            ));
        }
        if st.active.len() != self.mesh.n_sl || (!self.interface && st.active.iter().any(|a| !a)) {
            return Err(Error::invalid(
                "passage state active",
                format!("{} sleepers", st.active.len()),
                format!("{} (a state of this track)", self.mesh.n_sl),
            ));
        }
        self.next_speed = st.next_speed;
        self.settlement.copy_from_slice(&st.settlement);
        if self.interface {
            self.self_weight_state()?;
            for (sl, &on) in st.active.iter().enumerate() {
                self.set_bed(sl, on);
            }
        }
        self.next_settlement.copy_from_slice(&st.next_settlement);
        self.step = st.step;
        self.u.copy_from_slice(&st.u);
        self.v.copy_from_slice(&st.v);
        self.acc.copy_from_slice(&st.a);
        self.zu = st.vehicle_u;
        self.zv = st.vehicle_v;
        self.za = st.vehicle_a;
        self.force = st.force;
        self.result = st.result.clone();
        self.set_window(st.window[0], st.window[1]);
        self.factor_window()
    }

    // ---- internals ----

    /// Leading and trailing wheel position after `step` steps.
    #[inline]
    fn wheel_positions(&self, step: usize) -> (f64, f64) {
        let xl = self.x_lead0 + self.speed * (step as f64 * self.dt);
        (xl, xl - self.vehicle.wheelbase)
    }

    /// The sleeper range the window must cover for these wheel positions.
    fn window_for(&self, xl: f64, xt: f64) -> (usize, usize) {
        let last = self.mesh.n_sl - 1;
        if !self.solver.window {
            return (0, last);
        }
        let a = self.mesh.a;
        let lo = ((xt - self.solver.window_behind - self.mesh.x0) / a)
            .floor()
            .max(0.0) as usize;
        let hi = ((xl + self.solver.window_ahead - self.mesh.x0) / a)
            .ceil()
            .max(0.0) as usize;
        (lo.min(last), hi.min(last))
    }

    fn set_window(&mut self, ws: usize, we: usize) {
        self.ws = ws;
        self.we = we;
        let (d0, d1) = self.mesh.dof_range(ws, we);
        self.d0 = d0;
        self.d1 = d1.min(self.mesh.n_dof);
    }

    /// Advance the window to cover (ws, we) with some slack ahead; freeze what drops out.
    fn move_window(&mut self, ws: usize, we: usize) -> Result<()> {
        let last = self.mesh.n_sl - 1;
        let ws = ws.max(self.ws);
        let we = if we > self.we {
            (we + WINDOW_SLACK).min(last)
        } else {
            self.we
        };
        let (old_d0, _) = (self.d0, self.d1);
        self.set_window(ws, we);
        for i in old_d0..self.d0 {
            self.v[i] = 0.0;
            self.acc[i] = 0.0;
        }
        self.factor_window()
    }

    /// Factorise the effective stiffness of the window; the column cache starts empty.
    fn factor_window(&mut self) -> Result<()> {
        if self.d1 - self.d0 > self.col_cap {
            return Err(Error::Numerical(format!(
                "window of {} DOFs exceeds its capacity {}",
                self.d1 - self.d0,
                self.col_cap
            )));
        }
        self.slot_node = [NO_NODE; N_SLOTS];
        self.fac.factor_block(&self.keff, self.d0, self.d1)
    }

    /// Slot holding the inverse's columns for node `node` (computed if missing; `keep` are
    /// the nodes in use this step, never evicted).
    fn ensure_node(&mut self, node: usize, keep: &[usize; 4]) -> usize {
        if let Some(k) = self.slot_node.iter().position(|&n| n == node) {
            self.slot_used[k] = self.step;
            return k;
        }
        let mut best = 0;
        let mut best_age = usize::MAX;
        for k in 0..N_SLOTS {
            if self.slot_node[k] == NO_NODE {
                best = k;
                break;
            }
            if !keep.contains(&self.slot_node[k]) && self.slot_used[k] < best_age {
                best_age = self.slot_used[k];
                best = k;
            }
        }
        let nw = self.d1 - self.d0;
        let cap = self.col_cap;
        let w = self.mesh.dof_w(node);
        for c in 0..2 {
            let col = &mut self.cols[(2 * best + c) * cap..(2 * best + c) * cap + nw];
            col.fill(0.0);
            col[w + c - self.d0] = 1.0;
            self.fac.solve4(col);
        }
        self.slot_node[best] = node;
        self.slot_used[best] = self.step;
        best
    }

    /// Contact point at x.
    #[inline]
    fn point(&self, x: f64) -> Point {
        let (e, xi) = self.mesh.locate(x);
        let o0 = self.mesh.off(e);
        let o1 = self.mesh.off(e + 1);
        Point {
            dofs: [o0, o0 + 1, o1, o1 + 1],
            n: beam::shape(xi, self.mesh.le),
        }
    }

    #[inline]
    fn dot(&self, pt: &Point, _which: usize) -> f64 {
        self.dot_vec(pt, &self.u)
    }

    #[inline]
    fn dot_vec(&self, pt: &Point, v: &[f64]) -> f64 {
        (0..4).map(|i| pt.n[i] * v[pt.dofs[i]]).sum()
    }

    /// Vertical profile the wheel runs on at x: scaled initial irregularity plus settlement
    /// (Catmull–Rom between sleepers, constant beyond the measured ones) [m], down positive.
    fn profile(&self, x: f64) -> f64 {
        if self.interface {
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

    fn update_peaks(&mut self, xl: f64, xt: f64) {
        let n_in = self.mesh.n_in;
        let lo = self.ws.max(n_in);
        let hi = self.we.min(n_in + self.mesh.n_meas - 1);
        let half_as = 0.5 * self.track.params.soffit_area;
        let ne = self.mesh.ne;
        for sl in lo..=hi {
            let s = self.mesh.dof_s(sl);
            let w = self.mesh.dof_w(sl * ne);
            let fb = self.bed_force(sl) - self.fb_sw[sl];
            let fp = self.kp * ((self.u[w] - self.u_sw[w]) - (self.u[s] - self.u_sw[s]))
                + self.cp * (self.v[w] - self.v[s]);
            let defl = self.u[s] - self.u_sw[s];
            let pk = &mut self.result.sleepers[sl - n_in];
            if fb > pk.ballast_force {
                pk.ballast_force = fb;
                pk.ballast_stress = fb / half_as;
            }
            pk.deflection = pk.deflection.max(defl);
            pk.pad_force = pk.pad_force.max(fp);
        }
        let xs = [xl, xt];
        let mut lost = false;
        for j in 0..2 {
            let f = self.force[j];
            let wpk = &mut self.result.wheels[j];
            wpk.max_force = wpk.max_force.max(f);
            wpk.min_force = wpk.min_force.min(f);
            if f <= 0.0 {
                lost = true;
            }
            let sl = ((xs[j] - self.mesh.x0) / self.mesh.a).round();
            if sl >= n_in as f64 && sl < (n_in + self.mesh.n_meas) as f64 {
                let pk = &mut self.result.sleepers[sl as usize - n_in];
                pk.wheel_load = pk.wheel_load.max(f);
            }
        }
        if lost {
            self.result.loss_of_contact_steps += 1;
        }
        self.result.steps = self.step;
        if self.history_every > 0
            && self.step.is_multiple_of(self.history_every)
            && self.history.len() < self.history.capacity()
        {
            let sample = HistorySample {
                t: self.step as f64 * self.dt,
                x_lead: xl,
                contact_force: self.force,
                rail_deflection: [self.rail_deflection(xl), self.rail_deflection(xt)],
                vehicle: self.zu,
            };
            self.history.push(sample);
        }
    }
}

/// Inverse of a 4×4 matrix by Gauss–Jordan with partial pivoting.
fn invert4(mut a: [[f64; 4]; 4]) -> Option<[[f64; 4]; 4]> {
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

/// Complex numbers for the frequency-domain twin.
pub type C64 = nalgebra::Complex<f64>;

/// The linearised model in the frequency domain: an independent check of the time
/// integration (tests/engine_dynamics.rs) and the definition of the P2 resonance used there.
impl Passage {
    /// Receptance matrix of the whole track (no window) between the points x[0], x[1] at
    /// circular frequency ω [m/N]: α_jk = N_jᵀ (K − ω²M + iωC)⁻¹ N_k.
    pub fn track_receptance(&self, x: [f64; 2], omega: f64) -> Result<[[C64; 2]; 2]> {
        let n = self.mesh.n_dof;
        let w = BW + 1;
        let mut d: Vec<C64> = (0..n * w)
            .map(|i| {
                C64::new(
                    self.k.data[i] - omega * omega * self.m.data[i],
                    omega * self.c.data[i],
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
        let pts = [self.point(x[0]), self.point(x[1])];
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
    pub fn vehicle_receptance(&self, omega: f64) -> Result<[[C64; 2]; 2]> {
        // Dynamic stiffness D = K − ω²M + iωC (4×4 complex), invert by Gauss–Jordan.
        let mut a = [[C64::new(0.0, 0.0); 4]; 4];
        for r in 0..4 {
            for s in 0..4 {
                a[r][s] = C64::new(self.kv[r][s], omega * self.cv[r][s]);
            }
            a[r][r] -= C64::new(omega * omega * self.mv[r], 0.0);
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

    /// Linearised contact-force amplitudes [N per m of irregularity] for a vertical profile
    /// r(x) = cos(κx) (downwards positive), leading wheel at `x_lead`, at the passage's speed:
    /// the complex amplitude F̂_j such that F_j − P ≈ Re(F̂_j·e^{iκ·x_lead(t)}), from
    /// (I/k_H + α_vehicle + α_track)·F̂ = −r̂, r̂ = [1, e^{−iκ·wheelbase}], k_H the Hertz
    /// stiffness linearised at the static wheel load.
    pub fn linear_contact_response(&self, x_lead: f64, kappa: f64) -> Result<[C64; 2]> {
        let omega = kappa * self.speed;
        let at = self.track_receptance([x_lead, x_lead - self.vehicle.wheelbase], omega)?;
        let av = self.vehicle_receptance(omega)?;
        let kh = self
            .vehicle
            .contact
            .linear_stiffness(self.vehicle.static_wheel_load());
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
            C64::from_polar(1.0, -kappa * self.vehicle.wheelbase),
        ];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let f0 = -(m[1][1] * r[0] - m[0][1] * r[1]) / det;
        let f1 = -(-m[1][0] * r[0] + m[0][0] * r[1]) / det;
        Ok([f0, f1])
    }
}
