//! The rigid fidelity: the liquid frozen in the tank at its fill level, the "equivalent
//! rigid body" of the thesis (Sec. 2.9, 3.6, 4.6.2). It is the baseline every sloshing
//! result is compared with.
//!
//! With the tank origin at `r`, orientation `A`, angular velocity `w` and angular
//! acceleration `dw` (world frame), the liquid's centre of mass sits at `c = A c_t`
//! from the origin and accelerates with
//!   a_c = a + dw x c + w x (w x c).
//! Newton for the liquid, with F_tank the force of the tank on it:
//!   F_tank + m g = m a_c   =>   F = -F_tank = m (g - a_c)          (on the tank)
//! Euler about the centre of mass, with J = A J_t A^T:
//!   M_C = J dw + w x (J w),
//! and moving it to the tank origin (gravity acts at the centre of mass):
//!   T = c x F - J dw - w x (J w)                                    (on the tank)
//! The functions are generic over the scalar so that dual numbers give their exact
//! derivatives (directional derivatives and output time derivatives of the FMU).

use dynamics::port::{TankMotion, Wrench};
use nalgebra::{Matrix3, Quaternion, RealField, UnitQuaternion, Vector3, Vector4};

use crate::tank::MassProperties;

pub(crate) fn lift<T: RealField + Copy>(v: &Vector3<f64>) -> Vector3<T> {
    v.map(|x| T::from_f64(x).expect("f64 converts"))
}

/// The rotation matrix of a quaternion, normalized (tank axes to world).
pub fn rotation<T: RealField + Copy>(q: &Vector4<T>) -> Matrix3<T> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
        .to_rotation_matrix()
        .into_inner()
}

/// The wrench of the frozen liquid with mass properties `liquid` (tank frame) on a tank
/// moving with `motion`, under gravity `g` (world frame); the tank's position and
/// velocity do not enter.
pub fn wrench<T: RealField + Copy>(
    liquid: &MassProperties,
    g: &Vector3<f64>,
    motion: &TankMotion<T>,
) -> Wrench<T> {
    let inertia = liquid.inertia.map(|x| T::from_f64(x).expect("f64 converts"));
    wrench_of_body(liquid.mass, &lift::<T>(&liquid.com), &inertia, g, motion)
}

