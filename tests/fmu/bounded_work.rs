//! Parameters each within range but infeasible together: one passage would take days. The
//! work of a passage is estimated (internal steps × DOFs integrated per step) before
//! anything is built and refused above `solver.maxPassageWork`, with the estimate.

use crate::fmi_common;

use fmi_common::*;
use tracksettle::dynamics::{Passage, SolverParams, DEFAULT_MAX_PASSAGE_WORK};
use tracksettle::fmi2::ffi::*;
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

#[test]
fn a_passage_of_days_is_refused_at_initialization_with_its_estimate() {
    // timeStep 1e-7, no window, 64 elements per bay, 10 000 run-in and run-out sleepers:
    // about 2.7e13 DOF-steps, some 77 days on the build machine.
    let f = Fmu::small("days");
    assert_eq!(f.set_real("solver.timeStep", 1e-7), Fmi2Status::OK);
    assert_eq!(f.set_boolean("solver.window", false), Fmi2Status::OK);
    assert_eq!(f.set_integer("solver.elementsPerBay", 64), Fmi2Status::OK);
    assert_eq!(
        f.set_integer("solver.runInSleepers", 10_000),
        Fmi2Status::OK
    );
    assert_eq!(
        f.set_integer("solver.runOutSleepers", 10_000),
        Fmi2Status::OK
    );
    assert_eq!(f.setup(0.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    f.clear();
    assert_eq!(f.exit(), Fmi2Status::Error);
    assert!(
        f.logged(&[
            "fmi2ExitInitializationMode",
            "solver.maxPassageWork = 2000000000 is out of range",
            "DOF-steps, the estimated work of one passage",
            "internal steps x",
        ]),
        "{:?}",
        f.messages()
    );
}

#[test]
fn the_limit_can_be_raised() {
    // 25 000 steps a passage over a small window: above a limit of 1e6, below 1e7.
    let f = Fmu::small("raise");
    assert_eq!(f.set_real("solver.timeStep", 1e-5), Fmi2Status::OK);
    assert_eq!(f.set_real("solver.maxPassageWork", 1e6), Fmi2Status::OK);
    assert_eq!(f.setup(0.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::Error);
    assert!(f.logged(&["solver.maxPassageWork = 1000000 is out of range"]));
    assert_eq!(f.set_real("solver.maxPassageWork", 1e7), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    // A speed that would make a passage too long is refused while stepping too.
    f.clear();
    assert_eq!(f.set_real("vehicle.speed", 1.0), Fmi2Status::Error);
    assert!(f.logged(&["solver.maxPassageWork"]), "{:?}", f.messages());
}

#[test]
fn the_case_studies_fit_the_default_limit() {
    for (case, track) in [("case 1", Track::case1()), ("case 2", Track::case2())] {
        for preset in [VehiclePreset::Class91, VehiclePreset::Freight] {
            for window in [true, false] {
                let vehicle = VehicleParams::preset(preset);
                let solver = SolverParams {
                    window,
                    ..SolverParams::default()
                };
                let work = Passage::work_estimate(&track, &vehicle, &solver).dof_steps();
                assert!(
                    work < DEFAULT_MAX_PASSAGE_WORK / 10.0,
                    "{case} {preset:?} window {window}: {work:e}"
                );
            }
        }
    }
}
