//! [`Contact`]: the contact points of a mesh against one tank, and their generalized
//! force and tangent element by element.
//!
//! With F_p = w_p t(r_p, ṙ_p), r_p = S_p e (see [`super::law`], [`super::surface`]):
//!
//! ```text
//!   Q_c     = Σ_p S_pᵀ F_p                      (Q_c[3i+a] = Σ_p s_i F_p[a])
//!   ∂Q_c/∂e = Σ_p w_p S_pᵀ (∂t/∂r) S_p          = Σ_p w_p (s sᵀ) ⊗ ∂t/∂r
//!   ∂Q_c/∂ė = Σ_p w_p (s sᵀ) ⊗ ∂t/∂v
//! ```
//!
//! so each point touches only its own element's 96×96 block: the same sparsity as the
//! internal forces. The resultant on the liquid is Σ F_p and its moment about the tank
//! origin Σ r_p × F_p (the position functions sum to one, so these equal the
//! [`crate::liquid::wrench::generalized_wrench`] of Q_c).

use faer::Mat;
use nalgebra::Matrix3;

use super::geometry::max_penetration;
use super::law::ContactLaw;
use super::params::ContactParams;
use super::surface::{contact_points, ContactPoint};
use crate::ancf::geometry::interpolate;
use crate::ancf::{ElementCoordinates, ShapeValues, SHAPE_COUNT};
use crate::liquid::error::LiquidError;
use crate::liquid::internal_tangent::TangentForm;
use crate::liquid::mesh::Mesh;
use crate::liquid::wrench::Wrench;
use crate::tank::TankShape;

/// The contact set of a mesh in a tank: points grouped by element, and the law.
#[derive(Clone, Debug)]
pub struct Contact {
    law: ContactLaw,
    points: Vec<ContactPoint>,
    /// Points of element el are points\[start\[el\]..start\[el + 1\]\].
    start: Vec<usize>,
}

/// How deep the liquid is in the walls, for reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSummary {
    /// Largest penetration over the contact points \[m\] (≤ 0: none touches).
    pub max_penetration: f64,
    /// Number of points touching a wall.
    pub active_points: usize,
    /// Number of contact points.
    pub points: usize,
}

impl Contact {
    /// Contact points on the boundary faces of `mesh` against the walls of `tank`.
    ///
    /// With `params.reference_gaps`, a point that lies outside the tank already in the
    /// mesh's reference configuration gets that depth as its gap: the wall it is pushed
    /// back by is where the mesh puts the boundary at rest. Why: a cubic element face can follow a curved wall only
    /// approximately, and where it bulges out (the rail car's heads: 18 mm at the seam
    /// with the shell, whose slope is infinite) a penalty against the exact wall would
    /// start at MPa and push the liquid off its reference volume. On meshes that stay
    /// inside (the truck tank, boxes) every gap is zero.
    pub fn new(
        mesh: &Mesh,
        tank: TankShape,
        params: ContactParams,
    ) -> Result<Contact, LiquidError> {
        params.validate()?;
        tank.validate().map_err(|e| LiquidError::InvalidParameter(e.to_string()))?;
        let mut points = contact_points(mesh, params.face_order)?;
        let mut el_e = ElementCoordinates::zeros();
        for p in points.iter_mut().filter(|_| params.reference_gaps) {
            mesh.gather(p.element, mesh.reference(), &mut el_e);
            let r = interpolate(&el_e, &p.values);
            p.gap = max_penetration(&tank, &[r.x, r.y, r.z]).max(0.0);
        }
        let mut start = vec![0; mesh.element_count() + 1];
        for p in &points {
            start[p.element + 1] += 1;
        }
        for el in 0..mesh.element_count() {
            start[el + 1] += start[el];
        }
        Ok(Contact { law: ContactLaw { tank, params }, points, start })
    }

    /// The tank and the law.
    pub fn law(&self) -> &ContactLaw {
        &self.law
    }

    /// All contact points, grouped by element.
    pub fn points(&self) -> &[ContactPoint] {
        &self.points
    }

    /// Number of elements of the mesh the set was built for.
    pub fn element_count(&self) -> usize {
        self.start.len() - 1
    }

