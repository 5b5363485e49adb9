//! Building a [`LiquidBody`]: the checks of its parts, the mass, the force passes
//! and the penalties, fixed from then on and shared between clones.

use std::sync::Arc;

use super::{LazyTangent, LiquidBody, Pass, Work};
use crate::ancf::{ElementCoordinates, ElementQuadrature};
use crate::liquid::contact::Contact;
use crate::liquid::error::LiquidError;
use crate::liquid::ffr::{FfrBasis, WallConditions};
use crate::liquid::internal::InternalCoefficients;
use crate::liquid::mass::GlobalMass;
use crate::liquid::mesh::{BoxMesh, Mesh};
use crate::liquid::motion::standard_gravity;
use crate::liquid::params::{LiquidParams, BARRIER_DET};
use crate::liquid::pressure::PressureSpace;
use crate::liquid::stabilization::QuadraticPenalty;
use crate::liquid::walls::{Dofs, WALL_TOLERANCE};
use crate::liquid::wrench::Wrench;
use crate::liquid::TankMotion;

fn quadratures(mesh: &Mesh, order: usize) -> Result<Arc<[ElementQuadrature]>, LiquidError> {
    mesh.classes().iter().map(|c| ElementQuadrature::new(c, order).map_err(Into::into)).collect()
}

impl LiquidBody {
    /// The liquid of `mesh` with the coordinates fixed by `dofs`.
    pub fn new(mesh: Mesh, dofs: Dofs, params: LiquidParams) -> Result<LiquidBody, LiquidError> {
        Self::build(mesh, dofs, params, None, None)
    }

    /// The liquid of `mesh` held by the penalty `contact` (built for this mesh) and by
    /// whatever `dofs` fixes (often nothing: [`Dofs::from_mask`] of all false).
    pub fn with_contact(
        mesh: Mesh,
        dofs: Dofs,
        params: LiquidParams,
        contact: Contact,
    ) -> Result<LiquidBody, LiquidError> {
        Self::build(mesh, dofs, params, Some(contact), None)
    }

    /// The liquid of `mesh` in the ANCF/FFR coordinates of `basis` (built for this
    /// mesh, with its walls), held also by the penalty `contact` if given.
    pub fn ffr(
        mesh: Mesh,
        basis: FfrBasis,
        params: LiquidParams,
        contact: Option<Contact>,
    ) -> Result<LiquidBody, LiquidError> {
        if basis.global_count() != mesh.coordinate_count() {
            return Err(LiquidError::Length {
                what: "ffr basis coordinates",
                got: basis.global_count(),
                expected: mesh.coordinate_count(),
            });
        }
        let dofs = Dofs::from_mask(&vec![false; mesh.coordinate_count()]);
        Self::build(mesh, dofs, params, contact, Some(basis))
    }

