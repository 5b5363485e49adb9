//! The monolithic mode (master::monolithic): the liquid and the truck as one system.
//!
//! - Its tangent's mass block, cross coupling and added mass included, is exact: the
//!   coupled system differentiated by central differences agrees.
//! - A run agrees with the strongly coupled co-simulation of the same scene: to the
//!   tolerances when the macro step is the internal step, and the coupled run
//!   approaches it as the macro step shrinks towards that.

mod common;

use dynamics::{check_tangent_at, Block, System};
use master::monolithic::Monolithic;
use master::scene::file::Scheme;
use master::Outcome;
use std::path::Path;

/// The truck with the half-full tank on a coarse ANCF mesh, lane change starting at
/// once, macro step `step`, until `stop`. The liquid's Newton tolerance is 1e-9, not
/// fluid.fmu's 1e-6, so that at H = h the coupled run matches the monolithic one to
/// the coupling's tolerance rather than to the liquid's 1 µm.
fn truck_scene(step: f64, stop: f64) -> String {
    format!(
        "[[fmu]]\nname = \"vehicle\"\npath = {v:?}\n[fmu.parameters]\nvehicle = \"truck\"\n\
         maneuver = \"lane_change\"\n\"maneuver.start\" = 0.05\n\"payload.mass\" = 0.0\n\
         \"solver.step\" = 5e-3\n\n\
         [[fmu]]\nname = \"fluid\"\npath = {f:?}\n[fmu.parameters]\nfidelity = \"ancf\"\n\
         \"mesh.n[1]\" = 3\n\"mesh.n[2]\" = 2\n\"mesh.n[3]\" = 2\n\"solver.step\" = 5e-3\n\
         \"solver.tolerance\" = 1e-9\n\n\
         [[connect]]\nfrom = \"vehicle.tank.*\"\nto = \"fluid.tank.*\"\n\n\
         [[connect]]\nfrom = \"fluid.wrench.*\"\nto = \"vehicle.wrench.*\"\n\n\
         [simulation]\nstop = {stop}\nstep = {step}\n\n\
         [coupling]\nscheme = \"strong\"\nacceleration = \"newton\"\ntolerance = 1e-8\n\
         [coupling.newton]\njacobian = \"finite-difference\"\n\n\
         [output]\nvariables = [\"vehicle.tire.normal[3]\", \"vehicle.tire.normal[6]\", \
         \"vehicle.tank.a[2]\", \"fluid.wrench.f[2]\", \"fluid.liquid.com[2]\"]\n",
        v = common::vehicle(),
        f = common::fluid(),
    )
}

#[test]
fn joined_tangent_has_the_exact_mass_coupling() {
    let (_dir, path) = common::scene(&truck_scene(0.01, 0.1));
    let plan = master::load(&path).unwrap();
    let mut mono = Monolithic::new(&plan).unwrap();
    // A moving point: the start state with velocities and accelerations stirred.
    let mut s = mono.state.clone();
    for (i, (v, a)) in s.v.iter_mut().zip(s.vdot.iter_mut()).enumerate() {
        *v += 1e-2 * ((i as f64) * 0.7).sin();
        *a += 0.3 * ((i as f64) * 1.3).cos();
    }
    let nq = mono.system.n_q();
    let report = check_tangent_at(&mut mono.system, 0.05, &s.point(), f64::INFINITY).unwrap();
    let [mass, damping, stiffness, constraint] = report.error;
    println!(
        "{nq} coordinates: relative error of the mass block {mass:.1e}; damping {damping:.1e} \
         and stiffness {stiffness:.1e} (their cross blocks are left out); constraints \
         {constraint:.1e}"
    );
    assert!(report.analytic.contains(Block::Mass));
    // Central differences of the truck's rows (|r| ~ 1e5 N) by an acceleration step of
    // 6e-6 round off at ~1e-16 · 1e5 / 6e-6 ≈ 2e-6: the level reached (2.6e-6). A
    // missing or wrong coupling term shows as 1 (the error was 1.0 with Lᵀ for G).
    assert!(mass < 5e-6, "mass block error {mass:e}");
}

/// The rows of the scene run with `scheme` at macro step `step`, writing `csv` and
/// comparing with `reference` if given.
fn run(
    step: f64,
    stop: f64,
    scheme: Scheme,
    csv: Option<&Path>,
    reference: Option<&Path>,
) -> Outcome {
    let mut text = truck_scene(step, stop);
    if let Some(r) = reference {
        text.push_str(&format!("reference = {r:?}\n"));
    }
    let (_dir, path) = common::scene(&text);
    let mut plan = master::load(&path).unwrap();
    plan.coupling.scheme = scheme;
    let opts = master::Options {
        progress: false,
        keep_rows: true,
        csv: csv.map(Path::to_path_buf),
        ..Default::default()
    };
    let out = master::run(&plan, &opts);
    assert!(out.error.is_none(), "{scheme:?} at {step} s: {:?}", out.error);
    out
}

