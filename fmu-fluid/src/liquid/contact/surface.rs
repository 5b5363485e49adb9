//! The liquid's boundary surface and its contact points, found from the connectivity
//! alone so that any mesh works (box meshes, curved tank meshes).
//!
//! A face of a brick is the four nodes with parent coordinate ξ_a = ±1 (a = 0, 1, 2).
//! A face shared by two elements is interior; a face that belongs to one element only
//! is on the boundary (free surface and wetted walls alike: the free surface simply
//! never penetrates). Faces are compared by their sorted global node numbers.
//!
//! Each boundary face carries n×n Gauss points in its two parent directions, with
//! shape values S(ξ_p) and the reference area weight w_p = w_i w_j |∂X/∂ξ_b × ∂X/∂ξ_c|
//! \[m²\] (X = S e_o). Forces are tractions per reference area: F_p = w_p t(r_p, ṙ_p).
//! That makes the contact stiffness a material property of the wall (Pa/m^1.5), the
//! same for any face order or mesh size, and Σ w_p is the wetted area. The reference
//! rather than the current area keeps F_p a function of r_p and ṙ_p only; the two
//! differ by the surface strain, which the bulk penalty keeps at p/k ≈ 1e-4.

use std::collections::HashMap;

use nalgebra::Vector3;

use crate::ancf::{
    shape_functions, GaussLegendre, ShapeValues, NODE_COUNT, NODE_PARENT_COORDINATES,
};
use crate::liquid::error::LiquidError;
use crate::liquid::mesh::Mesh;

/// A boundary face: element, parent axis a (0 ξ, 1 η, 2 ζ) and side (±1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundaryFace {
    pub element: usize,
    pub axis: usize,
    pub side: i8,
}

/// A contact point on a boundary face.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPoint {
    /// The element the point lies on.
    pub element: usize,
    /// Parent coordinates ξ_p (one of them ±1).
    pub parent: Vector3<f64>,
    /// Shape values s_i(ξ_p).
    pub values: ShapeValues,
    /// Reference area weight w_p \[m²\].
    pub weight: f64,
    /// Reference gap g_p ≥ 0 \[m\]: how far the point lies outside the tank in the
    /// reference configuration ([`super::set::Contact::new`]).
    pub gap: f64,
}

/// The local node numbers (0..8) of the face ξ_axis = side.
fn face_nodes(axis: usize, side: i8) -> [usize; 4] {
    let mut out = [0; 4];
    let on_face = (0..NODE_COUNT).filter(|&k| NODE_PARENT_COORDINATES[k][axis] == f64::from(side));
    for (slot, k) in out.iter_mut().zip(on_face) {
        *slot = k;
    }
    out
}

/// The faces of `mesh` that belong to one element only.
pub fn boundary_faces(mesh: &Mesh) -> Vec<BoundaryFace> {
    let mut count: HashMap<[usize; 4], usize> = HashMap::new();
    let key = |el: usize, axis: usize, side: i8| {
        let nodes = mesh.element_nodes(el);
        let mut k = face_nodes(axis, side).map(|l| nodes[l]);
        k.sort_unstable();
        k
    };
    let all = || {
        (0..mesh.element_count()).flat_map(|el| {
            (0..3).flat_map(move |axis| {
                [-1i8, 1].map(|side| BoundaryFace { element: el, axis, side })
            })
        })
    };
    for f in all() {
        *count.entry(key(f.element, f.axis, f.side)).or_default() += 1;
    }
    all().filter(|f| count[&key(f.element, f.axis, f.side)] == 1).collect()
}

/// n×n Gauss points on every boundary face of `mesh`, grouped by element (ascending).
/// Points of zero reference area (collapsed faces) are dropped.
pub fn contact_points(mesh: &Mesh, order: usize) -> Result<Vec<ContactPoint>, LiquidError> {
    let rule = GaussLegendre::new(order).ok_or_else(|| {
        LiquidError::InvalidParameter(format!("no Gauss rule with {order} points"))
    })?;
    let mut points = Vec::new();
    for face in boundary_faces(mesh) {
        let reference = &mesh.classes()[mesh.class_of(face.element)];
        let (b, c) = ((face.axis + 1) % 3, (face.axis + 2) % 3);
        for (xb, wb) in rule.iter() {
            for (xc, wc) in rule.iter() {
                let mut parent = Vector3::zeros();
                parent[face.axis] = f64::from(face.side);
                parent[b] = xb;
                parent[c] = xc;
                // ∂X/∂ξ_β = J_o e_β · dim_β / 2 (x_β = dim_β ξ_β / 2).
                let (j, dims) = (reference.jacobian(&parent), reference.dims());
                let tb = j.column(b) * (0.5 * dims[b]);
                let tc = j.column(c) * (0.5 * dims[c]);
                let weight = wb * wc * tb.cross(&tc).norm();
                if weight > 0.0 {
                    let values = shape_functions(dims, &parent);
                    points.push(ContactPoint {
                        element: face.element,
                        parent,
                        values,
                        weight,
                        gap: 0.0,
                    });
                }
            }
        }
    }
    Ok(points)
}
