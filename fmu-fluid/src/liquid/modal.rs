//! Modal reduction of the liquid (the thesis reduces its ANCF/FFR meshes so, Sec.
//! 4.6.1): the liquid linearized about a static state q_s and reduced to the m lowest
//! of its modes, q = q_s + Φ η. A linear sloshing model with many modes, between the
//! rigid liquid and the nonlinear continuum.
//!
//! The internal and contact forces are linearized at rest at q_s; the frame loads are
//! kept exact, as they are linear in the coordinates (DESIGN.md). With X = α̃ + ω̃ω̃,
//! b = Aᵀ(g − a) and the static motion's X_s, b_s:
//!
//! ```text
//!   r_η = η̈ + (Φᵀ D_int Φ + Σ 2ω̃_ab P_ab) η̇ + (Φᵀ K_int Φ + Σ X_ab P_ab) η
//!         + Σ (X − X_s)_ab s_ab − Σ (b − b_s)_a t_a
//!   P_ab = Φᵀ (M_s ⊗ E_ab) Φ,  s_ab = Φᵀ (M_s ⊗ E_ab) e_s,  t_a = Φᵀ (m̂ ⊗ e_a)
//! ```
//!
//! so a residual costs O(m²) and nothing of the mesh. The wrench on the tank is the
//! reduced liquid's momentum balance ([`LiquidBody::inertial_wrench`]): a truncated
//! basis leaves out the stiff modes that carry the wall pressure, so the contact
//! reaction would not add up to the load.
//!
//! The modes: K φ = ω² M φ at rest at q_s (K with the hydrostatic prestress and the
//! contact stiffness, symmetrized), M-orthonormal, the lowest above
//! [`NEAR_ZERO_EIGENVALUE`]: the near-zero isochoric circulation modes have no
//! restoring force and no linear sloshing theory has them.
//!
//! Measured (docs/validation.md): the nonlinear Galerkin projection of the same basis
//! (the full residual seen through Φ) locks. The basis cannot relax the second-order
//! volume change of a finite sloshing amplitude, against which the penalty k then
//! pushes: in the truck's lane change the 20-mode liquid did not move.

use std::sync::Arc;

use dynamics::{Block, Blocks, ModelError, Pattern, Point, System, Tangent};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::body::LiquidBody;
use super::error::LiquidError;
use super::observe::Observation;
use super::wrench::LiquidWrench;

/// Modes with ω² at or below this \[1/s²\] are left out: the isochoric circulation
/// modes with no restoring force (measured |ω²| ≲ 1e-8 of the first sloshing mode's;
/// the first sloshing ω² of a 10 m tank is still 1 1/s²).
pub const NEAR_ZERO_EIGENVALUE: f64 = 1e-2;

/// The static state and the modes a reduced liquid moves in.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalBasis {
    /// q_s: the state the modes are taken about.
    pub rest: Vec<f64>,
    /// Φ (n × m), M-orthonormal columns.
    pub shapes: DMatrix<f64>,
    /// ω² of each mode \[1/s²\] (ascending; the near-zero ones may be slightly < 0).
    pub eigenvalues: Vec<f64>,
}

