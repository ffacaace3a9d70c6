//! Small plotting helpers on `plotters` (SVG output): line charts with named series
//! (optionally log-scaled axes) and box plots, with axis labels carrying units and a legend.
//!
//! ```no_run
//! use tracksettle::plot::{LineChart, Series, save_line_charts};
//! let chart = LineChart::new("Mean settlement", ("Load cycles N", "1"), ("Settlement", "mm"))
//!     .log_x(true)
//!     .with(Series::line("Guérin", vec![(1.0, 0.0), (1e5, 0.01)]))
//!     .with(Series::dashed("Sato", vec![(1.0, 0.0), (1e5, 0.4)]));
//! save_line_charts("out.svg", &[chart], 1, (900, 600)).unwrap();
//! ```
//!
//! Text is laid out with plotters' built-in estimate (no font files are needed, the SVG
//! viewer renders the `<text>` elements); only `.svg` output is supported.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::{Error, Result};

pub use tracksettle_master::plots::{log_tick, tick, PALETTE};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineStyle {
    Solid,
    Dashed,
    /// Markers only.
    Markers,
    /// Line with markers at the points.
    SolidMarkers,
}

/// One named series of (x, y) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: LineStyle,
    /// Index into [`PALETTE`] (`None`: next in order).
    pub color: Option<usize>,
    /// Line width [px].
    pub width: u32,
}

impl Series {
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, style: LineStyle) -> Self {
        Self {
            name: name.into(),
            points,
            style,
            color: None,
            width: 2,
        }
    }
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self::new(name, points, LineStyle::Solid)
    }
    pub fn dashed(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self::new(name, points, LineStyle::Dashed)
    }
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self::new(name, points, LineStyle::Markers)
    }
    /// Uses colour `i` of [`PALETTE`].
    pub fn color(mut self, i: usize) -> Self {
        self.color = Some(i);
        self
    }
    pub fn width(mut self, w: u32) -> Self {
        self.width = w;
        self
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
    None,
}

/// An axis label: quantity and unit, shown as "quantity [unit]".
fn axis_label(q: &str, unit: &str) -> String {
    if unit.is_empty() {
        q.to_string()
    } else {
        format!("{q} [{unit}]")
    }
}

/// A line chart: title, axes with units, named series.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub log_x: bool,
    pub log_y: bool,
    /// Axis ranges (`None`: from the data, with a margin on linear axes).
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub legend: Legend,
}

impl LineChart {
    /// `x` and `y` are (quantity, unit), e.g. ("Stress σ", "kPa").
    pub fn new(title: impl Into<String>, x: (&str, &str), y: (&str, &str)) -> Self {
        Self {
            title: title.into(),
            x_label: axis_label(x.0, x.1),
            y_label: axis_label(y.0, y.1),
            series: Vec::new(),
            log_x: false,
            log_y: false,
            x_range: None,
            y_range: None,
            legend: Legend::UpperLeft,
        }
    }
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
    pub fn log_x(mut self, on: bool) -> Self {
        self.log_x = on;
        self
    }
    pub fn log_y(mut self, on: bool) -> Self {
        self.log_y = on;
        self
    }
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }
    pub fn legend(mut self, l: Legend) -> Self {
        self.legend = l;
        self
    }
}

/// One group of a box plot.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGroup {
    pub label: String,
    pub values: Vec<f64>,
}

/// A box plot: per group a box from the 25th to the 75th percentile, the median as a line,
/// whiskers to the extreme values, and (optionally) every value as a point.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxPlot {
    pub title: String,
    pub y_label: String,
    pub groups: Vec<BoxGroup>,
    pub show_points: bool,
    /// A note printed under the plot (e.g. what was left out); `\n` separates lines.
    pub note: Option<String>,
}

impl BoxPlot {
    pub fn new(title: impl Into<String>, y: (&str, &str)) -> Self {
        Self {
            title: title.into(),
            y_label: axis_label(y.0, y.1),
            groups: Vec::new(),
            show_points: true,
            note: None,
        }
    }
    pub fn group(mut self, label: impl Into<String>, values: Vec<f64>) -> Self {
        self.groups.push(BoxGroup {
            label: label.into(),
            values,
        });
        self
    }
    pub fn note(mut self, n: impl Into<String>) -> Self {
        self.note = Some(n.into());
        self
    }
}

fn perr(path: &str, e: impl std::fmt::Display) -> Error {
    Error::input(path, format!("plot: {e}"))
}

fn check_svg(path: &str) -> Result<()> {
    if path.to_ascii_lowercase().ends_with(".svg") {
        Ok(())
    } else {
        Err(Error::input(
            path,
            "plots are written as SVG: use a file name ending in .svg",
        ))
    }
}

