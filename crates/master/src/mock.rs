//! An analytic twin of the FMU for testing ΔN schedules: settlement with feedback and
//! hardening, whose ODE in N has a closed-form solution.
//!
//! Sleeper i settles at dS/dN = rᵢ·(1 + β·Sᵢ/S_ref)·N₀/(N₀ + N): the rate grows with the
//! sleeper's own settlement (the dynamic-load feedback of the paper, Section 5.1) and decays
//! with N (hardening). Like the FMU, a passage freezes the "load" (the feedback factor) at
//! its value at the start of the passage and integrates the law exactly in N over the ΔN
//! cycles, so the only discretisation error is the frozen feedback, as in the paper's loop.
//! The exact solution is Sᵢ(N) = (S_ref/β)·(exp(β·rᵢ·G(N)/S_ref) − 1), G(N) = N₀·ln(1 + N/N₀).

use serde::{Deserialize, Serialize};

use crate::stepper::{stats, Snapshot, Stepper};
use crate::{Error, Result};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct State {
    settlement: Vec<f64>,
    cycles: f64,
    passages: i64,
}

/// See the module documentation.
#[derive(Debug, Clone)]
pub struct MockStepper {
    /// Initial settlement rate per sleeper [m/cycle].
    pub rate: Vec<f64>,
    /// Feedback strength β [1].
    pub beta: f64,
    /// Settlement scale of the feedback S_ref [m].
    pub s_ref: f64,
    /// Hardening cycle scale N₀ [1].
    pub n0: f64,
    /// Static force per sleeper used for the reported force peaks [N].
    pub force: f64,
    state: State,
    slots: [Option<State>; 2],
    /// Passages run so far, restored ones included (the cost).
    pub passages_run: u64,
    /// When set, `passage` fails once this many passages have been run (tests of
    /// interrupted runs).
    pub fail_after: Option<u64>,
    /// When set to (N, i), a passage that starts at N or later is discarded as the FMU
    /// discards one whose law failed at sleeper i (1-based), in the FMU's words.
    pub law_fails: Option<(f64, usize)>,
    /// What [`Stepper::warnings`] reports.
    pub warnings: Vec<String>,
}

impl MockStepper {
    pub fn new(rate: Vec<f64>, beta: f64, s_ref: f64, n0: f64) -> Self {
        let n = rate.len();
        MockStepper {
            rate,
            beta,
            s_ref,
            n0,
            force: 40e3,
            state: State {
                settlement: vec![0.0; n],
                cycles: 0.0,
                passages: 0,
            },
            slots: [None, None],
            passages_run: 0,
            fail_after: None,
            law_fails: None,
            warnings: Vec::new(),
        }
    }

    /// A small track whose rates vary smoothly from sleeper to sleeper (~1e-8 m/cycle).
    pub fn example(n: usize) -> Self {
        let rate = (0..n)
            .map(|i| 1e-8 * (1.0 + 0.5 * (i as f64 * 0.7).sin()))
            .collect();
        MockStepper::new(rate, 2.0, 1e-3, 1e4)
    }

    fn g_integral(&self, n: f64) -> f64 {
        self.n0 * (1.0 + n / self.n0).ln()
    }

    /// The exact settlement of sleeper `i` after `n` cycles.
    pub fn exact(&self, i: usize, n: f64) -> f64 {
        let e = self.beta * self.rate[i] * self.g_integral(n) / self.s_ref;
        self.s_ref / self.beta * e.exp_m1()
    }

    fn factor(&self, i: usize) -> f64 {
        1.0 + self.beta * self.state.settlement[i] / self.s_ref
    }
}

impl Stepper for MockStepper {
    fn n_sleepers(&self) -> usize {
        self.rate.len()
    }
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }
    fn stiffness(&mut self) -> Result<Vec<f64>> {
        // Softer where the rate is higher, as in the paper's Figure 8 e, f.
        Ok(self.rate.iter().map(|r| 110e6 * 1e-8 / r).collect())
    }
    fn passage(&mut self, delta_n: f64) -> Result<()> {
        if !(delta_n.is_finite() && delta_n >= 0.0) {
            return Err(Error::invalid(
                "cyclesPerPassage",
                delta_n,
                "a finite number >= 0",
            ));
        }
        if let Some(limit) = self.fail_after {
            if self.passages_run >= limit {
                return Err(Error::Fmu(format!(
                    "mock: interrupted after {limit} passages"
                )));
            }
        }
        let n = self.state.cycles;
        if let Some((at, i)) = self.law_fails {
            if n >= at {
                self.passages_run += 1;
                return Err(Error::Settlement(format!(
                    "fmi2DoStep returned fmi2Discard: fmi2DoStep: settlement law failed at 1 sleeper(s) at the end of passage {} (cycles {}): sleeper[{i}]: the law reports failure. The step stopped at t = 1; restore a state saved before the step with fmi2SetFMUstate and continue with a smaller cyclesPerPassage",
                    self.state.passages + 1,
                    n + delta_n
                )));
            }
        }
        let dg = self.g_integral(n + delta_n) - self.g_integral(n);
        for i in 0..self.rate.len() {
            let f = self.factor(i);
            self.state.settlement[i] += self.rate[i] * f * dg;
        }
        self.state.cycles += delta_n;
        self.state.passages += 1;
        self.passages_run += 1;
        Ok(())
    }
    fn save(&mut self, slot: usize) -> Result<()> {
        self.slots[slot] = Some(self.state.clone());
        Ok(())
    }
    fn restore(&mut self, slot: usize) -> Result<()> {
        self.state = self.slots[slot]
            .clone()
            .ok_or_else(|| Error::Fmu(format!("mock: slot {slot} was never saved")))?;
        Ok(())
    }
    fn settlement(&mut self, out: &mut [f64]) -> Result<()> {
        out.copy_from_slice(&self.state.settlement);
        Ok(())
    }
    fn snapshot(&mut self) -> Result<Snapshot> {
        let s = self.state.settlement.clone();
        let (mean, max, std) = stats(&s);
        let force_peak: Vec<f64> = (0..s.len()).map(|i| self.force * self.factor(i)).collect();
        let wheel = force_peak.iter().copied().fold(0.0, f64::max) * 2.0;
        Ok(Snapshot {
            cycles: self.state.cycles,
            passages: self.state.passages,
            deflection_peak: force_peak.iter().map(|f| f / 110e6).collect(),
            force_peak,
            settlement: s,
            mean,
            max,
            std,
            wheel_force: vec![wheel / 2.0, wheel / 2.0],
            wheel_force_peak: Some(wheel),
        })
    }
    fn serialize(&mut self) -> Result<Vec<u8>> {
        postcard::to_allocvec(&self.state).map_err(|e| Error::Fmu(format!("mock: {e}")))
    }
    fn deserialize(&mut self, bytes: &[u8]) -> Result<()> {
        self.state = postcard::from_bytes(bytes).map_err(|e| Error::Fmu(format!("mock: {e}")))?;
        Ok(())
    }
}
