//! The empirical catalogue: hand calculations at N = 1 and 10⁵, completeness of Table 1,
//! unevaluable entries, Figure 1's rows and box statistics.

use approx::assert_relative_eq;
use tracksettle::settlement::catalogue::{
    self, box_stats, entries, evaluate, find, Category, Inputs, Listed,
};

fn at(id: &str, n: f64, inputs: &Inputs) -> f64 {
    evaluate(find(id).unwrap_or_else(|| panic!("{id}")), n, inputs).unwrap()
}

#[test]
fn hand_calculations_at_one_and_1e5_cycles() {
    let i = Inputs::figure1();
    // Thom: (log10 N − 2.4)²: N = 1 → (0 − 2.4)² = 5.76 mm; N = 1e5 → (5 − 2.4)² = 6.76 mm.
    assert_relative_eq!(at("table1-thom", 1.0, &i), 5.76, max_relative = 1e-12);
    assert_relative_eq!(at("table1-thom", 1e5, &i), 6.76, max_relative = 1e-12);
    // Shenton 20 t: ε = 0.016 (1 + 0.2 log10 N), × 300 mm: N = 1 → 4.8 mm; 1e5 → 0.016·2·300 = 9.6 mm.
    assert_relative_eq!(at("table1-shenton-20t", 1.0, &i), 4.8, max_relative = 1e-12);
    assert_relative_eq!(at("table1-shenton-20t", 1e5, &i), 9.6, max_relative = 1e-12);
    // Cedex: 0.07 N^0.1625: N = 1 → 0.07 mm; 1e5 → 0.07 · 10^0.8125 = 0.07 · 6.493816 = 0.454567 mm.
    assert_relative_eq!(at("table1-cedex", 1.0, &i), 0.07, max_relative = 1e-12);
    assert_relative_eq!(at("table1-cedex", 1e5, &i), 0.454567, max_relative = 1e-6);
    // Alva-Hurtado 20 t: 0.0116 (0.85 + 0.38 L) + 0.000134 (0.05 − 0.09 L), × 300 mm:
    // N = 1: 0.00986 + 0.0000067 = 0.0098667 → 2.96001 mm;
    // N = 1e5 (L = 5): 0.0116 · 2.75 − 0.000134 · 0.4 = 0.0319 − 0.0000536 = 0.0318464 → 9.55392 mm.
    assert_relative_eq!(
        at("table1-alva-hurtado-20t", 1.0, &i),
        2.96001,
        max_relative = 1e-6
    );
    assert_relative_eq!(
        at("table1-alva-hurtado-20t", 1e5, &i),
        9.55392,
        max_relative = 1e-6
    );
    // ORE 20 t with n = 0.40: 0.00156 (40 − 38.2)(1 + 0.2 L) × 300: N = 1 → 0.002808 · 300 =
    // 0.8424 mm; 1e5 → 1.6848 mm.
    assert_relative_eq!(at("table1-ore-20t", 1.0, &i), 0.8424, max_relative = 1e-9);
    assert_relative_eq!(at("table1-ore-20t", 1e5, &i), 1.6848, max_relative = 1e-9);
    // Indraratna [22, 31]: 2.31 (1 + 0.345 L): 1e5 → 2.31 · 2.725 = 6.29475 mm.
    assert_relative_eq!(
        at("table1-indraratna-1997", 1e5, &i),
        6.29475,
        max_relative = 1e-12
    );
    // Indraratna [26]: 0.5 (1 + 0.43 L + 0.8 L²): 1e5 → 0.5 (1 + 2.15 + 20) = 11.575 mm; N = 1 → 0.5.
    assert_relative_eq!(
        at("table1-indraratna-2013", 1e5, &i),
        11.575,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        at("table1-indraratna-2013", 1.0, &i),
        0.5,
        max_relative = 1e-12
    );
    // Partington: 0.29 (log10 N)^1.77: 1e5 → 0.29 · 5^1.77 = 0.29 · 17.26541 = 5.006969 mm; N = 1 → 0.
    assert_relative_eq!(
        at("table1-partington", 1e5, &i),
        5.006969,
        max_relative = 1e-6
    );
    assert_eq!(at("table1-partington", 1.0, &i), 0.0);
    // Stewart: 0.0156 (1 + 0.29 · 5) · 300 = 0.0156 · 2.45 · 300 = 11.466 mm.
    assert_relative_eq!(at("table1-stewart", 1e5, &i), 11.466, max_relative = 1e-12);
}