fn data_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        if hi <= lo {
            (lo / 10.0, hi * 10.0)
        } else {
            (lo, hi)
        }
    } else {
        let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
        (lo - 0.04 * span, hi + 0.04 * span)
    }
}

fn legend_pos(l: Legend) -> SeriesLabelPosition {
    match l {
        Legend::UpperLeft | Legend::None => SeriesLabelPosition::UpperLeft,
        Legend::UpperRight => SeriesLabelPosition::UpperRight,
        Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
        Legend::LowerRight => SeriesLabelPosition::LowerRight,
    }
}

macro_rules! draw_chart {
    ($area:expr, $c:expr, $xr:expr, $yr:expr, $path:expr) => {{
        let c = $c;
        let mut chart = ChartBuilder::on($area)
            .caption(&c.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d($xr, $yr)
            .map_err(|e| perr($path, e))?;
        chart
            .configure_mesh()
            .x_desc(c.x_label.as_str())
            .y_desc(c.y_label.as_str())
            .x_label_formatter(&|v| if c.log_x { log_tick(*v) } else { tick(*v) })
            .y_label_formatter(&|v| if c.log_y { log_tick(*v) } else { tick(*v) })
            .x_labels(10)
            .y_labels(10)
            .x_max_light_lines(if c.log_x { 0 } else { 4 })
            .y_max_light_lines(if c.log_y { 0 } else { 4 })
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 13))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(205, 205, 205))
            .draw()
            .map_err(|e| perr($path, e))?;
        let mut next = 0usize;
        for s in &c.series {
            let color = PALETTE[s.color.unwrap_or_else(|| {
                let k = next;
                next += 1;
                k
            }) % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| {
                    x.is_finite()
                        && y.is_finite()
                        && (!c.log_x || *x > 0.0)
                        && (!c.log_y || *y > 0.0)
                })
                .collect();
            let st = ShapeStyle::from(&color).stroke_width(s.width);
            let anno = match s.style {
                LineStyle::Solid => chart.draw_series(LineSeries::new(pts, st)),
                LineStyle::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 5, st)),
                LineStyle::Markers => {
                    chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 3, st.filled())))
                }
                LineStyle::SolidMarkers => {
                    chart
                        .draw_series(pts.iter().map(|p| Circle::new(*p, 3, st.filled())))
                        .map_err(|e| perr($path, e))?;
                    chart.draw_series(LineSeries::new(pts, st))
                }
            }
            .map_err(|e| perr($path, e))?;
            if c.legend != Legend::None && !s.name.is_empty() {
                let style = s.style;
                anno.label(s.name.as_str())
                    .legend(move |(x, y)| match style {
                        LineStyle::Markers => Circle::new((x + 10, y), 3, st.filled()).into_dyn(),
                        LineStyle::Dashed => {
                            PathElement::new(vec![(x, y), (x + 8, y)], st).into_dyn()
                        }
                        _ => PathElement::new(vec![(x, y), (x + 20, y)], st).into_dyn(),
                    });
            }
        }
        if c.legend != Legend::None && c.series.iter().any(|s| !s.name.is_empty()) {
            chart
                .configure_series_labels()
                .position(legend_pos(c.legend))
                .label_font(("sans-serif", 14))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(160, 160, 160))
                .draw()
                .map_err(|e| perr($path, e))?;
        }
        Ok::<(), Error>(())
    }};
}

fn draw_line_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    c: &LineChart,
    path: &str,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let xs = c.series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = c.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (x0, x1) = c.x_range.unwrap_or_else(|| data_range(xs, c.log_x));
    let (y0, y1) = c.y_range.unwrap_or_else(|| data_range(ys, c.log_y));
    for (axis, lo, hi, log) in [("x", x0, x1, c.log_x), ("y", y0, y1, c.log_y)] {
        if !(lo.is_finite() && hi.is_finite() && lo < hi && (!log || lo > 0.0)) {
            return Err(Error::input(
                path,
                format!("plot \"{}\": {axis} range [{lo}, {hi}] must be finite, increasing and, on a log axis, > 0", c.title),
            ));
        }
    }
    match (c.log_x, c.log_y) {
        (false, false) => draw_chart!(area, c, x0..x1, y0..y1, path),
        (true, false) => draw_chart!(area, c, (x0..x1).log_scale(), y0..y1, path),
        (false, true) => draw_chart!(area, c, x0..x1, (y0..y1).log_scale(), path),
        (true, true) => draw_chart!(area, c, (x0..x1).log_scale(), (y0..y1).log_scale(), path),
    }
}

