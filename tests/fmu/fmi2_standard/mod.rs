//! The FMI 2.0 Co-Simulation state machine transcribed independently of the crate's
//! `machine::TABLE`: FMI 2.0.4 standard, section 4.2.4 ("State Machine of Calling Sequence
//! from Master to Slave"), the table of which function may be called in which state (the
//! same masks as FMU SDK 2.0's `fmuTemplate.h`). The crate's documented departures: no
//! `stepInProgress` (fmi2DoStep is synchronous) and fmi2FreeInstance also in `fatal`.
#![allow(dead_code)]

use tracksettle::fmi2::machine::{Func, State};

const INST: u8 = 1;
const INIT: u8 = 2;
const COMPLETE: u8 = 4;
const FAILED: u8 = 8;
const CANCELED: u8 = 16;
const TERMINATED: u8 = 32;
const ERROR: u8 = 64;
const FATAL: u8 = 128;

fn bit(s: State) -> u8 {
    match s {
        State::Instantiated => INST,
        State::InitializationMode => INIT,
        State::StepComplete => COMPLETE,
        State::StepFailed => FAILED,
        State::StepCanceled => CANCELED,
        State::Terminated => TERMINATED,
        State::Error => ERROR,
        State::Fatal => FATAL,
    }
}

/// The standard's mask (stepInProgress dropped); `None`: no instance involved.
pub fn spec_mask(f: Func) -> Option<u8> {
    const SETTABLE: u8 = INST | INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR;
    const GETTABLE: u8 = INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR;
    const SET: u8 = INST | INIT | COMPLETE;
    Some(match f {
        Func::GetTypesPlatform | Func::GetVersion | Func::Instantiate => return None,
        Func::SetDebugLogging => SETTABLE,
        Func::FreeInstance => SETTABLE,
        Func::SetupExperiment | Func::EnterInitializationMode => INST,
        Func::ExitInitializationMode => INIT,
        Func::Terminate => COMPLETE | FAILED,
        Func::Reset => SETTABLE,
        Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => GETTABLE,
        Func::SetReal | Func::SetInteger | Func::SetBoolean | Func::SetString => SET,
        Func::GetFMUstate
        | Func::SetFMUstate
        | Func::FreeFMUstate
        | Func::SerializedFMUstateSize
        | Func::SerializeFMUstate
        | Func::DeSerializeFMUstate => SETTABLE,
        Func::GetDirectionalDerivative => GETTABLE,
        Func::SetRealInputDerivatives => SET,
        Func::GetRealOutputDerivatives => COMPLETE | FAILED | CANCELED | TERMINATED | ERROR,
        Func::DoStep => COMPLETE,
        Func::CancelStep => 0, // stepInProgress only, which this FMU never is in
        Func::GetStatus
        | Func::GetRealStatus
        | Func::GetIntegerStatus
        | Func::GetBooleanStatus
        | Func::GetStringStatus => COMPLETE | FAILED | TERMINATED,
    })
}

/// What the standard allows, with the crate's one documented widening (free in fatal).
pub fn spec_allows(f: Func, s: State) -> bool {
    match spec_mask(f) {
        None => true,
        Some(_) if f == Func::FreeInstance && s == State::Fatal => true,
        Some(m) => m & bit(s) != 0,
    }
}
