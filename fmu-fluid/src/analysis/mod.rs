//! What the studies and tests measure on the liquid's outputs.
//!
//! - [`fit_damped`]: the frequency and damping of a decaying oscillation in a record.
//! - [`Release`]: the free-sloshing experiment: the tank held at a steady acceleration,
//!   released, and left at rest; its [`ReleaseRecord`] tells the first mode's frequency
//!   and damping, and whether the liquid levels.

mod fit;
mod release;

pub use fit::{crossing_frequency, fit_damped, DampedFit};
pub use release::{Leveling, Release, ReleaseRecord, Sample};
