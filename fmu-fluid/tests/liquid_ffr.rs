//! The ANCF/FFR coordinates (thesis Sec. 4.2.2, `fluid::liquid::ffr`): the map's rigid
//! modes, the projected tangent against differences, the mean-dilatation penalty's
//! tangent, and hydrostatics in the box and in the truck tank.

mod liquid_common;

use dynamics::{Block, Point};
use fluid::ancf_fidelity::Coordinates;
use fluid::liquid::{
    settle, Dofs, FfrBasis, LiquidBody, LiquidParams, PressureSpace, SettleParams, TankMesh,
    WallConditions, STANDARD_GRAVITY,
};
use liquid_common::{
    at_rest, box_body, box_body_ffr, contact_body, fd_jacobian, hydrostatic, relative_error,
    tumbling, Lcg, Wrt,
};
use nalgebra::Vector3;

/// The differences' step and the blocks' tolerance of `liquid_tangents` (measured there
/// ≈ 1e-9..1e-8; a wrong term is O(1e-2..1)).
const FD_STEP: f64 = 1e-6;
const TOL: f64 = 1e-6;

/// Max relative error of M, D, K of `body` at a perturbed moving state.
fn tangent_errors(body: &mut LiquidBody, scale: f64) -> [f64; 3] {
    let n = body.free_count();
    let mut rng = Lcg(11);
    let q: Vec<f64> =
        body.reference_coordinates().iter().zip(rng.vector(n, scale)).map(|(x, d)| x + d).collect();
    let (v, a) = (rng.vector(n, 0.2), rng.vector(n, 1.0));
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let mats = body.matrices(&x).expect("matrices");
    [(Block::Mass, Wrt::Vdot), (Block::Damping, Wrt::V), (Block::Stiffness, Wrt::Q)].map(
        |(block, wrt)| {
            let fd = fd_jacobian(body, &q, &v, &a, wrt, FD_STEP);
            relative_error(&mats.dense(block), &fd)
        },
    )
}

/// Viscosity off: its stiffness is the one block the analytic tangent neglects.
fn inviscid(pressure: PressureSpace) -> LiquidParams {
    LiquidParams { viscosity: 0.0, pressure, ..LiquidParams::default() }
}

/// Bᵀ M B, Bᵀ D B, Bᵀ K B of the box with exact walls, in a tumbling tank, at a
/// perturbed state (2 mm in u, 2 mrad in θ).
#[test]
fn ffr_box_tangent_matches_differences() {
    for pressure in [PressureSpace::Pointwise, PressureSpace::Constant, PressureSpace::Linear] {
        let mut body = box_body_ffr(0.5, [2, 2, 1], inviscid(pressure), WallConditions::Exact);
        body.set_motion(tumbling());
        let errors = tangent_errors(&mut body, 2e-3);
        eprintln!("ANCF/FFR box, pressure {pressure:?}: M, D, K errors {errors:?}");
        assert!(errors.iter().all(|e| *e < TOL), "{errors:?}");
    }
}

/// The projected penalties' tangents in ANCF coordinates (the Σ H_m (kH_m + cZ_m)ᵀ
/// and c Σ H_m H_mᵀ terms and the projected prestress), on a curved element too.
#[test]
fn projected_penalty_tangent_matches_differences() {
    for pressure in [PressureSpace::Constant, PressureSpace::Linear] {
        let mut body = box_body(0.5, [2, 2, 1], inviscid(pressure));
        body.set_motion(tumbling());
        let errors = tangent_errors(&mut body, 2e-3);
        eprintln!("ANCF box, pressure {pressure:?}: M, D, K errors {errors:?}");
        assert!(errors.iter().all(|e| *e < TOL), "{errors:?}");
    }
}

/// The truck tank held by contact in ANCF/FFR coordinates (the curved reference
/// gradients in B, the contact's tangent seen through B).
fn truck_ffr(counts: [usize; 3]) -> LiquidBody {
    let mesh = TankMesh::new(fluid::tank::TankShape::truck(), 0.5, counts).unwrap();
    contact_body(mesh, LiquidParams::default(), Coordinates::AncfFfr)
}

