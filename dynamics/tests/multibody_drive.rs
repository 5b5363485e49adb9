//! Driving constraints: a body's centre driven around a circle X(t) (three
//! `drive_point` rows) needs the centripetal reaction m ω² R in its multipliers, and
//! a `drive_coordinate` row holds its coordinate on f(t).

mod common;

use common::{params, start};
use dynamics::multibody::{rotation, Body, Multibody, PathFn};
use dynamics::{State, System};
use nalgebra::{Vector3, Vector4};
use std::sync::Arc;

#[test]
fn point_driven_on_a_circle_carries_the_centripetal_reaction() {
    let (m, radius, w) = (4.0, 2.0, 1.5);
    let mut mb = Multibody::new(Vector3::zeros());
    let b = mb.add_body(
        Body::new("cart", m, Vector3::new(0.2, 0.3, 0.4)),
        Vector3::new(radius, 0.0, 0.0),
        Vector4::new(1.0, 0.0, 0.0, 0.0),
    );
    let x0 = Vector3::new(radius, 0.0, 0.0);
    let row = mb.drive_point(b, x0, 0, Arc::new(move |t: f64| radius * (w * t).cos()));
    mb.drive_point(b, x0, 1, Arc::new(move |t: f64| radius * (w * t).sin()));
    mb.drive_point(b, x0, 2, Arc::new(|_| 0.0));
    // Rotation about z driven too, through the Euler parameter p_z = sin(ω t / 2).
    mb.drive_coordinate(b, 6, Arc::new(move |t: f64| (0.5 * w * t).sin()));
    let q0 = mb.reference_q();
    let h = 1e-3;
    let (mut int, mut s) = start(&mut mb, params(h, 0.9), State::new(0.0, &q0, &[0.0; 7], 5));
    let (mut cmax, mut lam_err, mut w_err) = (0.0_f64, 0.0_f64, 0.0_f64);
    for i in 1..=4000 {
        let r = int.integrate_to(&mut mb, &mut s, i as f64 * h).unwrap();
        cmax = cmax.max(r.constraint_residual);
        // r = m a + C_qᵀλ = 0 with C_q = I on the point rows: λ = −m a, |λ| = m ω² R.
        let lam = Vector3::new(s.lambda[row], s.lambda[row + 1], s.lambda[row + 2]);
        lam_err = lam_err.max((lam.norm() / (m * w * w * radius) - 1.0).abs());
        let mo = mb.motion(b, &s.q, &s.v, &s.vdot);
        w_err = w_err.max((mo.w - Vector3::new(0.0, 0.0, w)).norm());
    }
    println!("circle drive 4 s, h = 1 ms: max |C| {cmax:.1e}, reaction error {lam_err:.2e}, |ω − ω_z| ≤ {w_err:.2e} rad/s");
    assert!(cmax < 1e-9 && lam_err < 1e-3 && w_err < 1e-4);
}

/// The same circle as a path by arc length with a lateral offset d to the left (the
/// inside of a counter-clockwise circle): the point runs on radius R − d.
#[test]
fn path_driver_follows_the_offset_path() {
    let (radius, w, d) = (20.0, 0.5, 1.5);
    let mut mb = Multibody::new(Vector3::zeros());
    let x0 = Vector3::new(radius - d, 0.0, 0.3);
    let b = mb.add_body(
        Body::new("cart", 2.0, Vector3::new(0.2, 0.3, 0.4)),
        x0,
        Vector4::new(1.0, 0.0, 0.0, 0.0),
    );
    let path: PathFn = Arc::new(move |s: f64| {
        let a = s / radius;
        (Vector3::new(a.cos(), a.sin(), 0.0) * radius, Vector3::new(-a.sin(), a.cos(), 0.0))
    });
    mb.drive_path(
        b,
        x0,
        path,
        Arc::new(move |t| radius * w * t),
        Arc::new(move |_| d),
        Some(Arc::new(|_| 0.3)),
    );
    // Hold the orientation: three rotation coordinates at 0.
    for i in 4..7 {
        mb.drive_coordinate(b, i, Arc::new(|_| 0.0));
    }
    let q0 = mb.reference_q();
    let h = 2e-3;
    let s0 = State::new(0.0, &q0, &[0.0; 7], mb.n_c());
    let (mut int, mut s) = start(&mut mb, params(h, 0.9), s0);
    let mut err = 0.0_f64;
    for i in 1..=1000 {
        int.integrate_to(&mut mb, &mut s, i as f64 * h).unwrap();
        let r = mb.motion(b, &s.q, &s.v, &s.vdot).r;
        let a = w * s.t;
        let exact =
            Vector3::new(a.cos(), a.sin(), 0.0) * (radius - d) + Vector3::new(0.0, 0.0, 0.3);
        err = err.max((r - exact).norm());
    }
    println!("path driver, R = {radius} m, d = {d} m, 2 s: max |x − X_exact| {err:.1e} m");
    assert!(err < 1e-8, "{err:e}");
}

/// A body on a revolute joint about z to the ground, its angle driven by
/// `drive_dot` (x_ground · y_body = −sin θ(t)): it turns by θ(t), and the driver's
/// multiplier is the torque J_zz θ̈ divided by ∂C/∂θ = −cos θ.
#[test]
fn dot_driver_turns_a_body_by_the_prescribed_angle() {
    use dynamics::multibody::GROUND;
    let (jz, amp, w) = (0.7, 0.5, 2.0);
    let mut mb = Multibody::new(Vector3::new(0.0, 0.0, -9.81));
    let b = mb.add_body(
        Body::new("knuckle", 3.0, Vector3::new(0.2, 0.3, jz)),
        Vector3::zeros(),
        Vector4::new(1.0, 0.0, 0.0, 0.0),
    );
    mb.revolute(GROUND, b, Vector3::zeros(), Vector3::z());
    let theta = move |t: f64| amp * (w * t).sin();
    let row =
        mb.drive_dot(GROUND, Vector3::x(), b, Vector3::y(), Arc::new(move |t| -theta(t).sin()));
    let q0 = mb.reference_q();
    let h = 1e-3;
    let s0 = State::new(0.0, &q0, &[0.0; 7], mb.n_c());
    // θ̇(0) = amp w: start with that spin so the driver is consistent at t = 0.
    let mut s0 = s0;
    s0.v = mb.velocities(&q0, &[(Vector3::zeros(), Vector3::new(0.0, 0.0, amp * w))]);
    let (mut int, mut s) = start(&mut mb, params(h, 0.9), s0);
    let (mut angle_err, mut torque_err) = (0.0_f64, 0.0_f64);
    for i in 1..=2000 {
        int.integrate_to(&mut mb, &mut s, i as f64 * h).unwrap();
        let m = mb.motion(b, &s.q, &s.v, &s.vdot);
        let y = rotation(&m.q) * Vector3::y();
        let angle = (-y.x).atan2(y.y);
        angle_err = angle_err.max((angle - theta(s.t)).abs());
        // r = J θ̈ + C_θ λ = 0 with C_θ = −cos θ: λ = J θ̈ / cos θ.
        let tdd = -amp * w * w * (w * s.t).sin();
        let lam = jz * tdd / theta(s.t).cos();
        torque_err = torque_err.max((s.lambda[row] - lam).abs() / (jz * amp * w * w));
    }
    println!("dot driver 2 s, h = 1 ms: max |θ − θ(t)| {angle_err:.1e} rad, torque error {torque_err:.1e} of its peak");
    assert!(angle_err < 1e-11, "{angle_err:e}");
    assert!(torque_err < 7e-3, "{torque_err:e}");
}
