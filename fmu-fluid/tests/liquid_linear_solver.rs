//! The Newton matrix factored as the LDLᵀ of its symmetric part
//! ([`LinearSolver::SymmetricLdlt`]) where the liquid's matrix is symmetric but for
//! small terms, the exact matrix by blocks ([`LinearSolver::BlockTridiagonal`]) where
//! friction makes it unsymmetric, and fluid.fmu's choice between them.

mod liquid_common;

use dynamics::{GeneralizedAlpha, LinearSolver, Params, State, Stats};
use fluid::ancf_fidelity::{AncfLiquid, AncfSetup, Coordinates, NEWTON_TOLERANCE};
use fluid::liquid::{ContactParams, LiquidParams, TankMotion};
use fluid::tank::TankShape;
use liquid_common::{box_body, hydrostatic, truck_body};
use nalgebra::Vector3;

const STEP: f64 = 0.01;

/// The 4 × 1 × 2 box half full, walls exact, hit by a 0.3 g lateral step for 0.3 s:
/// the lateral centre of mass at each step and the statistics.
fn lateral_step(linear_solver: LinearSolver) -> (Vec<f64>, Stats) {
    let mut body = box_body(0.5, [4, 1, 2], LiquidParams::default());
    let (q, _) = hydrostatic(&mut body);
    step_response(body, q, linear_solver)
}

/// `body` at rest at `q`, hit by a 0.3 g lateral step for 0.3 s: the lateral centre of
/// mass at each step and the statistics.
fn step_response(
    mut body: fluid::liquid::LiquidBody,
    q: Vec<f64>,
    linear_solver: LinearSolver,
) -> (Vec<f64>, Stats) {
    body.set_motion(TankMotion { a: Vector3::new(0.3 * 9.81, 0.0, 0.0), ..TankMotion::at_rest() });
    let params = Params { h: STEP, reuse_jacobian: false, linear_solver, ..Params::default() };
    let mut integrator = GeneralizedAlpha::new(&body, params).unwrap();
    let mut state = State::for_system(&body, 0.0, &q, &vec![0.0; q.len()]).unwrap();
    integrator.initialize(&mut body, &mut state).unwrap();
    let com = (1..=30)
        .map(|k| {
            integrator.integrate_to(&mut body, &mut state, k as f64 * STEP).unwrap();
            body.observe(&state.q, &state.v).unwrap().centre_of_mass.x
        })
        .collect();
    (com, integrator.stats())
}

/// The viscous and velocity-penalty terms' position derivatives are the small skew
/// part here. Measured: 113 Newton iterations and 36 factorizations against the LU's
/// 116 and 35; the centre of mass within 1.9e-9 m of the LU run's, 3.7e-8 of its
/// 51 mm excursion (the Newton tolerance is 1e-8 of the coordinates).
#[test]
fn the_symmetric_part_moves_the_box_liquid_as_the_lu_does() {
    let (lu, lu_stats) = lateral_step(LinearSolver::Lu);
    let (ldlt, ldlt_stats) = lateral_step(LinearSolver::SymmetricLdlt);
    eprintln!("LU {lu_stats:?}\nLDLT {ldlt_stats:?}");
    let (excursion, difference) = excursion_and_difference(&lu, &ldlt);
    assert!(excursion > 0.04, "the liquid moved: {excursion}");
    assert!(difference < 4e-8 * excursion, "{difference} of {excursion}");
    let within = |ldlt: u64, lu: u64| 100 * ldlt <= 103 * lu;
    assert!(within(ldlt_stats.newton_iterations, lu_stats.newton_iterations));
    assert!(within(ldlt_stats.factorizations, lu_stats.factorizations));
}

/// The truck tank (contact with friction, μ = 0.5) under the same step: the block LU
/// solves the exact matrix, so Newton takes the sparse LU's iterates to rounding.
/// Measured: the same iteration and factorization counts; the centre of mass within
/// 1.4e-14 of the excursion (9.3e-16 m of 67 mm; the bound leaves rounding room
/// for CPUs whose products fuse multiply-adds).
#[test]
fn the_block_lu_moves_the_truck_liquid_as_the_sparse_lu_does() {
    let run = |solver| {
        let (body, q) = truck_body([2, 2, 1]);
        step_response(body, q, solver)
    };
    let (lu, lu_stats) = run(LinearSolver::Lu);
    let (blocks, block_stats) = run(LinearSolver::BlockTridiagonal);
    eprintln!("LU {lu_stats:?}\nblocks {block_stats:?}");
    let (excursion, difference) = excursion_and_difference(&lu, &blocks);
    assert!(excursion > 0.01, "the liquid moved: {excursion}");
    assert!(difference < 1e-13 * excursion, "{difference} of {excursion}");
    assert_eq!(block_stats.newton_iterations, lu_stats.newton_iterations);
    assert_eq!(block_stats.factorizations, lu_stats.factorizations);
}

/// The reference response's largest excursion from its start, and the largest
/// difference of `other` from it \[m\].
fn excursion_and_difference(reference: &[f64], other: &[f64]) -> (f64, f64) {
    let excursion = reference.iter().map(|x| (x - reference[0]).abs()).fold(0.0, f64::max);
    let difference = reference.iter().zip(other).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    eprintln!("excursion {excursion:.3e} m, largest difference {difference:.3e} m");
    (excursion, difference)
}

fn solver_of(shape: TankShape, counts: [usize; 3], friction: f64) -> LinearSolver {
    let setup = AncfSetup {
        coordinates: Coordinates::Ancf,
        shape,
        fill: 0.5,
        counts,
        params: LiquidParams::default(),
        contact: ContactParams { friction, ..ContactParams::default() },
        step: STEP,
        tolerance: NEWTON_TOLERANCE,
        reuse_jacobian: false,
        modes: 0,
        gravity: fluid::liquid::standard_gravity(),
    };
    let liquid = AncfLiquid::settled(setup, TankMotion::at_rest(), 0.0).expect("settled");
    liquid.integrator_params().linear_solver
}

/// Friction's dependence on the normal pressure is the one large unsymmetric term:
/// with it, the exact matrix (by blocks); without (frictionless contact, or a box
/// whose walls are exact), the symmetric part.
#[test]
fn fluid_fmu_factors_the_symmetric_part_only_without_friction() {
    let tank = TankShape::truck();
    assert_eq!(solver_of(tank, [2, 2, 1], 0.5), LinearSolver::BlockTridiagonal);
    assert_eq!(solver_of(tank, [2, 2, 1], 0.0), LinearSolver::SymmetricLdlt);
    let cube = TankShape::Box { length: 1.0, width: 1.0, height: 2.0 };
    assert_eq!(solver_of(cube, [2, 1, 1], 0.5), LinearSolver::SymmetricLdlt);
}
