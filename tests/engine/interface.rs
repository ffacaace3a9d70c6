//! Second feedback mode (FeedbackMode::SleeperBallast): settlement at the sleeper–ballast
//! interface, tension-free trackbed, self-weight included.

use tracksettle::dynamics::{Passage, PassageResult, PassageState, SolverParams};
use tracksettle::track::{FeedbackMode, Track};
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

fn run(track: &Track, settlement: &[f64]) -> PassageResult {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let mut p = Passage::new(track, &v, &SolverParams::default()).unwrap();
    p.set_settlement(settlement).unwrap();
    p.restart().unwrap();
    p.run().unwrap()
}

fn max_rel(a: &PassageResult, b: &PassageResult) -> f64 {
    a.sleepers
        .iter()
        .zip(&b.sleepers)
        .map(|(x, y)| {
            (x.ballast_force / y.ballast_force - 1.0)
                .abs()
                .max((x.deflection / y.deflection - 1.0).abs())
                .max((x.wheel_load / y.wheel_load - 1.0).abs())
        })
        .fold(0.0, f64::max)
}

#[test]
fn without_settlement_both_modes_agree_unless_sleepers_lift() {
    // Ahead of and behind the wheels the rail lifts (BOEF: ≈ 7 % of the peak deflection
    // ≈ 1.6 m from the load, ≈ 30 µm), more than the ≈ 18 µm the track's self-weight
    // compresses the trackbed: with the tension-free interface those sleepers lift off,
    // which the linear rail-irregularity mode cannot show (measured: 0.28 % on the peaks).
    // Heavy sleepers (2 t: ≈ 0.2 mm self-weight compression) never lift, and then both
    // modes agree but for the rail's own sag between sleepers and the approximate as-built
    // pre-compression near the rail ends (measured 8.5e-5).
    let rail = Track::case1();
    let mut iface = rail.clone();
    iface.feedback = FeedbackMode::SleeperBallast;
    let zero = vec![0.0; rail.n_sleepers()];
    let d_light = max_rel(&run(&iface, &zero), &run(&rail, &zero));
    let mut heavy_rail = rail.clone();
    heavy_rail.params.sleeper_mass = 2000.0;
    let mut heavy_iface = heavy_rail.clone();
    heavy_iface.feedback = FeedbackMode::SleeperBallast;
    let d_heavy = max_rel(&run(&heavy_iface, &zero), &run(&heavy_rail, &zero));
    eprintln!(
        "interface vs rail mode, no settlement: {:.3} % (default sleepers), {:.1e} (heavy)",
        d_light * 100.0,
        d_heavy
    );
    assert!(d_heavy < 5e-4, "{d_heavy}");
    assert!(d_light < 0.01, "{d_light}");
}

#[test]
fn a_uniform_settlement_changes_nothing() {
    let mut t = Track::case1();
    t.feedback = FeedbackMode::SleeperBallast;
    let n = t.n_sleepers();
    let d = max_rel(&run(&t, &vec![5e-3; n]), &run(&t, &vec![0.0; n]));
    assert!(d < 1e-6, "{d}");
}

#[test]
fn a_sleeper_over_a_void_hangs_and_its_neighbours_carry_more() {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let mut t = Track::uniform(30, 100e6).unwrap();
    t.feedback = FeedbackMode::SleeperBallast;
    let n = t.n_sleepers();
    let base = run(&t, &vec![0.0; n]);
    let mut s = vec![0.0; n];
    let i = 15;
    s[i] = 0.3e-3; // more than the rail sags under the hanging half sleeper: a void
    let mut p = Passage::new(&t, &v, &SolverParams::default()).unwrap();
    p.set_settlement(&s).unwrap();
    p.restart().unwrap();
    // With the vehicle far away the sleeper hangs: no vehicle-induced force, and the
    // vehicle's loads still all reach the ballast.
    assert_eq!(p.sleeper_force(i), 0.0);
    let two_p = 2.0 * v.static_wheel_load();
    assert!(
        (p.total_ballast_force() / two_p - 1.0).abs() < 1e-3,
        "{}",
        p.total_ballast_force()
    );
    let r = p.run().unwrap();
    let f = |r: &PassageResult, k: usize| r.sleepers[k].ballast_force;
    eprintln!(
        "void of 0.3 mm under sleeper {i}: its peak {:.2} kN (intact {:.2}), neighbours {:.2}/{:.2} kN (intact {:.2}); sleeper moves {:.3} mm",
        f(&r, i) / 1e3,
        f(&base, i) / 1e3,
        f(&r, i - 1) / 1e3,
        f(&r, i + 1) / 1e3,
        f(&base, i - 1) / 1e3,
        r.sleepers[i].deflection * 1e3
    );
    assert!(f(&r, i) < 0.8 * f(&base, i));
    assert!(f(&r, i - 1) > 1.05 * f(&base, i - 1) && f(&r, i + 1) > 1.05 * f(&base, i + 1));
    // The hanging sleeper travels through its void before it bears.
    assert!(r.sleepers[i].deflection > base.sleepers[i].deflection + 0.1e-3);
}

#[test]
fn interface_state_resumes_bit_for_bit() {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let mut t = Track::case1();
    t.feedback = FeedbackMode::SleeperBallast;
    let s: Vec<f64> = (0..t.n_sleepers())
        .map(|i| 0.5e-3 * ((i as f64) * 1.3).sin().abs())
        .collect();
    let mut a = Passage::new(&t, &v, &SolverParams::default()).unwrap();
    a.set_settlement(&s).unwrap();
    a.restart().unwrap();
    for _ in 0..a.n_steps() / 3 {
        a.step().unwrap();
    }
    let st: PassageState =
        postcard::from_bytes(&postcard::to_allocvec(&a.state()).unwrap()).unwrap();
    let ra = a.run().unwrap();
    let mut b = Passage::new(&t, &v, &SolverParams::default()).unwrap();
    b.set_state(&st).unwrap();
    assert_eq!(b.run().unwrap(), ra);
}
