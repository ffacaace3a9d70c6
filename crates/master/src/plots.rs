//! The paper's case-study figures from a run's outputs (SVG, plotters):
//!
//! * Fig. 8 a, c: settlement under each sleeper at the save points (`settlement.svg`);
//! * Fig. 8 b, d: ballast force (sleeper force peak) distribution at the save points
//!   (`forces.svg`);
//! * Fig. 8 e, f: settlement against trackbed stiffness (`settlement-stiffness.svg`);
//! * Fig. 9 / 12: mean settlement against N for several runs (`mean-settlement-*.svg`),
//!   written by the study;
//! * `history.svg`: mean and max settlement against N of one run.

use std::path::Path;

use plotters::prelude::*;

use crate::output::{HistoryRow, SleeperRow};
use crate::{Error, Result};

/// One named series of (x, y) points.
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

/// A qualitative palette (Tableau 10), series take colours in order unless set.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Colour of the `i`-th series: [`PALETTE`] in order.
fn palette(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn bounds(series: &[Series]) -> (f64, f64, f64, f64) {
    let mut b = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for s in series {
        for &(x, y) in &s.points {
            if x.is_finite() && y.is_finite() {
                b.0 = b.0.min(x);
                b.1 = b.1.max(x);
                b.2 = b.2.min(y);
                b.3 = b.3.max(y);
            }
        }
    }
    if !b.0.is_finite() {
        return (0.0, 1.0, 0.0, 1.0);
    }
    if b.1 <= b.0 {
        b.1 = b.0 + 1.0;
    }
    if b.3 <= b.2 {
        b.3 = b.2 + b.2.abs().max(1e-12);
    }
    let pad = 0.05 * (b.3 - b.2);
    (b.0, b.1, b.2 - pad, b.3 + pad)
}

fn plot_err(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::input(path.display(), format!("cannot draw: {e}"))
}

/// A chart of named series, as lines (`lines = true`) or as points. Written to `path` (SVG).
pub fn chart(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    lines: bool,
) -> Result<()> {
    let (x0, x1, y0, y1) = bounds(series);
    let root = SVGBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .margin_right(28)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| plot_err(path, e))?;
    let int_x = |x: &f64| {
        if (x1 - x0) >= 20.0 {
            format!("{x:.0}")
        } else {
            format!("{x}")
        }
    };
    chart
        .configure_mesh()
        .x_label_formatter(&int_x)
        .x_desc(x_label)
        .y_desc(y_label)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| plot_err(path, e))?;
    for (i, s) in series.iter().enumerate() {
        let c = palette(i);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        if lines {
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(|e| plot_err(path, e))?
                .label(s.name.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
        } else {
            chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 3, c.filled())))
                .map_err(|e| plot_err(path, e))?
                .label(s.name.clone())
                .legend(move |(x, y)| Circle::new((x + 9, y), 3, c.filled()));
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| plot_err(path, e))?;
    root.present().map_err(|e| plot_err(path, e))?;
    Ok(())
}

fn save_points(rows: &[SleeperRow]) -> Vec<f64> {
    let mut v: Vec<f64> = rows.iter().map(|r| r.n).collect();
    v.dedup();
    v
}

fn per_save(rows: &[SleeperRow], f: impl Fn(&SleeperRow) -> (f64, f64)) -> Vec<Series> {
    save_points(rows)
        .into_iter()
        .map(|n| Series {
            name: format!("N = {n}"),
            points: rows.iter().filter(|r| r.n == n).map(&f).collect(),
        })
        .collect()
}

/// Figures 8 a–f and the history chart for one run, into `dir`.
pub fn run_figures(
    dir: &Path,
    label: &str,
    history: &[HistoryRow],
    sleepers: &[SleeperRow],
) -> Result<()> {
    chart(
        &dir.join("settlement.svg"),
        &format!("{label}: settlement under each sleeper (cf. Fig. 8 a, c)"),
        "sleeper",
        "settlement [mm]",
        &per_save(sleepers, |r| (r.sleeper as f64, r.settlement * 1e3)),
        true,
    )?;
    chart(
        &dir.join("forces.svg"),
        &format!("{label}: ballast force peaks (cf. Fig. 8 b, d)"),
        "sleeper",
        "peak sleeper–ballast force [kN]",
        &per_save(sleepers, |r| (r.sleeper as f64, r.force_peak * 1e-3)),
        true,
    )?;
    chart(
        &dir.join("settlement-stiffness.svg"),
        &format!("{label}: settlement against trackbed stiffness (cf. Fig. 8 e, f)"),
        "trackbed stiffness [MN/m]",
        "settlement [mm]",
        &per_save(sleepers, |r| (r.stiffness * 1e-6, r.settlement * 1e3)),
        false,
    )?;
    chart(
        &dir.join("history.svg"),
        &format!("{label}: settlement against N"),
        "load cycles N",
        "settlement [mm]",
        &[
            Series {
                name: "mean".into(),
                points: history.iter().map(|r| (r.n, r.mean * 1e3)).collect(),
            },
            Series {
                name: "max".into(),
                points: history.iter().map(|r| (r.n, r.max * 1e3)).collect(),
            },
        ],
        true,
    )
}

/// Figure 9 / 12: mean settlement against N, one line per (label, history).
pub fn mean_settlement_figure(
    path: &Path,
    title: &str,
    runs: &[(String, Vec<HistoryRow>)],
) -> Result<()> {
    let series: Vec<Series> = runs
        .iter()
        .map(|(name, h)| Series {
            name: name.clone(),
            points: h.iter().map(|r| (r.n, r.mean * 1e3)).collect(),
        })
        .collect();
    chart(
        path,
        title,
        "load cycles N",
        "mean settlement [mm]",
        &series,
        true,
    )
}
