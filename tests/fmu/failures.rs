//! Diverging and failing runs: σ reaching σu, a ΔN so large that the settlement
//! blows up, long loss of contact. Each ends in fmi2Discard or fmi2Error with a message,
//! every output stays finite, and the state saved before the failing step restores and
//! the run continues with a smaller ΔN.

use crate::fmi_common;

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::machine::State;
use tracksettle::fmi2::vars::VarType;
use tracksettle::settlement::LawKind;

/// Every Real and Integer variable is readable and every Real is finite.
fn assert_all_finite(f: &Fmu, when: &str) {
    for v in &f.table.vars {
        match v.ty {
            VarType::Real => {
                let x = f.real(&v.name);
                assert!(x.is_finite(), "{when}: {} = {x}", v.name);
            }
            VarType::Integer => {
                let _ = f.integer(&v.name);
            }
            VarType::Boolean => {
                let _ = f.boolean(&v.name);
            }
        }
    }
}

fn last_successful_time(f: &Fmu) -> f64 {
    let mut t = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Fmi2Status::OK
    );
    t
}

#[test]
fn settlement_blow_up_from_a_huge_delta_n_is_an_error_and_recoverable() {
    // Sato's and Guérin's laws grow without bound in N; 1e15 cycles in one update takes the
    // sleepers far beyond anything the engine accepts as a level. (The semi-analytical law
    // shakes down: a huge ΔN is legitimate there.)
    for law in [LawKind::Sato, LawKind::Guerin] {
        let (dir, cfg) = resources("blowup", &small_params(&[60e6, 100e6, 140e6], law));
        let f = Fmu::new(&dir, &cfg);
        f.init();
        let d = f.real("passageDuration");
        assert_eq!(f.step(0.0, d), Fmi2Status::OK);
        let before = f.get_state();
        let settled = f.sleepers("settlement");
        assert_eq!(f.set_real("cyclesPerPassage", 1e15), Fmi2Status::OK);
        f.clear();
        let st = f.step(d, 2.0 * d);
        assert!(
            matches!(st, Fmi2Status::Discard | Fmi2Status::Error),
            "{law:?}: {st:?}: {:?}",
            f.messages()
        );
        assert!(
            f.logs
                .0
                .lock()
                .unwrap()
                .iter()
                .any(|(s, _, m)| *s == st && m.contains("fmi2DoStep") && m.len() > 40),
            "{law:?}: a message with the status: {:?}",
            f.messages()
        );
        assert_all_finite(&f, &format!("{law:?} after the failed step"));
        if st == Fmi2Status::Error {
            assert_eq!(f.state(), State::Error);
            // Rolled back: the outputs are those before the step.
            assert_bits_eq(&f.sleepers("settlement"), &settled, "rolled back");
        } else {
            assert_eq!(f.state(), State::StepFailed);
        }
        // Restore, continue with a sane ΔN: the same as a run that never failed.
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, Fmi2Status::OK);
        assert_eq!(f.state(), State::StepComplete);
        assert_eq!(f.set_real("cyclesPerPassage", 100.0), Fmi2Status::OK);
        assert_eq!(f.step(d, 2.0 * d), Fmi2Status::OK, "{:?}", f.messages());
        assert_eq!(f.integer("passages"), 3);
        let (dir, cfg) = resources("blowup-ref", &small_params(&[60e6, 100e6, 140e6], law));
        let g = Fmu::new(&dir, &cfg);
        g.init();
        assert_eq!(g.step(0.0, d), Fmi2Status::OK);
        assert_eq!(g.set_real("cyclesPerPassage", 100.0), Fmi2Status::OK);
        assert_eq!(g.step(d, 2.0 * d), Fmi2Status::OK);
        assert_bits_eq(
            &f.sleepers("settlement"),
            &g.sleepers("settlement"),
            &format!("{law:?}: recovered run vs clean run"),
        );
    }
}