impl ModalBasis {
    /// The `modes` lowest modes of `body` at rest at `rest` (the body's tank motion).
    pub fn new(
        body: &mut LiquidBody,
        rest: &[f64],
        modes: usize,
    ) -> Result<ModalBasis, LiquidError> {
        let n = body.free_count();
        if modes == 0 || modes > n {
            return Err(LiquidError::InvalidParameter(format!(
                "modal reduction to {modes} modes: need 1 to {n} (the liquid's coordinates)"
            )));
        }
        let zero = vec![0.0; n];
        let mats = body.matrices(&Point { q: rest, v: &zero, vdot: &zero, lambda: &[] })?;
        let (k, m) = (mats.dense(Block::Stiffness), mats.dense(Block::Mass));
        let l = m
            .cholesky()
            .ok_or_else(|| LiquidError::Solver("mass matrix not positive definite".into()))?
            .l();
        // A = L⁻¹ K_sym L⁻ᵀ by two triangular solves.
        let singular = || LiquidError::Solver("singular Cholesky factor of M".into());
        let k_sym = (&k + k.transpose()) * 0.5;
        let half = l.solve_lower_triangular(&k_sym).ok_or_else(singular)?;
        let a = l.solve_lower_triangular(&half.transpose()).ok_or_else(singular)?;
        // faer's divide and conquer: several times nalgebra's QR iteration at n ≈ 1,000.
        let eig = Mat::from_fn(n, n, |i, j| a[(i, j)])
            .self_adjoint_eigen(faer::Side::Lower)
            .map_err(|e| LiquidError::Solver(format!("modal eigen-solve: {e:?}")))?;
        let (values, vectors) = (eig.S().column_vector(), eig.U());
        let mut order: Vec<usize> = (0..n).filter(|&i| values[i] > NEAR_ZERO_EIGENVALUE).collect();
        order.sort_by(|&i, &j| values[i].total_cmp(&values[j]));
        if order.len() < modes {
            return Err(LiquidError::InvalidParameter(format!(
                "modal reduction to {modes} modes: the liquid has {} with ω² > {NEAR_ZERO_EIGENVALUE} 1/s²",
                order.len()
            )));
        }
        let chosen = &order[..modes];
        // φ = L⁻ᵀ y is M-orthonormal.
        let y = DMatrix::from_fn(n, modes, |r, c| vectors[(r, chosen[c])]);
        let shapes = l.transpose().solve_upper_triangular(&y).ok_or_else(singular)?;
        let eigenvalues = chosen.iter().map(|&i| values[i]).collect();
        Ok(ModalBasis { rest: rest.to_vec(), shapes, eigenvalues })
    }

    /// Number of modes m.
    pub fn modes(&self) -> usize {
        self.shapes.ncols()
    }

    /// Number of full coordinates n.
    pub fn full_count(&self) -> usize {
        self.shapes.nrows()
    }

    /// q_s + Φ η.
    pub fn coordinates(&self, eta: &[f64]) -> Vec<f64> {
        let mut q = self.rest.clone();
        self.add_image(eta, &mut q);
        q
    }

    /// Φ η̇ (velocities and accelerations).
    pub fn rates(&self, eta_dot: &[f64]) -> Vec<f64> {
        let mut v = vec![0.0; self.full_count()];
        self.add_image(eta_dot, &mut v);
        v
    }

    fn add_image(&self, eta: &[f64], out: &mut [f64]) {
        for (c, x) in eta.iter().enumerate() {
            for (o, p) in out.iter_mut().zip(self.shapes.column(c).iter()) {
                *o += p * x;
            }
        }
    }
}

/// Σ_ab X_ab P_ab of nine m × m matrices.
fn combine(projections: &[DMatrix<f64>], x: &Matrix3<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(projections[0].nrows(), projections[0].ncols());
    for (ab, p) in projections.iter().enumerate() {
        let v = x[(ab / 3, ab % 3)];
        if v != 0.0 {
            out += p * v;
        }
    }
    out
}

/// Σ_ab X_ab v_ab of nine m-vectors.
fn combine_vectors(vectors: &[DVector<f64>], x: &Matrix3<f64>) -> DVector<f64> {
    let mut out = DVector::zeros(vectors[0].len());
    for (ab, v) in vectors.iter().enumerate() {
        out += v * x[(ab / 3, ab % 3)];
    }
    out
}

