//! Shape functions cached at the Gauss points of one element geometry, and the integrals
//! that only depend on the reference configuration: volume, M̄ and m̂.
//!
//! Everything that the per-step force loops need at a point (s_i, ∂s_i/∂X, dV0) is
//! computed once here, so those loops are 3×32 by 32×3 products and nothing allocates.

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::error::AncfError;
use super::geometry::{coordinate_matrix, interpolate, ElementCoordinates, ReferenceElement};
use super::lanes::{self, PointChunk, LANES};
use super::shape::{shape_values_and_gradients, ShapeGradients, ShapeValues, SHAPE_COUNT};
use crate::quadrature::{GaussLegendre, MAX_GAUSS_POINTS};

/// The scalar mass matrix M̄ (32×32) \[kg, kg·m, kg·m² by slot\]; M = M̄ ⊗ I3.
pub type ScalarMassMatrix = SMatrix<f64, SHAPE_COUNT, SHAPE_COUNT>;

/// One Gauss point of an element, with what the force loops need there.
#[derive(Clone, Debug, PartialEq)]
pub struct QuadraturePoint {
    /// Parent coordinates (ξ, η, ζ) ∈ (-1, 1)³.
    pub parent: Vector3<f64>,
    /// s_i at the point.
    pub values: ShapeValues,
    /// ∂s_i/∂X = (∂s_i/∂x) J_o⁻¹: derivatives with respect to the REFERENCE coordinates,
    /// so the deformation gradient is J = ē · this.
    pub gradients: ShapeGradients,
    /// dV0 = w_ξ w_η w_ζ (a b c / 8) det J_o \[m³\]: the point's share of the reference
    /// volume.
    pub weight: f64,
    /// det J_o at the point (reference over straight volume) \[1\].
    pub det_j_o: f64,
}

/// The n×n×n Gauss–Legendre points of one element with cached shape data.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementQuadrature {
    points_per_direction: usize,
    points: Vec<QuadraturePoint>,
    /// The same points' gradients and weights, [`LANES`] at a time.
    chunks: Vec<PointChunk>,
}

impl ElementQuadrature {
    /// Caches `n`×`n`×`n` points (ξ fastest, then η, then ζ) of `reference`. Fails if
    /// det J_o ≤ 0 at a point: the reference element is inverted there.
    pub fn new(reference: &ReferenceElement, n: usize) -> Result<Self, AncfError> {
        let rule =
            GaussLegendre::new(n).ok_or(AncfError::QuadratureOrder { n, max: MAX_GAUSS_POINTS })?;
        let dims = reference.dims();
        let straight_scale = dims[0] * dims[1] * dims[2] / 8.0;
        let mut points = Vec::with_capacity(n * n * n);
        for (zeta, wz) in rule.iter() {
            for (eta, wy) in rule.iter() {
                for (xi, wx) in rule.iter() {
                    let parent = Vector3::new(xi, eta, zeta);
                    let point = cache_point(reference, parent, wx * wy * wz * straight_scale)?;
                    points.push(point);
                }
            }
        }
        let chunks = pack(&points);
        Ok(Self { points_per_direction: n, points, chunks })
    }

    /// Gauss points per direction n.
    pub fn points_per_direction(&self) -> usize {
        self.points_per_direction
    }

    /// The n³ cached points.
    pub fn points(&self) -> &[QuadraturePoint] {
        &self.points
    }

    /// The points packed for the vectorized loops ([`lanes`]), in order.
    pub fn chunks(&self) -> &[PointChunk] {
        &self.chunks
    }

    /// V0 = ∫ dV0 \[m³\], the reference (curved) volume.
    pub fn reference_volume(&self) -> f64 {
        self.points.iter().map(|p| p.weight).sum()
    }

    /// M̄_ij = ∫ ρ s_i s_j dV0 with density `rho` \[kg/m³\]; M = M̄ ⊗ I3. Exact for a
    /// straight element from n = 4 (s_i s_j is degree 6 per direction). With n ≤ 3 it is
    /// singular (rank ≤ n³ < 32), so never take the mass from the penalty's points
    /// unless n ≥ 4.
    pub fn mass_matrix(&self, rho: f64) -> ScalarMassMatrix {
        let mut m = ScalarMassMatrix::zeros();
        for p in &self.points {
            // Rank-one update of the lower triangle, m += ρ dV0 s sᵀ, in place; mirrored
            // below so that M̄ is symmetric to the bit (ger rounds s_i s_j and s_j s_i
            // differently).
            m.syger(rho * p.weight, &p.values, &p.values, 1.0);
        }
        m.fill_upper_triangle_with_lower_triangle();
        m
    }

    /// m̂_i = ∫ ρ s_i dV0 \[kg, kg·m\]: the translational inertial load is m̂ ⊗ Aᵀ(a − g).
    /// Its position entries sum to the element mass, and m̂ = M̄ u_t with u_t the
    /// indicator of the position slots (because Σ_k s_k1 = 1).
    pub fn mass_vector(&self, rho: f64) -> ShapeValues {
        self.points.iter().fold(ShapeValues::zeros(), |acc, p| acc + p.values * (rho * p.weight))
    }

