//! fluid.fmu's face: the variable table, the model behind the FMI layer, and the
//! fidelity drivers it runs.

pub mod ancf_fidelity;
pub mod body_axes;
pub mod mesh_defaults;
pub mod model;
pub mod surface_fidelity;
pub mod variables;