#[test]
fn sigma_reaching_sigma_u_is_a_discard_and_a_smaller_step_continues() {
    let (dir, cfg) = resources(
        "sigmau",
        &small_params(&[100e6, 60e6, 130e6], LawKind::SemiAnalyticalNumerical),
    );
    let f = Fmu::new(&dir, &cfg);
    assert_eq!(f.set_real("settlement.semi.sigmaT0", 0.0), Fmi2Status::OK);
    assert_eq!(f.set_real("settlement.semi.sigmaU", 1e3), Fmi2Status::OK);
    f.init();
    let d = f.real("passageDuration");
    // Half a passage is fine (no law update yet).
    assert_eq!(f.step(0.0, 0.5 * d), Fmi2Status::OK);
    let before = f.get_state();
    f.clear();
    assert_eq!(f.step(0.5 * d, 2.0 * d), Fmi2Status::Discard);
    assert!(
        f.logged(&["fmi2DoStep", "settlement law failed", "sleeper["]),
        "{:?}",
        f.messages()
    );
    assert!((last_successful_time(&f) - d).abs() < 1e-9 * d);
    assert_all_finite(&f, "after the discard");
    // In StepFailed DoStep is refused, and says so.
    f.clear();
    assert_eq!(f.step(d, d), Fmi2Status::Error);
    assert!(f.logged(&["Illegal call sequence", "StepFailed"]));
    // Back to before the step; a smaller step (within the passage) continues.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, Fmi2Status::OK);
    assert_eq!(f.integer("failedSleepers"), 0);
    assert_eq!(f.set_real("cyclesPerPassage", 1.0), Fmi2Status::OK);
    assert_eq!(f.step(0.5 * d, 0.25 * d), Fmi2Status::OK);
    assert_all_finite(&f, "after recovery");
    // Terminate and Reset from StepFailed are legal.
    assert_eq!(f.step(0.75 * d, d), Fmi2Status::Discard);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::OK);
    assert_eq!(unsafe { fmi2Reset(f.c) }, Fmi2Status::OK);
    f.init();
    assert_eq!(f.step(0.0, d), Fmi2Status::OK, "the packaged sigmaU again");
}

#[test]
fn long_loss_of_contact_is_a_discard() {
    // A rough rail (irregularity × 10) at top speed: the wheels leave the rail for most of
    // the passage. The passage is discarded with a message, outputs stay finite, the state
    // before the step restores.
    let (dir, cfg) = resources(
        "loss",
        &small_params(&[60e6, 60e6, 200e6, 60e6], LawKind::Guerin),
    );
    let f = Fmu::new(&dir, &cfg);
    assert_eq!(f.set_real("track.irregularityScale", 10.0), Fmi2Status::OK);
    assert_eq!(f.set_real("vehicle.speed", 150.0), Fmi2Status::OK);
    f.init();
    let d = f.real("passageDuration");
    let before = f.get_state();
    f.clear();
    assert_eq!(
        f.step(0.0, 3.0 * d),
        Fmi2Status::Discard,
        "{:?}",
        f.messages()
    );
    assert!(
        f.logged(&[
            "fmi2DoStep",
            "long loss of contact",
            "time steps",
            "lossOfContactSteps"
        ]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.state(), State::StepFailed);
    assert_eq!(f.integer("passages"), 1, "stops at the end of the passage");
    assert!((last_successful_time(&f) - d).abs() < 1e-9 * d);
    let lost = f.integer("lossOfContactSteps");
    let n_steps = (d / cfg.params.solver.time_step).round();
    assert!(
        lost as f64 > tracksettle::model::MAX_LOSS_OF_CONTACT_FRACTION * n_steps * 0.9,
        "{lost} of about {n_steps}"
    );
    assert_eq!(f.real("wheel[1].contactForceMin"), 0.0);
    assert_all_finite(&f, "after a passage with long loss of contact");
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.integer("passages"), 0);
    assert_eq!(f.step(0.0, 0.5 * d), Fmi2Status::OK);
    // The same track with the packaged roughness at its own speed never loses contact.
    let (dir, cfg) = resources(
        "loss-ok",
        &small_params(&[60e6, 60e6, 200e6, 60e6], LawKind::Guerin),
    );
    let g = Fmu::new(&dir, &cfg);
    g.init();
    let d = g.real("passageDuration");
    assert_eq!(g.step(0.0, 2.0 * d), Fmi2Status::OK, "{:?}", g.messages());
    assert_eq!(g.integer("lossOfContactSteps"), 0);
}

