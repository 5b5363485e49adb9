//! Bad scenes fail before any simulation, with the file, the line and the field.
//! Two instances of fluid.fmu ("a", "b") give outputs, inputs and units to get wrong.

mod common;

use master::SceneError;

/// Two fluid instances and `extra` appended; the FMU path is absolute.
fn two_fluids(extra: &str) -> String {
    let f = common::fluid();
    format!(
        "[[fmu]]\nname = \"a\"\npath = {f:?}\n\n[[fmu]]\nname = \"b\"\npath = {f:?}\n\n\
         [simulation]\nstop = 1.0\nstep = 0.1\n{extra}"
    )
}

/// [`two_fluids`] with `parameters` lines for the first.
fn with_parameters(parameters: &str) -> String {
    two_fluids("").replacen(
        "\n\n[[fmu]]\nname = \"b\"",
        &format!("\n[fmu.parameters]\n{parameters}\n\n[[fmu]]\nname = \"b\""),
        1,
    )
}

fn error(text: &str) -> SceneError {
    let (_dir, path) = common::scene(text);
    let e = match master::load(&path) {
        Ok(plan) => master::check(&plan).expect_err("the scene should be refused"),
        Err(e) => e,
    };
    assert!(e.file.ends_with("scene.toml"), "{e}");
    eprintln!("{e}");
    e
}

/// The line of the first occurrence of `needle` (1-based).
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect("needle in text") + 1
}

fn assert_at(text: &str, e: &SceneError, needle: &str, field: &str, words: &[&str]) {
    assert_eq!(e.line, Some(line_of(text, needle)), "{e}");
    assert_eq!(e.field.as_deref(), Some(field), "{e}");
    for w in words {
        assert!(e.message.contains(w), "{w:?} not in: {e}");
    }
    let shown = e.to_string();
    assert!(shown.contains(&format!("scene.toml:{}: {field}", e.line.unwrap())), "{shown}");
}

#[test]
fn a_good_scene_passes() {
    let text = two_fluids("[[connect]]\nfrom = \"a.liquid.com[2]\"\nto = \"b.tank.r[2]\"\n");
    let (_dir, path) = common::scene(&text);
    let plan = master::load(&path).unwrap_or_else(|e| panic!("{e}"));
    master::check(&plan).unwrap_or_else(|e| panic!("{e}"));
}

/// A unitless output into an input with a unit passed without a word (a third-party
/// `ho.x[0]` into `fluid.tank.v[1]`): now a warning at the `[[connect]]`, naming both.
#[test]
fn a_unitless_output_into_an_input_with_a_unit_is_warned_about() {
    let text = two_fluids(
        "[[connect]]\nfrom = \"a.liquid.volume_error\"\nto = \"b.tank.v[1]\"\n\
         [[connect]]\nfrom = \"a.liquid.com[2]\"\nto = \"b.tank.r[2]\"\n",
    );
    let (_dir, path) = common::scene(&text);
    let plan = master::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let warned: Vec<&String> = plan.warnings.iter().filter(|w| w.contains("unit")).collect();
    assert_eq!(warned.len(), 1, "{:?}", plan.warnings);
    let line = line_of(&text, "a.liquid.volume_error");
    for words in [
        &format!("scene.toml:{line}: connect[1]"),
        "a.liquid.volume_error (no unit) → b.tank.v[1] [m/s]",
        "cannot be checked",
    ] {
        assert!(warned[0].contains(words), "{words:?} not in {}", warned[0]);
    }
}

#[test]
fn unknown_key() {
    let text = two_fluids("[coupling]\nscheme = \"strong\"\nacceleraton = \"aitken\"\n");
    let e = error(&text);
    assert_at(&text, &e, "acceleraton", "coupling.acceleraton", &["unknown field", "acceleration"]);
}

#[test]
fn wrong_type() {
    let text = two_fluids("[coupling]\ntolerance = \"small\"\n");
    let e = error(&text);
    assert_at(&text, &e, "tolerance", "coupling.tolerance", &["invalid type", "string"]);
}

#[test]
fn unknown_enum_value() {
    let text = two_fluids("[coupling]\nacceleration = \"anderson\"\n");
    let e = error(&text);
    assert_at(&text, &e, "anderson", "coupling.acceleration", &["unknown variant", "iqn-ils"]);
}

