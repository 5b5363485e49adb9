//! The pendulum liquid against the quasi-static one (steady states), potential theory
//! (frequencies), momentum (the force from the com's motion) and its damping ratio.
//! Tolerances are the errors reached, rounded up.

use nalgebra::{Vector2, Vector3};

use super::*;
use crate::analysis::{crossing_frequency, fit_damped};
use crate::quasi_static::QuasiStaticLiquid;

const G: f64 = 9.81;
const WATER: f64 = 1000.0;
/// Water's kinematic viscosity \[m²/s\].
const NU: f64 = 1e-6;

fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -G)
}

fn moving(a: Vector3<f64>) -> TankMotion<f64> {
    TankMotion { a, ..TankMotion::at_rest() }
}

fn truck_liquid(fill: f64, damping: Option<f64>) -> PendulumLiquid {
    let shape = TankShape::truck();
    let mut modes = PendulumModes::potential_flow(&shape, fill, G, NU).unwrap();
    if let Some(zeta) = damping {
        modes.damping = Vector2::repeat(zeta);
    }
    PendulumLiquid::new(shape, fill, WATER, &-Vector3::new(0.0, 0.0, G), modes).unwrap()
}

#[test]
fn a_steady_acceleration_settles_on_the_quasi_static_liquid() {
    // 0.3 g lateral and 0.2 g braking at once, held until the swing has died out
    // (critically damped for 30 s: the slower, longitudinal mode at 1.7 rad/s decays by
    // e^(−51)). Reached: force 1.4e-16, torque 1.0e-15 of m g, com 9e-16 m.
    let a = Vector3::new(-0.2 * G, 0.3 * G, 0.0);
    let mut liquid = truck_liquid(0.5, Some(1.0));
    for _ in 0..3000 {
        liquid.step(&gravity(), &moving(a), 0.01).unwrap();
    }
    let shape = TankShape::truck();
    let mut quasi = QuasiStaticLiquid::new(shape, 0.5, WATER, &(gravity() - a)).unwrap();
    let expected = quasi.wrench(&gravity(), &moving(a)).unwrap();
    let got = liquid.wrench(&gravity(), &moving(a));
    let weight = liquid.properties().mass * G;
    assert!(
        (got.force - expected.force).amax() < 1e-14 * weight,
        "{:?}",
        got.force - expected.force
    );
    assert!(
        (got.torque - expected.torque).amax() < 1e-14 * weight,
        "{:?}",
        got.torque - expected.torque
    );
    assert!((liquid.properties().com - quasi.properties().com).amax() < 2e-15);
}

/// The com's lateral and longitudinal swing after a release from a small tilt, sampled
/// every `interval` for `duration`, with the tank at rest.
fn release(
    liquid: &mut PendulumLiquid,
    tilt: Vector2<f64>,
    duration: f64,
    interval: f64,
) -> (Vec<f64>, Vec<Vector3<f64>>) {
    let start = PendulumState { angle: tilt, rate: Vector2::zeros() };
    liquid.set_state(start).unwrap();
    let steps = (duration / interval).round() as usize;
    let mut times = Vec::with_capacity(steps);
    let mut coms = Vec::with_capacity(steps);
    for i in 0..steps {
        times.push(i as f64 * interval);
        coms.push(liquid.properties().com);
        liquid.step(&gravity(), &moving(Vector3::zeros()), interval).unwrap();
    }
    (times, coms)
}

#[test]
fn small_swings_have_potential_theorys_frequencies() {
    // The lateral mode of the truck tank half full and 0.8 full, and the longitudinal
    // one half full, from the com's zero crossings over 15 s sampled at 10 ms.
    // Reached: 6e-6 half full, 8.2e-5 at 0.8 (the crossings' interpolation).
    let shape = TankShape::truck();
    for (fill, axis) in
        [(0.5, SloshAxis::Lateral), (0.8, SloshAxis::Lateral), (0.5, SloshAxis::Longitudinal)]
    {
        let expected = shape.sloshing_mode(fill, G, axis).unwrap().omega;
        let mut liquid = truck_liquid(fill, Some(0.0));
        let tilt = match axis {
            SloshAxis::Lateral => Vector2::new(0.01, 0.0),
            SloshAxis::Longitudinal => Vector2::new(0.0, 0.01),
        };
        let (t, com) = release(&mut liquid, tilt, 15.0, 0.01);
        let along: Vec<f64> =
            com.iter().map(|c| if axis == SloshAxis::Lateral { c.y } else { c.x }).collect();
        let omega = crossing_frequency(&t, &along).unwrap();
        assert!(
            (omega / expected - 1.0).abs() < 1e-4,
            "fill {fill} {axis:?}: {omega} against {expected}"
        );
    }
}

