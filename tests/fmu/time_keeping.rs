//! Outside masters' time arithmetic (docs/fmu.md, "Time keeping"): libcosim's step sizes
//! truncated to whole nanoseconds, fmpy's t = start + k·h, one step over many passages, a
//! communication point a little off the FMU's clock. Each must complete every passage it
//! reaches (never fmi2OK with a passage left unfinished) and give the same settlement, bit
//! for bit, as a master stepping exactly `passageDuration`. Also: times too large for the
//! internal step are refused (a step there would never end).

use crate::fmi_common;

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;

/// An instance of the default small track at `speed` [m/s], initialized at `start` [s].
fn small_at(tag: &str, speed: f64, start: f64) -> Fmu {
    let (dir, cfg) = resources(tag, &default_small());
    let f = Fmu::new(&dir, &cfg);
    assert_eq!(f.set_real("vehicle.speed", speed), Fmi2Status::OK);
    assert_eq!(f.setup(start), Fmi2Status::OK, "{:?}", f.messages());
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
    f
}

/// Settlement after `passages` steps of exactly passageDuration (the Rust master's way).
fn reference(speed: f64, start: f64, passages: usize) -> Vec<f64> {
    let f = small_at("reference", speed, start);
    let d = f.real("passageDuration");
    let mut t = start;
    for _ in 0..passages {
        assert_eq!(f.step(t, d), Fmi2Status::OK);
        t += d;
    }
    assert_eq!(f.integer("passages"), passages as i32);
    f.sleepers("settlement")
}

/// Step along `points` (communication points, as the master computes them) and check that
/// after each step exactly the passages it reached are complete.
fn step_along(f: &Fmu, points: &[f64], passages_after: impl Fn(usize) -> i32) {
    for (k, w) in points.windows(2).enumerate() {
        let s = f.step(w[0], w[1] - w[0]);
        assert_eq!(s, Fmi2Status::OK, "step {k}: {:?}", f.messages());
        assert_eq!(
            f.integer("passages"),
            passages_after(k),
            "after step {k} to t = {}: a passage left unfinished",
            w[1]
        );
    }
}

#[test]
fn nanosecond_truncated_steps_finish_every_passage() {
    // libcosim keeps time in whole nanoseconds and truncates the step size to them. The
    // first speed whose passage loses more than 0.3 ns to the truncation:
    let (speed, f, d, h_ns) = [41.0, 43.0, 47.0, 53.0, 59.0, 61.0]
        .into_iter()
        .find_map(|speed| {
            let f = small_at("ns", speed, 0.0);
            let d = f.real("passageDuration");
            let h_ns = (d * 1e9).floor() as i64;
            (d - h_ns as f64 * 1e-9 > 3e-10).then_some((speed, f, d, h_ns))
        })
        .expect("a speed whose passage is not a whole number of ns");
    assert!(d > h_ns as f64 * 1e-9);
    let points: Vec<f64> = (0..=100i64).map(|k| (k * h_ns) as f64 * 1e-9).collect();
    step_along(&f, &points, |k| k as i32 + 1);
    assert_bits_eq(
        &f.sleepers("settlement"),
        &reference(speed, 0.0, 100),
        "ns-truncated steps vs exact passages",
    );
}

/// An initialised small-track FMU with a coarse time step (short passages to run many) at
/// the large start time 2e5 s (where floating-point drift shows early): with its resources
/// directory, the start time and passageDuration.
fn coarse_at_large_start(tag: &str) -> (std::path::PathBuf, Fmu, f64, f64) {
    let (dir, cfg) = resources(tag, &default_small());
    let f = Fmu::new(&dir, &cfg);
    assert_eq!(f.set_real("solver.timeStep", 5e-3), Fmi2Status::OK);
    let start = 2.0e5;
    assert_eq!(f.setup(start), Fmi2Status::OK);
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
    let d = f.real("passageDuration");
    (dir, f, start, d)
}

#[test]
fn a_product_time_grid_over_ten_thousand_passages_finishes_every_passage() {
    // fmpy.simulate_fmu: t_k = start + k·h with h = passageDuration; the FMU's own passage
    // grid is a running sum, which drifts from the product. A large start time makes the
    // drift show within 10 000 passages (at start 0 it needs more), a large time step keeps
    // the test short.
    let (_dir, f, start, d) = coarse_at_large_start("grid");
    let points: Vec<f64> = (0..=10_000).map(|k| start + k as f64 * d).collect();
    step_along(&f, &points, |k| k as i32 + 1);
}

