//! The ANCF liquid (fidelities ancf and ancf-ffr, full or modal, driven by
//! [`crate::ancf_fidelity`]): a total-Lagrangian continuum of 8-node ANCF bricks in the
//! tank frame (thesis Ch. 2–3; DESIGN.md physics notes).
//!
//! - [`Mesh`], [`BoxMesh`]: shared-node meshes (12 coordinates a node) and the
//!   structured box of the sloshing box.
//! - [`GlobalMass`]: the constant M = M_s ⊗ I3 and m̂.
//! - [`internal`]: viscous stress and incompressibility penalty of an element, and
//!   [`internal_tangent`] their analytic tangent.
//! - [`frame_loads`]: the exact inertial loads the tank's motion ([`TankMotion`], the
//!   port's) causes.
//! - [`Dofs`], [`Wall`]: frictionless flat walls as fixed coordinates.
//! - [`FfrBasis`]: the ANCF/FFR coordinates (nodal displacements and infinitesimal
//!   rotations, thesis Ch. 4), a constant map into the ANCF ones (fidelity ancf-ffr).
//! - [`contact`]: fluid–tank penalty contact with friction at boundary-face points
//!   (cylinder, ellipsoidal ends, box), with its exact tangent ([`Contact`]).
//! - [`LiquidBody`]: all of it as a [`dynamics::System`] over the free coordinates,
//!   with the wall reaction as the wrench on the tank ([`wrench`]).
//! - [`ModalLiquid`]: the body reduced to its lowest modes about a static state.
//! - [`settle`], [`settle_ramped`]: static equilibrium (hydrostatic, or under a
//!   steady acceleration reached by load steps).
//! - [`observe`]: volume, smallest det J, centre of mass, kinetic energy.
//! - [`reaction`]: the wrench from the liquid's momentum balance and its mass
//!   coupling with the tank, for a monolithic solve with the vehicle.
//! - [`rotation`]: an irrotationality penalty on skew F, a study (off by default).
//! - [`stabilization`]: the node-rotation and hourglass penalties that hold the
//!   one-pressure-an-element ANCF/FFR liquid statically stable.
//! - [`potential`]: linear potential-flow sloshing of a shaken rectangular tank, the
//!   analytic reference of the forced box.
//! - [`TankMesh`]: curved meshes of the liquid in a partly filled cylinder or
//!   ellipsoidal-headed tank (the thesis truck and rail-car meshes).

mod assembly;
mod body;
pub mod contact;
mod error;
pub mod ffr;
pub mod internal;
pub mod internal_tangent;
mod mass;
mod mesh;
pub mod modal;
mod motion;
pub mod observe;
mod params;
pub mod potential;
pub mod pressure;
pub mod reaction;
pub mod rotation;
pub mod stabilization;
mod statics;
mod system;
mod tank_mesh;
mod walls;
pub mod wrench;

pub use assembly::{BlockSink, Triplets};
pub use body::LiquidBody;
pub use contact::{stokes_layer_shear, Contact, ContactLaw, ContactParams, ContactSummary};
pub use dynamics::port::TankMotion;
pub use error::LiquidError;
pub use ffr::{FfrBasis, WallConditions};
pub use mass::{GlobalMass, ScalarSparse};
pub use mesh::{BoxMesh, Mesh, NODE_DOFS};
pub use modal::{ModalBasis, ModalLiquid};
pub use motion::{frame_loads, standard_gravity, to_world, FrameLoads, STANDARD_GRAVITY};
pub use observe::Observation;
pub use params::{LiquidParams, BARRIER_DET};
pub use pressure::PressureSpace;
pub use statics::{
    settle, settle_ramped, settle_with_shifts, SettleParams, SettleReport, INITIAL_SHIFT,
};
pub use system::LiquidSystem;
pub use tank_mesh::{
    reference_quality, ReferenceQuality, Surface, TankFace, TankMesh, CHECK_ORDER,
};
pub use walls::{Dofs, Wall, FIXED, WALL_TOLERANCE};
pub use wrench::{LiquidWrench, Wrench};
