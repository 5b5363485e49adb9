//! What can go wrong building, restoring, advancing or observing the ANCF liquid: the
//! stage it was at, with the liquid's or the integrator's typed error as the source
//! (an inverted element's element, point and det J stay fields down the chain).

use crate::liquid::LiquidError;

/// Errors of [`super::AncfLiquid`].
#[derive(thiserror::Error, Debug, Clone, PartialEq)]
pub enum AncfLiquidError {
    /// A setup parameter out of range (its name and value in the text).
    #[error("{0}")]
    Setup(String),
    /// The liquid body (mesh, contact, FFR basis) could not be built.
    #[error("ancf liquid")]
    Body(#[source] LiquidError),
    /// The static equilibrium it starts from was not found (`stage`: which settle).
    #[error("ancf: {stage} failed")]
    Settle {
        stage: &'static str,
        #[source]
        cause: LiquidError,
    },
    /// The modal reduction could not be built.
    #[error("ancf modes")]
    Modes(#[source] LiquidError),
    /// The integrator could not be built or started (`stage`: which).
    #[error("ancf: {stage} failed")]
    Start {
        stage: &'static str,
        #[source]
        cause: dynamics::Error,
    },
    /// The integrator failed on a sub-step.
    #[error("ancf")]
    Step(#[source] dynamics::Error),
    /// The accelerations that balance a load could not be solved for (the output
    /// derivatives).
    #[error("ancf derivatives")]
    Derivatives(#[source] dynamics::Error),
    /// The communication step needs `substeps` sub-steps of `step`, more than `budget`.
    #[error("ancf: the step of {h} s needs {substeps} sub-steps of {step} s (solver.step), more than the budget of {budget} (solver.max_substeps): take smaller communication steps")]
    OverBudget { h: f64, substeps: usize, step: f64, budget: u64 },
    /// A saved state that does not fit the setup.
    #[error("ancf state: {0}")]
    State(String),
    /// An output could not be evaluated at the current state (`what`: which).
    #[error("ancf {what}")]
    Output {
        what: &'static str,
        #[source]
        cause: LiquidError,
    },
}

impl AncfLiquidError {
    /// Whether a smaller communication step may pass (fmi2Discard): Newton failed at
    /// the smallest sub-step, or the step's budget ran out.
    pub fn is_discard(&self) -> bool {
        use dynamics::Error::{BudgetExceeded, NewtonFailure};
        match self {
            AncfLiquidError::OverBudget { .. } => true,
            AncfLiquidError::Step(e) => matches!(e, NewtonFailure { .. } | BudgetExceeded { .. }),
            _ => false,
        }
    }
}

/// The chain of causes as text, for callers whose errors are text (the analyses and
/// examples).
impl From<AncfLiquidError> for String {
    fn from(e: AncfLiquidError) -> String {
        dynamics::chain(&e)
    }
}
