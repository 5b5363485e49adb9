//! Fluid–tank penalty contact with the wall's viscous layer and optional friction at points of the liquid's boundary surface
//! (thesis Sec. 2.5, 3.3, 4.4), for the cylinder, ellipsoidal-ends and box tanks.
//!
//! - [`geometry`]: signed penetration δ and outward normal n of each tank wall.
//! - [`ContactLaw`]: the traction t = −p_n n + friction + the wall's viscous layer at
//!   a point, p_n = K δ^1.5 + C δ δ̇ (thesis Sec. 3.3.1), and its exact Jacobian by
//!   dual numbers.
//! - [`surface`]: boundary faces from the connectivity and their Gauss points.
//! - [`Contact`]: the set of points of a mesh, its generalized force Q_c = Σ S_pᵀ F_p,
//!   tangent and resultant, used by [`crate::liquid::LiquidBody::with_contact`].
//! - [`ContactParams`]: K, C, μ, ε and the face order, each default explained.

pub mod geometry;
mod law;
mod params;
mod set;
pub mod surface;

pub use law::{ContactLaw, TractionJacobian};
pub use params::{stokes_layer_shear, ContactParams};
pub use set::{Contact, ContactSummary};
