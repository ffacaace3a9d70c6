//! The semi-analytical model: closed form against the numerical integration of Eq. 8,
//! shakedown, threshold behaviour, stiffness dependence, failure, and the fast application
//! of ΔN cycles against cycle-by-cycle summation.

use approx::assert_relative_eq;
use tracksettle::settlement::semi_analytical::{stress_strain_path, Material};
use tracksettle::settlement::{apply, CycleLoad, LawKind, LawParams, SemiParams, SleeperState};

fn table3() -> Material {
    let p = SemiParams::default();
    Material::new(&p, p.e_ref)
}

const S2: f64 = 200e3;

#[test]
fn closed_form_against_converged_and_20_increment_integration() {
    let m = table3();
    let (mut ec, mut e20, mut ev) = (0.0, 0.0, 0.0);
    let (mut worst_closed, mut worst_closed_late, mut worst_20) = (0.0f64, 0.0f64, 0.0f64);
    for n in 1..=10_000 {
        ec = m.cycle_closed(0.0, S2, ec);
        e20 = m.cycle_numerical(0.0, S2, e20, 20);
        ev = m.cycle_numerical(0.0, S2, ev, 2000);
        let rc = (ec / ev - 1.0).abs();
        worst_closed = worst_closed.max(rc);
        if n >= 250 {
            worst_closed_late = worst_closed_late.max(rc);
        }
        worst_20 = worst_20.max((e20 / ev - 1.0).abs());
    }
    // Measured: 0.216 % at N = 1 (σt rises by ≈ 0.2 kPa within the first cycle, which the
    // closed form freezes), < 0.1 % from N ≈ 200 on, 2.4e-6 at N = 10 000.
    assert!(worst_closed < 2.5e-3, "closed vs converged: {worst_closed}");
    assert!(
        worst_closed_late < 1e-3,
        "closed vs converged after 250 cycles: {worst_closed_late}"
    );
    assert!((ec / ev - 1.0).abs() < 1e-5);
    // The paper's 20-increment scheme: "in the order of 5 %" (measured 3.9 %).
    assert!(
        worst_20 < 0.05 && worst_20 > 0.01,
        "20 increments vs converged: {worst_20}"
    );
}

#[test]
fn closed_form_first_cycle_by_hand() {
    // σt = 140 kPa, σu = 1120 kPa, σ2 = 200 kPa, σ1 = 0 → σ* = 140 kPa:
    // Δεp = (1/A)[(σu − σt) ln((σu − σ*)/(σu − σ2)) − (σ2 − σ*)]
    //     = [980 · ln(980/920) − 60] kPa / 10⁶ kPa = [980 · 0.0631789 − 60] / 10⁶ = 1.91532e-6.
    let m = table3();
    assert_relative_eq!(
        m.cycle_closed(0.0, S2, 0.0),
        1.91532e-6,
        max_relative = 1e-5
    );
    // σ1 = 160 kPa > σt: σ* = 160 kPa, Δεp = [980 · ln(960/920) − 40] / 10⁶;
    // ln(960/920) = 0.0425596, × 980 = 41.70841, − 40 = 1.70841 → 1.70841e-6.
    assert_relative_eq!(
        m.cycle_closed(160e3, S2, 0.0),
        1.70841e-6,
        max_relative = 1e-4
    );
}

#[test]
fn shakedown_strain() {
    let m = table3();
    // εp* = (σ2 − σt0)(σu − σt0)/(h0(σu − σ2)) = 60 · 980 / (102380.4 · 920) = 6.2427e-4.
    let sd = m.shakedown_strain(S2).unwrap();
    assert_relative_eq!(sd, 6.2427e-4, max_relative = 1e-4);
    assert_relative_eq!(m.threshold(sd), S2, max_relative = 1e-12);
    // Constant-amplitude cycling approaches it from below and never passes it.
    let e = m.advance_closed(0.0, S2, 0.0, 1e9);
    assert!(e <= sd && e > 0.999 * sd, "{e} vs {sd}");
    let e = m.advance_numerical(0.0, S2, 0.0, 2e5, 200);
    assert!(e <= sd * (1.0 + 1e-12) && e > 0.99 * sd, "{e} vs {sd}");
    assert!(m.shakedown_strain(1.2e6).is_none());
    assert_eq!(m.shakedown_strain(100e3), Some(0.0));
}