/// Writes `charts` to the SVG file `path`, laid out in `columns` columns, `size` pixels.
pub fn save_line_charts(
    path: &str,
    charts: &[LineChart],
    columns: usize,
    size: (u32, u32),
) -> Result<()> {
    check_svg(path)?;
    if charts.is_empty() {
        return Err(Error::input(path, "plot: no charts to draw"));
    }
    let cols = columns.clamp(1, charts.len());
    let rows = charts.len().div_ceil(cols);
    {
        let root = SVGBackend::new(path, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| perr(path, e))?;
        let areas = root.split_evenly((rows, cols));
        for (c, a) in charts.iter().zip(areas.iter()) {
            draw_line_chart(a, c, path)?;
        }
        root.present().map_err(|e| perr(path, e))?;
    }
    Ok(())
}

/// Writes one line chart to `path` (900 × 600 px).
pub fn save_line_chart(path: &str, chart: &LineChart) -> Result<()> {
    save_line_charts(path, std::slice::from_ref(chart), 1, (900, 600))
}

/// Writes a box plot to the SVG file `path`, `size` pixels. Quartiles as
/// [`crate::settlement::catalogue::box_stats`] (Matlab's definition, as the paper's Figure 1).
pub fn save_box_plot(path: &str, b: &BoxPlot, size: (u32, u32)) -> Result<()> {
    check_svg(path)?;
    if b.groups.is_empty() {
        return Err(Error::input(path, "plot: no groups to draw"));
    }
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| perr(path, e))?;
    let (main, foot) = if let Some(note) = &b.note {
        let (_, h) = root.dim_in_pixel();
        let lines = note.lines().count() as u32;
        root.split_vertically(h.saturating_sub(16 + 18 * lines))
    } else {
        let (_, h) = root.dim_in_pixel();
        root.split_vertically(h)
    };
    let all = b.groups.iter().flat_map(|g| g.values.iter().copied());
    let (mut y0, y1) = data_range(all, false);
    if y0 > 0.0 && y0 < 0.3 * y1 {
        y0 = 0.0;
    }
    let n = b.groups.len();
    let mut chart = ChartBuilder::on(&main)
        .caption(&b.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(72)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), y0..y1)
        .map_err(|e| perr(path, e))?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .y_desc(b.y_label.as_str())
        .y_label_formatter(&|v| tick(*v))
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 13))
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(|e| perr(path, e))?;
    let label_style =
        TextStyle::from(("sans-serif", 15).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
    for (i, g) in b.groups.iter().enumerate() {
        let x = i as f64;
        let color = PALETTE[i % PALETTE.len()];
        if let Some(s) = crate::settlement::catalogue::box_stats(&g.values) {
            let hw = 0.28;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - hw, s.q1), (x + hw, s.q3)],
                    color.mix(0.25).filled(),
                )))
                .map_err(|e| perr(path, e))?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - hw, s.q1), (x + hw, s.q3)],
                    ShapeStyle::from(&color).stroke_width(2),
                )))
                .map_err(|e| perr(path, e))?;
            let line = |a: (f64, f64), c: (f64, f64), w: u32| {
                PathElement::new(vec![a, c], ShapeStyle::from(&BLACK).stroke_width(w))
            };
            chart
                .draw_series([
                    line((x - hw, s.median), (x + hw, s.median), 3),
                    line((x, s.q3), (x, s.max), 1),
                    line((x, s.q1), (x, s.min), 1),
                    line((x - hw / 2.0, s.max), (x + hw / 2.0, s.max), 1),
                    line((x - hw / 2.0, s.min), (x + hw / 2.0, s.min), 1),
                ])
                .map_err(|e| perr(path, e))?;
            if b.show_points {
                let k = g.values.len().max(1) as f64;
                chart
                    .draw_series(g.values.iter().enumerate().map(|(j, v)| {
                        let dx = if k > 1.0 {
                            -0.12 + 0.24 * j as f64 / (k - 1.0)
                        } else {
                            0.0
                        };
                        Circle::new((x + dx, *v), 4, ShapeStyle::from(&color).filled())
                    }))
                    .map_err(|e| perr(path, e))?;
            }
        }
        let (px, py) = chart.backend_coord(&(x, y0));
        root.draw(&Text::new(
            format!("{} (n = {})", g.label, g.values.len()),
            (px, py + 8),
            label_style.clone(),
        ))
        .map_err(|e| perr(path, e))?;
    }
    if let Some(note) = &b.note {
        for (i, line) in note.lines().enumerate() {
            foot.draw(&Text::new(
                line,
                (14, 6 + 18 * i as i32),
                ("sans-serif", 13).into_font().color(&RGBColor(80, 80, 80)),
            ))
            .map_err(|e| perr(path, e))?;
        }
    }
    root.present().map_err(|e| perr(path, e))?;
    Ok(())
}
