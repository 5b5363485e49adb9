//! One generalized-alpha step: predictor and Newton on the increment (Δq, Δλ̂).
//!
//! Unknowns q_{n+1} and λ̂ = β' λ (Bottasso, Bauchau & Cardona 2008 scaling). With
//! v̇, v, a tied to q through the update (∂v̇/∂q = 1/β', ∂v/∂q = γ'/β'), the
//! equations of motion multiplied by β' and the constraints give
//!
//! ```text
//!     [ M + γ' D + β' K   C_qᵀ ] [Δq ]     [ β' r ]
//!     [ C_q               0    ] [Δλ̂] = − [ C    ]
//! ```
//!
//! whose blocks are all O(1) in h, so the condition number does not grow as 1/h²
//! the way the unscaled index-3 matrix does.

use crate::error::{Error, Failure};
use crate::integrator::GeneralizedAlpha;
use crate::params::NewtonParams;
use crate::state::State;
use crate::system::{Block, Blocks, Point, System};

/// Outcome of a failed step attempt.
pub(crate) enum StepError {
    /// Newton failed: reject and retry smaller.
    Reject { cause: Failure, iterations: u32, residual: f64 },
    /// Not a step-size problem: return to the caller.
    Hard(Error),
}

impl From<Failure> for StepError {
    fn from(cause: Failure) -> Self {
        StepError::Reject { cause, iterations: 0, residual: f64::NAN }
    }
}

/// Scratch of a step: the trial point and Newton vectors.
pub(crate) struct Work {
    pub(crate) q: Vec<f64>,
    pub(crate) v: Vec<f64>,
    pub(crate) vdot: Vec<f64>,
    pub(crate) lambda: Vec<f64>,
    /// a_n as used by this step (rescaled to its h).
    pub(crate) a0: Vec<f64>,
    pub(crate) r: Vec<f64>,
    pub(crate) c: Vec<f64>,
    pub(crate) rhs: Vec<f64>,
    pub(crate) diag: Vec<f64>,
}

impl Work {
    pub(crate) fn new(n_q: usize, n_c: usize) -> Work {
        let z = |n| vec![0.0; n];
        Work {
            q: z(n_q),
            v: z(n_q),
            vdot: z(n_q),
            lambda: z(n_c),
            a0: z(n_q),
            r: z(n_q),
            c: z(n_c),
            rhs: z(n_q + n_c),
            diag: vec![1.0; n_q],
        }
    }

    pub(crate) fn point(&self) -> Point<'_> {
        Point { q: &self.q, v: &self.v, vdot: &self.vdot, lambda: &self.lambda }
    }
}

/// Iteration bookkeeping of one Newton solve.
struct Progress {
    /// Iterations of this step, over all restarts.
    iterations: u32,
    /// Iterations since the last restart from the predictor.
    since_restart: u32,
    /// Last scaled increment ‖Δq‖ and contraction rate θ.
    inc: f64,
    theta: f64,
    residual: f64,
    /// Factor before the next solve.
    refactor: bool,
    /// This attempt started with a matrix evaluated at its predictor.
    from_predictor: bool,
    /// Full Newton: a fresh matrix at every iterate.
    full: bool,
    /// The step started from a matrix of an earlier step and replaced it.
    refactored: bool,
}

/// Back-off of Jacobian reuse across steps: when a kept matrix had to be replaced
/// within a step, the next `wait` steps start fresh, `backoff` doubling (up to
/// [`NewtonParams::max_reuse_backoff`]) each time reuse fails again and resetting
/// when it succeeds. A linear system keeps one matrix for ever; a stiff rotating one
/// (penalty, contact) tries reuse only every 64th step at the default cap.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Reuse {
    backoff: u32,
    wait: u32,
}

impl Reuse {
    fn record(&mut self, stale_start: bool, replaced: bool, cap: u32) {
        if !stale_start {
            self.wait = self.wait.saturating_sub(1);
        } else if replaced {
            self.backoff = if cap == 0 { 0 } else { (2 * self.backoff).clamp(1, cap) };
            self.wait = self.backoff;
        } else {
            self.backoff = 0;
        }
    }
}

