//! Interface Newton: `x_{k+1} = x_k - (∂H/∂x - I)^{-1} r_k`, with `∂H/∂x` from the map's
//! directional derivatives or from finite-difference re-evaluations, factored once and
//! reused (across iterations and windows) while each iteration still shrinks the
//! residual by the factor `rebuild_rate`.

use nalgebra::{DMatrix, DVector, Dyn, LU};

use super::{scaled_dot, sub, Acceleration, AccelerationError, AccelerationStats, FixedPointMap};

/// Where `∂H/∂x` comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum JacobianSource {
    /// [`FixedPointMap::directional_jacobian`]: for FMUs, fmi2GetDirectionalDerivative,
    /// which gives ∂y/∂u at the communication point (the direct feedthrough), chained
    /// over the FMUs. It misses what the inputs change through the states over the step,
    /// which is O(h²) for a force driving a mass: Newton then converges linearly, fast.
    #[default]
    Directional,
    /// One re-evaluation of the map per interface value (n rollbacks and re-steps).
    FiniteDifference,
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NewtonParams {
    pub jacobian: JacobianSource,
    /// Keep the factored Jacobian across iterations and windows while it converges.
    pub reuse: bool,
    /// A reused Jacobian is rebuilt when an iteration shrinks the (scaled) residual by
    /// less than this factor.
    pub rebuild_rate: f64,
    /// Finite-difference step, relative to max(|x_j|, scale_j).
    pub fd_step: f64,
}

impl Default for NewtonParams {
    /// rebuild_rate 0.2: at that rate the 1e-6 of a typical tolerance takes about 9
    /// iterations, the cost of rebuilding a finite-difference Jacobian of a 6-value
    /// wrench interface plus a few iterations; faster contraction keeps the Jacobian.
    /// fd_step 1e-6: a forward difference's error ε|H''| + ε_mach|H|/ε is smallest near
    /// √ε_mach ≈ 1.5e-8 for a smooth map; 1e-6 leaves room for the FMUs' own solver
    /// tolerances (a Newton-solved FMU is not smooth below its tolerance).
    fn default() -> Self {
        NewtonParams {
            jacobian: JacobianSource::Directional,
            reuse: true,
            rebuild_rate: 0.2,
            fd_step: 1e-6,
        }
    }
}

/// Consecutive fresh directional Jacobians that fail to contract before Newton gives
/// up on them. One can be unlucky (a sharp change within the window); three in a row
/// mean the FMUs' instantaneous feedthrough is not the window map's Jacobian (a stiff
/// vehicle responds over a macro step through its suspension, docs/coupling.md), and
/// finite-difference re-steps measure the map itself.
const DIRECTIONAL_STRIKES: u32 = 3;

pub struct Newton {
    params: NewtonParams,
    scale: Vec<f64>,
    /// LU of ∂H/∂x - I.
    lu: Option<LU<f64, Dyn, Dyn>>,
    stale: bool,
    last_norm: Option<f64>,
    /// The LU was built at the last iteration (its first use is the next one).
    fresh: bool,
    /// Fresh directional Jacobians in a row whose first step was slow.
    strikes: u32,
    stats: AccelerationStats,
}

impl Newton {
    pub fn new(params: NewtonParams) -> Newton {
        Newton {
            params,
            scale: Vec::new(),
            lu: None,
            stale: true,
            last_norm: None,
            fresh: false,
            strikes: 0,
            stats: AccelerationStats::default(),
        }
    }

    fn jacobian(
        &mut self,
        map: &mut dyn FixedPointMap,
        x: &[f64],
        hx: &[f64],
    ) -> Result<DMatrix<f64>, AccelerationError> {
        self.stats.jacobians += 1;
        match self.params.jacobian {
            JacobianSource::Directional => match map.directional_jacobian() {
                Some(j) => j.map_err(AccelerationError::Map),
                None => Err(AccelerationError::NoJacobian { accelerator: "newton" }),
            },
            JacobianSource::FiniteDifference => self.finite_difference(map, x, hx),
        }
    }

    /// Forward differences, one re-evaluation per column.
    fn finite_difference(
        &mut self,
        map: &mut dyn FixedPointMap,
        x: &[f64],
        hx: &[f64],
    ) -> Result<DMatrix<f64>, AccelerationError> {
        let n = x.len();
        let mut j = DMatrix::zeros(n, n);
        for c in 0..n {
            let eps = self.params.fd_step * x[c].abs().max(self.scale[c]);
            let mut xp = x.to_vec();
            xp[c] += eps;
            let hp = map.evaluate(&xp).map_err(AccelerationError::Map)?;
            self.stats.extra_evaluations += 1;
            for i in 0..n {
                j[(i, c)] = (hp[i] - hx[i]) / eps;
            }
        }
        Ok(j)
    }

    fn needs_jacobian(&mut self, norm: f64) -> bool {
        let slow = self.last_norm.is_some_and(|last| norm > self.params.rebuild_rate * last);
        if self.fresh && self.params.jacobian == JacobianSource::Directional {
            self.strikes = if slow { self.strikes + 1 } else { 0 };
            if self.strikes >= DIRECTIONAL_STRIKES {
                self.params.jacobian = JacobianSource::FiniteDifference;
                self.stats.directional_fallback = true;
            }
        }
        self.fresh = false;
        self.lu.is_none() || self.stale || !self.params.reuse || slow
    }
}

impl Acceleration for Newton {
    fn name(&self) -> &'static str {
        "newton"
    }

    fn initialize(&mut self, scale: &[f64]) {
        self.scale = scale.to_vec();
        self.lu = None;
        self.last_norm = None;
    }

    fn accelerate(
        &mut self,
        map: &mut dyn FixedPointMap,
        x: &[f64],
        hx: &[f64],
    ) -> Result<Vec<f64>, AccelerationError> {
        let r = sub(hx, x);
        let norm = scaled_dot(&r, &r, &self.scale).sqrt();
        if self.needs_jacobian(norm) {
            let mut m = self.jacobian(map, x, hx)?;
            m -= DMatrix::identity(x.len(), x.len());
            self.lu = Some(m.lu());
            self.stale = false;
            self.fresh = true;
        }
        let lu = self.lu.as_ref().expect("built above");
        let dx = lu
            .solve(&DVector::from_iterator(r.len(), r.iter().map(|r| -r)))
            .filter(|dx| dx.iter().all(|v| v.is_finite()))
            .ok_or(AccelerationError::Singular { accelerator: "newton" })?;
        self.last_norm = Some(norm);
        Ok(x.iter().zip(dx.iter()).map(|(x, d)| x + d).collect())
    }

    fn end_window(&mut self, converged: bool) {
        self.last_norm = None;
        self.fresh = false;
        self.stale |= !converged;
    }

    fn stats(&self) -> AccelerationStats {
        self.stats
    }
}
