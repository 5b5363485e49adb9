//! The shared integrator (crate `dynamics`) as a vehicle model keeps it: its
//! parameters, and the integrator itself built lazily for the system it first sees.
//!
//! The FMI layer clones the model before every step (to roll back a failed one) and for
//! every FMU state. A [`dynamics::GeneralizedAlpha`] holds LU factors and scratch and is
//! not `Clone`; nor does it need to travel with a state: with `reuse_jacobian = false`
//! every sub-step starts from a fresh Jacobian, so a freshly built integrator continues
//! a restored state bit for bit like the one that produced it. A clone therefore
//! carries the parameters only, and rebuilds the integrator (a symbolic analysis of a
//! tiny pattern) on its first use.
//!
//! [`Solver::reusing_jacobian`] keeps the Newton matrix from sub-step to sub-step
//! (while Newton contracts fast) until the caller's next [`Solver::invalidate`]. A
//! caller that invalidates at the start of every communication step keeps the
//! replay bit for bit: each step then starts from a fresh matrix, a function of the
//! state it starts from, whatever ran before (railcar.fmu).

use dynamics::{
    Error, GeneralizedAlpha, InitReport, NewtonParams, Params, Report, State, Stats, System,
};

pub struct Solver {
    params: Params,
    integrator: Option<GeneralizedAlpha>,
}

impl Clone for Solver {
    fn clone(&self) -> Solver {
        Solver { params: self.params, integrator: None }
    }
}

impl std::fmt::Debug for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solver")
            .field("params", &self.params)
            .field("built", &self.integrator.is_some())
            .finish()
    }
}

impl Solver {
    /// Generalized-alpha with internal step `step` [s] and spectral radius at infinity
    /// `rho_inf`; fails with a message naming the field if either is out of range.
    pub fn new(step: f64, rho_inf: f64) -> Result<Solver, Error> {
        Self::with_reuse(step, rho_inf, false)
    }

    /// As [`Solver::new`], but the Newton matrix of a sub-step is kept for the next
    /// ones until [`Solver::invalidate`] (see the module doc): what a caller that
    /// invalidates at every communication step's start may use.
    pub fn reusing_jacobian(step: f64, rho_inf: f64) -> Result<Solver, Error> {
        Self::with_reuse(step, rho_inf, true)
    }

    fn with_reuse(step: f64, rho_inf: f64, reuse_jacobian: bool) -> Result<Solver, Error> {
        let params = Params {
            h: step,
            // Ten halvings below the nominal step: a linear vehicle only fails Newton on
            // non-finite values, which smaller steps do not cure, so give up early.
            h_min: step / 1024.0,
            rho_inf,
            // Without reuse, bitwise replay of restored FMU states (see the module
            // comment); the price is one factorization per sub-step, negligible for
            // the truck, half the rail car's step (its contacts' tangent).
            reuse_jacobian,
            // Absolute, not relative, on the coordinates: a vehicle's position grows
            // along the road (170 m after 7 s), and rtol |q| would let Newton stop with
            // accelerations off by Δq/(βh²) ~ 1e-2 m/s² — noise a strongly coupled master
            // cannot iterate below. 1e-10 m puts them within ~1e-5 m/s².
            newton: NewtonParams { rtol: 1e-12, atol: 1e-10, ..NewtonParams::default() },
            ..Params::default()
        };
        params.validate()?;
        Ok(Solver { params, integrator: None })
    }

    /// Drops what the integrator keeps between calls but its structure (a kept
    /// factorization): it then continues any state as a freshly built one would, at
    /// the cost of no symbolic analysis (for a model that reuses one run's integrator
    /// for another state, railcar.fmu's spare trains; and at every communication
    /// step's start with [`Solver::reusing_jacobian`]).
    pub fn invalidate(&mut self) {
        if let Some(i) = self.integrator.as_mut() {
            i.invalidate();
        }
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The integrator's cumulative counts since it was built (zero before).
    pub fn stats(&self) -> Stats {
        self.integrator.as_ref().map_or_else(Stats::default, |i| i.stats())
    }

    fn integrator<S: System + ?Sized>(&mut self, sys: &S) -> Result<&mut GeneralizedAlpha, Error> {
        let integrator = match self.integrator.take() {
            Some(integrator) => integrator,
            None => GeneralizedAlpha::new(sys, self.params)?,
        };
        Ok(self.integrator.insert(integrator))
    }

    /// Consistent accelerations at the start (see [`GeneralizedAlpha::initialize`]).
    pub fn initialize<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        state: &mut State,
    ) -> Result<InitReport, Error> {
        self.integrator(sys)?.initialize(sys, state)
    }

    /// Advances `state` to exactly `t_end` (see [`GeneralizedAlpha::integrate_to`]).
    pub fn integrate_to<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        state: &mut State,
        t_end: f64,
    ) -> Result<Report, Error> {
        self.integrator(sys)?.integrate_to(sys, state, t_end)
    }
}
