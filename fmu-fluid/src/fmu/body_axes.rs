//! fluid.fmu's body-axes input convention (`input.axes = body`): the tank's motion as
//! vehicle models commonly give it, in the tank's own axes, so that such a vehicle
//! connects without a converter FMU or derived signals:
//!
//! - `body.f`: the specific force f = Aᵀ (a − g), what an accelerometer fixed to the
//!   tank reads (at rest and level (0, 0, +9.81) m/s²);
//! - `body.w`, `body.dw`: the angular velocity (roll, pitch and yaw rates p, q, r) and
//!   its derivative, tank axes (the derivative of the tank-axes components equals the
//!   tank-axes components of the derivative, since ω × ω = 0);
//! - `body.euler`: roll φ, pitch θ, yaw ψ of the ISO 8855 sequence z-y'-x'' (yaw
//!   about z, then pitch about the new y, then roll about the newest x):
//!   A = R_z(ψ) R_y(θ) R_x(φ), tank axes to world.
//!
//! The liquid needs only the tank-frame loads b = Aᵀ (g − a) = −f, ω and α, so the
//! attitude matters only for the world-frame wrench outputs (`wrench.*`); the
//! tank-axes wrench (`body.wrench.*`) is exactly what the vehicle applies in its own
//! axes. Both conventions go through the same world-frame motion below, which the
//! liquid models take.

use dynamics::port::TankMotion;
use nalgebra::{RealField, Vector3, Vector4};

use crate::rigid::rotation;

/// The quaternion (w, x, y, z) of A = R_z(ψ) R_y(θ) R_x(φ) (tank to world).
pub fn euler_quaternion<T: RealField + Copy>(roll: T, pitch: T, yaw: T) -> Vector4<T> {
    let half = T::from_f64(0.5).expect("f64 converts");
    let (sr, cr) = (roll * half).sin_cos();
    let (sp, cp) = (pitch * half).sin_cos();
    let (sy, cy) = (yaw * half).sin_cos();
    Vector4::new(
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )
}

/// The world-frame motion of a tank given in its own axes: the specific force `f`,
/// angular velocity `omega` and acceleration `alpha` (tank axes), the Euler angles
/// `euler` = (φ, θ, ψ), under gravity `g` (world): a = g + A f, ω = A ω_t, α = A α_t
/// (position and velocity are not given: zero).
pub fn world_motion<T: RealField + Copy>(
    f: Vector3<T>,
    omega: Vector3<T>,
    alpha: Vector3<T>,
    euler: Vector3<T>,
    g: &Vector3<f64>,
) -> TankMotion<T> {
    let q = euler_quaternion(euler[0], euler[1], euler[2]);
    let a = rotation(&q);
    let g = g.map(|x| T::from_f64(x).expect("f64 converts"));
    TankMotion { q, w: a * omega, a: g + a * f, dw: a * alpha, ..TankMotion::at_rest() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Vector3};

    /// The quaternion is the z-y'-x'' product of elementary rotations.
    #[test]
    fn euler_quaternion_is_yaw_then_pitch_then_roll() {
        let (roll, pitch, yaw) = (0.3, -0.2, 1.1);
        let a = rotation(&euler_quaternion(roll, pitch, yaw));
        let want = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), pitch)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), roll);
        assert!((a - want.matrix()).amax() < 1e-15, "{a} vs {want}");
    }

    /// At rest, level, the accelerometer reads +g up: the world acceleration is zero.
    #[test]
    fn a_level_tank_at_rest_reads_plus_g() {
        let g = Vector3::new(0.0, 0.0, -9.81);
        let m = world_motion(
            Vector3::new(0.0, 0.0, 9.81),
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::zeros(),
            &g,
        );
        assert!(m.a.norm() < 1e-15 && m.q == Vector4::new(1.0, 0.0, 0.0, 0.0), "{m:?}");
    }
}
