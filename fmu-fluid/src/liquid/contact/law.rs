//! The contact traction at one boundary point and its exact Jacobian.
//!
//! For each wall the point penetrates (δ > 0, outward normal n, see [`super::geometry`]),
//! with the slip velocity v = ṙ of the point relative to the wall (the walls are at rest
//! in the tank frame, where the liquid's coordinates live), v_n = n·v = δ̇ and
//! v_t = v − v_n n:
//!
//! ```text
//!   p_n = max(0, K δ^1.5 + C δ v_n)                       thesis Sec. 3.3.1, 4.4.2
//!   t   = −p_n n − μ p_n v_t / √(|v_t|² + ε²)            smoothed Coulomb friction
//! ```
//!
//! t is a traction \[Pa\] per unit reference area (see [`super::surface`]). The clamp at
//! zero forbids adhesion when the damping term pulls during a fast separation. The
//! Each point may carry a reference gap g ≥ 0 (see [`super::set::Contact::new`]): δ is
//! measured beyond it, δ_eff = δ − g. The
//! Jacobian ∂t/∂(r, v) (3×6) comes from forward-mode dual numbers through the geometry
//! and the law, so it is exact wherever the law is smooth (everywhere except the
//! clamp, where it is the one-sided derivative, and δ = 0, where p_n is C¹ in r but
//! the damping term is only C⁰).

use nalgebra::{SMatrix, Vector3};
use num_dual::{DualNum, DualSVec64};

use super::geometry::{penetrations, Vec3};
use super::params::ContactParams;
use crate::tank::TankShape;

/// ∂t/∂r (columns 0..3) and ∂t/∂v (columns 3..6) \[Pa/m, Pa·s/m\].
pub type TractionJacobian = SMatrix<f64, 3, 6>;

/// The tank and the law: everything the traction at a point depends on but r and v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLaw {
    pub tank: TankShape,
    pub params: ContactParams,
}

fn dot<D: DualNum<Primitive = f64> + Copy>(a: &Vec3<D>, b: &Vec3<D>) -> D {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl ContactLaw {
    /// Whether `r` \[m\] penetrates any wall deeper than the gap `gap` \[m\] (the cheap
    /// test before the traction).
    pub fn touches(&self, r: &Vector3<f64>, gap: f64) -> bool {
        penetrations(&self.tank, &[r.x, r.y, r.z]).iter().flatten().any(|w| w.depth > gap)
    }

    /// The traction t \[Pa\] at position r \[m\] moving with v \[m/s\] (tank frame).
    pub fn traction(&self, r: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
        self.traction_beyond(r, v, 0.0)
    }

    /// The traction of a point with the reference gap `gap` \[m\].
    pub fn traction_beyond(&self, r: &Vector3<f64>, v: &Vector3<f64>, gap: f64) -> Vector3<f64> {
        Vector3::from(self.traction_generic(&[r.x, r.y, r.z], &[v.x, v.y, v.z], gap))
    }

    /// The traction and its Jacobian ∂t/∂(r, v), beyond the reference gap `gap` \[m\].
    pub fn traction_jacobian(
        &self,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        gap: f64,
    ) -> (Vector3<f64>, TractionJacobian) {
        type D = DualSVec64<6>;
        let seed = |x: f64, i: usize| D::from_re(x).derivative(i);
        let rd = [seed(r.x, 0), seed(r.y, 1), seed(r.z, 2)];
        let vd = [seed(v.x, 3), seed(v.y, 4), seed(v.z, 5)];
        let t = self.traction_generic(&rd, &vd, gap);
        let mut jac = TractionJacobian::zeros();
        for (a, ta) in t.iter().enumerate() {
            // A component untouched by any seed carries no derivative part (eps None).
            if let Some(eps) = ta.eps.0 {
                jac.set_row(a, &eps.transpose());
            }
        }
        (Vector3::new(t[0].re, t[1].re, t[2].re), jac)
    }

    /// Sum over the penetrated walls of the module-doc traction.
    fn traction_generic<D: DualNum<Primitive = f64> + Copy>(
        &self,
        r: &Vec3<D>,
        v: &Vec3<D>,
        gap: f64,
    ) -> Vec3<D> {
        let mut t = [D::zero(); 3];
        for wall in penetrations(&self.tank, r).into_iter().flatten() {
            let depth = wall.depth - gap;
            if depth.re() <= 0.0 {
                continue;
            }
            let pn = self.normal_pressure(depth, dot(&wall.normal, v));
            if pn.re() <= 0.0 {
                continue;
            }
            let n = wall.normal;
            let vn = dot(&n, v);
            let vt = [v[0] - n[0] * vn, v[1] - n[1] * vn, v[2] - n[2] * vn];
            let eps = self.params.slip_velocity;
            let slip = (dot(&vt, &vt) + eps * eps).sqrt();
            let mu_over = pn * self.params.friction / slip;
            for a in 0..3 {
                t[a] -= pn * n[a] + mu_over * vt[a];
            }
        }
        t
    }

    /// p_n = K δ^1.5 + C δ δ̇ \[Pa\] (not yet clamped).
    fn normal_pressure<D: DualNum<Primitive = f64> + Copy>(&self, depth: D, rate: D) -> D {
        let p = &self.params;
        depth * (depth.sqrt() * p.stiffness + rate * p.damping)
    }
}
