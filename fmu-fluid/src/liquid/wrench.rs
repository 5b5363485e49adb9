//! The wrench between liquid and tank from generalized forces.
//!
//! A generalized force Q (per scalar index I a 3-vector Q_I, see [`super::Mesh`]) does
//! the virtual work Σ_I Q_I · δe_I. A rigid virtual translation δd moves the position
//! slots by δd and leaves the slopes, so the resultant is F = Σ_{I position} Q_I; a
//! virtual rotation δθ about the tank origin moves every slot, δe_I = δθ × e_I
//! (positions and gradients rotate alike), so the moment about the origin is
//! T = Σ_I e_I × Q_I. For Q = ∫ Sᵀ f dA this is exactly ∫ f dA and ∫ r × f dA.
//!
//! With the walls imposed by fixed coordinates the wall's force on the liquid is the
//! constraint reaction Q_wall = (M ë − Q)\[fixed\] (the residual rows of the fixed
//! coordinates, which the reduced system drops); the liquid's wrench on the tank is
//! minus its resultant and moment, in the tank frame, and A times that in the world
//! (torque still about the tank origin, DESIGN.md). Penalty contact
//! ([`super::contact`]) adds its point forces directly: Σ F_p and Σ r_p × F_p, which is
//! what this function returns for Q_c = Σ S_pᵀ F_p (r_p = Σ s_I e_I and the position
//! functions sum to one). Walls and contact may act together: the fixed rows of the
//! residual already hold −Q_c, so the two parts add without double counting.

pub use dynamics::port::Wrench;
use nalgebra::Vector3;

/// The liquid's wrench on the tank, torque about the tank origin.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LiquidWrench {
    /// Tank-frame components.
    pub tank: Wrench,
    /// World-frame components (the fluid.fmu outputs wrench.f, wrench.t).
    pub world: Wrench,
}

/// Whether scalar index `i` is a node's position (slot 0 of its four: the position and
/// three gradients), whose shape functions sum to one.
pub(super) fn is_position(i: usize) -> bool {
    i.is_multiple_of(4)
}

/// Resultant and moment about the origin of the generalized force `q` at coordinates
/// `e` (global layout), counting only the coordinates for which `include` holds.
pub fn generalized_wrench(e: &[f64], q: &[f64], include: impl Fn(usize) -> bool) -> Wrench {
    let mut w = Wrench::default();
    for i in 0..e.len() / 3 {
        let qi = Vector3::from_fn(|a, _| if include(3 * i + a) { q[3 * i + a] } else { 0.0 });
        if is_position(i) {
            w.force += qi;
        }
        w.torque += Vector3::from_column_slice(&e[3 * i..3 * i + 3]).cross(&qi);
    }
    w
}
