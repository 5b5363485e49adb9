//! Curved ANCF meshes of the liquid in a partly filled round tank at rest: the body
//! below the flat free surface of a flat-ended cylinder (the truck tank, thesis
//! Sec. 2.3, Figs. 2.4–2.5) or of a cylinder with half-ellipsoid heads (the rail tank
//! car, Sec. 3.2.2, Figs. 3.5–3.7).
//!
//! The reference configuration comes from a map X(x_s) of a straight block of
//! n_x × n_y × n_z equal bricks (a, b, c): across, a smooth Coons patch of the circular
//! segment (`section.rs`); along x, plain planes, with the end layer stretched to the
//! head surface (`axial.rs`). Each node gets X and ∂X/∂x_s from that map, so
//! neighbouring elements share positions and slopes at their nodes (the ANCF brick's
//! gradient continuity), and elements follow the wall and the free surface to the
//! accuracy of their cubic edges: half full, the volume is off by −6.6e-5 (truck,
//! 6 × 4 × 2) and −4.3e-4 (rail car, 4 × 4 × 2), falling as h⁴ for the cylinder
//! (tests/liquid_tank_mesh.rs has the figures for fills 0.1–0.9).
//!
//! det J_o vanishes exactly at the two cross-section nodes where the patch has a 180°
//! corner (see `section.rs`), so the smallest det J_o at a Gauss point, next to them,
//! is about 0.1 at 4³ points and falls like h under refinement; everywhere else the
//! elements are near the straight brick (det J_o ≈ 1, at most about 2).
//!
//! Nodes are numbered i + (n_x+1)(j + (n_y+1)k), i along x, j across (y), k up (z), the
//! elements likewise, as in [`super::BoxMesh`].

mod axial;
mod section;

use nalgebra::{Matrix3, Vector3};

use self::axial::{Axial, AxialPoint, SectionNode};
use self::section::{SectionPoint, Segment};
use super::{LiquidError, Mesh, NODE_DOFS};
use crate::ancf::{ElementQuadrature, NodeCoordinates, NODE_COUNT};
use crate::tank::TankShape;

/// Offsets (i, j, k) of the 8 brick nodes in the order of
/// [`crate::ancf::NODE_PARENT_COORDINATES`] (as in the box mesh).
const BRICK_OFFSETS: [[usize; 3]; NODE_COUNT] =
    [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]];

/// Gauss points per direction at which [`TankMesh::build`] checks det J_o > 0: the
/// liquid's default for the penalty and viscous forces (`LiquidParams`).
pub const CHECK_ORDER: usize = 4;

/// The liquid of a round tank filled to `fill`, meshed `counts` = (n_x along the tank,
/// n_y across, n_z in depth) curved bricks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankMesh {
    /// `Cylinder` or `EllipsoidalEnds` (a `Box` tank is a [`super::BoxMesh`]).
    pub shape: TankShape,
    /// Depth over tank height, in (0, 1); tested from 0.1 to 0.9.
    pub fill: f64,
    /// Elements (n_x, n_y, n_z): n_y ≥ 2, n_z ≥ 1, n_x ≥ 1 (≥ 2 with heads, one end
    /// layer per head).
    pub counts: [usize; 3],
}

/// Which surface a boundary face of the liquid lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    /// Wetted tank wall: shell, flat end or head.
    Wall,
    /// The at-rest free surface z = z_s.
    FreeSurface,
}

/// A boundary face: element, parent axis (0 ξ ~ x, 1 η ~ y, 2 ζ ~ z), side ±1, and the
/// surface it lies on (the same (element, axis, side) as the contact module's faces).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TankFace {
    pub element: usize,
    pub axis: usize,
    pub side: i8,
    pub surface: Surface,
}

/// Reference volume and element shape of a mesh, over its Gauss points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceQuality {
    /// V0 = Σ ∫ det J_o dV \[m³\].
    pub volume: f64,
    /// Smallest det J_o at a Gauss point \[1\] and the element where it is.
    pub min_det: f64,
    pub min_det_element: usize,
    /// Largest det J_o at a Gauss point \[1\].
    pub max_det: f64,
}