impl GeneralizedAlpha {
    /// Predictor: v̇_{n+1} = v̇_n (exact for constant accelerations such as gravity),
    /// q, v from the update, λ_{n+1} = λ_n. Also sets the start value a_n of the
    /// auxiliary acceleration for a step of size h (see [`State::h_last`]).
    pub(crate) fn predict(&mut self, s: &State, h: f64) {
        let k = self.coef;
        let w = &mut self.work;
        let scale = if s.h_last > 0.0 { h / s.h_last } else { 1.0 };
        for i in 0..s.n_q() {
            w.a0[i] = s.vdot[i] + scale * (s.a[i] - s.vdot[i]);
            let a1 = k.auxiliary(s.vdot[i], s.vdot[i], w.a0[i]);
            (w.q[i], w.v[i]) = k.advance(h, s.q[i], s.v[i], w.a0[i], a1);
            w.vdot[i] = s.vdot[i];
        }
        w.lambda.copy_from_slice(&s.lambda);
    }

    /// r and C at the trial point, both checked finite.
    fn evaluate<S: System + ?Sized>(&mut self, sys: &mut S, t: f64) -> Result<(), Failure> {
        self.stats.residual_evaluations += 1;
        let w = &mut self.work;
        let x = Point { q: &w.q, v: &w.v, vdot: &w.vdot, lambda: &w.lambda };
        sys.residual(t, &x, &mut w.r)?;
        if !w.c.is_empty() {
            sys.constraints(t, &w.q, &mut w.c)?;
        }
        if w.r.iter().chain(&w.c).all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(Failure::NonFinite)
        }
    }

    /// Assembles weights\[M, D, K, C_q\] and C_qᵀ weight `wt` at the trial point and
    /// factors. Blocks the model leaves out are filled by central differences.
    pub(crate) fn factor<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        weights: [f64; 4],
        wt: f64,
    ) -> Result<(), StepError> {
        self.jac.reset(weights, wt);
        let x = self.work.point();
        let analytic = sys.tangent(t, &x, &mut self.jac).map_err(Failure::from)?;
        // Blocks weighted 0 (D and K when solving for accelerations) need no differences.
        let missing = Block::ALL
            .into_iter()
            .zip(weights)
            .filter(|&(b, w)| w != 0.0 && !analytic.contains(b))
            .fold(Blocks::NONE, |set, (b, _)| set.with(b));
        self.fd.fill(sys, t, &x, missing, &mut self.jac).map_err(Failure::from)?;
        if let Some(m) = self.jac.miss() {
            return Err(StepError::Hard(Error::PatternMiss {
                block: m.block,
                row: m.row,
                col: m.col,
            }));
        }
        self.stats.factorizations += 1;
        self.anderson.clear();
        (self.factor_h, self.prepared_h) = (None, None);
        self.linear.factor(self.jac.matrix()).map_err(Failure::from)?;
        self.jac.diagonal(&mut self.work.diag);
        Ok(())
    }

    /// Newton solve of the step from `s` to t1 = t_n + h. On success the trial point
    /// holds the converged q, v, v̇, λ and the iteration count is returned.
    ///
    /// Jacobian reuse: the matrix of an earlier step is kept while the iteration
    /// contracts fast enough (see [`Progress::slow`]); otherwise it is refactored at
    /// the current iterate. On divergence or at the cap the strategy escalates
    /// ([`Progress::escalate`]) up to full Newton; only a failure of that rejects.
    pub(crate) fn newton<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        s: &State,
        t1: f64,
        h: f64,
    ) -> Result<u32, StepError> {
        let np = self.params.newton;
        let (bp, gp) = self.coef.newton_weights(h);
        self.predict(s, h);
        self.anderson.clear();
        // A matrix prepared at this step's predictor is as good as a fresh one.
        let prepared = self.prepared_h.take() == Some(h);
        let stale_start = !prepared && self.reusable(h);
        let mut p = Progress {
            iterations: 0,
            since_restart: 0,
            inc: f64::INFINITY,
            theta: f64::NAN,
            residual: f64::NAN,
            refactor: !(stale_start || prepared),
            from_predictor: !stale_start,
            full: false,
            refactored: false,
        };
        loop {
            if let Err(cause) = self.evaluate(sys, t1) {
                // An iterate left the model's domain (NaN, inverted element): retry the
                // step from the predictor with full Newton before giving up on h.
                if p.since_restart == 0 || p.full {
                    return Err(p.reject(cause));
                }
                self.predict(s, h);
                self.anderson.clear();
                p.restart_full();
                continue;
            }
            p.residual = self.residual_norm(bp);
            if p.since_restart > 0
                && p.error() <= 1.0
                && p.residual <= 1.0
                && self.constraint_max() <= np.constraint_tol
            {
                self.reuse.record(stale_start, p.refactored, np.max_reuse_backoff);
                return Ok(p.iterations);
            }
            if p.since_restart >= np.max_iterations || p.theta > np.divergence_rate {
                if p.full {
                    let cause = if p.theta > np.divergence_rate {
                        Failure::Diverged
                    } else {
                        Failure::NotConverged
                    };
                    self.reuse.record(stale_start, true, np.max_reuse_backoff);
                    return Err(p.reject(cause));
                }
                p.escalate();
                if p.refactor {
                    // A matrix from an earlier step led astray: start over from the predictor.
                    self.predict(s, h);
                    self.anderson.clear();
                }
                continue;
            }
            if p.refactor || p.full || p.slow(&np) {
                p.refactored |= stale_start;
                self.factor(sys, t1, [1.0, gp, bp, 1.0], 1.0).map_err(|e| p.reject_with(e))?;
                self.factor_h = Some(h);
                // The next increment also undoes what the old matrix got wrong: its
                // ratio to the last one is no contraction rate.
                (p.refactor, p.inc, p.theta) = (false, f64::INFINITY, f64::NAN);
            }
            let inc = self.solve_update(bp, gp).map_err(|c| p.reject(c))?;
            p.iterations += 1;
            p.since_restart += 1;
            p.theta = if p.inc.is_finite() && p.inc > 0.0 { inc / p.inc } else { f64::NAN };
            p.inc = inc;
            if !np.verify_residual && self.work.c.is_empty() && p.theta < 1.0 && p.error() <= 1.0 {
                self.reuse.record(stale_start, p.refactored, np.max_reuse_backoff);
                return Ok(p.iterations);
            }
        }
    }

    /// Whether the current factorization may start a step of size h: reuse is on and
    /// not backed off, and the matrix's h is within 5 % (a 5 % change of β' perturbs
    /// the dominant β'K by ≤ 10 %, which modified Newton absorbs at θ ≈ 0.1).
    fn reusable(&self, h: f64) -> bool {
        self.params.reuse_jacobian
            && self.reuse.wait == 0
            && self.factor_h.is_some_and(|hf| (h / hf - 1.0).abs() <= 0.05)
    }

    /// Solves for (Δq, Δλ̂), updates the trial point by it (Anderson-accelerated if
    /// enabled), returns the scaled norm of the plain increment: it estimates the
    /// current iterate's distance to the solution whether or not the step taken was
    /// accelerated, so the convergence test and the contraction rate mean the same
    /// with and without acceleration.
    fn solve_update(&mut self, bp: f64, gp: f64) -> Result<f64, Failure> {
        let w = &mut self.work;
        let nq = w.q.len();
        for (x, r) in w.rhs[..nq].iter_mut().zip(&w.r) {
            *x = -bp * r;
        }
        for (x, c) in w.rhs[nq..].iter_mut().zip(&w.c) {
            *x = -c;
        }
        self.linear.solve(&mut w.rhs);
        if !w.rhs.iter().all(|x| x.is_finite()) {
            return Err(Failure::NonFinite);
        }
        let np = self.params.newton;
        let weight = |q: f64| np.atol + np.rtol * q.abs();
        let sum: f64 = (0..nq).map(|i| (w.rhs[i] / weight(w.q[i] + w.rhs[i])).powi(2)).sum();
        self.anderson.accelerate(&w.q, &mut w.rhs[..nq]);
        for i in 0..nq {
            let dq = w.rhs[i];
            w.q[i] += dq;
            w.v[i] += gp / bp * dq;
            w.vdot[i] += dq / bp;
        }
        for (l, d) in w.lambda.iter_mut().zip(&w.rhs[nq..]) {
            *l += d / bp;
        }
        Ok(rms(sum, nq))
    }

    /// ‖β' r_i / (|S_ii| w_i)‖_rms: the Jacobi estimate of the position correction the
    /// residual still asks for, in units of the tolerance.
    fn residual_norm(&self, bp: f64) -> f64 {
        let (w, np) = (&self.work, self.params.newton);
        let floor = w.diag.iter().fold(0.0_f64, |m, d| m.max(d.abs())) * f64::EPSILON;
        let sum: f64 = (0..w.q.len())
            .map(|i| {
                let s = w.diag[i].abs().max(floor);
                (bp * w.r[i] / (s * (np.atol + np.rtol * w.q[i].abs()))).powi(2)
            })
            .sum();
        rms(sum, w.q.len())
    }

    fn constraint_max(&self) -> f64 {
        self.work.c.iter().fold(0.0_f64, |m, c| m.max(c.abs()))
    }
}

