//! The tank's motion and the exact inertial loads it puts on the liquid in the tank
//! frame (DESIGN.md, physics notes).
//!
//! With r = R + A u and u = S e, r̈ = R̈ + A (ü + 2 ω̃ u̇ + (α̃ + ω̃ω̃) u), ω and α the
//! tank's angular velocity and acceleration in the TANK frame (α_tank = Aᵀ α_world,
//! because ω × ω = 0). Projecting ∫ ρ Sᵀ Aᵀ (r̈ − g) dV0 on the shape functions, and
//! S = \[s_i I3\], gives the residual terms
//!
//! ```text
//!   (M_s ⊗ I3) ë + (M_s ⊗ 2ω̃) ė + (M_s ⊗ (α̃ + ω̃ω̃)) e − m̂ ⊗ b,   b = Aᵀ (g − a)
//! ```
//!
//! so the liquid feels the specific force b = g − a (gravity minus the tank's
//! acceleration), Coriolis, Euler and centrifugal loads. The tank's position and
//! velocity never enter (Galilean invariance). The motion is the port's
//! ([`TankMotion`], world frame, quaternion rotating tank vectors into world); gravity g
//! (world frame) is the body's own ([`super::LiquidBody::set_gravity`]).

use dynamics::port::{TankMotion, Wrench};
use nalgebra::{Matrix3, Vector3};

/// Standard gravity \[m/s²\].
pub const STANDARD_GRAVITY: f64 = 9.81;

/// Gravity (0, 0, −9.81) \[m/s²\], world frame: a liquid body's until set otherwise.
pub fn standard_gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -STANDARD_GRAVITY)
}

/// The inertial-load operators in the tank frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameLoads {
    /// b = Aᵀ (g − a) \[m/s²\]: the load is m̂ ⊗ b.
    pub specific_force: Vector3<f64>,
    /// 2 ω̃ \[1/s\]: the Coriolis term is (M_s ⊗ 2ω̃) ė, its damping block M_s ⊗ 2ω̃.
    pub coriolis: Matrix3<f64>,
    /// α̃ + ω̃ω̃ \[1/s²\]: the Euler and centrifugal term is (M_s ⊗ (α̃ + ω̃ω̃)) e, its
    /// stiffness block M_s ⊗ (α̃ + ω̃ω̃).
    pub transport: Matrix3<f64>,
}

/// The operators of the module doc for the tank moving with `motion` under `gravity`.
pub fn frame_loads(motion: &TankMotion, gravity: &Vector3<f64>) -> FrameLoads {
    let to_tank = motion.orientation().inverse();
    let omega = (to_tank * motion.w).cross_matrix();
    let alpha = (to_tank * motion.dw).cross_matrix();
    FrameLoads {
        specific_force: to_tank * (gravity - motion.a),
        coriolis: omega * 2.0,
        transport: alpha + omega * omega,
    }
}

/// A tank-frame wrench in the world frame (the same point, world components).
pub fn to_world(motion: &TankMotion, tank: &Wrench) -> Wrench {
    let a = motion.orientation();
    Wrench { force: a * tank.force, torque: a * tank.torque }
}