impl TankMesh {
    /// A checked mesh description; fails on a `Box`, a fill outside (0, 1) or counts
    /// below the minimum.
    pub fn new(shape: TankShape, fill: f64, counts: [usize; 3]) -> Result<TankMesh, LiquidError> {
        let invalid = |why: &str| Err(LiquidError::InvalidMesh(format!("tank mesh: {why}")));
        shape.validate().map_err(|e| LiquidError::InvalidMesh(e.to_string()))?;
        let min_along = match shape {
            TankShape::Cylinder { .. } => 1,
            TankShape::EllipsoidalEnds { .. } => 2,
            TankShape::Box { .. } => return invalid("a box tank is meshed by BoxMesh"),
        };
        if !(fill > 0.0 && fill < 1.0) {
            return invalid(&format!("fill {fill} is not in (0, 1)"));
        }
        let [nx, ny, nz] = counts;
        if nx < min_along || ny < 2 || nz < 1 {
            return invalid(&format!("counts {counts:?} below ({min_along}, 2, 1)"));
        }
        Ok(TankMesh { shape, fill, counts })
    }

    /// The thesis truck mesh (Sec. 2.3, Fig. 2.5): `TankShape::truck()` half full,
    /// 6 × 4 × 2 = 48 elements, 7 × 5 × 3 = 105 nodes, 1,260 coordinates.
    pub fn truck() -> TankMesh {
        TankMesh { shape: TankShape::truck(), fill: 0.5, counts: [6, 4, 2] }
    }

    /// The thesis rail tank car mesh (Sec. 3.2.2, Fig. 3.7): `TankShape::rail_car()`
    /// half full, 4 × 4 × 2 = 32 elements (8 in the cross-section, Fig. 3.5), 75 nodes,
    /// 900 coordinates.
    pub fn rail_car() -> TankMesh {
        TankMesh { shape: TankShape::rail_car(), fill: 0.5, counts: [4, 4, 2] }
    }

    /// Nodes along x, y, z.
    pub fn node_counts(&self) -> [usize; 3] {
        self.counts.map(|c| c + 1)
    }

    /// Node number of grid node (i, j, k), i fastest.
    pub fn node(&self, i: usize, j: usize, k: usize) -> usize {
        let [nx, ny, _] = self.node_counts();
        i + nx * (j + ny * k)
    }

    /// Element number of grid element (i, j, k), i fastest.
    pub fn element(&self, i: usize, j: usize, k: usize) -> usize {
        let [nx, ny, _] = self.counts;
        i + nx * (j + ny * k)
    }

    fn radius(&self) -> f64 {
        0.5 * self.shape.height()
    }

    fn segment(&self) -> Segment {
        Segment::new(self.radius(), self.fill, self.counts[1], self.counts[2])
    }

    fn axial(&self) -> Axial {
        match self.shape {
            TankShape::EllipsoidalEnds { radius, length, head_length } => {
                Axial::heads(length, head_length, radius, self.counts[0])
            }
            TankShape::Cylinder { length, .. } | TankShape::Box { length, .. } => {
                Axial::flat(length, self.counts[0])
            }
        }
    }

    /// Straight element dimensions (a, b, c) \[m\]: a = Δ (the axial spacing), and b, c
    /// the sides of a rectangle of the segment's area A and depth h split n_y × n_z
    /// (b = A/(h n_y), c = h/n_z), so that det J_o averages about 1.
    pub fn element_dims(&self) -> Vector3<f64> {
        let segment = self.segment();
        let [_, ny, nz] = self.counts.map(|c| c as f64);
        let depth = segment.depth();
        Vector3::new(self.axial().spacing(), segment.area() / (depth * ny), depth / nz)
    }

    /// The mesh: reference coordinates from the map, every element its own class.
    /// Fails if det J_o ≤ 0 at one of the [`CHECK_ORDER`]³ Gauss points of an element.
    pub fn build(&self) -> Result<Mesh, LiquidError> {
        let dims = self.element_dims();
        let reference = self.reference_coordinates(&dims);
        let connectivity = self.connectivity();
        let mesh = Mesh::new(reference, connectivity.clone(), &vec![dims; connectivity.len()])?;
        reference_quality(&mesh, CHECK_ORDER)?;
        Ok(mesh)
    }

