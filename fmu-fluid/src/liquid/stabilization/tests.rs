use nalgebra::{Matrix3, Rotation3, Vector3};

use super::*;
use crate::liquid::{BoxMesh, TankMesh};

/// ½ dᵀ K d over its size ½ max|K| |d|² (rounding: 1e-16).
fn relative_energy(k: &Mat<f64>, d: &ElementCoordinates) -> f64 {
    let k_max = (0..COORDINATE_COUNT)
        .flat_map(|i| (0..COORDINATE_COUNT).map(move |j| (i, j)))
        .map(|(i, j)| k[(i, j)].abs())
        .fold(0.0, f64::max);
    energy(k, d) / (0.5 * k_max * d.norm_squared())
}

/// An element's energy ½ dᵀ K d.
fn energy(k: &Mat<f64>, d: &ElementCoordinates) -> f64 {
    let mut u = 0.0;
    for i in 0..COORDINATE_COUNT {
        for j in 0..COORDINATE_COUNT {
            u += 0.5 * d[i] * k[(i, j)] * d[j];
        }
    }
    u
}

/// The element coordinates of the motion x ↦ a(x) applied to the reference `e_o`:
/// positions mapped, gradients by the map's (constant) Jacobian `jac`.
fn mapped(
    e_o: &ElementCoordinates,
    a: impl Fn(Vector3<f64>) -> Vector3<f64>,
    jac: Matrix3<f64>,
) -> ElementCoordinates {
    let mut e = *e_o;
    for k in 0..NODE_COUNT {
        let set = |e: &mut ElementCoordinates, s: usize, v: Vector3<f64>| {
            let at = 3 * shape_index(k, s);
            e.as_mut_slice()[at..at + 3].copy_from_slice(v.as_slice());
        };
        set(&mut e, 0, a(slot(e_o, k, 0)));
        for s in 1..4 {
            set(&mut e, s, jac * slot(e_o, k, s));
        }
    }
    e
}

/// A curved element of the truck mesh (next to the wall) and the box's straight one,
/// with their quadratures.
fn elements() -> Vec<(ElementCoordinates, ElementQuadrature)> {
    let truck =
        TankMesh::new(crate::tank::TankShape::truck(), 0.5, [2, 4, 2]).unwrap().build().unwrap();
    let block = BoxMesh::in_box_tank(1.0, 1.0, 1.0, 0.5, [2, 1, 2]).build().unwrap();
    [truck, block]
        .iter()
        .map(|mesh| {
            let mut e = ElementCoordinates::zeros();
            mesh.gather(0, mesh.reference(), &mut e);
            let q = ElementQuadrature::new(&mesh.classes()[mesh.class_of(0)], 4).unwrap();
            (e, q)
        })
        .collect()
}

#[test]
fn both_penalties_vanish_for_rigid_motions() {
    let no_walls = [&[][..]; NODE_COUNT];
    for (e_o, q) in elements() {
        let node = node_rotation_matrix(&q, &e_o, &no_walls).unwrap();
        let hourglass = hourglass_matrix(&q, &e_o).unwrap();
        let shift = Vector3::new(0.3, -0.2, 0.1);
        let translated = mapped(&e_o, |x| x + shift, Matrix3::identity()) - e_o;
        // A small turn (the linear penalties are exact for the infinitesimal one) and a
        // finite one (the hourglass measure commutes with any rotation).
        let small = Vector3::new(1e-6, -2e-6, 3e-6).cross_matrix();
        let turned = mapped(&e_o, |x| x + small * x, Matrix3::identity() + small) - e_o;
        let big = *Rotation3::from_euler_angles(0.4, -0.3, 0.9).matrix();
        let rotated = mapped(&e_o, |x| big * x, big) - e_o;
        for (name, k) in [("node rotation", &node), ("hourglass", &hourglass)] {
            for (motion, d) in [("translation", &translated), ("small turn", &turned)] {
                let u = relative_energy(k, d);
                assert!(u.abs() < 1e-14, "{name}, {motion}: {u:e}");
            }
        }
        let u = relative_energy(&hourglass, &rotated);
        assert!(u.abs() < 1e-14, "hourglass, finite turn: {u:e}");
    }
}

