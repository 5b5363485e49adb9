//! vehicle = truck through the FMI layer's safe [`Instance`]: the maneuver runs with
//! its path error in the outputs, the directional derivative is the sprung mass's
//! exact instantaneous response, output derivatives agree with the trajectory, FMU
//! states replay bit for bit, and bad parameters are named.

use fmi2::slave::{Derivative, Instance, Logger};
use nalgebra::{Matrix3, Vector3};

use super::tests::{names, vr, Fmu};
use super::VehicleModel;
use crate::truck::{composite, TruckParams};
use crate::variables::{info, MANEUVER_CURVE, VEHICLE_TRUCK};

/// A truck instance with `maneuver`, `parameters` set, initialized at t = 0 under
/// the liquid wrench `wrench`.
fn truck(maneuver: i32, parameters: &[(&str, f64)], wrench: &[(&str, f64)]) -> Fmu {
    let mut f = Fmu::instantiate(parameters);
    let t = &info().variables;
    f.i.set_integer(
        &[t.integer_vr("vehicle"), t.integer_vr("maneuver")],
        &[VEHICLE_TRUCK, maneuver],
    )
    .unwrap();
    f.i.setup_experiment(0.0, None).unwrap();
    f.i.enter_initialization_mode().unwrap();
    f.set(wrench);
    f.i.exit_initialization_mode().unwrap();
    f
}

fn wrench_inputs() -> Vec<String> {
    [names("wrench.f", 3), names("wrench.t", 3)].concat()
}

/// The curve with a 5 ms step, a light wrench to make every input count.
const WRENCH: [(&str, f64); 6] = [
    ("wrench.f[1]", 400.0),
    ("wrench.f[2]", -900.0),
    ("wrench.f[3]", -2000.0),
    ("wrench.t[1]", 150.0),
    ("wrench.t[2]", -80.0),
    ("wrench.t[3]", 60.0),
];

/// The sprung mass carries the tank and has no joint, only springs, dampers (whose
/// forces do not change at once) and the wrench: so at fixed (q, v) a force F at the
/// tank origin d from its centre and a torque T give exactly
/// α = J⁻¹(d × F + T), a_tank = F/m + α × d (J the world inertia).
#[test]
fn directional_derivative_is_the_sprung_mass_response() {
    let mut f = truck(MANEUVER_CURVE, &[("solver.step", 5e-3)], &WRENCH);
    for _ in 0..40 {
        f.step(0.05);
    }
    let p = TruckParams::default();
    let (m, centre, j_body) = composite(&p.sprung_parts());
    let q = f.get(&names("tank.q", 4));
    let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        q[0], q[1], q[2], q[3],
    ))
    .to_rotation_matrix()
    .into_inner();
    let d = rot * (p.tank.pos - centre);
    let j_inv = (rot * j_body * rot.transpose()).try_inverse().unwrap();
    let cross = d.cross_matrix();
    // Columns F (3) then T (3); rows a (3) then dw (3).
    let da_df = Matrix3::identity() / m - cross * j_inv * cross;
    let (dw_df, dw_dt, da_dt) = (j_inv * cross, j_inv, -cross * j_inv);
    let outs = [names("tank.a", 3), names("tank.dw", 3)].concat();
    let jac = f.jacobian(&outs, &wrench_inputs());
    let mut worst = 0.0_f64;
    for (c, col) in jac.iter().enumerate() {
        for (r, x) in col.iter().enumerate() {
            let block = match (r < 3, c < 3) {
                (true, true) => da_df,
                (true, false) => da_dt,
                (false, true) => dw_df,
                (false, false) => dw_dt,
            };
            let expected = block[(r % 3, c % 3)];
            worst = worst.max((x - expected).abs() * m);
        }
    }
    println!("truck ∂(a, dw)/∂wrench against the rigid sprung mass: max error × m = {worst:.1e}");
    // Reached 8e-16 (times m, so relative to 1/m): exact up to rounding.
    assert!(worst < 1e-13, "{worst:e}");
}

/// Output derivatives by differences along the trajectory: d tank.r/dt = tank.v,
/// d tank.v/dt = tank.a = d² tank.r/dt², to the O(ε²) of the differences.
#[test]
fn output_derivatives_follow_the_motion() {
    let mut f = truck(MANEUVER_CURVE, &[("solver.step", 5e-3)], &[]);
    for _ in 0..10 {
        f.step(0.2);
    }
    let (r, v) = (names("tank.r", 3), names("tank.v", 3));
    let vrs: Vec<u32> = r.iter().chain(&v).map(|n| vr(n)).collect();
    let mut d1 = vec![0.0; 6];
    let mut d2 = vec![0.0; 6];
    f.i.get_output_derivatives(&vrs, &[1; 6], &mut d1).unwrap();
    f.i.get_output_derivatives(&vrs, &[2; 6], &mut d2).unwrap();
    let (vel, acc) = (f.get(&v), f.get(&names("tank.a", 3)));
    let mut worst = [0.0_f64; 3];
    for i in 0..3 {
        worst[0] = worst[0].max((d1[i] - vel[i]).abs());
        worst[1] = worst[1].max((d1[3 + i] - acc[i]).abs());
        worst[2] = worst[2].max((d2[i] - acc[i]).abs());
    }
    println!(
        "truck output derivatives at 2 s: |ṙ − v| {:.1e} m/s, |v̇ − a| {:.1e} m/s², |r̈ − a| {:.1e} m/s² (|a| {:.2})",
        worst[0],
        worst[1],
        worst[2],
        Vector3::from_column_slice(&acc).norm()
    );
    // Reached 2.5e-7, 1.3e-8, 8.6e-9: the O(ε²) of the differences (ε = 1 ms).
    assert!(worst[0] < 3e-7 && worst[1] < 2e-8 && worst[2] < 1e-8, "{worst:?}");
}

