//! Concurrency: 8 instances, each with its own law, ΔN and step pattern, stepping in
//! 8 threads at the same time (a barrier lines them up) give bit for bit the results of
//! running them one after another.

use crate::fmi_common;

use std::sync::{Arc, Barrier};

use fmi_common::*;
use tracksettle::fmi2::ffi::Fmi2Status;
use tracksettle::settlement::LawKind;

struct Sendable(Fmu);
// SAFETY: an instance is used by one thread at a time (FMI's rule); the FMU has no global state.
unsafe impl Send for Sendable {}

#[derive(Clone, Copy)]
struct Job {
    law: LawKind,
    dn: f64,
    /// Communication steps per passage.
    split: usize,
}

fn make(job: Job) -> Fmu {
    let (dir, cfg) = resources(
        "thr",
        &small_params(&[70e6, 90e6, 110e6, 120e6, 130e6], job.law),
    );
    Fmu::new(&dir, &cfg)
}

/// Settlements, peaks and contact forces after 2 passages.
fn run(f: &Fmu, job: Job, barrier: Option<&Barrier>) -> Vec<f64> {
    f.init();
    assert_eq!(f.set_real("cyclesPerPassage", job.dn), Fmi2Status::OK);
    let d = f.real("passageDuration");
    let h = d / job.split as f64;
    let mut t = 0.0;
    if let Some(b) = barrier {
        b.wait();
    }
    for _ in 0..2 * job.split {
        assert_eq!(f.step(t, h), Fmi2Status::OK, "{:?}", f.messages());
        t += h;
    }
    let mut out = f.sleepers("settlement");
    out.extend(f.sleepers("forcePeak"));
    out.push(f.real("wheel[1].contactForce"));
    out.push(f.real("cycles"));
    out
}

#[test]
fn eight_instances_in_eight_threads_equal_eight_in_a_row() {
    let laws = [
        LawKind::Guerin,
        LawKind::Sato,
        LawKind::Frohling,
        LawKind::SemiAnalyticalClosed,
    ];
    let jobs: Vec<Job> = (0..8)
        .map(|k| Job {
            law: laws[k % 4],
            dn: 500.0 * (k + 1) as f64,
            split: 1 + k % 3,
        })
        .collect();
    let sequential: Vec<Vec<f64>> = jobs.iter().map(|j| run(&make(*j), *j, None)).collect();
    let barrier = Arc::new(Barrier::new(jobs.len()));
    let handles: Vec<_> = jobs
        .iter()
        .map(|j| {
            let f = Sendable(make(*j));
            let (j, b) = (*j, barrier.clone());
            std::thread::spawn(move || {
                let f = f;
                run(&f.0, j, Some(&b))
            })
        })
        .collect();
    for (k, (h, want)) in handles.into_iter().zip(&sequential).enumerate() {
        let got = h.join().expect("thread");
        assert_bits_eq(&got, want, &format!("instance {k}"));
    }
    // The jobs differ, so equality is not trivial.
    assert_ne!(sequential[0], sequential[4]);
}
