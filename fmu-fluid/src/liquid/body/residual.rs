//! The residual of a [`LiquidBody`] over all global coordinates, its strain energy,
//! and the wrench on the tank it gives (the fixed coordinates' reaction and the
//! contact forces').

use dynamics::Point;
use nalgebra::Vector3;

use super::LiquidBody;
use crate::ancf::ElementCoordinates;
use crate::liquid::error::LiquidError;
use crate::liquid::internal::{add_element_force, penalty_energy};
use crate::liquid::motion::to_world;
use crate::liquid::wrench::{generalized_wrench, LiquidWrench, Wrench};

impl LiquidBody {
    /// The residual over all global coordinates into the scratch, and a view of it.
    pub fn global_residual(&mut self, x: &Point) -> Result<&[f64], LiquidError> {
        self.load(x)?;
        self.inertial_residual();
        self.subtract_internal_forces()?;
        Ok(&self.work.r)
    }

    /// r = M_s ⊗ (ë + 2ω̃ė + (α̃+ω̃ω̃)e) − m̂ ⊗ b, in one sparse pass.
    pub(in crate::liquid) fn inertial_residual(&mut self) {
        let loads = self.frame_loads();
        let w = &mut self.work;
        for i in 0..w.z.len() / 3 {
            let at = |v: &[f64]| Vector3::from_column_slice(&v[3 * i..3 * i + 3]);
            let z = at(&w.e_ddot) + loads.coriolis * at(&w.e_dot) + loads.transport * at(&w.e);
            w.z[3 * i..3 * i + 3].copy_from_slice(z.as_slice());
        }
        self.mass.scalar().apply_kron_identity(&w.z, &mut w.r);
        for (i, m) in self.mass.vector().iter().enumerate() {
            for a in 0..3 {
                w.r[3 * i + a] -= m * loads.specific_force[a];
            }
        }
    }

    /// The contact forces' wrench on the liquid at the loaded coordinates.
    fn contact_wrench(&mut self) -> Wrench {
        let (w, mut total) = (&mut self.work, Wrench::default());
        if let Some(c) = &self.contact {
            for el in 0..self.mesh.element_count() {
                self.mesh.gather(el, &w.e, &mut w.el_e);
                self.mesh.gather(el, &w.e_dot, &mut w.el_v);
                total += c.add_element_force(el, &w.el_e, &w.el_v, &mut w.el_q);
            }
        }
        total
    }

    /// r −= Q_int + Q_c, element by element.
    fn subtract_internal_forces(&mut self) -> Result<(), LiquidError> {
        let w = &mut self.work;
        w.contact_wrench = Wrench::default();
        for el in 0..self.mesh.element_count() {
            self.mesh.gather(el, &w.e, &mut w.el_e);
            self.mesh.gather(el, &w.e_dot, &mut w.el_v);
            w.el_q.fill(0.0);
            for pass in self.passes.iter().filter(|p| !p.coefficients.is_zero()) {
                let quad = &pass.quadratures[self.mesh.class_of(el)];
                add_element_force(&pass.coefficients, quad, &w.el_e, &w.el_v, &mut w.el_q)
                    .map_err(|(point, det)| LiquidError::InvertedElement {
                        element: el,
                        point,
                        det,
                    })?;
            }
            if let Some(p) = &self.penalties {
                p.add_force(el, &w.el_e, &mut w.el_q);
            }
            if let Some(c) = &self.contact {
                w.contact_wrench += c.add_element_force(el, &w.el_e, &w.el_v, &mut w.el_q);
            }
            w.el_q.neg_mut();
            self.mesh.scatter_add(el, &w.el_q, &mut w.r);
        }
        Ok(())
    }

    /// The energy stored in the liquid's deformation at global coordinates `e` \[J\]:
    /// the incompressibility penalties', the stabilization penalties' and the contact
    /// springs'.
    pub(in crate::liquid) fn strain_energy(&self, e: &[f64]) -> f64 {
        let mut el_e = ElementCoordinates::zeros();
        let mut total = 0.0;
        for el in 0..self.mesh.element_count() {
            self.mesh.gather(el, e, &mut el_e);
            for pass in self.passes.iter() {
                let quad = &pass.quadratures[self.mesh.class_of(el)];
                total += penalty_energy(&pass.coefficients, quad, &el_e);
            }
            total += self.penalties.as_ref().map_or(0.0, |p| p.energy(el, &el_e));
            total += self.contact.as_deref().map_or(0.0, |c| c.element_energy(el, &el_e));
        }
        total
    }

    /// Global coordinates and residual of the last evaluation (the scratch).
    pub(in crate::liquid) fn last_evaluation(&self) -> (&[f64], &[f64]) {
        (&self.work.e, &self.work.r)
    }

    /// The liquid's wrench on the tank at `x` (see [`crate::liquid::wrench`]): the reaction of
    /// the fixed coordinates plus that of the contact forces.
    pub fn wrench(&mut self, x: &Point) -> Result<LiquidWrench, LiquidError> {
        let on_liquid = if self.ffr.is_none() && self.dofs.free_count() == self.dofs.global_count()
        {
            // Held by contact alone: the contact forces are the whole reaction, and
            // they cost a tenth of the residual the fixed coordinates' reaction needs.
            self.load(x)?;
            self.contact_wrench()
        } else {
            self.global_residual(x)?;
            let dofs = &self.dofs;
            let walls = match &self.ffr {
                Some(b) => b.wall_wrench(&self.work.e, &self.work.r),
                None => generalized_wrench(&self.work.e, &self.work.r, |g| dofs.is_fixed(g)),
            };
            walls + self.work.contact_wrench
        };
        let tank = -on_liquid;
        Ok(LiquidWrench { tank, world: to_world(&self.motion, &tank) })
    }
}