/// Largest difference of column `c` (1-based in the row, after time) over the rows at
/// the times both have, over the largest |value| of the reference.
fn relative_difference(a: &[Vec<f64>], reference: &[Vec<f64>], c: usize) -> f64 {
    let peak = reference.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .filter_map(|r| {
            reference.iter().find(|s| (s[0] - r[0]).abs() < 1e-9).map(|s| (r[c] - s[c]).abs())
        })
        .fold(0.0, f64::max);
    diff / peak
}

#[test]
fn coupled_run_converges_to_the_monolithic_one() {
    let stop = 0.4;
    let dir = tempfile::tempdir().unwrap();
    let reference = dir.path().join("monolithic.csv");
    let mono = run(0.005, stop, Scheme::Monolithic, Some(&reference), None);
    println!("monolithic: {:.1} Newton iterations per 5 ms step", mono.report.mean_iterations());
    let column = |name: &str| 1 + mono.columns.iter().position(|c| c == name).unwrap();
    let (normal, lateral) = (column("vehicle.tire.normal[3]"), column("fluid.wrench.f[2]"));
    let mut errors = Vec::new();
    for step in [0.02, 0.01, 0.005] {
        let coupled = run(step, stop, Scheme::Strong, None, Some(&reference));
        let e = (
            relative_difference(&coupled.rows, &mono.rows, normal),
            relative_difference(&coupled.rows, &mono.rows, lateral),
        );
        println!(
            "H = {step}: {:.2} iterations per step; tire normal force {:.2e}, \
             lateral wrench {:.2e} of their peaks off the monolithic run",
            coupled.report.mean_iterations(),
            e.0,
            e.1
        );
        // The report's comparison with the monolithic CSV says the same (its rows are
        // written in full precision).
        let (_, reported) = coupled.report.reference.as_ref().expect("a reference");
        let tire = reported.iter().find(|c| c.name == "vehicle.tire.normal[3]").unwrap();
        assert_eq!(tire.samples, coupled.rows.len());
        assert!((tire.max / tire.peak - e.0).abs() <= 1e-12 * tire.peak, "{tire} vs {}", e.0);
        errors.push(e);
    }
    let order = |a: f64, b: f64| (a / b).log2();
    println!("observed order of the tire normal force {:.2}", order(errors[0].0, errors[1].0));
    // At H = h (5 ms) the two solve the same discrete equations: they agree to the
    // coupling and Newton tolerances (4.0e-10, 5.4e-8). Larger macro steps approximate
    // the inputs over the window (linear input derivatives): the normal force's error
    // falls as H^3 (7.07e-4, 8.87e-5); the lateral wrench, still small 0.35 s into the
    // maneuver, stays within 2.7 % of its peak (2.47e-2, 2.63e-2). With the thesis's
    // wall friction (before issue 19) these were 6.5e-4, 1.1e-4 and 1.8 %: the sliding
    // liquid answers the window's input approximation more freely.
    assert!(errors[2].0 < 1e-9 && errors[2].1 < 1e-7, "H = h: {:?}", errors[2]);
    assert!(errors[0].0 < 7.5e-4 && errors[1].0 < 1e-4, "{errors:?}");
    assert!(errors[0].1 < 0.025 && errors[1].1 < 0.027, "{errors:?}");
}

#[test]
fn what_the_monolithic_mode_cannot_join_is_refused_before_it_runs() {
    let refused = |text: String, why: &str| {
        let (_dir, path) = common::scene(&text);
        let mut plan = master::load(&path).unwrap();
        plan.coupling.scheme = Scheme::Monolithic;
        let opts = master::Options { progress: false, ..Default::default() };
        let out = master::run(&plan, &opts);
        let message = out.error.map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains(why), "{message:?} should say {why:?}");
        assert!(out.report.iterations.is_empty(), "it ran: {message}");
    };
    let scene = truck_scene(0.01, 0.1);
    refused(scene.replace("fidelity = \"ancf\"", "fidelity = \"rigid\""), "fidelity = ancf");
    let ffr = scene.replace("fidelity = \"ancf\"", "fidelity = \"ancf-ffr\"");
    refused(ffr, "not ancf-ffr's");
    let with =
        |line: &str| scene.replace("fidelity = \"ancf\"", &format!("fidelity = \"ancf\"\n{line}"));
    refused(with("\"liquid.modes\" = 4"), "liquid.modes = 0");
    refused(with("\"input.axes\" = \"body\""), "input.axes = world");
    refused(scene.replace("vehicle = \"truck\"", "vehicle = \"spring_tank\""), "vehicle = truck");
    let one_way = scene.replace(
        "[[connect]]\nfrom = \"fluid.wrench.*\"\nto = \"vehicle.wrench.*\"\n",
        "[[connect]]\nfrom = \"fluid.wrench.f[1]\"\nto = \"vehicle.wrench.f[2]\"\n",
    );
    refused(one_way, "tank port only");
}