    /// The deformation gradient J = ∂r/∂X = ē ∂s/∂X at point `q` for coordinates e.
    pub fn deformation_gradient(&self, q: usize, e: &ElementCoordinates) -> Matrix3<f64> {
        coordinate_matrix(e) * self.points[q].gradients
    }

    /// The current position r = ē s at point `q` \[m\].
    pub fn position(&self, q: usize, e: &ElementCoordinates) -> Vector3<f64> {
        interpolate(e, &self.points[q].values)
    }

    /// v = ∫ det J dV0 \[m³\], the current volume (for the incompressibility error
    /// v/V0 − 1). Exact only to the rule's order; the penalty uses the same points.
    pub fn current_volume(&self, e: &ElementCoordinates) -> f64 {
        self.volume_and_min_det(e).0
    }

    /// min over the points of det J \[1\]; ≤ 0 means the element is inverted there.
    pub fn min_det_deformation_gradient(&self, e: &ElementCoordinates) -> f64 {
        self.volume_and_min_det(e).1
    }

    /// [`Self::current_volume`] and [`Self::min_det_deformation_gradient`] from one
    /// pass over the points (the outputs need both at every communication point).
    pub fn volume_and_min_det(&self, e: &ElementCoordinates) -> (f64, f64) {
        let (mut volume, mut min_det) = (0.0, f64::INFINITY);
        for chunk in &self.chunks {
            let det = chunk_determinants(chunk, e);
            volume += det.iter().zip(chunk.weights()).map(|(d, w)| d * w).sum::<f64>();
            min_det = det.iter().take(chunk.count()).copied().fold(min_det, f64::min);
        }
        (volume, min_det)
    }

    /// ∂(det J)/∂e at point `q`, as the 3×32 matrix whose column i is ∂det J/∂ē_i (read
    /// column-major it is the 96-vector of thesis Eq. 2.5). From ∂det J/∂J = cof J and
    /// ∂J_dα/∂ē_di = ∂s_i/∂X_α: G = cof(J) (∂s/∂X)ᵀ.
    pub fn det_gradient(&self, q: usize, e: &ElementCoordinates) -> SMatrix<f64, 3, SHAPE_COUNT> {
        let j = self.deformation_gradient(q, e);
        cofactor(&j) * self.points[q].gradients.transpose()
    }
}

/// det J at the lanes of `chunk`.
fn chunk_determinants(chunk: &PointChunk, e: &ElementCoordinates) -> lanes::Lanes {
    let f = chunk.gradient_of(e);
    lanes::determinant(&f, &lanes::cofactor(&f))
}

/// The points' gradients and weights in chunks of [`LANES`].
fn pack(points: &[QuadraturePoint]) -> Vec<PointChunk> {
    points
        .chunks(LANES)
        .enumerate()
        .map(|(c, chunk)| {
            let gradients: Vec<_> = chunk.iter().map(|p| &p.gradients).collect();
            let weights: Vec<_> = chunk.iter().map(|p| p.weight).collect();
            PointChunk::new(c * LANES, &gradients, &weights)
        })
        .collect()
}

/// Shape data and dV0 at one parent point; `straight_weight` = w_ξ w_η w_ζ abc/8 \[m³\].
fn cache_point(
    reference: &ReferenceElement,
    parent: Vector3<f64>,
    straight_weight: f64,
) -> Result<QuadraturePoint, AncfError> {
    let (values, ds_dx) = shape_values_and_gradients(reference.dims(), &parent);
    let j_o = coordinate_matrix(reference.coordinates()) * ds_dx;
    let det_j_o = j_o.determinant();
    let inverted = AncfError::InvertedReference {
        det: det_j_o,
        xi: parent[0],
        eta: parent[1],
        zeta: parent[2],
    };
    // Rejects NaN too (is_nan), not only det ≤ 0.
    if det_j_o.is_nan() || det_j_o <= 0.0 {
        return Err(inverted);
    }
    let j_o_inv = j_o.try_inverse().ok_or(inverted)?;
    Ok(QuadraturePoint {
        parent,
        values,
        gradients: ds_dx * j_o_inv,
        weight: straight_weight * det_j_o,
        det_j_o,
    })
}

/// cof(J) = ∂ det J / ∂J, by columns: cof = \[J_y × J_z, J_z × J_x, J_x × J_y\], which
/// stays finite when J is singular (unlike det J · J⁻ᵀ).
pub fn cofactor(j: &Matrix3<f64>) -> Matrix3<f64> {
    let (x, y, z) = (j.column(0), j.column(1), j.column(2));
    Matrix3::from_columns(&[y.cross(&z), z.cross(&x), x.cross(&y)])
}
