//! Leaks: 1000 instantiate/free cycles (each with initialization, i.e. the engine
//! built, and some refused instantiations) and 1000 FMU-state get/serialize/deserialize/free
//! cycles leave the live heap where it was. Counted by a global allocator wrapping the
//! system one; this file holds a single test so no other test allocates meanwhile.

#[path = "fmu/fmi_common/mod.rs"]
mod fmi_common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicI64, AtomicU64, Ordering};

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::resources::dir_to_uri;

struct Counting;

static LIVE_BYTES: AtomicI64 = AtomicI64::new(0);
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc(layout);
        if !p.is_null() {
            LIVE_BYTES.fetch_add(layout.size() as i64, Ordering::Relaxed);
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
        LIVE_BYTES.fetch_sub(layout.size() as i64, Ordering::Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = System.realloc(ptr, layout, new_size);
        if !p.is_null() {
            LIVE_BYTES.fetch_add(new_size as i64 - layout.size() as i64, Ordering::Relaxed);
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        p
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn live() -> i64 {
    LIVE_BYTES.load(Ordering::SeqCst)
}

/// Growth allowed over 1000 cycles [bytes]: far below one leaked instance or state per
/// cycle (each is kilobytes), above allocator-independent one-off caches.
const SLACK: i64 = 4096;

fn instantiate(loc: &str, guid: &str) -> fmi2Component {
    // The logger records into a Logs that lives as long as the call; messages are only
    // produced for refusals here, and those are checked.
    let logs = Logs::default();
    let cb = callbacks(&logs);
    let (name, g, l) = (cstr("mem"), cstr(guid), cstr(loc));
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_COSIMULATION,
            g.as_ptr(),
            l.as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    if c.is_null() {
        assert!(
            logs.0
                .lock()
                .unwrap()
                .iter()
                .any(|(_, _, m)| m.contains("fmuGUID")),
            "{:?}",
            logs.0.lock().unwrap()
        );
    } else {
        // The instance keeps a pointer to `logs` as its environment: it must not log after
        // this function returns, so switch every category off.
        let cats = [cstr("logAll")];
        let ptrs: Vec<_> = cats.iter().map(|c| c.as_ptr()).collect();
        assert_eq!(
            unsafe { fmi2SetDebugLogging(c, FMI2_FALSE, 1, ptrs.as_ptr()) },
            Fmi2Status::OK
        );
    }
    c
}

fn cycle(loc: &str, guid: &str) {
    let c = instantiate(loc, guid);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::OK);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, FMI2_TRUE), Fmi2Status::OK);
        // A state left allocated at free time must be freed by fmi2FreeInstance.
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), Fmi2Status::OK);
        fmi2FreeInstance(c);
    }
    // A refused instantiation (wrong GUID) leaves nothing behind either.
    assert!(instantiate(loc, "{00000000-0000-0000-0000-000000000000}").is_null());
}

fn state_cycle(c: fmi2Component) {
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), Fmi2Status::OK);
        let mut n = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), Fmi2Status::OK);
        let mut buf = vec![0 as fmi2Byte; n];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), n),
            Fmi2Status::OK
        );
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), n, &mut s2),
            Fmi2Status::OK
        );
        assert_eq!(fmi2SetFMUstate(c, s2), Fmi2Status::OK);
        // Overwriting an existing state reuses it.
        assert_eq!(fmi2GetFMUstate(c, &mut s2), Fmi2Status::OK);
        // A refused deserialization allocates nothing that stays.
        let mut s3: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), n - 1, &mut s3),
            Fmi2Status::Error
        );
        assert!(s3.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut s), Fmi2Status::OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s2), Fmi2Status::OK);
    }
}

#[test]
fn a_thousand_cycles_leave_the_heap_as_it_was() {
    let (dir, cfg) = resources("mem", &default_small());
    let loc = dir_to_uri(&dir);
    let guid = cfg.table().guid();
    // The counter sees a leak: a forgotten 10 kB buffer shows up as growth.
    let before = live();
    std::mem::forget(vec![0u8; 10_000]);
    assert!(
        live() - before >= 10_000,
        "the counting allocator is installed"
    );
    for _ in 0..10 {
        cycle(&loc, &guid); // warm-up: one-off lazily initialised data
    }
    let (before, allocs_before) = (live(), ALLOCATIONS.load(Ordering::SeqCst));
    for _ in 0..1000 {
        cycle(&loc, &guid);
    }
    let growth = live() - before;
    let allocs = ALLOCATIONS.load(Ordering::SeqCst) - allocs_before;
    eprintln!("1000 instantiate/initialize/step/free cycles: live heap growth {growth} B over {allocs} allocations");
    assert!(allocs > 1000, "the counter sees the FMU's allocations");
    assert!(growth <= SLACK, "instantiate/free leaks: {growth} B");

    // 1000 FMU state cycles on one running instance.
    let c = instantiate(&loc, &guid);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::OK);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::OK);
        assert_eq!(fmi2DoStep(c, 0.0, 5e-3, FMI2_TRUE), Fmi2Status::OK);
    }
    for _ in 0..10 {
        state_cycle(c);
    }
    let before = live();
    for _ in 0..1000 {
        state_cycle(c);
    }
    let growth = live() - before;
    eprintln!(
        "1000 FMU state get/serialize/deserialize/set/free cycles: live heap growth {growth} B"
    );
    assert!(growth <= SLACK, "FMU state cycles leak: {growth} B");
    unsafe { fmi2FreeInstance(c) };
    let _ = std::fs::remove_dir_all(dir.parent().unwrap());
}
