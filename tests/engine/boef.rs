//! Closed form: a rail on a Winkler foundation (beam on elastic foundation, BOEF) with the
//! equivalent modulus k = k_eq / a, k_eq = pad and trackbed springs in series, a = sleeper
//! spacing (Timoshenko 1927; Esveld, "Modern Railway Track", 2001, Ch. 4):
//!   w(x) = P·β/(2k)·η(β|x|), η(z) = e^{−z}(cos z + sin z), β = (k / 4EI)^{1/4},
//! and the support force of the sleeper under the load ≈ k_eq·w(0) = P·β·a/2.
//! Both wheels are superposed (η(β·wheelbase) ≈ −0.6 % for Class 91).
//!
//! The discrete model differs because the support is concentrated at the sleepers: with the
//! load over a sleeper the rail deflects less than the smeared foundation predicts, at
//! mid-span more (measured: −0.56 % and +1.00 % at β·a = 0.86; the sleeper under the load
//! carries k_eq times the rail deflection there, so its force is −0.56 % off too). The
//! residual vanishes as a → 0 at constant modulus (a = 0.3 m: −0.03 %, +0.05 %, roughly as
//! (β·a)⁴): the test checks the size at a = 0.6 m and that halving a (springs halved)
//! makes it at least twice smaller.

use tracksettle::dynamics::{Passage, SolverParams};
use tracksettle::track::Track;
use tracksettle::vehicle::{VehicleParams, VehiclePreset};

struct Boef {
    beta: f64,
    k: f64,
    k_eq: f64,
}

fn boef(track: &Track, kb: f64) -> Boef {
    let p = &track.params;
    let k_eq = p.support_stiffness(kb);
    let k = k_eq / p.sleeper_spacing;
    Boef {
        beta: (k / (4.0 * p.rail_bending_stiffness)).powf(0.25),
        k,
        k_eq,
    }
}

fn eta(z: f64) -> f64 {
    (-z).exp() * (z.cos() + z.sin())
}

/// Model vs closed form with the leading wheel `offset` metres before the first measured
/// sleeper at t = 0 (static). Returns (relative deflection error, relative force error).
fn static_case(spacing: f64, kb: f64, kp: f64, offset: f64) -> (f64, f64) {
    let mut track = Track::uniform(30, kb).unwrap();
    track.params.sleeper_spacing = spacing;
    track.params.pad_stiffness = kp;
    let v = VehicleParams::preset(VehiclePreset::Class91);
    let run = ((v.wheelbase + 4.0) / spacing).ceil() as usize + 20;
    let s = SolverParams {
        lead_in: offset,
        run_in_sleepers: run,
        run_out_sleepers: run,
        elements_per_bay: 8,
        window: false,
        ..SolverParams::default()
    };
    let p = Passage::new(&track, &v, &s).unwrap();
    let b = boef(&track, kb);
    let pw = v.static_wheel_load();
    let w_cf = pw * b.beta / (2.0 * b.k) * (1.0 + eta(b.beta * v.wheelbase));
    let w = p.rail_deflection(-offset);
    let f_cf = b.k_eq * w_cf;
    let f = p.sleeper_force(0);
    (w / w_cf - 1.0, f / f_cf - 1.0)
}

#[test]
fn static_deflection_and_support_force_against_boef() {
    let (kb, kp) = (100e6, 200e6);
    let (dw, df) = static_case(0.6, kb, kp, 0.0);
    eprintln!(
        "a = 0.6 m, wheel over sleeper: deflection {:+.2} %, support force {:+.2} %",
        dw * 100.0,
        df * 100.0
    );
    let (dwm, _) = static_case(0.6, kb, kp, 0.3);
    eprintln!(
        "a = 0.6 m, wheel at mid-span: deflection {:+.2} %",
        dwm * 100.0
    );
    // Sizes of the discrete-support residual at β·a ≈ 0.86.
    assert!(
        dw.abs() < 0.015 && df.abs() < 0.015 && dwm.abs() < 0.02,
        "residual too large: {dw} {df} {dwm}"
    );
    // Over the sleeper the rail deflects less than at mid-span.
    assert!(dw < dwm, "over-sleeper {dw} vs mid-span {dwm}");
    // Halve the spacing at the same modulus: the residual at least halves.
    let (dw2, df2) = static_case(0.3, kb / 2.0, kp / 2.0, 0.0);
    let (dwm2, _) = static_case(0.3, kb / 2.0, kp / 2.0, 0.15);
    eprintln!(
        "a = 0.3 m: deflection {:+.2} % (over sleeper), {:+.2} % (mid-span), force {:+.2} %",
        dw2 * 100.0,
        dwm2 * 100.0,
        df2 * 100.0
    );
    assert!(
        dw2.abs() < 0.5 * dw.abs() && dwm2.abs() < 0.5 * dwm.abs(),
        "deflection residual does not shrink: {dw2} {dwm2}"
    );
    assert!(
        df2.abs() < 0.5 * df.abs(),
        "force residual does not shrink: {df} -> {df2}"
    );
}

#[test]
fn slow_wheel_peak_support_force_against_boef() {
    let kb = 100e6;
    let track = Track::uniform(12, kb).unwrap();
    let mut v = VehicleParams::preset(VehiclePreset::Class91);
    v.speed = 2.0;
    let s = SolverParams {
        time_step: 1e-3,
        ..SolverParams::default()
    };
    let mut p = Passage::new(&track, &v, &s).unwrap();
    let r = p.run().unwrap();
    let b = boef(&track, kb);
    let pw = v.static_wheel_load();
    let f_cf = pw * b.beta * track.params.sleeper_spacing / 2.0 * (1.0 + eta(b.beta * v.wheelbase));
    let (_, df_static) = static_case(0.6, kb, track.params.pad_stiffness, 0.0);
    for (i, sp) in r.sleepers.iter().enumerate() {
        let e = sp.ballast_force / f_cf - 1.0;
        // The quasi-static peak is the discrete static value (within 0.3 %) ...
        assert!(
            (e - df_static).abs() < 3e-3,
            "sleeper {i}: {e:+.4} vs static {df_static:+.4}"
        );
        // ... and the deflection peak matches Fb/kb.
        assert!((sp.deflection * kb / sp.ballast_force - 1.0).abs() < 3e-3);
    }
}