impl Progress {
    /// The next, costlier strategy after a divergence or the cap: a matrix from an
    /// earlier step → restart from the predictor with a fresh one (`refactor` set);
    /// a fresh one from the predictor (whose geometric stiffness may be far off, e.g.
    /// a penalty compressed by the predictor) → full Newton from the current iterate.
    fn escalate(&mut self) {
        if self.from_predictor {
            self.full = true;
        } else {
            (self.from_predictor, self.refactor) = (true, true);
        }
        (self.inc, self.theta, self.since_restart) = (f64::INFINITY, f64::NAN, 0);
    }

    /// Full Newton from the predictor (which the caller restores).
    fn restart_full(&mut self) {
        (self.from_predictor, self.full, self.refactor) = (true, true, false);
        (self.inc, self.theta, self.since_restart) = (f64::INFINITY, f64::NAN, 0);
    }

    /// Estimated distance to the solution in units of the tolerance: θ/(1 − θ)·‖Δ‖
    /// for a contracting iteration, ‖Δ‖ before the rate is known.
    fn error(&self) -> f64 {
        if self.theta < 1.0 {
            self.inc * self.theta / (1.0 - self.theta)
        } else {
            self.inc
        }
    }

    /// Whether the iteration should get a fresh matrix: it contracts slower than
    /// `refactor_rate`, or the iterations still needed at its rate,
    /// ln(error)/ln(1/θ), exceed `refactor_iterations` or those left under the cap.
    fn slow(&self, np: &NewtonParams) -> bool {
        if self.theta.is_nan() || self.theta <= 0.0 || self.error() <= 1.0 {
            return false;
        }
        let needed = self.error().ln() / -self.theta.ln();
        let left = f64::from(np.max_iterations - self.since_restart);
        self.theta > np.refactor_rate || needed > f64::from(np.refactor_iterations).min(left)
    }

    fn reject(&self, cause: Failure) -> StepError {
        StepError::Reject { cause, iterations: self.iterations, residual: self.residual }
    }

    fn reject_with(&self, e: StepError) -> StepError {
        match e {
            StepError::Reject { cause, .. } => self.reject(cause),
            hard => hard,
        }
    }
}

fn rms(sum: f64, n: usize) -> f64 {
    if n == 0 {
        0.0
    } else {
        (sum / n as f64).sqrt()
    }
}
