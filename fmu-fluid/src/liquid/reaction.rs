//! The liquid's wrench from its momentum balance, and its mass coupling with the tank:
//! what a monolithic solve of liquid and vehicle needs (the master's reference mode).
//!
//! Project the residual (see [`LiquidBody`]) on a rigid virtual translation and
//! rotation of the liquid about the tank origin ([`super::wrench`]). The internal
//! forces drop out, because viscous stress and penalty pressure are objective: they do
//! no work in a rigid motion. What remains says that the walls and the contact push the
//! liquid with the resultant of its inertia and weight:
//!
//! ```text
//!   F_on_liquid = Σ_{I position} (M_s z − m̂ b)_I,   T_on_liquid = Σ_I e_I × (M_s z − m̂ b)_I,
//!   z = ë + 2ω̃ė + (α̃ + ω̃ω̃) e,   b = Aᵀ (g − a),
//! ```
//!
//! wherever the equations of motion hold. The wrench on the tank is minus that. It
//! equals [`LiquidBody::wrench`] (the contact form) at a converged step, to the Newton
//! tolerance. Unlike the contact form, it is affine in ë and in the tank's
//! accelerations (a, α), with the tank-frame derivatives, for coordinate (J, axis k):
//!
//! ```text
//!   ∂F_tank/∂ë_{J,k} = −m̂_J e_k,   ∂T_tank/∂ë_{J,k} = −ē_J × e_k,   ē_J = Σ_I M_s[J, I] e_I,
//! ```
//!
//! (Σ_{I position} M_s[I, J] = m̂_J, because the position functions sum to one), and
//! the residual row of (J, k) depends on (a, α), in the tank frame, through the same
//! 6-vector: ∂r_{J,k}/∂(a, α) = (m̂_J e_k, ē_J × e_k)ᵀ. A monolithic tangent built from
//! these rows has the symmetric mass coupling of a body carried by another, and so
//! keeps the added mass of the liquid on the vehicle's side of the matrix.

use dynamics::Point;
use nalgebra::{Matrix6, Vector3, Vector6};

use super::body::LiquidBody;
use super::error::LiquidError;
use super::wrench::{generalized_wrench, is_position, LiquidWrench};

/// A free coordinate's coupling with the tank's rigid motion, tank frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidCoupling {
    /// Index among the free coordinates.
    pub free: usize,
    /// m̂_J e_k: the coordinate's share in the force \[kg\].
    pub force: Vector3<f64>,
    /// ē_J × e_k: its share in the torque about the tank origin \[kg·m\].
    pub torque: Vector3<f64>,
}

impl LiquidBody {
    /// The wrench on the tank from the momentum balance at `x` (module doc), at the
    /// body's tank motion. In ANCF/FFR coordinates it is the resultant of everything
    /// that moves the liquid, so it also carries what the contact form misses: the
    /// couple of the irrotationality penalty and of the FFR restriction (both act
    /// between the liquid and the tank frame).
    pub fn inertial_wrench(&mut self, x: &Point) -> Result<LiquidWrench, LiquidError> {
        self.load(x)?;
        self.inertial_residual();
        let (e, r) = self.last_evaluation();
        let tank = -generalized_wrench(e, r, |_| true);
        Ok(LiquidWrench { tank, world: super::to_world(self.motion(), &tank) })
    }

    /// Each free coordinate's [`RigidCoupling`] at free coordinates `q`.
    pub fn rigid_coupling(&self, q: &[f64]) -> Result<Vec<RigidCoupling>, LiquidError> {
        let rows = self.coupling_rows(q)?;
        let free = self.dofs().free().iter().enumerate();
        Ok(free.map(|(free, &g)| RigidCoupling { free, ..rows[g] }).collect())
    }

    /// The liquid's mass matrix as a rigid body of its current shape, about the tank
    /// origin, tank frame: M_r = Σ_g φ_g c_gᵀ over all coordinates g, with φ_g the
    /// coordinate's share in the wrench (e_k at a position, and e_I × e_k) and c_g its
    /// [`RigidCoupling`]. It is exactly −∂W/∂(a, α) of [`LiquidBody::inertial_wrench`]
    /// (tank frame; the wrench is affine in the accelerations): the added mass the
    /// liquid puts on whatever carries the tank.
    pub fn rigid_mass(&self, q: &[f64]) -> Result<Matrix6<f64>, LiquidError> {
        let rows = self.coupling_rows(q)?;
        let e = self.global_coordinates(q);
        let mut m = Matrix6::zeros();
        for (g, c) in rows.iter().enumerate() {
            let (i, k) = (g / 3, g % 3);
            let axis = Vector3::ith(k, 1.0);
            let position = if is_position(i) { axis } else { Vector3::zeros() };
            let lever = Vector3::from_column_slice(&e[3 * i..3 * i + 3]).cross(&axis);
            let phi = Vector6::from_iterator(position.iter().chain(lever.iter()).copied());
            let c = Vector6::from_iterator(c.force.iter().chain(c.torque.iter()).copied());
            m += phi * c.transpose();
        }
        Ok(m)
    }

    /// The monolithic coupling rows index ANCF free coordinates; the ANCF/FFR ones
    /// would need B.
    fn require_ancf(&self, what: &str) -> Result<(), LiquidError> {
        match self.ffr_basis() {
            Some(_) => Err(LiquidError::Unsupported(format!(
                "{what} is built for ANCF coordinates, not ANCF/FFR ones"
            ))),
            None => Ok(()),
        }
    }

    /// The coupling of every global coordinate (`free` unset) at free coordinates `q`.
    fn coupling_rows(&self, q: &[f64]) -> Result<Vec<RigidCoupling>, LiquidError> {
        self.require_ancf("the rigid coupling")?;
        let n = self.dofs().free_count();
        if q.len() != n {
            return Err(LiquidError::Length { what: "q", got: q.len(), expected: n });
        }
        let e = self.global_coordinates(q);
        let mut e_bar = vec![0.0; e.len()];
        self.mass().scalar().apply_kron_identity(&e, &mut e_bar);
        let m_hat = self.mass().vector();
        let rows = (0..e.len()).map(|g| {
            let (j, k) = (g / 3, g % 3);
            let axis = Vector3::ith(k, 1.0);
            let e_j = Vector3::from_column_slice(&e_bar[3 * j..3 * j + 3]);
            RigidCoupling { free: usize::MAX, force: axis * m_hat[j], torque: e_j.cross(&axis) }
        });
        Ok(rows.collect())
    }
}