#[test]
fn no_plastic_strain_below_threshold_or_on_unloading() {
    let m = table3();
    assert_eq!(m.cycle_closed(0.0, 139e3, 0.0), 0.0);
    assert_eq!(m.cycle_numerical(0.0, 139e3, 0.0, 20), 0.0);
    assert_eq!(m.advance_closed(0.0, 139e3, 0.0, 1e6), 0.0);
    let mut st = SleeperState::default();
    let l = CycleLoad {
        ballast_stress: 139e3,
        trackbed_stiffness: 109.7e6,
        ..Default::default()
    };
    assert_eq!(
        apply(
            LawKind::SemiAnalyticalClosed,
            &LawParams::default(),
            &mut st,
            &l,
            0.0,
            1e5
        )
        .unwrap(),
        0.0
    );
    assert_eq!(
        apply(
            LawKind::SemiAnalyticalNumerical,
            &LawParams::default(),
            &mut st,
            &l,
            0.0,
            1e3
        )
        .unwrap(),
        0.0
    );
    // Once hardened past σ2, the same load does nothing more.
    let e = m.shakedown_strain(S2).unwrap() * 1.01;
    assert_eq!(m.cycle_closed(0.0, S2, e), e);
    // Along a path, εp is constant on every unloading half and never decreases.
    for num in [Some(20), None] {
        let path = stress_strain_path(&m, 0.0, 400e3, 1e8, 5, num, 20);
        for w in path.windows(2) {
            assert!(w[1].plastic_strain >= w[0].plastic_strain);
            if w[1].stress < w[0].stress {
                assert_eq!(
                    w[1].plastic_strain, w[0].plastic_strain,
                    "unloading is elastic"
                );
            }
            if w[1].stress <= w[1].threshold.min(w[0].threshold) && w[1].cycle == w[0].cycle {
                assert_eq!(w[1].plastic_strain, w[0].plastic_strain, "below σt");
            }
            assert_relative_eq!(
                w[1].total_strain,
                w[1].plastic_strain + w[1].stress / 1e8,
                max_relative = 1e-12
            );
        }
    }
}

#[test]
fn threshold_rises_at_falling_rate_and_stays_below_ultimate() {
    let m = table3();
    assert_relative_eq!(m.threshold(0.0), 140e3, max_relative = 1e-12);
    assert_relative_eq!(m.threshold_slopes(0.0).0, 102_380.4e3, max_relative = 1e-12);
    let mut prev = m.threshold(0.0);
    let mut prev_slope = f64::INFINITY;
    let mut eps = 1e-7;
    while eps < 1e6 {
        let t = m.threshold(eps);
        let (s, s2) = m.threshold_slopes(eps);
        assert!(t > prev && t < m.sigma_u, "εp = {eps}: σt = {t}");
        assert!(s > 0.0 && s < prev_slope && s2 < 0.0);
        prev = t;
        prev_slope = s;
        eps *= 2.0;
    }
    assert!(m.threshold(1e300) <= m.sigma_u);
    // Slope check against a finite difference.
    let e = 1e-3;
    let fd = (m.threshold(e + 1e-9) - m.threshold(e - 1e-9)) / 2e-9;
    assert_relative_eq!(m.threshold_slopes(e).0, fd, max_relative = 1e-5);
}

#[test]
fn stiffer_trackbed_higher_threshold_and_less_settlement() {
    let p = LawParams::default();
    let mut last_t = 0.0;
    let mut last_ds = f64::INFINITY;
    for k in [40e6, 60e6, 90e6, 109.7e6, 132e6, 200e6] {
        let m = Material::new(&p.semi, k);
        // φ = 1 − 0.5(1 − k/Eref)
        assert_relative_eq!(m.phi, 1.0 - 0.5 * (1.0 - k / 109.7e6), max_relative = 1e-12);
        assert!(m.threshold(0.0) > last_t && m.threshold(1e-3) > 0.0);
        last_t = m.threshold(0.0);
        let mut st = SleeperState::default();
        let l = CycleLoad {
            ballast_stress: 300e3,
            trackbed_stiffness: k,
            ..Default::default()
        };
        let ds = apply(LawKind::SemiAnalyticalClosed, &p, &mut st, &l, 0.0, 1e4).unwrap();
        assert!(ds < last_ds, "k = {k}: {ds}");
        last_ds = ds;
        assert_relative_eq!(
            st.threshold_stress,
            m.threshold(st.plastic_strain),
            max_relative = 1e-12
        );
    }
}

