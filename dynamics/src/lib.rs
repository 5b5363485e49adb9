//! Time integration shared by every tankslosh model.
//!
//! Implicit generalized-alpha (Chung & Hulbert 1993; Arnold & Brüls 2007 for
//! constraints, index 3 with the scaling of Bottasso et al. 2008) of
//! M(q) v̇ + C_qᵀλ = Q(t, q, v), C(q, t) = 0: Newton on the increment with a sparse LU
//! (or the LDLᵀ of the matrix's symmetric part, [`LinearSolver`]; faer) analysed once
//! and refactored only when the contraction rate degrades, its kept-matrix iterations
//! optionally Anderson-accelerated, and step rejection with halving inside a
//! communication step. Models implement
//! [`System`]; two systems joined at a port are again one ([`Coupled`]). The tank
//! port's motion and wrench, shared by the models and the master, are in [`port`].

mod alpha;
mod anderson;
mod check;
mod coupled;
mod error;
mod fd;
pub mod impulse;
mod init;
mod integrator;
mod linear;
pub mod multibody;
mod newton;
mod params;
pub mod port;
mod state;
mod system;
mod tangent;

pub use alpha::AlphaCoefficients;
pub use check::{check_tangent, check_tangent_at, TangentError, TangentReport};
pub use coupled::{Coupled, Link};
pub use error::{chain, find_in_chain, Error, Failure, Report, Stats};
pub use fd::FiniteDiff;
pub use init::InitReport;
pub use integrator::{Budget, GeneralizedAlpha, StepMatrix};
pub use linear::{FactorizationFailure, LinearSolver, WeightedMatrix};
pub use params::{Landing, NewtonParams, Params};
pub use state::State;
pub use system::{Block, Blocks, ModelError, Point, System};
pub use tangent::{Pattern, PatternMiss, Tangent};