#[test]
fn the_hourglass_penalty_vanishes_for_linear_fields_and_not_for_an_hourglass() {
    for (e_o, q) in elements() {
        let k = hourglass_matrix(&q, &e_o).unwrap();
        let a = Matrix3::new(0.1, 0.02, -0.03, 0.04, -0.05, 0.06, 0.07, 0.08, 0.02);
        let linear = mapped(&e_o, |x| x + a * x, Matrix3::identity() + a) - e_o;
        let u = relative_energy(&k, &linear);
        assert!(u.abs() < 1e-14, "{u:e}");
        // x displacements ±1 mm in the ξηζ pattern.
        let mut d = ElementCoordinates::zeros();
        for (n, s) in NODE_PARENT_COORDINATES.iter().enumerate() {
            d[3 * shape_index(n, 0)] = 1e-3 * s[0] * s[1] * s[2];
        }
        let u = relative_energy(&k, &d);
        assert!(u > 1e-2, "{u:e}");
    }
}

#[test]
fn the_node_rotation_penalty_holds_one_node_turning_alone() {
    let no_walls = [&[][..]; NODE_COUNT];
    for (e_o, q) in elements() {
        let k = node_rotation_matrix(&q, &e_o, &no_walls).unwrap();
        // Node 0's gradients turned by 1 mrad about z, nothing else: V/8 |skew|² k/2.
        let turn = Vector3::new(0.0, 0.0, 1e-3).cross_matrix();
        let mut d = ElementCoordinates::zeros();
        for s in 1..4 {
            let at = 3 * shape_index(0, s);
            d.as_mut_slice()[at..at + 3].copy_from_slice((turn * slot(&e_o, 0, s)).as_slice());
        }
        let expected = 0.5 * 2.0 * 1e-6 * volume(&q) / 8.0;
        assert!(
            (energy(&k, &d) / expected - 1.0).abs() < 1e-12,
            "{} vs {expected}",
            energy(&k, &d)
        );
    }
}

/// A node sliding along the truck's shell with its gradients turned with the wall
/// (what contact makes it do) is not penalized; the same slide with the gradients
/// left alone is, by the turn it missed, (V/8) (s/R)².
#[test]
fn a_node_sliding_along_a_curved_wall_turns_with_it_unpenalized() {
    let shape = crate::tank::TankShape::truck();
    let crate::tank::TankShape::Cylinder { radius, .. } = shape else { unreachable!() };
    let bottom = Vector3::new(0.0, 0.0, -radius);
    let walls = walls_at(&shape, &bottom, ON_WALL);
    assert_eq!(walls.len(), 1);
    let expected = Matrix3::new(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0) / radius;
    assert!((walls[0].shape_operator - expected).amax() < 1e-8, "{}", walls[0].shape_operator);
    let (e_o, q) = elements().swap_remove(1);
    let mut node_walls = [&[][..]; NODE_COUNT];
    node_walls[0] = walls.as_slice();
    let k = node_rotation_matrix(&q, &e_o, &node_walls).unwrap();
    // Slide 1 mm along +y at the bottom: the normal turns about x by s / R.
    let slide = 1e-3;
    let mut d = ElementCoordinates::zeros();
    d[3 * shape_index(0, 0) + 1] = slide;
    let bare = energy(&k, &d);
    let turn = Vector3::new(slide / radius, 0.0, 0.0).cross_matrix();
    for s in 1..4 {
        let at = 3 * shape_index(0, s);
        d.as_mut_slice()[at..at + 3].copy_from_slice((turn * slot(&e_o, 0, s)).as_slice());
    }
    // What is left is the element's own turn w_c from the one node's slide, ΔF_c =
    // s ŷ ⊗ b_0, so w_c = ½ s (−b_0,z, 0, b_0,x): all of it at the seven nodes off the
    // wall, its spin about the wall's normal −ẑ at node 0.
    let (_, b) = centre_gradients(&e_o).unwrap();
    let w_c_squared = 0.25 * slide * slide * (b[0][0].powi(2) + b[0][2].powi(2));
    let spin_squared = 0.25 * slide * slide * b[0][0].powi(2);
    let residual = 0.5 * 2.0 * volume(&q) / 8.0 * (7.0 * w_c_squared + spin_squared);
    let turned = energy(&k, &d);
    assert!((turned / residual - 1.0).abs() < 1e-9, "{turned:e} vs {residual:e}");
    let missed = volume(&q) / 8.0 * (slide / radius).powi(2);
    assert!(((bare - turned) / missed - 1.0).abs() < 1e-9, "{bare:e} − {turned:e} vs {missed:e}");
}

