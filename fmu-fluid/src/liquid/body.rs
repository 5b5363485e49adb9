//! [`LiquidBody`]: the ANCF liquid in the tank frame as a [`dynamics::System`] over its
//! free coordinates.
//!
//! Residual over all global coordinates (see [`super::motion`], [`super::internal`]):
//!
//! ```text
//!   r = (M_s ⊗ I3) ë + (M_s ⊗ 2ω̃) ė + (M_s ⊗ (α̃ + ω̃ω̃)) e − m̂ ⊗ Aᵀ(g − a) − Q_int(e, ė)
//! ```
//!
//! The integrator sees the free rows and columns only; the fixed coordinates stay at
//! their reference values with ė = ë = 0, and their rows are the wall reaction.
//! Analytic blocks: M = M_s ⊗ I3; D = M_s ⊗ 2ω̃ − ∂Q_int/∂ė; K = M_s ⊗ (α̃ + ω̃ω̃) −
//! ∂Q_int/∂e (viscous part neglected, see [`super::internal_tangent`]). Gravity and the
//! translational load do not depend on the state.
//!
//! With a [`Contact`] set ([`LiquidBody::with_contact`]) the residual also loses the
//! penalty contact force, r −= Q_c, with D −= ∂Q_c/∂ė and K −= ∂Q_c/∂e in the element
//! blocks (same sparsity), and the wrench gains its reaction −Σ F_p, −Σ r_p × F_p.
//! Without one the body is exactly the walls-only body.
//!
//! Here: the body's parts, its free-coordinate map, accessors and the [`System`]
//! impl; `build` makes one, `residual` evaluates r and the wrench, `tangent`
//! the M, D, K blocks with the FFR scatter.

use std::sync::Arc;

use dynamics::{Block, Blocks, ModelError, Pattern, Point, System, Tangent};
use nalgebra::{Matrix3, Vector3};

use super::contact::{Contact, ContactSummary};
use super::error::LiquidError;
use super::ffr::FfrBasis;
use super::internal::InternalCoefficients;
use super::internal_tangent::TangentScratch;
use super::mass::GlobalMass;
use super::mesh::Mesh;
use super::motion::{frame_loads, FrameLoads};
use super::params::LiquidParams;
use super::stabilization::QuadraticPenalty;
use super::walls::{Dofs, FIXED};
use super::wrench::Wrench;
use super::TankMotion;
use crate::ancf::{ElementCoordinates, ElementQuadrature, COORDINATE_COUNT};

mod build;
mod residual;
mod tangent;

/// One pass over a set of force points: its coefficients and one quadrature per class.
/// The quadratures never change after the build, and a curved mesh has one class an
/// element (megabytes of shape data): shared, so that fmi2DoStep's copy of the model
/// for a failed step's rollback does not copy them.
#[derive(Clone, Debug)]
struct Pass {
    coefficients: InternalCoefficients,
    quadratures: Arc<[ElementQuadrature]>,
}

/// Scratch of the evaluations (sized once).
#[derive(Clone, Debug)]
struct Work {
    e: Vec<f64>,
    e_dot: Vec<f64>,
    e_ddot: Vec<f64>,
    z: Vec<f64>,
    r: Vec<f64>,
    el_e: ElementCoordinates,
    el_v: ElementCoordinates,
    el_q: ElementCoordinates,
    tangent: LazyTangent,
    /// X of the inertia's M̄ ⊗ X when each element adds its own to its weighted
    /// tangent (see [`LiquidBody::assemble`]).
    element_inertia: Option<Matrix3<f64>>,
    /// Σ F_p and Σ r_p × F_p of the contact on the liquid at the last residual.
    contact_wrench: Wrench,
}

/// The element tangent's scratch, built on first use and not copied by a clone (most of
/// a body's scratch: the 96 × 384 products and the points' columns, 0.8 MB of the
/// truck's 6 × 4 × 2 body): fmi2DoStep's rollback copy of the model and an FMU state
/// need none, and a restored one builds its own at its first tangent. Every tangent
/// sets the form and clears K and D before use, so a new scratch gives the same bits.
#[derive(Debug)]
struct LazyTangent {
    max_points: usize,
    scratch: Option<TangentScratch>,
}

impl Clone for LazyTangent {
    fn clone(&self) -> LazyTangent {
        LazyTangent { max_points: self.max_points, scratch: None }
    }
}

impl LazyTangent {
    fn get(&mut self) -> &mut TangentScratch {
        self.scratch.get_or_insert_with(|| TangentScratch::new(self.max_points))
    }

    /// The scratch [`LiquidBody::element_tangent`] filled.
    fn built(&self) -> &TangentScratch {
        self.scratch.as_ref().expect("element_tangent builds the scratch before it is read")
    }
}

