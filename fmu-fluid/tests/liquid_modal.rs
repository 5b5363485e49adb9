//! The modal reduction of the liquid (`fluid::liquid::modal`): its tangent, the
//! spectrum it keeps, and its response against the full body's as the modes grow.

mod liquid_common;

use std::sync::Arc;

use dynamics::{check_tangent, Block, GeneralizedAlpha, Params, State, System};
use fluid::ancf_fidelity::Coordinates;
use fluid::ancf_fidelity::FFR_PENALTIES;
use fluid::liquid::WallConditions;
use fluid::liquid::{
    LiquidBody, LiquidParams, ModalBasis, ModalLiquid, TankMotion, STANDARD_GRAVITY,
};
use liquid_common::{at_rest, box_body, box_body_ffr, hydrostatic, tumbling, Lcg};
use nalgebra::Vector3;

/// The box at depth 0.5 m, settled, with its first `modes` modes (and the full body
/// and its settled state).
fn reduced(counts: [usize; 3], modes: usize) -> (ModalLiquid, LiquidBody, Vec<f64>) {
    reduced_with(counts, modes, LiquidParams::default())
}

fn reduced_with(
    counts: [usize; 3],
    modes: usize,
    params: LiquidParams,
) -> (ModalLiquid, LiquidBody, Vec<f64>) {
    let mut body = box_body(0.5, counts, params);
    let (q, _) = hydrostatic(&mut body);
    let basis = Arc::new(ModalBasis::new(&mut body, &q, modes).unwrap());
    (ModalLiquid::new(body.clone(), basis).unwrap(), body, q)
}

/// Φᵀ M Φ, Φᵀ D Φ, Φᵀ K Φ (element projections and the nine inertia projections)
/// against central differences of the reduced residual, in a tumbling tank.
#[test]
fn modal_tangent_matches_differences() {
    // Inviscid: the viscous stiffness is the one block the full tangent neglects.
    let params = LiquidParams { viscosity: 0.0, ..LiquidParams::default() };
    let (mut modal, _, _) = reduced_with([2, 2, 1], 24, params);
    modal.body_mut().set_motion(tumbling());
    let mut rng = Lcg(3);
    let eta = rng.vector(24, 1e-4);
    let mut state = State::for_system(&modal, 0.0, &eta, &rng.vector(24, 0.01)).unwrap();
    state.vdot.copy_from_slice(&rng.vector(24, 0.1));
    // Measured 4.9e-10: the reduced system is linear in η, so only rounding is left.
    let report = check_tangent(&mut modal, &state, 1e-8).expect("tangent check");
    eprintln!("modal check_tangent: {report:?}");
}

/// The basis is M-orthonormal and diagonalizes K at the rest state: Φᵀ M Φ = I and
/// Φᵀ K Φ = diag(ω²), and its sloshing mode is the full body's.
#[test]
fn modes_are_orthonormal_and_carry_the_full_spectrum() {
    let (modal, mut body, q) = reduced([4, 1, 2], 40);
    let m = modal.n_q();
    let zero = vec![0.0; q.len()];
    let mats = body.matrices(&at_rest(&q, &zero)).unwrap();
    let phi = &modal.basis().shapes;
    let mass = phi.transpose() * mats.dense(Block::Mass) * phi;
    let stiffness = phi.transpose() * mats.dense(Block::Stiffness) * phi;
    let eig = &modal.basis().eigenvalues;
    let identity = nalgebra::DMatrix::<f64>::identity(m, m);
    let mass_err = (&mass - &identity).amax();
    let diag = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(eig));
    let k_err = (&stiffness - diag).amax() / eig.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    eprintln!("Φᵀ M Φ − I: {mass_err:.1e}; Φᵀ K Φ − diag(ω²): {k_err:.1e}");
    assert!(mass_err < 1e-13 && k_err < 1e-12, "{mass_err:e} {k_err:e}"); // 2.4e-15, 4.7e-14
                                                                          // The first sloshing mode of the box (liquid_sloshing_frequency: ω = 5.3031 rad/s
                                                                          // on this mesh) is among the 40.
    let theory =
        (STANDARD_GRAVITY * std::f64::consts::PI * (std::f64::consts::PI * 0.5).tanh()).sqrt();
    let nearest = eig.iter().map(|l| l.max(0.0).sqrt()).fold(f64::INFINITY, |best, w| {
        if (w - theory).abs() < (best - theory).abs() {
            w
        } else {
            best
        }
    });
    assert!((nearest / theory - 1.0).abs() < 3e-3, "nearest ω {nearest} against {theory}");
}

