//! What an adversarial outside master found: refused calls that changed something, resource
//! files that are not files, pointers to freed instances, huge array lengths, and numbers
//! printed with hundreds of digits.
use crate::fmi_common;

use std::ffi::c_char;
use std::path::{Path, PathBuf};

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::instance::{Instance, Log};
use tracksettle::fmi2::machine::State;
use tracksettle::fmi2::package::{FmuConfig, CONFIG_FILE};
use tracksettle::fmi2::resources::{dir_to_uri, resource_dir};
use tracksettle::fmi2::snapshot;

// ----------------------------------------------------------------------------------------
// Refused calls change nothing
// ----------------------------------------------------------------------------------------

fn set_debug_logging(f: &Fmu, on: bool, categories: &[&str]) -> Fmi2Status {
    let names: Vec<_> = categories.iter().map(|c| cstr(c)).collect();
    let ptrs: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
    unsafe { fmi2SetDebugLogging(f.c, on as fmi2Boolean, ptrs.len(), ptrs.as_ptr()) }
}

/// Debug messages (category logEvents) logged so far.
fn events(f: &Fmu) -> usize {
    let logs = f.logs.0.lock().unwrap();
    logs.iter().filter(|(_, c, _)| c == "logEvents").count()
}

#[test]
fn a_refused_set_debug_logging_changes_nothing() {
    let f = Fmu::small("debug-refused");
    // Logging is off (fmi2Instantiate with loggingOn = false): an unknown category is
    // refused and must not switch it on.
    assert_eq!(
        set_debug_logging(&f, true, &["logEvents", "noSuchCategory"]),
        Fmi2Status::Error
    );
    assert!(f.logged(&["fmi2SetDebugLogging", "noSuchCategory"]));
    assert_eq!(f.set_real("vehicle.speed", 30.0), Fmi2Status::OK);
    assert_eq!(events(&f), 0, "{:?}", f.messages());
    // Logging on: a refused call switching it off leaves it on.
    assert_eq!(set_debug_logging(&f, true, &[]), Fmi2Status::OK);
    assert_eq!(
        set_debug_logging(&f, false, &["logAll", "noSuchCategory"]),
        Fmi2Status::Error
    );
    f.clear();
    assert_eq!(f.set_real("vehicle.speed", 31.0), Fmi2Status::OK);
    assert_eq!(events(&f), 1, "{:?}", f.messages());
}