#[test]
fn ffr_truck_tank_tangent_with_contact_matches_differences() {
    let mut body = truck_ffr([2, 2, 1]);
    body.set_motion(tumbling());
    // Pressed 5 mm into the wall on average, so that contact is active.
    let n = body.free_count();
    let mut body_q = body.reference_coordinates();
    for (i, x) in body_q.iter_mut().enumerate() {
        if i % 6 == 2 {
            *x -= 5e-3;
        }
    }
    let mut rng = Lcg(5);
    let q: Vec<f64> = body_q.iter().zip(rng.vector(n, 1e-3)).map(|(x, d)| x + d).collect();
    let (v, a) = (rng.vector(n, 0.2), rng.vector(n, 1.0));
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let active = body.contact_summary(&q).unwrap();
    assert!(active.max_penetration > 1e-3, "no contact: {active:?}");
    let mats = body.matrices(&x).unwrap();
    for (block, wrt, tol) in [
        (Block::Mass, Wrt::Vdot, TOL),
        (Block::Damping, Wrt::V, TOL),
        (Block::Stiffness, Wrt::Q, TOL),
    ] {
        let fd = fd_jacobian(&mut body, &q, &v, &a, wrt, FD_STEP);
        let err = relative_error(&mats.dense(block), &fd);
        eprintln!("ANCF/FFR truck tank with contact, {block:?}: {err:.1e}");
        assert!(err < tol, "{block:?}: {err:e}");
    }
}

/// u = δ + θ × r_o with one θ at every node moves the reference configuration
/// rigidly (thesis: "a proper set of rigid body modes at the velocity level"): every
/// position by δ + θ × r and every gradient by θ × J_o. On the curved truck mesh.
#[test]
fn ffr_basis_holds_the_rigid_motions() {
    let mesh = TankMesh::truck().build().unwrap();
    let basis = FfrBasis::new(&mesh, &[], WallConditions::Exact, 0.0).unwrap();
    let (delta, theta) = (Vector3::new(0.3, -0.2, 0.1), Vector3::new(-0.4, 0.5, 0.7));
    let e_o = mesh.reference();
    let q: Vec<f64> = (0..mesh.node_count())
        .flat_map(|n| {
            let u = delta + theta.cross(&mesh.node_position(n));
            [u.x, u.y, u.z, theta.x, theta.y, theta.z]
        })
        .collect();
    let mut d = vec![0.0; e_o.len()];
    basis.expand_rate(&q, &mut d);
    let mut worst: f64 = 0.0;
    for i in 0..e_o.len() / 3 {
        let at = |v: &[f64]| Vector3::from_column_slice(&v[3 * i..3 * i + 3]);
        let rigid = theta.cross(&at(e_o)) + if i % 4 == 0 { delta } else { Vector3::zeros() };
        worst = worst.max((at(&d) - rigid).norm());
    }
    assert!(worst < 1e-15, "{worst:e}");
    // Internal forces of a small rigid turn are second order in it (objectivity): the
    // residual (no gravity) falls by 4 when the turn halves.
    let mut body = LiquidBody::ffr(mesh.clone(), basis, LiquidParams::default(), None).unwrap();
    body.set_gravity(Vector3::zeros());
    let zero = vec![0.0; q.len()];
    let norm_at = |body: &mut LiquidBody, s: f64| {
        let qs: Vec<f64> = q.iter().map(|x| s * x).collect();
        let mut r = vec![0.0; qs.len()];
        dynamics::System::residual(body, 0.0, &at_rest(&qs, &zero), &mut r).unwrap();
        r.iter().map(|x| x * x).sum::<f64>().sqrt()
    };
    let (big, small) = (norm_at(&mut body, 1e-3), norm_at(&mut body, 5e-4));
    eprintln!("rigid turn residual {big:.3e} → {small:.3e} (ratio {:.3})", big / small);
    assert!((big / small - 4.0).abs() < 1e-3, "ratio {}", big / small);
}

