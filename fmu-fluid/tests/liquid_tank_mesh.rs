//! Curved ANCF meshes of the liquid in the thesis tanks (truck: flat-ended cylinder,
//! thesis Fig. 2.5; rail tank car: ellipsoidal heads, Fig. 3.7): counts, exact volume
//! against `TankShape::liquid`, positive reference Jacobians at fills 0.1–0.9,
//! convergence under refinement, faces on the wall and the free surface, and C¹
//! continuity of the reference map across element faces.
//!
//! The tolerances are the figures measured when the meshes were written (rounded up in
//! the last digit), so a change that makes a mesh worse fails here.

use fluid::liquid::{reference_quality, Mesh, ReferenceQuality, Surface, TankFace, TankMesh};
use fluid::tank::TankShape;
use nalgebra::Vector3;

const FILLS: [f64; 5] = [0.1, 0.3, 0.5, 0.7, 0.9];

/// The mesh, its quality over 4³ Gauss points (the liquid's default order) and its
/// relative volume error V0/V − 1 against the exact liquid volume.
fn measure(shape: TankShape, fill: f64, counts: [usize; 3]) -> (Mesh, ReferenceQuality, f64) {
    let mesh = TankMesh::new(shape, fill, counts).unwrap().build().unwrap();
    let quality = reference_quality(&mesh, 4).unwrap();
    let exact = shape.liquid(fill, 1.0).unwrap().volume;
    (mesh, quality, quality.volume / exact - 1.0)
}

fn rail_shell() -> (f64, f64, f64) {
    match TankShape::rail_car() {
        TankShape::EllipsoidalEnds { radius, length, head_length } => (radius, length, head_length),
        _ => unreachable!("the rail car has ellipsoidal heads"),
    }
}

#[test]
fn thesis_truck_mesh_has_48_elements_1260_coordinates_and_the_liquid_volume() {
    let mesh = TankMesh::truck().build().unwrap();
    assert_eq!((mesh.element_count(), mesh.node_count(), mesh.coordinate_count()), (48, 105, 1260));
    let (_, q, error) = measure(TankShape::truck(), 0.5, [6, 4, 2]);
    eprintln!(
        "truck 6×4×2: volume {:.6} m³, error {error:+.3e}, det J_o {:.4}..{:.3}",
        q.volume, q.min_det, q.max_det
    );
    // Measured −6.577e-5 and 0.1035 (at the 180° patch corners, see section.rs).
    assert!(error.abs() < 6.6e-5 && q.min_det > 0.103, "{error} {}", q.min_det);
}

#[test]
fn thesis_rail_car_mesh_has_32_elements_900_coordinates_and_the_liquid_volume() {
    let mesh = TankMesh::rail_car().build().unwrap();
    assert_eq!((mesh.element_count(), mesh.node_count(), mesh.coordinate_count()), (32, 75, 900));
    let (_, q, error) = measure(TankShape::rail_car(), 0.5, [4, 4, 2]);
    eprintln!(
        "rail car 4×4×2: volume {:.6} m³, error {error:+.3e}, det J_o {:.4}..{:.3}",
        q.volume, q.min_det, q.max_det
    );
    // Measured −4.297e-4 (mostly the heads' square-root edge at the seam) and 0.0838.
    assert!(error.abs() < 4.3e-4 && q.min_det > 0.083, "{error} {}", q.min_det);
}

/// Every fill from 0.1 to 0.9 at the thesis resolutions: det J_o > 0 at every Gauss
/// point for orders 2 to 6 (the force and mass orders in use), and the volume and
/// smallest det J_o (order 4) measured per fill.
fn check_fills(shape: TankShape, counts: [usize; 3], max_error: [f64; 5], min_det: [f64; 5]) {
    for ((fill, max_error), min_det) in FILLS.into_iter().zip(max_error).zip(min_det) {
        let (mesh, q, error) = measure(shape, fill, counts);
        eprintln!(
            "fill {fill}: error {error:+.4e}, det J_o {:.4} (element {})..{:.3}",
            q.min_det, q.min_det_element, q.max_det
        );
        assert!(
            error.abs() < max_error && q.min_det > min_det,
            "fill {fill}: {error} {}",
            q.min_det
        );
        for order in 2..=6 {
            assert!(reference_quality(&mesh, order).unwrap().min_det > 0.0);
        }
    }
}

