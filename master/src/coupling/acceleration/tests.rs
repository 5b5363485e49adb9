//! Each accelerator on linear fixed points `x = A x + b` whose spectral radius exceeds one,
//! so the plain iteration diverges. A = Q diag(λ) Qᵀ with a fixed orthogonal Q; the
//! solution is x* = (I - A)⁻¹ b. Iteration counts are evaluations of the map until
//! |r| <= 1e-10 (|H| + 1).

use nalgebra::{DMatrix, DVector};

use super::*;
use crate::coupling::{iterate, RelativeMeasure};

struct Linear {
    a: DMatrix<f64>,
    b: DVector<f64>,
    evaluations: usize,
}

impl Linear {
    /// A = Q diag(eig) Qᵀ, b = (1, 2, ..., n).
    fn new(eig: &[f64]) -> Linear {
        let n = eig.len();
        // A fixed, well-mixed matrix (an LCG), orthogonalized.
        let mut s: u64 = 12345;
        let m = DMatrix::from_fn(n, n, |_, _| {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        });
        let q = m.qr().q();
        let a = &q * DMatrix::from_diagonal(&DVector::from_row_slice(eig)) * q.transpose();
        let b = DVector::from_fn(n, |i, _| (i + 1) as f64);
        Linear { a, b, evaluations: 0 }
    }

    fn solution(&self) -> DVector<f64> {
        let n = self.b.len();
        (DMatrix::identity(n, n) - &self.a).lu().solve(&self.b).unwrap()
    }
}

impl FixedPointMap for Linear {
    fn evaluate(&mut self, x: &[f64]) -> Result<Vec<f64>, MapError> {
        self.evaluations += 1;
        Ok((&self.a * DVector::from_row_slice(x) + &self.b).as_slice().to_vec())
    }

    fn directional_jacobian(&mut self) -> Option<Result<DMatrix<f64>, MapError>> {
        Some(Ok(self.a.clone()))
    }
}

const TOL: f64 = 1e-10;

/// Runs one window from x = 0; returns (iterations, error against x*).
fn solve(acc: &mut dyn Acceleration, map: &mut Linear, max: usize) -> (usize, f64, bool) {
    let n = map.b.len();
    acc.initialize(&vec![1.0; n]);
    run_window(acc, map, max)
}

fn run_window(acc: &mut dyn Acceleration, map: &mut Linear, max: usize) -> (usize, f64, bool) {
    let n = map.b.len();
    let measure = RelativeMeasure::uniform(TOL, n);
    let it = iterate(acc, map, &measure, vec![0.0; n], max).unwrap();
    let err = (DVector::from_row_slice(&it.x) - map.solution()).amax();
    (it.iterations, err, it.converged)
}

/// Spectral radius 4 with all eigenvalues below one (as for added mass: a negative
/// iteration factor of large magnitude, and smaller modes of either sign).
const NEGATIVE: [f64; 6] = [-4.0, -2.5, -1.0, -0.3, 0.2, 0.6];
/// Eigenvalues on both sides of one: no single relaxation factor converges.
const MIXED: [f64; 6] = [-3.0, 1.8, 0.5, -0.7, 2.5, 0.1];

#[test]
fn plain_iteration_diverges() {
    let mut map = Linear::new(&NEGATIVE);
    let (k, err, converged) = solve(&mut ConstantRelaxation::default(), &mut map, 30);
    assert!(!converged && k == 30 && err > 1e10, "err {err:e}");
}

#[test]
fn aitken_is_exact_in_one_dimension() {
    let mut map = Linear::new(&[-10.0]);
    let (k, err, converged) = solve(&mut Aitken::new(AitkenParams::default()), &mut map, 10);
    // x0, relaxed x1, then the secant is exact: the third evaluation confirms.
    assert!(converged && k == 3 && err < 1e-12, "{k} iterations, err {err:e}");
}

#[test]
fn aitken_converges_with_negative_spectrum() {
    let mut map = Linear::new(&NEGATIVE);
    let (k, err, converged) = solve(&mut Aitken::new(AitkenParams::default()), &mut map, 200);
    // Measured: 45 iterations (a scalar relaxation sees one mode at a time).
    assert!(converged && k <= 60 && err < 1e-8, "{k} iterations, err {err:e}");
}

fn iqn(max_columns: Option<usize>, filter: f64) -> IqnIls {
    IqnIls::new(IqnIlsParams { max_columns, filter, ..IqnIlsParams::default() })
}

#[test]
fn iqn_ils_with_all_columns_converges_in_n_plus_two() {
    for eig in [&NEGATIVE, &MIXED] {
        let mut map = Linear::new(eig);
        let n = eig.len();
        let (k, err, converged) = solve(&mut iqn(Some(n), 1e-12), &mut map, 50);
        // x0; a relaxed step; then n quasi-Newton steps at most (GMRES), and the check.
        assert!(converged && k <= n + 2 && err < 1e-8, "{eig:?}: {k} iterations, err {err:e}");
    }
}

#[test]
fn iqn_ils_with_the_default_cap_keeps_its_window_columns() {
    for eig in [&NEGATIVE, &MIXED] {
        let mut map = Linear::new(eig);
        let (k, err, converged) = solve(&mut iqn(None, 1e-2), &mut map, 200);
        // Measured: 8 and 9 (the 1e-2 filter drops one near-dependent column of MIXED).
        assert!(converged && k <= 6 + 3 && err < 1e-8, "{k} iterations, err {err:e}");
    }
}