    /// The 12 reference coordinates of every node.
    fn reference_coordinates(&self, dims: &Vector3<f64>) -> Vec<f64> {
        let [nx, ny, nz] = self.node_counts();
        let (segment, axial) = (self.segment(), self.axial());
        let mut reference = vec![0.0; NODE_DOFS * nx * ny * nz];
        for k in 0..nz {
            for j in 0..ny {
                let node = SectionNode { j, k, counts: [self.counts[1], self.counts[2]] };
                let point = segment.at(j as f64 / (ny - 1) as f64, k as f64 / (nz - 1) as f64);
                for i in 0..nx {
                    let x = axial.at(i, self.counts[0], node, &segment, &point);
                    let nodal = self.node_coordinates(dims, &point, &x);
                    let slot = &mut reference[NODE_DOFS * self.node(i, j, k)..][..NODE_DOFS];
                    slot[..3].copy_from_slice(nodal.position.as_slice());
                    slot[3..].copy_from_slice(nodal.gradient.as_slice());
                }
            }
        }
        reference
    }

    /// X and ∂X/∂x_s of one node from its section point and its x-part. u ∈ [0, 1] spans
    /// n_y b of the straight y_s, so ∂/∂y_s = (∂/∂u)/(n_y b), and likewise for v and z_s.
    fn node_coordinates(
        &self,
        dims: &Vector3<f64>,
        point: &SectionPoint,
        x: &AxialPoint,
    ) -> NodeCoordinates {
        let to_y = 1.0 / (self.counts[1] as f64 * dims[1]);
        let to_z = 1.0 / (self.counts[2] as f64 * dims[2]);
        let r_y = Vector3::new(x.du, point.du.x, point.du.y) * to_y;
        let r_z = Vector3::new(x.dv, point.dv.x, point.dv.y) * to_z;
        NodeCoordinates {
            position: Vector3::new(x.x, point.position.x, point.position.y),
            gradient: Matrix3::from_columns(&[Vector3::x() * x.dx_dstraight, r_y, r_z]),
        }
    }

    fn connectivity(&self) -> Vec<[usize; NODE_COUNT]> {
        let [nx, ny, nz] = self.counts;
        let mut connectivity = Vec::with_capacity(nx * ny * nz);
        for ez in 0..nz {
            for ey in 0..ny {
                for ex in 0..nx {
                    connectivity.push(
                        BRICK_OFFSETS.map(|[di, dj, dk]| self.node(ex + di, ey + dj, ez + dk)),
                    );
                }
            }
        }
        connectivity
    }

    /// The faces on the boundary of the block: the top layer's ζ = +1 faces on the free
    /// surface, all others (bottom, sides, ends) on the wall.
    pub fn boundary_faces(&self) -> Vec<TankFace> {
        let [nx, ny, nz] = self.counts;
        let mut faces = Vec::new();
        for ez in 0..nz {
            for ey in 0..ny {
                for ex in 0..nx {
                    let element = self.element(ex, ey, ez);
                    let grid = [ex, ey, ez];
                    for (axis, &n) in self.counts.iter().enumerate() {
                        for (side, at_end) in [(-1, grid[axis] == 0), (1, grid[axis] + 1 == n)] {
                            if at_end {
                                let top = axis == 2 && side == 1;
                                let surface =
                                    if top { Surface::FreeSurface } else { Surface::Wall };
                                faces.push(TankFace { element, axis, side, surface });
                            }
                        }
                    }
                }
            }
        }
        faces
    }
}

/// Volume and det J_o range of `mesh` over `order`³ Gauss points per element; fails
/// (with the element) where det J_o ≤ 0.
pub fn reference_quality(mesh: &Mesh, order: usize) -> Result<ReferenceQuality, LiquidError> {
    let mut quality = ReferenceQuality {
        volume: 0.0,
        min_det: f64::INFINITY,
        min_det_element: 0,
        max_det: f64::NEG_INFINITY,
    };
    for el in 0..mesh.element_count() {
        let class = &mesh.classes()[mesh.class_of(el)];
        let points = ElementQuadrature::new(class, order)
            .map_err(|e| LiquidError::InvalidMesh(format!("element {el}: {e}")))?;
        quality.volume += points.reference_volume();
        for p in points.points() {
            if p.det_j_o < quality.min_det {
                quality.min_det = p.det_j_o;
                quality.min_det_element = el;
            }
            quality.max_det = quality.max_det.max(p.det_j_o);
        }
    }
    Ok(quality)
}
