//! Parameters of the integrator, each default with the reason for its value.

use crate::error::Error;
use crate::linear::LinearSolver;

/// Newton iteration and its convergence test.
///
/// Convergence is tested on scaled quantities, each 1 at tolerance:
/// the increment ‖Δq_i / w_i‖_rms, the residual ‖β' r_i / (S_ii w_i)‖_rms (the
/// position correction a Jacobi step would make: unit-consistent whatever the mass
/// and stiffness), with w_i = atol + rtol |q_i|, and max |C_i| ≤ `constraint_tol`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonParams {
    /// Iteration cap of each strategy a step tries in turn (the matrix kept from an
    /// earlier step, a fresh one from the predictor, full Newton), so a rejected
    /// step took at most 3× this. Default 10: a healthy step takes 2–4; the thesis
    /// box that diverged showed counts creeping from 3 to 5 first, so 10 is
    /// stalling, not slow convergence.
    pub max_iterations: u32,
    /// Relative tolerance on q. Default 1e-8: below the O(h³) local truncation error
    /// of 1e-4..1e-2 s steps, and one quadratic iteration from 1e-4 reaches it.
    /// Measured: over 20 000 steps it adds ~1e-5 m g L of energy drift to a
    /// pendulum; tighten it for long-run invariants.
    pub rtol: f64,
    /// Absolute tolerance on q \[m, rad, 1\]. Default 1e-10: 1 Å, for coordinates near 0.
    pub atol: f64,
    /// Tolerance on |C_i| \[constraint units\]. Default 1e-10: constraints hold to
    /// round-off scale at the end of every step, as index 3 promises.
    pub constraint_tol: f64,
    /// Contraction rate θ = ‖Δ_k‖/‖Δ_{k−1}‖ above which the matrix is always
    /// refactored at the current iterate. Default 0.5: modified Newton slower than
    /// halving the error per iteration loses to a fresh matrix on any system.
    pub refactor_rate: f64,
    /// Iterations still needed at the current rate, ln(error)/ln(1/θ), above which
    /// the matrix is refactored: the price of a factorization (and Jacobian) in
    /// iterations, plus the ~2 a fresh matrix then needs. Default 3 suits systems of
    /// up to a few thousand unknowns; raise it where factorizations dominate.
    pub refactor_iterations: u32,
    /// θ above which the iteration is diverging. Default 2 (doubling increments are
    /// no round-off wobble): the step escalates to its next strategy, and is
    /// rejected when full Newton diverges.
    pub divergence_rate: f64,
    /// A step is easy if it converged within this many iterations. Default 4: two
    /// more than quadratic Newton from a good predictor needs.
    pub easy_iterations: u32,
    /// Increments of the current matrix that Anderson acceleration combines (at most
    /// 8); 0 (default): plain modified Newton. It pays where a kept matrix is slow to
    /// converge and a factorization costs many residuals; unconstrained systems only.
    pub anderson_depth: usize,
    /// Steps that start from a fresh matrix, at most, after a kept one had to be
    /// replaced within its step (doubling from 1 with each failure in a row, see
    /// `newton::Reuse`). Default 64: a stiff rotating system stops paying for stale
    /// matrices. 0: every step tries the kept matrix, for systems whose matrix a
    /// replacement within the step makes current again (the ANCF liquid).
    pub max_reuse_backoff: u32,
    /// Whether a step is accepted only after the residual at its last iterate was
    /// evaluated and found within the tolerance too (default true). Off, an
    /// unconstrained step is accepted as soon as the estimated error θ/(1 − θ)‖Δ‖ of
    /// its last increment is within the tolerance (simplified Newton's test, Hairer &
    /// Wanner IV.8), which saves one residual evaluation a step; for a model whose
    /// residual check, measured, never overrules the estimate (the ANCF liquid).
    pub verify_residual: bool,
}

impl Default for NewtonParams {
    fn default() -> Self {
        NewtonParams {
            max_iterations: 10,
            rtol: 1e-8,
            atol: 1e-10,
            constraint_tol: 1e-10,
            refactor_rate: 0.5,
            refactor_iterations: 3,
            divergence_rate: 2.0,
            easy_iterations: 4,
            anderson_depth: 0,
            max_reuse_backoff: 64,
            verify_residual: true,
        }
    }
}