/// A rigid turn of the truck's wall element about the tank's axis (how the liquid's
/// surface tilts under a steady lateral load) is not penalized: its wall nodes slide
/// along the shell and their gradients turn with it. About a parallel axis 0.1 m off,
/// the wall nodes' slides no longer match their turn, and it is.
#[test]
fn a_wall_element_turning_about_the_tank_axis_is_unpenalized() {
    let shape = crate::tank::TankShape::truck();
    let (e_o, q) = elements().swap_remove(0);
    let walls: Vec<Vec<WallFrame>> =
        (0..NODE_COUNT).map(|k| walls_at(&shape, &slot(&e_o, k, 0), ON_WALL)).collect();
    assert!(walls.iter().filter(|w| !w.is_empty()).count() >= 2);
    let node_walls: [&[WallFrame]; NODE_COUNT] = std::array::from_fn(|k| walls[k].as_slice());
    let k = node_rotation_matrix(&q, &e_o, &node_walls).unwrap();
    let turn = Vector3::new(1e-3, 0.0, 0.0).cross_matrix();
    let about = |axis: Vector3<f64>| {
        mapped(&e_o, |x| x + turn * (x - axis), Matrix3::identity() + turn) - e_o
    };
    let on_axis = relative_energy(&k, &about(Vector3::zeros()));
    let off_axis = relative_energy(&k, &about(Vector3::new(0.0, 0.0, 0.1)));
    eprintln!("on the axis {on_axis:e}, off it {off_axis:e}");
    assert!(on_axis < 1e-16, "{on_axis:e}");
    assert!(off_axis > 1.2e-3, "{off_axis:e}");
}

/// An element whose reference has no volume (its nodes in a plane), or whose node's
/// gradients are parallel, is refused with the reason, which
/// [`QuadraticPenalty::new`] gives with the element's number; it was an `expect`.
#[test]
fn degenerate_references_are_errors_not_panics() {
    let no_walls = [&[][..]; NODE_COUNT];
    let (e_o, q) = elements().remove(1);
    let mut flat = e_o;
    for k in 0..NODE_COUNT {
        flat[3 * shape_index(k, 0) + 2] = 0.0;
    }
    assert_eq!(hourglass_matrix(&q, &flat).unwrap_err(), NO_VOLUME);
    assert_eq!(node_rotation_matrix(&q, &flat, &no_walls).unwrap_err(), NO_VOLUME);
    let mut parallel = e_o;
    for s in 1..4 {
        let at = 3 * shape_index(0, s);
        parallel.as_mut_slice()[at..at + 3].copy_from_slice(&[1.0, 0.0, 0.0]);
    }
    assert_eq!(node_rotation_matrix(&q, &parallel, &no_walls).unwrap_err(), FLAT_GRADIENTS);
    let e = LiquidError::DegenerateElement { element: 3, what: NO_VOLUME };
    assert_eq!(
        e.to_string(),
        "element 3 of the mesh is degenerate: its reference nodes span no volume"
    );
}
