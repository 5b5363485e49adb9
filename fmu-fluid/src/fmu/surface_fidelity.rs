//! The quasi-static and pendulum fidelities of fluid.fmu: the liquid's free surface a
//! plane ([`crate::quasi_static`], [`crate::pendulum`]), driven from the FMU's inputs.
//! Their state is a few numbers: the quasi-static liquid's surface plane, the pendulum's
//! surface angles and rates with the warm start its geometry was found from (kept so
//! that a restored state goes on to the bit as the run went).

use dynamics::port::{TankMotion, Wrench};
use nalgebra::{RealField, Vector2, Vector3};
use num_dual::DualNum;

use crate::pendulum::{PendulumLiquid, PendulumModes};
use crate::quasi_static::QuasiStaticLiquid;
use crate::tank::{GeometryError, Plane, TankShape};

/// Time step \[s\] of the output derivatives' differences along the liquid's
/// trajectory: the first derivative's error is ~δ²ω²/6 of it (3e-6 at ω = 4.4 rad/s,
/// the truck's lateral mode), rounding ~ε/δ ≈ 1e-13; the second's ~δ²ω²/12 and ε/δ².
pub const RATE_STEP: f64 = 1e-3;

/// Numbers in a saved state: the plane (offset, normal); the pendulum's warm start,
/// angles and rates.
const QUASI_STATIC_STATE: usize = 4;
const PENDULUM_STATE: usize = 5;

/// Which surface fidelity, with its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SurfaceKind {
    QuasiStatic,
    /// The damping ratio of both modes; `None`: the wall's Stokes layer for the liquid's
    /// kinematic viscosity `nu` (each mode at its own frequency).
    Pendulum {
        damping: Option<f64>,
        nu: f64,
    },
}

/// The liquid of a surface fidelity.
#[derive(Clone, Debug)]
pub enum SurfaceLiquid {
    QuasiStatic(QuasiStaticLiquid),
    Pendulum(PendulumLiquid),
}

impl SurfaceLiquid {
    /// The liquid at `fill` in `shape`, at rest and level under the effective gravity
    /// of the tank's `motion` at the start (world gravity `g`).
    pub fn settled(
        kind: SurfaceKind,
        shape: TankShape,
        fill: f64,
        density: f64,
        g: &Vector3<f64>,
        motion: &TankMotion,
    ) -> Result<Self, GeometryError> {
        let rot = crate::rigid::rotation(&motion.q);
        // The effective gravity at the tank origin; the com's rotation terms follow in
        // the first level (quasi-static) or step (pendulum).
        let gravity_tank = rot.transpose() * (g - motion.a);
        match kind {
            SurfaceKind::QuasiStatic => {
                let mut liquid = QuasiStaticLiquid::new(shape, fill, density, &gravity_tank)?;
                liquid.wrench(g, motion)?;
                Ok(SurfaceLiquid::QuasiStatic(liquid))
            }
            SurfaceKind::Pendulum { damping, nu } => {
                let mut modes = PendulumModes::potential_flow(&shape, fill, g.norm(), nu)?;
                if let Some(zeta) = damping {
                    modes.damping = Vector2::repeat(zeta);
                }
                let liquid = PendulumLiquid::new(shape, fill, density, &gravity_tank, modes)?;
                Ok(SurfaceLiquid::Pendulum(liquid))
            }
        }
    }

    /// Advances by `dt` (negative: backwards) with the tank moving as `motion_at(τ)`.
    pub fn advance(
        &mut self,
        g: &Vector3<f64>,
        motion_at: impl Fn(f64) -> TankMotion,
        dt: f64,
    ) -> Result<(), GeometryError> {
        match self {
            SurfaceLiquid::QuasiStatic(liquid) => liquid.wrench(g, &motion_at(dt)).map(|_| ()),
            SurfaceLiquid::Pendulum(liquid) => liquid.advance(g, motion_at, dt),
        }
    }

    /// The wrench on the tank moving with `motion` (world frame), in the motion's
    /// scalar: the quasi-static liquid levels at the motion's real part and carries the
    /// derivatives through its surface's turn; the pendulum's state is held.
    pub fn wrench<T: DualNum<Primitive = f64> + RealField + Copy>(
        &self,
        g: &Vector3<f64>,
        motion: &TankMotion<T>,
    ) -> Result<Wrench<T>, GeometryError> {
        match self {
            SurfaceLiquid::QuasiStatic(liquid) => liquid.wrench_along(g, motion),
            SurfaceLiquid::Pendulum(liquid) => Ok(liquid.wrench(g, motion)),
        }
    }

    /// A copy advanced by `tau` (either sign) under `motion_at`: the liquid a moment
    /// later or earlier, for differences along its own trajectory (the output
    /// derivatives, with steps of [`RATE_STEP`]).
    pub fn advanced(
        &self,
        g: &Vector3<f64>,
        motion_at: impl Fn(f64) -> TankMotion,
        tau: f64,
    ) -> Result<Self, GeometryError> {
        let mut copy = self.clone();
        if tau != 0.0 {
            copy.advance(g, motion_at, tau)?;
        }
        Ok(copy)
    }

    /// The liquid's centre of mass in the tank frame \[m\].
    pub fn com(&self) -> Vector3<f64> {
        match self {
            SurfaceLiquid::QuasiStatic(liquid) => liquid.properties().com,
            SurfaceLiquid::Pendulum(liquid) => liquid.properties().com,
        }
    }

    /// How many numbers [`SurfaceLiquid::saved_state`] writes for `kind`.
    pub fn saved_len(kind: &SurfaceKind) -> usize {
        match kind {
            SurfaceKind::QuasiStatic => QUASI_STATIC_STATE,
            SurfaceKind::Pendulum { .. } => PENDULUM_STATE,
        }
    }

    /// The state: the quasi-static surface (offset, normal), or the pendulum's.
    pub fn saved_state(&self) -> Vec<f64> {
        match self {
            SurfaceLiquid::QuasiStatic(liquid) => {
                let plane = liquid.surface();
                let n = plane.normal;
                vec![plane.offset, n.x, n.y, n.z]
            }
            SurfaceLiquid::Pendulum(liquid) => liquid.saved_state().to_vec(),
        }
    }

    /// Restores a state written by [`SurfaceLiquid::saved_state`] onto a liquid of the
    /// same configuration.
    pub fn restore(&mut self, saved: &[f64]) -> Result<(), String> {
        if saved.len() != self.saved_len_here() || saved.iter().any(|x| !x.is_finite()) {
            return Err(format!(
                "a surface-liquid state of {} numbers, not all finite",
                saved.len()
            ));
        }
        match self {
            SurfaceLiquid::QuasiStatic(liquid) => {
                let normal = Vector3::new(saved[1], saved[2], saved[3]);
                liquid.restore_surface(Plane { normal, offset: saved[0] })
            }
            SurfaceLiquid::Pendulum(liquid) => {
                liquid.restore(&[saved[0], saved[1], saved[2], saved[3], saved[4]])
            }
        }
        .map_err(|e| e.to_string())
    }

    fn saved_len_here(&self) -> usize {
        match self {
            SurfaceLiquid::QuasiStatic(_) => QUASI_STATIC_STATE,
            SurfaceLiquid::Pendulum(_) => PENDULUM_STATE,
        }
    }
}
