//! The FMI 2.0 state machine, table-driven: every function called in every state it is not
//! allowed in returns fmi2Error, logs "fmi2X: Illegal call sequence." and changes nothing;
//! in the states it is allowed in it is never refused for the call sequence. Plus the
//! allowed sequences: the full life cycle, Reset from every state, re-initialisation.

use crate::fmi_common;

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::machine::{Func, State, ALL_STATES, TABLE};
use tracksettle::settlement::LawKind;

/// Call `f` on `fmu` with harmless arguments.
fn call(fmu: &Fmu, f: Func) -> Fmi2Status {
    let c = fmu.c;
    let t = unsafe { (*(c as *const tracksettle::fmi2::instance::Instance)).time };
    let vr_real = [fmu.vr("cycles")];
    let vr_int = [fmu.vr("passages")];
    let vr_bool = [fmu.vr("sleeper[1].failed")];
    let mut r = [0.0f64];
    let mut i = [0i32];
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut n = 0usize;
    let mut buf = [0 as fmi2Byte; 8];
    let mut st = Fmi2Status::OK;
    let mut str_out: fmi2String = std::ptr::null();
    unsafe {
        match f {
            Func::SetDebugLogging => fmi2SetDebugLogging(c, FMI2_TRUE, 0, std::ptr::null()),
            Func::SetupExperiment => fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            Func::EnterInitializationMode => fmi2EnterInitializationMode(c),
            Func::ExitInitializationMode => fmi2ExitInitializationMode(c),
            Func::Terminate => fmi2Terminate(c),
            Func::Reset => fmi2Reset(c),
            Func::GetReal => fmi2GetReal(c, vr_real.as_ptr(), 1, r.as_mut_ptr()),
            Func::GetInteger => fmi2GetInteger(c, vr_int.as_ptr(), 1, i.as_mut_ptr()),
            Func::GetBoolean => fmi2GetBoolean(c, vr_bool.as_ptr(), 1, i.as_mut_ptr()),
            Func::GetString => fmi2GetString(c, std::ptr::null(), 0, std::ptr::null_mut()),
            Func::SetReal => fmi2SetReal(
                c,
                [fmu.vr("cyclesPerPassage")].as_ptr(),
                1,
                [1000.0].as_ptr(),
            ),
            Func::SetInteger => {
                fmi2SetInteger(c, [fmu.vr("settlement.law")].as_ptr(), 1, [1].as_ptr())
            }
            Func::SetBoolean => fmi2SetBoolean(
                c,
                [fmu.vr("solver.window")].as_ptr(),
                1,
                [FMI2_TRUE].as_ptr(),
            ),
            Func::SetString => fmi2SetString(c, std::ptr::null(), 0, std::ptr::null()),
            Func::GetFMUstate => {
                let st = fmi2GetFMUstate(c, &mut s);
                if !s.is_null() {
                    fmi2FreeFMUstate(c, &mut s);
                }
                st
            }
            Func::SetFMUstate => fmi2SetFMUstate(c, std::ptr::null_mut()),
            Func::FreeFMUstate => fmi2FreeFMUstate(c, &mut s),
            Func::SerializedFMUstateSize => {
                fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), &mut n)
            }
            Func::SerializeFMUstate => {
                fmi2SerializeFMUstate(c, std::ptr::null_mut(), buf.as_mut_ptr(), buf.len())
            }
            Func::DeSerializeFMUstate => {
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), buf.len(), &mut s)
            }
            Func::GetDirectionalDerivative => fmi2GetDirectionalDerivative(
                c,
                vr_real.as_ptr(),
                1,
                vr_real.as_ptr(),
                1,
                [1.0].as_ptr(),
                r.as_mut_ptr(),
            ),
            Func::SetRealInputDerivatives => {
                fmi2SetRealInputDerivatives(c, vr_real.as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr())
            }
            Func::GetRealOutputDerivatives => {
                fmi2GetRealOutputDerivatives(c, vr_real.as_ptr(), 1, [1].as_ptr(), r.as_mut_ptr())
            }
            Func::DoStep => fmi2DoStep(c, t, 1e-6, FMI2_TRUE),
            Func::CancelStep => fmi2CancelStep(c),
            Func::GetStatus => fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut st),
            Func::GetRealStatus => fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, r.as_mut_ptr()),
            Func::GetIntegerStatus => fmi2GetIntegerStatus(c, FMI2_DO_STEP_STATUS, i.as_mut_ptr()),
            Func::GetBooleanStatus => fmi2GetBooleanStatus(c, FMI2_TERMINATED, i.as_mut_ptr()),
            Func::GetStringStatus => fmi2GetStringStatus(c, FMI2_PENDING_STATUS, &mut str_out),
            Func::FreeInstance | Func::Instantiate | Func::GetTypesPlatform | Func::GetVersion => {
                unreachable!("not called through an instance here")
            }
        }
    }
}

