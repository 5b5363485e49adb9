//! The box meshes of the thesis (1, 8, 27, 64 elements), the assembled mass, the wall
//! mask, and two identities of the force model: internal forces have no resultant and
//! no moment (objectivity), and the tank-frame response does not depend on where the
//! tank is rotated to in the world.

mod liquid_common;

use dynamics::port::scalar_first;
use dynamics::{Point, System};
use fluid::liquid::{
    standard_gravity, wrench::generalized_wrench, LiquidParams, TankMotion, Wrench,
};
use liquid_common::{box_body, Lcg};
use nalgebra::{UnitQuaternion, Vector3};

#[test]
fn thesis_box_meshes_have_the_counts_volume_and_mass() {
    for n in 1..=4 {
        let body = box_body(0.5, [n, n, n], LiquidParams::default());
        let mesh = body.mesh();
        let nodes = (n + 1).pow(3);
        assert_eq!(
            (mesh.element_count(), mesh.node_count(), mesh.coordinate_count()),
            (n.pow(3), nodes, 12 * nodes)
        );
        let q = body.reference_coordinates();
        let obs = body.observe(&q, &vec![0.0; q.len()]).unwrap();
        let mass_error = (body.mass().total() - 500.0).abs() / 500.0;
        // M_s u_t = m̂: the sparse mass applied to a unit x translation.
        let u: Vec<f64> =
            (0..mesh.coordinate_count()).map(|g| if g % 12 == 0 { 1.0 } else { 0.0 }).collect();
        let mut mu = vec![0.0; u.len()];
        body.mass().scalar().apply_kron_identity(&u, &mut mu);
        let m_hat = body.mass().vector();
        let translation_error =
            (0..m_hat.len()).map(|i| (mu[3 * i] - m_hat[i]).abs()).fold(0.0, f64::max) / 500.0;
        eprintln!(
            "{n}³: {} elements, {} coordinates ({} free), volume {:.15} m³, mass error {mass_error:.1e}, \
             |M u_t − m̂| {translation_error:.1e}, min det J {}",
            mesh.element_count(),
            mesh.coordinate_count(),
            body.n_q(),
            obs.volume,
            obs.min_det
        );
        assert!(
            (obs.volume - 0.5).abs() < 1e-14 && mass_error < 1e-14 && translation_error < 1e-14
        );
        assert!((obs.min_det - 1.0).abs() < 1e-14 && obs.volume_error.abs() < 1e-14);
    }
}

/// A node on an x wall keeps r.x, r_y.x, r_z.x; a corner node on x, y walls and the
/// floor keeps 9 of its 12 coordinates (only the normal stretches are free).
#[test]
fn walls_fix_the_normal_component_of_position_and_tangential_slopes() {
    let body = box_body(0.5, [2, 1, 1], LiquidParams::default());
    let fixed = |g: usize| body.dofs().is_fixed(g);
    let corner: Vec<usize> = (0..12).filter(|&c| fixed(c)).collect();
    assert_eq!(corner, vec![0, 1, 2, 4, 5, 6, 8, 9, 10]);
    // Node 1 (x = 0, mid-length) on the y = −W/2 wall and the floor, not on an x wall:
    // r.y, r_x.y, r_z.y and r.z, r_x.z, r_y.z.
    let mid: Vec<usize> = (0..12).filter(|&c| fixed(12 + c)).collect();
    assert_eq!(mid, vec![1, 2, 4, 5, 8, 10]);
}

/// Internal forces at a random deformed, moving state: zero resultant and moment.
#[test]
fn internal_forces_have_no_resultant_and_no_moment() {
    let mut body =
        box_body(0.5, [2, 2, 1], LiquidParams { viscosity: 10.0, ..LiquidParams::default() });
    body.set_gravity(Vector3::zeros());
    let n = body.n_q();
    let mut rng = Lcg(11);
    let q: Vec<f64> =
        body.reference_coordinates().iter().zip(rng.vector(n, 3e-3)).map(|(x, d)| x + d).collect();
    let (v, zero) = (rng.vector(n, 0.3), vec![0.0; n]);
    let x = Point { q: &q, v: &v, vdot: &zero, lambda: &[] };
    let e = body.global_coordinates(&q);
    let r = body.global_residual(&x).unwrap().to_vec();
    let scale = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let w = generalized_wrench(&e, &r, |_| true);
    eprintln!(
        "max |Q_int| {scale:.2e} N; resultant {:.1e} N, moment {:.1e} N·m",
        w.force.norm(),
        w.torque.norm()
    );
    assert!(w.force.norm() < 1e-9 * scale && w.torque.norm() < 1e-9 * scale);
}

/// The same tank-frame motion with the tank rotated in the world (gravity rotated
/// into the tank accordingly) gives the same tank-frame wrench and the rotated world one.
#[test]
fn tank_frame_response_is_frame_invariant() {
    let mut body = box_body(0.5, [2, 1, 1], LiquidParams::default());
    let n = body.n_q();
    let mut rng = Lcg(5);
    let q: Vec<f64> =
        body.reference_coordinates().iter().zip(rng.vector(n, 1e-3)).map(|(x, d)| x + d).collect();
    let (v, a) = (rng.vector(n, 0.1), rng.vector(n, 0.5));
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let level = TankMotion {
        a: Vector3::new(2.0, -1.0, 0.0),
        w: Vector3::new(0.1, 0.2, -0.3),
        dw: Vector3::new(0.5, 0.0, 0.2),
        ..TankMotion::at_rest()
    };
    let rot = UnitQuaternion::from_euler_angles(0.4, -0.3, 2.0);
    // Everything of the rotated scene is the level scene seen from a rotated world.
    let turned = TankMotion {
        q: scalar_first(&rot),
        a: rot * level.a,
        w: rot * level.w,
        dw: rot * level.dw,
        ..level
    };
    body.set_motion(level);
    let w0 = body.wrench(&x).unwrap();
    body.set_motion(turned);
    body.set_gravity(rot * standard_gravity());
    let w1 = body.wrench(&x).unwrap();
    let diff = |a: Wrench, b: Wrench| (a.force - b.force).norm() + (a.torque - b.torque).norm();
    let rotated = Wrench { force: rot * w0.world.force, torque: rot * w0.world.torque };
    let (tank, world) = (diff(w0.tank, w1.tank), diff(rotated, w1.world));
    eprintln!("tank-frame wrench difference {tank:.1e}, world difference after rotation {world:.1e} (|F| {:.0} N)", w0.tank.force.norm());
    assert!(tank < 1e-9 * w0.tank.force.norm() && world < 1e-9 * w0.tank.force.norm());
}
