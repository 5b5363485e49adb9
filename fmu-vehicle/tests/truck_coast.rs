//! Straight-line coast at 55 mph (issue 4, "if time remains" of the truck session):
//! the settled truck is given 24.59 m/s with every wheel at free rolling and coasts
//! on the flat road. Only rolling resistance slows it (no aerodynamic drag, no
//! driveline), so it must decelerate at
//!
//! ```text
//!     a = f_r g · m R_l / (m R_l + Σ I_yy / R_e)       (≈ f_r g, 1.9 % less)
//! ```
//!
//! from m V̇ = Σ F_x, I Ω̇ = −R_l F_x − f_r F_z R_l and Ω = V/R_e per wheel.

use dynamics::{GeneralizedAlpha, Params, State, System};
use vehicle::truck::{Truck, TruckParams, STANDARD_GRAVITY};

#[test]
fn coasting_truck_decelerates_at_the_rolling_resistance() {
    // Settle with ten times the tire damping (no change to the static pose), then
    // coast with the thesis truck.
    let mut settling = TruckParams::default();
    settling.tire.radial_damping *= 10.0;
    let mut settle = Truck::new(settling, None);
    let q = settle.mb.reference_q();
    let q = settle.settle(&q, 3.0, 5e-3).unwrap().state.q;
    let mut truck = Truck::new(TruckParams::default(), None);
    let speed = 55.0 * 0.44704;
    let v = truck.rolling_velocities(&q, speed);

    let h = 5e-3;
    let mb = &mut truck.mb;
    let mut int =
        GeneralizedAlpha::new(mb, Params { h, rho_inf: 0.8, ..Params::default() }).unwrap();
    let mut s = State::new(0.0, &q, &v, mb.n_c());
    int.initialize(mb, &mut s).unwrap();
    let sprung = truck.sprung;
    let vx =
        |mb: &dynamics::multibody::Multibody, s: &State| mb.motion(sprung, &s.q, &s.v, &s.vdot).v.x;
    // 1 s to let the slip build up, then a least-squares slope over 1..3 s.
    let (t0, t1) = (1.0, 3.0);
    let (mut drift, mut samples) = (0.0_f64, Vec::new());
    let n = (t1 / h) as u32;
    for i in 1..=n {
        let r = int.integrate_to(mb, &mut s, i as f64 * h).unwrap();
        drift = drift.max(r.constraint_residual);
        if s.t >= t0 - 1e-12 {
            samples.push((s.t, vx(mb, &s)));
        }
    }
    let k = samples.len() as f64;
    let (st_, sv) = samples.iter().fold((0.0, 0.0), |a, (t, v)| (a.0 + t, a.1 + v));
    let (tm, vm) = (st_ / k, sv / k);
    let (num, den) = samples
        .iter()
        .fold((0.0, 0.0), |a, (t, v)| (a.0 + (t - tm) * (v - vm), a.1 + (t - tm) * (t - tm)));
    let decel = -num / den;
    let v_end = vx(mb, &s);

    let p = &truck.params;
    let outs = truck.tire_outputs(&s.q, &s.v);
    let (rl, re) = outs.iter().flatten().fold((0.0, 0.0), |a, o| {
        (a.0 + o.contact.loaded_radius * o.fz, a.1 + o.contact.rolling_radius * o.fz)
    });
    let w: f64 = outs.iter().flatten().map(|o| o.fz).sum();
    let (rl, re) = (rl / w, re / w);
    let m = p.total_mass();
    let spin_inertia = 10.0 * p.wheel.inertia.y;
    let fr_g = p.tire.rolling_resistance * STANDARD_GRAVITY;
    let expected = fr_g * m * rl / (m * rl + spin_inertia / re);
    let err = (decel / expected - 1.0).abs();
    println!(
        "truck coast from 55 mph, slope over 1-3 s: deceleration {decel:.5} m/s² vs \
         f_r g {fr_g:.5} and f_r g with spin inertia {expected:.5} (rel. error {err:.2e}); \
         speed at 3 s {:.4} m/s; max |C| {drift:.1e}; kappa front {:.2e}",
        v_end,
        outs[0].map_or(0.0, |o| o.contact.kappa),
    );
    assert!(err < 1e-3, "coast deceleration {decel} vs {expected}");
    assert!(drift < 1e-8, "constraint drift {drift:.1e}");
}
