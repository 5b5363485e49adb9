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

use crate::ancf::{ElementQuadrature, COORDINATE_COUNT, SHAPE_COUNT};

/// R of one element (module doc); [`super::stabilization`] applies it.
pub(super) fn irrotationality_matrix(quadrature: &ElementQuadrature) -> Mat<f64> {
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
