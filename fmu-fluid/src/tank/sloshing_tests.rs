//! Potential-flow sloshing against closed forms: the rectangular tank's modes, the
//! half-full canal's λ₁ (McIver 1989), and convergence under refinement elsewhere.

use super::{RitzOrder, SloshAxis, TankShape};

const G: f64 = 9.81;

/// The box's first mode along an axis of length `l` at depth `h`: λ = k tanh(kh),
/// k = π/l; effective mass 8 tanh(kh)/(π³ h/l); the wall ratio of module doc's
/// ∫_W |∇_t φ|² / ∫_V |∇φ|² for φ = cos(k u) cosh(k (z + h)) in a box of width `w`
/// across (floor, two end walls, two side walls).
fn box_theory(l: f64, w: f64, h: f64) -> (f64, f64, f64) {
    let k = std::f64::consts::PI / l;
    let (kh, c2) = (k * h, (k * h).cosh().powi(2));
    let lambda = k * kh.tanh();
    let fraction = 8.0 * kh.tanh() / (std::f64::consts::PI.powi(3) * h / l);
    let energy = lambda * c2 * 0.5 * l * w;
    let floor = k * k * 0.5 * l * w;
    let ends = 2.0 * w * k * k * ((2.0 * kh).sinh() / (4.0 * k) - 0.5 * h);
    let sides = 2.0 * 0.5 * l * k * k * (2.0 * kh).sinh() / (2.0 * k);
    (lambda, fraction, (floor + ends + sides) / energy)
}

#[test]
fn box_modes_are_the_rectangular_tanks() {
    let (l, w, h) = (2.0, 1.2, 1.0);
    let shape = TankShape::Box { length: l, width: w, height: h };
    for fill in [0.15, 0.5, 0.85] {
        let depth = fill * h;
        for (axis, along, across) in [(SloshAxis::Longitudinal, l, w), (SloshAxis::Lateral, w, l)] {
            let mode = shape.sloshing_mode(fill, G, axis).unwrap();
            let (lambda, fraction, wall) = box_theory(along, across, depth);
            let e = |got: f64, want: f64| (got / want - 1.0).abs();
            // Measured: λ within 4e-11, the mass within 2e-10, the wall ratio 3e-9.
            assert!(
                e(mode.lambda, lambda) < 1e-9,
                "{axis:?} {fill}: λ {} vs {lambda}",
                mode.lambda
            );
            assert!(e(mode.mass_fraction, fraction) < 1e-8, "{axis:?} {fill}: {mode:?}");
            assert!(
                e(mode.wall_ratio, wall) < 1e-7,
                "{axis:?} {fill}: {} vs {wall}",
                mode.wall_ratio
            );
            assert!((mode.omega - (G * lambda).sqrt()).abs() < 1e-9 * mode.omega);
        }
    }
}

#[test]
fn half_full_cylinder_sloshes_at_the_canal_frequency() {
    let shape = TankShape::truck();
    let TankShape::Cylinder { radius, .. } = shape else { unreachable!() };
    let mode = shape.sloshing_mode(0.5, G, SloshAxis::Lateral).unwrap();
    // λ₁ R = 1.355727 and the effective mass 0.56916 (the 2-D Rayleigh–Ritz of
    // fmu-fluid/tests/liquid_cylinder_sloshing.rs; McIver 1989: 1.3557).
    assert!((mode.lambda * radius - 1.355727).abs() < 2e-6, "{}", mode.lambda * radius);
    assert!((mode.mass_fraction - 0.56916).abs() < 2e-5, "{}", mode.mass_fraction);
}

/// The default order against a finer one: (λ, effective mass, wall ratio) relative
/// differences, worst over both axes.
fn refinement(shape: TankShape, fill: f64) -> [f64; 3] {
    let fine = RitzOrder { axial: 14, section: 16, points: 28 };
    let mut worst = [0.0f64; 3];
    for axis in [SloshAxis::Lateral, SloshAxis::Longitudinal] {
        let a = shape.sloshing_mode(fill, G, axis).unwrap();
        let b = shape.sloshing_mode_with(fill, G, axis, fine).unwrap();
        let e = |x: f64, y: f64| (x / y - 1.0).abs();
        let d = [
            e(a.lambda, b.lambda),
            e(a.mass_fraction, b.mass_fraction),
            e(a.wall_ratio, b.wall_ratio),
        ];
        eprintln!(
            "{shape:?} fill {fill} {axis:?}: ω {:.6}, mass {:.5}, wall {:.5} 1/m: {d:?}",
            a.omega, a.mass_fraction, a.wall_ratio
        );
        worst = std::array::from_fn(|i| worst[i].max(d[i]));
    }
    worst
}

fn assert_within(what: &str, got: [f64; 3], bound: [f64; 3]) {
    assert!((0..3).all(|i| got[i] < bound[i]), "{what}: {got:?} against {bound:?}");
}

/// The truck's and a box's modes converge: measured at most 8.3e-5 in λ, 1.3e-4 in the
/// effective mass and 1.4e-3 in the wall ratio up to fill 0.8; the narrow surface at
/// 0.95 is harder (1.9e-3, 2.0e-3, 4.1e-3).
#[test]
fn prism_modes_converge_under_refinement() {
    let boxed = TankShape::Box { length: 2.0, width: 1.0, height: 1.2 };
    for shape in [TankShape::truck(), boxed] {
        for fill in [0.1, 0.5, 0.8] {
            assert_within("fill up to 0.8", refinement(shape, fill), [1e-4, 2e-4, 2e-3]);
        }
        assert_within("fill 0.95", refinement(shape, 0.95), [2e-3, 3e-3, 5e-3]);
    }
}

/// The rail car's heads need the three-dimensional basis: measured 1.9e-6, 1.1e-6 and
/// 2.1e-4 at fill 0.5.
#[test]
fn ellipsoidal_modes_converge_under_refinement() {
    assert_within(
        "rail car, half full",
        refinement(TankShape::rail_car(), 0.5),
        [1e-5, 1e-5, 3e-4],
    );
}

#[test]
fn a_full_or_empty_tank_has_no_sloshing_mode() {
    for fill in [0.0, 1.0, f64::NAN] {
        assert!(TankShape::truck().sloshing_mode(fill, G, SloshAxis::Lateral).is_err());
    }
    assert!(TankShape::truck().sloshing_mode(0.5, 0.0, SloshAxis::Lateral).is_err());
}