#[test]
fn truck_meshes_fills_0_1_to_0_9_are_valid_and_hold_the_liquid_volume() {
    // Measured: −7.32e-6, −2.86e-5, −6.58e-5, −7.289e-4 (the corners lifted above half
    // full, section.rs), −3.505e-4; det 0.0812 … 0.1625 (0.0966 at 0.7).
    let max_error = [7.4e-6, 2.9e-5, 6.6e-5, 7.3e-4, 3.51e-4];
    check_fills(TankShape::truck(), [6, 4, 2], max_error, [0.081, 0.090, 0.103, 0.096, 0.162]);
}

#[test]
fn rail_car_meshes_fills_0_1_to_0_9_are_valid_and_hold_the_liquid_volume() {
    // Measured: −6.58e-5, −2.104e-4, −4.297e-4, −1.3516e-3 (the corners lifted above
    // half full, section.rs), −1.4271e-3 (the coarse 4 × 2 section cannot follow the
    // heads' √ profile at the seam; fills 0.7 and 0.9 are over 0.1 %); det 0.0656 … 0.1317.
    let max_error = [6.6e-5, 2.11e-4, 4.3e-4, 1.352e-3, 1.428e-3];
    check_fills(TankShape::rail_car(), [4, 4, 2], max_error, [0.065, 0.073, 0.083, 0.078, 0.131]);
}

/// Flat ends: the volume error is the cross-section's, whose cubic edges follow the
/// arcs to O(h⁴) in area, so halving the elements divides it by 16.
#[test]
fn truck_volume_converges_as_h4() {
    let (_, _, coarse) = measure(TankShape::truck(), 0.5, [6, 4, 2]);
    let (_, q, fine) = measure(TankShape::truck(), 0.5, [12, 8, 4]);
    eprintln!(
        "6×4×2 {coarse:+.4e}, 12×8×4 {fine:+.4e} (ratio {:.2}), det J_o {:.4}",
        coarse / fine,
        q.min_det
    );
    // Measured −4.124e-6, ratio 15.95; min det J_o halves with h (0.0520).
    assert!(fine.abs() < 4.2e-6 && coarse / fine > 15.9 && q.min_det > 0.052);
}

/// Heads: the square-root profile at the seam limits the order, but doubling the
/// elements still cuts the error by 60.
#[test]
fn rail_car_volume_converges_under_refinement() {
    let (_, _, coarse) = measure(TankShape::rail_car(), 0.5, [4, 4, 2]);
    let (_, q, fine) = measure(TankShape::rail_car(), 0.5, [8, 8, 4]);
    eprintln!("4×4×2 {coarse:+.4e}, 8×8×4 {fine:+.4e}, det J_o {:.4}", q.min_det);
    // Measured +6.784e-6 and 0.0320.
    assert!(fine.abs() < 6.8e-6 && fine.abs() < coarse.abs() / 60.0 && q.min_det > 0.032);
}

