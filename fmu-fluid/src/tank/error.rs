//! What can be wrong with a tank or a fill request, reported with the offending value.

/// A tank dimension, fill or density outside its valid range.
#[derive(thiserror::Error, Debug, Clone, PartialEq)]
pub enum GeometryError {
    /// A dimension of the tank (`name`, e.g. "radius") is zero, negative or not finite.
    #[error("tank {name} must be positive and finite, got {value}")]
    InvalidDimension { name: &'static str, value: f64 },
    /// The fill (liquid depth over tank height) is outside (0, 1] or NaN.
    #[error("fill must be in (0, 1] (liquid depth over tank height), got {0}")]
    InvalidFill(f64),
    /// The liquid density \[kg/m³\] is zero, negative or not finite.
    #[error("liquid density must be positive and finite, got {0} kg/m^3")]
    InvalidDensity(f64),
    /// A quadrature rule was asked for with no points or more than the rule offers.
    #[error("quadrature points must be in 1..={max}, got {0}", max = crate::quadrature::MAX_GAUSS_POINTS)]
    QuadraturePoints(usize),
    /// Sloshing needs a free surface: a fill strictly between 0 and 1.
    #[error("sloshing modes need a free surface: fill in (0, 1), got {0}")]
    NoFreeSurface(f64),
    /// Gravity's magnitude \[m/s²\] is zero, negative or not finite.
    #[error("gravity must be positive and finite, got {0} m/s^2")]
    InvalidGravity(f64),
    /// A plane whose normal is not a unit vector or whose offset is not finite.
    #[error(
        "a plane needs a unit normal and a finite offset, got |n| = {normal_norm}, d = {offset}"
    )]
    InvalidPlane { normal_norm: f64, offset: f64 },
}
