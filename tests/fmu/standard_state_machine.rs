//! The FMI 2.0 state machine. `state_machine.rs` calls every function in
//! every state against the crate's own table (`machine::TABLE`); this file checks that table
//! against an independent transcription of the standard (`fmi2_standard`), so a wrong mask
//! cannot hide behind a test derived from it, and runs the allowed sequences the life-cycle
//! test leaves out: repeated Terminate/Reset/re-initialisation, Reset with new parameters
//! and another start time, going back to Instantiated and InitializationMode by
//! fmi2SetFMUstate, and the calls that are illegal right after a legal one.

use crate::fmi2_standard;
use crate::fmi_common;

use fmi2_standard::spec_allows;
use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::machine::{Func, State, ALL_STATES, TABLE};

#[test]
fn the_crates_table_is_the_standards() {
    let mut differences = Vec::new();
    for &(f, name, _) in &TABLE {
        for &s in &ALL_STATES {
            if f.allowed_in(s) != spec_allows(f, s) {
                differences.push(format!(
                    "fmi2{name} in {}: crate {}, standard {}",
                    s.name(),
                    f.allowed_in(s),
                    spec_allows(f, s)
                ));
            }
        }
    }
    assert!(differences.is_empty(), "{differences:#?}");
    // Every CS function is in the table (34 = all of fmi2FunctionTypes.h that applies to CS).
    assert_eq!(TABLE.len(), 34);
}

#[test]
fn terminate_reset_reinitialise_three_times() {
    let f = Fmu::small("hsm-cycles");
    let mut results = Vec::new();
    for round in 0..3 {
        let start = 5.0 * round as f64;
        // Fixed parameters may be set again after a Reset.
        assert_eq!(
            f.set_real("sleeper[2].stiffness", 80e6 + 10e6 * round as f64),
            Fmi2Status::OK
        );
        assert_eq!(f.setup(start), Fmi2Status::OK);
        assert_eq!(f.enter(), Fmi2Status::OK);
        // Illegal right now: a second Enter, DoStep, Terminate.
        for (st, what) in [
            (f.enter(), "Enter twice"),
            (f.step(start, 1e-3), "DoStep in InitializationMode"),
            (
                unsafe { fmi2Terminate(f.c) },
                "Terminate in InitializationMode",
            ),
        ] {
            assert_eq!(st, Fmi2Status::Error, "{what}");
        }
        assert_eq!(f.state(), State::InitializationMode);
        assert_eq!(f.exit(), Fmi2Status::OK);
        assert_eq!(f.exit(), Fmi2Status::Error, "Exit twice");
        let d = f.real("passageDuration");
        assert_eq!(f.step(start, d), Fmi2Status::OK, "{:?}", f.messages());
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
            Fmi2Status::OK
        );
        assert!((t - (start + d)).abs() < 1e-9, "{t}");
        results.push(f.sleepers("settlement"));
        assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::OK);
        assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::Error, "twice");
        assert_eq!(
            f.step(start + d, d),
            Fmi2Status::Error,
            "DoStep after Terminate"
        );
        // Outputs stay readable after Terminate.
        assert_eq!(f.integer("passages"), 1);
        assert_eq!(unsafe { fmi2Reset(f.c) }, Fmi2Status::OK);
        assert_eq!(f.state(), State::Instantiated);
        // Reset restores the packaged defaults.
        assert_eq!(f.setup(0.0), Fmi2Status::OK);
        assert_eq!(f.enter(), Fmi2Status::OK);
        assert_eq!(
            f.real("sleeper[2].stiffness"),
            default_small().track.stiffness[1]
        );
        assert_eq!(unsafe { fmi2Reset(f.c) }, Fmi2Status::OK);
    }
    // The stiffness of sleeper 2 differed per round: so did its settlement.
    assert_ne!(results[0][1], results[1][1]);
    assert_ne!(results[1][1], results[2][1]);
    // Round 0 again gives round 0's numbers (Reset leaves nothing behind).
    assert_eq!(f.set_real("sleeper[2].stiffness", 80e6), Fmi2Status::OK);
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert_bits_eq(&f.sleepers("settlement"), &results[0], "round 0 repeated");
}

