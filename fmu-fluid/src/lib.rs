//! The tank-fluid body: the liquid cargo of a tank, seen from the tank frame.
//!
//! - [`tank`]: tank shapes and the exact mass properties of the liquid at a fill level.
//! - [`rigid`]: the rigid fidelity, the liquid frozen in the tank.
//! - [`quasi_static`]: the liquid whose free surface stays normal to the effective
//!   gravity; [`pendulum`]: that surface reached through the first sloshing modes.
//! - [`variables`]: the variable table of fluid.fmu (ports of DESIGN.md).
//! - [`model`]: the model behind the FMI layer; with the `export` feature the crate's
//!   cdylib is fluid.fmu's binary.

pub mod analysis;
pub mod ancf;
pub mod ancf_fidelity;
pub mod body_axes;
mod instantaneous_mass;
pub mod liquid;
pub mod mesh_defaults;
pub mod model;
pub mod pendulum;
pub mod quadrature;
pub mod quasi_static;
pub mod rigid;
pub mod surface_fidelity;
pub mod tank;
pub mod variables;

pub use model::FluidModel;
