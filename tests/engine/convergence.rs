//! Convergence of the per-sleeper peaks at the default settings (SolverParams::default()):
//! halving the time step and doubling the elements per bay each change every peak by < 1 %
//! (ballast force and deflection, which the settlement laws use, by < 0.5 %), and the
//! travelling window agrees with the whole-track integration.

use tracksettle::dynamics::{Passage, PassageResult, SolverParams};
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

fn run(t: &Track, v: &VehicleParams, s: &SolverParams) -> PassageResult {
    Passage::new(t, v, s).unwrap().run().unwrap()
}

/// Largest relative change over sleepers: [ballast force, deflection, pad force, Pdyn, wheel peaks].
fn change(a: &PassageResult, b: &PassageResult) -> [f64; 5] {
    let rel = |x: f64, y: f64| (x / y - 1.0).abs();
    let mut m = [0.0f64; 5];
    for (x, y) in a.sleepers.iter().zip(&b.sleepers) {
        m[0] = m[0].max(rel(x.ballast_force, y.ballast_force));
        m[1] = m[1].max(rel(x.deflection, y.deflection));
        m[2] = m[2].max(rel(x.pad_force, y.pad_force));
        m[3] = m[3].max(rel(x.wheel_load, y.wheel_load));
    }
    for j in 0..2 {
        m[4] = m[4]
            .max(rel(a.wheels[j].max_force, b.wheels[j].max_force))
            .max(rel(a.wheels[j].min_force, b.wheels[j].min_force));
    }
    m
}

fn check(name: &str, t: &Track, preset: VehiclePreset) {
    let v = VehicleParams::preset(preset);
    let d = SolverParams::default();
    let base = run(t, &v, &d);
    let half_dt = run(
        t,
        &v,
        &SolverParams {
            time_step: d.time_step / 2.0,
            ..d.clone()
        },
    );
    let double_ne = run(
        t,
        &v,
        &SolverParams {
            elements_per_bay: 2 * d.elements_per_bay,
            ..d.clone()
        },
    );
    let c_dt = change(&base, &half_dt);
    let c_ne = change(&base, &double_ne);
    eprintln!(
        "{name} {preset:?}: dt/2 changes [Fb, d, Fpad, Pdyn, wheel] by {:.3?} %",
        c_dt.map(|x| x * 100.0)
    );
    eprintln!(
        "{name} {preset:?}: 2×elements changes them by {:.3?} %",
        c_ne.map(|x| x * 100.0)
    );
    for (what, c) in [("dt/2", c_dt), ("2×elements", c_ne)] {
        assert!(
            c.iter().all(|&x| x < 0.01),
            "{name} {preset:?} {what}: {c:?}"
        );
        assert!(
            c[0] < 0.005 && c[1] < 0.005,
            "{name} {preset:?} {what}: Fb/d {c:?}"
        );
    }
}

#[test]
fn case1_class91_converged() {
    check("case1", &Track::case1(), VehiclePreset::Class91);
}

#[test]
fn case1_freight_converged() {
    check("case1", &Track::case1(), VehiclePreset::Freight);
}

#[test]
fn case2_class91_converged() {
    check("case2", &Track::case2(), VehiclePreset::Class91);
}

#[test]
fn window_agrees_with_the_whole_track() {
    for (name, t) in [("case1", Track::case1()), ("case2", Track::case2())] {
        for preset in [VehiclePreset::Class91, VehiclePreset::Freight] {
            let v = VehicleParams::preset(preset);
            let d = SolverParams::default();
            let w = run(&t, &v, &d);
            let f = run(
                &t,
                &v,
                &SolverParams {
                    window: false,
                    ..d.clone()
                },
            );
            let c = change(&w, &f);
            eprintln!(
                "{name} {preset:?}: window vs whole track {:.4?} %",
                c.map(|x| x * 100.0)
            );
            assert!(c.iter().all(|&x| x < 1e-3), "{name} {preset:?}: {c:?}");
        }
    }
}
