//! [`Multibody`]: bodies, constraint rows, spring-dampers and loads, and the
//! bookkeeping from element-local (two-slot) indices to global ones.

use super::body::{quat, Body};
use super::element::Element;
use super::expr::{Anchor, V14};
use super::quat::{e_mat, rotation_forms};
use super::spring::SpringDamper;
use nalgebra::{Matrix4, Matrix6, SMatrix, SVector, Vector3, Vector4};

/// Index of a body in its [`Multibody`]; [`GROUND`] is the fixed world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BodyId(pub usize);

/// The ground (world frame), for attachments.
pub const GROUND: BodyId = BodyId(usize::MAX);

impl BodyId {
    /// The body index, None for the ground.
    pub fn index(self) -> Option<usize> {
        (self != GROUND).then_some(self.0)
    }
}

/// An external load on a body, held constant until changed: a world force f [N] at
/// the body point s' and a world torque n [N·m] (the liquid wrench, a tire force).
#[derive(Clone, Debug)]
pub struct Load {
    pub force: Vector3<f64>,
    pub torque: Vector3<f64>,
    pub point: Vector3<f64>,
    pub(crate) forms: [Matrix4<f64>; 3],
    /// A mass carried at the point (body axes, about it): [`Multibody::set_load_mass`].
    pub mass: Option<Matrix6<f64>>,
}

impl Default for Load {
    fn default() -> Load {
        let point = Vector3::zeros();
        Load { force: point, torque: point, point, forms: rotation_forms(&point), mass: None }
    }
}

/// A rigid multibody system in Euler parameters; implements [`crate::System`].
///
/// Coordinates: 7 per body, (r, p), in the order bodies were added. Constraints:
/// first one normalization pᵀp − 1 per body, then the joint and driver rows in the
/// order they were added.
pub struct Multibody {
    pub(crate) bodies: Vec<Body>,
    /// Reference pose (r₀, p₀) of each body: joints given in world coordinates are
    /// converted to body coordinates with it.
    pub(crate) reference: Vec<(Vector3<f64>, Vector4<f64>)>,
    pub(crate) elements: Vec<Element>,
    pub(crate) springs: Vec<SpringDamper>,
    pub(crate) loads: Vec<Load>,
    pub(crate) forces: Vec<Box<dyn super::force::ForceElement>>,
    /// Scratch (q, v) of the force elements' difference quotients.
    pub(crate) scratch: (Vec<f64>, Vec<f64>),
    /// Gravity g [m/s²] (world frame).
    pub gravity: Vector3<f64>,
}

impl Default for Multibody {
    fn default() -> Multibody {
        Multibody::new(Vector3::new(0.0, 0.0, -9.81))
    }
}

impl Multibody {
    /// An empty system under gravity `g` [m/s²].
    pub fn new(gravity: Vector3<f64>) -> Multibody {
        Multibody {
            bodies: Vec::new(),
            reference: Vec::new(),
            elements: Vec::new(),
            springs: Vec::new(),
            loads: Vec::new(),
            forces: Vec::new(),
            scratch: (Vec::new(), Vec::new()),
            gravity,
        }
    }

    /// Adds `body` with its centre of mass at `r0` [m] and orientation `p0` (unit
    /// Euler parameters, normalized here) in the reference configuration.
    pub fn add_body(&mut self, body: Body, r0: Vector3<f64>, p0: Vector4<f64>) -> BodyId {
        self.bodies.push(body);
        self.reference.push((r0, p0.normalize()));
        self.loads.push(Load::default());
        BodyId(self.bodies.len() - 1)
    }

    /// Number of bodies.
    pub fn n_bodies(&self) -> usize {
        self.bodies.len()
    }

    /// The body `id`.
    pub fn body(&self, id: BodyId) -> &Body {
        &self.bodies[id.0]
    }

    /// Sets the external load of `body`: world force `force` [N] applied at the body
    /// point `point` [m, body frame from the centre of mass] and world torque
    /// `torque` [N·m]. Generalized force Q = (f, 2 Σ_k f_k Q_k(s') p + 2 Eᵀ n).
    pub fn set_load(
        &mut self,
        body: BodyId,
        force: Vector3<f64>,
        point: Vector3<f64>,
        torque: Vector3<f64>,
    ) {
        let forms = if point == self.loads[body.0].point {
            self.loads[body.0].forms
        } else {
            rotation_forms(&point)
        };
        let mass = self.loads[body.0].mass;
        self.loads[body.0] = Load { force, torque, point, forms, mass };
    }

    /// The generalized force (r rows, then p rows) of the load of `body` at
    /// coordinates `q`, per unit component of the wrench (f, n), at the load's current
    /// point: the 7 × 6 map the residual applies, linear in the wrench. A model that
    /// couples a load to other unknowns differentiates with it.
    pub fn load_map(&self, body: BodyId, q: &[f64]) -> SMatrix<f64, 7, 6> {
        let p = quat(&q[7 * body.0..7 * body.0 + 7]);
        let forms = &self.loads[body.0].forms;
        let torque = e_mat(&p).transpose() * 2.0;
        let mut g = SMatrix::<f64, 7, 6>::zeros();
        for k in 0..3 {
            g[(k, k)] = 1.0;
            g.fixed_view_mut::<4, 1>(3, k).copy_from(&(forms[k] * p * 2.0));
            g.fixed_view_mut::<4, 1>(3, 3 + k).copy_from(&torque.column(k));
        }
        g
    }

    /// The generalized force of the load of `body` at `q` (see [`Multibody::load_map`]).
    pub(crate) fn load_force(&self, body: BodyId, q: &[f64]) -> SVector<f64, 7> {
        let load = &self.loads[body.0];
        let w = SVector::<f64, 6>::from_iterator(load.force.iter().chain(&load.torque).copied());
        self.load_map(body, q) * w
    }

    /// Global coordinate of local index `l` of an element on `slots`.
    pub(crate) fn global(slots: &[Option<usize>; 2], l: usize) -> Option<usize> {
        slots[l / 7].map(|b| 7 * b + l % 7)
    }

    /// The 7 coordinates of each slot body in `x` (empty for the ground).
    pub(crate) fn gather<'a>(x: &'a [f64], slots: &[Option<usize>; 2]) -> [&'a [f64]; 2] {
        slots.map(|s| s.map_or(&x[..0], |b| &x[7 * b..7 * b + 7]))
    }

    /// Local velocity vector of an element.
    pub(crate) fn local(v: &[f64], slots: &[Option<usize>; 2]) -> V14 {
        V14::from_fn(|l, _| Self::global(slots, l).map_or(0.0, |g| v[g]))
    }

    /// An anchor on `on` (slot index within `slots`) at world vector `world` of the
    /// reference configuration: s' = A₀ᵀ(x − r₀) for a point, A₀ᵀ u for a direction.
    pub(crate) fn anchor(
        &self,
        on: BodyId,
        slots: &[Option<usize>; 2],
        world: Vector3<f64>,
        point: bool,
    ) -> Anchor {
        let Some(b) = on.index() else { return Anchor::new(None, world, point) };
        let (r0, p0) = self.reference[b];
        let a0 = super::quat::rotation(&p0);
        let rel = if point { world - r0 } else { world };
        let slot = slots.iter().position(|s| *s == Some(b));
        Anchor::new(slot, a0.transpose() * rel, point)
    }
}
