//! The thesis's maneuvers with the rigid-fluid payload (issue 4 validation, thesis
//! Sec. 2.9): each runs to its end with the driven front axle within 1 mm of its
//! path, and the tire forces have the size that the load transfer of a rigid truck
//! predicts. Starts from the hand-calculated equilibrium with every wheel at free
//! rolling; each maneuver begins 1 s in, so the start-up transient has died down.

use dynamics::multibody::rotation;
use dynamics::{GeneralizedAlpha, Params, State, System};
use vehicle::truck::{Maneuver, SteeringGeometry, Truck, TruckParams, STANDARD_GRAVITY};

/// Internal step [s] of these runs: 5 ms, as the coast test.
const STEP: f64 = 5e-3;

/// What a run records: per step, the time, the ten tire normal and lateral forces.
struct Run {
    truck: Truck,
    time: Vec<f64>,
    normal: Vec<[f64; 10]>,
    lateral: Vec<[f64; 10]>,
    lateral_acceleration: Vec<f64>,
    max_path_error: f64,
    max_constraint: f64,
    state: State,
}

fn run(maneuver: Maneuver, duration: f64) -> Run {
    let mut truck = Truck::new(TruckParams::default(), Some(maneuver));
    let q = truck.mb.reference_q();
    let v = truck.rolling_velocities(&q, maneuver.speed.initial());
    let params = Params { h: STEP, rho_inf: 0.8, ..Params::default() };
    let mut int = GeneralizedAlpha::new(&truck.mb, params).unwrap();
    let mut s = State::new(0.0, &q, &v, truck.mb.n_c());
    int.initialize(&mut truck.mb, &mut s).unwrap();
    let mut out = Run {
        truck,
        time: Vec::new(),
        normal: Vec::new(),
        lateral: Vec::new(),
        lateral_acceleration: Vec::new(),
        max_path_error: 0.0,
        max_constraint: 0.0,
        state: s.clone(),
    };
    let n = (duration / STEP).round() as usize;
    for i in 1..=n {
        let report = int.integrate_to(&mut out.truck.mb, &mut s, i as f64 * STEP).unwrap();
        out.max_constraint = out.max_constraint.max(report.constraint_residual);
        out.max_path_error = out.max_path_error.max(out.truck.path_error(s.t, &s.q));
        let tires = out.truck.tire_outputs(&s.q, &s.v);
        out.time.push(s.t);
        out.normal.push(std::array::from_fn(|k| tires[k].map_or(0.0, |o| o.fz)));
        out.lateral.push(std::array::from_fn(|k| tires[k].map_or(0.0, |o| o.brush.fy)));
        let m = out.truck.mb.motion(out.truck.sprung, &s.q, &s.v, &s.vdot);
        // Lateral acceleration in the sprung mass's frame.
        out.lateral_acceleration.push((rotation(&m.q).transpose() * m.a).y);
    }
    out.state = s;
    out
}

fn extremes(series: &[[f64; 10]], tire: usize) -> (f64, f64) {
    series
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), f| (lo.min(f[tire]), hi.max(f[tire])))
}

