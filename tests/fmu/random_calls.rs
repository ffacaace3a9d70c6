//! Fuzzing the C API: random sequences of FMI calls with random arguments (NaN,
//! ±inf, out-of-range and in-range values, wrong value references, wrong communication
//! points, FMU states saved, restored, freed, serialized and corrupted). After every call:
//! no panic escaped or was caught inside (no "internal error" logged), the status is one
//! the standard allows for that call in that state, a call the state machine forbids was
//! refused as such and changed nothing, and the machine state is the one the standard
//! prescribes (`fmi2_standard`), including after fmi2SetFMUstate. Readable Real values
//! are always finite.
//!
//! Bounded in `cargo test` (64 sequences of up to 30 calls, a few seconds). Longer:
//! `PROPTEST_CASES=20000 cargo test --release --test fmu random_calls::`.

use crate::fmi2_standard;
use crate::fmi_common;

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

/// DoStep calls that returned OK, Discard or Error (after passing the state check).
static STEPS: [AtomicUsize; 3] = [
    AtomicUsize::new(0),
    AtomicUsize::new(0),
    AtomicUsize::new(0),
];

use fmi2_standard::spec_allows;
use fmi_common::*;
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::instance::Instance;
use tracksettle::fmi2::machine::{Func, State};
use tracksettle::fmi2::package::FmuConfig;
use tracksettle::fmi2::resources::dir_to_uri;
use tracksettle::fmi2::vars::{Value, VarType};

#[derive(Debug, Clone, Copy)]
enum RealPick {
    Special(f64),
    /// The variable's start value times this.
    Factor(f64),
}

#[derive(Debug, Clone, Copy)]
enum IntPick {
    Offset(i32),
    Raw(i32),
}

#[derive(Debug, Clone, Copy)]
enum TimePick {
    Now,
    Off(f64),
    Raw(f64),
}

#[derive(Debug, Clone)]
enum Op {
    Setup(f64, bool, f64),
    Enter,
    Exit,
    Terminate,
    Reset,
    SetReal(usize, RealPick),
    SetInteger(usize, IntPick),
    SetBoolean(usize, i32),
    GetReal(usize),
    GetInteger(usize),
    GetBoolean(usize),
    /// Communication point, step in units of the nominal passage duration (or raw).
    DoStep(TimePick, f64),
    GetState,
    SetState(usize),
    FreeState(usize),
    Serialize(usize),
    /// Deserialize saved bytes (index), flipping a byte when the second is Some.
    Deserialize(usize, Option<usize>),
    Status(i32, i32),
    Debug(bool, u8),
    CancelStep,
    Unsupported(u8),
}

fn real_pick() -> impl Strategy<Value = RealPick> {
    prop_oneof![
        prop_oneof![
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(-1.0),
            Just(0.0),
            Just(-0.0),
            Just(1e-300),
            Just(1e300),
            Just(f64::MAX),
        ]
        .prop_map(RealPick::Special),
        prop_oneof![
            Just(0.5),
            Just(0.9),
            Just(1.0),
            Just(1.1),
            Just(1.5),
            Just(-1.0)
        ]
        .prop_map(RealPick::Factor),
    ]
}

fn int_pick() -> impl Strategy<Value = IntPick> {
    prop_oneof![
        (-2i32..=2).prop_map(IntPick::Offset),
        prop_oneof![
            Just(i32::MIN),
            Just(i32::MAX),
            Just(-1),
            Just(0),
            Just(6),
            (0i32..=5)
        ]
        .prop_map(IntPick::Raw),
    ]
}

fn time_pick() -> impl Strategy<Value = TimePick> {
    prop_oneof![
        6 => Just(TimePick::Now),
        1 => prop_oneof![Just(1.0), Just(-1.0), Just(1e-12)].prop_map(TimePick::Off),
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(0.0)].prop_map(TimePick::Raw),
    ]
}