#[test]
fn failure_is_flagged_without_nan() {
    let p = LawParams::default();
    for kind in [
        LawKind::SemiAnalyticalClosed,
        LawKind::SemiAnalyticalNumerical,
    ] {
        for s2 in [1.12e6, 1.5e6, 1e9, f64::MAX] {
            let mut st = SleeperState::default();
            let l = CycleLoad {
                ballast_stress: s2,
                trackbed_stiffness: 109.7e6,
                ..Default::default()
            };
            let ds = apply(kind, &p, &mut st, &l, 0.0, 1000.0).unwrap();
            assert!(st.failed, "{s2}");
            assert!(ds.is_finite() && ds > 0.0, "{kind:?} {s2}: {ds}");
            assert!(st.plastic_strain.is_finite() && st.threshold_stress.is_finite());
            // and the next update goes on finitely
            let ds2 = apply(kind, &p, &mut st, &l, 1000.0, 1000.0).unwrap();
            assert!(ds2.is_finite() && ds2 >= 0.0 && st.failed);
        }
        // just below σu: not failed, finite
        let mut st = SleeperState::default();
        let l = CycleLoad {
            ballast_stress: 1.119e6,
            trackbed_stiffness: 109.7e6,
            ..Default::default()
        };
        assert!(apply(kind, &p, &mut st, &l, 0.0, 10.0).unwrap().is_finite());
        assert!(!st.failed);
    }
    // A soft trackbed fails at a lower stress: σu = φ·1120 kPa, φ(36 MN/m) = 0.664.
    let mut st = SleeperState::default();
    let l = CycleLoad {
        ballast_stress: 800e3,
        trackbed_stiffness: 36e6,
        ..Default::default()
    };
    apply(LawKind::SemiAnalyticalClosed, &p, &mut st, &l, 0.0, 1.0).unwrap();
    assert!(st.failed);
}

#[test]
fn fast_delta_n_agrees_with_cycle_by_cycle_summation() {
    let m = table3();
    let soft = Material::new(&SemiParams::default(), 40e6);
    for (mat, s1, s2, n) in [
        (&m, 0.0, 150e3, 20_000usize),
        (&m, 0.0, 200e3, 100_000),
        (&m, 0.0, 500e3, 100_000),
        (&m, 0.0, 900e3, 50_000),
        (&m, 0.0, 1100e3, 20_000),
        (&m, 300e3, 600e3, 50_000), // σ1 above σt0: the kink where σt passes σ1
        (&soft, 0.0, 400e3, 50_000),
    ] {
        let mut e = 0.0;
        let mut checkpoints = Vec::new();
        for k in 1..=n {
            e = mat.cycle_closed(s1, s2, e);
            if k == 1 || k == 7 || k == 1000 || k == n {
                checkpoints.push((k, e));
            }
        }
        for (k, sum) in checkpoints {
            let fast = mat.advance_closed(s1, s2, 0.0, k as f64);
            assert!(
                (fast / sum - 1.0).abs() < 1e-6,
                "σ1 {s1} σ2 {s2} N {k}: fast {fast} sum {sum}"
            );
        }
    }
    // Many small updates = one big one (through apply, with settlement).
    let p = LawParams::default();
    let l = CycleLoad {
        ballast_stress: 350e3,
        trackbed_stiffness: 95e6,
        ..Default::default()
    };
    let (mut a, mut b) = (SleeperState::default(), SleeperState::default());
    let one = apply(LawKind::SemiAnalyticalClosed, &p, &mut a, &l, 0.0, 1e5).unwrap();
    let mut many = 0.0;
    for k in 0..100 {
        many += apply(
            LawKind::SemiAnalyticalClosed,
            &p,
            &mut b,
            &l,
            k as f64 * 1e3,
            1e3,
        )
        .unwrap();
    }
    assert_relative_eq!(one, many, max_relative = 1e-6);
    assert_relative_eq!(one, a.plastic_strain * 0.30, max_relative = 1e-12);
    // Fractional ΔN lies between its neighbours.
    let f = m.advance_closed(0.0, S2, 0.0, 10.5);
    assert!(f > m.advance_closed(0.0, S2, 0.0, 10.0) && f < m.advance_closed(0.0, S2, 0.0, 11.0));
}

#[test]
fn numerical_law_usable_for_1000_cycle_updates_and_close_to_closed_form() {
    let p = LawParams::default();
    let l = CycleLoad {
        ballast_stress: 250e3,
        trackbed_stiffness: 109.7e6,
        ..Default::default()
    };
    let (mut a, mut b) = (SleeperState::default(), SleeperState::default());
    let (mut sa, mut sb) = (0.0, 0.0);
    for k in 0..20 {
        sa += apply(
            LawKind::SemiAnalyticalClosed,
            &p,
            &mut a,
            &l,
            k as f64 * 1e3,
            1e3,
        )
        .unwrap();
        sb += apply(
            LawKind::SemiAnalyticalNumerical,
            &p,
            &mut b,
            &l,
            k as f64 * 1e3,
            1e3,
        )
        .unwrap();
    }
    assert!(
        sa > 0.0 && (sb / sa - 1.0).abs() < 0.05,
        "closed {sa} numerical {sb}"
    );
    // magnitude: εp after 20 000 cycles at 250 kPa, × 0.3 m
    assert!(sa > 1e-4 && sa < 1e-3, "{sa}");
}