/// Checks the settled `body` at `q`: the wrench is the weight (to 1e-9), its torque
/// that of the weight at the centre of mass (relative to W `lever`), and the volume
/// error within `volume_bound`.
fn assert_carries_the_weight(body: &mut LiquidBody, q: &[f64], lever: f64, volume_bound: f64) {
    let zero = vec![0.0; q.len()];
    let w = body.wrench(&at_rest(q, &zero)).unwrap().world;
    let obs = body.observe(q, &zero).unwrap();
    let weight = body.mass().total() * STANDARD_GRAVITY;
    let force_err = (w.force - Vector3::new(0.0, 0.0, -weight)).norm() / weight;
    let torque_err = (w.torque - obs.centre_of_mass.cross(&w.force)).norm() / (weight * lever);
    eprintln!(
        "{} coordinates: force {force_err:.1e}, torque {torque_err:.1e}, volume {:.2e}, min det \
         J {:.5}",
        q.len(),
        obs.volume_error,
        obs.min_det
    );
    assert!(force_err < 1e-9 && torque_err < 1e-9, "{force_err:e} {torque_err:e}");
    assert!(obs.volume_error.abs() < volume_bound, "{}", obs.volume_error);
}

/// Hydrostatics of the box with exact walls: the wall reactions of the held ANCF/FFR
/// coordinates add up to the weight through the centre of mass, and the volume keeps
/// to the penalty's −p̄/k (reached: 2.2e-12, 9.0e-13, −2.0e-5).
#[test]
fn ffr_box_at_rest_carries_the_weight() {
    let mut body = box_body_ffr(0.5, [4, 1, 2], LiquidParams::default(), WallConditions::Exact);
    let (q, _) = hydrostatic(&mut body);
    assert_carries_the_weight(&mut body, &q, 0.5, 3e-5);
}

/// The truck tank (thesis mesh counts 6 × 4 × 2) held by contact alone (reached:
/// 7.4e-14, 1.3e-13, −3.1e-5).
#[test]
fn ffr_truck_tank_at_rest_carries_the_weight() {
    let mut body = truck_ffr([6, 4, 2]);
    let mut q = body.reference_coordinates();
    let p = SettleParams { initial_shift: 1e4, ..SettleParams::default() };
    settle(&mut body, &mut q, &p).expect("settles");
    assert_carries_the_weight(&mut body, &q, 0.83, 4e-5);
}

/// The ANCF and ANCF/FFR bodies of one mesh share M_s: a unit translation carries the
/// whole mass in both (m = ιᵀ M ι).
#[test]
fn ffr_mass_sees_the_whole_liquid_in_a_translation() {
    let mesh = TankMesh::new(fluid::tank::TankShape::truck(), 0.5, [2, 2, 1]).unwrap();
    let built = mesh.build().unwrap();
    let n_e = built.coordinate_count();
    let ancf = LiquidBody::new(
        built.clone(),
        Dofs::from_mask(&vec![false; n_e]),
        inviscid(PressureSpace::Pointwise),
    )
    .unwrap();
    let basis = FfrBasis::new(&built, &[], WallConditions::Exact, 0.0).unwrap();
    let mut body = LiquidBody::ffr(built, basis, inviscid(PressureSpace::Pointwise), None).unwrap();
    let q = body.reference_coordinates();
    let zero = vec![0.0; q.len()];
    let m = body.matrices(&at_rest(&q, &zero)).unwrap().dense(Block::Mass);
    let iota = nalgebra::DVector::from_fn(q.len(), |i, _| if i % 6 == 0 { 1.0 } else { 0.0 });
    let mass = (iota.transpose() * &m * &iota)[(0, 0)];
    let err = mass / ancf.mass().total() - 1.0;
    assert!(err.abs() < 1e-13, "{err:e}");
}
