//! Running peaks of a passage (each measured sleeper's load-cycle amplitude, the wheels'
//! extreme contact forces, loss of contact) and the optional decimated time history.

use super::{HistorySample, PassageResult, SleeperPeaks, WheelPeaks};

/// Peaks so far and the history buffer (reused passage after passage).
#[derive(Debug, Clone, Default)]
pub struct Peaks {
    pub result: PassageResult,
    history_every: usize,
    history: Vec<HistorySample>,
}

impl Peaks {
    /// Record a sample every `every` steps from the next [`Peaks::start`] on (0: none).
    pub fn set_history(&mut self, every: usize) {
        self.history_every = every;
    }

    pub fn history(&self) -> &[HistorySample] {
        &self.history
    }

    /// A new passage of `n_steps` steps over `n_meas` measured sleepers, both wheels at the
    /// static load `pw`. The storage is reused; the history buffer is reserved here, so
    /// recording allocates nothing in the time loop.
    pub fn start(&mut self, n_meas: usize, pw: f64, n_steps: usize) {
        self.result.sleepers.clear();
        self.result.sleepers.resize(n_meas, SleeperPeaks::default());
        self.result.wheels = [WheelPeaks {
            max_force: pw,
            min_force: pw,
        }; 2];
        self.result.loss_of_contact_steps = 0;
        self.result.steps = 0;
        self.history.clear();
        if let Some(n) = n_steps.checked_div(self.history_every) {
            self.history.reserve_exact(n + 1);
        }
    }

    /// Measured sleeper `i` now: ballast force `fb` [N], deflection [m], pad force `fp` [N];
    /// the ballast stress is Eq. 14, σ = Fb / (As/2), with `half_as` = As/2 [m²].
    #[inline]
    pub fn sleeper(&mut self, i: usize, fb: f64, deflection: f64, fp: f64, half_as: f64) {
        let pk = &mut self.result.sleepers[i];
        if fb > pk.ballast_force {
            pk.ballast_force = fb;
            pk.ballast_stress = fb / half_as;
        }
        pk.deflection = pk.deflection.max(deflection);
        pk.pad_force = pk.pad_force.max(fp);
    }

    /// Wheel `j`'s contact force `f` now, `near` the measured sleeper within half a bay of
    /// it (whose dynamic wheel load it is). Returns whether the wheel has lost contact.
    #[inline]
    pub fn wheel(&mut self, j: usize, f: f64, near: Option<usize>) -> bool {
        let wpk = &mut self.result.wheels[j];
        wpk.max_force = wpk.max_force.max(f);
        wpk.min_force = wpk.min_force.min(f);
        if let Some(i) = near {
            let pk = &mut self.result.sleepers[i];
            pk.wheel_load = pk.wheel_load.max(f);
        }
        f <= 0.0
    }

    /// Close step `step`, `lost` whether any wheel had lost contact in it.
    #[inline]
    pub fn end_step(&mut self, step: usize, lost: bool) {
        if lost {
            self.result.loss_of_contact_steps += 1;
        }
        self.result.steps = step;
    }

    /// Whether step `step` is sampled (and the reserved buffer has room).
    #[inline]
    pub fn wants_sample(&self, step: usize) -> bool {
        self.history_every > 0
            && step.is_multiple_of(self.history_every)
            && self.history.len() < self.history.capacity()
    }

    /// Record a sample (after [`Peaks::wants_sample`]).
    #[inline]
    pub fn record(&mut self, sample: HistorySample) {
        self.history.push(sample);
    }
}
