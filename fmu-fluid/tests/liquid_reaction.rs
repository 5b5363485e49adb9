//! The momentum-balance wrench and the mass coupling of `liquid::reaction`, which the
//! master's monolithic mode couples the liquid to a vehicle with.
//!
//! - At a hydrostatic state, and at any state up to the free rows' residual, the
//!   momentum-balance wrench equals the contact (wall) form: the internal forces
//!   do no work in a rigid motion. That holds only if they are objective, and it is
//!   tested in a box with exact walls and in the truck tank held by contact.
//! - The coupling rows are the exact derivatives of that wrench by ë, and of the
//!   residual by the tank's accelerations, and the rigid mass matrix is minus the
//!   wrench's derivative by those accelerations, in a tilted tank. All are affine,
//!   so central differences are exact up to rounding.

mod liquid_common;

use dynamics::port::scalar_first;
use dynamics::{Point, System};
use fluid::liquid::wrench::{generalized_wrench, Wrench};
use fluid::liquid::{LiquidBody, LiquidParams, TankMotion};
use liquid_common::{box_body, hydrostatic, truck_body, Lcg};
use nalgebra::{UnitQuaternion, Vector3};

/// A tilted, turning, accelerating tank.
fn violent_motion() -> TankMotion {
    TankMotion {
        q: scalar_first(&UnitQuaternion::from_euler_angles(0.1, -0.05, 0.3)),
        a: Vector3::new(1.0, -2.9, 0.4),
        w: Vector3::new(0.2, 0.1, -0.3),
        dw: Vector3::new(-0.5, 0.3, 0.8),
        ..TankMotion::at_rest()
    }
}

/// Resultant and moment of the free rows' residual `r` at `q`.
fn free_residual_wrench(body: &LiquidBody, q: &[f64], r: &[f64]) -> Wrench {
    let e = body.global_coordinates(q);
    let mut global = vec![0.0; e.len()];
    body.dofs().expand(r, &mut global);
    generalized_wrench(&e, &global, |_| true)
}

/// |momentum form − contact form − (the free rows' residual)| over the weight, at a
/// perturbed moving state of `body` about `q`.
fn objectivity_gap(body: &mut LiquidBody, q: &[f64], seed: u64) -> f64 {
    let mut rng = Lcg(seed);
    let n = q.len();
    let q: Vec<f64> = q.iter().zip(rng.vector(n, 1e-3)).map(|(a, b)| a + b).collect();
    let (v, vdot) = (rng.vector(n, 0.3), rng.vector(n, 2.0));
    body.set_motion(violent_motion());
    let x = Point { q: &q, v: &v, vdot: &vdot, lambda: &[] };
    let momentum = body.inertial_wrench(&x).unwrap().tank;
    let contact = body.wrench(&x).unwrap().tank;
    let mut r = vec![0.0; n];
    body.residual(0.0, &x, &mut r).unwrap();
    let free = free_residual_wrench(body, &q, &r);
    let weight = body.mass().total() * 9.81;
    // On the liquid, momentum = contact + walls + free residual: on the tank, minus.
    let gap = momentum.force - contact.force + free.force;
    let torque_gap = momentum.torque - contact.torque + free.torque;
    println!(
        "|ΔF|/W {:.1e}, |ΔT|/(W·1 m) {:.1e} (free residual {:.1e} W)",
        gap.norm() / weight,
        torque_gap.norm() / weight,
        free.force.norm() / weight
    );
    (gap.norm() + torque_gap.norm()) / weight
}

#[test]
fn momentum_wrench_is_the_contact_wrench_at_rest_and_internal_forces_are_objective() {
    let mut body = box_body(0.5, [2, 1, 2], LiquidParams::default());
    let (q, _) = hydrostatic(&mut body);
    let zero = vec![0.0; q.len()];
    let x = Point { q: &q, v: &zero, vdot: &zero, lambda: &[] };
    let weight = body.mass().total() * 9.81;
    let a = body.inertial_wrench(&x).unwrap().world;
    let b = body.wrench(&x).unwrap().world;
    let rest = ((a.force - b.force).norm() + (a.torque - b.torque).norm()) / weight;
    println!("box at rest: |momentum − walls| / W = {rest:.1e}");
    assert!(rest < 5e-12, "{rest}");
    assert!(objectivity_gap(&mut body, &q, 7) < 2e-14);

    let (mut truck, q) = truck_body([2, 2, 1]);
    assert!(objectivity_gap(&mut truck, &q, 11) < 2e-14);
}