#[test]
fn one_step_over_ten_thousand_passages_finishes_them_all() {
    let (_dir, f, start, d) = coarse_at_large_start("long");
    assert_eq!(
        f.step(start, 10_000.0 * d),
        Fmi2Status::OK,
        "{:?}",
        f.messages()
    );
    assert_eq!(f.integer("passages"), 10_000);
    // The next passage is whole too (the FMU's clock is the master's).
    assert_eq!(f.step(start + 10_000.0 * d, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 10_001);
}

#[test]
fn a_communication_point_half_a_nanosecond_early_is_the_fmus_time() {
    let speed = 41.0;
    let f = small_at("early", speed, 0.0);
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 1);
    // The master's clock is 5e-10 s behind the FMU's; its step of d reaches the passage end.
    let t = d - 5e-10;
    assert_eq!(f.step(t, d), Fmi2Status::OK, "{:?}", f.messages());
    assert_eq!(
        f.integer("passages"),
        2,
        "the second passage left unfinished"
    );
    assert_eq!(f.step(t + d, d), Fmi2Status::OK, "{:?}", f.messages());
    assert_eq!(f.integer("passages"), 3);
    assert_bits_eq(
        &f.sleepers("settlement"),
        &reference(speed, 0.0, 3),
        "early point vs exact passages",
    );
    // Far off is still refused, naming the value and the tolerance.
    f.clear();
    assert_eq!(f.step(t + 2.0 * d + 1e-3, d), Fmi2Status::Error);
    assert!(
        f.logged(&[
            "currentCommunicationPoint",
            "expected the FMU's time",
            "within"
        ]),
        "{:?}",
        f.messages()
    );
}

#[test]
fn a_start_time_that_cannot_resolve_the_step_is_refused() {
    // At 1e17 s, t + passageDuration == t: a step would never end.
    let f = Fmu::small("huge-start");
    for start in [1e17, -1e17, 1e12] {
        f.clear();
        assert_eq!(f.setup(start), Fmi2Status::Error, "startTime = {start:e}");
        assert!(
            f.logged(&[
                "startTime",
                &format!("{}", tracksettle::error::Num(start)),
                "out of range",
                "a finite time in (-"
            ]),
            "{:?}",
            f.messages()
        );
    }
    f.clear();
    let stop = unsafe { fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1e17) };
    assert_eq!(stop, Fmi2Status::Error);
    assert!(
        f.logged(&["stopTime", "out of range"]),
        "{:?}",
        f.messages()
    );
    // A large but resolvable start still runs exact passages.
    f.clear();
    assert_eq!(f.setup(1e6), Fmi2Status::OK, "{:?}", f.messages());
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
    let d = f.real("passageDuration");
    assert_eq!(f.step(1e6, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 1);
    // A step whose end lies beyond the resolvable range (2^21 s at this dt) is refused too.
    let g = small_at("near-limit", 55.0, 2.0e6);
    assert_eq!(g.step(2.0e6, 2.0e5), Fmi2Status::Error);
    assert!(
        g.logged(&["communication point", "out of range", "a finite time in (-"]),
        "{:?}",
        g.messages()
    );
    assert_eq!(g.integer("passages"), 0, "nothing was run");
}

#[test]
fn a_coarse_time_step_makes_the_start_time_limit_larger() {
    // The limit follows the internal step: a start refused at the default dt is fine at a
    // 50 times larger one, and both limits are stated in the message.
    let f = Fmu::small("coarse");
    f.clear();
    assert_eq!(f.setup(2e7), Fmi2Status::Error);
    assert_eq!(f.set_real("solver.timeStep", 1e-2), Fmi2Status::OK);
    assert_eq!(f.setup(2e7), Fmi2Status::OK, "{:?}", f.messages());
    assert_eq!(f.enter(), Fmi2Status::OK);
    assert_eq!(f.exit(), Fmi2Status::OK, "{:?}", f.messages());
    let d = f.real("passageDuration");
    assert_eq!(f.step(2e7, d), Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 1);
}