/// Offset of a point from the surface a boundary face lies on \[m\]: radial for shell
/// faces, axial for flat ends, vertical for the free surface, and for the heads the
/// ellipsoid's level set (√((u/a)² + (ρ/R)²) − 1) · a with u = |x| − L/2, which is the
/// normal distance to first order near the seam (the head is tangent to the shell
/// there, so the axial offset would blow a radial error up without bound).
fn offset(shape: TankShape, fill: f64, face: &TankFace, p: &Vector3<f64>) -> f64 {
    let rho = p.y.hypot(p.z);
    if face.surface == Surface::FreeSurface {
        return p.z - shape.free_surface_height(fill);
    }
    match (face.axis, shape) {
        (0, TankShape::Cylinder { length, .. }) => p.x.abs() - 0.5 * length,
        (0, TankShape::EllipsoidalEnds { radius, length, head_length }) => {
            let beyond = (p.x.abs() - 0.5 * length).max(0.0) / head_length;
            (beyond.hypot(rho / radius) - 1.0) * head_length
        }
        _ => rho - 0.5 * shape.height(),
    }
}

/// The parent point (s, t) of face `face` in its two free directions.
fn face_point(face: &TankFace, s: f64, t: f64) -> Vector3<f64> {
    let mut xi = Vector3::zeros();
    xi[face.axis] = face.side as f64;
    let (b, c) = ((face.axis + 1) % 3, (face.axis + 2) % 3);
    xi[b] = s;
    xi[c] = t;
    xi
}

/// Over 7 × 7 points of every boundary face: the largest offset outward (through the
/// wall or above the free surface) and inward \[m\], and the largest |offset| at nodes.
fn max_offsets(shape: TankShape, fill: f64, counts: [usize; 3]) -> (f64, f64, f64) {
    let tank = TankMesh::new(shape, fill, counts).unwrap();
    let mesh = tank.build().unwrap();
    let (mut outward, mut inward, mut nodes) = (0.0_f64, 0.0_f64, 0.0_f64);
    for face in tank.boundary_faces() {
        let element = &mesh.classes()[mesh.class_of(face.element)];
        for i in 0..7 {
            for j in 0..7 {
                let (s, t) = (i as f64 / 3.0 - 1.0, j as f64 / 3.0 - 1.0);
                let d = offset(shape, fill, &face, &element.position(&face_point(&face, s, t)));
                outward = outward.max(d);
                inward = inward.max(-d);
                if s.abs() == 1.0 && t.abs() == 1.0 {
                    nodes = nodes.max(d.abs());
                }
            }
        }
    }
    (outward, inward, nodes)
}

#[test]
fn boundary_faces_are_the_free_surface_on_top_and_the_wall_elsewhere() {
    let tank = TankMesh::truck();
    let faces = tank.boundary_faces();
    let free = faces.iter().filter(|f| f.surface == Surface::FreeSurface).count();
    // 6 × 4 on top; 6 × 4 bottom, 2 × 6 × 2 sides, 2 × 4 × 2 ends on the wall.
    assert_eq!((free, faces.len() - free), (24, 64));
    for (name, shape, counts) in
        [("truck", TankShape::truck(), [6, 4, 2]), ("rail car", TankShape::rail_car(), [4, 4, 2])]
    {
        for fill in [0.1, 0.5, 0.9] {
            let (outward, inward, nodes) = max_offsets(shape, fill, counts);
            eprintln!(
                "{name} fill {fill}: face points up to {outward:.2e} m outside, \
                 {inward:.2e} m inside; nodes {nodes:.1e} m"
            );
            // Nodes sit on their surfaces to rounding. Between nodes the truck's cubic
            // arcs stay inside (measured ≤ 3.27e-4 m at fill 0.9); the rail car's head
            // faces overshoot the √ profile at the seam by up to 3.21e-2 m outside
            // (fill 0.9; 1.83e-2 m at 0.5), the price of their area-matched slopes.
            let (max_out, max_in) =
                if name == "truck" { (1e-15, 3.3e-4) } else { (3.22e-2, 2.76e-2) };
            assert!(nodes < 1e-14, "{name} {fill}: {nodes}");
            assert!(outward < max_out && inward < max_in, "{name} {fill}: {outward} {inward}");
        }
    }
}

