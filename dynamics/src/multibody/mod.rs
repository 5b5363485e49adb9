//! Generic rigid multibody core: bodies in Euler parameters with the normalization
//! constraint, joints (spherical, revolute, fixed, ground attachments), drivers of a
//! point or a coordinate along f(t), linear spring-dampers along body-fixed axes,
//! constant loads and state-dependent force elements. [`Multibody`] implements
//! [`crate::System`].
//!
//! # Why Euler parameters as coordinates
//! The integrator assumes q̇ = v. With q = (r, p) and v = (ṙ, ṗ) that holds exactly;
//! a body-frame angular velocity ω' as velocity would need q̇ = ½ G(p)ᵀ ω' ≠ v, which
//! the crate cannot express. The price is one constraint pᵀp − 1 = 0 per body (its
//! row 2pᵀ also fills the null direction p of M_pp = 4GᵀJG) and 7 coordinates per
//! body instead of 6.
//!
//! # Tangent
//! Every block is analytic except the [`ForceElement`] hook, which the model
//! differentiates itself by central differences over the element's ≤ 28 unknowns:
//! mass 4GᵀJG; quadratic-velocity damping and stiffness of 8 ĠᵀJGṗ in closed form
//! ([`Body`]); constraint rows and their λ-stiffness from the exact quadratic forms
//! (A(p) s')_k = pᵀQ_k(s')p; spring-dampers with their geometric stiffness.
//!
//! # Signs and units
//! - Coordinates: 7 per body (r_x, r_y, r_z, p_w, p_x, p_y, p_z), r the centre of mass.
//! - Multipliers: first one per body (normalization), then the joint rows in the order
//!   added; each joint method returns the index of its first row. The constraint force
//!   on the bodies is −C_qᵀλ: for a spherical joint between a and b (rows
//!   (x_a − x_b)_k) the force on a is −λ [N], on b +λ.
//! - Joints are given in world coordinates of the reference configuration (the poses
//!   of [`Multibody::add_body`]); build the model in its assembled reference pose.

mod added_mass;
mod assemble;
mod body;
mod element;
mod expr;
mod force;
mod joints;
mod model;
mod motion;
mod quat;
mod spring;

pub use body::Body;
pub use element::{PathFn, TimeFn};
pub use force::{BodyMotion, ForceElement};
pub use model::{BodyId, Multibody, GROUND};
pub use motion::quat_mul;
pub use quat::{e_mat, from_axis_angle, g_mat, rotation};