/// A sequence; three in four start with a legal initialisation so that stepping is reached.
fn sequence(len: std::ops::Range<usize>) -> impl Strategy<Value = Vec<Op>> {
    (0u8..4, prop::collection::vec(op(), len)).prop_map(|(k, ops)| {
        let mut v = match k {
            0 => vec![],
            1 => vec![Op::Setup(0.0, false, 0.0), Op::Enter],
            _ => vec![Op::Setup(0.0, false, 0.0), Op::Enter, Op::Exit],
        };
        v.extend(ops);
        v
    })
}

fn op() -> impl Strategy<Value = Op> {
    let idx = 0usize..10_000;
    prop_oneof![
        2 => (prop_oneof![Just(0.0), Just(3.5), Just(f64::NAN), Just(-2.0)], any::<bool>(), prop_oneof![Just(1e3), Just(-1.0), Just(f64::INFINITY)])
            .prop_map(|(a, b, c)| Op::Setup(a, b, c)),
        3 => Just(Op::Enter),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        6 => (idx.clone(), real_pick()).prop_map(|(i, v)| Op::SetReal(i, v)),
        2 => (idx.clone(), int_pick()).prop_map(|(i, v)| Op::SetInteger(i, v)),
        1 => (idx.clone(), prop_oneof![Just(0), Just(1), Just(-7)]).prop_map(|(i, v)| Op::SetBoolean(i, v)),
        2 => idx.clone().prop_map(Op::GetReal),
        1 => idx.clone().prop_map(Op::GetInteger),
        1 => idx.clone().prop_map(Op::GetBoolean),
        6 => (time_pick(), prop_oneof![Just(0.3), Just(1.0), Just(1.7), Just(1e-7), Just(0.0), Just(-0.5), Just(f64::NAN)])
            .prop_map(|(t, h)| Op::DoStep(t, h)),
        2 => Just(Op::GetState),
        2 => idx.clone().prop_map(Op::SetState),
        1 => idx.clone().prop_map(Op::FreeState),
        1 => idx.clone().prop_map(Op::Serialize),
        1 => (idx.clone(), prop::option::of(idx.clone())).prop_map(|(i, c)| Op::Deserialize(i, c)),
        1 => (0i32..5, 0i32..4).prop_map(|(a, b)| Op::Status(a, b)),
        1 => (any::<bool>(), 0u8..4).prop_map(|(a, b)| Op::Debug(a, b)),
        1 => Just(Op::CancelStep),
        1 => (0u8..3).prop_map(Op::Unsupported),
    ]
}

struct Fixture {
    location: String,
    config: FmuConfig,
    /// Nominal passage duration at the packaged speed [s].
    passage: f64,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let params = small_params(
            &[70e6, 100e6, 130e6],
            tracksettle::settlement::LawKind::Guerin,
        );
        let dir: PathBuf = std::env::temp_dir()
            .join(format!("tracksettle-fuzz-fmi-{}", std::process::id()))
            .join("resources");
        let config = FmuConfig::new("fuzz", params.clone());
        config.write(&dir).unwrap();
        let mut m = tracksettle::model::Model::new(params);
        let passage = m.passage_duration().unwrap();
        Fixture {
            location: dir_to_uri(&dir),
            config,
            passage,
        }
    })
}

fn instance() -> Fmu {
    let fx = fixture();
    let table = fx.config.table();
    let guid = table.guid();
    Fmu::try_new(&fx.location, &guid, FMI2_COSIMULATION, table)
        .unwrap_or_else(|logs| panic!("{:?}", logs.0.lock().unwrap()))
}