#[test]
fn after_a_failed_cross_check_what_was_set_reads_back() {
    let f = Fmu::small("cross-readback");
    assert_eq!(f.setup(0.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    // In range on its own, but too light to carry the bogie (a cross-check).
    assert_eq!(f.set_real("vehicle.axleLoad", 1500.0), Fmi2Status::OK);
    assert_eq!(f.set_real("vehicle.speed", 27.5), Fmi2Status::OK);
    assert_eq!(f.set_real("cyclesPerPassage", 250.0), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::Error);
    assert_eq!(f.state(), State::InitializationMode);
    // Parameters and inputs read back what was set ...
    assert_eq!(f.real("vehicle.axleLoad"), 1500.0);
    assert_eq!(f.real("vehicle.speed"), 27.5);
    assert_eq!(f.real("cyclesPerPassage"), 250.0);
    assert_eq!(f.real("sleeper[2].stiffness"), 90e6);
    assert_eq!(f.integer("settlement.law"), 1);
    // ... while a value that needs the engine is refused, saying why.
    f.clear();
    let vr = [f.vr("passageDuration")];
    let mut v = [f64::NAN];
    let st = unsafe { fmi2GetReal(f.c, vr.as_ptr(), 1, v.as_mut_ptr()) };
    assert_eq!(st, Fmi2Status::Error);
    assert!(
        f.logged(&["fmi2GetReal", "passageDuration", "vehicle.axleLoad"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.state(), State::InitializationMode);
    // Corrected, the instance initializes.
    assert_eq!(f.set_real("vehicle.axleLoad", 20_000.0), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
    assert!(f.real("passageDuration") > 0.0);
}

#[test]
fn a_state_set_fmu_state_would_refuse_is_refused_when_deserialised() {
    let f = Fmu::small("deser-validate");
    let (bytes, good) = f.mid_passage_state();
    let d = f.real("passageDuration");
    let before = f.sleepers("settlement");
    // Not running (so the parameter check at decoding is skipped) but with an engine state
    // built for a NaN time step, which no engine can be built for.
    let mut data = good.clone();
    data.model.running = false;
    data.model.params.solver.time_step = f64::NAN;
    let forged = snapshot::serialize(&data, &f.guid).unwrap();
    f.clear();
    let m = f
        .deserialize(&forged)
        .expect_err("a state no engine fits")
        .join(" ");
    assert!(
        m.contains("fmi2DeSerializeFMUstate") && m.contains("refused") && m.contains("timeStep"),
        "{m}"
    );
    // The instance is as it was and steps on.
    assert_eq!(f.state(), State::StepComplete);
    assert_bits_eq(&f.sleepers("settlement"), &before, "settlement");
    assert_eq!(
        f.step(0.5 * d, 0.5 * d),
        Fmi2Status::OK,
        "{:?}",
        f.messages()
    );
    // An engine state for another mesh: refused at decoding too.
    let mut data = good.clone();
    if let Some(p) = &mut data.model.passage {
        p.u.pop();
    }
    let forged = snapshot::serialize(&data, &f.guid).unwrap();
    let m = f
        .deserialize(&forged)
        .expect_err("a state of another mesh")
        .join(" ");
    assert!(m.contains("refused") && m.contains("track DOFs"), "{m}");
    // The true state still deserialises and restores.
    let ok = f.deserialize(&bytes).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, ok) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::StepComplete);
}

// ----------------------------------------------------------------------------------------
// Resources
// ----------------------------------------------------------------------------------------

/// A resources directory of the small track (in a directory of its own), its config, and the
/// path of its model.json.
fn resources_dir(tag: &str) -> (PathBuf, FmuConfig, PathBuf) {
    let (dir, config) = resources(tag, &default_small());
    let file = dir.join(CONFIG_FILE);
    (dir, config, file)
}

fn remove(dir: &Path) {
    let _ = std::fs::remove_dir_all(dir.parent().unwrap());
}

/// fmi2Instantiate on `dir`: must be refused with a message holding all of `parts`.
fn refused_instantiation(dir: &Path, config: &FmuConfig, parts: &[&str]) {
    let table = config.table();
    let guid = table.guid();
    match Fmu::try_new(&dir_to_uri(dir), &guid, FMI2_COSIMULATION, table) {
        Ok(_) => panic!("{}: instantiated", dir.display()),
        Err(logs) => {
            let logs = logs.0.lock().unwrap();
            assert!(
                logs.iter().any(|(_, _, m)| m.contains("fmi2Instantiate")
                    && parts.iter().all(|p| m.contains(p))),
                "{parts:?}: {logs:?}"
            );
        }
    }
}

#[test]
fn a_fifo_as_model_json_is_refused_without_opening_it() {
    use std::io::Write;
    use std::os::unix::fs::OpenOptionsExt;
    let (dir, config, file) = resources_dir("fifo");
    let json = std::fs::read(&file).unwrap();
    std::fs::remove_file(&file).unwrap();
    let c = cstr(file.to_str().unwrap());
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    // A writer that feeds the FIFO the real configuration once a reader opens it: an FMU
    // that reads the FIFO would instantiate.
    let path = file.clone();
    let writer = std::thread::spawn(move || {
        let mut w = std::fs::OpenOptions::new().write(true).open(&path).unwrap();
        let _ = w.write_all(&json);
    });
    refused_instantiation(&dir, &config, &[CONFIG_FILE, "not a regular file"]);
    // Release the writer (a non-blocking open for reading never waits).
    let reader = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(&file)
        .unwrap();
    writer.join().unwrap();
    drop(reader);
    remove(&dir);
}

#[test]
fn a_device_or_an_oversized_model_json_is_refused() {
    // A symlink to a device: /dev/null first (harmless to read), then /dev/zero (endless).
    for device in ["/dev/null", "/dev/zero"] {
        let (dir, config, file) = resources_dir("device");
        std::fs::remove_file(&file).unwrap();
        std::os::unix::fs::symlink(device, &file).unwrap();
        refused_instantiation(&dir, &config, &[CONFIG_FILE, "not a regular file"]);
        remove(&dir);
    }
    // A symlink to a regular file is followed.
    let (dir, config, file) = resources_dir("link");
    let real = dir.join("real.json");
    std::fs::rename(&file, &real).unwrap();
    std::os::unix::fs::symlink(&real, &file).unwrap();
    let table = config.table();
    let guid = table.guid();
    assert!(Fmu::try_new(&dir_to_uri(&dir), &guid, FMI2_COSIMULATION, table).is_ok());
    remove(&dir);
    // A regular file over the cap (sparse: no disk space used) is refused before reading.
    let (dir, config, file) = resources_dir("huge");
    let f = std::fs::OpenOptions::new().write(true).open(&file).unwrap();
    f.set_len(65 << 20).unwrap();
    drop(f);
    refused_instantiation(&dir, &config, &[CONFIG_FILE, "64 MiB"]);
    remove(&dir);
}

#[test]
fn query_and_fragment_in_a_resource_uri_are_refused() {
    for loc in [
        "file:///tmp/r?x=1",
        "file:///tmp/r#frag",
        "file:/tmp/r?",
        "file://localhost/tmp/r#",
    ] {
        let e = resource_dir(loc).expect_err(loc).to_string();
        assert!(
            e.contains("fmuResourceLocation") && e.contains("query or fragment"),
            "{loc}: {e}"
        );
    }
    // Encoded, they are ordinary characters of the path.
    assert_eq!(
        resource_dir("file:///tmp/a%3Fb%23c").unwrap(),
        PathBuf::from("/tmp/a?b#c")
    );
}

#[test]
fn a_plain_path_is_taken_literally() {
    for p in ["/tmp/a%20b/resources", "/tmp/100%/r", "/tmp/x?y#z"] {
        assert_eq!(resource_dir(p).unwrap(), PathBuf::from(p), "{p}");
    }
}

// ----------------------------------------------------------------------------------------
// Live instances
// ----------------------------------------------------------------------------------------

#[test]
fn an_instance_not_made_by_fmi2_instantiate_is_refused_even_with_intact_memory() {
    // A well-formed Instance whose address fmi2Instantiate never returned (as memory that
    // still holds a freed instance's bytes would look): refused without being used.
    let config = FmuConfig::new("forged", default_small());
    let table = config.table();
    let guid = table.guid();
    let log = Log::new(None, std::ptr::null_mut(), "forged", false);
    let mut forged = Box::new(Instance::new(log, table, guid, config.params));
    let c = &mut *forged as *mut Instance as fmi2Component;
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            Fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
        assert_eq!(fmi2Reset(c), Fmi2Status::Error);
        fmi2FreeInstance(c); // must not free it (the Box below does)
    }
    assert_eq!(forged.state, State::Instantiated);
    drop(forged);
}

/// Instantiate, free, then call the freed handle: every call is refused.
fn call_a_freed_instance() {
    let f = Fmu::small("freed");
    let c = f.c;
    std::mem::forget(f); // its Drop would free it again; free it by hand
    unsafe {
        fmi2FreeInstance(c);
        let vr = [0u32];
        let mut v = [0.0];
        assert_eq!(
            fmi2GetReal(c, vr.as_ptr(), 1, v.as_mut_ptr()),
            Fmi2Status::Error
        );
        assert_eq!(
            fmi2SetReal(c, vr.as_ptr(), 1, v.as_ptr()),
            Fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
        assert_eq!(fmi2Reset(c), Fmi2Status::Error);
        fmi2FreeInstance(c); // a double free is ignored
    }
}

#[test]
fn calls_on_a_freed_instance_are_refused() {
    call_a_freed_instance();
}

/// Set in the child process [`a_freed_instance_is_never_read_under_valgrind`] starts.
const VALGRIND_CHILD: &str = "TRACKSETTLE_FREED_INSTANCE_CHILD";

#[test]
fn freed_instance_child() {
    // The body valgrind watches; run natively it is one more check of the same calls.
    call_a_freed_instance();
    if std::env::var_os(VALGRIND_CHILD).is_some() {
        eprintln!("child done");
    }
}

#[test]
fn a_freed_instance_is_never_read_under_valgrind() {
    // valgrind is installed on every machine this project builds on: its absence fails.
    let exe = std::env::current_exe().unwrap();
    let out = std::process::Command::new("valgrind")
        .args(["--error-exitcode=97", "--quiet"])
        .arg(&exe)
        .args([
            "--exact",
            "refusals_and_resources::freed_instance_child",
            "--test-threads=1",
            "--nocapture",
        ])
        .env(VALGRIND_CHILD, "1")
        .output()
        .expect("valgrind must be installed (apt-get install valgrind)");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && err.contains("child done"),
        "{:?}\n{err}",
        out.status
    );
    assert!(!err.contains("Invalid read"), "{err}");
}

// ----------------------------------------------------------------------------------------
// Huge array lengths
// ----------------------------------------------------------------------------------------

#[test]
fn a_huge_nvr_with_a_bad_reference_is_refused_without_allocating() {
    let f = Fmu::small("huge-nvr");
    let speed = f.vr("vehicle.speed");
    let before = f.real_before_init("vehicle.speed");
    let bad = f.table.vars.len() as u32 + 7;
    // The bad reference first, then after a run of valid ones.
    let refs = vec![bad];
    let mut run = vec![speed; 100];
    run.push(bad);
    let values = vec![31.0; 101];
    for (k, vrs) in [refs.as_slice(), run.as_slice()].iter().enumerate() {
        for nvr in [usize::MAX / 2, usize::MAX / 32, 1 << 40] {
            f.clear();
            let st = unsafe { fmi2SetReal(f.c, vrs.as_ptr(), nvr, values.as_ptr()) };
            assert_eq!(st, Fmi2Status::Error, "case {k}, nvr {nvr}");
            assert!(
                f.logged(&[
                    "fmi2SetReal",
                    &format!("value reference {bad} does not exist")
                ]),
                "case {k}, nvr {nvr}: {:?}",
                f.messages()
            );
            assert!(!f.logged(&["internal error"]), "{:?}", f.messages());
            assert_eq!(f.state(), State::Instantiated);
            // Refused: nothing was set, not even the valid references before the bad one.
            assert_eq!(f.real_before_init("vehicle.speed"), before);
            let ints = vec![1i32; 101];
            let st = unsafe { fmi2SetInteger(f.c, vrs.as_ptr(), nvr, ints.as_ptr()) };
            assert_eq!(st, Fmi2Status::Error);
            let st = unsafe { fmi2SetBoolean(f.c, vrs.as_ptr(), nvr, ints.as_ptr()) };
            assert_eq!(st, Fmi2Status::Error);
            assert!(!f.logged(&["internal error"]), "{:?}", f.messages());
        }
    }
    // Getters write as they go and stop at the bad reference.
    f.init();
    let mut out = vec![0.0; 101];
    let st = unsafe { fmi2GetReal(f.c, run.as_ptr(), usize::MAX / 2, out.as_mut_ptr()) };
    assert_eq!(st, Fmi2Status::Error);
    assert!(!f.logged(&["internal error"]), "{:?}", f.messages());
}

trait BeforeInit {
    fn real_before_init(&self, name: &str) -> f64;
}

impl BeforeInit for Fmu {
    /// The value of a parameter in state Instantiated (where fmi2GetReal is not allowed).
    fn real_before_init(&self, name: &str) -> f64 {
        let table = &self.table;
        let inst = unsafe { &*(self.c as *const Instance) };
        let v = table.by_name(name).unwrap();
        tracksettle::fmi2::vars::get_real(&inst.model, v.id)
    }
}

// ----------------------------------------------------------------------------------------
// Numbers in messages
// ----------------------------------------------------------------------------------------

/// No message prints a number with a run of 20 or more digits.
fn compact(f: &Fmu) {
    for m in f.messages() {
        let longest = m
            .split(|c: char| !c.is_ascii_digit())
            .map(str::len)
            .max()
            .unwrap_or(0);
        assert!(longest < 20, "{} chars: {m}", m.len());
    }
}

#[test]
fn messages_print_huge_and_tiny_numbers_compactly() {
    let f = Fmu::small("numbers");
    f.clear();
    assert_eq!(f.set_real("vehicle.speed", 1e308), Fmi2Status::Error);
    assert!(f.logged(&["vehicle.speed = 1e308"]), "{:?}", f.messages());
    assert_eq!(f.set_real("vehicle.axleLoad", -1e300), Fmi2Status::Error);
    assert!(f.logged(&["-1e300"]), "{:?}", f.messages());
    assert_eq!(f.set_real("vehicle.speed", 5e-324), Fmi2Status::Error);
    assert!(f.logged(&["5e-324"]), "{:?}", f.messages());
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, 0, 0.0, 1e308, 1, 1e307),
            Fmi2Status::Error
        );
    }
    assert!(
        f.logged(&["stopTime = 1e307", "startTime = 1e308"]),
        "{:?}",
        f.messages()
    );
    compact(&f);
    f.init();
    f.clear();
    assert_eq!(f.step(0.0, 1e308), Fmi2Status::Error);
    assert_eq!(f.step(1e300, 1.0), Fmi2Status::Error);
    assert!(
        f.logged(&["communicationStepSize = 1e308"]),
        "{:?}",
        f.messages()
    );
    assert!(
        f.logged(&["currentCommunicationPoint = 1e300"]),
        "{:?}",
        f.messages()
    );
    compact(&f);
    // Ordinary numbers print as before.
    f.clear();
    assert_eq!(f.set_real("cyclesPerPassage", -2.5), Fmi2Status::Error);
    assert!(f.logged(&["cyclesPerPassage = -2.5"]), "{:?}", f.messages());
}

#[test]
fn the_model_prints_huge_times_compactly() {
    // The model's own messages (here: a start time far beyond the resolvable range, and a
    // communication point behind the model time) use the same number format.
    let mut m = tracksettle::model::Model::new(default_small());
    let e = m.initialize(1e300).unwrap_err().to_string();
    assert!(e.contains("startTime = 1e300 "), "{} chars: {e}", e.len());
    assert!(e.len() < 400, "{} chars: {e}", e.len());
    m.initialize(1e6).unwrap();
    let e = m.advance_to(-1e300).unwrap_err().to_string();
    assert!(e.contains("-1e300"), "{} chars: {e}", e.len());
    assert!(e.len() < 400, "{} chars: {e}", e.len());
}