    fn element_points(&self, el: usize) -> &[ContactPoint] {
        &self.points[self.start[el]..self.start[el + 1]]
    }

    /// Adds element `el`'s Q_c at coordinates `e`, velocities `e_dot` to `q` and returns
    /// the resultant and moment about the origin of the forces on the liquid.
    pub fn add_element_force(
        &self,
        el: usize,
        e: &ElementCoordinates,
        e_dot: &ElementCoordinates,
        q: &mut ElementCoordinates,
    ) -> Wrench {
        let mut w = Wrench::default();
        for p in self.element_points(el) {
            let r = interpolate(e, &p.values);
            if !self.law.touches(&r, p.gap) {
                continue;
            }
            let f = self.law.traction_beyond(&r, &interpolate(e_dot, &p.values), p.gap) * p.weight;
            for i in 0..SHAPE_COUNT {
                for a in 0..3 {
                    q[3 * i + a] += p.values[i] * f[a];
                }
            }
            w.force += f;
            w.torque += r.cross(&f);
        }
        w
    }

    /// The normal springs' stored energy of element `el`'s points at coordinates `e` \[J\].
    pub fn element_energy(&self, el: usize, e: &ElementCoordinates) -> f64 {
        self.element_points(el)
            .iter()
            .map(|p| p.weight * self.law.stored_energy(&interpolate(e, &p.values), p.gap))
            .sum()
    }

    /// Adds −∂Q_c/∂e to `stiffness` and −∂Q_c/∂ė to `damping` (element 96×96 blocks of
    /// the residual r = … − Q_c).
    pub fn add_element_tangent(
        &self,
        el: usize,
        e: &ElementCoordinates,
        e_dot: &ElementCoordinates,
        form: TangentForm,
        stiffness: &mut Mat<f64>,
        damping: &mut Mat<f64>,
    ) {
        for p in self.element_points(el) {
            let r = interpolate(e, &p.values);
            if !self.law.touches(&r, p.gap) {
                continue;
            }
            let v = interpolate(e_dot, &p.values);
            let (_, jac) = self.law.traction_jacobian(&r, &v, p.gap);
            let jac = jac * -p.weight;
            let (of_position, of_velocity) =
                (jac.fixed_columns::<3>(0).into_owned(), jac.fixed_columns::<3>(3).into_owned());
            match form.weights() {
                None => {
                    add_kron(&p.values, &of_position, stiffness);
                    add_kron(&p.values, &of_velocity, damping);
                }
                Some((wk, wd)) => {
                    add_kron(&p.values, &(of_position * wk + of_velocity * wd), stiffness)
                }
            }
        }
    }

    /// Largest penetration and number of touching points at global coordinates `e`.
    pub fn summary(&self, mesh: &Mesh, e: &[f64]) -> ContactSummary {
        let mut el_e = ElementCoordinates::zeros();
        let mut s = ContactSummary {
            max_penetration: f64::NEG_INFINITY,
            active_points: 0,
            points: self.points.len(),
        };
        for el in 0..mesh.element_count() {
            mesh.gather(el, e, &mut el_e);
            for p in self.element_points(el) {
                let r = interpolate(&el_e, &p.values);
                let d = max_penetration(&self.law.tank, &[r.x, r.y, r.z]);
                s.max_penetration = s.max_penetration.max(d);
                s.active_points += usize::from(d > 0.0);
            }
        }
        s
    }
}

/// m += (s sᵀ) ⊗ b for a 3×3 block b (coordinate 3i + a, see [`crate::ancf::geometry`]).
fn add_kron(s: &ShapeValues, b: &Matrix3<f64>, m: &mut Mat<f64>) {
    for j in (0..SHAPE_COUNT).filter(|&j| s[j] != 0.0) {
        for i in (0..SHAPE_COUNT).filter(|&i| s[i] != 0.0) {
            let sij = s[i] * s[j];
            for bb in 0..3 {
                for a in 0..3 {
                    m[(3 * i + a, 3 * j + bb)] += sij * b[(a, bb)];
                }
            }
        }
    }
}
