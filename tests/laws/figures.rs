//! `tracksettle figure1` and `figure5` through the binary: CSV columns and rows, and SVG plots
//! whose text (titles, axis labels with units, legends) is actually written.

use std::process::Command;

fn run(args: &[&str]) -> (String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tracksettle"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn tmp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("tracksettle-settlement-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}

#[test]
fn figure1_csv_one_row_per_equation() {
    let (out, err) = run(&["figure1", "--csv"]);
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "author,equation,category,settlement_mm"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 12);
    for r in &rows {
        assert_eq!(r.len(), 4, "{r:?}");
        let v: f64 = r[3].parse().unwrap();
        assert!(v > 0.0 && v < 50.0);
    }
    let thom = rows.iter().find(|r| r[0] == "Thom").unwrap();
    assert_eq!(thom[2], "full-scale box");
    assert!((thom[3].parse::<f64>().unwrap() - 6.76).abs() < 1e-9);
    let cats: std::collections::BTreeSet<&str> = rows.iter().map(|r| r[2]).collect();
    assert_eq!(cats.len(), 5);
    assert!(err.contains("Guérin") && err.contains("Abadi"), "{err}");
}

#[test]
fn figure1_plot_has_labels() {
    let f = tmp("fig1.svg");
    run(&["figure1", "--plot", &f]);
    let svg = std::fs::read_to_string(&f).unwrap();
    assert!(svg.contains("<svg") && svg.contains("<text"));
    for s in ["Settlement [mm]", "triaxial 20 t", "in situ", "100000"] {
        assert!(svg.contains(s), "missing {s}");
    }
    assert!(svg.matches("<rect").count() >= 10, "boxes drawn");
}

#[test]
fn figure5_csv_and_plot() {
    let (out, _) = run(&[
        "figure5",
        "--csv",
        "--cycles",
        "3",
        "--evolution-cycles",
        "50",
    ]);
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "method,cycle,stress_kpa,total_strain,plastic_strain,threshold_kpa"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            assert!(c[0] == "closed" || c[0] == "numerical");
            c[1..].iter().map(|x| x.parse().unwrap()).collect()
        })
        .collect();
    assert!(rows.len() > 100);
    assert!(rows
        .iter()
        .all(|r| r[1] >= 0.0 && r[1] <= 65.0 + 1e-9 && r[4] < 69.2));
    let f = tmp("fig5.svg");
    run(&["figure5", "--plot", &f, "--evolution-cycles", "100"]);
    let svg = std::fs::read_to_string(&f).unwrap();
    for s in [
        "Stress σ [kPa]",
        "Threshold σt [kPa]",
        "closed form",
        "20 increments",
        "Cycle N [1]",
    ] {
        assert!(svg.contains(s), "missing {s}");
    }
    // a PNG name is refused with a message, not a panic
    let out = Command::new(env!("CARGO_BIN_EXE_tracksettle"))
        .args(["figure5", "--plot", "x.png"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains(".svg"));
}
