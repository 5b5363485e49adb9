//! Analytic tangent of the internal forces of one element: K = −∂Q/∂e and D = −∂Q/∂ė.
//!
//! With the spatial shape gradients H = G F⁻¹ (rows h_i), u = vec(Hᵀ) (u\[3i+a\] =
//! h_i\[a\], so ∂J/∂e = J u), the swap Π(B)\[(a,i),(b,j)\] = B\[(b,i),(a,j)\] (the
//! transpose of each 3×3 block), and the identity
//! ∂²J/∂ē_ai∂ē_bj = J (h_i\[a\] h_j\[b\] − h_i\[b\] h_j\[a\]) = J (uuᵀ − Π(uuᵀ)),
//! the blocks differentiated, per point and dV0 = w, are
//!
//! ```text
//!   penalty, position:  K += k w [ J² uuᵀ + (J−1) J (uuᵀ − Π uuᵀ) ]        (exact: the
//!                       geometric part (J−1)k ∂²J/∂e² is the hydrostatic prestress)
//!   penalty, velocity:  D += c w J² uuᵀ
//!                       K += c w [ J u zᵀ + J̇ J (uuᵀ − Π uuᵀ) ],  z = ∂J̇/∂e = vec(J (tr L I − Lᵀ) Hᵀ)
//!   viscous:            D += 2μ J w [ ½ (HHᵀ) ⊗ I3 + ½ Π(uuᵀ) − ⅓ uuᵀ ]
//! ```
//!
//! With a projected pressure space (π_p = Σ_m φ_m(p) κ_m, see [`super::pressure`];
//! H_m = Σ w φ_m J u = ∂a_m/∂e, Z_m = Σ w φ_m z = ∂ȧ_m/∂e) the penalty blocks are
//! instead
//!
//! ```text
//!   K += Σ_p π_p w J (uuᵀ − Π uuᵀ) + Σ_m H_m (k H_m + c Z_m)ᵀ,    D += c Σ_m H_m H_mᵀ
//! ```
//!
//! The viscous stiffness ∂Q_v/∂e is neglected: it is of order μ |L| w |h|², against
//! the penalty's k w |h|² and the prestress p w |h|²; for water (μ = 1e-3 Pa·s) at the
//! strain rates of sloshing (|L| ≲ 10/s) that is below 1e-6 of the prestress alone, so
//! Newton's contraction does not notice it (the residual is exact). The test
//! `liquid_tangents` measures the neglected block by finite differences.
//!
//! Per point everything is a rank-one (or swapped rank-one) term in u, so the sums over
//! the points are one matrix product U Wᵀ (96 × n by n × 384) and one 32 × 3n product
//! for the (HHᵀ) ⊗ I3 term, with faer's kernels; nothing allocates. The Newton matrix
//! needs only w_D D + w_K K ([`TangentForm::Weighted`]): W then has the two weighted
//! column blocks (plain and swapped), and the product is half as large.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use nalgebra::{Matrix3, SMatrix};

use super::internal::{InternalCoefficients, Inverted, PointKinematics};
use super::pressure::{ProjectedPenalty, MAX_MODES};
use crate::ancf::{ElementCoordinates, ElementQuadrature, COORDINATE_COUNT, SHAPE_COUNT};

const N: usize = COORDINATE_COUNT;

/// What [`element_tangent`] returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum TangentForm {
    /// K in `stiffness` and D in `damping` (modal reduction, tests).
    #[default]
    Separate,
    /// w_D D + w_K K in `stiffness`, `damping` left zero: the element's share of the
    /// Newton matrix, formed for half the products.
    Weighted {
        /// w_D.
        damping: f64,
        /// w_K.
        stiffness: f64,
    },
}

impl TangentForm {
    /// The weights (w_K, w_D) a stiffness-like and a damping-like term are summed
    /// with, and whether they go to one matrix.
    pub fn weights(self) -> Option<(f64, f64)> {
        match self {
            TangentForm::Separate => None,
            TangentForm::Weighted { damping, stiffness } => Some((stiffness, damping)),
        }
    }
}

/// Scratch of [`element_tangent`] and its outputs, sized for a number of points.
#[derive(Clone, Debug)]
pub struct TangentScratch {
    u: Mat<f64>,
    w: Mat<f64>,
    products: Mat<f64>,
    h: Mat<f64>,
    hg: Mat<f64>,
    hh: Mat<f64>,
    /// K = −∂Q/∂e of the element (96×96), after [`element_tangent`].
    pub stiffness: Mat<f64>,
    /// D = −∂Q/∂ė of the element (96×96).
    pub damping: Mat<f64>,
    /// H_m and Z_m of a projected penalty, one column a function (module doc).
    projected_h: Mat<f64>,
    projected_z: Mat<f64>,
    /// What the next [`element_tangent`] calls return.
    pub form: TangentForm,
}

