//! A mass carried at a body's load point: the instantaneous (impulsive) mass of a liquid
//! whose wrench on the body is `W = W₀ − M a_P` with a_P = (a, α) the load point's
//! acceleration. Set with [`Multibody::set_load_mass`], it puts `−M a_P` on the body
//! implicitly (in the residual and in the mass block), so Newton solves the loop between
//! the body's acceleration and the liquid's wrench that a co-simulation would iterate.
//!
//! With G the load map (7 × 6, [`Multibody::load_map`]; Gᵀ = ∂(v_P, ω)/∂(ṙ, ṗ)) and
//! κ the velocity-quadratic part of the point's acceleration,
//!
//! ```text
//!     a_P = Gᵀ v̇ + κ,   κ_k = 2 ṗᵀ Q_k(s') ṗ  (k = 1..3; 0 for α, since Ė ṗ = 0),
//!     r  += G M_w a_P,   ∂r/∂v̇ += G M_w Gᵀ,   M_w = B M Bᵀ,  B = diag(A, A),
//! ```
//!
//! M given in body axes about the load point. The tangent leaves out ∂/∂q and ∂/∂v of
//! G M_w a_P (the turning of M and of the lever arm, κ's Coriolis part): they weigh
//! ω and α against M, and Newton converges on the complete residual.

use nalgebra::{Matrix6, SMatrix, SVector};

use super::body::quat;
use super::model::{BodyId, Multibody};
use super::quat::rotation;

impl Multibody {
    /// Sets (or clears, `None`) the mass `mass` carried at the load point of `body`: 6 × 6,
    /// body axes, about the point, force and torque rows over (a, α) columns \[kg, kg·m,
    /// kg·m²\]. Kept by [`Multibody::set_load`].
    pub fn set_load_mass(&mut self, body: BodyId, mass: Option<Matrix6<f64>>) {
        self.loads[body.0].mass = mass;
    }

    /// M_w = B M Bᵀ of `body`'s load mass at coordinates `q`, with the load map G.
    fn load_mass_world(
        &self,
        body: usize,
        q: &[f64],
    ) -> Option<(Matrix6<f64>, SMatrix<f64, 7, 6>)> {
        let m = self.loads[body].mass?;
        let a = rotation(&quat(&q[7 * body..7 * body + 7]));
        let mut b = Matrix6::zeros();
        b.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        b.fixed_view_mut::<3, 3>(3, 3).copy_from(&a);
        Some((b * m * b.transpose(), self.load_map(BodyId(body), q)))
    }

    /// G M_w a_P of `body` (7, the body's rows), when it carries a load mass.
    pub(crate) fn load_mass_residual(
        &self,
        body: usize,
        q: &[f64],
        v: &[f64],
        vdot: &[f64],
    ) -> Option<SVector<f64, 7>> {
        let (mw, g) = self.load_mass_world(body, q)?;
        let o = 7 * body;
        let a = SVector::<f64, 7>::from_column_slice(&vdot[o..o + 7]);
        let pd = quat(&v[o..o + 7]);
        let forms = &self.loads[body].forms;
        let mut point = g.transpose() * a;
        for k in 0..3 {
            point[k] += 2.0 * pd.dot(&(forms[k] * pd));
        }
        Some(g * (mw * point))
    }

    /// ∂r/∂v̇ = G M_w Gᵀ of `body`'s load mass (7 × 7).
    pub(crate) fn load_mass_block(&self, body: usize, q: &[f64]) -> Option<SMatrix<f64, 7, 7>> {
        let (mw, g) = self.load_mass_world(body, q)?;
        Some(g * mw * g.transpose())
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Matrix3, Vector3, Vector4};

    use super::*;
    use crate::multibody::Body;
    use crate::system::Point;
    use crate::System;

