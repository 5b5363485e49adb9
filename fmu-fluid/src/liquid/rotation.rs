//! An irrotationality penalty (a study, off by default): U = ½ k_r ∫ |skew F|² dV0.
//!
//! A liquid set moving from rest stays irrotational (Kelvin), and the Lagrangian
//! displacement of linear potential sloshing has a symmetric gradient, so skew F = 0
//! to first order. The element's near-zero circulation modes are the opposite:
//! isochoric and rotational. The penalty stiffens them and leaves linear sloshing
//! alone (docs/validation.md measures what it does).
//!
//! F = ē G is linear in the coordinates (G = ∂s/∂X, 32 × 3, rows g_a), so U is a
//! quadratic form with a constant matrix: U = ½ k_r (e − e_o)ᵀ R (e − e_o) with
//!
//! ```text
//!   R[(3a+i),(3b+j)] = Σ_p w_p ½ (δ_ij g_a·g_b − g_b[i] g_a[j])
//! ```
//!
//! (∂ skew(F)_mn / ∂ē_ia = ½ (δ_mi g_a\[n\] − δ_ni g_a\[m\])). R e_o = 0, since F = I at
//! the reference. Not objective: a rigid turn of the liquid relative to the tank is
//! penalized, which a liquid held by walls seldom makes, and the couple it then puts
//! on the liquid has no reaction on the tank (a contact-held liquid's wrench misses
//! it; that is one more reason it is a study).

use faer::Mat;

use super::mesh::Mesh;
use crate::ancf::{ElementCoordinates, ElementQuadrature, COORDINATE_COUNT, SHAPE_COUNT};

/// k_r R of each element class, and each element's reference coordinates.
#[derive(Clone, Debug)]
pub struct RotationPenalty {
    /// k_r R (96 × 96) by element class.
    matrices: Vec<Mat<f64>>,
    reference: Vec<ElementCoordinates>,
}

impl RotationPenalty {
    /// The penalty of modulus `k` \[Pa\] on `mesh`, integrated at the points of
    /// `quadratures` (one per class); None for k = 0.
    pub fn new(mesh: &Mesh, quadratures: &[ElementQuadrature], k: f64) -> Option<Self> {
        if k == 0.0 {
            return None;
        }
        let matrices = quadratures.iter().map(|q| matrix(q) * faer::Scale(k)).collect();
        let reference = (0..mesh.element_count())
            .map(|el| {
                let mut e = ElementCoordinates::zeros();
                mesh.gather(el, mesh.reference(), &mut e);
                e
            })
            .collect();
        Some(RotationPenalty { matrices, reference })
    }

    /// Subtracts the force k_r R (e − e_o) of element `el` (class `class`) from `q`.
    pub fn add_force(
        &self,
        el: usize,
        class: usize,
        e: &ElementCoordinates,
        q: &mut ElementCoordinates,
    ) {
        let m = &self.matrices[class];
        let d = e - self.reference[el];
        for i in 0..COORDINATE_COUNT {
            q[i] -= (0..COORDINATE_COUNT).map(|j| m[(i, j)] * d[j]).sum::<f64>();
        }
    }

    /// Adds `scale` k_r R of class `class` to the element stiffness `k`, in place.
    pub fn add_stiffness(&self, class: usize, scale: f64, k: &mut Mat<f64>) {
        let r = &self.matrices[class];
        for j in 0..r.ncols() {
            for i in 0..r.nrows() {
                k[(i, j)] += scale * r[(i, j)];
            }
        }
    }
}

/// R of one element (module doc).
fn matrix(quadrature: &ElementQuadrature) -> Mat<f64> {
    let mut r = Mat::zeros(COORDINATE_COUNT, COORDINATE_COUNT);
    for p in quadrature.points() {
        let g = &p.gradients;
        for a in 0..SHAPE_COUNT {
            for b in 0..SHAPE_COUNT {
                let dot = g.row(a).dot(&g.row(b));
                for i in 0..3 {
                    for j in 0..3 {
                        let delta = if i == j { dot } else { 0.0 };
                        r[(3 * a + i, 3 * b + j)] +=
                            0.5 * p.weight * (delta - g[(b, i)] * g[(a, j)]);
                    }
                }
            }
        }
    }
    r
}
