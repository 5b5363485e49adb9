//! Tank geometry and the exact mass properties of the liquid frozen at a fill level
//! (the "rigid fluid" of thesis Table 2.1), under a tilted plane, and its linear potential-flow sloshing modes.

mod error;
mod level;
#[cfg(test)]
mod level_tests;
mod mass_properties;
mod shape;
mod slice;
mod sloshing;
#[cfg(test)]
mod sloshing_tests;
#[cfg(test)]
mod tests;

pub use error::GeometryError;
pub use level::{FreeSurface, LiquidBelow, Plane};
pub use mass_properties::{MassProperties, DEFAULT_QUADRATURE_POINTS};
pub use shape::{TankShape, US_GALLON};
pub use sloshing::{RitzOrder, SloshAxis, SloshingMode};
