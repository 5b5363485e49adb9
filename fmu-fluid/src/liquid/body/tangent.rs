//! The analytic M, D and K blocks of a [`LiquidBody`]: the inertia's, each element's
//! internal and contact tangent, and their scatter onto the free coordinates (a
//! selection, or the ANCF/FFR projection Bᵀ K B node pair by node pair).

use dynamics::{Block, Point};
use nalgebra::Matrix3;

use super::LiquidBody;
use crate::ancf::SHAPE_COUNT;
use crate::liquid::assembly::{BlockSink, Triplets};
use crate::liquid::error::LiquidError;
use crate::liquid::ffr::FfrBasis;
use crate::liquid::internal_tangent::{element_tangent, TangentForm};
use crate::liquid::mesh::{Mesh, NODE_DOFS};
use crate::liquid::walls::FIXED;

impl LiquidBody {
    /// Adds the analytic M, D, K blocks at `x` (free indices) into `sink`.
    pub fn assemble(&mut self, x: &Point, sink: &mut impl BlockSink) -> Result<(), LiquidError> {
        self.load(x)?;
        let weights = sink.weights();
        self.work.tangent.get().form = weights.map_or(TangentForm::Separate, |[_, d, k]| {
            TangentForm::Weighted { damping: d, stiffness: k }
        });
        // Weighted, the inertia M_s ⊗ X is each element's M̄ ⊗ X added to its own
        // tangent before the scatter: one scatter pass instead of two. The FFR
        // projection takes it globally.
        self.work.element_inertia = match weights {
            Some(w) if self.ffr.is_none() => Some(self.inertia_block(w)),
            _ => None,
        };
        if self.work.element_inertia.is_none() {
            self.assemble_inertia(sink);
        }
        for el in 0..self.mesh.element_count() {
            self.element_tangent(el)?;
            self.scatter_element(el, sink);
        }
        Ok(())
    }

    /// M_s ⊗ I3, M_s ⊗ 2ω̃ and M_s ⊗ (α̃ + ω̃ω̃) on the free coordinates.
    fn assemble_inertia(&self, sink: &mut impl BlockSink) {
        let loads = self.frame_loads();
        if let Some(b) = &self.ffr {
            let blocks = [Block::Mass, Block::Damping, Block::Stiffness];
            let xs = [nalgebra::Matrix3::identity(), loads.coriolis, loads.transport];
            b.project_mass(&xs, |which, i, j, v| sink.add(blocks[which], i, j, v));
            return;
        }
        let scalar = self.mass.scalar();
        for i in 0..scalar.dim() {
            for (j, m) in scalar.row(i) {
                for a in 0..3 {
                    let fi = self.dofs.free_index(3 * i + a);
                    if fi == FIXED {
                        continue;
                    }
                    for b in 0..3 {
                        let fj = self.dofs.free_index(3 * j + b);
                        if fj == FIXED {
                            continue;
                        }
                        let identity = if a == b { m } else { 0.0 };
                        let (coriolis, transport) =
                            (loads.coriolis[(a, b)], loads.transport[(a, b)]);
                        sink.add_mass_damping_stiffness(
                            fi,
                            fj,
                            [identity, m * coriolis, m * transport],
                        );
                    }
                }
            }
        }
    }

    /// X = w_M I + w_D 2ω̃ + w_K (α̃ + ω̃ω̃): the inertia's weighted M, D, K are M_s ⊗ X.
    fn inertia_block(&self, [wm, wd, wk]: [f64; 3]) -> Matrix3<f64> {
        let loads = self.frame_loads();
        Matrix3::identity() * wm + loads.coriolis * wd + loads.transport * wk
    }

    /// Element `el`'s internal K and D into the tangent scratch.
    fn element_tangent(&mut self, el: usize) -> Result<(), LiquidError> {
        let w = &mut self.work;
        self.mesh.gather(el, &w.e, &mut w.el_e);
        self.mesh.gather(el, &w.e_dot, &mut w.el_v);
        let t = w.tangent.get();
        t.clear();
        for pass in self.passes.iter().filter(|p| !p.coefficients.is_zero()) {
            let quad = &pass.quadratures[self.mesh.class_of(el)];
            element_tangent(&pass.coefficients, quad, &w.el_e, &w.el_v, t)
                .map_err(|(point, det)| LiquidError::InvertedElement { element: el, point, det })?;
        }
        if let Some(p) = &self.penalties {
            let scale = t.form.weights().map_or(1.0, |(wk, _)| wk);
            p.add_stiffness(el, scale, &mut t.stiffness);
        }
        if let Some(c) = &self.contact {
            c.add_element_tangent(el, &w.el_e, &w.el_v, t.form, &mut t.stiffness, &mut t.damping);
        }
        if let Some(x) = &w.element_inertia {
            add_mass_kron(self.mass.element(self.mesh.class_of(el)), x, &mut t.stiffness);
        }
        Ok(())
    }

