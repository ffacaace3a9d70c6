//! Loss of contact: allowed, counted, and the solution stays finite; contact forces are
//! never negative.

use tracksettle::dynamics::{Passage, SolverParams};
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

#[test]
fn wheels_may_lose_contact_and_it_is_counted() {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    // Ten times the FRA class 6 profile (SD ≈ 30 mm): the wheels jump.
    let mut t = Track::case1();
    t.irregularity_scale = 10.0;
    let mut p = Passage::new(&t, &v, &SolverParams::default()).unwrap();
    let mut lost = 0;
    while p.steps_done() < p.n_steps() {
        p.step().unwrap();
        let f = [p.contact_force(0), p.contact_force(1)];
        assert!(f.iter().all(|&x| x >= 0.0 && x.is_finite()));
        if f.contains(&0.0) {
            lost += 1;
        }
    }
    let r = p.result().clone();
    eprintln!(
        "loss of contact in {} of {} steps; wheel 1 {:.0}..{:.0} kN",
        r.loss_of_contact_steps,
        r.steps,
        r.wheels[0].min_force / 1e3,
        r.wheels[0].max_force / 1e3
    );
    assert_eq!(r.loss_of_contact_steps, lost);
    assert!(lost > 0);
    assert_eq!(r.wheels[0].min_force, 0.0);
    assert!(r.wheels[0].max_force > 2.0 * v.static_wheel_load());
    assert!(r
        .sleepers
        .iter()
        .all(|s| s.ballast_force.is_finite() && s.ballast_force > 0.0));
    // The smooth case never loses contact, and the engine is reusable afterwards.
    p.restart().unwrap();
    let smooth = {
        let mut t0 = t.clone();
        t0.irregularity_scale = 0.0;
        Passage::new(&t0, &v, &SolverParams::default())
            .unwrap()
            .run()
            .unwrap()
    };
    assert_eq!(smooth.loss_of_contact_steps, 0);
    assert_eq!(p.run().unwrap(), r);
}

#[test]
fn decimated_history_matches_the_running_values() {
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let t = Track::case1();
    let mut p = Passage::new(&t, &v, &SolverParams::default()).unwrap();
    p.set_history(50);
    p.restart().unwrap();
    let cap = p.n_steps() / 50 + 1;
    let mut seen = vec![];
    while p.steps_done() < p.n_steps() {
        p.step().unwrap();
        if p.steps_done().is_multiple_of(50) {
            seen.push((p.contact_force(0), p.rail_deflection(p.wheel_x()[1])));
        }
    }
    let h = p.history();
    assert_eq!(h.len(), cap);
    assert_eq!(h[0].t, 0.0);
    for (k, s) in h[1..].iter().enumerate() {
        assert_eq!(s.contact_force[0], seen[k].0);
        assert_eq!(s.rail_deflection[1], seen[k].1);
        assert!((s.t - 50.0 * (k + 1) as f64 * p.dt()).abs() < 1e-12);
    }
    // Off by default, and the result does not depend on it.
    let r0 = Passage::new(&t, &v, &SolverParams::default())
        .unwrap()
        .run()
        .unwrap();
    assert_eq!(&r0, p.result());
}
