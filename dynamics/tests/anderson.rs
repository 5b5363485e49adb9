//! Anderson acceleration of the modified Newton iteration
//! (`NewtonParams::anderson_depth`): no more iterations where a kept matrix is stale,
//! the same motion as plain modified Newton finds, and refused where it does not apply.
//! (What it saves on a large body is measured on the ANCF liquid:
//! fmu-fluid/tests/ancf_jacobian_reuse.rs.)

mod common;

use common::{elliptic_k, params, start, PenaltyPendulum, Pendulum, G};
use dynamics::{GeneralizedAlpha, NewtonParams, Params, State, Stats};

/// The stiff penalty pendulum swinging from 60° for two periods at rtol 1e-10, its
/// matrix kept across steps and always retried (the penalty's direction turns with
/// the rod, so a kept matrix is always a little wrong), or fresh every step.
fn swing(anderson_depth: usize, reuse_jacobian: bool) -> (Vec<f64>, Stats) {
    let mut sys = PenaltyPendulum { m: 1.0, l: 1.0, kp: 1e9 };
    let theta0 = 60f64.to_radians();
    let period = 4.0 * (sys.l / G).sqrt() * elliptic_k((theta0 / 2.0).sin());
    let newton =
        NewtonParams { anderson_depth, max_reuse_backoff: 0, rtol: 1e-10, ..Default::default() };
    let p = Params { reuse_jacobian, newton, ..params(period / 200.0, 0.5) };
    let q0 = [sys.l * theta0.sin(), -sys.l * theta0.cos()];
    let (mut int, mut s) = start(&mut sys, p, State::new(0.0, &q0, &[0.0, 0.0], 0));
    int.integrate_to(&mut sys, &mut s, 2.0 * period).unwrap();
    (s.q, int.stats())
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Measured: 2,343 iterations and 735 factorizations against plain modified Newton's
/// 2,492 and 744; both end 7.2e-6 m (plain) and 8.0e-6 m (accelerated) from the run
/// with a fresh matrix every step, whatever the tolerance below 1e-10.
#[test]
fn anderson_acceleration_keeps_the_motion_of_modified_newton() {
    let (fresh_q, _) = swing(0, false);
    let (plain_q, plain) = swing(0, true);
    let (fast_q, fast) = swing(2, true);
    let (d_plain, d_fast) = (distance(&plain_q, &fresh_q), distance(&fast_q, &fresh_q));
    let message = format!(
        "plain {plain:?}\naccelerated {fast:?}\nfrom the fresh run: plain {d_plain:e} m, accelerated {d_fast:e} m"
    );
    println!("{message}");
    assert_eq!((plain.rejections, fast.rejections), (0, 0), "{message}");
    assert!(fast.newton_iterations < plain.newton_iterations, "{message}");
    assert!(fast.factorizations <= plain.factorizations, "{message}");
    assert!(d_fast < 1.15 * d_plain && d_plain < 1e-5, "{message}");
}

#[test]
fn anderson_acceleration_refuses_a_constrained_system() {
    let newton = NewtonParams { anderson_depth: 2, ..NewtonParams::default() };
    let p = Params { newton, ..params(0.01, 0.5) };
    let message = GeneralizedAlpha::new(&Pendulum::new(), p).err().unwrap().to_string();
    assert!(message.contains("unconstrained systems; this one has 1 constraints"), "{message}");
}

#[test]
fn anderson_depth_beyond_eight_is_invalid() {
    let newton = NewtonParams { anderson_depth: 9, ..NewtonParams::default() };
    let message = Params { newton, ..Params::default() }.validate().unwrap_err().to_string();
    assert!(message.contains("newton.anderson_depth must be at most 8"), "{message}");
}