/// How `integrate_to` lands on the end of a communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Landing {
    /// Steps of h, the last one shortened (a remainder below h/10 merged into the
    /// step before). When the communication step is not a multiple of h the step
    /// size then changes twice per communication step: each change costs a
    /// factorization, and index-3 constrained systems do not survive step sizes
    /// changing every few steps (measured: a pendulum at h = 0.01 s in communication
    /// steps of 0.013 s went from E = −0.69 J to 2e4 J in 26 s, 7.7 factorizations
    /// per step).
    ShortenLast,
    /// The rest of the communication step split into equal sub-steps of at most h,
    /// so constant communication steps keep one step size and one matrix (the same
    /// pendulum: E = −0.695 J, 0.54 factorizations per step).
    Even,
}

/// Integrator parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Nominal internal step h \[s\], also the largest. Default 1 ms: the thesis's
    /// fluid ran the 0.65 g box at 2 ms and diverged at 5 ms.
    pub h: f64,
    /// Smallest step before giving up \[s\]. Default 1e-7 s: 10 halvings below 1 ms;
    /// a step that fails below it is a model problem, not a step-size one.
    pub h_min: f64,
    /// Spectral radius at infinity ρ∞ ∈ \[0, 1\]. Default 0.8: damps the penalty and
    /// mesh modes far above the sloshing band (|ρ| → 0.8 per step) while the period
    /// error of resolved modes stays second order and small.
    pub rho_inf: f64,
    /// Easy steps in a row before h doubles back towards `h`. Default 4: after a
    /// rejection the hard spot has usually passed after a few steps; growing at once
    /// would bounce straight back into it.
    pub grow_after: u32,
    /// Keep the factorization across steps while Newton contracts fast. Default
    /// true. With false every step starts from a fresh Jacobian, so a restored state
    /// replays bit for bit (with reuse it replays to the Newton tolerance).
    pub reuse_jacobian: bool,
    /// Landing on the communication point. Default [`Landing::Even`]: see there for
    /// what the alternative costs.
    pub landing: Landing,
    /// Threads of the sparse LU; 1 (default) is sequential: an FMU runs inside a
    /// host tool that owns its threads.
    pub threads: usize,
    /// The Newton matrix's factorization. Default [`LinearSolver::Lu`].
    pub linear_solver: LinearSolver,
    /// Newton settings.
    pub newton: NewtonParams,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            h: 1e-3,
            h_min: 1e-7,
            rho_inf: 0.8,
            grow_after: 4,
            reuse_jacobian: true,
            landing: Landing::Even,
            threads: 1,
            linear_solver: LinearSolver::Lu,
            newton: NewtonParams::default(),
        }
    }
}

impl Params {
    /// Checks ranges, with a message naming the offending field.
    pub fn validate(&self) -> Result<(), Error> {
        let n = &self.newton;
        let checks = [
            (self.h.is_finite() && self.h > 0.0, "h must be positive"),
            (self.h_min > 0.0 && self.h_min <= self.h, "h_min must be in (0, h]"),
            ((0.0..=1.0).contains(&self.rho_inf), "rho_inf must be in [0, 1]"),
            (self.grow_after >= 1, "grow_after must be at least 1"),
            (self.threads >= 1, "threads must be at least 1"),
            (n.max_iterations >= 1, "newton.max_iterations must be at least 1"),
            (n.rtol >= 0.0 && n.atol > 0.0, "newton.atol must be positive, rtol non-negative"),
            (n.constraint_tol > 0.0, "newton.constraint_tol must be positive"),
            (
                n.anderson_depth <= crate::anderson::MAX_DEPTH,
                "newton.anderson_depth must be at most 8",
            ),
            (
                n.refactor_rate > 0.0 && n.refactor_rate < n.divergence_rate,
                "need 0 < refactor_rate < divergence_rate",
            ),
        ];
        match checks.iter().find(|(ok, _)| !ok) {
            Some((_, msg)) => Err(Error::InvalidArgument(format!("{msg} (got {self:?})"))),
            None => Ok(()),
        }
    }

    pub(crate) fn par(&self) -> faer::Par {
        if self.threads <= 1 {
            faer::Par::Seq
        } else {
            faer::Par::rayon(self.threads)
        }
    }
}
