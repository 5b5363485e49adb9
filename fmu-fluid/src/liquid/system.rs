//! [`LiquidSystem`]: the liquid as the integrator advances it, full or reduced to its
//! lowest modes, behind one [`System`] and the few queries the FMU makes.

use std::sync::Arc;

use dynamics::{Blocks, ModelError, Pattern, Point, System, Tangent};

use super::body::LiquidBody;
use super::error::LiquidError;
use super::modal::{ModalBasis, ModalLiquid};
use super::observe::Observation;
use super::wrench::LiquidWrench;
use super::TankMotion;

/// The full body, or the body in a modal basis.
#[derive(Clone, Debug)]
pub enum LiquidSystem {
    Full(LiquidBody),
    Modal(ModalLiquid),
}

impl LiquidSystem {
    /// `body` reduced to `basis`, or kept full without one.
    pub fn new(body: LiquidBody, basis: Option<Arc<ModalBasis>>) -> Result<Self, LiquidError> {
        match basis {
            Some(b) => Ok(LiquidSystem::Modal(ModalLiquid::new(body, b)?)),
            None => Ok(LiquidSystem::Full(body)),
        }
    }

    /// The full body (its mesh, mass, motion).
    pub fn body(&self) -> &LiquidBody {
        match self {
            LiquidSystem::Full(b) => b,
            LiquidSystem::Modal(m) => m.body(),
        }
    }

    /// The full body, mutable (its tank motion and gravity).
    fn body_mut(&mut self) -> &mut LiquidBody {
        match self {
            LiquidSystem::Full(b) => b,
            LiquidSystem::Modal(m) => m.body_mut(),
        }
    }

    /// The modal basis, if reduced.
    pub fn basis(&self) -> Option<&Arc<ModalBasis>> {
        match self {
            LiquidSystem::Full(_) => None,
            LiquidSystem::Modal(m) => Some(m.basis()),
        }
    }

    /// Sets the tank's motion.
    pub fn set_motion(&mut self, motion: TankMotion) {
        self.body_mut().set_motion(motion);
    }

    /// Sets gravity \[m/s²\], world frame.
    pub fn set_gravity(&mut self, gravity: nalgebra::Vector3<f64>) {
        self.body_mut().set_gravity(gravity);
    }

    /// The wrench on the tank at `x` (the system's coordinates): the walls' and the
    /// contact's reaction for the full ANCF body; the momentum balance for a reduced
    /// liquid (whose truncated basis leaves out the wall pressure's stiff modes) and
    /// for ANCF/FFR coordinates, whose node-rotation penalty acts between the liquid
    /// and the walls (`liquid::stabilization`: 0.18 % of the truck's weight at rest)
    /// and whose FFR restriction puts a couple on the liquid, both of which the contact
    /// form misses (with the earlier irrotationality penalty, in the prescribed lane
    /// change: the roll torque 73 % RMS off ANCF's instead of 120 %).
    pub fn wrench(&mut self, x: &Point) -> Result<LiquidWrench, LiquidError> {
        match self {
            LiquidSystem::Full(b) if b.ffr_basis().is_some() => b.inertial_wrench(x),
            LiquidSystem::Full(b) => b.wrench(x),
            LiquidSystem::Modal(m) => m.wrench(x),
        }
    }

    /// The observables at coordinates `q` and velocities `v` (the system's).
    pub fn observe(&self, q: &[f64], v: &[f64]) -> Result<Observation, LiquidError> {
        match self {
            LiquidSystem::Full(b) => b.observe(q, v),
            LiquidSystem::Modal(m) => m.observe(q, v),
        }
    }

    /// The potential energy at coordinates `q` (the system's; for modes, the full
    /// liquid's at q_s + Φ η), [`LiquidBody::potential_energy`].
    pub fn potential_energy(&self, q: &[f64]) -> f64 {
        match self {
            LiquidSystem::Full(b) => b.potential_energy(q),
            LiquidSystem::Modal(m) => m.potential_energy(q),
        }
    }

    fn system(&mut self) -> &mut dyn System {
        match self {
            LiquidSystem::Full(b) => b,
            LiquidSystem::Modal(m) => m,
        }
    }
}

impl System for LiquidSystem {
    fn n_q(&self) -> usize {
        match self {
            LiquidSystem::Full(b) => b.n_q(),
            LiquidSystem::Modal(m) => m.n_q(),
        }
    }

    fn residual(&mut self, t: f64, x: &Point, r: &mut [f64]) -> Result<(), ModelError> {
        self.system().residual(t, x, r)
    }

    fn pattern(&self, p: &mut Pattern) {
        match self {
            LiquidSystem::Full(b) => b.pattern(p),
            LiquidSystem::Modal(m) => m.pattern(p),
        }
    }

    fn tangent(&mut self, t: f64, x: &Point, jac: &mut Tangent) -> Result<Blocks, ModelError> {
        self.system().tangent(t, x, jac)
    }
}
