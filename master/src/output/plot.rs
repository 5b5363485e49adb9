//! The plot of a run (`[output] plot`): one panel per variable, stacked top to bottom
//! over a shared time axis, written once as SVG when the run ends, from the rows it
//! recorded (a run that stopped early shows what it did, over the whole time span).
//!
//! One panel per variable rather than one per unit: variables that share a unit can
//! differ by orders of magnitude (a tire's normal load, ~5e4 N, and the liquid's
//! lateral force, ~1e3 N), and a shared axis would flatten the small one; a panel of
//! its own also names its variable on the y axis, with no legend to match colours to.

use std::fs::File;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use plotters::prelude::*;

/// One plotted variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// `instance.name`.
    pub label: String,
    /// From the modelDescription, if it declares one.
    pub unit: Option<String>,
}

impl Series {
    /// The panel's y label: `vehicle.tire.normal[1] [N]`.
    fn axis_label(&self) -> String {
        match &self.unit {
            Some(u) if !u.is_empty() => format!("{} [{u}]", self.label),
            _ => self.label.clone(),
        }
    }
}

/// Width of the image and height of a panel [px]: a panel is about as tall as the
/// longest labels (`vehicle.steering.angle[1] [rad]`, ~200 px at 12 px type) need.
const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 200;
/// Left margin for the y labels and description, bottom for the time axis [px].
const Y_LABEL_AREA: u32 = 90;
const X_LABEL_AREA: u32 = 40;

/// Collects the plotted columns of each recorded row and renders them at the end.
pub struct PlotWriter {
    path: PathBuf,
    /// Created with the CSV, before the first step: a path that cannot be written fails
    /// the run before it simulates.
    file: File,
    series: Vec<Series>,
    /// Of each series, its index in the rows given to [`PlotWriter::row`].
    columns: Vec<usize>,
    span: (f64, f64),
    t: Vec<f64>,
    /// Per series, its value at each `t`.
    values: Vec<Vec<f64>>,
}

impl PlotWriter {
    /// A plot of `series`, read from `columns` of each row, over the time `span`
    /// (start, stop) of the simulation.
    pub fn create(
        path: &Path,
        series: Vec<Series>,
        columns: Vec<usize>,
        span: (f64, f64),
    ) -> io::Result<PlotWriter> {
        debug_assert_eq!(series.len(), columns.len());
        let file = super::csv::create_file(path)?;
        let values = vec![Vec::new(); series.len()];
        Ok(PlotWriter {
            path: path.to_path_buf(),
            file,
            series,
            columns,
            span,
            t: Vec::new(),
            values,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn row(&mut self, t: f64, row: &[f64]) {
        self.t.push(t);
        for (v, &c) in self.values.iter_mut().zip(&self.columns) {
            v.push(row[c]);
        }
    }

    /// Renders the rows so far and writes the file.
    pub fn finish(&mut self) -> io::Result<()> {
        let panels: Vec<(&Series, &[f64])> =
            self.series.iter().zip(self.values.iter().map(Vec::as_slice)).collect();
        let svg = render_svg(&self.t, &panels, self.span)?;
        self.file.write_all(svg.as_bytes())?;
        self.file.flush()
    }
}

/// The SVG text of the panels: each `(series, values at t)`, over the time `span`.
pub fn render_svg(t: &[f64], panels: &[(&Series, &[f64])], span: (f64, f64)) -> io::Result<String> {
    let mut svg = String::new();
    let height = PANEL_HEIGHT * panels.len().max(1) as u32 + X_LABEL_AREA;
    draw(SVGBackend::with_string(&mut svg, (WIDTH, height)), t, panels, span)
        .map_err(|e| io::Error::other(format!("cannot draw the plot: {e}")))?;
    Ok(svg)
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn draw<DB: DrawingBackend>(
    backend: DB,
    t: &[f64],
    panels: &[(&Series, &[f64])],
    span: (f64, f64),
) -> DrawResult<DB> {
    let root = backend.into_drawing_area();
    root.fill(&WHITE)?;
    // The last panel also holds the time axis's labels.
    let (upper, lower) =
        root.split_vertically(PANEL_HEIGHT * panels.len().saturating_sub(1) as u32);
    let mut areas = upper.split_evenly((panels.len().saturating_sub(1).max(1), 1));
    areas.truncate(panels.len().saturating_sub(1));
    areas.push(lower);
    // The whole simulation (stop > start: checked with the scene), whatever was done.
    let x = span.0..span.1;
    let width_px = (WIDTH - Y_LABEL_AREA) as usize;
    for (k, (area, (series, y))) in areas.iter().zip(panels).enumerate() {
        let last = k + 1 == panels.len();
        let mut chart = ChartBuilder::on(area)
            .margin(8)
            .margin_right(24)
            .y_label_area_size(Y_LABEL_AREA)
            // Every panel has its time ticks' numbers; the last, the axis's name too.
            .x_label_area_size(if last { X_LABEL_AREA } else { 18 })
            .build_cartesian_2d(x.clone(), y_range(y))?;
        let mut mesh = chart.configure_mesh();
        mesh.y_desc(series.axis_label())
            .y_labels(5)
            .x_labels(10)
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v));
        if last {
            mesh.x_desc("time [s]");
        }
        mesh.draw()?;
        for segment in segments(t, y) {
            let points = envelope(&segment, (x.start, x.end), width_px);
            chart.draw_series(LineSeries::new(points, BLUE.stroke_width(1)))?;
        }
    }
    root.present()
}

/// A tick label: at most 6 significant digits, trailing zeros dropped (`36000`, `0.005`),
/// in exponent form outside 1e-3..1e5 (`-1.43e150`: a run that blew up).
fn tick(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 { "0".into() } else { v.to_string() };
    }
    let (mantissa, exp) = if (1e-3..1e5).contains(&a) {
        let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
        (format!("{v:.decimals$}"), String::new())
    } else {
        let s = format!("{v:.2e}");
        let (m, e) = s.split_once('e').expect("exponent form");
        (m.to_string(), format!("e{e}"))
    };
    let trimmed = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        &mantissa
    };
    format!("{trimmed}{exp}")
}

