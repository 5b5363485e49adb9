//! Internal forces of one element: the Navier–Stokes viscous stress and the
//! incompressibility penalty at position and velocity level (thesis Eq. 2.1–2.5, 3.9).
//!
//! At a force point with G = ∂s/∂X (32×3), F = ē G, Ḟ = ė̄ G, J = det F,
//! cof F = J F⁻ᵀ = ∂J/∂F, L = Ḟ F⁻¹, J̇ = cof F : Ḟ = J tr L:
//!
//! - penalty: U = ½ k ∫ (J − 1)² dV0 and ½ c ∫ J̇² dV0, so
//!   Q_IC + Q_TD = −Σ_q (k (J−1) + c J̇) ∂J/∂e dV0,  ∂J/∂ē = cof F Gᵀ (3×32);
//! - viscous: σ = 2μ dev(sym L), P = J σ F⁻ᵀ = σ cof F (first Piola–Kirchhoff), and
//!   δW = −∫ P : δF dV0 gives Q_v = −Σ_q P Gᵀ dV0.
//!
//! Together Q = −Σ_q dV0 (π I + σ) cof F Gᵀ with π = k(J−1) + cJ̇ (minus the penalty
//! pressure). With a projected [`PressureSpace`] the penalty acts on the projection of J
//! on a few functions an element instead, and π at a point is that of the projection
//! ([`super::pressure`]). Both are objective (they see F only through J and the spatial L), so
//! they have no resultant and no moment and do not see the tank's motion.

use nalgebra::{Matrix3, SMatrixViewMut};

use super::pressure::{PressureSpace, ProjectedPenalty};

use crate::ancf::{
    cofactor, coordinate_matrix, ElementCoordinates, ElementQuadrature, ShapeGradients, SHAPE_COUNT,
};

/// Coefficients of the internal forces evaluated at one set of points.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct InternalCoefficients {
    /// k \[Pa\].
    pub bulk_penalty: f64,
    /// c \[Pa·s\].
    pub volume_damping: f64,
    /// μ \[Pa·s\].
    pub viscosity: f64,
    /// Where the penalty pressure lives (module doc).
    pub pressure: PressureSpace,
}

impl InternalCoefficients {
    /// Whether every coefficient is zero (the pass can be skipped).
    pub fn is_zero(&self) -> bool {
        self.bulk_penalty == 0.0 && self.volume_damping == 0.0 && self.viscosity == 0.0
    }
}

/// Kinematics at one point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PointKinematics {
    /// J = det F.
    pub det: f64,
    /// J̇ \[1/s\].
    pub det_rate: f64,
    /// cof F = ∂J/∂F.
    pub cof: Matrix3<f64>,
    /// F⁻¹.
    pub inv: Matrix3<f64>,
    /// L = Ḟ F⁻¹ \[1/s\].
    pub velocity_gradient: Matrix3<f64>,
}

impl PointKinematics {
    /// At the point with shape gradients `g`; Err(det J) unless det J > 0.
    #[inline]
    pub(crate) fn new(
        e: &ElementCoordinates,
        e_dot: &ElementCoordinates,
        g: &ShapeGradients,
    ) -> Result<PointKinematics, f64> {
        let f = coordinate_matrix(e) * g;
        let f_dot = coordinate_matrix(e_dot) * g;
        let cof = cofactor(&f);
        let det = f.column(0).dot(&cof.column(0));
        if det.is_nan() || det <= 0.0 {
            return Err(det);
        }
        let inv = cof.transpose() / det;
        let velocity_gradient = f_dot * inv;
        let det_rate = det * velocity_gradient.trace();
        Ok(PointKinematics { det, det_rate, cof, inv, velocity_gradient })
    }

    /// σ = 2μ dev(sym L) \[Pa\].
    #[inline]
    pub(crate) fn viscous_stress(&self, viscosity: f64) -> Matrix3<f64> {
        let l = &self.velocity_gradient;
        let d = (l + l.transpose()) * 0.5;
        (d - Matrix3::identity() * (d.trace() / 3.0)) * (2.0 * viscosity)
    }

    /// π = k (J − 1) + c J̇ \[Pa\].
    #[inline]
    pub(crate) fn penalty_stress(&self, c: &InternalCoefficients) -> f64 {
        c.bulk_penalty * (self.det - 1.0) + c.volume_damping * self.det_rate
    }
}

/// A force point where det J ≤ 0: (point index, det J).
pub type Inverted = (usize, f64);

/// Adds the internal force Q of the element at coordinates `e` and velocities `e_dot`,
/// integrated over the points of `quadrature`, into `out`.
pub fn add_element_force(
    c: &InternalCoefficients,
    quadrature: &ElementQuadrature,
    e: &ElementCoordinates,
    e_dot: &ElementCoordinates,
    out: &mut ElementCoordinates,
) -> Result<(), Inverted> {
    let projected = ProjectedPenalty::new(c, quadrature, e, e_dot)?;
    let mut q = SMatrixViewMut::<f64, 3, SHAPE_COUNT>::from_slice(out.as_mut_slice());
    for (p, point) in quadrature.points().iter().enumerate() {
        let k = PointKinematics::new(e, e_dot, &point.gradients).map_err(|det| (p, det))?;
        let pi = match &projected {
            Some(pp) => pp.stress(point),
            None => k.penalty_stress(c),
        };
        let stress = k.viscous_stress(c.viscosity) + Matrix3::identity() * pi;
        let t = stress * k.cof * (-point.weight);
        q.gemm(1.0, &t, &point.gradients.transpose(), 1.0);
    }
    Ok(())
}

/// The penalty energy ½ k Σ (J − 1)² dV0 \[J\] of the element (for energy checks).
pub fn penalty_energy(
    bulk_penalty: f64,
    quadrature: &ElementQuadrature,
    e: &ElementCoordinates,
) -> f64 {
    let zero = ElementCoordinates::zeros();
    quadrature
        .points()
        .iter()
        .map(|p| match PointKinematics::new(e, &zero, &p.gradients) {
            Ok(k) => 0.5 * bulk_penalty * (k.det - 1.0).powi(2) * p.weight,
            Err(_) => f64::INFINITY,
        })
        .sum()
}
