//! `NewtonParams::verify_residual = false`: a step accepted on its last increment's
//! error estimate, without the residual evaluation at the converged iterate. It must
//! save that evaluation, find the same motion, and leave constrained systems (whose
//! constraint test needs the evaluation) as they were.

mod common;

use common::{params, start, PenaltyPendulum, Pendulum};
use dynamics::{NewtonParams, Params, State, Stats};

/// The stiff penalty pendulum from 60° for 1 s at 5 ms steps, its matrix kept (the
/// ANCF liquid's setting): final q and the statistics.
fn penalty_swing(verify_residual: bool) -> (Vec<f64>, Stats) {
    let mut sys = PenaltyPendulum { m: 1.0, l: 1.0, kp: 1e9 };
    let newton = NewtonParams {
        anderson_depth: 2,
        max_reuse_backoff: 0,
        verify_residual,
        ..Default::default()
    };
    let p = Params { reuse_jacobian: true, newton, ..params(5e-3, 0.8) };
    let theta0 = 60f64.to_radians();
    let q0 = [sys.l * theta0.sin(), -sys.l * theta0.cos()];
    let (mut int, mut s) = start(&mut sys, p, State::new(0.0, &q0, &[0.0, 0.0], 0));
    int.integrate_to(&mut sys, &mut s, 1.0).unwrap();
    (s.q, int.stats())
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Measured: one residual evaluation fewer a step (200 steps), the same iterations,
/// and the same final position to the bit (the residual test never overruled the
/// estimate).
#[test]
fn accepting_on_the_estimate_saves_one_residual_a_step() {
    let (checked_q, checked) = penalty_swing(true);
    let (estimated_q, estimated) = penalty_swing(false);
    let d = distance(&checked_q, &estimated_q);
    println!("checked {checked:?}\nestimated {estimated:?}\nfinal positions {d:e} m apart");
    assert_eq!(checked.steps, estimated.steps);
    assert_eq!(checked.newton_iterations, estimated.newton_iterations);
    assert_eq!(estimated.residual_evaluations + estimated.steps, checked.residual_evaluations);
    assert_eq!(d, 0.0);
}

/// With constraints the evaluation stays: the same statistics and motion either way.
#[test]
fn a_constrained_step_is_still_verified() {
    let run = |verify_residual: bool| {
        let mut sys = Pendulum::new();
        let newton = NewtonParams { verify_residual, ..Default::default() };
        let s0 = sys.start(45f64.to_radians());
        let (mut int, mut s) = start(&mut sys, Params { newton, ..params(0.01, 0.5) }, s0);
        int.integrate_to(&mut sys, &mut s, 0.5).unwrap();
        (s.q, int.stats())
    };
    let (a, sa) = run(true);
    let (b, sb) = run(false);
    assert_eq!(sa.residual_evaluations, sb.residual_evaluations);
    assert_eq!(distance(&a, &b), 0.0);
}