#[test]
fn a_cycle_count_that_would_overflow_is_an_error_not_an_infinite_output() {
    // cyclesPerPassage = f64::MAX is in its range (>= 0); two passages of it would make
    // `cycles` infinite. Any law: here law 0, which ignores ΔN for the settlement.
    let (dir, cfg) = resources(
        "overflow",
        &small_params(&[60e6, 100e6, 140e6], LawKind::External),
    );
    let f = Fmu::new(&dir, &cfg);
    f.init();
    let d = f.real("passageDuration");
    let start = f.get_state();
    assert_eq!(f.set_real("cyclesPerPassage", f64::MAX), Fmi2Status::OK);
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert_eq!(f.real("cycles"), f64::MAX);
    f.clear();
    assert_eq!(f.step(d, d), Fmi2Status::Error);
    assert!(
        f.logged(&["fmi2DoStep", "cycles", "overflows", "rolled back"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.state(), State::Error);
    assert_all_finite(&f, "after the overflow");
    assert_eq!(f.integer("passages"), 1);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, start) }, Fmi2Status::OK);
    assert_eq!(f.set_real("cyclesPerPassage", 1000.0), Fmi2Status::OK);
    assert_eq!(f.step(0.0, 2.0 * d), Fmi2Status::OK);
    assert_eq!(f.real("cycles"), 2000.0);
}

fn terminated(f: &Fmu) -> bool {
    let mut v: fmi2Boolean = -1;
    let s = unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut v) };
    assert_eq!(s, Fmi2Status::OK, "{:?}", f.messages());
    v != FMI2_FALSE
}

/// σu so low that the semi-analytical law fails at the end of the first passage.
fn failing_track(tag: &str) -> Fmu {
    let (dir, cfg) = resources(
        tag,
        &small_params(&[100e6, 60e6, 130e6], LawKind::SemiAnalyticalNumerical),
    );
    let f = Fmu::new(&dir, &cfg);
    assert_eq!(f.set_real("settlement.semi.sigmaT0", 0.0), Fmi2Status::OK);
    assert_eq!(f.set_real("settlement.semi.sigmaU", 1e3), Fmi2Status::OK);
    f
}

#[test]
fn a_track_failure_asks_the_master_to_terminate() {
    // FMI 2.0.4 §4.2.3: fmi2GetBooleanStatus(fmi2Terminated) = true, the slave wants to end.
    let f = failing_track("terminated");
    f.init();
    let d = f.real("passageDuration");
    assert!(!terminated(&f), "not before any failure");
    let before = f.get_state();
    assert_eq!(f.step(0.0, 2.0 * d), Fmi2Status::Discard);
    assert!(terminated(&f), "after the track failure");
    // Restoring a state from before the failure withdraws the request.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, Fmi2Status::OK);
    assert!(!terminated(&f), "after fmi2SetFMUstate");
    assert_eq!(f.step(0.0, 0.5 * d), Fmi2Status::OK);
    assert!(!terminated(&f));
}

#[test]
fn with_continue_run_a_track_failure_is_flagged_and_the_run_goes_on() {
    let f = failing_track("continue");
    assert_eq!(f.set_boolean("failure.continueRun", true), Fmi2Status::OK);
    f.init();
    let d = f.real("passageDuration");
    assert!(!f.boolean("trackFailed"));
    assert_eq!(f.step(0.0, d), Fmi2Status::OK, "{:?}", f.messages());
    assert!(f.boolean("trackFailed"));
    assert!(!terminated(&f));
    let failed: Vec<usize> = (1..=3)
        .filter(|i| f.boolean(&format!("sleeper[{i}].failed")))
        .collect();
    assert!(!failed.is_empty());
    assert_eq!(f.integer("failedSleepers") as usize, failed.len());
    // Named in a Warning.
    let named = f.logs.0.lock().unwrap().iter().any(|(s, _, m)| {
        *s == Fmi2Status::Warning
            && m.contains("track failure")
            && failed.iter().all(|i| m.contains(&format!("sleeper[{i}]")))
    });
    assert!(named, "{:?}", f.messages());
    // The run goes on: more passages, every step fmi2OK, the failed sleepers held.
    let held = f.sleepers("settlement");
    for k in 1..5 {
        assert_eq!(
            f.step(k as f64 * d, d),
            Fmi2Status::OK,
            "{:?}",
            f.messages()
        );
    }
    assert_eq!(f.integer("passages"), 5);
    assert!(f.boolean("trackFailed"));
    let now = f.sleepers("settlement");
    for &i in &failed {
        assert_eq!(
            now[i - 1].to_bits(),
            held[i - 1].to_bits(),
            "sleeper[{i}] held"
        );
    }
    assert_all_finite(&f, "after running on");
    // Without the parameter the same track stops with fmi2Discard.
    let g = failing_track("stop");
    g.init();
    assert_eq!(g.step(0.0, d), Fmi2Status::Discard);
    assert!(g.boolean("trackFailed"));
}