/// Neighbours share nodal positions and slopes: X and its in-face derivatives agree
/// at every point of a shared face (the face field depends on the face's nodes only),
/// and the whole J_o = ∂X/∂x agrees at the shared nodes (the ANCF brick's gradient
/// continuity; the normal derivative between nodes also sees the far face's nodes).
#[test]
fn reference_map_is_continuous_across_faces_with_shared_nodal_gradients() {
    let tank = TankMesh::new(TankShape::rail_car(), 0.7, [4, 4, 2]).unwrap();
    let mesh = tank.build().unwrap();
    let element = |i, j, k| &mesh.classes()[mesh.class_of(tank.element(i, j, k))];
    let (mut face_jump, mut node_jump) = (0.0_f64, 0.0_f64);
    for (axis, step) in [(0, [1, 0, 0]), (1, [0, 1, 0]), (2, [0, 0, 1])] {
        for k in 0..2 - step[2] {
            for j in 0..4 - step[1] {
                for i in 0..4 - step[0] {
                    let (a, b) = (element(i, j, k), element(i + step[0], j + step[1], k + step[2]));
                    for (s, t) in [(0.3, -0.6), (1.0, -1.0), (-1.0, 1.0)] {
                        let (mut here, mut there) = (Vector3::repeat(s), Vector3::repeat(s));
                        here[(axis + 2) % 3] = t;
                        there[(axis + 2) % 3] = t;
                        here[axis] = 1.0;
                        there[axis] = -1.0;
                        let (ja, jb) = (a.jacobian(&here), b.jacobian(&there));
                        let mut jump = (a.position(&here) - b.position(&there)).norm();
                        for c in [(axis + 1) % 3, (axis + 2) % 3] {
                            jump = jump.max((ja.column(c) - jb.column(c)).norm());
                        }
                        face_jump = face_jump.max(jump);
                        if s.abs() == 1.0 {
                            node_jump = node_jump.max((ja - jb).norm());
                        }
                    }
                }
            }
        }
    }
    eprintln!("largest jump across a face: X and in-face J_o {face_jump:.1e}, J_o at nodes {node_jump:.1e}");
    assert!(face_jump < 1e-13 && node_jump < 1e-13);
}

#[test]
fn unsupported_tanks_fills_and_counts_are_refused() {
    let boxed = TankShape::Box { length: 1.0, width: 1.0, height: 1.0 };
    assert!(TankMesh::new(boxed, 0.5, [2, 2, 2]).is_err());
    for fill in [0.0, 1.0, -0.1, f64::NAN] {
        assert!(TankMesh::new(TankShape::truck(), fill, [6, 4, 2]).is_err());
    }
    assert!(TankMesh::new(TankShape::truck(), 0.5, [6, 1, 2]).is_err());
    assert!(TankMesh::new(TankShape::rail_car(), 0.5, [1, 4, 2]).is_err());
    let (r, l, _) = rail_shell();
    assert!(TankMesh::new(TankShape::Cylinder { radius: r, length: l }, 0.5, [1, 2, 1]).is_ok());
}

/// Coarse and lopsided sections (one element deep, three deep in three across) at
/// fills 0.05, 0.15, …, 0.95: no element inverts, even at 6³ Gauss points (the mass order of
/// curved elements), whose points sit closest to the patch's 180° corners.
#[test]
fn coarse_sections_never_invert_from_fill_0_05_to_0_95() {
    let mut worst = f64::INFINITY;
    for shape in [TankShape::truck(), TankShape::rail_car()] {
        for counts in [[2, 2, 1], [2, 3, 3]] {
            for fill in (0..10).map(|f| 0.05 + f as f64 * 0.1) {
                let mesh = TankMesh::new(shape, fill, counts).unwrap().build().unwrap();
                worst = worst.min(reference_quality(&mesh, 6).unwrap().min_det);
            }
        }
    }
    eprintln!("smallest det J_o at 6³ points: {worst:.6}");
    // Measured 0.023284 (rail car, 2 × 3 × 3, fill 0.05).
    assert!(worst > 0.0232);
}