fn func_of(op: &Op) -> Func {
    match op {
        Op::Setup(..) => Func::SetupExperiment,
        Op::Enter => Func::EnterInitializationMode,
        Op::Exit => Func::ExitInitializationMode,
        Op::Terminate => Func::Terminate,
        Op::Reset => Func::Reset,
        Op::SetReal(..) => Func::SetReal,
        Op::SetInteger(..) => Func::SetInteger,
        Op::SetBoolean(..) => Func::SetBoolean,
        Op::GetReal(..) => Func::GetReal,
        Op::GetInteger(..) => Func::GetInteger,
        Op::GetBoolean(..) => Func::GetBoolean,
        Op::DoStep(..) => Func::DoStep,
        Op::GetState => Func::GetFMUstate,
        Op::SetState(..) => Func::SetFMUstate,
        Op::FreeState(..) => Func::FreeFMUstate,
        Op::Serialize(..) => Func::SerializeFMUstate,
        Op::Deserialize(..) => Func::DeSerializeFMUstate,
        Op::Status(k, _) => match k {
            0 => Func::GetStatus,
            1 => Func::GetRealStatus,
            2 => Func::GetIntegerStatus,
            3 => Func::GetBooleanStatus,
            _ => Func::GetStringStatus,
        },
        Op::Debug(..) => Func::SetDebugLogging,
        Op::CancelStep => Func::CancelStep,
        Op::Unsupported(k) => match k {
            0 => Func::GetDirectionalDerivative,
            1 => Func::SetRealInputDerivatives,
            _ => Func::GetRealOutputDerivatives,
        },
    }
}

struct Run {
    f: Fmu,
    /// Live FMU states and the machine state each was saved in.
    states: Vec<(fmi2FMUstate, State)>,
    bytes: Vec<(Vec<u8>, State)>,
    /// Error messages reach the logger (the master may switch logStatusError off).
    errors_logged: bool,
}

impl Run {
    fn time(&self) -> f64 {
        unsafe { (*(self.f.c as *const Instance)).time }
    }

    /// Variable `i` (modulo the table, past its end: a reference that does not exist).
    fn vr(&self, i: usize) -> u32 {
        let n = self.f.table.vars.len();
        if i.is_multiple_of(13) {
            (n + i) as u32
        } else {
            (i % n) as u32
        }
    }

