//! The FMU through its C API: instantiation (GUID, resource locations), get/set by value
//! reference, do-step semantics against the native model, FMU states and their
//! serialization, bad input and its messages.

use crate::fmi_common;

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::machine::State;
use tracksettle::fmi2::snapshot;
use tracksettle::model::{Model, StepOutcome};
use tracksettle::settlement::LawKind;

// ----------------------------------------------------------------------------------------
// Instantiation
// ----------------------------------------------------------------------------------------

#[test]
fn instantiate_accepts_the_usual_resource_locations() {
    let (dir, cfg) = resources("inst-uri", &default_small());
    let guid = cfg.table().guid();
    let plain = dir.to_string_lossy().to_string();
    assert!(
        plain.contains(' '),
        "the test directory name exercises percent-encoding"
    );
    let encoded = plain.replace(' ', "%20");
    for loc in [
        format!("file://{encoded}"),
        format!("file://{encoded}/"),
        format!("file:{encoded}"),
        format!("file:{encoded}/"),
        format!("file://localhost{encoded}/"),
        format!("file://{plain}/"),
    ] {
        let f = Fmu::try_new(&loc, &guid, FMI2_COSIMULATION, cfg.table());
        assert!(
            f.is_ok(),
            "{loc}: {:?}",
            f.err().map(|l| l.0.lock().unwrap().clone())
        );
    }
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_resources() {
    let (dir, cfg) = resources("inst-bad", &default_small());
    let guid = cfg.table().guid();
    let uri = tracksettle::fmi2::resources::dir_to_uri(&dir);
    let msg = |r: Result<Fmu, Box<Logs>>| -> String {
        match r {
            Ok(_) => panic!("instantiated"),
            Err(l) => {
                l.0.lock()
                    .unwrap()
                    .iter()
                    .map(|m| m.2.clone())
                    .collect::<Vec<_>>()
                    .join("\n")
            }
        }
    };
    let m = msg(Fmu::try_new(
        &uri,
        "{00000000-0000-0000-0000-000000000000}",
        FMI2_COSIMULATION,
        cfg.table(),
    ));
    assert!(m.contains("fmuGUID") && m.contains(&guid), "{m}");
    let m = msg(Fmu::try_new(&uri, &guid, FMI2_MODEL_EXCHANGE, cfg.table()));
    assert!(m.contains("Co-Simulation"), "{m}");
    let m = msg(Fmu::try_new(
        "file:///nonexistent/resources",
        &guid,
        FMI2_COSIMULATION,
        cfg.table(),
    ));
    assert!(m.contains("model.json"), "{m}");
    let m = msg(Fmu::try_new(
        "http://example.org/r",
        &guid,
        FMI2_COSIMULATION,
        cfg.table(),
    ));
    assert!(m.contains("fmuResourceLocation"), "{m}");
    // Another track (sleeper count) has another GUID.
    let (_, other) = resources("inst-other", &small_params(&[1e8; 7], LawKind::Guerin));
    assert_ne!(other.table().guid(), guid);
    // NULL callbacks: NULL, and no crash.
    let c = unsafe {
        fmi2Instantiate(
            cstr("x").as_ptr(),
            FMI2_COSIMULATION,
            cstr(&guid).as_ptr(),
            cstr(&uri).as_ptr(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
}

#[test]
fn instances_are_independent() {
    let a = Fmu::small("indep-a");
    let b = Fmu::small("indep-b");
    a.init();
    b.init();
    assert_eq!(a.set_real("cyclesPerPassage", 500.0), Fmi2Status::OK);
    let d = a.real("passageDuration");
    assert_eq!(a.step(0.0, d), Fmi2Status::OK);
    assert_eq!(b.real("cycles"), 0.0);
    assert_eq!(a.real("cycles"), 500.0);
    assert_eq!(b.real("cyclesPerPassage"), 1000.0);
}

// ----------------------------------------------------------------------------------------
// Get and set
// ----------------------------------------------------------------------------------------

#[test]
fn get_and_set_by_value_reference() {
    let f = Fmu::small("getset");
    let cfg = default_small();
    assert_eq!(f.set_real("vehicle.speed", 30.0), Fmi2Status::OK);
    assert_eq!(f.set_integer("settlement.law", 2), Fmi2Status::OK);
    assert_eq!(f.set_boolean("solver.window", false), Fmi2Status::OK);
    assert_eq!(f.set_real("sleeper[3].stiffness", 95e6), Fmi2Status::OK);
    assert_eq!(f.set_real("settlement.sato.b", 3.5), Fmi2Status::OK);
    assert_eq!(f.setup(0.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.real("vehicle.speed"), 30.0);
    assert_eq!(f.integer("settlement.law"), 2);
    assert!(!f.boolean("solver.window"));
    assert_eq!(f.real("sleeper[3].stiffness"), 95e6);
    assert_eq!(f.real("sleeper[2].stiffness"), cfg.track.stiffness[1]);
    assert_eq!(f.real("settlement.sato.b"), 3.5);
    assert_eq!(f.real("vehicle.axleLoad"), cfg.vehicle.axle_load);
    assert_eq!(
        f.real("contact.hertzConstant"),
        cfg.vehicle.contact.hertz_constant
    );
    // Calculated parameter and outputs are available in initialization mode.
    let d = f.real("passageDuration");
    let travel =
        cfg.track.length() + cfg.solver.lead_in + cfg.solver.lead_out + cfg.vehicle.wheelbase;
    assert!(
        (d - travel / 30.0).abs() < 2.0 * cfg.solver.time_step,
        "{d}"
    );
    let p = cfg.vehicle.static_wheel_load();
    assert!((f.real("wheel[1].contactForce") / p - 1.0).abs() < 1e-9);
    assert_eq!(f.exit(), Fmi2Status::OK);
    // Many values in one call.
    let names = ["cycles", "settlementMean", "settlementMax", "settlementStd"];
    let vrs: Vec<u32> = names.iter().map(|n| f.vr(n)).collect();
    let mut v = [f64::NAN; 4];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vrs.as_ptr(), 4, v.as_mut_ptr()) },
        Fmi2Status::OK
    );
    assert_eq!(v, [0.0; 4]);
    // Wrong type, unknown reference, NULL arrays.
    f.clear();
    let vr = [f.vr("passages")];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vr.as_ptr(), 1, v.as_mut_ptr()) },
        Fmi2Status::Error
    );
    assert!(
        f.logged(&["fmi2GetReal", "passages", "Integer"]),
        "{:?}",
        f.messages()
    );
    let vr = [999_999u32];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vr.as_ptr(), 1, v.as_mut_ptr()) },
        Fmi2Status::Error
    );
    assert!(
        f.logged(&["999999", "does not exist"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(
        unsafe { fmi2GetReal(f.c, std::ptr::null(), 1, v.as_mut_ptr()) },
        Fmi2Status::Error
    );
    assert!(f.logged(&["NULL"]));
    // No String variables.
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(
        unsafe { fmi2GetString(f.c, [0u32].as_ptr(), 1, &mut s) },
        Fmi2Status::Error
    );
    assert_eq!(
        f.state(),
        State::StepComplete,
        "refused calls leave the state alone"
    );
}

#[test]
fn what_can_be_set_when() {
    let f = Fmu::small("when");
    f.clear();
    assert_eq!(f.set_real("settlementMean", 1.0), Fmi2Status::Error);
    assert!(
        f.logged(&["settlementMean", "output", "cannot be set"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.set_real("passageDuration", 1.0), Fmi2Status::Error);
    assert!(f.logged(&["passageDuration", "calculatedParameter"]));
    f.init();
    f.clear();
    // While stepping: inputs and the tunable speed only.
    assert_eq!(f.set_real("cyclesPerPassage", 10.0), Fmi2Status::OK);
    assert_eq!(
        f.set_real("sleeper[1].settlementIncrement", 1e-6),
        Fmi2Status::OK
    );
    assert_eq!(f.set_real("vehicle.speed", 40.0), Fmi2Status::OK);
    assert_eq!(f.set_real("track.railMass", 50.0), Fmi2Status::Error);
    assert!(
        f.logged(&["track.railMass", "fixed parameter"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.set_integer("settlement.law", 3), Fmi2Status::Error);
    assert_eq!(
        f.real("track.railMass"),
        default_small().track.params.rail_mass
    );
    // A refused multi-value call changes nothing.
    let vrs = [f.vr("cyclesPerPassage"), f.vr("track.railMass")];
    assert_eq!(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, [77.0, 50.0].as_ptr()) },
        Fmi2Status::Error
    );
    assert_eq!(f.real("cyclesPerPassage"), 10.0);
}

#[test]
fn bad_values_name_the_variable_value_and_range() {
    let f = Fmu::small("bad");
    let cases: [(&str, f64, &str); 8] = [
        ("vehicle.speed", 0.0, "[0.1, 150]"),
        ("vehicle.axleLoad", -1.0, "[1000, 50000]"),
        ("vehicle.unsprungMass", f64::NAN, "[50, 10000]"),
        (
            "sleeper[2].stiffness",
            f64::INFINITY,
            "[100000, 10000000000]",
        ),
        ("track.sleeperSpacing", 0.0, "[0.3, 1.2]"),
        ("cyclesPerPassage", -5.0, ">= 0"),
        ("sleeper[1].settlementIncrement", f64::NAN, "finite"),
        ("settlement.semi.sigmaU", 0.0, "(0, inf)"),
    ];
    for (name, v, range) in cases {
        f.clear();
        assert_eq!(f.set_real(name, v), Fmi2Status::Error, "{name} = {v}");
        let shown = format!("{v}");
        assert!(
            f.logged(&[name, &shown, range]),
            "{name}: {:?}",
            f.messages()
        );
    }
    for (name, v, range) in [
        ("settlement.law", 6, "[0, 5]"),
        ("settlement.law", -1, "[0, 5]"),
        ("solver.elementsPerBay", 0, "[1, 64]"),
    ] {
        f.clear();
        assert_eq!(f.set_integer(name, v), Fmi2Status::Error);
        assert!(
            f.logged(&[name, &v.to_string(), range]),
            "{:?}",
            f.messages()
        );
    }
    // The instance survives: the defaults are intact, it initialises and steps.
    assert_eq!(
        f.real_in_init("vehicle.speed"),
        default_small().vehicle.speed
    );
    assert_eq!(f.exit(), Fmi2Status::OK);
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    // Bad step sizes and communication points.
    f.clear();
    assert_eq!(f.step(d, 0.0), Fmi2Status::Error);
    assert!(f.logged(&["communicationStepSize", "0", "> 0"]));
    assert_eq!(f.step(d, f64::NAN), Fmi2Status::Error);
    assert_eq!(f.step(d + 1.0, d), Fmi2Status::Error);
    assert!(f.logged(&["currentCommunicationPoint"]));
    assert_eq!(f.step(d, 1e300), Fmi2Status::Error);
    assert!(
        f.logged(&["communicationStepSize", "at most 1e6 passages"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.step(d, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 2);
}

trait InInit {
    fn real_in_init(&self, name: &str) -> f64;
}

impl InInit for Fmu {
    fn real_in_init(&self, name: &str) -> f64 {
        assert_eq!(self.setup(0.0), Fmi2Status::OK);
        assert_eq!(self.enter(), Fmi2Status::OK);
        self.real(name)
    }
}

#[test]
fn cross_checks_at_exit_initialization_mode() {
    let f = Fmu::small("cross");
    assert_eq!(f.setup(0.0), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    // Each value is in its range, but the axle load cannot carry the bogie and wheelset.
    assert_eq!(f.set_real("vehicle.axleLoad", 1500.0), Fmi2Status::OK);
    f.clear();
    assert_eq!(f.exit(), Fmi2Status::Error);
    assert!(
        f.logged(&["fmi2ExitInitializationMode", "vehicle.axleLoad", "1500"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.state(), State::InitializationMode);
    assert_eq!(f.set_real("vehicle.axleLoad", 20_000.0), Fmi2Status::OK);
    // sigma_t0 must stay below sigma_u.
    assert_eq!(f.set_real("settlement.semi.sigmaT0", 2e6), Fmi2Status::OK);
    f.clear();
    assert_eq!(f.exit(), Fmi2Status::Error);
    assert!(
        f.logged(&["settlement.semi.sigmaT0", "sigmaU"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.set_real("settlement.semi.sigmaT0", 140e3), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
}

// ----------------------------------------------------------------------------------------
// Stepping
// ----------------------------------------------------------------------------------------

/// Run `passages` passages natively (the model, no FMI) with `law`.
fn native(law: LawKind, passages: usize) -> Model {
    let mut p = default_small();
    p.law = law;
    let mut m = Model::new(p);
    m.initialize(0.0).unwrap();
    for _ in 0..passages {
        let d = m.passage_duration().unwrap();
        assert_eq!(m.advance(d).unwrap(), StepOutcome::Completed);
    }
    m
}

#[test]
fn one_step_of_passage_duration_is_one_passage_and_equals_native() {
    let f = Fmu::small("one-step");
    f.init();
    let d = f.real("passageDuration");
    let mut t = 0.0;
    for k in 1..=3 {
        assert_eq!(f.step(t, d), Fmi2Status::OK);
        t += d;
        assert_eq!(f.integer("passages"), k);
        assert_eq!(f.real("cycles"), 1000.0 * k as f64);
    }
    let m = native(LawKind::Guerin, 3);
    assert_bits_eq(
        &f.sleepers("settlement"),
        &m.progress().settlement,
        "settlement",
    );
    let peaks: Vec<f64> = m
        .progress()
        .last_peaks
        .iter()
        .map(|p| p.ballast_force)
        .collect();
    assert_bits_eq(&f.sleepers("forcePeak"), &peaks, "forcePeak");
    let defl: Vec<f64> = m
        .progress()
        .last_peaks
        .iter()
        .map(|p| p.deflection)
        .collect();
    assert_bits_eq(&f.sleepers("deflectionPeak"), &defl, "deflectionPeak");
    let s = m.stats();
    assert_eq!(f.real("settlementMean").to_bits(), s.mean.to_bits());
    assert_eq!(f.real("settlementMax").to_bits(), s.max.to_bits());
    assert_eq!(f.real("settlementStd").to_bits(), s.std.to_bits());
    assert!(s.max > 0.0 && s.std > 0.0);
}

#[test]
fn many_small_steps_give_the_same_bits() {
    let one = Fmu::small("steps-one");
    one.init();
    let d = one.real("passageDuration");
    assert_eq!(one.step(0.0, d), Fmi2Status::OK);
    assert_eq!(one.step(d, d), Fmi2Status::OK);
    for k in [7usize, 100] {
        let many = Fmu::small(&format!("steps-{k}"));
        many.init();
        let h = d / k as f64;
        let mut t = 0.0;
        let mut mid_forces = Vec::new();
        for _ in 0..2 * k {
            assert_eq!(many.step(t, h), Fmi2Status::OK, "{:?}", many.messages());
            t += h;
            mid_forces.push(many.real("wheel[1].contactForce"));
        }
        assert_eq!(many.integer("passages"), 2);
        assert_bits_eq(
            &many.sleepers("settlement"),
            &one.sleepers("settlement"),
            "settlement",
        );
        assert_bits_eq(
            &many.sleepers("forcePeak"),
            &one.sleepers("forcePeak"),
            "forcePeak",
        );
        // Mid-passage the vehicle is somewhere on the track: the contact force varies.
        let spread = mid_forces.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - mid_forces.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!(spread > 0.0);
    }
}

#[test]
fn a_step_ending_mid_passage_and_one_spanning_several() {
    let f = Fmu::small("span");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 0.5 * d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 0);
    assert_eq!(f.real("settlementMax"), 0.0);
    assert!(
        f.sleepers("force").iter().any(|x| *x != 0.0),
        "the vehicle is on the track"
    );
    assert_eq!(f.step(0.5 * d, 2.0 * d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 2);
    assert_eq!(f.step(2.5 * d, 0.5 * d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 3);
    let m = native(LawKind::Guerin, 3);
    assert_bits_eq(
        &f.sleepers("settlement"),
        &m.progress().settlement,
        "settlement",
    );
}

#[test]
fn speed_changes_take_effect_from_the_next_passage() {
    let f = Fmu::small("speed");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 0.5 * d), Fmi2Status::OK);
    assert_eq!(f.set_real("vehicle.speed", 30.0), Fmi2Status::OK);
    assert_eq!(f.real("vehicle.speed"), 30.0);
    assert_eq!(
        f.real("passageDuration"),
        d,
        "the passage in progress keeps its speed"
    );
    assert_eq!(f.step(0.5 * d, 0.5 * d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 1);
    let d2 = f.real("passageDuration");
    let v0 = default_small().vehicle.speed;
    assert!((d2 / d - v0 / 30.0).abs() < 1e-3, "{d} {d2}");
    assert_eq!(f.step(d, d2), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 2);
    // At a passage boundary the change applies to the passage about to start.
    assert_eq!(f.set_real("vehicle.speed", v0), Fmi2Status::OK);
    assert_eq!(f.real("passageDuration"), d);
}

#[test]
fn external_law_adds_the_increments() {
    let (dir, cfg) = resources("external", &small_params(&[1e8; 4], LawKind::External));
    let f = Fmu::new(&dir, &cfg);
    f.init();
    let inc = [1e-4, 2e-4, 0.0, -1e-5];
    for (i, x) in inc.iter().enumerate() {
        assert_eq!(
            f.set_real(&format!("sleeper[{}].settlementIncrement", i + 1), *x),
            Fmi2Status::OK
        );
    }
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert_eq!(f.step(d, d), Fmi2Status::OK);
    let s = f.sleepers("settlement");
    for (a, b) in s.iter().zip(inc) {
        assert_eq!(*a, 2.0 * b);
    }
    assert_eq!(f.real("settlementMax"), 4e-4);
}

#[test]
fn law_failure_is_a_discard_with_finite_outputs_and_recoverable() {
    let (dir, cfg) = resources(
        "failure",
        &small_params(&[100e6, 60e6, 130e6], LawKind::SemiAnalyticalClosed),
    );
    let f = Fmu::new(&dir, &cfg);
    assert_eq!(f.set_real("settlement.semi.sigmaT0", 0.0), Fmi2Status::OK);
    assert_eq!(f.set_real("settlement.semi.sigmaU", 1e3), Fmi2Status::OK);
    f.init();
    let d = f.real("passageDuration");
    let before = f.get_state();
    f.clear();
    assert_eq!(f.step(0.0, 3.0 * d), Fmi2Status::Discard);
    assert_eq!(f.state(), State::StepFailed);
    assert!(
        f.logged(&["settlement law failed", "sleeper[1]"]),
        "{:?}",
        f.messages()
    );
    assert_eq!(
        f.integer("passages"),
        1,
        "stops at the end of the failing passage"
    );
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Fmi2Status::OK
    );
    assert!((t - d).abs() < 1e-12);
    let mut st = Fmi2Status::OK;
    assert_eq!(
        unsafe { fmi2GetStatus(f.c, FMI2_DO_STEP_STATUS, &mut st) },
        Fmi2Status::OK
    );
    assert_eq!(st, Fmi2Status::Discard);
    assert_eq!(f.integer("failedSleepers"), 3);
    assert!(f.boolean("sleeper[2].failed"));
    for field in [
        "settlement",
        "forcePeak",
        "deflectionPeak",
        "force",
        "stressPeak",
    ] {
        assert!(f.sleepers(field).iter().all(|x| x.is_finite()), "{field}");
    }
    assert_eq!(
        f.sleepers("settlement"),
        vec![0.0; 3],
        "failed sleepers hold their level"
    );
    // Restore the state before the step: stepping is possible again.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.integer("failedSleepers"), 0);
    assert_eq!(f.set_real("cyclesPerPassage", 10.0), Fmi2Status::OK);
    assert_eq!(f.step(0.0, 0.5 * d), Fmi2Status::OK);
}

// ----------------------------------------------------------------------------------------
// FMU states
// ----------------------------------------------------------------------------------------

#[test]
fn state_save_restore_mid_passage_is_bit_exact() {
    let f = Fmu::small("state");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 1.3 * d), Fmi2Status::OK);
    let s = f.get_state();
    assert_eq!(f.step(1.3 * d, 1.7 * d), Fmi2Status::OK);
    let reference = (
        f.sleepers("settlement"),
        f.sleepers("forcePeak"),
        f.real("wheel[2].contactForce"),
    );
    // Run on differently, then go back.
    assert_eq!(f.set_real("cyclesPerPassage", 5000.0), Fmi2Status::OK);
    assert_eq!(f.step(3.0 * d, d), Fmi2Status::OK);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, Fmi2Status::OK);
    assert_eq!(
        f.real("cyclesPerPassage"),
        1000.0,
        "inputs are part of the state"
    );
    assert_eq!(f.integer("passages"), 1);
    assert_eq!(f.step(1.3 * d, 1.7 * d), Fmi2Status::OK);
    assert_bits_eq(&f.sleepers("settlement"), &reference.0, "settlement");
    assert_bits_eq(&f.sleepers("forcePeak"), &reference.1, "forcePeak");
    assert_eq!(
        f.real("wheel[2].contactForce").to_bits(),
        reference.2.to_bits()
    );
    // Overwrite an existing state, then free it.
    let mut s2 = s;
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s2) }, Fmi2Status::OK);
    assert_eq!(s2, s);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s2) }, Fmi2Status::OK);
    assert!(s2.is_null());
    f.clear();
    assert_eq!(
        unsafe { fmi2SetFMUstate(f.c, s) },
        Fmi2Status::Error,
        "freed"
    );
    assert!(f.logged(&["not a state of this instance"]));
}

#[test]
fn serialized_state_round_trips_into_a_fresh_instance() {
    let f = Fmu::small("ser-a");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 1.5 * d), Fmi2Status::OK);
    let s = f.get_state();
    let bytes = f.serialize(s);
    assert_eq!(&bytes[0..8], snapshot::MAGIC);
    assert_eq!(f.step(1.5 * d, 1.5 * d), Fmi2Status::OK);
    let want = f.sleepers("settlement");
    // A fresh instance, never initialised, takes the state and continues identically.
    let g = Fmu::small("ser-b");
    let gs = g.deserialize(&bytes).expect("deserialize");
    assert_eq!(
        unsafe { fmi2SetFMUstate(g.c, gs) },
        Fmi2Status::OK,
        "{:?}",
        g.messages()
    );
    assert_eq!(g.state(), State::StepComplete);
    assert_eq!(
        g.step(1.5 * d, 1.5 * d),
        Fmi2Status::OK,
        "{:?}",
        g.messages()
    );
    assert_bits_eq(&g.sleepers("settlement"), &want, "settlement");
    // Serialize again from the fresh instance: the same bytes.
    let again = g.serialize(gs);
    assert_eq!(again, bytes);
}

#[test]
fn bad_serialized_states_are_refused_with_a_reason() {
    let f = Fmu::small("ser-bad");
    f.init();
    let s = f.get_state();
    let bytes = f.serialize(s);
    let refuse = |b: &[u8], why: &str| {
        f.clear();
        let m = f.deserialize(b).expect_err("refused").join("\n");
        assert!(m.contains(why), "{why}: {m}");
    };
    refuse(&bytes[..bytes.len() - 1], "truncated");
    refuse(&bytes[..10], "shorter than");
    refuse(&[], "shorter than");
    let mut corrupt = bytes.clone();
    let last = corrupt.len() - 3;
    corrupt[last] ^= 0x40;
    refuse(&corrupt, "checksum");
    let mut version = bytes.clone();
    version[8] = 99;
    refuse(&version, "format version 99");
    let mut magic = bytes.clone();
    magic[0] = b'X';
    refuse(&magic, "magic");
    // A state of another FMU (other track, other GUID).
    let (dir, cfg) = resources("ser-other", &small_params(&[1e8; 9], LawKind::Guerin));
    let other = Fmu::new(&dir, &cfg);
    other.init();
    let os = other.get_state();
    let obytes = other.serialize(os);
    refuse(&obytes, "another FMU");
    // The instance is still fine.
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    // A foreign state pointer is refused by Set/Free.
    f.clear();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, os) }, Fmi2Status::Error);
    let mut os2 = os;
    assert_eq!(
        unsafe { fmi2FreeFMUstate(f.c, &mut os2) },
        Fmi2Status::Error
    );
    assert!(f.logged(&["not a state of this instance"]));
}

