//! The liquid under a tilted plane against the horizontal slicing, closed forms, the
//! tanks' point symmetry and quadrature refinement. Tolerances are the errors reached,
//! rounded up.

use nalgebra::{Rotation3, Vector3};

use super::level::{LiquidBelow, Plane};
use super::*;

const WATER: f64 = 1000.0;

fn shapes() -> [TankShape; 3] {
    [
        TankShape::truck(),
        TankShape::rail_car(),
        TankShape::Box { length: 8.0, width: 4.0, height: 2.0 },
    ]
}

/// The plane of the horizontal free surface at `fill`.
fn horizontal(shape: &TankShape, fill: f64) -> Plane {
    Plane { normal: Vector3::z(), offset: shape.free_surface_height(fill) }
}

/// The largest entry of the difference, relative to the largest entry of `expected`.
fn inertia_error(got: &nalgebra::Matrix3<f64>, expected: &nalgebra::Matrix3<f64>) -> f64 {
    (got - expected).amax() / expected.amax()
}

#[test]
fn a_horizontal_plane_gives_the_horizontal_slicing() {
    // Worst over shapes and fills 0.01..0.99: volume 2.7e-15, com 6e-16 of the height,
    // inertia 2.7e-15.
    for shape in shapes() {
        for fill in [0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99] {
            let expected = shape.liquid(fill, WATER).unwrap();
            let got = shape.liquid_below(&horizontal(&shape, fill), WATER).unwrap();
            let what = format!("{shape:?} fill {fill}");
            assert!((got.volume / expected.volume - 1.0).abs() < 5e-15, "{what} volume");
            assert!((got.com - expected.com).amax() < 1e-15 * shape.height(), "{what} com");
            assert!(inertia_error(&got.inertia, &expected.inertia) < 5e-15, "{what} inertia");
        }
    }
}

#[test]
fn a_tilt_about_the_axis_of_a_round_tank_rotates_the_liquid() {
    // Round tanks are solids of revolution about x: a surface tilted by θ about x is the
    // horizontal one rotated. Reached: volume 7e-16, com 6e-16 m, inertia 7e-16.
    for shape in [TankShape::truck(), TankShape::rail_car()] {
        for (fill, angle) in [(0.5, 0.3), (0.2, -0.8), (0.9, 1.2), (0.05, 2.5)] {
            let rotation = Rotation3::from_axis_angle(&Vector3::x_axis(), angle);
            let level = shape.liquid(fill, WATER).unwrap();
            let plane =
                Plane { normal: rotation * Vector3::z(), offset: shape.free_surface_height(fill) };
            let got = shape.liquid_below(&plane, WATER).unwrap();
            let inertia = rotation.matrix() * level.inertia * rotation.matrix().transpose();
            let what = format!("{shape:?} fill {fill} angle {angle}");
            assert!((got.volume / level.volume - 1.0).abs() < 1e-15, "{what}");
            assert!((got.com - rotation * level.com).amax() < 1e-15, "{what} com");
            assert!(inertia_error(&got.inertia, &inertia) < 1e-15, "{what} inertia");
        }
    }
}

#[test]
fn a_box_tilted_across_holds_the_trapezoid_prism() {
    // Depth h(y) = h0 + s y over the width W: com_y = s W²/(12 h0) and the height of
    // the com above the bottom h0/2 + s² W²/(24 h0). Reached: 3e-16.
    let (length, width, height) = (8.0, 4.0, 2.0);
    let shape = TankShape::Box { length, width, height };
    let (h0, slope) = (0.8, 0.15);
    let normal = Vector3::new(0.0, -slope, 1.0).normalize();
    // The surface z = −H/2 + h0 + s y, i.e. n·p = (−H/2 + h0) n_z.
    let plane = Plane { normal, offset: (-0.5 * height + h0) * normal.z };
    let got = shape.liquid_below(&plane, WATER).unwrap();
    assert!((got.volume - length * width * h0).abs() < 5e-16 * got.volume);
    assert!((got.com.y - slope * width * width / (12.0 * h0)).abs() < 5e-16);
    let com_height = h0 / 2.0 + slope * slope * width * width / (24.0 * h0);
    assert!((got.com.z + 0.5 * height - com_height).abs() < 5e-16);
    assert!(got.com.x.abs() < 1e-16);
}

#[test]
fn a_plane_through_the_centre_halves_every_tank() {
    // Every tank is point-symmetric about its centre, so any plane through it cuts the
    // capacity in two, with the com opposite the normal. Reached: 3.3e-16 of the capacity.
    let normals = [
        Vector3::new(0.3, 0.2, 0.9),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(-0.7, 0.7, 0.1),
        Vector3::new(0.05, -1.0, 0.02),
    ];
    for shape in shapes() {
        for n in normals {
            let plane = Plane { normal: n.normalize(), offset: 0.0 };
            let got = shape.liquid_below(&plane, WATER).unwrap();
            let what = format!("{shape:?} normal {n:?}");
            assert!((got.volume / (0.5 * shape.capacity()) - 1.0).abs() < 1e-15, "{what}");
            assert!(got.com.dot(&plane.normal) < 0.0, "{what}");
        }
    }
}