/// The reduced operators of the module doc.
#[derive(Clone, Debug)]
struct Operators {
    /// Φᵀ M Φ.
    mass: DMatrix<f64>,
    /// Φᵀ K_int Φ and Φᵀ D_int Φ at rest at q_s.
    stiffness: DMatrix<f64>,
    damping: DMatrix<f64>,
    /// P_ab, s_ab (index 3a + b) and t_a.
    inertia: Vec<DMatrix<f64>>,
    static_load: Vec<DVector<f64>>,
    translation: Vec<DVector<f64>>,
    /// X_s and b_s of the static motion.
    transport: Matrix3<f64>,
    specific_force: Vector3<f64>,
}

impl Operators {
    fn new(body: &mut LiquidBody, basis: &ModalBasis) -> Result<Operators, LiquidError> {
        let global_shapes = global_shapes(body, basis);
        let (k_int, d_int) = internal_at_rest(body, basis, &global_shapes)?;
        let phi_t = basis.shapes.transpose();
        let scalar = body.mass().scalar();
        let e_s = body.global_coordinates(&basis.rest);
        let mut inertia = Vec::with_capacity(9);
        let mut static_load = Vec::with_capacity(9);
        for ab in 0..9 {
            let x = Matrix3::from_fn(|r, c| if 3 * r + c == ab { 1.0 } else { 0.0 });
            let apply = |v: &DVector<f64>| -> DVector<f64> {
                let mut global = vec![0.0; e_s.len()];
                let mut z = vec![0.0; e_s.len()];
                for (i, chunk) in z.chunks_mut(3).enumerate() {
                    let g = x * Vector3::from_column_slice(&v.as_slice()[3 * i..3 * i + 3]);
                    chunk.copy_from_slice(g.as_slice());
                }
                scalar.apply_kron_identity(&z, &mut global);
                DVector::from_vec(body.free_force(&global))
            };
            let e_s_vec = DVector::from_column_slice(&e_s);
            static_load.push(&phi_t * apply(&e_s_vec));
            let mut x_phi = DMatrix::zeros(basis.full_count(), basis.modes());
            for (c, global) in global_shapes.iter().enumerate() {
                x_phi.set_column(c, &apply(global));
            }
            inertia.push(&phi_t * x_phi);
        }
        let m_hat = body.mass().vector();
        let translation = (0..3)
            .map(|a| {
                let global: Vec<f64> = (0..3 * m_hat.len())
                    .map(|g| if g % 3 == a { m_hat[g / 3] } else { 0.0 })
                    .collect();
                &phi_t * DVector::from_vec(body.free_force(&global))
            })
            .collect();
        let mass = combine(&inertia, &Matrix3::identity());
        let loads = body.frame_loads();
        Ok(Operators {
            mass,
            stiffness: k_int,
            damping: d_int,
            inertia,
            static_load,
            translation,
            transport: loads.transport,
            specific_force: loads.specific_force,
        })
    }
}

/// The modes in the global ANCF coordinates: dofs-expanded (fixed coordinates zero),
/// or B φ in ANCF/FFR coordinates.
fn global_shapes(body: &LiquidBody, basis: &ModalBasis) -> Vec<DVector<f64>> {
    (0..basis.modes())
        .map(|c| {
            let phi: Vec<f64> = basis.shapes.column(c).iter().copied().collect();
            DVector::from_vec(body.global_velocities(&phi))
        })
        .collect()
}

