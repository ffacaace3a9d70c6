//! Property tests: every law gives finite, non-negative increments for any physical input;
//! the semi-analytical model is monotone in stress and cycles, and its ΔN updates add up.

use proptest::prelude::*;
use tracksettle::settlement::{
    apply, CycleLoad, LawKind, LawParams, Material, SemiParams, SleeperState,
};

fn any_load() -> impl Strategy<Value = CycleLoad> {
    (
        0.0..400e3f64,
        0.0..3e6f64,
        -1e-3..5e-3f64,
        0.0..400e3f64,
        1e3..200e3f64,
        1e6..500e6f64,
    )
        .prop_map(|(f, s, d, w, sw, k)| CycleLoad {
            ballast_force: f,
            ballast_stress: s,
            deflection: d,
            wheel_load: w,
            static_wheel_load: sw,
            trackbed_stiffness: k,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn increments_finite_and_non_negative(load in any_load(), before in 0.0..1e7f64, dn in 0.0..5e3f64, law in 0i32..6) {
        let kind = LawKind::from_code(law).unwrap();
        let mut st = SleeperState::default();
        let ds = apply(kind, &LawParams::default(), &mut st, &load, before, dn).unwrap();
        prop_assert!(ds.is_finite() && ds >= 0.0);
        prop_assert!(st.plastic_strain.is_finite() && st.plastic_strain >= 0.0);
        let ds2 = apply(kind, &LawParams::default(), &mut st, &load, before + dn, dn).unwrap();
        prop_assert!(ds2.is_finite() && ds2 >= 0.0);
    }

    #[test]
    fn semi_closed_monotone_in_stress_and_cycles(s_a in 0.0..1.1e6f64, s_b in 0.0..1.1e6f64, n in 1.0..1e5f64, k in 30e6..200e6f64) {
        let m = Material::new(&SemiParams::default(), k);
        let (lo, hi) = if s_a < s_b { (s_a, s_b) } else { (s_b, s_a) };
        let cap = 0.99 * m.sigma_u;
        let (lo, hi) = (lo.min(cap), hi.min(cap));
        prop_assert!(m.advance_closed(0.0, lo, 0.0, n) <= m.advance_closed(0.0, hi, 0.0, n) * (1.0 + 1e-9));
        prop_assert!(m.advance_closed(0.0, hi, 0.0, n) <= m.advance_closed(0.0, hi, 0.0, 2.0 * n) * (1.0 + 1e-9));
        if let Some(sd) = m.shakedown_strain(hi) {
            prop_assert!(m.advance_closed(0.0, hi, 0.0, n) <= sd * (1.0 + 1e-9));
        }
    }

    #[test]
    fn semi_updates_add_up(s2 in 150e3..1.0e6f64, n1 in 1u32..20_000, n2 in 1u32..20_000) {
        // Whole cycle counts: while the model goes cycle by cycle (the first cycles), a
        // fraction of a cycle is a linear share of that cycle's increment, so 1.5 + 1 cycles
        // and 2.5 cycles differ by design (4e-4 relative was seen); whole cycles add up.
        let (n1, n2) = (f64::from(n1), f64::from(n2));
        let m = Material::new(&SemiParams::default(), 109.7e6);
        let once = m.advance_closed(0.0, s2, 0.0, n1 + n2);
        let twice = m.advance_closed(0.0, s2, m.advance_closed(0.0, s2, 0.0, n1), n2);
        prop_assert!((once - twice).abs() <= 1e-6 * once.abs() + 1e-15, "{} vs {}", once, twice);
    }
}