    /// Call `op`; returns the status and, for SetFMUstate/DeSerialize, the machine state
    /// the standard then prescribes.
    fn call(&mut self, op: &Op) -> (Fmi2Status, Option<State>) {
        let c = self.f.c;
        let fx = fixture();
        unsafe {
            match *op {
                Op::Setup(start, defined, stop) => (
                    fmi2SetupExperiment(c, FMI2_FALSE, 0.0, start, defined as i32, stop),
                    None,
                ),
                Op::Enter => (fmi2EnterInitializationMode(c), None),
                Op::Exit => (fmi2ExitInitializationMode(c), None),
                Op::Terminate => (fmi2Terminate(c), None),
                Op::Reset => (fmi2Reset(c), None),
                Op::SetReal(i, pick) => {
                    let vr = self.vr(i);
                    let start = match self.f.table.get(vr).and_then(|v| v.start) {
                        Some(Value::Real(x)) => x,
                        _ => 1.0,
                    };
                    let x = match pick {
                        RealPick::Special(x) => x,
                        RealPick::Factor(k) => k * start,
                    };
                    (fmi2SetReal(c, [vr].as_ptr(), 1, [x].as_ptr()), None)
                }
                Op::SetInteger(i, pick) => {
                    let vr = self.vr(i);
                    let start = match self.f.table.get(vr).and_then(|v| v.start) {
                        Some(Value::Integer(x)) => x,
                        _ => 0,
                    };
                    let x = match pick {
                        IntPick::Offset(k) => start.saturating_add(k),
                        IntPick::Raw(x) => x,
                    };
                    (fmi2SetInteger(c, [vr].as_ptr(), 1, [x].as_ptr()), None)
                }
                Op::SetBoolean(i, x) => (
                    fmi2SetBoolean(c, [self.vr(i)].as_ptr(), 1, [x].as_ptr()),
                    None,
                ),
                Op::GetReal(i) => {
                    let mut v = [0.0];
                    let st = fmi2GetReal(c, [self.vr(i)].as_ptr(), 1, v.as_mut_ptr());
                    if st == Fmi2Status::OK {
                        assert!(v[0].is_finite(), "vr {} = {}", self.vr(i), v[0]);
                    }
                    (st, None)
                }
                Op::GetInteger(i) => {
                    let mut v = [0];
                    (
                        fmi2GetInteger(c, [self.vr(i)].as_ptr(), 1, v.as_mut_ptr()),
                        None,
                    )
                }
                Op::GetBoolean(i) => {
                    let mut v = [0];
                    let st = fmi2GetBoolean(c, [self.vr(i)].as_ptr(), 1, v.as_mut_ptr());
                    if st == Fmi2Status::OK {
                        assert!(v[0] == 0 || v[0] == 1);
                    }
                    (st, None)
                }
                Op::DoStep(t, h) => {
                    let now = self.time();
                    let t = match t {
                        TimePick::Now => now,
                        TimePick::Off(d) => now + d,
                        TimePick::Raw(x) => x,
                    };
                    let h = if h.is_finite() && h > 1e-3 {
                        h * fx.passage
                    } else {
                        h
                    };
                    (fmi2DoStep(c, t, h, FMI2_FALSE), None)
                }
                Op::GetState => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let before = self.f.state();
                    let st = fmi2GetFMUstate(c, &mut s);
                    if st == Fmi2Status::OK {
                        assert!(!s.is_null());
                        self.states.push((s, before));
                    }
                    (st, None)
                }
                Op::SetState(i) => {
                    if self.states.is_empty() {
                        return (fmi2SetFMUstate(c, std::ptr::null_mut()), None);
                    }
                    let (s, m) = self.states[i % self.states.len()];
                    (fmi2SetFMUstate(c, s), Some(m))
                }
                Op::FreeState(i) => {
                    if self.states.is_empty() {
                        return (fmi2FreeFMUstate(c, std::ptr::null_mut()), None);
                    }
                    let k = i % self.states.len();
                    let mut s = self.states[k].0;
                    let st = fmi2FreeFMUstate(c, &mut s);
                    if st == Fmi2Status::OK {
                        assert!(s.is_null());
                        self.states.swap_remove(k);
                    }
                    (st, None)
                }
                Op::Serialize(i) => {
                    if self.states.is_empty() {
                        let mut b = [0 as fmi2Byte; 4];
                        return (
                            fmi2SerializeFMUstate(c, std::ptr::null_mut(), b.as_mut_ptr(), 4),
                            None,
                        );
                    }
                    let (s, m) = self.states[i % self.states.len()];
                    let mut n = 0usize;
                    let st = fmi2SerializedFMUstateSize(c, s, &mut n);
                    if st != Fmi2Status::OK {
                        return (st, None);
                    }
                    let mut b = vec![0 as fmi2Byte; n];
                    let st = fmi2SerializeFMUstate(c, s, b.as_mut_ptr(), n);
                    if st == Fmi2Status::OK {
                        self.bytes.push((b.iter().map(|x| *x as u8).collect(), m));
                    }
                    (st, None)
                }
                Op::Deserialize(i, corrupt) => {
                    let (mut b, m) = if self.bytes.is_empty() {
                        (b"TRKSTATE".to_vec(), State::Instantiated)
                    } else {
                        self.bytes[i % self.bytes.len()].clone()
                    };
                    if let Some(k) = corrupt {
                        let k = k % b.len();
                        b[k] ^= 0x10;
                    }
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let st =
                        fmi2DeSerializeFMUstate(c, b.as_ptr() as *const fmi2Byte, b.len(), &mut s);
                    if st == Fmi2Status::OK {
                        assert!(
                            corrupt.is_none() && !self.bytes.is_empty(),
                            "corrupt bytes accepted"
                        );
                        self.states.push((s, m));
                    } else {
                        assert!(s.is_null());
                    }
                    (st, None)
                }
                Op::Status(k, kind) => {
                    let mut st_out = Fmi2Status::OK;
                    let mut r = 0.0;
                    let mut i = 0;
                    let mut s: fmi2String = std::ptr::null();
                    let st = match k {
                        0 => fmi2GetStatus(c, kind, &mut st_out),
                        1 => fmi2GetRealStatus(c, kind, &mut r),
                        2 => fmi2GetIntegerStatus(c, kind, &mut i),
                        3 => fmi2GetBooleanStatus(c, kind, &mut i),
                        _ => fmi2GetStringStatus(c, kind, &mut s),
                    };
                    if st == Fmi2Status::OK && k == 1 {
                        assert!(r.is_finite());
                    }
                    (st, None)
                }
                Op::Debug(on, cats) => {
                    let names: Vec<std::ffi::CString> = match cats {
                        0 => vec![],
                        1 => vec![cstr("logEvents")],
                        2 => vec![cstr("logAll"), cstr("logStatusError")],
                        _ => vec![cstr("noSuchCategory")],
                    };
                    let ptrs: Vec<_> = names.iter().map(|n| n.as_ptr()).collect();
                    (
                        fmi2SetDebugLogging(c, on as i32, ptrs.len(), ptrs.as_ptr()),
                        None,
                    )
                }
                Op::CancelStep => (fmi2CancelStep(c), None),
                Op::Unsupported(k) => {
                    let vr = [0u32];
                    let mut r = [0.0];
                    let st = match k {
                        0 => fmi2GetDirectionalDerivative(
                            c,
                            vr.as_ptr(),
                            1,
                            vr.as_ptr(),
                            1,
                            [1.0].as_ptr(),
                            r.as_mut_ptr(),
                        ),
                        1 => fmi2SetRealInputDerivatives(
                            c,
                            vr.as_ptr(),
                            1,
                            [1].as_ptr(),
                            [0.0].as_ptr(),
                        ),
                        _ => fmi2GetRealOutputDerivatives(
                            c,
                            vr.as_ptr(),
                            1,
                            [1].as_ptr(),
                            r.as_mut_ptr(),
                        ),
                    };
                    (st, None)
                }
            }
        }
    }
}