#[test]
fn iqn_ils_reuses_past_windows() {
    let mut map = Linear::new(&MIXED);
    let mut acc = iqn(Some(6), 1e-12);
    acc.initialize(&[1.0; 6]);
    let first = run_window(&mut acc, &mut map, 50).0;
    map.b *= 1.5; // the next time window: same Jacobian, new data
    let (second, err, converged) = run_window(&mut acc, &mut map, 50);
    assert!(converged && err < 1e-8);
    // The reused columns span what the first window learned: two iterations.
    assert!(second <= 2 && second < first, "first {first}, second {second}");
}

#[test]
fn iqn_ils_filters_dependent_columns() {
    // Two windows of the same problem: the second window's columns repeat the first's.
    let mut map = Linear::new(&MIXED);
    let mut acc = iqn(Some(6), 1e-2);
    acc.initialize(&[1.0; 6]);
    for _ in 0..3 {
        let (_, err, converged) = run_window(&mut acc, &mut map, 50);
        assert!(converged && err < 1e-8);
        map.b *= -1.0;
    }
    assert!(acc.stats().filtered_columns > 0, "{:?}", acc.stats());
}

#[test]
fn newton_with_the_exact_jacobian_takes_one_step() {
    for eig in [&NEGATIVE, &MIXED] {
        let mut map = Linear::new(eig);
        let (k, err, converged) = solve(&mut Newton::new(NewtonParams::default()), &mut map, 10);
        assert!(converged && k == 2 && err < 1e-10, "{k} iterations, err {err:e}");
    }
}

#[test]
fn newton_by_finite_differences_and_its_reuse() {
    let params = NewtonParams { jacobian: JacobianSource::FiniteDifference, ..Default::default() };
    let mut acc = Newton::new(params);
    let mut map = Linear::new(&MIXED);
    acc.initialize(&[1.0; 6]);
    for window in 0..3 {
        map.evaluations = 0;
        let (k, err, converged) = run_window(&mut acc, &mut map, 10);
        // Measured: 3 (the difference quotients are good to ~1e-10, so a second step
        // is needed for the 1e-10 tolerance).
        assert!(converged && k <= 3 && err < 1e-9, "window {window}: {k}, err {err:e}");
        // n extra evaluations for the Jacobian in the first window only.
        let extra = if window == 0 { 6 } else { 0 };
        assert_eq!(map.evaluations, k + extra, "window {window}");
        map.b *= 2.0;
    }
    assert_eq!(acc.stats().jacobians, 1);
}

#[test]
fn newton_rebuilds_a_jacobian_that_stopped_converging() {
    let mut acc = Newton::new(NewtonParams::default());
    let mut map = Linear::new(&MIXED);
    acc.initialize(&[1.0; 6]);
    run_window(&mut acc, &mut map, 10);
    map.a *= -1.0; // the problem changed under the reused Jacobian
    let (k, err, converged) = run_window(&mut acc, &mut map, 20);
    assert!(converged && err < 1e-8, "{k} iterations, err {err:e}");
    assert_eq!(acc.stats().jacobians, 2);
}

/// The map of a stiff vehicle over a macro step is not its instantaneous feedthrough:
/// here the "directional" Jacobian is a third of the true one. Newton rebuilds it
/// every iteration and contracts slowly; after three such fresh Jacobians in a row it
/// switches to finite differences, then converges in a few iterations.
#[test]
fn newton_falls_back_to_differences_when_directional_jacobians_do_not_converge() {
    struct Feedthrough(Linear);
    impl FixedPointMap for Feedthrough {
        fn evaluate(&mut self, x: &[f64]) -> Result<Vec<f64>, MapError> {
            self.0.evaluate(x)
        }
        fn directional_jacobian(&mut self) -> Option<Result<DMatrix<f64>, MapError>> {
            Some(Ok(&self.0.a / 3.0))
        }
    }
    let mut acc = Newton::new(NewtonParams::default());
    let mut map = Feedthrough(Linear::new(&NEGATIVE));
    let n = NEGATIVE.len();
    acc.initialize(&vec![1.0; n]);
    let measure = RelativeMeasure::uniform(TOL, n);
    let it = iterate(&mut acc, &mut map, &measure, vec![0.0; n], 60).unwrap();
    let err = (DVector::from_row_slice(&it.x) - map.0.solution()).amax();
    assert!(it.converged && err < 1e-8, "{} iterations, err {err:e}", it.iterations);
    assert!(acc.stats().directional_fallback);
    // A second window converges at once on the finite-difference Jacobian.
    let again = iterate(&mut acc, &mut map, &measure, vec![0.0; n], 60).unwrap();
    assert!(again.converged && again.iterations <= 3, "{} iterations", again.iterations);
}

/// A correct directional Jacobian is kept: no fallback.
#[test]
fn newton_keeps_exact_directional_jacobians() {
    let mut acc = Newton::new(NewtonParams::default());
    let mut map = Linear::new(&NEGATIVE);
    let (_, err, converged) = solve(&mut acc, &mut map, 20);
    assert!(converged && err < 1e-8);
    assert!(!acc.stats().directional_fallback);
}