/// A fresh instance in state `s`, reached by legal calls where the FMU can reach it
/// (StepCanceled and Fatal cannot be reached: no asynchronous steps, and Fatal only follows a
/// panic inside fmi2Reset; those two are set directly).
fn in_state(s: State) -> Fmu {
    match s {
        State::Instantiated => Fmu::small("sm-inst"),
        State::InitializationMode => {
            let f = Fmu::small("sm-init");
            f.setup(0.0);
            f.enter();
            f
        }
        State::StepComplete => {
            let f = Fmu::small("sm-complete");
            f.init();
            f
        }
        State::StepFailed => {
            // The semi-analytical law fails where the ballast stress reaches sigma_u.
            let (dir, cfg) = resources(
                "sm-failed",
                &small_params(&[100e6, 100e6, 100e6], LawKind::SemiAnalyticalClosed),
            );
            let f = Fmu::new(&dir, &cfg);
            assert_eq!(f.set_real("settlement.semi.sigmaT0", 0.0), Fmi2Status::OK);
            assert_eq!(f.set_real("settlement.semi.sigmaU", 1e3), Fmi2Status::OK);
            f.init();
            let d = f.real("passageDuration");
            assert_eq!(f.step(0.0, d), Fmi2Status::Discard, "{:?}", f.messages());
            f
        }
        State::Terminated => {
            let f = Fmu::small("sm-term");
            f.init();
            assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::OK);
            f
        }
        State::Error => {
            // Law 0 with an increment that takes a sleeper beyond the engine's 1 m limit: the
            // passage end fails numerically.
            let (dir, cfg) = resources(
                "sm-error",
                &small_params(&[100e6, 100e6, 100e6], LawKind::External),
            );
            let f = Fmu::new(&dir, &cfg);
            f.init();
            assert_eq!(
                f.set_real("sleeper[1].settlementIncrement", 2.0),
                Fmi2Status::OK
            );
            let d = f.real("passageDuration");
            assert_eq!(f.step(0.0, d), Fmi2Status::Error);
            assert!(
                f.logged(&["fmi2DoStep", "rolled back"]),
                "{:?}",
                f.messages()
            );
            f
        }
        State::StepCanceled | State::Fatal => {
            let f = Fmu::small("sm-direct");
            f.init();
            f.set_state_for_test(s);
            f
        }
    }
}

#[test]
fn every_function_in_every_state() {
    let mut checked = 0;
    for &s in &ALL_STATES {
        let refused = in_state(s);
        assert_eq!(refused.state(), s);
        for &(f, name, mask) in &TABLE {
            if mask.is_none() || f == Func::FreeInstance {
                continue;
            }
            if f.allowed_in(s) {
                let fmu = in_state(s);
                fmu.clear();
                let _ = call(&fmu, f);
                assert!(
                    !fmu.logged(&["Illegal call sequence"]),
                    "fmi2{name} was refused in {}: {:?}",
                    s.name(),
                    fmu.messages()
                );
            } else {
                refused.clear();
                let status = call(&refused, f);
                assert_eq!(status, Fmi2Status::Error, "fmi2{name} in {}", s.name());
                assert!(
                    refused.logged(&[&format!("fmi2{name}: Illegal call sequence.")]),
                    "fmi2{name} in {}: {:?}",
                    s.name(),
                    refused.messages()
                );
                assert_eq!(refused.state(), s, "fmi2{name} changed the state");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, ALL_STATES.len() * (TABLE.len() - 4));
}

#[test]
fn free_instance_in_every_state() {
    for &s in &ALL_STATES {
        let f = in_state(s);
        drop(f); // fmi2FreeInstance; must not crash in any state
    }
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
}

#[test]
fn null_instance_is_refused_everywhere() {
    let null = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(null), Fmi2Status::Error);
        assert_eq!(fmi2DoStep(null, 0.0, 1.0, FMI2_TRUE), Fmi2Status::Error);
        assert_eq!(fmi2Reset(null), Fmi2Status::Error);
        assert_eq!(
            fmi2GetReal(null, std::ptr::null(), 0, std::ptr::null_mut()),
            Fmi2Status::Error
        );
    }
}

#[test]
fn life_cycle_with_reset_and_reinitialisation() {
    let f = Fmu::small("sm-life");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 1);
    let first = f.sleepers("settlement");
    assert!(first.iter().all(|s| *s > 0.0), "{first:?}");
    assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::Terminated);
    // Reset: back to Instantiated with the packaged defaults.
    assert_eq!(unsafe { fmi2Reset(f.c) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::Instantiated);
    // Re-initialise with another ΔN: settlements scale (Guérin is linear in ΔN).
    assert_eq!(f.set_real("cyclesPerPassage", 2000.0), Fmi2Status::OK);
    assert_eq!(f.setup(10.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 0);
    assert_eq!(f.real("cycles"), 0.0);
    assert_eq!(f.step(10.0, d), Fmi2Status::OK, "{:?}", f.messages());
    let second = f.sleepers("settlement");
    for (a, b) in first.iter().zip(&second) {
        assert!((b / a - 2.0).abs() < 1e-12, "{a} {b}");
    }
    // Reset from StepComplete, Error and StepFailed as well.
    for s in [
        State::StepComplete,
        State::Error,
        State::StepFailed,
        State::InitializationMode,
    ] {
        let g = in_state(s);
        assert_eq!(
            unsafe { fmi2Reset(g.c) },
            Fmi2Status::OK,
            "Reset from {}",
            s.name()
        );
        assert_eq!(g.state(), State::Instantiated);
        g.init();
        let d = g.real("passageDuration");
        assert_eq!(
            g.step(0.0, d),
            Fmi2Status::OK,
            "after Reset from {}: {:?}",
            s.name(),
            g.messages()
        );
    }
}

#[test]
fn platform_and_version() {
    let p = unsafe { std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()) };
    let v = unsafe { std::ffi::CStr::from_ptr(fmi2GetVersion()) };
    assert_eq!(p.to_str().unwrap(), "default");
    assert_eq!(v.to_str().unwrap(), "2.0");
}
