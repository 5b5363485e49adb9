//! The liquid's default mesh for each tank (`mesh.n[i] = 0`): the thesis's mesh for the
//! tank and the element, so that loading fluid.fmu and setting `fidelity` alone runs the
//! product's real model (a box's mesh on the truck's cylinder failed at initialization).

use crate::ancf_fidelity::Coordinates;
use crate::liquid::TankMesh;
use crate::tank::TankShape;

/// A box tank: 4 × 1 × 2 elements, the mesh DESIGN.md measured (first sloshing mode
/// within 0.3 %, 20 s of gentle forcing with det J above 0.999).
pub const BOX_MESH: [usize; 3] = [4, 1, 2];

/// The thesis's ANCF/FFR truck mesh (Sec. 4.6.2): 14 × 4 × 2 = 112 elements, 1,350
/// coordinates; its ANCF mesh of the same tank is 6 × 4 × 2 ([`TankMesh::truck`]).
pub const FFR_TRUCK_MESH: [usize; 3] = [14, 4, 2];

/// Elements (along x, across y, in depth z) for `shape` and the element `coordinates`:
/// a round tank the truck's (ANCF 6 × 4 × 2 = 48, Fig. 2.5; ANCF/FFR 14 × 4 × 2 = 112),
/// a box [`BOX_MESH`]. With ellipsoidal heads too: the thesis's rail-car mesh, 4 × 4 × 2
/// ([`TankMesh::rail_car`], Fig. 3.7), is that of its own 11.9 m car, and on fluid.fmu's
/// default tank (the truck's 5.05 m shell, 0.6 m heads) it does not settle (residual
/// 8.5 N after 200 iterations), where 6 × 4 × 2 does (weight within 7.5e-4, the heads'
/// contact; ANCF/FFR 14 × 4 × 2 alike).
pub fn default_mesh(shape: &TankShape, coordinates: Coordinates) -> [usize; 3] {
    match (shape, coordinates) {
        (TankShape::Box { .. }, _) => BOX_MESH,
        (_, Coordinates::Ancf) => TankMesh::truck().counts,
        (_, Coordinates::AncfFfr) => FFR_TRUCK_MESH,
    }
}

/// `mesh.n` with each 0 replaced by the default's count along that axis.
pub fn mesh_counts(given: [usize; 3], shape: &TankShape, coordinates: Coordinates) -> [usize; 3] {
    let default = default_mesh(shape, coordinates);
    std::array::from_fn(|i| if given[i] == 0 { default[i] } else { given[i] })
}