impl TangentScratch {
    /// Scratch for quadratures of up to `max_points` points.
    pub fn new(max_points: usize) -> TangentScratch {
        TangentScratch {
            u: Mat::zeros(N, max_points),
            w: Mat::zeros(4 * N, max_points),
            products: Mat::zeros(N, 4 * N),
            h: Mat::zeros(SHAPE_COUNT, 3 * max_points),
            hg: Mat::zeros(SHAPE_COUNT, 3 * max_points),
            hh: Mat::zeros(SHAPE_COUNT, SHAPE_COUNT),
            stiffness: Mat::zeros(N, N),
            damping: Mat::zeros(N, N),
            projected_h: Mat::zeros(N, MAX_MODES),
            projected_z: Mat::zeros(N, MAX_MODES),
            form: TangentForm::Separate,
        }
    }

    /// Largest point count it holds.
    pub fn max_points(&self) -> usize {
        self.u.ncols()
    }

    /// Zeroes K and D.
    pub fn clear(&mut self) {
        self.stiffness.fill(0.0);
        self.damping.fill(0.0);
    }
}

/// Adds K and D of the element's internal forces (module doc) at `e`, `e_dot` into
/// `s.stiffness` and `s.damping`, or their weighted sum into `s.stiffness` (`s.form`).
pub fn element_tangent(
    c: &InternalCoefficients,
    quadrature: &ElementQuadrature,
    e: &ElementCoordinates,
    e_dot: &ElementCoordinates,
    s: &mut TangentScratch,
) -> Result<(), Inverted> {
    let n = quadrature.points().len();
    assert!(
        n <= s.max_points(),
        "tangent scratch sized for {} points, quadrature has {n}",
        s.max_points()
    );
    let projected = ProjectedPenalty::new(c, quadrature, e, e_dot)?;
    s.projected_h.fill(0.0);
    s.projected_z.fill(0.0);
    for (p, point) in quadrature.points().iter().enumerate() {
        let k = PointKinematics::new(e, e_dot, &point.gradients).map_err(|det| (p, det))?;
        let h = point.gradients * k.inv;
        let at = projected.as_ref().map(|pp| (pp.stress(point), pp.functions(point)));
        fill_point(s, p, c, &k, &h, point.weight, at);
    }
    let blocks = if s.form.weights().is_some() { 2 } else { 4 };
    let (u, w) = (s.u.as_ref().subcols(0, n), s.w.as_ref().subrows(0, blocks * N).subcols(0, n));
    let products = s.products.as_mut().subcols_mut(0, blocks * N);
    matmul(products, Accum::Replace, u, w.transpose(), 1.0, Par::Seq);
    let prod = s.products.as_ref();
    add_plain_and_swapped(s.stiffness.as_mut(), prod.subcols(0, N), prod.subcols(N, N));
    if blocks == 4 {
        add_plain_and_swapped(s.damping.as_mut(), prod.subcols(2 * N, N), prod.subcols(3 * N, N));
    }
    if c.viscosity != 0.0 {
        let (h, hg) = (s.h.as_ref().subcols(0, 3 * n), s.hg.as_ref().subcols(0, 3 * n));
        matmul(s.hh.as_mut(), Accum::Replace, h, hg.transpose(), 1.0, Par::Seq);
        let target = if blocks == 4 { &mut s.damping } else { &mut s.stiffness };
        add_kron_identity(target.as_mut(), s.hh.as_ref());
    }
    if let Some(pp) = &projected {
        add_projected_rank_m(s, c, pp.modes());
    }
    Ok(())
}

/// K += Σ_m H_m (k H_m + c Z_m)ᵀ and D += c Σ_m H_m H_mᵀ (module doc), or their
/// weighted sum into K.
fn add_projected_rank_m(s: &mut TangentScratch, c: &InternalCoefficients, modes: usize) {
    let weights = s.form.weights();
    for m in 0..modes {
        for col in 0..N {
            let (h_col, z_col) = (s.projected_h[(col, m)], s.projected_z[(col, m)]);
            let k_col = c.bulk_penalty * h_col + c.volume_damping * z_col;
            let d_col = c.volume_damping * h_col;
            for row in 0..N {
                let h_row = s.projected_h[(row, m)];
                match weights {
                    None => {
                        s.stiffness[(row, col)] += h_row * k_col;
                        s.damping[(row, col)] += h_row * d_col;
                    }
                    Some((wk, wd)) => s.stiffness[(row, col)] += h_row * (wk * k_col + wd * d_col),
                }
            }
        }
    }
}