/// The liquid body: mesh, walls, parameters, the tank's motion and scratch.
///
/// What the build fixes (mesh, dofs, mass, passes, penalties, contact points, FFR
/// basis) never changes after it and is shared between clones, so that fmi2DoStep's
/// rollback copy of the model copies the motion and the scratch only (with the lazy
/// tangent scratch, the truck's 6 × 4 × 2 ANCF model: 2.3 MB a copy before, 0.14 MB
/// after, `examples/rollback_copy.rs`).
#[derive(Clone, Debug)]
pub struct LiquidBody {
    mesh: Arc<Mesh>,
    dofs: Arc<Dofs>,
    params: LiquidParams,
    motion: TankMotion,
    /// Gravity g \[m/s²\], world frame.
    gravity: Vector3<f64>,
    mass: Arc<GlobalMass>,
    passes: Arc<[Pass]>,
    /// The irrotationality, node-rotation and hourglass penalties.
    penalties: Option<Arc<QuadraticPenalty>>,
    element_free: Arc<[[usize; COORDINATE_COUNT]]>,
    contact: Option<Arc<Contact>>,
    /// ANCF/FFR coordinates (fidelity ancf-ffr): the integrator's q are the basis's,
    /// and `dofs` leaves every ANCF coordinate free.
    ffr: Option<Arc<FfrBasis>>,
    work: Work,
}

/// The map between the integrator's free coordinates and the global ANCF ones: the
/// selection `dofs` (fixed coordinates dropped), or e = e_o + B q in ANCF/FFR ones.
#[derive(Clone, Copy)]
struct FreeMap<'a> {
    dofs: &'a Dofs,
    ffr: Option<&'a FfrBasis>,
}

impl FreeMap<'_> {
    fn count(&self) -> usize {
        self.ffr.map_or_else(|| self.dofs.free_count(), FfrBasis::count)
    }

    /// Coordinates `q` into `e`, whose fixed entries hold their reference values.
    fn expand(&self, q: &[f64], e: &mut [f64]) {
        match self.ffr {
            Some(b) => b.expand(q, e),
            None => self.dofs.expand(q, e),
        }
    }

    /// Rates `v` into `e_dot`, whose fixed entries hold zero.
    fn expand_rate(&self, v: &[f64], e_dot: &mut [f64]) {
        match self.ffr {
            Some(b) => b.expand_rate(v, e_dot),
            None => self.dofs.expand(v, e_dot),
        }
    }

    /// The free components Bᵀ f of the global generalized force `f` into `out`.
    fn restrict(&self, f: &[f64], out: &mut [f64]) {
        match self.ffr {
            Some(b) => b.restrict(f, out),
            None => self.dofs.restrict(f, out),
        }
    }
}

impl LiquidBody {
    /// The ANCF/FFR basis, if the body uses those coordinates.
    pub fn ffr_basis(&self) -> Option<&FfrBasis> {
        self.ffr.as_deref()
    }

