//! `[output] plot`: the SVG a run writes, one line per plotted variable, labelled with its
//! name and unit; written from what was recorded when a run stops early too.

mod common;

use std::path::Path;

use quick_xml::events::Event;

/// What a test reads back from the SVG.
#[derive(Debug, Default)]
struct Svg {
    /// Each polyline's points [px], in document order.
    polylines: Vec<Vec<(f64, f64)>>,
    /// The text elements' contents, trimmed.
    texts: Vec<String>,
}

impl Svg {
    /// The data lines: plotters draws axes and ticks as 2-point polylines.
    fn lines(&self) -> Vec<&[(f64, f64)]> {
        self.polylines.iter().filter(|p| p.len() > 2).map(Vec::as_slice).collect()
    }

    /// The number of points of each data line.
    fn line_lengths(&self) -> Vec<usize> {
        self.lines().iter().map(|l| l.len()).collect()
    }
}

/// max |a - b| of the two sequences, each scaled to 0..1 by its own range: how far a
/// line is from the shape of the values (a pixel of a 160 px panel is 0.006).
fn shape_error(a: &[f64], b: &[f64]) -> f64 {
    let unit = |x: &[f64]| {
        let (lo, hi) = x.iter().fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
        assert!(hi > lo, "a constant");
        x.iter().map(|v| (v - lo) / (hi - lo)).collect::<Vec<_>>()
    };
    assert_eq!(a.len(), b.len());
    unit(a).iter().zip(unit(b)).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Parses the SVG at `path` as XML (panics if it is not well formed).
fn read_svg(path: &Path) -> Svg {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut reader = quick_xml::Reader::from_str(&text);
    reader.config_mut().check_end_names = true;
    let (mut svg, mut in_text, mut root) = (Svg::default(), false, None);
    loop {
        match reader.read_event().unwrap_or_else(|e| panic!("not XML: {e}")) {
            Event::Start(e) | Event::Empty(e) if root.is_none() => {
                root = Some(String::from_utf8(e.name().as_ref().to_vec()).unwrap());
            }
            Event::Empty(e) if e.name().as_ref() == b"polyline" => {
                let points = e.try_get_attribute("points").unwrap().expect("points");
                let points = points.unescape_value().unwrap();
                let xy = points.split_whitespace().map(|p| {
                    let (x, y) = p.split_once(',').expect("x,y");
                    (x.parse().unwrap(), y.parse().unwrap())
                });
                svg.polylines.push(xy.collect());
            }
            Event::Start(e) if e.name().as_ref() == b"text" => in_text = true,
            Event::End(e) if e.name().as_ref() == b"text" => in_text = false,
            Event::Text(t) if in_text => svg.texts.push(t.decode().unwrap().trim().to_string()),
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(root.as_deref(), Some("svg"));
    svg
}

/// Runs `text` as `scene.toml` in a temporary folder; the outcome (rows kept) and the
/// SVG written to `plot.svg` there.
fn run_with_plot(text: &str) -> (master::Outcome, Svg) {
    let (dir, path) = common::scene(text);
    let plan = master::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let opts = master::Options { progress: false, keep_rows: true, ..Default::default() };
    let out = master::run(&plan, &opts);
    let svg_path = dir.path().join("plot.svg");
    assert_eq!(out.report.plot.as_deref(), Some(svg_path.as_path()), "{}", out.report);
    assert!(out.report.to_string().contains(&format!("plot              {}", svg_path.display())));
    (out, read_svg(&svg_path))
}

/// The spring tank (ratio 0.5, strongly coupled, 1 s) with `plot` lines in `[output]`.
fn spring_tank_with(plot: &str) -> String {
    let text = common::spring_tank(0.5, 0.01, 1.0, "");
    assert!(text.contains("[output]\n"));
    text.replace("[output]\n", &format!("[output]\nplot = \"plot.svg\"\n{plot}\n"))
}

#[test]
fn a_plot_has_one_line_per_variable_named_with_its_unit() {
    // A group and single variables, in the order given; of them only wrench.f[2] and
    // tank.r[2] are in the CSV, the others are sampled for the plot alone.
    let plotted = [
        ("fluid.wrench.f[1]", "N"),
        ("fluid.wrench.f[2]", "N"),
        ("fluid.wrench.f[3]", "N"),
        ("vehicle.tank.r[2]", "m"),
        ("vehicle.tank.v[2]", "m/s"),
        ("fluid.wrench.t[1]", "N.m"),
        ("vehicle.spring.force[2]", "N"),
    ];
    let text = spring_tank_with(
        "plot_variables = [\"fluid.wrench.f*\", \"vehicle.tank.r[2]\", \"vehicle.tank.v[2]\", \
         \"fluid.wrench.t[1]\", \"vehicle.spring.force[2]\"]",
    );
    let (out, svg) = run_with_plot(&text);
    assert!(out.error.is_none() && out.report.completed, "{:?}", out.error);
    let rows = out.rows.len();
    assert_eq!(rows, 101);
    assert_eq!(svg.line_lengths(), vec![rows; plotted.len()]);
    // The y labels, top to bottom, with the modelDescription's units; the time axis.
    let want: Vec<String> = plotted.iter().map(|(v, u)| format!("{v} [{u}]")).collect();
    let found: Vec<&String> = svg.texts.iter().filter(|t| want.contains(t)).collect();
    assert_eq!(found, want.iter().collect::<Vec<_>>(), "{:?}", svg.texts);
    assert!(svg.texts.iter().any(|t| t == "time [s]"));
    // The CSV's columns are still the scene's `variables` alone.
    assert_eq!(out.columns, ["vehicle.tank.r[2]", "vehicle.tank.a[2]", "fluid.wrench.f[2]"]);
    assert!(out.rows.iter().all(|r| r.len() == 4));

    // Each line has its variable's shape: against the same run written to the CSV
    // (the SVG's y grows downwards; a constant is a flat line).
    let all: Vec<String> = plotted.iter().map(|(v, _)| format!("{v:?}")).collect();
    let reference = common::run(&common::spring_tank(0.5, 0.01, 1.0, "").replace(
        "variables = [\"vehicle.tank.r[2]\", \"vehicle.tank.a[2]\", \"fluid.wrench.f[2]\"]",
        &format!("variables = [{}]", all.join(", ")),
    ));
    assert_eq!(reference.columns.len(), plotted.len(), "{:?}", reference.columns);
    for (k, line) in svg.lines().iter().enumerate() {
        let values: Vec<f64> = reference.rows.iter().map(|r| r[k + 1]).collect();
        let px: Vec<f64> = line.iter().map(|p| -p.1).collect();
        if values.iter().all(|&v| v == values[0]) {
            assert!(px.iter().all(|&y| y == px[0]), "{}: not flat", plotted[k].0);
        } else {
            let e = shape_error(&px, &values);
            assert!(e < 0.02, "{}: the line is {e} off its values", plotted[k].0);
        }
    }
}

#[test]
fn by_default_the_csv_variables_are_plotted() {
    let (out, svg) = run_with_plot(&spring_tank_with(""));
    assert!(out.error.is_none(), "{:?}", out.error);
    assert_eq!(svg.line_lengths(), vec![out.rows.len(); 3]);
    for label in ["vehicle.tank.r[2] [m]", "vehicle.tank.a[2] [m/s2]", "fluid.wrench.f[2] [N]"] {
        assert!(svg.texts.iter().any(|t| t == label), "{label} not in {:?}", svg.texts);
    }
}

/// Gauss-Seidel at m_l/m_s = 4 multiplies the interface error by -4 per step, until the
/// vehicle discards a non-finite state (at 1.7 s): the plot shows the steps done.
#[test]
fn a_run_that_stops_early_plots_what_it_recorded() {
    let text = common::spring_tank(4.0, 0.01, 10.0, "scheme = \"gauss-seidel\"\nmax_halvings = 0");
    let text = text.replace("[output]\n", "[output]\nplot = \"plot.svg\"\n");
    let (out, svg) = run_with_plot(&text);
    assert!(out.error.is_some() && !out.report.completed, "{}", out.report);
    let rows = out.rows.len();
    assert!(rows > 10 && rows < 1000, "{rows} rows");
    assert_eq!(svg.line_lengths(), vec![rows; 3]);
}

/// A missing folder is created (as for the CSV); a path under a file cannot be.
#[test]
fn a_plot_that_cannot_be_written_fails_before_the_first_step() {
    let with = |plot: &str| {
        common::spring_tank(0.5, 0.01, 0.05, "")
            .replace("[output]\n", &format!("[output]\nplot = \"{plot}\"\n"))
    };
    let (dir, path) = common::scene(&with("new/folder/plot.svg"));
    let plan = master::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let out = master::run(&plan, &master::Options { progress: false, ..Default::default() });
    assert!(out.error.is_none(), "{:?}", out.error);
    assert_eq!(read_svg(&dir.path().join("new/folder/plot.svg")).line_lengths(), [6, 6, 6]);

    let out = common::run(&with("scene.toml/plot.svg"));
    let Some(master::RunError::Plot { path, .. }) = &out.error else {
        panic!("expected a plot error: {:?}", out.error);
    };
    assert!(path.ends_with("scene.toml/plot.svg"), "{}", path.display());
    assert!(out.report.order.is_empty() && out.report.iterations.is_empty());
    assert!(out.error.unwrap().to_string().starts_with("cannot write the plot "));
}