#[test]
fn unknown_variable() {
    let text = two_fluids("[[connect]]\nfrom = \"a.wrench.g[2]\"\nto = \"b.tank.a[2]\"\n");
    let e = error(&text);
    assert_at(&text, &e, "wrench.g", "connect[1].from", &["no variable \"wrench.g[2]\" in FMU a"]);
}

#[test]
fn unknown_instance() {
    let text = two_fluids("[[connect]]\nfrom = \"c.wrench.f[2]\"\nto = \"b.tank.a[2]\"\n");
    let e = error(&text);
    assert_at(&text, &e, "c.wrench", "connect[1].from", &["no FMU named \"c\"", "a, b"]);
}

#[test]
fn causality_mismatch() {
    let text = two_fluids("[[connect]]\nfrom = \"a.tank.a[2]\"\nto = \"b.tank.a[2]\"\n");
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "from",
        "connect[1].from",
        &["causality mismatch", "a.tank.a[2] is input"],
    );
    // Outputs into an output, as a group: named at the `to` end.
    let text = two_fluids("[[connect]]\nfrom = \"a.wrench.*\"\nto = \"b.wrench.*\"\n");
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "to =",
        "connect[1].to",
        &["causality mismatch", "b.wrench.f[1] is output"],
    );
}

#[test]
fn unit_mismatch() {
    let text = two_fluids("[[connect]]\nfrom = \"a.wrench.f[2]\"\nto = \"b.tank.a[2]\"\n");
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "to =",
        "connect[1].to",
        &["unit mismatch", "a.wrench.f[2] is in N", "m/s2"],
    );
}

#[test]
fn group_matching_nothing() {
    let text = two_fluids("[[connect]]\nfrom = \"a.nothing.*\"\nto = \"b.tank.*\"\n");
    let e = error(&text);
    assert_at(&text, &e, "nothing", "connect[1].from", &["pairs no output"]);
}

#[test]
fn input_connected_twice() {
    let text = two_fluids(
        "[[connect]]\nfrom = \"a.liquid.com[1]\"\nto = \"b.tank.r[1]\"\n\
         [[connect]]\nfrom = \"a.liquid.com[2]\"\nto = \"b.tank.r[1]\"\n",
    );
    let e = error(&text);
    let last_to = text.lines().enumerate().filter(|(_, l)| l.contains("to =")).last().unwrap().0;
    assert_eq!(e.line, Some(last_to + 1), "{e}");
    assert!(e.message.contains("already connected") && e.message.contains("connect[1]"), "{e}");
}

#[test]
fn parameters_are_checked() {
    let text = with_parameters("densty = 900.0");
    assert_at(
        &text,
        &error(&text),
        "densty",
        "fmu[1].parameters.densty",
        &["no variable \"densty\" in FMU a"],
    );
    let text = with_parameters("density = \"heavy\"");
    assert_at(&text, &error(&text), "heavy", "fmu[1].parameters.density", &["expected a number"]);
    let text = with_parameters("\"wrench.f[1]\" = 1.0");
    assert_at(
        &text,
        &error(&text),
        "wrench",
        "fmu[1].parameters.wrench.f[1]",
        &["causality output"],
    );
    let text = with_parameters("\"tank.shape\" = \"sphere\"");
    assert_at(
        &text,
        &error(&text),
        "sphere",
        "fmu[1].parameters.tank.shape",
        &["not an item", "cylinder"],
    );
    // An item name is accepted for an enumeration.
    let text = with_parameters("\"tank.shape\" = \"box\"\ndensity = 800");
    let (_dir, path) = common::scene(&text);
    master::load(&path).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn missing_fmu() {
    let text =
        two_fluids("").replacen(&format!("{:?}", common::fluid()), "\"nowhere/fluid.fmu\"", 1);
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "nowhere",
        "fmu[1].path",
        &["no FMU at", "nowhere/fluid.fmu", "relative to the scene file"],
    );
}

#[test]
fn corrupt_fmu() {
    let (dir, _) = common::scene("");
    let bad = dir.path().join("corrupt.fmu");
    std::fs::write(&bad, b"PK\x03\x04 this is not a zip archive").unwrap();
    let text = two_fluids("").replacen(&format!("{:?}", common::fluid()), &format!("{bad:?}"), 1);
    let e = error(&text);
    assert_at(&text, &e, "corrupt", "fmu[1].path", &["cannot load the FMU", "not a valid zip"]);
}