#[test]
fn pitched_planes_converge_under_refinement() {
    // Planes that cut the end walls and the heads at a slant: 24 Gauss points per piece
    // against 64 agree to 4.8e-16 of capacity x height² (the breaks make each piece
    // analytic).
    for shape in shapes() {
        for (n, fill) in [(Vector3::new(0.4, 0.1, 1.0), 0.5), (Vector3::new(-1.5, 0.3, 1.0), 0.2)] {
            let plane =
                Plane { normal: n.normalize(), offset: shape.free_surface_height(fill) * 0.5 };
            let coarse = shape.moments_below(&plane, 24);
            let fine = shape.moments_below(&plane, 64);
            let scale = shape.capacity() * shape.height().powi(2);
            assert!((coarse - fine).amax() < 1e-15 * scale, "{shape:?} {n:?}");
        }
    }
}

#[test]
fn the_level_plane_holds_the_volume_under_any_gravity() {
    // The search's tolerance is 1e-14 of the capacity; reached: 1.1e-16.
    for shape in shapes() {
        let volume = 0.4 * shape.capacity();
        for up in
            [Vector3::z(), Vector3::new(0.0, 0.3, 1.0), Vector3::new(-0.6, 0.2, 1.0), Vector3::x()]
        {
            let plane = shape.level_plane(&up, volume, None).unwrap();
            let got = shape.liquid_below(&plane, WATER).unwrap();
            assert!((got.volume - volume).abs() < 1e-14 * shape.capacity(), "{shape:?} {up:?}");
            assert!((plane.normal - up.normalize()).amax() < 1e-15);
            // The effective gravity −up pushes the liquid to −up's side.
            if up.y != 0.0 {
                assert!(got.com.y * up.y < 0.0, "{shape:?} {up:?}");
            }
        }
    }
}

#[test]
fn bad_planes_and_volumes_are_refused() {
    let shape = TankShape::truck();
    let skewed = Plane { normal: Vector3::new(1.0, 1.0, 0.0), offset: 0.0 };
    assert!(matches!(shape.liquid_below(&skewed, WATER), Err(GeometryError::InvalidPlane { .. })));
    let far = Plane { normal: Vector3::z(), offset: f64::NAN };
    assert!(shape.liquid_below(&far, WATER).is_err());
    assert!(shape.level_plane(&Vector3::zeros(), 1.0, None).is_err());
    assert!(shape.level_plane(&Vector3::z(), 2.0 * shape.capacity(), None).is_err());
    assert!(shape.level_plane(&Vector3::z(), 0.0, None).is_err());
}

#[test]
fn the_half_full_cylinders_surface_is_its_mid_plane() {
    // A = 2 R L, centroid on the axis, J_xx = 2R L³/12, J_yy = L (2R)³/12. Reached: 2.2e-16.
    let (radius, length) = (0.83, 5.05);
    let shape = TankShape::Cylinder { radius, length };
    let LiquidBelow { surface, .. } =
        shape.liquid_and_surface_below(&horizontal(&shape, 0.5), WATER).unwrap();
    let area = 2.0 * radius * length;
    assert!((surface.area / area - 1.0).abs() < 5e-16, "{}", surface.area);
    assert!(surface.centroid.amax() < 1e-17, "{:?}", surface.centroid);
    let expected = nalgebra::Matrix3::from_diagonal(&Vector3::new(
        area * length * length / 12.0,
        area * 4.0 * radius * radius / 12.0,
        0.0,
    ));
    assert!(
        inertia_error(&surface.second_moment, &expected) < 5e-16,
        "{:?}",
        surface.second_moment
    );
}

#[test]
fn turning_the_surface_moves_the_com_by_its_second_moment() {
    // δc = −J δn / V for a volume-preserving turn δn of the surface, against central
    // differences of the com (step 1e-4 rad) on slanted surfaces that cut heads and
    // end walls. Reached: 3.8e-9 of the com's shift per radian.
    for shape in shapes() {
        let volume = 0.45 * shape.capacity();
        for n in [Vector3::new(0.2, 0.3, 1.0), Vector3::new(-0.9, 0.1, 1.0)] {
            let n = n.normalize();
            let axis = n.cross(&Vector3::y()).normalize();
            let com_turned = |angle: f64| {
                let turned =
                    Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle) * n;
                let plane = shape.level_plane(&turned, volume, None).unwrap();
                shape.liquid_below(&plane, WATER).unwrap().com
            };
            let h = 1e-4;
            let difference = (com_turned(h) - com_turned(-h)) / (2.0 * h);
            let plane = shape.level_plane(&n, volume, None).unwrap();
            let LiquidBelow { surface, properties, .. } =
                shape.liquid_and_surface_below(&plane, WATER).unwrap();
            let predicted = -(surface.second_moment * axis.cross(&n)) / properties.volume;
            let error = (predicted - difference).amax() / difference.amax();
            assert!(error < 5e-9, "{shape:?} {n:?}: {predicted:?} against {difference:?}");
        }
    }
}