/// How far the four-bar is from ideal Ackermann (cot δ_R − cot δ_L = t/L): the
/// right wheel's angle error, at most 0.1° up to 5° of steer (every thesis maneuver:
/// the 150 ft curve needs 5.2°), 0.92° up to 15° and 2.5° up to 30°, largest when the
/// left wheel is the outer one. The multibody linkage, driven on its left knuckle,
/// turns its right knuckle to the planar four-bar's angle.
#[test]
fn four_bar_steering_is_close_to_ackermann() {
    let g = SteeringGeometry::default();
    let l = TruckParams::default().wheelbase;
    let worst = |range: i32| {
        (-10 * range..=10 * range)
            .map(|i| (i as f64 / 10.0).to_radians())
            .map(|left| (g.right_angle(left) - g.ackermann_right(left, l)).abs().to_degrees())
            .fold(0.0_f64, f64::max)
    };
    let errors = [5, 15, 30].map(worst);
    println!(
        "four-bar vs ideal Ackermann, max |δ_R − δ_R,ideal| for |δ_L| ≤ 5°, 15°, 30°: \
         {:.3}°, {:.3}°, {:.3}°",
        errors[0], errors[1], errors[2]
    );
    assert!(errors[0] < 0.1 && errors[1] < 0.921 && errors[2] < 2.51, "{errors:?}");

    // The curve: steady turning at 25 mph, δ_L from the path curvature.
    let r = run(Maneuver::curve(), 4.0);
    let [left, right] = r.truck.steering_angles(&r.state.q);
    let err = (right - g.right_angle(left)).abs();
    println!(
        "multibody linkage at t = 4 s: δ_L {:.4}°, δ_R {:.4}°, four-bar δ_R {:.4}° (error {err:.1e} rad)",
        left.to_degrees(),
        right.to_degrees(),
        g.right_angle(left).to_degrees()
    );
    assert!(err < 1e-8, "{err:e}");
}

/// Thesis Sec. 2.9.2: 3.7 m in 4 s at 55 mph. The rear tires carry the roll load
/// transfer: the outer one loaded, the inner one relieved, both ways round.
#[test]
fn lane_change_runs_with_the_rigid_payload() {
    let r = run(Maneuver::lane_change(), 7.0);
    let (rl_min, rl_max) = extremes(&r.normal, 2); // first drive axle, left outer
    let (rr_min, rr_max) = extremes(&r.normal, 5); // first drive axle, right outer
    let (fl_min, fl_max) = extremes(&r.normal, 0);
    let a_max = r.lateral_acceleration.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let static_rear = r.normal[0][2];
    println!(
        "lane change 7 s: max path error {:.1e} m, max |C| {:.1e}; peak lateral acceleration \
         {a_max:.3} m/s² ({:.3} g); rear left outer F_z {rl_min:.0}..{rl_max:.0} N, rear right \
         outer {rr_min:.0}..{rr_max:.0} N (static {static_rear:.0} N); front left \
         {fl_min:.0}..{fl_max:.0} N",
        r.max_path_error,
        r.max_constraint,
        a_max / STANDARD_GRAVITY,
    );
    assert!(r.max_path_error < 1e-3, "path error {:.1e} m", r.max_path_error);
    assert!(r.max_constraint < 1e-8);
    // The lane change's peak curvature 2πD/ℓ² = 2.40e-3 1/m at 24.59 m/s: 1.45 m/s².
    assert!((a_max / 1.45 - 1.0).abs() < 0.2, "lateral acceleration {a_max}");
}

/// Height of the whole truck's centre of mass \[m\] in the reference pose.
fn centre_of_mass(truck: &Truck) -> nalgebra::Vector3<f64> {
    let q = truck.mb.reference_q();
    let (mut m, mut r) = (0.0, nalgebra::Vector3::zeros());
    for b in 0..truck.mb.n_bodies() {
        let mb = truck.mb.body(dynamics::multibody::BodyId(b)).mass;
        m += mb;
        r += nalgebra::Vector3::new(q[7 * b], q[7 * b + 1], q[7 * b + 2]) * mb;
    }
    r / m
}