#[test]
fn bad_simulation_settings() {
    let text = two_fluids("").replace("step = 0.1", "step = -0.1");
    let e = error(&text);
    assert_eq!(e.field.as_deref(), Some("simulation.step"), "{e}");
    assert_eq!(e.line, Some(line_of(&text, "[simulation]")), "{e}");
    let text = two_fluids("").replace("stop = 1.0\n", "");
    let e = error(&text);
    assert!(e.message.contains("missing field `stop`"), "{e}");
}

#[test]
fn strong_coupling_needs_rollback_and_newton_needs_derivatives_or_fd() {
    // fluid.fmu can do both: the check passes and names the loop.
    let text = two_fluids("[[connect]]\nfrom = \"a.liquid.com[2]\"\nto = \"b.tank.r[2]\"\n[coupling]\nacceleration = \"newton\"\n");
    let (_dir, path) = common::scene(&text);
    let c = master::check(&master::load(&path).unwrap()).unwrap_or_else(|e| panic!("{e}"));
    assert!(c.notes.iter().any(|n| n.contains("order of evaluation: a → b")), "{:?}", c.notes);
}

#[test]
fn derived_signals_are_checked() {
    let derive = |name: &str, of: &str, extra: &str| {
        two_fluids(&format!("[[derive]]\nname = \"{name}\"\nderivative = \"{of}\"\n{extra}"))
    };
    let text = derive("a.rate[*]", "a.nothing[*]", "");
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "a.nothing",
        "derive[1].derivative",
        &["no output \"nothing[*]\" in FMU a"],
    );
    let text = derive("a.liquid.com[*]", "a.wrench.f[*]", "");
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "a.liquid.com",
        "derive[1].name",
        &["a.liquid.com[1] is already a variable"],
    );
    let text = derive("b.rate", "a.wrench.f[2]", "");
    let e = error(&text);
    assert_at(&text, &e, "b.rate", "derive[1].name", &["belongs to the FMU it is computed from"]);
    let text = derive("a.rate", "a.tank.r[2]", "");
    let e = error(&text);
    assert_at(&text, &e, "a.tank.r", "derive[1].derivative", &["a.tank.r[2] is input"]);
    let text = derive("a.rate", "a.wrench.f[2]", "order = 3");
    let e = error(&text);
    assert_at(&text, &e, "order = 3", "derive[1].order", &["order 1 or 2"]);
    // m → m/s, connected to an m/s2 input.
    let text = derive(
        "a.vel[*]",
        "a.liquid.com[*]",
        "[[connect]]\nfrom = \"a.vel*\"\nto = \"b.tank.a*\"\n",
    );
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "b.tank.a",
        "connect[1].to",
        &["unit mismatch: a.vel[1] is in m/s, b.tank.a[1] in m/s2"],
    );
    // A derived signal is an output: it cannot be connected to.
    let text = derive(
        "a.vel[*]",
        "a.liquid.com[*]",
        "[[connect]]\nfrom = \"b.liquid.com[2]\"\nto = \"a.vel[2]\"\n",
    );
    let e = error(&text);
    assert_at(
        &text,
        &e,
        "to = \"a.vel[2]\"",
        "connect[1].to",
        &["causality mismatch: a.vel[2] is output"],
    );
    // And a good one passes: m → m/s into an m/s input, in a group.
    let text = derive(
        "a.vel[*]",
        "a.liquid.com[*]",
        "[[connect]]\nfrom = \"a.vel*\"\nto = \"b.tank.v*\"\n",
    );
    let (_dir, path) = common::scene(&text);
    let plan = master::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((plan.derived.len(), plan.links.len()), (3, 3));
    master::check(&plan).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn plot_settings_are_checked() {
    // Refused by `load`: before any FMU is instantiated.
    let refused = |text: &str| {
        let (_dir, path) = common::scene(text);
        let e = master::load(&path).expect_err("the scene should be refused");
        eprintln!("{e}");
        e
    };
    for name in ["run.png", "run", "run.svg.txt"] {
        let text = two_fluids(&format!("[output]\nplot = \"{name}\"\n"));
        let e = refused(&text);
        assert_at(&text, &e, "plot =", "output.plot", &[&format!("{name:?}"), "SVG", "`.svg`"]);
    }
    let text = two_fluids(
        "[output]\nplot = \"run.svg\"\nplot_variables = [\"a.wrench.f[2]\",\n    \"a.wrench.g[2]\"]\n",
    );
    assert_at(
        &text,
        &refused(&text),
        "a.wrench.g",
        "output.plot_variables[2]",
        &["no variable \"wrench.g[2]\" in FMU a"],
    );
    let text = two_fluids("[output]\nplot = \"run.svg\"\nplot_variables = [\"c.wrench.*\"]\n");
    assert_at(
        &text,
        &refused(&text),
        "c.wrench",
        "output.plot_variables[1]",
        &["no FMU named \"c\"", "a, b"],
    );
    let text = two_fluids("[output]\nplot = \"run.svg\"\nplot_variables = [\"wrench\"]\n");
    assert_at(
        &text,
        &refused(&text),
        "[\"wrench\"]",
        "output.plot_variables[1]",
        &["not `instance.variable`"],
    );
    let text = two_fluids("[output]\nplot_variables = [\"a.wrench.*\"]\n");
    assert_at(&text, &refused(&text), "plot_variables", "output.plot_variables", &["no plot"]);
    let text = two_fluids("[output]\nvariables = []\nplot = \"run.svg\"\n");
    assert_at(&text, &refused(&text), "plot =", "output.plot", &["nothing to plot"]);
    let text = two_fluids("[output]\nplots = \"run.svg\"\n");
    assert_at(&text, &refused(&text), "plots", "output.plots", &["unknown field", "plot"]);
    // Accepted: any case of `.svg`, the variables resolved as `variables` are, each once.
    let text = two_fluids(
        "[output]\nplot = \"out/Run.SVG\"\nplot_variables = [\"a.wrench.f*\", \"a.wrench.f[2]\"]\n",
    );
    let (dir, path) = common::scene(&text);
    let plan = master::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let plot = plan.plot.expect("a plot");
    assert_eq!(plot.path, dir.path().join("out/Run.SVG"));
    let labels: Vec<&str> = plot.probes.iter().map(|p| p.label.as_str()).collect();
    assert_eq!(labels, ["a.wrench.f[1]", "a.wrench.f[2]", "a.wrench.f[3]"]);
    assert!(plot.probes.iter().all(|p| p.unit.as_deref() == Some("N")));
}