#[test]
fn coupling_rows_are_the_derivatives_of_wrench_and_residual() {
    let (mut body, q) = truck_body([2, 2, 1]);
    let n = q.len();
    let mut rng = Lcg(3);
    let (v, vdot) = (rng.vector(n, 0.3), rng.vector(n, 2.0));
    let motion = violent_motion();
    body.set_motion(motion);
    let rows = body.rigid_coupling(&q).unwrap();
    let a = motion.orientation();
    let h = 1e-2;
    let (mut worst_w, mut worst_r, mut scale) = (0.0f64, 0.0f64, 0.0f64);
    for k in (0..n).step_by(7) {
        // ∂W/∂ë_k (tank frame) = −(force, torque) of row k.
        let mut plus = vdot.clone();
        plus[k] += h;
        let mut minus = vdot.clone();
        minus[k] -= h;
        let mut w = |acc: &[f64]| {
            let x = Point { q: &q, v: &v, vdot: acc, lambda: &[] };
            body.inertial_wrench(&x).unwrap().tank
        };
        let (wp, wm) = (w(&plus), w(&minus));
        let d_force = (wp.force - wm.force) / (2.0 * h);
        let d_torque = (wp.torque - wm.torque) / (2.0 * h);
        worst_w =
            worst_w.max((d_force + rows[k].force).norm()).max((d_torque + rows[k].torque).norm());
        scale = scale.max(rows[k].force.norm());
    }
    // ∂r_k/∂(a, α) in the world = (A force_k, A torque_k)ᵀ.
    let x = Point { q: &q, v: &v, vdot: &vdot, lambda: &[] };
    for axis in 0..6 {
        let mut r = [vec![0.0; n], vec![0.0; n]];
        for (side, sign) in [(0, 1.0), (1, -1.0)] {
            let mut m = motion;
            let d = Vector3::ith(axis % 3, sign * h);
            if axis < 3 {
                m.a += d;
            } else {
                m.dw += d;
            }
            body.set_motion(m);
            body.residual(0.0, &x, &mut r[side]).unwrap();
        }
        for row in &rows {
            let world = if axis < 3 { a * row.force } else { a * row.torque };
            let fd = (r[0][row.free] - r[1][row.free]) / (2.0 * h);
            worst_r = worst_r.max((fd - world[axis % 3]).abs());
        }
    }
    // −∂W/∂(a, α) in the tank frame is the rigid mass matrix: W is affine in them.
    let (rigid, mut worst_m) = (body.rigid_mass(&q).unwrap(), 0.0f64);
    for axis in 0..6 {
        let mut w = [(Vector3::zeros(), Vector3::zeros()); 2];
        for (side, sign) in [(0, 1.0), (1, -1.0)] {
            let mut m = motion;
            let d = a * Vector3::ith(axis % 3, sign * h);
            if axis < 3 {
                m.a += d;
            } else {
                m.dw += d;
            }
            body.set_motion(m);
            let t = body.inertial_wrench(&x).unwrap().tank;
            w[side] = (t.force, t.torque);
        }
        let fd = [(w[0].0 - w[1].0) / (2.0 * h), (w[0].1 - w[1].1) / (2.0 * h)];
        for r in 0..6 {
            worst_m = worst_m.max((fd[r / 3][r % 3] + rigid[(r, axis)]).abs());
        }
    }
    let mass = body.mass().total();
    println!(
        "coupling rows: ∂W/∂ë {worst_w:.1e}, ∂r/∂(a, α) {worst_r:.1e} (rows up to {scale:.1} \
         kg); rigid mass {worst_m:.1e} (liquid {mass:.0} kg)"
    );
    assert!(worst_w < 2e-12 * scale && worst_r < 1e-12 * scale, "{worst_w} {worst_r}");
    assert!((rigid[(0, 0)] - mass).abs() < 1e-12 * mass, "{} vs {mass}", rigid[(0, 0)]);
    assert!(worst_m < 5e-13 * mass, "rigid mass {worst_m:e}");
}
