//! fluid.fmu's face: everything that knows the FMU's variables, over the physics
//! beside it in the crate.
//!
//! - [`variables`]: the variable table, the one source of modelDescription.xml.
//! - [`config`]: what the parameters fix ([`config::FluidConfig`]), read by the
//!   table's names from any source of values.
//! - [`model`]: [`model::FluidModel`], the model behind the FMI layer: the inputs and
//!   outputs by value reference, the fidelity chosen by the configuration.
//! - [`body_axes`]: the body-axes input convention (`input.axes = body`).
//! - [`surface_fidelity`]: the quasi-static and pendulum liquids driven from the
//!   inputs; [`ancf_fidelity`]: the continuum liquid's setup, run, output derivatives
//!   and saved state; [`mesh_defaults`]: its default mesh for each tank.
//! - [`instantaneous_mass`]: the optional impulsive-mass port's outputs (`impulse.*`).

pub mod ancf_fidelity;
pub mod body_axes;
pub mod config;
pub(crate) mod instantaneous_mass;
pub mod mesh_defaults;
pub mod model;
pub mod surface_fidelity;
pub mod variables;