/// The box shaken sideways (2 mm at 8 rad/s, from rest): the linear modal liquid's
/// centre of mass approaches the full nonlinear one's as the modes grow, down to the
/// linearization's error. Reached: 6.2e-3 of the peak with 10 modes, 8.0e-4 with 40,
/// 7.9e-4 with all 186 modes above the near-zero ones.
#[test]
fn response_converges_to_the_full_body_as_modes_grow() {
    let counts = [4, 1, 2];
    let (_, mut full, q) = reduced(counts, 1);
    let reference = shake(&mut full, &q);
    for (modes, bound) in [(10, 6.3e-3), (40, 8.0e-4), (186, 8.0e-4)] {
        let (mut modal, _, _) = reduced(counts, modes);
        let response = shake(&mut modal, &vec![0.0; modes]);
        assert_follows(&format!("{modes} modes"), &reference, &response, bound);
    }
}

/// The largest |response − reference| below `bound` times the reference's peak.
fn assert_follows(label: &str, reference: &[f64], response: &[f64], bound: f64) {
    let peak = reference.iter().fold(0.0_f64, |a, c| a.max(c.abs()));
    let err = reference.iter().zip(response).fold(0.0_f64, |a, (r, m)| a.max((r - m).abs()));
    eprintln!("{label}: centre-of-mass error {:.2e} of its peak {peak:.2e} m", err / peak);
    assert!(err / peak < bound, "{label}: {:e}", err / peak);
}

/// The same in ANCF/FFR coordinates (fluid.fmu's ancf-ffr element: one pressure an
/// element and the node-rotation and hourglass penalties, walls held exactly): the
/// modes are taken in those coordinates and the frame loads and element tangents seen
/// through B. Reached: 8.9e-4 of the peak with 10 modes, 6.6e-4 with 40 (the peak,
/// 4.0 mm, nine times the earlier element's, stiffened by its irrotationality penalty).
#[test]
fn ffr_modal_response_converges_to_the_full_ffr_body() {
    let params = Coordinates::AncfFfr.liquid_params(LiquidParams::default(), FFR_PENALTIES);
    let mut full = box_body_ffr(0.5, [4, 1, 2], params, WallConditions::Exact);
    let (q, _) = hydrostatic(&mut full);
    // The reduced liquids first: they are taken under the body's motion at rest, which
    // the shaking changes.
    let reduced: Vec<ModalLiquid> = [10, 40]
        .into_iter()
        .map(|modes| {
            let basis = Arc::new(ModalBasis::new(&mut full, &q, modes).unwrap());
            ModalLiquid::new(full.clone(), basis).unwrap()
        })
        .collect();
    let reference = shake(&mut full, &q);
    for (mut modal, bound) in reduced.into_iter().zip([8.9e-4, 6.6e-4]) {
        let modes = modal.n_q();
        let response = shake(&mut modal, &vec![0.0; modes]);
        assert_follows(&format!("ANCF/FFR, {modes} modes"), &reference, &response, bound);
    }
}

/// Amplitude of the shaking \[m\].
const AMPLITUDE: f64 = 2e-3;

/// Lateral centre of mass every 20 ms over 1.5 s of the shaking, from rest at `q0`.
fn shake(sys: &mut impl Shaken, q0: &[f64]) -> Vec<f64> {
    let params = Params { h: 5e-3, h_min: 5e-3 / 64.0, rho_inf: 0.8, ..Params::default() };
    let v0 = vec![0.0; q0.len()];
    let mut state = State::for_system(&*sys, 0.0, q0, &v0).unwrap();
    let mut integrator = GeneralizedAlpha::new(&*sys, params).unwrap();
    integrator.initialize(sys, &mut state).unwrap();
    let mut out = Vec::new();
    for k in 1..=75 {
        let t = 0.02 * k as f64;
        for s in 1..=4 {
            let tau = t - 0.02 + 0.005 * s as f64;
            let a = -AMPLITUDE * 64.0 * (8.0 * tau).sin();
            sys.set_motion(TankMotion { a: Vector3::new(a, 0.0, 0.0), ..TankMotion::at_rest() });
            integrator.integrate_to(sys, &mut state, tau).unwrap();
        }
        out.push(sys.centre_of_mass_x(&state));
    }
    out
}

/// What [`shake`] needs of the full and the reduced liquid.
trait Shaken: System {
    fn set_motion(&mut self, motion: TankMotion);
    fn centre_of_mass_x(&self, state: &State) -> f64;
}

impl Shaken for LiquidBody {
    fn set_motion(&mut self, motion: TankMotion) {
        LiquidBody::set_motion(self, motion);
    }
    fn centre_of_mass_x(&self, state: &State) -> f64 {
        self.observe(&state.q, &state.v).unwrap().centre_of_mass.x
    }
}

impl Shaken for ModalLiquid {
    fn set_motion(&mut self, motion: TankMotion) {
        self.body_mut().set_motion(motion);
    }
    fn centre_of_mass_x(&self, state: &State) -> f64 {
        self.observe(&state.q, &state.v).unwrap().centre_of_mass.x
    }
}