#[test]
fn fmu_states_take_the_instance_back_to_earlier_machine_states() {
    let f = Fmu::small("hsm-states");
    let at_instantiated = f.get_state();
    assert_eq!(f.set_real("cyclesPerPassage", 321.0), Fmi2Status::OK);
    assert_eq!(f.setup(0.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    let at_init = f.get_state();
    assert_eq!(f.exit(), Fmi2Status::OK);
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    let at_complete = f.get_state();
    assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::OK);
    // From Terminated back to StepComplete, and stepping goes on.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, at_complete) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.step(d, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 2);
    // Back to InitializationMode: Exit is legal again, DoStep is not.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, at_init) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::InitializationMode);
    assert_eq!(f.step(0.0, d), Fmi2Status::Error);
    assert_eq!(f.real("cyclesPerPassage"), 321.0);
    // Back to Instantiated: the run can be set up from scratch, even with another start.
    assert_eq!(
        unsafe { fmi2SetFMUstate(f.c, at_instantiated) },
        Fmi2Status::OK
    );
    assert_eq!(f.state(), State::Instantiated);
    assert_eq!(
        f.real_or_error("cyclesPerPassage"),
        None,
        "no get in Instantiated"
    );
    assert_eq!(f.setup(100.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.real("cyclesPerPassage"), 1000.0);
    assert_eq!(f.exit(), Fmi2Status::OK);
    assert_eq!(f.step(100.0, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 1);
    // From Error (a numerical failure), a saved state is the way back, as is Reset.
    let (dir, cfg) = resources(
        "hsm-error",
        &small_params(&[1e8; 3], tracksettle::settlement::LawKind::External),
    );
    let g = Fmu::new(&dir, &cfg);
    g.init();
    let ok = g.get_state();
    assert_eq!(
        g.set_real("sleeper[1].settlementIncrement", 2.0),
        Fmi2Status::OK
    );
    let dg = g.real("passageDuration");
    assert_eq!(g.step(0.0, dg), Fmi2Status::Error);
    assert_eq!(g.state(), State::Error);
    // In Error: no DoStep, no Set, but Get, GetFMUstate, SetFMUstate and Reset.
    assert_eq!(g.step(0.0, dg), Fmi2Status::Error);
    assert_eq!(g.set_real("cyclesPerPassage", 1.0), Fmi2Status::Error);
    assert!(g.real("cycles").is_finite());
    let in_error = g.get_state();
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, ok) }, Fmi2Status::OK);
    assert_eq!(g.state(), State::StepComplete);
    assert_eq!(g.step(0.0, dg), Fmi2Status::OK);
    // A state saved in Error restores to Error (and nothing more).
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, in_error) }, Fmi2Status::OK);
    assert_eq!(g.state(), State::Error);
    assert_eq!(unsafe { fmi2Reset(g.c) }, Fmi2Status::OK);
    g.init();
}

trait MaybeReal {
    fn real_or_error(&self, name: &str) -> Option<f64>;
}

impl MaybeReal for Fmu {
    fn real_or_error(&self, name: &str) -> Option<f64> {
        let vr = [self.vr(name)];
        let mut v = [f64::NAN];
        let s = unsafe { fmi2GetReal(self.c, vr.as_ptr(), 1, v.as_mut_ptr()) };
        (s == Fmi2Status::OK).then_some(v[0])
    }
}

#[test]
fn every_refusal_names_the_call_the_state_and_the_allowed_states() {
    let f = Fmu::small("hsm-msg");
    f.clear();
    assert_eq!(f.step(0.0, 1.0), Fmi2Status::Error);
    assert!(
        f.logged(&[
            "fmi2DoStep: Illegal call sequence.",
            "state Instantiated",
            "StepComplete"
        ]),
        "{:?}",
        f.messages()
    );
    f.clear();
    assert_eq!(unsafe { fmi2CancelStep(f.c) }, Fmi2Status::Error);
    assert!(f.logged(&["fmi2CancelStep", "no state of this FMU"]));
    // Funcs are spelled as in fmi2Functions.h.
    for &(func, name, _) in &TABLE {
        assert_eq!(func.c_name(), format!("fmi2{name}"));
    }
    assert_eq!(
        Func::DeSerializeFMUstate.c_name(),
        "fmi2DeSerializeFMUstate"
    );
}
