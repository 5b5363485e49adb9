//! `[output]` resolved: the variables written to the CSV and those plotted, from
//! patterns (`instance.name`, or a group with a trailing `*`), and the plot's file.

use std::path::Path;

use fmi2::description::{Causality, ScalarVariable, VariableType};
use toml::Spanned;

use super::connect::Side;
use super::file::Output;
use super::plan::{PlotSpec, Probe};
use super::{SceneError, Source};

/// The plot formats the master writes (by extension, case-insensitive).
const PLOT_FORMATS: &[&str] = &["svg"];

/// `[output] variables`, or every output of every FMU (derived signals included).
pub fn csv_probes(src: &Source, side: &Side, out: &Output) -> Result<Vec<Probe>, SceneError> {
    match &out.variables {
        Some(patterns) => resolve(src, side, patterns, "output.variables"),
        None => Ok((0..side.fmus.len())
            .flat_map(|p| {
                variables(side, p)
                    .filter(|v| v.causality == Causality::Output)
                    .map(move |v| probe(side, p, v))
            })
            .collect()),
    }
}

/// `[output] plot` and `plot_variables` (default: the CSV's variables, `csv`).
pub fn plot(
    src: &Source,
    dir: &Path,
    side: &Side,
    out: &Output,
    csv: &[Probe],
) -> Result<Option<PlotSpec>, SceneError> {
    let Some(path) = &out.plot else {
        return match out.plot_variables.as_deref() {
            Some([first, ..]) => Err(src.error(
                first.span(),
                "output.plot_variables",
                "no plot to draw them in: name the image with `plot = \"run.svg\"`",
            )),
            _ => Ok(None),
        };
    };
    let ext = Path::new(path.get_ref()).extension().and_then(|e| e.to_str());
    if !ext.is_some_and(|e| PLOT_FORMATS.contains(&e.to_ascii_lowercase().as_str())) {
        let m = format!(
            "{:?}: plots are written as SVG only, so the name must end in `.svg` (a PNG \
             would need system font libraries to draw its text)",
            path.get_ref()
        );
        return Err(src.error(path.span(), "output.plot", m));
    }
    let mut probes = match &out.plot_variables {
        Some(patterns) => resolve(src, side, patterns, "output.plot_variables")?,
        None => csv.to_vec(),
    };
    // A variable named twice (or by overlapping groups) would get a second, equal panel.
    let mut seen = Vec::new();
    probes.retain(|p| {
        let new = !seen.contains(p);
        seen.push(p.clone());
        new
    });
    if probes.is_empty() {
        let m = "nothing to plot: `plot_variables` (default: `variables`) names no variable";
        return Err(src.error(path.span(), "output.plot", m));
    }
    Ok(Some(PlotSpec { path: dir.join(path.get_ref()), probes }))
}

/// The variables matched by `patterns`, in their order (String variables skipped: they
/// have no number to write); `field` is `output.variables` or `output.plot_variables`.
fn resolve(
    src: &Source,
    side: &Side,
    patterns: &[Spanned<String>],
    field: &str,
) -> Result<Vec<Probe>, SceneError> {
    let mut out = Vec::new();
    for (k, pat) in patterns.iter().enumerate() {
        let err = |m: String| src.error(pat.span(), &format!("{field}[{}]", k + 1), m);
        let Some((instance, name)) = pat.get_ref().split_once('.') else {
            return Err(err(format!("{:?} is not `instance.variable`", pat.get_ref())));
        };
        let p = side.names.iter().position(|n| n == instance).ok_or_else(|| {
            err(format!("no FMU named {instance:?} (the scene has {})", side.names.join(", ")))
        })?;
        let matches: Vec<_> = match name.strip_suffix('*') {
            Some(prefix) => variables(side, p).filter(|v| v.name.starts_with(prefix)).collect(),
            None => variables(side, p).filter(|v| v.name == name).take(1).collect(),
        };
        if matches.is_empty() {
            return Err(err(format!(
                "no variable {name:?} in FMU {instance} (model {:?})",
                side.fmus[p].description().model_name
            )));
        }
        out.extend(
            matches
                .into_iter()
                .filter(|v| !matches!(v.kind, VariableType::String { .. }))
                .map(|v| probe(side, p, v)),
        );
    }
    Ok(out)
}

/// Participant `p`'s variables, then its derived signals.
fn variables<'a>(side: &'a Side, p: usize) -> impl Iterator<Item = &'a ScalarVariable> {
    let derived = side.derived.iter().filter(move |d| d.participant == p).map(|d| &d.var);
    side.fmus[p].description().variables.iter().chain(derived)
}

fn probe(side: &Side, p: usize, v: &ScalarVariable) -> Probe {
    Probe {
        participant: p,
        base: v.kind.base(),
        vr: v.value_reference,
        label: format!("{}.{}", side.names[p], v.name),
        unit: match &v.kind {
            VariableType::Real { unit, .. } => unit.clone(),
            _ => None,
        },
        derived: side.derived.iter().position(|d| d.participant == p && std::ptr::eq(&d.var, v)),
    }
}
