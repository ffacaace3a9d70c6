//! The plotting helpers (src/plot.rs): line charts (linear and log axes) and box plots are
//! written with their text; bad ranges and file names give errors, not panics.

use tracksettle::plot::{
    save_box_plot, save_line_chart, save_line_charts, BoxPlot, Legend, LineChart, Series,
};

fn tmp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("tracksettle-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}

#[test]
fn line_charts_linear_and_log() {
    let pts: Vec<(f64, f64)> = (0..50)
        .map(|i| (i as f64 * 100.0, (i as f64).sqrt()))
        .collect();
    let a = LineChart::new(
        "Mean settlement",
        ("Load cycles N", "1"),
        ("Settlement", "mm"),
    )
    .with(Series::line("semi-analytical", pts.clone()))
    .with(Series::dashed(
        "Sato",
        pts.iter().map(|p| (p.0, 0.5 * p.1)).collect(),
    ))
    .with(Series::markers("measured", vec![(1000.0, 2.0)]));
    // log x with a point at x = 0: the point is left out, not a panic
    let b = a.clone().log_x(true).legend(Legend::LowerRight);
    let f = tmp("lines.svg");
    save_line_charts(&f, &[a, b], 2, (1200, 500)).unwrap();
    let svg = std::fs::read_to_string(&f).unwrap();
    for s in [
        "Mean settlement",
        "Settlement [mm]",
        "Load cycles N [1]",
        "semi-analytical",
        "Sato",
        "measured",
    ] {
        assert!(svg.contains(s), "missing {s}");
    }
    assert!(svg.contains("<polyline") || svg.contains("<path"));
}

#[test]
fn bad_input_gives_errors() {
    let c = LineChart::new("t", ("x", "m"), ("y", "N"))
        .with(Series::line("s", vec![(1.0, 1.0), (2.0, 3.0)]));
    assert!(save_line_chart(&tmp("a.png"), &c)
        .unwrap_err()
        .to_string()
        .contains(".svg"));
    let bad = c.clone().log_x(true).x_range(0.0, 10.0);
    assert!(save_line_chart(&tmp("b.svg"), &bad)
        .unwrap_err()
        .to_string()
        .contains("log"));
    assert!(save_line_charts(&tmp("c.svg"), &[], 1, (100, 100)).is_err());
    // empty series and a single point still draw
    save_line_chart(
        &tmp("d.svg"),
        &LineChart::new("e", ("x", ""), ("y", "")).with(Series::line("one", vec![(1.0, 1.0)])),
    )
    .unwrap();
    save_line_chart(&tmp("e.svg"), &LineChart::new("e", ("x", ""), ("y", ""))).unwrap();
}

#[test]
fn box_plot_written() {
    let b = BoxPlot::new("Groups", ("Settlement", "mm"))
        .group("a", vec![1.0, 2.0, 3.0, 10.0])
        .group("b", vec![4.0])
        .group("empty", vec![])
        .note("line one\nline two");
    let f = tmp("box.svg");
    save_box_plot(&f, &b, (800, 500)).unwrap();
    let svg = std::fs::read_to_string(&f).unwrap();
    for s in [
        "Groups",
        "Settlement [mm]",
        "a (n = 4)",
        "b (n = 1)",
        "empty (n = 0)",
        "line two",
    ] {
        assert!(svg.contains(s), "missing {s}");
    }
    assert!(save_box_plot(&tmp("n.svg"), &BoxPlot::new("x", ("y", "")), (100, 100)).is_err());
}
