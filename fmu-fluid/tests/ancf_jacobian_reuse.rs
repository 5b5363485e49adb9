//! `solver.reuse_jacobian`: the ANCF liquid keeping its Newton matrix across
//! communication points. It must take fewer factorizations than the fresh matrix of
//! every window and reach the same solution to what the step sequence changes.

use fluid::ancf_fidelity::{AncfLiquid, AncfSetup, Coordinates, WallLayer, NEWTON_TOLERANCE};
use fluid::liquid::{ContactParams, LiquidParams, TankMotion, STANDARD_GRAVITY};
use fluid::tank::TankShape;
use nalgebra::Vector3;

const STEP: f64 = 0.01;

/// The half-full truck tank (thesis mesh, contact-held) hit by a 0.3 g lateral step,
/// 0.4 s of 10 ms windows: the lateral centre of mass over time and the statistics.
fn lateral_step(reuse_jacobian: bool) -> (Vec<f64>, dynamics::Stats) {
    let params = LiquidParams::default();
    let layer = WallLayer::new(&TankShape::truck(), 0.5, STANDARD_GRAVITY, &params, 0.0).unwrap();
    let setup = AncfSetup {
        coordinates: Coordinates::Ancf,
        shape: TankShape::truck(),
        fill: 0.5,
        counts: [6, 4, 2],
        params,
        contact: ContactParams { wall_shear: layer.shear, ..ContactParams::default() },
        step: STEP,
        tolerance: NEWTON_TOLERANCE,
        reuse_jacobian,
        modes: 0,
        gravity: fluid::liquid::standard_gravity(),
    };
    let mut liquid = AncfLiquid::settled(setup, TankMotion::at_rest(), 0.0).expect("settled");
    let pushed = TankMotion { a: Vector3::new(0.0, 0.3 * 9.81, 0.0), ..TankMotion::at_rest() };
    let mut com = Vec::new();
    for k in 0..40 {
        let t = k as f64 * STEP;
        liquid.advance(|_| pushed, t, t + STEP).expect("a converged window");
        com.push(liquid.outputs().unwrap().observation.centre_of_mass.y);
    }
    (com, liquid.integrator_stats())
}

/// Measured (Anderson-accelerated Newton in both, `NEWTON_TOLERANCE` = 1e-6, water's
/// wall): 33 factorizations against 59 (171 Newton iterations against 111); the centre
/// of mass within 7.3e-7 m of the fresh run's (7e-6 of its 103 mm excursion): two runs
/// each within the tolerance of the step's solution differ by up to twice it. With the
/// thesis's wall friction it was 20 against 47 and within 8.1e-7 m of a 77 mm
/// excursion (the frictionless liquid moves further and its Newton works harder).
#[test]
fn a_kept_matrix_saves_factorizations_and_finds_the_same_motion() {
    let (fresh, fresh_stats) = lateral_step(false);
    let (kept, kept_stats) = lateral_step(true);
    eprintln!("fresh: {fresh_stats:?}\nkept: {kept_stats:?}");
    let excursion = fresh.iter().map(|y| (y - fresh[0]).abs()).fold(0.0, f64::max);
    let difference = fresh.iter().zip(&kept).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    eprintln!("excursion {excursion:.3e} m, largest difference {difference:.3e} m");
    assert!(excursion > 5e-3, "the liquid moved: {excursion}");
    assert!(difference < 2.0 * NEWTON_TOLERANCE, "{difference} m of {excursion} m");
    assert!(
        100 * kept_stats.factorizations < 57 * fresh_stats.factorizations,
        "kept {kept_stats:?}, fresh {fresh_stats:?}"
    );
}
