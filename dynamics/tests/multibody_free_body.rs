//! A torque-free asymmetric rigid body in Euler parameters: world angular momentum
//! H = A J ω' and kinetic energy are invariants, pᵀp = 1 is a constraint. Also the
//! analytic tangent of a moving constrained multibody state with λ ≠ 0.

mod common;

use common::{params, start};
use dynamics::multibody::{
    from_axis_angle, rotation, Body, BodyId, BodyMotion, ForceElement, Multibody, GROUND,
};
use dynamics::port::Wrench;
use dynamics::{check_tangent, State, System};
use nalgebra::{Vector3, Vector4};
use std::sync::Arc;

fn free_body() -> Multibody {
    let mut mb = Multibody::new(Vector3::zeros());
    let body = Body::new("brick", 2.0, Vector3::new(0.1, 0.2, 0.3));
    mb.add_body(body, Vector3::zeros(), from_axis_angle(&Vector3::new(1.0, 2.0, 0.5), 0.7));
    mb
}

fn momentum(mb: &Multibody, s: &State) -> Vector3<f64> {
    let m = mb.motion(dynamics::multibody::BodyId(0), &s.q, &s.v, &s.vdot);
    let a = rotation(&m.q);
    // H = J_world ω = A J Aᵀ ω.
    a * mb.body(dynamics::multibody::BodyId(0)).inertia * a.transpose() * m.w
}

#[test]
fn torque_free_body_conserves_momentum_and_energy() {
    let mut mb = free_body();
    let q0 = mb.reference_q();
    // Near the intermediate axis: a tumbling (Dzhanibekov) motion, the hard case.
    let w0 = rotation(&Vector4::new(q0[3], q0[4], q0[5], q0[6])) * Vector3::new(0.05, 3.0, 0.05);
    let v0 = mb.velocities(&q0, &[(Vector3::new(0.1, 0.0, 0.0), w0)]);
    let h = 2e-3;
    let mut p = params(h, 0.9);
    (p.newton.rtol, p.newton.atol) = (1e-12, 1e-13);
    let (mut int, mut s) = start(&mut mb, p, State::new(0.0, &q0, &v0, 1));
    let (t0, _) = mb.energy(&s.q, &s.v);
    let h0 = momentum(&mb, &s);
    let (mut dh, mut dt, mut cmax) = (0.0_f64, 0.0_f64, 0.0_f64);
    for i in 1..=5000 {
        int.integrate_to(&mut mb, &mut s, i as f64 * h).unwrap();
        let mut c = [0.0];
        mb.constraints(s.t, &s.q, &mut c).unwrap();
        cmax = cmax.max(c[0].abs());
        dh = dh.max((momentum(&mb, &s) - h0).norm() / h0.norm());
        dt = dt.max((mb.energy(&s.q, &s.v).0 - t0).abs() / t0);
    }
    println!("free body 10 s, h = 2 ms, ρ∞ = 0.9: |ΔH|/|H| ≤ {dh:.2e}, |ΔT|/T ≤ {dt:.2e}, |pᵀp − 1| ≤ {cmax:.2e}");
    assert!(cmax <= 1e-10, "normalization {cmax:e}");
    assert!(dh < 1e-2 && dt < 1e-2, "drift H {dh:e}, T {dt:e}");
}

/// A nonlinear bushing of body `0` to the ground, a stand-in for a tire.
struct Bushing(BodyId);

impl ForceElement for Bushing {
    fn bodies(&self) -> [BodyId; 2] {
        [self.0, GROUND]
    }
    fn wrench(&mut self, _t: f64, m: &[BodyMotion; 2]) -> [Wrench; 2] {
        let f = -m[0].r * (300.0 * m[0].r.norm()) - m[0].v * 4.0
            + Vector3::new(0.0, 0.0, 9.0 * m[0].p[1]);
        let n = -m[0].w * 0.7 + m[0].r.cross(&Vector3::x()) * 20.0;
        [Wrench { force: f, torque: n }, Wrench::default()]
    }
}

/// Two bodies, one hinged to the ground, one on a spherical joint, a perpendicular
/// row, a spring-damper, a driver, a load: tangent at a moving state with λ ≠ 0.
#[test]
fn tangent_of_a_moving_multibody_is_exact() {
    let mut mb = Multibody::default();
    let p0 = from_axis_angle(&Vector3::new(0.3, -1.0, 0.4), 0.5);
    let a = mb.add_body(
        Body::new("a", 3.0, Vector3::new(0.2, 0.3, 0.4)),
        Vector3::new(0.5, 0.0, 0.0),
        p0,
    );
    let b = mb.add_body(
        Body::new("b", 1.5, Vector3::new(0.05, 0.1, 0.12)),
        Vector3::new(1.2, 0.1, -0.2),
        Vector4::new(1.0, 0.0, 0.0, 0.0),
    );
    mb.revolute(a, GROUND, Vector3::zeros(), Vector3::new(0.0, 1.0, 0.2));
    mb.spherical(a, b, Vector3::new(1.0, 0.0, 0.0));
    mb.perpendicular(b, Vector3::x(), a, Vector3::z());
    mb.spring_damper(
        (a, Vector3::new(0.8, 0.1, 0.0)),
        (b, Vector3::new(1.4, 0.0, -0.3)),
        (a, Vector3::new(1.0, 0.2, -0.5)),
        2e3,
        30.0,
        0.1,
    );
    mb.spring_damper(
        (GROUND, Vector3::new(1.0, 0.0, 1.0)),
        (b, Vector3::new(1.2, 0.1, -0.2)),
        (GROUND, Vector3::z()),
        500.0,
        5.0,
        -1.0,
    );
    mb.drive_point(b, Vector3::new(1.3, 0.0, 0.0), 1, Arc::new(|t: f64| 0.1 * t.sin()));
    mb.drive_coordinate(b, 2, Arc::new(|t: f64| -0.2 + 0.01 * t));
    mb.set_load(
        b,
        Vector3::new(10.0, -20.0, 5.0),
        Vector3::new(0.1, 0.2, 0.3),
        Vector3::new(1.0, 2.0, -3.0),
    );
    mb.add_force(Box::new(Bushing(b)));
    let n = mb.n_q();
    let q: Vec<f64> = mb
        .reference_q()
        .iter()
        .enumerate()
        .map(|(i, x)| x + 0.01 * (i as f64 * 1.3).sin())
        .collect();
    let mut s = State::new(0.7, &q, &vec![0.0; n], mb.n_c());
    for i in 0..n {
        s.v[i] = 0.8 * (i as f64 * 0.7).cos();
        s.vdot[i] = 2.0 * (i as f64 * 1.9).sin();
    }
    for (k, l) in s.lambda.iter_mut().enumerate() {
        *l = 50.0 * ((k as f64) * 2.3 + 0.4).sin();
    }
    let rep = check_tangent(&mut mb, &s, 1e-6).unwrap();
    println!("multibody tangent: block errors {:?}, C_qᵀ {:.1e}", rep.error, rep.transpose_error);
    assert_eq!(rep.analytic, dynamics::Blocks::ALL);
}