    /// The mass matrix of a point mass `m` at `c` from the load point, body axes.
    fn point_mass(m: f64, c: Vector3<f64>, j: Matrix3<f64>) -> Matrix6<f64> {
        let cx = c.cross_matrix();
        let mut mm = Matrix6::zeros();
        mm.fixed_view_mut::<3, 3>(0, 0).fill_diagonal(m);
        mm.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-cx * m));
        mm.fixed_view_mut::<3, 3>(3, 0).copy_from(&(cx * m));
        mm.fixed_view_mut::<3, 3>(3, 3).copy_from(&(j - cx * cx * m));
        mm
    }

    /// Particles carried at the load point P: their mass matrix as the load mass and their
    /// velocity terms as W₀ put on the body what their true wrench does, −Σ m_i a_i at
    /// their positions, at any state on the normalization's manifold.
    #[test]
    fn a_load_mass_and_its_rest_wrench_are_the_carried_particles_wrench() {
        let point = Vector3::new(0.4, -0.2, 0.5);
        let particles =
            [(500.0, Vector3::new(0.1, 0.0, -0.3)), (200.0, Vector3::new(-0.6, 0.4, 0.2))];
        let p = Vector4::new(0.9, 0.1, -0.2, 0.3).normalize();
        // On the normalization's manifold: p·ṗ = 0, p·p̈ = −|ṗ|².
        let pd = Vector4::new(0.05, -0.3, 0.2, 0.4);
        let pd = pd - p * p.dot(&pd);
        let pdd = Vector4::new(-0.2, 0.7, 0.1, -0.5);
        let pdd = pdd - p * (p.dot(&pdd) + pd.norm_squared());
        let join = |a: Vector3<f64>, b: &Vector4<f64>| -> Vec<f64> {
            a.iter().chain(b.iter()).copied().collect()
        };
        let q = join(Vector3::new(1.0, 2.0, 0.3), &p);
        let v = join(Vector3::new(1.0, -2.0, 0.5), &pd);
        let a = join(Vector3::new(0.3, 0.8, -1.1), &pdd);
        let mut mb = Multibody::new(Vector3::zeros());
        let b = mb.add_body(
            Body::new("carrier", 300.0, Vector3::new(40.0, 55.0, 70.0)),
            Vector3::zeros(),
            p,
        );
        let m = mb.motion(b, &q, &v, &a);
        let rot = rotation(&p);
        let d = rot * point;
        let a_p = m.a + m.dw.cross(&d) + m.w.cross(&m.w.cross(&d));
        let (mut mass, mut rest, mut true_wrench) =
            (Matrix6::zeros(), [Vector3::zeros(); 2], [Vector3::zeros(); 2]);
        for (mi, c) in particles {
            mass += point_mass(mi, c, Matrix3::zeros());
            let cw = rot * c;
            let centripetal = m.w.cross(&m.w.cross(&cw));
            let f0 = -centripetal * mi;
            rest = [rest[0] + f0, rest[1] + cw.cross(&f0)];
            let f = -(a_p + m.dw.cross(&cw) + centripetal) * mi;
            true_wrench = [true_wrench[0] + f, true_wrench[1] + cw.cross(&f)];
        }
        let residual = |mb: &mut Multibody| {
            let mut r = vec![0.0; 7];
            mb.residual(0.0, &Point { q: &q, v: &v, vdot: &a, lambda: &[0.0] }, &mut r).unwrap();
            r
        };
        mb.set_load(b, true_wrench[0], point, true_wrench[1]);
        let expected = residual(&mut mb);
        mb.set_load(b, rest[0], point, rest[1]);
        mb.set_load_mass(b, Some(mass));
        let carried = residual(&mut mb);
        let worst = expected.iter().zip(&carried).map(|(e, c)| (e - c).abs()).fold(0.0, f64::max);
        // Measured 6.2e-16 of the residual's size.
        assert!(
            worst < 1e-15 * expected.iter().map(|x| x.abs()).fold(0.0, f64::max),
            "{expected:?} vs {carried:?}"
        );
    }
}