/// Column p of U and W, and columns 3p..3p+3 of H and γH; with a projected penalty
/// (`projected` = the point's π_p and φ(p)), its geometric part here and H_m, Z_m
/// accumulated.
#[inline]
fn fill_point(
    s: &mut TangentScratch,
    p: usize,
    c: &InternalCoefficients,
    k: &PointKinematics,
    h: &SMatrix<f64, SHAPE_COUNT, 3>,
    w: f64,
    projected: Option<(f64, nalgebra::Vector4<f64>)>,
) {
    let j = k.det;
    let l = &k.velocity_gradient;
    // z = ∂J̇/∂e as a 3×32 matrix: J (tr L I − Lᵀ) Hᵀ.
    let m = (Matrix3::identity() * l.trace() - l.transpose()) * j;
    let gamma = c.viscosity * j * w;
    let (pi, coef_u, coef_z, delta) = match projected {
        Some((pi, _)) => (pi, w * j * pi, 0.0, -2.0 / 3.0 * gamma),
        None => {
            let pi = k.penalty_stress(c);
            let coef_u = w * j * (c.volumetric_slope(j) * j + pi);
            (pi, coef_u, c.volume_damping * w * j, c.volume_damping * w * j * j - 2.0 / 3.0 * gamma)
        }
    };
    let beta = -pi * w * j;
    let weights = s.form.weights();
    let viscous = weights.map_or(gamma, |(_, wd)| wd * gamma);
    for i in 0..SHAPE_COUNT {
        let hi = h.fixed_view::<1, 3>(i, 0).transpose();
        let zi = m * hi;
        for a in 0..3 {
            let row = 3 * i + a;
            let ui = hi[a];
            s.u[(row, p)] = ui;
            let k_plain = coef_u * ui + coef_z * zi[a];
            match weights {
                None => {
                    s.w[(row, p)] = k_plain;
                    s.w[(N + row, p)] = beta * ui;
                    s.w[(2 * N + row, p)] = delta * ui;
                    s.w[(3 * N + row, p)] = gamma * ui;
                }
                Some((wk, wd)) => {
                    s.w[(row, p)] = wk * k_plain + wd * delta * ui;
                    s.w[(N + row, p)] = (wk * beta + wd * gamma) * ui;
                }
            }
            s.h[(i, 3 * p + a)] = ui;
            s.hg[(i, 3 * p + a)] = viscous * ui;
            if let Some((_, phi)) = &projected {
                for (m, f) in phi.iter().enumerate().filter(|(_, f)| **f != 0.0) {
                    s.projected_h[(row, m)] += w * f * j * ui;
                    s.projected_z[(row, m)] += w * f * zi[a];
                }
            }
        }
    }
}

/// out += A + Π(B): Π transposes each 3×3 block (i, j). By column slices (the scratch
/// has unit row stride), so that the plain part vectorizes and the swap is a 3 × 3
/// transpose per block; indexed entry by entry it was 5 % of the lane change's run.
fn add_plain_and_swapped(mut out: MatMut<'_, f64>, a: MatRef<'_, f64>, b: MatRef<'_, f64>) {
    for j in 0..SHAPE_COUNT {
        let swapped: [&[f64]; 3] = std::array::from_fn(|k| col_slice(b, 3 * j + k));
        for bb in 0..3 {
            let col = 3 * j + bb;
            let plain = col_slice(a, col);
            let target = col_slice_mut(out.as_mut(), col);
            for (o, x) in target.iter_mut().zip(plain) {
                *o += x;
            }
            for i in 0..SHAPE_COUNT {
                for (aa, src) in swapped.iter().enumerate() {
                    target[3 * i + aa] += src[3 * i + bb];
                }
            }
        }
    }
}

/// Column `c` of a matrix with unit row stride, as a slice.
fn col_slice(m: MatRef<'_, f64>, c: usize) -> &[f64] {
    m.col(c).try_as_col_major().expect("unit row stride").as_slice()
}

/// Column `c` of a matrix with unit row stride, as a mutable slice.
fn col_slice_mut(m: MatMut<'_, f64>, c: usize) -> &mut [f64] {
    m.col_mut(c).try_as_col_major_mut().expect("unit row stride").as_slice_mut()
}

/// out += C ⊗ I3 for the scalar 32×32 matrix C.
fn add_kron_identity(mut out: MatMut<'_, f64>, c: MatRef<'_, f64>) {
    for j in 0..SHAPE_COUNT {
        for i in 0..SHAPE_COUNT {
            for a in 0..3 {
                out[(3 * i + a, 3 * j + a)] += c[(i, j)];
            }
        }
    }
}