    fn free_map(&self) -> FreeMap<'_> {
        FreeMap { dofs: &self.dofs, ffr: self.ffr.as_deref() }
    }

    /// Number of coordinates the integrator sees (free ANCF or free ANCF/FFR ones).
    pub fn free_count(&self) -> usize {
        self.free_map().count()
    }

    /// The quadratures (one per class) of the penalty's points, which also measure
    /// the volume and det J.
    pub fn penalty_quadratures(&self) -> &[ElementQuadrature] {
        &self.passes[0].quadratures
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Free and fixed ANCF coordinates (all free in ANCF/FFR coordinates).
    pub fn dofs(&self) -> &Dofs {
        &self.dofs
    }

    /// The parameters.
    pub fn params(&self) -> &LiquidParams {
        &self.params
    }

    /// M_s, m̂ and the mass.
    pub fn mass(&self) -> &GlobalMass {
        &self.mass
    }

    /// The penalty contact set, if any.
    pub fn contact(&self) -> Option<&Contact> {
        self.contact.as_deref()
    }

    /// Penetration report of the contact at free coordinates `q` (None without contact).
    pub fn contact_summary(&self, q: &[f64]) -> Option<ContactSummary> {
        let e = self.global_coordinates(q);
        self.contact.as_deref().map(|c| c.summary(&self.mesh, &e))
    }

    /// The tank's motion the loads are computed for.
    pub fn motion(&self) -> &TankMotion {
        &self.motion
    }

    /// Sets the tank's motion (held until changed: a zero-order hold over a step).
    pub fn set_motion(&mut self, motion: TankMotion) {
        self.motion = motion;
    }

    /// Gravity g \[m/s²\], world frame (until set: (0, 0, −9.81)).
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// Sets gravity g \[m/s²\], world frame.
    pub fn set_gravity(&mut self, gravity: Vector3<f64>) {
        self.gravity = gravity;
    }

    /// The inertial loads of the tank's motion under gravity ([`frame_loads`]).
    pub fn frame_loads(&self) -> FrameLoads {
        frame_loads(&self.motion, &self.gravity)
    }

    /// The free coordinates of the stress-free reference configuration.
    pub fn reference_coordinates(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.free_count()];
        if self.ffr.is_none() {
            self.dofs.restrict(self.mesh.reference(), &mut q);
        }
        q
    }

    /// All global coordinates for free coordinates `q` (fixed ones at reference).
    pub fn global_coordinates(&self, q: &[f64]) -> Vec<f64> {
        let mut e = self.mesh.reference().to_vec();
        self.free_map().expand(q, &mut e);
        e
    }

    /// All global velocities for free velocities `v` (fixed ones zero).
    pub fn global_velocities(&self, v: &[f64]) -> Vec<f64> {
        let mut e_dot = vec![0.0; self.mesh.coordinate_count()];
        self.free_map().expand_rate(v, &mut e_dot);
        e_dot
    }

    /// The free components of a generalized force over all global coordinates: Bᵀ f
    /// (the fixed rows dropped, or projected on the ANCF/FFR coordinates).
    pub fn free_force(&self, global: &[f64]) -> Vec<f64> {
        let mut f = vec![0.0; self.free_count()];
        self.free_map().restrict(global, &mut f);
        f
    }

    /// Loads the point into the global scratch vectors.
    pub(super) fn load(&mut self, x: &Point) -> Result<(), LiquidError> {
        let n = self.free_count();
        for (what, len) in [("q", x.q.len()), ("v", x.v.len()), ("vdot", x.vdot.len())] {
            if len != n {
                return Err(LiquidError::Length { what, got: len, expected: n });
            }
        }
        // The fields apart: the map borrows dofs and ffr, the scratch is written.
        let map = FreeMap { dofs: &self.dofs, ffr: self.ffr.as_deref() };
        let w = &mut self.work;
        map.expand(x.q, &mut w.e);
        map.expand_rate(x.v, &mut w.e_dot);
        map.expand_rate(x.vdot, &mut w.e_ddot);
        Ok(())
    }
}

impl System for LiquidBody {
    fn n_q(&self) -> usize {
        self.free_count()
    }

    fn residual(&mut self, _t: f64, x: &Point, r: &mut [f64]) -> Result<(), ModelError> {
        self.global_residual(x)?;
        self.free_map().restrict(&self.work.r, r);
        Ok(())
    }

    fn pattern(&self, p: &mut Pattern) {
        if let Some(b) = &self.ffr {
            for el in 0..self.mesh.element_count() {
                let nodes = self.mesh.element_nodes(el);
                for &ni in nodes {
                    for &nj in nodes {
                        b.pair_indices(ni, nj, |i, j| p.qq(i, j));
                    }
                }
            }
            return;
        }
        for map in self.element_free.iter() {
            for &fj in map.iter().filter(|&&f| f != FIXED) {
                for &fi in map.iter().filter(|&&f| f != FIXED) {
                    p.qq(fi, fj);
                }
            }
        }
    }

    fn tangent(&mut self, _t: f64, x: &Point, jac: &mut Tangent) -> Result<Blocks, ModelError> {
        // The mesh adds the same entries in the same order every time.
        jac.with_sequence(0, |jac| self.assemble(x, jac))?;
        Ok(Block::Mass | Block::Damping | Block::Stiffness)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::liquid::mesh::BoxMesh;

    /// A clone shares what the build fixed and leaves the tangent's scratch behind, and
    /// its matrices at a deformed point are the original's to the bit.
    #[test]
    fn a_clone_shares_the_constant_data_and_gives_the_same_matrices() {
        let block = BoxMesh {
            corner: Vector3::zeros(),
            size: Vector3::new(1.0, 1.0, 0.5),
            counts: [2, 1, 1],
        };
        let mut body = LiquidBody::box_tank(&block, LiquidParams::default()).unwrap();
        let n = body.free_count();
        let mut q = body.reference_coordinates();
        q.iter_mut().enumerate().for_each(|(i, x)| *x += 1e-3 * (i as f64).sin());
        let v: Vec<f64> = (0..n).map(|i| 1e-2 * (i as f64).cos()).collect();
        let x = Point { q: &q, v: &v, vdot: &vec![0.0; n], lambda: &[] };
        let before = body.matrices(&x).unwrap();
        let mut copy = body.clone();
        assert!(Arc::ptr_eq(&body.mesh, &copy.mesh) && Arc::ptr_eq(&body.mass, &copy.mass));
        assert!(Arc::ptr_eq(&body.passes, &copy.passes) && Arc::ptr_eq(&body.dofs, &copy.dofs));
        assert!(body.work.tangent.scratch.is_some() && copy.work.tangent.scratch.is_none());
        assert_eq!(copy.matrices(&x).unwrap(), before);
        assert_eq!(body.matrices(&x).unwrap(), before);
    }
}