#[test]
fn appendix_entries_with_inputs() {
    // Hettler: 0.00095 F^1.6 (1 + C ln N); F = 100 kN: 100^1.6 = 1584.893; N = 1 → 1.505649 mm.
    let mut i = Inputs {
        force_kn: Some(100.0),
        ..Default::default()
    };
    assert_relative_eq!(
        at("hettler-1984-c025", 1.0, &i),
        0.00095 * 1584.893192,
        max_relative = 1e-9
    );
    // N = 1e5, C = 0.55: × (1 + 0.55 · 11.512925) = × 7.332109 → 11.03966 mm.
    assert_relative_eq!(
        at("hettler-1984-c055", 1e5, &i),
        0.00095 * 1584.893192 * (1.0 + 0.55 * 1e5f64.ln()),
        max_relative = 1e-9
    );
    // Selig & Waters, subgrade: 0.03556 N^0.37: 1e5 → 0.03556 · 10^1.85 = 0.03556 · 70.79458 = 2.517455 mm.
    assert_relative_eq!(
        at("selig-waters-1994-subgrade", 1e5, &i),
        2.517455,
        max_relative = 1e-6
    );
    // Shenton 1978 with ε1 = 0.01: 0.01 · (1 + 0.2 · 5) · 300 = 6 mm.
    i.first_cycle = Some(0.01);
    assert_relative_eq!(at("shenton-1978", 1e5, &i), 6.0, max_relative = 1e-12);
    // Guérin at d = 1 mm: 1.44e-6 · 1 · 1e5 = 0.144 mm.
    i.deflection_mm = Some(1.0);
    assert_relative_eq!(at("guerin-1996", 1e5, &i), 0.144, max_relative = 1e-12);
    // Fröhling through the law: k = 110 MN/m, ratio 1, N = 500 000 → 434.40898 µm = 0.43440898 mm.
    i.trackbed_stiffness = Some(110e6);
    i.load_ratio = Some(1.0);
    assert_relative_eq!(
        at("frohling-1998", 5e5, &i),
        0.43440898,
        max_relative = 1e-7
    );
    // Missing input: an error naming it.
    let e = evaluate(find("table1-ore-20t").unwrap(), 10.0, &Inputs::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("porosity"), "{e}");
    assert!(
        evaluate(find("table1-thom").unwrap(), 0.5, &i).is_err(),
        "N < 1"
    );
}

#[test]
fn every_listed_equation_is_present_and_unevaluable_ones_say_so() {
    let t1: Vec<_> = entries()
        .iter()
        .filter(|e| e.listed == Listed::Table1)
        .collect();
    assert_eq!(t1.len(), 15, "Table 1 has 15 rows");
    let curves: Vec<_> = t1
        .iter()
        .filter(|e| e.form.is_none())
        .map(|e| e.author)
        .collect();
    assert_eq!(curves, ["Guérin", "Abadi", "Fröhling"]);
    for c in Category::ALL {
        assert!(t1.iter().any(|e| e.figure1 == Some(c)), "{c:?}");
    }
    let appendix = entries()
        .iter()
        .filter(|e| e.listed == Listed::Appendix)
        .count();
    assert!(appendix >= 25, "{appendix}");
    for author in [
        "Okabe",
        "Henn",
        "Holzlöhner",
        "Jefferis & Marich",
        "Neidhart",
        "Varandas et al.",
    ] {
        let e = entries().iter().find(|e| e.author == author).unwrap();
        assert!(e.form.is_none(), "{author} has no published constants");
        let err = evaluate(e, 100.0, &Inputs::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains(e.id), "{err}");
    }
    let mut ids: Vec<_> = entries().iter().map(|e| e.id).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), entries().len());
}

#[test]
fn figure1_rows_and_boxes() {
    let (rows, skipped) = catalogue::figure1(1e5, &Inputs::figure1()).unwrap();
    assert_eq!(rows.len(), 12);
    assert_eq!(skipped.len(), 3);
    assert!(rows
        .iter()
        .all(|r| r.settlement_mm.is_finite() && r.settlement_mm > 0.0));
    // 32 t triaxial equations give more than their 20 t counterparts for ORE and Alva-Hurtado.
    let v = |id: &str| rows.iter().find(|r| r.id == id).unwrap().settlement_mm;
    assert!(v("table1-ore-32t") > v("table1-ore-20t"));
    assert!(v("table1-alva-hurtado-32t") > v("table1-alva-hurtado-20t"));
    // Box statistics (Matlab's percentile definition): for 3 values the quartiles sit at
    // positions 0.25 and 1.75: [1, 2, 10] → q1 = 1.25, median 2, q3 = 2 + 0.75·8 = 8.
    let b = box_stats(&[10.0, 1.0, 2.0]).unwrap();
    assert_eq!(
        (b.min, b.q1, b.median, b.q3, b.max),
        (1.0, 1.25, 2.0, 8.0, 10.0)
    );
    let b = box_stats(&[3.0, 1.0]).unwrap();
    assert_eq!((b.q1, b.median, b.q3), (1.0, 2.0, 3.0));
    assert!(box_stats(&[]).is_none());
}