/// The y range of a panel: the finite values' span, padded by 5 % (a constant by 5 % of
/// its size, or ±1 at 0) so the line is not drawn on the frame.
fn y_range(y: &[f64]) -> std::ops::Range<f64> {
    let finite = y.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) =
        finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if lo > hi {
        return -1.0..1.0;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else if lo != 0.0 {
        0.05 * lo.abs()
    } else {
        1.0
    };
    lo - pad..hi + pad
}

/// The runs of finite values, as (t, y) points: a NaN or an infinity (a run that blew
/// up) breaks the line instead of being drawn.
fn segments(t: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (&ti, &yi) in t.iter().zip(y) {
        if yi.is_finite() {
            out.last_mut().expect("never empty").push((ti, yi));
        } else if !out.last().expect("never empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// At most `2·columns` of the `points` that draw as all of them do on `columns` pixels
/// across `span`: per pixel column, its lowest and highest point, in time order (a long
/// run's SVG stays small, and no peak is lost).
fn envelope(points: &[(f64, f64)], span: (f64, f64), columns: usize) -> Vec<(f64, f64)> {
    if points.len() <= 2 * columns {
        return points.to_vec();
    }
    let column = |t: f64| (((t - span.0) / (span.1 - span.0)) * columns as f64).floor() as i64;
    let mut out = Vec::with_capacity(2 * columns + 2);
    let mut start = 0;
    while start < points.len() {
        let c = column(points[start].0);
        let end = start + points[start..].iter().take_while(|p| column(p.0) == c).count();
        let run = &points[start..end];
        let (lo, hi) = run.iter().enumerate().fold((0, 0), |(lo, hi), (i, p)| {
            (if p.1 < run[lo].1 { i } else { lo }, if p.1 > run[hi].1 { i } else { hi })
        });
        out.push(run[lo.min(hi)]);
        if lo != hi {
            out.push(run[lo.max(hi)]);
        }
        start = end;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_breaks_the_line() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let y = [1.0, 2.0, f64::NAN, f64::INFINITY, 3.0, 4.0];
        assert_eq!(
            segments(&t, &y),
            vec![vec![(0.0, 1.0), (1.0, 2.0)], vec![(4.0, 3.0), (5.0, 4.0)]]
        );
        assert!(segments(&t, &[f64::NAN; 6]).is_empty());
    }

    #[test]
    fn tick_labels_are_short() {
        let cases = [
            (0.0, "0"),
            (36000.0, "36000"),
            (-0.005, "-0.005"),
            (0.1 + 0.2, "0.3"),
            (2.5, "2.5"),
            (99999.0, "99999"),
            (1.5e5, "1.5e5"),
            (-1.434e150, "-1.43e150"),
            (2e-4, "2e-4"),
        ];
        for (v, want) in cases {
            assert_eq!(tick(v), want, "{v:e}");
        }
    }

    #[test]
    fn ranges_are_padded() {
        assert_eq!(y_range(&[0.0, 10.0, f64::NAN]), -0.5..10.5);
        assert_eq!(y_range(&[2.0, 2.0]), 1.9..2.1);
        assert_eq!(y_range(&[0.0]), -1.0..1.0);
        assert_eq!(y_range(&[f64::NAN]), -1.0..1.0);
    }

    #[test]
    fn envelope_keeps_the_extremes_in_order() {
        // 10 000 samples of a sine with one spike, on 100 columns.
        let points: Vec<(f64, f64)> = (0..10_000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                (t, if i == 4321 { 50.0 } else { (t * 2.0).sin() })
            })
            .collect();
        let e = envelope(&points, (0.0, 10.0), 100);
        assert!(e.len() <= 200, "{}", e.len());
        assert!(e.windows(2).all(|w| w[0].0 < w[1].0), "in time order");
        assert!(e.contains(&points[4321]), "the spike is kept");
        let (lo, hi) = e.iter().fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
        assert!(lo < -0.9999 && hi == 50.0, "{lo} {hi}");
        // Short series are left as they are.
        assert_eq!(envelope(&points[..150], (0.0, 10.0), 100), points[..150].to_vec());
    }

    #[test]
    fn one_line_per_panel_and_the_labels() {
        let t: Vec<f64> = (0..=100).map(|i| i as f64 * 0.01).collect();
        let a: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        let b: Vec<f64> = t.iter().map(|t| 1e4 * t).collect();
        let sa = Series { label: "x.a".into(), unit: Some("m".into()) };
        let sb = Series { label: "y.b[2]".into(), unit: None };
        let svg = render_svg(&t, &[(&sa, &a), (&sb, &b)], (0.0, 1.0)).unwrap();
        for label in ["x.a [m]", "y.b[2]", "time [s]"] {
            assert!(svg.contains(&format!("\n{label}\n")), "{label}");
        }
        // The axes and ticks are 2-point polylines; each series is one of 101 points.
        let points: Vec<usize> = svg
            .split("<polyline")
            .skip(1)
            .map(|p| p.split("points=\"").nth(1).unwrap().split('"').next().unwrap())
            .map(|p| p.split_whitespace().count())
            .filter(|&n| n > 2)
            .collect();
        assert_eq!(points, [101, 101]);
    }
}