/// Φᵀ K_int Φ and Φᵀ D_int Φ at rest at q_s, element by element (the element
/// tangents hold the internal and contact forces, not the frame loads), with the
/// modes in global coordinates `global_shapes`.
fn internal_at_rest(
    body: &mut LiquidBody,
    basis: &ModalBasis,
    global_shapes: &[DVector<f64>],
) -> Result<(DMatrix<f64>, DMatrix<f64>), LiquidError> {
    let (n_el, m) = (crate::ancf::COORDINATE_COUNT, basis.modes());
    let (mut phi, mut k_phi, mut d_phi) =
        (Mat::zeros(n_el, m), Mat::zeros(n_el, m), Mat::zeros(n_el, m));
    let (mut k, mut d) = (Mat::<f64>::zeros(m, m), Mat::<f64>::zeros(m, m));
    let zero = vec![0.0; basis.full_count()];
    let x = Point { q: &basis.rest, v: &zero, vdot: &zero, lambda: &[] };
    body.for_each_element_tangent(&x, |mesh, el, k_el, d_el| {
        for l in 0..n_el {
            let g = mesh.global_index(el, l);
            for (c, shape) in global_shapes.iter().enumerate() {
                phi[(l, c)] = shape[g];
            }
        }
        let p = phi.as_ref();
        matmul(k_phi.as_mut(), Accum::Replace, k_el, p, 1.0, Par::Seq);
        matmul(d_phi.as_mut(), Accum::Replace, d_el, p, 1.0, Par::Seq);
        matmul(k.as_mut(), Accum::Add, p.transpose(), k_phi.as_ref(), 1.0, Par::Seq);
        matmul(d.as_mut(), Accum::Add, p.transpose(), d_phi.as_ref(), 1.0, Par::Seq);
    })?;
    let to_nalgebra = |a: &Mat<f64>| DMatrix::from_fn(m, m, |i, j| a[(i, j)]);
    Ok((to_nalgebra(&k), to_nalgebra(&d)))
}

/// The liquid linearized in a [`ModalBasis`]: a [`System`] over the modal
/// coordinates η (module doc).
#[derive(Clone, Debug)]
pub struct ModalLiquid {
    body: LiquidBody,
    basis: Arc<ModalBasis>,
    operators: Arc<Operators>,
    /// D and K for the frame loads they were made for: the motion is held over a
    /// sub-step, so its Newton iterations share them.
    reduced: Option<Box<ReducedBlocks>>,
}

/// The reduced D and K under the frame loads 2ω̃ (`coriolis`) and X (`transport`).
#[derive(Clone, Debug)]
struct ReducedBlocks {
    coriolis: Matrix3<f64>,
    transport: Matrix3<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
}

impl ModalLiquid {
    /// `body` (at the static motion the basis was taken under) reduced to `basis`.
    pub fn new(mut body: LiquidBody, basis: Arc<ModalBasis>) -> Result<ModalLiquid, LiquidError> {
        let n = body.free_count();
        if basis.full_count() != n {
            return Err(LiquidError::Length {
                what: "modal basis rows",
                got: basis.full_count(),
                expected: n,
            });
        }
        let operators = Arc::new(Operators::new(&mut body, &basis)?);
        Ok(ModalLiquid { body, basis, operators, reduced: None })
    }

    /// The full body.
    pub fn body(&self) -> &LiquidBody {
        &self.body
    }

    /// The full body, mutable (its tank motion).
    pub fn body_mut(&mut self) -> &mut LiquidBody {
        &mut self.body
    }

    /// The basis.
    pub fn basis(&self) -> &Arc<ModalBasis> {
        &self.basis
    }

    fn check(&self, x: &Point) -> Result<(), LiquidError> {
        let m = self.basis.modes();
        for (what, len) in [("eta", x.q.len()), ("eta_dot", x.v.len()), ("eta_ddot", x.vdot.len())]
        {
            if len != m {
                return Err(LiquidError::Length { what, got: len, expected: m });
            }
        }
        Ok(())
    }

    /// The wrench on the tank at the modal point `x`: the momentum balance of the
    /// reduced liquid's motion (module doc).
    pub fn wrench(&mut self, x: &Point) -> Result<LiquidWrench, LiquidError> {
        self.check(x)?;
        let b = &self.basis;
        let (q, v, a) = (b.coordinates(x.q), b.rates(x.v), b.rates(x.vdot));
        self.body.inertial_wrench(&Point { q: &q, v: &v, vdot: &a, lambda: &[] })
    }