#[test]
fn unsupported_functions_say_why() {
    let f = Fmu::small("unsupported");
    f.init();
    f.clear();
    let vr = [f.vr("cycles")];
    let mut out = [0.0];
    assert_eq!(
        unsafe {
            fmi2GetDirectionalDerivative(
                f.c,
                vr.as_ptr(),
                1,
                vr.as_ptr(),
                1,
                [1.0].as_ptr(),
                out.as_mut_ptr(),
            )
        },
        Fmi2Status::Error
    );
    assert!(f.logged(&["providesDirectionalDerivative"]));
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, vr.as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr()) },
        Fmi2Status::Error
    );
    assert!(f.logged(&["canInterpolateInputs"]));
    assert_eq!(
        unsafe {
            fmi2GetRealOutputDerivatives(f.c, vr.as_ptr(), 1, [1].as_ptr(), out.as_mut_ptr())
        },
        Fmi2Status::Error
    );
    assert!(f.logged(&["maxOutputDerivativeOrder"]));
    assert_eq!(unsafe { fmi2CancelStep(f.c) }, Fmi2Status::Error);
    assert!(f.logged(&["fmi2CancelStep: Illegal call sequence."]));
    assert_eq!(f.state(), State::StepComplete);
}

#[test]
fn logging_follows_categories_and_debug_flag() {
    let f = Fmu::small("logging");
    f.init();
    let d = f.real("passageDuration");
    f.clear();
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert!(
        f.messages().is_empty(),
        "no debug messages unless asked: {:?}",
        f.messages()
    );
    let cats = [cstr("logEvents")];
    let ptrs = [cats[0].as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 1, ptrs.as_ptr()) },
        Fmi2Status::OK
    );
    assert_eq!(f.step(d, d), Fmi2Status::OK);
    assert!(f.logged(&["passage(s) completed"]), "{:?}", f.messages());
    // Errors are logged unless their category is switched off by name.
    let err = [cstr("logStatusError")];
    let eptr = [err[0].as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, FMI2_FALSE, 1, eptr.as_ptr()) },
        Fmi2Status::OK
    );
    f.clear();
    assert_eq!(f.set_real("vehicle.speed", -1.0), Fmi2Status::Error);
    assert!(f.messages().is_empty());
    let bad = [cstr("noSuchCategory")];
    let bptr = [bad[0].as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 0, std::ptr::null()) },
        Fmi2Status::OK
    );
    f.clear();
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 1, bptr.as_ptr()) },
        Fmi2Status::Error
    );
    assert!(
        f.logged(&["noSuchCategory", "logEvents"]),
        "{:?}",
        f.messages()
    );
    // Messages reach the logger as text (the logger asserts the "%s" format).
    f.clear();
    assert_eq!(f.set_real("vehicle.speed", f64::NAN), Fmi2Status::Error);
    assert!(f.logged(&["vehicle.speed", "NaN"]));
}