/// As [`wrench`] for a body of `mass` whose centre of mass `com` and inertia about it
/// `inertia` (tank frame) are in the motion's scalar: a liquid whose shape follows the
/// motion (the quasi-static one) carries their derivatives through.
pub fn wrench_of_body<T: RealField + Copy>(
    mass: f64,
    com: &Vector3<T>,
    inertia: &Matrix3<T>,
    g: &Vector3<f64>,
    motion: &TankMotion<T>,
) -> Wrench<T> {
    let m = T::from_f64(mass).expect("f64 converts");
    let rot = rotation(&motion.q);
    let c = rot * com;
    let j = rot * inertia * rot.transpose();
    let (w, dw) = (motion.w, motion.dw);
    let a_c = motion.a + dw.cross(&c) + w.cross(&w.cross(&c));
    let force = (lift::<T>(g) - a_c) * m;
    let torque = c.cross(&force) - j * dw - w.cross(&(j * w));
    Wrench { force, torque }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tank::TankShape;

    const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

    fn at_rest() -> TankMotion<f64> {
        TankMotion::at_rest()
    }

    fn truck_half_full() -> MassProperties {
        TankShape::truck().liquid(0.5, 1000.0).unwrap()
    }

    fn close(a: &Vector3<f64>, b: &Vector3<f64>, rel: f64) {
        let scale = a.norm().max(b.norm()).max(1.0);
        assert!((a - b).norm() <= rel * scale, "{a} vs {b}");
    }

    #[test]
    fn at_rest_the_wrench_is_the_weight_through_the_centre_of_mass() {
        let liquid = truck_half_full();
        let wr = wrench(&liquid, &G, &at_rest());
        close(&wr.force, &(G * liquid.mass), 1e-15);
        close(&wr.torque, &liquid.com.cross(&(G * liquid.mass)), 1e-15);
        // The half-full truck's centre of mass is on the axis below the origin: no torque.
        assert!(wr.torque.norm() < 1e-9 * liquid.mass);
    }

    #[test]
    fn steady_linear_acceleration_gives_m_times_g_minus_a() {
        let liquid = truck_half_full();
        let a = Vector3::new(-3.0, 2.943, 0.5);
        let wr = wrench(&liquid, &G, &TankMotion { a, ..at_rest() });
        close(&wr.force, &((G - a) * liquid.mass), 1e-15);
        // Without rotation the torque is the force's moment at the centre of mass.
        close(&wr.torque, &liquid.com.cross(&wr.force), 1e-15);
    }

    /// Point masses rigidly fixed in the tank, summed one by one: an independent check of
    /// the closed-form wrench (Euler's equations and the transport of the moment).
    fn particle_wrench(points: &[(f64, Vector3<f64>)], motion: &TankMotion<f64>) -> Wrench<f64> {
        let rot = rotation(&motion.q);
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for (m, p) in points {
            let r = rot * p;
            let acc = motion.a + motion.dw.cross(&r) + motion.w.cross(&motion.w.cross(&r));
            let f = (G - acc) * *m;
            force += f;
            torque += r.cross(&f);
        }
        Wrench { force, torque }
    }

    fn properties_of(points: &[(f64, Vector3<f64>)]) -> MassProperties {
        let mass: f64 = points.iter().map(|(m, _)| m).sum();
        let com = points.iter().map(|(m, p)| p * *m).sum::<Vector3<f64>>() / mass;
        let inertia = points
            .iter()
            .map(|(m, p)| {
                let d = p - com;
                (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m
            })
            .sum();
        MassProperties { volume: 0.0, mass, com, inertia }
    }

    #[test]
    fn general_motion_matches_a_sum_over_particles() {
        let points = [
            (120.0, Vector3::new(1.2, 0.3, -0.4)),
            (80.0, Vector3::new(-0.7, -0.5, -0.6)),
            (200.0, Vector3::new(0.1, 0.6, -0.1)),
            (50.0, Vector3::new(-1.9, 0.2, 0.3)),
            (150.0, Vector3::new(0.4, -0.8, -0.7)),
        ];
        let motion = TankMotion {
            q: Vector4::new(0.8, 0.2, -0.3, 0.4),
            w: Vector3::new(0.3, -0.2, 0.9),
            a: Vector3::new(-4.0, 2.9, 0.7),
            dw: Vector3::new(-0.5, 1.1, 0.25),
            ..at_rest()
        };
        let unit = {
            let n = motion.q.iter().map(|x| x * x).sum::<f64>().sqrt();
            motion.q.map(|x| x / n)
        };
        let expected = particle_wrench(&points, &TankMotion { q: unit, ..motion });
        let got = wrench(&properties_of(&points), &G, &motion);
        close(&got.force, &expected.force, 1e-14);
        close(&got.torque, &expected.torque, 1e-13);
    }

    /// A tank spinning steadily about the vertical through its origin (a vehicle on a
    /// curve, seen from the tank): the liquid pushes the tank away from the axis with
    /// m w^2 d, d the distance of its centre of mass from the axis.
    #[test]
    fn steady_rotation_pushes_outwards_with_the_centrifugal_force() {
        let liquid =
            TankShape::Box { length: 2.0, width: 1.0, height: 1.0 }.liquid(0.5, 1000.0).unwrap();
        let offset = Vector3::new(0.0, 0.3, 0.0);
        let shifted = MassProperties { com: liquid.com + offset, ..liquid };
        let w = Vector3::new(0.0, 0.0, 0.6);
        let wr = wrench(&shifted, &G, &TankMotion { w, ..at_rest() });
        let centrifugal = offset * (liquid.mass * w.norm_squared());
        close(&wr.force, &(G * liquid.mass + centrifugal), 1e-15);
    }

    #[test]
    fn quaternion_is_normalized_before_use() {
        let liquid = truck_half_full();
        let q = Vector4::new(0.9, 0.1, 0.2, 0.3);
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        let unit = q.map(|x| x / n);
        let wa = wrench(&liquid, &G, &TankMotion { q, ..at_rest() });
        let wb = wrench(&liquid, &G, &TankMotion { q: unit, ..at_rest() });
        close(&wa.torque, &wb.torque, 1e-15);
    }
}
