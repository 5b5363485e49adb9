//! The traction at one boundary point and its exact Jacobian.
//!
//! For each wall the point is near (signed penetration δ beyond the point's reference
//! gap g, outward normal n, see [`super::geometry`]), with the slip velocity v = ṙ of
//! the point relative to the wall (the walls are at rest in the tank frame, where the
//! liquid's coordinates live), v_n = n·v = δ̇ and v_t = v − v_n n:
//!
//! ```text
//!   p_n = max(0, K δ^1.5 + C δ v_n)                       δ > 0; thesis Sec. 3.3.1, 4.4.2
//!   t   = −p_n n − μ p_n v_t / √(|v_t|² + ε²)             smoothed Coulomb friction
//!         − c s(δ) v_t                                    the wall's viscous layer
//! ```
//!
//! t is a traction \[Pa\] per unit reference area (see [`super::surface`]). The clamp at
//! zero forbids adhesion when the damping term pulls during a fast separation.
//!
//! Water slides along a wall; what resists the slip is the viscous boundary layer, a
//! shear c v_t with c = ρ √(ν ω / 2) for a Stokes layer at the sloshing frequency ω
//! ([`super::stokes_layer_shear`]). It acts on the wetted wall whether the liquid
//! presses on it or not, so it is not a multiple of p_n: s(δ) = 1 on and beyond the
//! wall (δ ≥ 0) and falls smoothly (s = σ²(3 − 2σ), σ = 1 + δ/b) to zero a distance b
//! inside it ([`ContactParams::wall_band`]), so that the free surface, which never
//! comes that close but at the contact line, feels none, and a liquid that leaves the
//! wall loses its shear without a jump. The thesis's Coulomb friction (μ = 0.5) holds
//! the liquid at zero slip below the pressure's grip: water does not.
//!
//! The Jacobian ∂t/∂(r, v) (3×6) comes from forward-mode dual numbers through the
//! geometry and the law, so it is exact wherever the law is smooth (everywhere except
//! the clamp, where it is the one-sided derivative, and δ = 0, where p_n is C¹ in r
//! but the damping term is only C⁰).

use nalgebra::{SMatrix, Vector3};
use num_dual::{DualNum, DualSVec64};

use super::geometry::{walls_within, Vec3};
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
    /// Whether `r` \[m\] penetrates any wall deeper than the gap `gap` \[m\], or lies
    /// within the viscous layer's band of one (the cheap test before the traction).
    pub fn touches(&self, r: &Vector3<f64>, gap: f64) -> bool {
        let reach = self.reach();
        walls_within(&self.tank, &[r.x, r.y, r.z], reach - gap)
            .iter()
            .flatten()
            .any(|w| w.depth - gap > -reach)
    }

    /// How far inside the walls the traction reaches \[m\]: the viscous layer's band.
    fn reach(&self) -> f64 {
        if self.params.wall_shear > 0.0 {
            self.params.wall_band
        } else {
            0.0
        }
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

    /// Sum over the walls near `r` of the module-doc traction.
    fn traction_generic<D: DualNum<Primitive = f64> + Copy>(
        &self,
        r: &Vec3<D>,
        v: &Vec3<D>,
        gap: f64,
    ) -> Vec3<D> {
        let mut t = [D::zero(); 3];
        let reach = self.reach();
        for wall in walls_within(&self.tank, r, reach - gap).into_iter().flatten() {
            let depth = wall.depth - gap;
            if depth.re() <= -reach {
                continue;
            }
            let n = wall.normal;
            let vn = dot(&n, v);
            let vt = [v[0] - n[0] * vn, v[1] - n[1] * vn, v[2] - n[2] * vn];
            let shear = self.layer_weight(depth) * self.params.wall_shear;
            let pn = self.pressure_at(depth, vn);
            let eps = self.params.slip_velocity;
            let slip = (dot(&vt, &vt) + eps * eps).sqrt();
            let tangential = pn * self.params.friction / slip + shear;
            for a in 0..3 {
                t[a] -= pn * n[a] + tangential * vt[a];
            }
        }
        t
    }

    /// The clamped normal pressure max(0, p_n) \[Pa\] at penetration `depth`, zero
    /// outside the wall.
    fn pressure_at<D: DualNum<Primitive = f64> + Copy>(&self, depth: D, rate: D) -> D {
        if depth.re() <= 0.0 {
            return D::zero();
        }
        let pn = self.normal_pressure(depth, rate);
        if pn.re() <= 0.0 {
            D::zero()
        } else {
            pn
        }
    }

    /// s(δ) of the viscous layer (module doc): 1 at and beyond the wall, a smoothstep
    /// to 0 at the band's inner edge.
    fn layer_weight<D: DualNum<Primitive = f64> + Copy>(&self, depth: D) -> D {
        if depth.re() >= 0.0 {
            return D::one();
        }
        let sigma = depth / self.params.wall_band + 1.0;
        if sigma.re() <= 0.0 {
            return D::zero();
        }
        sigma * sigma * (sigma * (-2.0) + 3.0)
    }

    /// The normal spring's stored energy per unit reference area at `r` \[J/m²\]: for each
    /// penetrated wall ∫₀^δ K s^1.5 ds = K δ^2.5 / 2.5 (the damping and the shear store
    /// none).
    pub fn stored_energy(&self, r: &Vector3<f64>, gap: f64) -> f64 {
        walls_within(&self.tank, &[r.x, r.y, r.z], -gap)
            .iter()
            .flatten()
            .map(|w| (w.depth - gap).max(0.0))
            .map(|d| self.params.stiffness * d * d * d.sqrt() / 2.5)
            .sum()
    }

    /// p_n = K δ^1.5 + C δ δ̇ \[Pa\] (not yet clamped).
    fn normal_pressure<D: DualNum<Primitive = f64> + Copy>(&self, depth: D, rate: D) -> D {
        let p = &self.params;
        depth * (depth.sqrt() * p.stiffness + rate * p.damping)
    }
}