#[test]
fn a_numerical_failure_rolls_back_and_is_recoverable() {
    let (dir, cfg) = resources("rollback", &small_params(&[1e8; 3], LawKind::External));
    let f = Fmu::new(&dir, &cfg);
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(
        f.set_real("sleeper[2].settlementIncrement", 1e-4),
        Fmi2Status::OK
    );
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    let before = f.get_state();
    let (s0, force0) = (f.sleepers("settlement"), f.real("wheel[1].contactForce"));
    // An increment that takes the level beyond the engine's 1 m: the passage end fails.
    assert_eq!(
        f.set_real("sleeper[2].settlementIncrement", 2.0),
        Fmi2Status::OK
    );
    f.clear();
    assert_eq!(f.step(d, 1.5 * d), Fmi2Status::Error);
    assert_eq!(f.state(), State::Error);
    assert!(
        f.logged(&["fmi2DoStep", "sleeper[2].settlement", "rolled back"]),
        "{:?}",
        f.messages()
    );
    // Outputs are those before the step (finite).
    assert_eq!(f.integer("passages"), 1);
    assert_bits_eq(&f.sleepers("settlement"), &s0, "settlement");
    assert_eq!(f.real("wheel[1].contactForce").to_bits(), force0.to_bits());
    // Back to the saved state, continue with a sane increment.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, Fmi2Status::OK);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.step(d, d), Fmi2Status::OK, "{:?}", f.messages());
    assert_eq!(f.real("sleeper[2].settlement"), 2e-4);
}