    /// The observables at modal coordinates `eta` and rates `eta_dot`.
    pub fn observe(&self, eta: &[f64], eta_dot: &[f64]) -> Result<Observation, LiquidError> {
        let b = &self.basis;
        self.body.observe(&b.coordinates(eta), &b.rates(eta_dot))
    }

    /// The reduced liquid's own potential energy at modal coordinates `eta` under a
    /// tank motion without rotation rate (X and b held): the full liquid's at q_s, plus
    /// ½ ηᵀ K_r η − Σ (b − b_s)_a t_a·η + Σ (X − X_s)_ab s_ab·η, whose gradient is the
    /// residual's static part. The linear model conserves this, not the full liquid's
    /// energy at q_s + Φ η.
    pub fn potential_energy(&self, eta: &[f64]) -> f64 {
        let loads = self.body.frame_loads();
        let o = &self.operators;
        let eta_v = DVector::from_column_slice(eta);
        let stiffness = &o.stiffness + combine(&o.inertia, &loads.transport);
        let quadratic = 0.5 * eta_v.dot(&(&stiffness * &eta_v));
        let transport = combine_vectors(&o.static_load, &(loads.transport - o.transport));
        let mut linear = transport.dot(&eta_v);
        for (a, t) in o.translation.iter().enumerate() {
            linear -= t.dot(&eta_v) * (loads.specific_force[a] - o.specific_force[a]);
        }
        self.body.potential_energy(&self.basis.rest) + quadratic + linear
    }

    /// The reduced D and K under the body's current tank motion.
    fn damping_and_stiffness(&mut self) -> (&DMatrix<f64>, &DMatrix<f64>) {
        let loads = self.body.frame_loads();
        let fresh = matches!(&self.reduced,
            Some(r) if r.coriolis == loads.coriolis && r.transport == loads.transport);
        if !fresh {
            let o = &self.operators;
            self.reduced = Some(Box::new(ReducedBlocks {
                coriolis: loads.coriolis,
                transport: loads.transport,
                damping: &o.damping + combine(&o.inertia, &loads.coriolis),
                stiffness: &o.stiffness + combine(&o.inertia, &loads.transport),
            }));
        }
        let r = self.reduced.as_ref().expect("made above");
        (&r.damping, &r.stiffness)
    }
}

impl System for ModalLiquid {
    fn n_q(&self) -> usize {
        self.basis.modes()
    }

    fn residual(&mut self, _t: f64, x: &Point, r: &mut [f64]) -> Result<(), ModelError> {
        self.check(x)?;
        let loads = self.body.frame_loads();
        let vec = |s: &[f64]| DVector::from_column_slice(s);
        let (damping, stiffness) = self.damping_and_stiffness();
        let mut out = damping * vec(x.v) + stiffness * vec(x.q);
        let o = &self.operators;
        out += &o.mass * vec(x.vdot);
        out += combine_vectors(&o.static_load, &(loads.transport - o.transport));
        for (a, t) in o.translation.iter().enumerate() {
            out -= t * (loads.specific_force[a] - o.specific_force[a]);
        }
        r.copy_from_slice(out.as_slice());
        Ok(())
    }

    fn pattern(&self, p: &mut Pattern) {
        let m = self.basis.modes();
        for j in 0..m {
            for i in 0..m {
                p.qq(i, j);
            }
        }
    }

    fn tangent(&mut self, _t: f64, x: &Point, jac: &mut Tangent) -> Result<Blocks, ModelError> {
        self.check(x)?;
        let m = self.basis.modes();
        let operators = Arc::clone(&self.operators);
        let (damping, stiffness) = self.damping_and_stiffness();
        let mass = &operators.mass;
        for j in 0..m {
            for i in 0..m {
                jac.add(Block::Mass, i, j, mass[(i, j)]);
                jac.add(Block::Damping, i, j, damping[(i, j)]);
                jac.add(Block::Stiffness, i, j, stiffness[(i, j)]);
            }
        }
        Ok(Block::Mass | Block::Damping | Block::Stiffness)
    }
}
