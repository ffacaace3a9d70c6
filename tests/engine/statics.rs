//! Static checks: load balance, equilibrium at t = 0, no bounce on a smooth uniform track.

use tracksettle::dynamics::{Passage, SolverParams};
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};
use tracksettle::GRAVITY;

#[test]
fn ballast_forces_sum_to_the_wheel_loads_at_t0() {
    for preset in [VehiclePreset::Class91, VehiclePreset::Freight] {
        let v = VehicleParams::preset(preset);
        for track in [Track::case1(), Track::case2()] {
            for window in [true, false] {
                let s = SolverParams {
                    window,
                    ..SolverParams::default()
                };
                let p = Passage::new(&track, &v, &s).unwrap();
                let total = p.total_ballast_force();
                let wheels = 2.0 * v.axle_load * GRAVITY / 2.0;
                let err = (total / wheels - 1.0).abs();
                assert!(
                    err < 1e-3,
                    "{preset:?} window {window}: Σ Fb = {total} N vs 2P = {wheels} N ({err:.2e})"
                );
                assert_eq!(p.contact_force(0), v.static_wheel_load());
            }
        }
    }
}

#[test]
fn ballast_forces_sum_to_the_wheel_loads_under_a_slow_vehicle() {
    // At 2 m/s the passage is quasi-static; check the balance every 500 steps on case 1.
    let mut v = VehicleParams::preset(VehiclePreset::Class91);
    v.speed = 2.0;
    let mut track = Track::case1();
    track.irregularity_scale = 0.0;
    let s = SolverParams {
        time_step: 2e-3,
        ..SolverParams::default()
    };
    let mut p = Passage::new(&track, &v, &s).unwrap();
    let two_p = 2.0 * v.static_wheel_load();
    let mut worst: f64 = 0.0;
    while p.steps_done() < p.n_steps() {
        p.step().unwrap();
        if p.steps_done().is_multiple_of(500) {
            worst = worst.max((p.total_ballast_force() / two_p - 1.0).abs());
        }
    }
    assert!(worst < 1e-3, "worst imbalance {worst:.2e}");
}

#[test]
fn static_equilibrium_at_t0_and_no_bounce_on_a_smooth_uniform_track() {
    for preset in [VehiclePreset::Class91, VehiclePreset::Freight] {
        let v = VehicleParams::preset(preset);
        let track = Track::uniform(40, 100e6).unwrap();
        let mut p = Passage::new(&track, &v, &SolverParams::default()).unwrap();
        assert_eq!(p.max_track_acceleration(), 0.0);
        let z0 = p.vehicle_displacement();
        // The static primary deflection, for scale.
        let e_static = 0.5 * (v.body_force() + v.bogie_mass * GRAVITY) / v.primary_stiffness;
        // First steps with the vehicle (nearly) at rest: every acceleration stays ≈ 0 (a
        // start out of balance by e.g. 1 mm of primary deflection would give ≈ 1 m/s²).
        {
            let mut slow = v.clone();
            slow.speed = 0.1;
            let mut q = Passage::new(&track, &slow, &SolverParams::default()).unwrap();
            for _ in 0..20 {
                q.step().unwrap();
            }
            let acc = q.vehicle_acceleration();
            let amax = acc.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            // Measured ≈ 2e-3 m/s²: the load creeping within its element, felt through the
            // rail's unresolved high-frequency modes, not an imbalance.
            assert!(
                amax < 1e-2,
                "{preset:?}: vehicle acceleration {amax:.3e} m/s² after 20 steps at rest"
            );
        }
        // Whole passage: bogie bounce far below the static primary deflection.
        let mut zmax: f64 = 0.0;
        let mut fdev: f64 = 0.0;
        while p.steps_done() < p.n_steps() {
            p.step().unwrap();
            let z = p.vehicle_displacement();
            zmax = zmax.max((z[0] - z0[0]).abs());
            fdev = fdev.max((p.contact_force(0) / v.static_wheel_load() - 1.0).abs());
        }
        assert!(
            zmax < 0.01 * e_static,
            "{preset:?}: bogie moved {zmax:.3e} m (static primary deflection {e_static:.3e} m)"
        );
        // Only the sleeper-passing excitation remains: contact force within ±3 % of P.
        assert!(
            fdev < 0.03,
            "{preset:?}: contact force deviates by {:.2} %",
            fdev * 100.0
        );
        eprintln!(
            "{preset:?}: bogie bounce {zmax:.2e} m, contact force deviation {:.3} %",
            fdev * 100.0
        );
    }
}