/// A state taken mid-curve, serialized and restored into a second instance, replays
/// the next steps bit for bit.
#[test]
fn truck_state_replays_bit_for_bit() {
    let mut f = truck(MANEUVER_CURVE, &[("solver.step", 5e-3)], &WRENCH);
    for _ in 0..10 {
        f.step(0.1);
    }
    let (snapshot, t) = (f.i.get_state().unwrap(), f.t);
    let bytes = f.i.serialize(snapshot).unwrap();
    let outs = [names("tank.r", 3), names("tank.a", 3), names("tire.normal", 10)].concat();
    let run = |f: &mut Fmu| {
        (0..5)
            .flat_map(|_| {
                f.step(0.1);
                f.get(&outs)
            })
            .collect::<Vec<f64>>()
    };
    let first = run(&mut f);
    f.i.set_state(snapshot).unwrap();
    f.t = t;
    assert_eq!(run(&mut f), first);
    let mut g = truck(MANEUVER_CURVE, &[("solver.step", 5e-3)], &WRENCH);
    let restored = g.i.deserialize(&bytes).unwrap();
    g.i.set_state(restored).unwrap();
    g.t = t;
    assert_eq!(run(&mut g), first);
}

/// Bad maneuver settings are refused at initialization with the variable named.
#[test]
fn bad_maneuver_parameters_are_named() {
    for (name, value, expect) in [
        ("curve.radius", 3.0, "curve.radius = 3"),
        ("curve.spiral", 200.0, "curve.spiral = 200"),
        ("tank.position[3]", -1.0, "tank.position"),
        ("payload.inertia[1]", 1e6, "payload.inertia"),
    ] {
        let mut i: Instance<VehicleModel> =
            Instance::new(Logger::new(None, std::ptr::null_mut(), "test", false));
        let t = &info().variables;
        i.set_integer(
            &[t.integer_vr("vehicle"), t.integer_vr("maneuver")],
            &[VEHICLE_TRUCK, MANEUVER_CURVE],
        )
        .unwrap();
        i.set_real(&[vr(name)], &[value]).unwrap();
        i.setup_experiment(0.0, None).unwrap();
        let err = i.enter_initialization_mode().and_then(|_| i.exit_initialization_mode());
        let message = format!("{:?}", err.expect_err(name));
        assert!(message.contains(expect), "{name}: {message}");
    }
    // The path error is zero while driven, and a derivative seed outside the
    // inputs is refused by the layer.
    let mut f = truck(MANEUVER_CURVE, &[], &[]);
    f.step(0.01);
    assert!(f.one("path.error") < 1e-12);
    let d =
        Derivative { unknowns: &[vr("tank.a[1]")], knowns: &[vr("maneuver.speed")], seed: &[1.0] };
    let mut out = [f64::NAN];
    assert!(f.i.directional_derivative(&d, &mut out).is_err());
}

/// A liquid carried by another FMU: its weight, the initial wrench, sets the
/// reference pose, so the truck starts in equilibrium under it (tires carrying truck
/// and liquid, the tank at rest in acceleration) instead of dropping onto its springs.
#[test]
fn initial_wrench_weight_is_the_equilibrium() {
    let liquid = 5464.7 * crate::truck::STANDARD_GRAVITY;
    let mut f = truck(
        crate::variables::MANEUVER_STRAIGHT,
        &[("payload.mass", 0.0), ("solver.step", 5e-3)],
        &[("wrench.f[3]", -liquid)],
    );
    let p = TruckParams { payload: false, ..TruckParams::default() };
    let weight = p.total_mass() * crate::truck::STANDARD_GRAVITY + liquid;
    let tires: f64 = f.get(&names("tire.normal", 10)).iter().sum();
    let a = Vector3::from_column_slice(&f.get(&names("tank.a", 3))).norm();
    f.step(0.05);
    let later = Vector3::from_column_slice(&f.get(&names("tank.a", 3))).norm();
    // The same truck with its own payload: the start-up of the driven, rolling truck
    // (rolling resistance against the driver) moves it as much.
    let mut g = truck(crate::variables::MANEUVER_STRAIGHT, &[("solver.step", 5e-3)], &[]);
    g.step(0.05);
    let welded = Vector3::from_column_slice(&g.get(&names("tank.a", 3))).norm();
    println!(
        "initial wrench as static load: Σ F_z / weight − 1 = {:.1e}, |a| {a:.1e}, after 50 ms \
         {later:.1e} m/s² (welded payload: {welded:.1e})",
        tires / weight - 1.0
    );
    assert!((tires / weight - 1.0).abs() < 1e-12);
    assert!(a < 1e-12, "{a}");
    // Dropped onto its springs the truck would start at about g m_l / m_s = 3.5 m/s².
    assert!(later < welded, "{later} vs {welded}");
}