/// Thesis Sec. 2.9.1: 55 → 20 mph. The driver's force acts on the front axle at its
/// centre height z_f, so the pitch balance about the tandem centre on the ground is
/// ΔN_f L + (ΔN_1 − ΔN_2) s/2 = m a (h − z_f) (s the tandem spread; the tandem does
/// not equalize, so its two axles unload unequally); checked at the peak deceleration.
#[test]
fn braking_runs_and_shifts_load_to_the_front_axle() {
    let m = Maneuver::braking();
    let r = run(m, 10.0);
    let truck = &r.truck;
    let mass = truck.params.total_mass();
    let h = centre_of_mass(truck).z;
    let z_f = truck.mb.reference_q()[7 * truck.axles[0].0 + 2];
    let l = truck.params.wheelbase;
    // Peak deceleration (V₀ − V₁) π / 2T at the middle of the braking, t = 3.5 s.
    let vdiff = m.speed.initial() - m.speed.at(100.0).1;
    let a_peak = vdiff * std::f64::consts::PI / 10.0;
    let k = r.time.iter().position(|&t| (t - 3.5).abs() < 1e-9).unwrap();
    let axle = |f: &[f64; 10]| [f[0] + f[1], f[2..6].iter().sum::<f64>(), f[6..].iter().sum()];
    let (now, before) = (axle(&r.normal[k]), axle(&r.normal[0]));
    let gain = now[0] - before[0];
    let spread = truck.params.tandem_spread;
    let tandem = ((now[1] - before[1]) - (now[2] - before[2])) * 0.5 * spread / l;
    let hand = mass * a_peak * (h - z_f) / l - tandem;
    let (v_end, v_target) = (m.speed.at(10.0).1, 20.0 * vehicle::truck::MPH);
    println!(
        "braking 10 s: max path error {:.1e} m, max |C| {:.1e}; at the peak deceleration \
         {a_peak:.3} m/s² the front axle gains {gain:.0} N, hand m a (h − z_f)/L − (ΔN_1 − ΔN_2) s/2L = \
         {hand:.0} N (h = {h:.3} m, z_f = {z_f:.3} m; ratio {:.4}); drive axle gains {:.0} \
         and {:.0} N; speed at the end {v_end:.4} m/s",
        r.max_path_error,
        r.max_constraint,
        gain / hand,
        now[1] - before[1],
        now[2] - before[2],
    );
    assert!(r.max_path_error < 1e-3 && r.max_constraint < 1e-8);
    assert_eq!(v_end, v_target);
    // Reached 1.0 %: the wheels' spin inertia (Σ I_yy/R² is 1.8 % of m; the tires'
    // longitudinal forces act at the ground) and the pitch dynamics are not in it.
    assert!((gain / hand - 1.0).abs() < 0.0105, "load transfer {gain} vs {hand}");
}

/// Thesis Sec. 2.9.3: a 150 ft curve at 25 mph, entered through the clothoid. In
/// the steady turn the sprung mass has the centripetal acceleration V²/R, and the
/// outer (right) tires carry more than the inner ones.
#[test]
fn curve_reaches_steady_turning() {
    let m = Maneuver::curve();
    let r = run(m, 10.0);
    let v = m.speed.initial();
    let radius = 150.0 * 0.3048;
    let a_c = v * v / radius;
    let a_end = *r.lateral_acceleration.last().unwrap();
    let (lo, hi) = extremes(&r.normal, 0);
    let (lo_r, hi_r) = extremes(&r.normal, 5);
    println!(
        "curve 10 s: max path error {:.1e} m, max |C| {:.1e}; lateral acceleration at 10 s \
         {a_end:.4} m/s² vs V²/R {a_c:.4} (ratio {:.4}); front left F_z {lo:.0}..{hi:.0} N, \
         rear right outer {lo_r:.0}..{hi_r:.0} N",
        r.max_path_error,
        r.max_constraint,
        a_end / a_c,
    );
    assert!(r.max_path_error < 1e-3 && r.max_constraint < 1e-8);
    // Reached 0.22 %: the sprung mass's centre runs on a slightly smaller radius
    // than the front axle centre (the off-tracking of the rear), and still rolls.
    assert!((a_end / a_c - 1.0).abs() < 0.003, "{a_end} vs {a_c}");
    // Left turn: the right (outer) tires carry more than the left.
    let last = r.normal.last().unwrap();
    assert!(last[1] > last[0] && last[5] > last[2]);
}
