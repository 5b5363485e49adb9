//! Convergence accelerators of interface iterations, after preCICE's: a small interface
//! ([`Acceleration`]) with Aitken, IQN-ILS and interface Newton behind it. The
//! quasi-Newton variants keep their columns in a [`QnHistory`] (composition, so an
//! IQN-IMVJ can share it).
//!
//! All of them solve `r(x) = H(x) - x = 0` for a map `H` given by a [`FixedPointMap`].

mod aitken;
mod history;
mod iqn_ils;
mod newton;
mod relaxation;
#[cfg(test)]
mod tests;

pub use aitken::{Aitken, AitkenParams};
pub use history::QnHistory;
pub use iqn_ils::{IqnIls, IqnIlsParams};
pub use newton::{JacobianSource, Newton, NewtonParams};
pub use relaxation::ConstantRelaxation;

use nalgebra::DMatrix;

/// What an evaluation of the map may fail with (an FMU error, for the master).
pub type MapError = Box<dyn std::error::Error + Send + Sync>;

/// The fixed-point map of one time window (macro step).
pub trait FixedPointMap {
    /// `H(x)`: one evaluation (for the master: roll back, set inputs, step, read outputs).
    fn evaluate(&mut self, x: &[f64]) -> Result<Vec<f64>, MapError>;

    /// `∂H/∂x` at the point of the last evaluation, when the map can give it without
    /// re-evaluating (for the master: composed from fmi2GetDirectionalDerivative).
    fn directional_jacobian(&mut self) -> Option<Result<DMatrix<f64>, MapError>> {
        None
    }
}

#[derive(Debug, thiserror::Error)]
pub enum AccelerationError {
    #[error(transparent)]
    Map(MapError),
    #[error("{accelerator}: the interface Jacobian I - ∂H/∂x is singular")]
    Singular { accelerator: &'static str },
    #[error("{accelerator}: the map gives no directional Jacobian (use finite differences)")]
    NoJacobian { accelerator: &'static str },
}

/// Counters an accelerator keeps over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AccelerationStats {
    /// Jacobians built (Newton).
    pub jacobians: u64,
    /// Evaluations of the map made by the accelerator itself (finite differences).
    pub extra_evaluations: u64,
    /// History columns dropped by the filter as near-dependent (IQN-ILS).
    pub filtered_columns: u64,
    /// Newton gave up on directional Jacobians and builds them by finite differences.
    pub directional_fallback: bool,
}

/// A convergence accelerator (preCICE's `Acceleration`).
pub trait Acceleration {
    fn name(&self) -> &'static str;

    /// Sizes the accelerator for an interface of `scale.len()` values. `scale[i] > 0` is
    /// the typical magnitude of value `i`: least squares and step sizes are taken on
    /// `x / scale`, so that forces in N and accelerations in m/s² weigh alike.
    fn initialize(&mut self, scale: &[f64]);

    /// The next iterate from the last one, `x`, and its image `hx = H(x)` in the same
    /// window. May evaluate `map` again (finite-difference Jacobians).
    fn accelerate(
        &mut self,
        map: &mut dyn FixedPointMap,
        x: &[f64],
        hx: &[f64],
    ) -> Result<Vec<f64>, AccelerationError>;

    /// The window's iterations ended, converged or not (preCICE's iterationsConverged).
    fn end_window(&mut self, converged: bool);

    fn stats(&self) -> AccelerationStats {
        AccelerationStats::default()
    }
}

/// `a - b`, elementwise.
pub(crate) fn sub(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(a, b)| a - b).collect()
}

/// `Σ a_i b_i / s_i²`: the dot product of the scaled vectors `a / s` and `b / s`.
pub(crate) fn scaled_dot(a: &[f64], b: &[f64], scale: &[f64]) -> f64 {
    a.iter().zip(b).zip(scale).map(|((a, b), s)| a * b / (s * s)).sum()
}