/// `master check` refused these only at `run` once (issue 21): start values outside the
/// declared range or enumeration, steps the clock cannot take, outputs onto inputs.
#[test]
fn values_steps_and_outputs_are_checked_before_the_run() {
    let text = with_parameters("fill = 1.5");
    assert_at(
        &text,
        &error(&text),
        "fill",
        "fmu[1].parameters.fill",
        &["1.5 is outside its declared range [0, 1]"],
    );
    let text = with_parameters("fidelity = 99");
    assert_at(
        &text,
        &error(&text),
        "fidelity",
        "fmu[1].parameters.fidelity",
        &["99 is not an item of Fidelity (rigid = 1, ancf = 2, ancf-ffr = 3, quasi-static = 4, pendulum = 5)"],
    );
    // An Integer's range (0 is the default mesh since issue 20: [0, 64]).
    let text = with_parameters("\"mesh.n[1]\" = 65");
    assert_at(
        &text,
        &error(&text),
        "mesh.n",
        "fmu[1].parameters.mesh.n[1]",
        &["65 is outside its declared range [0, 64]"],
    );
    let text = two_fluids("").replace("step = 0.1", "step = 1e-300");
    assert_at(
        &text,
        &error(&text),
        "[simulation]",
        "simulation.step",
        &["more than the limit of 1e8"],
    );
    let text = two_fluids("")
        .replace("stop = 1.0\n", "start = 1e12\nstop = 1000000000001.0\n")
        .replace("step = 0.1", "step = 1e-5");
    assert_at(
        &text,
        &error(&text),
        "[simulation]",
        "simulation.step",
        &["below what the clock resolves at t = 1000000000001 s"],
    );
    let text = two_fluids("[output]\ncsv = \"scene.toml\"\n");
    assert_at(
        &text,
        &error(&text),
        "csv =",
        "output.csv",
        &["is the scene file: writing the output there would destroy it"],
    );
    let text = two_fluids("[output]\ncsv = \"run.svg\"\nplot = \"run.svg\"\n");
    assert_at(&text, &error(&text), "plot =", "output.plot", &["is the CSV (`output.csv`)"]);
}