    fn build(
        mesh: Mesh,
        dofs: Dofs,
        params: LiquidParams,
        contact: Option<Contact>,
        mut ffr: Option<FfrBasis>,
    ) -> Result<LiquidBody, LiquidError> {
        params.validate()?;
        if let Some(c) = &contact {
            if c.element_count() != mesh.element_count() {
                return Err(LiquidError::Length {
                    what: "contact elements",
                    got: c.element_count(),
                    expected: mesh.element_count(),
                });
            }
        }
        if dofs.global_count() != mesh.coordinate_count() {
            return Err(LiquidError::Length {
                what: "dofs",
                got: dofs.global_count(),
                expected: mesh.coordinate_count(),
            });
        }
        let mass =
            GlobalMass::assemble(&mesh, &quadratures(&mesh, params.mass_order)?, params.density);
        if let Some(b) = &mut ffr {
            b.set_mass(mass.scalar());
        }
        let passes = Self::passes(&mesh, &params)?;
        // The node-rotation penalty's wall form is for walls held by contact; a
        // contact without normal stiffness (a box's viscous layer on exact walls)
        // leaves the walls to the fixed coordinates.
        let tank =
            contact.as_ref().filter(|c| c.law().params.stiffness > 0.0).map(|c| &c.law().tank);
        let penalties = QuadraticPenalty::new(&mesh, &passes[0].quadratures, &params, tank)?;
        let max_points = passes
            .iter()
            .flat_map(|p| p.quadratures.iter())
            .map(|q| q.points().len())
            .max()
            .unwrap_or(1);
        let element_free = (0..mesh.element_count())
            .map(|el| std::array::from_fn(|l| dofs.free_index(mesh.global_index(el, l))))
            .collect();
        let n = mesh.coordinate_count();
        let z = ElementCoordinates::zeros();
        let work = Work {
            e: mesh.reference().to_vec(),
            e_dot: vec![0.0; n],
            e_ddot: vec![0.0; n],
            z: vec![0.0; n],
            r: vec![0.0; n],
            el_e: z,
            el_v: z,
            el_q: z,
            tangent: LazyTangent { max_points, scratch: None },
            element_inertia: None,
            contact_wrench: Wrench::default(),
        };
        Ok(LiquidBody {
            mesh: Arc::new(mesh),
            dofs: Arc::new(dofs),
            params,
            motion: TankMotion::at_rest(),
            gravity: standard_gravity(),
            mass: Arc::new(mass),
            passes: passes.into(),
            penalties: penalties.map(Arc::new),
            element_free,
            contact: contact.map(Arc::new),
            ffr: ffr.map(Arc::new),
            work,
        })
    }

    /// The liquid block of a box tank with its five walls imposed exactly.
    pub fn box_tank(block: &BoxMesh, params: LiquidParams) -> Result<LiquidBody, LiquidError> {
        let mesh = block.build()?;
        let dofs = Dofs::walls(&mesh, &block.walls(), WALL_TOLERANCE)?;
        LiquidBody::new(mesh, dofs, params)
    }

    /// The liquid block of a box tank in ANCF/FFR coordinates, the five walls held by
    /// the reference `conditions` of [`super::ffr`].
    pub fn box_tank_ffr(
        block: &BoxMesh,
        params: LiquidParams,
        conditions: WallConditions,
    ) -> Result<LiquidBody, LiquidError> {
        let mesh = block.build()?;
        let basis = FfrBasis::new(&mesh, &block.walls(), conditions, WALL_TOLERANCE)?;
        LiquidBody::ffr(mesh, basis, params, None)
    }

    /// The penalty pass and, if its order differs, a separate viscous pass; with a
    /// projected pressure, pointwise passes on the penalty's points for a
    /// stabilization (that bulk modulus) and a barrier (one-sided below J_b).
    fn passes(mesh: &Mesh, p: &LiquidParams) -> Result<Vec<Pass>, LiquidError> {
        let mut passes = Self::main_passes(mesh, p)?;
        if p.pressure == PressureSpace::Pointwise {
            return Ok(passes);
        }
        let pointwise = [(p.stabilization_penalty, None), (p.barrier_penalty, Some(BARRIER_DET))];
        for (bulk_penalty, barrier) in pointwise.into_iter().filter(|(k, _)| *k > 0.0) {
            let coefficients =
                InternalCoefficients { bulk_penalty, barrier, ..InternalCoefficients::default() };
            let quadratures = Arc::clone(&passes[0].quadratures);
            passes.push(Pass { coefficients, quadratures });
        }
        Ok(passes)
    }

    fn main_passes(mesh: &Mesh, p: &LiquidParams) -> Result<Vec<Pass>, LiquidError> {
        let penalty = InternalCoefficients {
            bulk_penalty: p.bulk_penalty,
            volume_damping: p.volume_damping,
            viscosity: 0.0,
            pressure: p.pressure,
            barrier: None,
        };
        let mut first =
            Pass { coefficients: penalty, quadratures: quadratures(mesh, p.penalty_order)? };
        if p.viscous_order == p.penalty_order {
            first.coefficients.viscosity = p.viscosity;
            return Ok(vec![first]);
        }
        let viscous =
            InternalCoefficients { viscosity: p.viscosity, ..InternalCoefficients::default() };
        Ok(vec![
            first,
            Pass { coefficients: viscous, quadratures: quadratures(mesh, p.viscous_order)? },
        ])
    }
}
