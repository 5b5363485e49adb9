//! ANCF solid elements of the liquid (thesis Sec. 2.3, Appendix C).
//!
//! The fully parameterized 8-node brick of Olshevskiy, Dmitrochenko & Kim (2014): 12
//! coordinates per node (r, r_x, r_y, r_z), 96 per element, 32 scalar shape functions
//! with S = \[s_1 I3, …, s_32 I3\]. Every matrix of the element is (scalar 32×32) ⊗ I3,
//! so only the scalar parts are stored.
//!
//! - [`shape`]: the scalar shape functions, node order and index conventions.
//! - [`geometry`]: the coordinate layout, r = S e, ∂r/∂x, and the curved reference
//!   configuration e_o with J_o = ∂X/∂x (Sec. 2.4).
//! - [`GaussLegendre`]: the rules (shared with the tank, `crate::quadrature`).
//! - [`ElementQuadrature`]: shape data cached at the Gauss points, volume, M̄, m̂, det J.
//! - [`lanes`]: the points packed for the vectorized force loops.
//! - [`kron_apply`], [`kron_vector`]: Kronecker products with M̄ and m̂.

mod element_quadrature;
mod error;
pub mod geometry;
mod kron;
pub mod lanes;
pub mod shape;
#[cfg(test)]
mod tests;

pub use crate::quadrature::{GaussLegendre, MAX_GAUSS_POINTS};
pub use element_quadrature::{cofactor, ElementQuadrature, QuadraturePoint, ScalarMassMatrix};
pub use error::AncfError;
pub use geometry::{
    affine_map, coordinate_index, coordinate_matrix, node_coordinates, pack_nodes,
    ElementCoordinates, NodeCoordinates, ReferenceElement,
};
pub use kron::{kron_apply, kron_vector};
pub use shape::{
    shape_functions, shape_gradients, shape_index, shape_values_and_gradients, ShapeGradients,
    ShapeValues, COORDINATE_COUNT, NODE_COUNT, NODE_PARENT_COORDINATES, SHAPE_COUNT,
};