/// The statuses the standard (and docs/fmu.md) allow for an allowed call, and the state
/// after it.
fn check(op: &Op, before: State, status: Fmi2Status, after: State, restored: Option<State>) {
    use Fmi2Status::*;
    let same = after == before;
    let ok = match op {
        Op::Enter => status == OK && after == State::InitializationMode,
        Op::Exit => {
            (status == OK && after == State::StepComplete)
                || (status == Error && after == State::InitializationMode)
        }
        Op::Terminate => status == OK && after == State::Terminated,
        Op::Reset => status == OK && after == State::Instantiated,
        Op::DoStep(..) => match status {
            OK => after == State::StepComplete,
            Discard => after == State::StepFailed,
            Error => same || after == State::Error,
            _ => false,
        },
        Op::SetState(..) => match status {
            OK => Some(after) == restored,
            Error => same || after == State::Error,
            _ => false,
        },
        Op::CancelStep | Op::Unsupported(..) => status == Error && same,
        _ => matches!(status, OK | Error) && same,
    };
    assert!(
        ok,
        "{op:?} in {}: {status:?}, then {}",
        before.name(),
        after.name()
    );
}

fn run_sequence(ops: &[Op]) {
    let mut run = Run {
        f: instance(),
        states: Vec::new(),
        bytes: Vec::new(),
        errors_logged: true,
    };
    for (k, op) in ops.iter().enumerate() {
        let before = run.f.state();
        let func = func_of(op);
        run.f.clear();
        let (status, restored) = run.call(op);
        let after = run.f.state();
        let msgs = run.f.messages();
        let logged = run.errors_logged;
        if let (Op::Debug(on, cats), Fmi2Status::OK) = (op, status) {
            match cats {
                0 => run.errors_logged = true,
                2 => run.errors_logged = *on,
                _ => {}
            }
        }
        assert!(
            !msgs.iter().any(|m| m.contains("internal error")),
            "call {k} {op:?}: a panic was caught inside the FMU: {msgs:?}"
        );
        assert_ne!(status, Fmi2Status::Fatal, "call {k} {op:?}: {msgs:?}");
        if !spec_allows(func, before) {
            assert_eq!(
                status,
                Fmi2Status::Error,
                "call {k} {op:?} in {}",
                before.name()
            );
            assert_eq!(
                after, before,
                "call {k} {op:?}: a refused call changed the state"
            );
            assert!(
                !logged
                    || msgs
                        .iter()
                        .any(|m| m.contains(&format!("{}: Illegal call sequence", func.c_name()))),
                "call {k} {op:?}: {msgs:?}"
            );
        } else {
            assert!(
                !msgs.iter().any(|m| m.contains("Illegal call sequence")),
                "call {k} {op:?} in {}: refused although allowed: {msgs:?}",
                before.name()
            );
            check(op, before, status, after, restored);
            if let Op::DoStep(..) = op {
                let k = match status {
                    Fmi2Status::OK => 0,
                    Fmi2Status::Discard => 1,
                    _ => 2,
                };
                STEPS[k].fetch_add(1, Ordering::Relaxed);
            }
        }
        if logged && (status == Fmi2Status::Error || status == Fmi2Status::Discard) {
            assert!(
                !msgs.is_empty(),
                "call {k} {op:?}: {status:?} without a message"
            );
        }
        // Whatever happened, every readable Real is finite.
        if spec_allows(Func::GetReal, after) && k % 5 == 4 {
            for v in &run.f.table.vars {
                if v.ty == VarType::Real {
                    let mut x = [0.0];
                    let st = unsafe { fmi2GetReal(run.f.c, [v.vr].as_ptr(), 1, x.as_mut_ptr()) };
                    if st == Fmi2Status::OK {
                        assert!(x[0].is_finite(), "call {k}: {} = {}", v.name, x[0]);
                    }
                }
            }
        }
    }
    // The instance always comes back: Reset (unless Fatal, never reached), set up, step.
    let f = &run.f;
    assert_eq!(
        unsafe { fmi2Reset(f.c) },
        Fmi2Status::OK,
        "{:?}",
        f.messages()
    );
    f.init();
    assert_eq!(f.step(0.0, 0.2 * fixture().passage), Fmi2Status::OK);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(64),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_call_sequences(ops in sequence(1..30)) {
        run_sequence(&ops);
    }
}

