//! The shared library itself (libtracksettle_fmi2.so, crates/fmi2, the FMU's binary): every
//! function of the FMI 2.0 CS API is exported under its C name, and an instance runs a passage
//! through the dlopened symbols.

use crate::fmi_common;

use std::path::PathBuf;

use fmi_common::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::machine::TABLE;
use tracksettle::fmi2::resources::dir_to_uri;

fn library_path() -> PathBuf {
    // The test executable is target/<profile>/deps/fmi_cdylib-…; cargo builds the cdylib of
    // the tracksettle-fmi2 dependency next to it.
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().join(tracksettle::FMU_LIBRARY)
}

#[test]
fn every_cs_function_is_exported() {
    let lib = unsafe { libloading::Library::new(library_path()) }
        .expect("libtracksettle_fmi2.so (cargo builds it with the tests)");
    for (_, name, _) in TABLE {
        let sym = format!("fmi2{name}\0");
        let f: Result<libloading::Symbol<*const ()>, _> = unsafe { lib.get(sym.as_bytes()) };
        assert!(f.is_ok(), "fmi2{name} is not exported");
    }
}

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> Fmi2Status;
type Plain = unsafe extern "C" fn(fmi2Component) -> Fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> Fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> Fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);

#[test]
fn a_passage_through_the_shared_library() {
    let (dir, cfg) = resources("cdylib", &default_small());
    let table = cfg.table();
    let guid = cstr(&table.guid());
    let uri = cstr(&dir_to_uri(&dir));
    let logs = Box::<Logs>::default();
    let cb = callbacks(&logs);
    let lib = unsafe { libloading::Library::new(library_path()) }.unwrap();
    unsafe {
        let inst: libloading::Symbol<Instantiate> = lib.get(b"fmi2Instantiate\0").unwrap();
        let setup: libloading::Symbol<Setup> = lib.get(b"fmi2SetupExperiment\0").unwrap();
        let enter: libloading::Symbol<Plain> = lib.get(b"fmi2EnterInitializationMode\0").unwrap();
        let exit: libloading::Symbol<Plain> = lib.get(b"fmi2ExitInitializationMode\0").unwrap();
        let get: libloading::Symbol<GetReal> = lib.get(b"fmi2GetReal\0").unwrap();
        let step: libloading::Symbol<DoStep> = lib.get(b"fmi2DoStep\0").unwrap();
        let free: libloading::Symbol<Free> = lib.get(b"fmi2FreeInstance\0").unwrap();
        let c = inst(
            cstr("so").as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null(), "{:?}", logs.0.lock().unwrap());
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::OK);
        assert_eq!(enter(c), Fmi2Status::OK);
        assert_eq!(exit(c), Fmi2Status::OK);
        let vr = |n: &str| table.by_name(n).unwrap().vr;
        let mut d = [0.0];
        assert_eq!(
            get(c, [vr("passageDuration")].as_ptr(), 1, d.as_mut_ptr()),
            Fmi2Status::OK
        );
        assert_eq!(step(c, 0.0, d[0], 1), Fmi2Status::OK);
        let mut out = [0.0; 2];
        assert_eq!(
            get(
                c,
                [vr("cycles"), vr("settlementMax")].as_ptr(),
                2,
                out.as_mut_ptr()
            ),
            Fmi2Status::OK
        );
        assert_eq!(out[0], 1000.0);
        assert!(out[1] > 0.0);
        // An illegal call through the library is refused and logged, not a crash.
        assert_eq!(enter(c), Fmi2Status::Error);
        free(c);
    }
    assert!(logs.0.lock().unwrap().iter().any(|m| m
        .2
        .contains("fmi2EnterInitializationMode: Illegal call sequence.")));
}
