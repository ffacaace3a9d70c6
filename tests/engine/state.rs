//! state()/set_state(): a passage resumed from a saved state continues bit for bit, also
//! through a binary (postcard) round trip and in a fresh engine.

use tracksettle::dynamics::{Passage, PassageState, SolverParams};
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

#[test]
fn resume_is_bit_for_bit() {
    let track = Track::case1();
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let s = SolverParams::default();
    let mut a = Passage::new(&track, &v, &s).unwrap();
    let settle: Vec<f64> = (0..track.n_sleepers())
        .map(|i| 1e-4 * ((i as f64) * 0.7).sin().abs())
        .collect();
    a.set_settlement(&settle).unwrap();
    a.restart().unwrap();
    let half = a.n_steps() / 2 + 7;
    for _ in 0..half {
        a.step().unwrap();
    }
    let saved = a.state();
    let bytes = postcard::to_allocvec(&saved).unwrap();
    let restored: PassageState = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(restored, saved);
    // Run the original to the end.
    let ra = a.run().unwrap();
    let fa = [a.contact_force(0), a.contact_force(1)];
    // A fresh engine from the restored state.
    let mut b = Passage::new(&track, &v, &s).unwrap();
    b.set_state(&restored).unwrap();
    assert_eq!(b.steps_done(), half);
    let rb = b.run().unwrap();
    assert_eq!(ra, rb);
    assert_eq!(fa, [b.contact_force(0), b.contact_force(1)]);
    assert_eq!(a.state(), b.state());
    // The same engine rewound to the saved state.
    a.set_state(&restored).unwrap();
    assert_eq!(a.run().unwrap(), ra);
    // The next passage uses the settlement either way.
    a.restart().unwrap();
    b.restart().unwrap();
    assert_eq!(a.state(), b.state());
}

#[test]
fn resume_across_a_speed_change() {
    let track = Track::uniform(20, 80e6).unwrap();
    let v = VehicleParams::preset(VehiclePreset::Freight);
    let s = SolverParams::default();
    let mut a = Passage::new(&track, &v, &s).unwrap();
    a.set_speed(30.0).unwrap();
    a.restart().unwrap();
    for _ in 0..1000 {
        a.step().unwrap();
    }
    let st = a.state();
    let mut b = Passage::new(&track, &v, &s).unwrap();
    b.set_state(&st).unwrap();
    assert_eq!(b.dt(), a.dt());
    assert_eq!(b.n_steps(), a.n_steps());
    assert_eq!(a.run().unwrap(), b.run().unwrap());
}

#[test]
fn a_foreign_state_is_refused() {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let s = SolverParams::default();
    let a = Passage::new(&Track::uniform(20, 80e6).unwrap(), &v, &s).unwrap();
    let mut b = Passage::new(&Track::uniform(21, 80e6).unwrap(), &v, &s).unwrap();
    assert!(b.set_state(&a.state()).is_err());
    assert!(b.set_state(&PassageState::default()).is_err());
}