#[test]
fn sleepers_outside_a_laws_validity_range_are_flagged() {
    // Fröhling's equation holds for 60-132 MN/m: 50 and 140 MN/m lie outside.
    let (dir, cfg) = resources(
        "oor",
        &small_params(&[50e6, 100e6, 140e6], LawKind::Frohling),
    );
    let f = Fmu::new(&dir, &cfg);
    f.init();
    let d = f.real("passageDuration");
    f.clear();
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert_eq!(f.integer("outOfRangeSleepers"), 2);
    assert!(
        f.boolean("sleeper[1].outOfRange")
            && !f.boolean("sleeper[2].outOfRange")
            && f.boolean("sleeper[3].outOfRange")
    );
    assert!(
        f.logged(&["outside the validity range", "sleeper[1], sleeper[3]"]),
        "{:?}",
        f.messages()
    );
    // Logged once, not every passage.
    f.clear();
    assert_eq!(f.step(d, d), Fmi2Status::OK);
    assert!(f.messages().is_empty(), "{:?}", f.messages());
}

#[test]
fn every_variable_reads_and_every_parameter_takes_its_start_value() {
    use tracksettle::fmi2::vars::{Causality, Value, VarType};
    let f = Fmu::small("every");
    let vars = f.table.vars.clone();
    // Set every parameter and input to its start value: the dispatch accepts each of them.
    for v in vars
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
    {
        let status = match v.start.unwrap() {
            Value::Real(x) => f.set_real(&v.name, x),
            Value::Integer(i) => f.set_integer(&v.name, i),
            Value::Boolean(b) => f.set_boolean(&v.name, b),
        };
        assert_eq!(status, Fmi2Status::OK, "{}: {:?}", v.name, f.messages());
    }
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 1.5 * d), Fmi2Status::OK);
    for v in &vars {
        match v.ty {
            VarType::Real => {
                let x = f.real(&v.name);
                assert!(x.is_finite(), "{} = {x}", v.name);
                if let Some(Value::Real(s)) = v.start {
                    if v.causality == Causality::Parameter {
                        assert_eq!(x, s, "{}", v.name);
                    }
                }
            }
            VarType::Integer => {
                let i = f.integer(&v.name);
                if let Some(Value::Integer(s)) = v.start {
                    assert_eq!(i, s, "{}", v.name);
                }
            }
            VarType::Boolean => {
                let b = f.boolean(&v.name);
                if let Some(Value::Boolean(s)) = v.start {
                    assert_eq!(b, s, "{}", v.name);
                }
            }
        }
    }
    assert_eq!(f.integer("passages"), 1);
}

#[test]
fn both_feedback_modes_run() {
    let mut results = Vec::new();
    for mode in [0, 1] {
        let f = Fmu::small(&format!("feedback-{mode}"));
        assert_eq!(f.set_integer("track.feedbackMode", mode), Fmi2Status::OK);
        assert_eq!(f.set_real("cyclesPerPassage", 1e5), Fmi2Status::OK);
        f.init();
        assert_eq!(f.integer("track.feedbackMode"), mode);
        let d = f.real("passageDuration");
        for k in 0..3 {
            assert_eq!(
                f.step(k as f64 * d, d),
                Fmi2Status::OK,
                "{:?}",
                f.messages()
            );
        }
        results.push(f.sleepers("forcePeak"));
    }
    assert_ne!(
        results[0], results[1],
        "the feedback mode changes the dynamics once sleepers have settled"
    );
    let f = Fmu::small("feedback-bad");
    assert_eq!(f.set_integer("track.feedbackMode", 2), Fmi2Status::Error);
    assert!(f.logged(&["track.feedbackMode", "2", "[0, 1]"]));
}
