//! An element's quadrature points packed [`LANES`] at a time, as a structure of
//! arrays, so that the per-point loops of the residual run over points in SIMD lanes.
//!
//! At a point, F = ē G costs 288 multiply-adds of 3-vectors by the 32×3 matrix G; done
//! point by point the compiler vectorizes none of it. Packed, ē G for a chunk of
//! points is 288 multiply-adds of whole lane arrays, and so is the force's
//! Σ_p T_p G_pᵀ; the 3×3 algebra between (cofactor, det, L, stress) runs lane-wise too.
//! No crate packs an FE quadrature this way, hence the few loops here: plain arrays
//! whose fixed-length inner loops LLVM turns into vector instructions (SSE2 on any
//! x86-64, AVX2 in the clones `multiversion` builds for the hot callers). They add in
//! the same order on every target and never fuse a multiply-add, so the results are
//! the same to the bit on every CPU.

use super::geometry::ElementCoordinates;
use super::shape::{ShapeGradients, SHAPE_COUNT};

/// Points a chunk holds: two AVX2 registers of f64.
pub const LANES: usize = 8;

/// One value at each point of a chunk.
pub type Lanes = [f64; LANES];

/// A 3×3 matrix at each point of a chunk, `m[row][col][lane]`.
pub type LaneMatrix3 = [[Lanes; 3]; 3];

/// Up to [`LANES`] points of one element: their shape gradients G = ∂s/∂X and
/// weights dV0. Lanes past `count` repeat the last point with weight 0, so they stay
/// finite and add nothing.
#[derive(Clone, Debug, PartialEq)]
pub struct PointChunk {
    /// `gradients[k][alpha][lane]` = ∂s_k/∂X_alpha at the lane's point.
    gradients: [[Lanes; 3]; SHAPE_COUNT],
    /// dV0 \[m³\], 0 in the padding lanes.
    weights: Lanes,
    /// Index of the chunk's first point in the quadrature.
    first: usize,
    /// Points in use (1..=LANES).
    count: usize,
}

impl PointChunk {
    /// Packs the points of `gradients` and `weights` (equal lengths, 1..=LANES),
    /// the first of which is point `first` of its quadrature.
    pub(crate) fn new(first: usize, gradients: &[&ShapeGradients], weights: &[f64]) -> PointChunk {
        let count = gradients.len();
        assert!(
            (1..=LANES).contains(&count) && weights.len() == count,
            "a chunk holds 1 to {LANES} points with one weight each"
        );
        let mut chunk = PointChunk {
            gradients: [[[0.0; LANES]; 3]; SHAPE_COUNT],
            weights: [0.0; LANES],
            first,
            count,
        };
        for lane in 0..LANES {
            let point = lane.min(count - 1);
            for (k, row) in chunk.gradients.iter_mut().enumerate() {
                for (alpha, values) in row.iter_mut().enumerate() {
                    values[lane] = gradients[point][(k, alpha)];
                }
            }
            if lane < count {
                chunk.weights[lane] = weights[lane];
            }
        }
        chunk
    }

    /// Index in the quadrature of the chunk's first point.
    pub fn first(&self) -> usize {
        self.first
    }

    /// Points in use; lanes from here on are padding.
    pub fn count(&self) -> usize {
        self.count
    }

    /// dV0 at each lane \[m³\] (0 in the padding).
    pub fn weights(&self) -> &Lanes {
        &self.weights
    }

    /// ē G at each point: F for the coordinates e, Ḟ for their rates.
    #[inline(always)]
    pub fn gradient_of(&self, e: &ElementCoordinates) -> LaneMatrix3 {
        let mut f = [[[0.0; LANES]; 3]; 3];
        // Row by row, so that a row's 24 accumulators stay in registers.
        for (r, f_row) in f.iter_mut().enumerate() {
            for (k, g) in self.gradients.iter().enumerate() {
                let e_rk = e[3 * k + r];
                for (f_rc, g_c) in f_row.iter_mut().zip(g) {
                    for lane in 0..LANES {
                        f_rc[lane] += e_rk * g_c[lane];
                    }
                }
            }
        }
        f
    }

    /// out += Σ_p T_p G_pᵀ, read as the 3×32 matrix ē of `out` (column k: the three
    /// entries 3k..3k+3).
    #[inline(always)]
    pub fn add_times_gradients_transposed(&self, t: &LaneMatrix3, out: &mut ElementCoordinates) {
        for (k, g) in self.gradients.iter().enumerate() {
            for (r, t_row) in t.iter().enumerate() {
                let mut sum = [0.0; LANES];
                for (t_rc, g_c) in t_row.iter().zip(g) {
                    for lane in 0..LANES {
                        sum[lane] += t_rc[lane] * g_c[lane];
                    }
                }
                out[3 * k + r] += sum.iter().sum::<f64>();
            }
        }
    }
}

/// cof F = \[F_y × F_z, F_z × F_x, F_x × F_y\] by columns, at each lane.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // the cyclic indices (r + 1) % 3 read clearer as ranges
pub fn cofactor(f: &LaneMatrix3) -> LaneMatrix3 {
    let mut cof = [[[0.0; LANES]; 3]; 3];
    for c in 0..3 {
        let (a, b) = ((c + 1) % 3, (c + 2) % 3);
        for r in 0..3 {
            let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
            for lane in 0..LANES {
                cof[r][c][lane] = f[r1][a][lane] * f[r2][b][lane] - f[r2][a][lane] * f[r1][b][lane];
            }
        }
    }
    cof
}

/// det F = F_x · cof_x at each lane, from F and its cofactor.
#[inline(always)]
pub fn determinant(f: &LaneMatrix3, cof: &LaneMatrix3) -> Lanes {
    let mut det = [0.0; LANES];
    for r in 0..3 {
        for lane in 0..LANES {
            det[lane] += f[r][0][lane] * cof[r][0][lane];
        }
    }
    det
}

/// Bᵀ at each lane.
#[inline(always)]
pub fn transpose(b: &LaneMatrix3) -> LaneMatrix3 {
    std::array::from_fn(|r| std::array::from_fn(|c| b[c][r]))
}

/// A B at each lane.
#[inline(always)]
pub fn times(a: &LaneMatrix3, b: &LaneMatrix3) -> LaneMatrix3 {
    let mut out = [[[0.0; LANES]; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            for m in 0..3 {
                for lane in 0..LANES {
                    out[r][c][lane] += a[r][m][lane] * b[m][c][lane];
                }
            }
        }
    }
    out
}
