//! A stiff penalty spring (k = 1e9 N/m on 1 kg, like the liquid's incompressibility
//! penalty) with ρ∞ = 0.5: stable and accurate in the soft motion at steps ~100
//! times the explicit limit 2/ω.

mod common;

use common::{elliptic_k, params, start, upward_crossings, PenaltyPendulum, G};
use dynamics::{GeneralizedAlpha, LinearSolver, Params, State};

#[test]
fn penalty_pendulum_is_stable_far_beyond_the_explicit_limit() {
    let mut sys = PenaltyPendulum { m: 1.0, l: 1.0, kp: 1e9 };
    let omega_stiff = (sys.kp / sys.m).sqrt();
    let theta0 = 60f64.to_radians();
    let period = 4.0 * (sys.l / G).sqrt() * elliptic_k((theta0 / 2.0).sin());
    let h = period / 200.0;
    let explicit_limit = 2.0 / omega_stiff;
    let q0 = [sys.l * theta0.sin(), -sys.l * theta0.cos()];
    let s0 = State::new(0.0, &q0, &[0.0, 0.0], 0);
    let (mut int, mut s) = start(&mut sys, params(h, 0.5), s0);
    let (e0, scale) = (sys.energy(&s), sys.m * G * sys.l);
    let (mut samples, mut max_stretch, mut max_de) = (Vec::new(), 0.0_f64, 0.0_f64);
    for i in 1..=200 * 20 {
        int.integrate_to(&mut sys, &mut s, i as f64 * h).unwrap();
        max_stretch = max_stretch.max((s.q[0].hypot(s.q[1]) - sys.l).abs());
        max_de = max_de.max((sys.energy(&s) - e0).abs() / scale);
        samples.push((s.t, s.q[0], s.v[0]));
    }
    let ups = upward_crossings(&samples);
    let measured = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
    let st = int.stats();
    println!(
        "h = {h:.3e} s = {:.0} x the explicit limit {explicit_limit:.2e} s; over 20 periods: \
         max |l - L| {max_stretch:.2e} m (static stretch m g / k = {:.1e}), max |E - E0| {max_de:.2e} m g L, \
         period {measured:.6} s vs rigid {period:.6} s; {:.2} iterations, {:.3} factorizations per step",
        h / explicit_limit,
        sys.m * G / sys.kp * 3.0,
        st.newton_iterations as f64 / st.steps as f64,
        st.factorizations as f64 / st.steps as f64,
    );
    assert!(h > 100.0 * explicit_limit);
    assert_eq!(st.rejections, 0);
    // The rod force peaks near 2 m g at 60°: stretch stays at the static 2e-8 m level.
    assert!(max_stretch < 1e-7, "stretch {max_stretch}");
    assert!(max_de < 2e-2, "energy {max_de}");
    // Rigid-pendulum period to the O(h²) error of 200 steps per period (~4e-4).
    assert!((measured / period - 1.0).abs() < 1e-3, "period {measured} vs {period}");
}

/// The stiff mode itself (Ω = ω h ≈ 160) starts excited and must be gone after a
/// few steps (|root| ≈ 0.5 per step at ρ∞ = 0.5, ≈ Ω^(-2/3) ≈ 0.03 at ρ∞ = 0), not ring
/// like the trapezoidal rule. Floors: the Newton tolerance (atol = 1e-10 m).
#[test]
fn stiff_mode_is_damped_at_rho_inf_per_step() {
    for (rho, steps, bound) in [(0.5, 40, 1e-12), (0.0, 5, 1e-10), (1.0, 40, f64::INFINITY)] {
        let mut sys = PenaltyPendulum { m: 1.0, l: 1.0, kp: 1e9 };
        // Released from rest 1 µm over-stretched, hanging straight down.
        let s0 = State::new(0.0, &[0.0, -(1.0 + 1e-6)], &[0.0, 0.0], 0);
        let (mut int, mut s) = start(&mut sys, params(5e-3, rho), s0);
        let static_stretch = sys.m * G / sys.kp;
        int.integrate_to(&mut sys, &mut s, steps as f64 * 5e-3).unwrap();
        let residual = (s.q[0].hypot(s.q[1]) - 1.0 - static_stretch).abs();
        println!("rho_inf = {rho}: stretch oscillation after {steps} steps {residual:.2e} m (started at 1e-6 m)");
        if rho == 1.0 {
            assert!(residual > 1e-7, "the trapezoidal rule keeps it ringing: {residual}");
        } else {
            assert!(residual < bound, "rho_inf = {rho}: {residual}");
        }
    }
}

/// [`LinearSolver::SymmetricLdlt`] on the penalty pendulum, whose Newton matrix is
/// symmetric: the same iterations and factorizations as the LU, and the same motion up
/// to rounding (measured 3.1e-14 m in q after 4 s).
#[test]
fn symmetric_ldlt_follows_the_lu_where_the_matrix_is_symmetric() {
    let run = |linear_solver| {
        let mut sys = PenaltyPendulum { m: 1.0, l: 1.0, kp: 1e9 };
        let theta0 = 60f64.to_radians();
        let q0 = [sys.l * theta0.sin(), -sys.l * theta0.cos()];
        let p = Params { linear_solver, ..params(0.01, 0.5) };
        let (mut int, mut s) = start(&mut sys, p, State::new(0.0, &q0, &[0.0, 0.0], 0));
        int.integrate_to(&mut sys, &mut s, 4.0).unwrap();
        (s.q, int.stats())
    };
    let (q_lu, lu) = run(LinearSolver::Lu);
    let (q_ldlt, ldlt) = run(LinearSolver::SymmetricLdlt);
    let dq = q_lu.iter().zip(&q_ldlt).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    println!("LU {lu:?}\nLDLT {ldlt:?}\nmax |dq| {dq:e} m");
    assert_eq!(
        (lu.newton_iterations, lu.factorizations),
        (ldlt.newton_iterations, ldlt.factorizations)
    );
    assert!(dq < 1e-13, "{dq:e}");
}

/// The symmetric solver has no pivoting to handle a constraint block's zero diagonal:
/// a constrained system is refused when the integrator is built.
#[test]
fn symmetric_ldlt_refuses_a_constrained_system() {
    let sys = common::Pendulum::new();
    let p = Params { linear_solver: LinearSolver::SymmetricLdlt, ..params(0.01, 0.5) };
    let message = GeneralizedAlpha::new(&sys, p).err().unwrap().to_string();
    assert!(message.contains("unconstrained systems; this one has 1 constraints"), "{message}");
}
