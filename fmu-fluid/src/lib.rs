//! The tank-fluid body: the liquid cargo of a tank, seen from the tank frame.
//!
//! Two halves, split at the FMI seam.
//!
//! The physics, which knows nothing of FMI:
//! - [`tank`]: tank shapes, the exact mass properties of the liquid at a fill level and
//!   its potential-flow sloshing modes.
//! - [`rigid`]: the liquid frozen in the tank and its closed-form wrench.
//! - [`quasi_static`]: the liquid whose free surface stays normal to the effective
//!   gravity; [`pendulum`]: that surface reached through the first sloshing modes.
//! - [`liquid`]: the continuum liquid of ANCF bricks (ANCF or ANCF/FFR coordinates,
//!   penalty contact with the tank, the modal reduction); [`ancf`]: its elements;
//!   [`quadrature`]: the Gauss–Legendre rules both use.
//! - [`analysis`]: what the studies and tests measure on the liquid's outputs.
//!
//! [`fmu`], fluid.fmu's face: the variable table ([`variables`]), the parameters read
//! into a [`fmu::config::FluidConfig`], the model behind the FMI layer ([`model`],
//! [`FluidModel`]; with the `export` feature the crate's cdylib is fluid.fmu's binary),
//! the input conventions ([`body_axes`]) and the drivers that advance each fidelity
//! between communication points ([`surface_fidelity`], [`ancf_fidelity`], with the
//! default meshes of [`mesh_defaults`]). They are re-exported here under their own
//! names. The master's monolithic mode builds a `FluidConfig` from the scene and runs
//! the [`ancf_fidelity::AncfLiquid`] without the FMU's model.

pub mod analysis;
pub mod ancf;
pub mod fmu;
pub mod liquid;
pub mod pendulum;
pub mod quadrature;
pub mod quasi_static;
pub mod rigid;
pub mod tank;

pub use fmu::{ancf_fidelity, body_axes, mesh_defaults, model, surface_fidelity, variables};

pub use model::FluidModel;