    fn scatter_element(&self, el: usize, sink: &mut impl BlockSink) {
        if let Some(b) = &self.ffr {
            self.scatter_element_ffr(b, el, sink);
            return;
        }
        let map = &self.element_free[el];
        let t = self.work.tangent.built();
        let (k, d) = (&t.stiffness, &t.damping);
        if t.form.weights().is_some() {
            sink.add_weighted_block(el, map, k.as_ref());
            return;
        }
        for (lj, &fj) in map.iter().enumerate().filter(|(_, &f)| f != FIXED) {
            for (li, &fi) in map.iter().enumerate().filter(|(_, &f)| f != FIXED) {
                sink.add_mass_damping_stiffness(fi, fj, [0.0, d[(li, lj)], k[(li, lj)]]);
            }
        }
    }

    /// Each element's internal and contact K and D (96 × 96, element order) at `x`,
    /// with the mesh and the element's index, for a projection of its own (its
    /// coordinates' global indices are [`Mesh::global_index`]); the inertia blocks are
    /// not included. In ANCF or ANCF/FFR coordinates alike: the element's are ANCF ones.
    pub fn for_each_element_tangent(
        &mut self,
        x: &Point,
        mut visit: impl FnMut(&Mesh, usize, faer::MatRef<'_, f64>, faer::MatRef<'_, f64>),
    ) -> Result<(), LiquidError> {
        self.load(x)?;
        self.work.tangent.get().form = TangentForm::Separate;
        self.work.element_inertia = None;
        for el in 0..self.mesh.element_count() {
            self.element_tangent(el)?;
            let t = self.work.tangent.built();
            visit(&self.mesh, el, t.stiffness.as_ref(), t.damping.as_ref());
        }
        Ok(())
    }

    /// Bᵀ K B and Bᵀ D B of element `el`, node pair by node pair.
    fn scatter_element_ffr(&self, b: &FfrBasis, el: usize, sink: &mut impl BlockSink) {
        let nodes = self.mesh.element_nodes(el);
        let t = self.work.tangent.built();
        let (k, d) = (&t.stiffness, &t.damping);
        let weighted = t.form.weights().is_some();
        for (li, &ni) in nodes.iter().enumerate() {
            for (lj, &nj) in nodes.iter().enumerate() {
                let (ri, rj) = (NODE_DOFS * li, NODE_DOFS * lj);
                let k_block = |p, s| k[(ri + p, rj + s)];
                if weighted {
                    b.project_pair(ni, nj, k_block, |i, j, v| sink.add_weighted(i, j, v));
                    continue;
                }
                b.project_pair(ni, nj, k_block, |i, j, v| sink.add(Block::Stiffness, i, j, v));
                b.project_pair(
                    ni,
                    nj,
                    |p, s| d[(ri + p, rj + s)],
                    |i, j, v| sink.add(Block::Damping, i, j, v),
                );
            }
        }
    }

    /// M, D and K at `x` as triplets (static solves, eigen-analyses).
    pub fn matrices(&mut self, x: &Point) -> Result<Triplets, LiquidError> {
        let mut t = Triplets::new(self.free_count());
        self.assemble(x, &mut t)?;
        Ok(t)
    }
}

/// out += M̄ ⊗ X on the element's 96 coordinates (entry (3i + a, 3j + b) gets
/// M̄_ij X_ab).
fn add_mass_kron(
    m_bar: &crate::ancf::ScalarMassMatrix,
    x: &Matrix3<f64>,
    out: &mut faer::Mat<f64>,
) {
    for j in 0..SHAPE_COUNT {
        for i in 0..SHAPE_COUNT {
            let m = m_bar[(i, j)];
            for b in 0..3 {
                for a in 0..3 {
                    out[(3 * i + a, 3 * j + b)] += m * x[(a, b)];
                }
            }
        }
    }
}