#[test]
fn the_swing_decays_at_its_damping_ratio() {
    // ζ = 0.02 lateral, fitted from the com's record. Reached: 8e-8 relative.
    let mut liquid = truck_liquid(0.5, Some(0.02));
    let (t, com) = release(&mut liquid, Vector2::new(0.02, 0.0), 20.0, 0.005);
    let y: Vec<f64> = com.iter().map(|c| c.y).collect();
    let fit = fit_damped(&t, &y).unwrap();
    assert!((fit.damping_ratio() / 0.02 - 1.0).abs() < 1e-6, "{}", fit.damping_ratio());
}

#[test]
fn the_force_is_the_rate_of_the_liquids_momentum() {
    // With the tank at rest, F = m g − m c̈: compared with the com's second difference
    // over the record (h = 5 ms, error ~h² c⁗/12). Reached: 3.5e-5 of the sloshing
    // force's amplitude.
    let mut liquid = truck_liquid(0.5, Some(0.01));
    let interval = 0.005;
    let tilt = Vector2::new(0.1, 0.05);
    liquid.set_state(PendulumState { angle: tilt, rate: Vector2::zeros() }).unwrap();
    let mass = liquid.properties().mass;
    let mut coms = Vec::new();
    let mut forces = Vec::new();
    for _ in 0..800 {
        coms.push(liquid.properties().com);
        forces.push(liquid.wrench(&gravity(), &moving(Vector3::zeros())).force);
        liquid.step(&gravity(), &moving(Vector3::zeros()), interval).unwrap();
    }
    let amplitude = forces.iter().map(|f| f.y.abs()).fold(0.0, f64::max);
    let worst = (1..coms.len() - 1)
        .map(|i| {
            let accel = (coms[i + 1] - 2.0 * coms[i] + coms[i - 1]) / (interval * interval);
            (forces[i] - (gravity() - accel) * mass).amax()
        })
        .fold(0.0, f64::max);
    assert!(worst < 5e-5 * amplitude, "{worst} of {amplitude}");
}

#[test]
fn a_large_swing_stays_bounded_and_keeps_its_volume() {
    // A 1 g lateral step on and off, undamped: the surface swings past 45° and back;
    // the angles stay within the step's reach and the volume stays exact.
    let mut liquid = truck_liquid(0.5, Some(0.0));
    let volume = liquid.properties().volume;
    for i in 0..1000 {
        let a = if i < 100 { Vector3::new(0.0, G, 0.0) } else { Vector3::zeros() };
        liquid.step(&gravity(), &moving(a), 0.01).unwrap();
        let angle = liquid.state().angle;
        assert!(angle.amax() < 1.6, "step {i}: {angle:?}");
        assert!((liquid.properties().volume / volume - 1.0).abs() < 1e-12);
    }
}

#[test]
fn directional_derivatives_hold_the_state() {
    // The wrench's derivative in the tank's acceleration and rotation, the surface
    // swinging: dual numbers against central differences (step 1e-5) of the wrench
    // with the state held. Reached: 2e-10 of the largest entry.
    use num_dual::Dual64;
    let mut liquid = truck_liquid(0.5, None);
    liquid
        .set_state(PendulumState { angle: Vector2::new(0.2, -0.1), rate: Vector2::new(0.3, 0.1) })
        .unwrap();
    let q = nalgebra::Vector4::new(0.99, 0.05, 0.1, 0.0);
    let base = TankMotion {
        q,
        a: Vector3::new(-2.0, 1.5, 0.3),
        w: Vector3::new(0.1, 0.05, 0.4),
        dw: Vector3::new(0.2, -0.1, 0.3),
        ..TankMotion::at_rest()
    };
    let direction = Vector3::new(0.3, -0.7, 0.2);
    for which in 0..3 {
        let seed = |k: usize| if k == which { direction } else { Vector3::zeros() };
        let dual = |v: Vector3<f64>, s: Vector3<f64>| v.zip_map(&s, Dual64::new);
        let seeded = TankMotion {
            r: Vector3::zeros(),
            v: Vector3::zeros(),
            q: q.map(Dual64::from),
            a: dual(base.a, seed(0)),
            w: dual(base.w, seed(1)),
            dw: dual(base.dw, seed(2)),
        };
        let exact = liquid.wrench(&gravity(), &seeded);
        let at = |t: f64| {
            let moved = TankMotion {
                a: base.a + seed(0) * t,
                w: base.w + seed(1) * t,
                dw: base.dw + seed(2) * t,
                ..base
            };
            liquid.wrench(&gravity(), &moved)
        };
        let h = 1e-5;
        let (plus, minus) = (at(h), at(-h));
        let force = (plus.force - minus.force) / (2.0 * h);
        let torque = (plus.torque - minus.torque) / (2.0 * h);
        let scale = force.amax().max(torque.amax());
        let error = (exact.force.map(|x| x.eps) - force)
            .amax()
            .max((exact.torque.map(|x| x.eps) - torque).amax());
        assert!(error < 5e-10 * scale, "seed {which}: {error} of {scale}");
    }
}
