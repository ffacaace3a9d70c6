//! Run-in/run-out uniformity and load redistribution around a soft sleeper.

use tracksettle::dynamics::{Passage, SolverParams};
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

#[test]
fn run_in_and_run_out_leave_a_uniform_track_uniform() {
    // Smooth uniform track at the case-1 mean: the peak ballast forces of all 80 measured
    // sleepers, first and last included, agree within 1 %.
    // Also at the case-2 mean (36 MN/m), where the response reaches further.
    for (preset, k) in [
        (VehiclePreset::Class91, 109.7e6),
        (VehiclePreset::Freight, 109.7e6),
        (VehiclePreset::Class91, 36e6),
        (VehiclePreset::Freight, 36e6),
    ] {
        let v = VehicleParams::preset(preset);
        let track = Track::uniform(80, k).unwrap();
        let r = Passage::new(&track, &v, &SolverParams::default())
            .unwrap()
            .run()
            .unwrap();
        let f: Vec<f64> = r.sleepers.iter().map(|s| s.ballast_force).collect();
        let (lo, hi) = f
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let spread = hi / lo - 1.0;
        eprintln!(
            "{preset:?}: peak ballast force {:.3}..{:.3} kN, spread {:.3} %",
            lo / 1e3,
            hi / 1e3,
            spread * 100.0
        );
        assert!(spread < 0.01, "{preset:?}: spread {:.3} %", spread * 100.0);
        let d: Vec<f64> = r.sleepers.iter().map(|s| s.deflection).collect();
        let (dlo, dhi) = d
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        assert!(dhi / dlo - 1.0 < 0.01);
    }
}

#[test]
fn a_soft_sleeper_carries_less_and_its_neighbours_more() {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let n = 30;
    let mut track = Track::uniform(n, 100e6).unwrap();
    let base = Passage::new(&track, &v, &SolverParams::default())
        .unwrap()
        .run()
        .unwrap();
    let soft = 15;
    track.stiffness[soft] = 30e6;
    let r = Passage::new(&track, &v, &SolverParams::default())
        .unwrap()
        .run()
        .unwrap();
    let f = |r: &tracksettle::dynamics::PassageResult, i: usize| r.sleepers[i].ballast_force;
    eprintln!(
        "uniform {:.2} kN; soft sleeper {:.2} kN, neighbours {:.2} / {:.2} kN; soft deflection {:.3} mm vs {:.3} mm",
        f(&base, soft) / 1e3,
        f(&r, soft) / 1e3,
        f(&r, soft - 1) / 1e3,
        f(&r, soft + 1) / 1e3,
        r.sleepers[soft].deflection * 1e3,
        base.sleepers[soft].deflection * 1e3
    );
    assert!(f(&r, soft) < 0.8 * f(&base, soft));
    assert!(f(&r, soft - 1) > 1.03 * f(&base, soft - 1));
    assert!(f(&r, soft + 1) > 1.03 * f(&base, soft + 1));
    // The soft sleeper deflects more although it carries less.
    assert!(r.sleepers[soft].deflection > 1.5 * base.sleepers[soft].deflection);
    // Far away nothing changes (< 0.5 %).
    assert!((f(&r, 3) / f(&base, 3) - 1.0).abs() < 5e-3);
    assert!((f(&r, n - 3) / f(&base, n - 3) - 1.0).abs() < 5e-3);
}