#[test]
fn random_sequences_do_step() {
    // The generator must reach stepping, not only refusals: run a fixed-seed batch and count.
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = sequence(10..30);
    for _ in 0..32 {
        let ops = strategy.new_tree(&mut runner).unwrap().current();
        run_sequence(&ops);
    }
    let counts: Vec<usize> = STEPS.iter().map(|c| c.load(Ordering::Relaxed)).collect();
    eprintln!("DoStep outcomes (OK, Discard, Error) over the sequences so far: {counts:?}");
    assert!(counts[0] >= 10, "{counts:?}");
    assert!(counts[2] >= 5, "{counts:?}");
}

#[test]
fn a_typical_sequence_reaches_every_reachable_state() {
    // The generator's building blocks reach StepComplete, StepFailed-free runs, Terminated
    // and Error; this fixed sequence checks the checker itself against a known run.
    let ops = vec![
        Op::Setup(0.0, false, 0.0),
        Op::Enter,
        Op::SetReal(10_000, RealPick::Special(1.0)),
        Op::Exit,
        Op::GetState,
        Op::DoStep(TimePick::Now, 1.0),
        Op::Serialize(0),
        Op::DoStep(TimePick::Now, 0.3),
        Op::Deserialize(0, None),
        Op::SetState(1),
        Op::Terminate,
        Op::DoStep(TimePick::Now, 1.0),
        Op::SetState(0),
        Op::DoStep(TimePick::Now, 1.7),
        Op::Reset,
        Op::Exit,
    ];
    run_sequence(&ops);
}
