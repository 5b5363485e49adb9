//! Parameters of the fluid–tank penalty contact, each default explained.

use crate::liquid::error::LiquidError;

/// The penalty contact law (per unit reference area of the liquid's boundary, see
/// [`super::ContactLaw`]) and where it is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactParams {
    /// Penalty stiffness K \[Pa/m^1.5\] of the normal traction K δ^1.5 (thesis Sec. 3.3.1,
    /// 4.4.2; the thesis gives no value for it).
    ///
    /// Default 1e9. A hydrostatic pressure p is carried at δ = (p/K)^(2/3): 0.29 mm under
    /// 0.5 m of water (4.9 kPa), 0.40 mm at the bottom of the half-full truck tank
    /// (8.1 kPa), 0.64 mm when it is full (16 kPa), small against metre-sized tanks. The
    /// contact stiffness there, ∂p/∂δ = 1.5 K √δ ≈ 2.6e7 Pa/m, stays below the bulk
    /// penalty's k/h = 2e8 Pa/m of a 0.5 m column, so the contact is not what conditions
    /// the Newton matrix.
    pub stiffness: f64,
    /// Penalty damping C \[Pa·s/m²\] of the normal traction C δ δ̇ (thesis Sec. 3.3.1: the
    /// factor |δ| makes it vanish without penetration).
    ///
    /// Default 3e8. A column of depth h on the floor is a mass ρh per area on the contact
    /// spring 1.5 K √δ; its damping ratio is ζ = C δ / (2 √(1.5 K √δ ρ h)). At h = 0.5 m
    /// (δ = 0.29 mm, stiffness 2.6e7 Pa/m, ρh = 500 kg/m²) that is ζ ≈ 0.4: the contact
    /// oscillation (≈ 230 rad/s) is damped within a few periods without sticking the
    /// liquid to the wall (the traction is clamped at zero, no adhesion).
    pub damping: f64,
    /// Coulomb friction coefficient μ \[1\]. Default 0.5, the thesis's value (Sec. 3.3.1),
    /// chosen there to approximate no-slip; 0 gives frictionless walls like the fixed
    /// coordinates of [`crate::liquid::Dofs::walls`].
    pub friction: f64,
    /// Slip velocity ε \[m/s\] of the smoothed Coulomb law μ F_n v_t / √(|v_t|² + ε²).
    ///
    /// Default 0.01 m/s. The thesis smooths with sin(π v_t / (2 v_s)) up to v_s without
    /// giving v_s; the square-root form is smooth everywhere (including the direction at
    /// v_t = 0), so the tangent is exact. Sloshing slips at 0.1–1 m/s, where the law is
    /// within 0.5 % of Coulomb (1 − v/√(v² + ε²) = 0.5 % at v = 0.1 m/s), while the
    /// viscous slope μ F_n / ε stays moderate for the implicit integrator.
    pub slip_velocity: f64,
    /// Gauss points per direction on each boundary face. Default 4 (16 points a face).
    ///
    /// The normal displacement of a face depends on 12 coordinates (the normal
    /// components of its 4 node positions and 8 tangential slopes; the normal slope's
    /// functions vanish on the face), so fewer than 12 points leave face modes that no
    /// point sees (a single face with 3×3 points has three), and the liquid, having no
    /// shear stiffness, resists them at most through the volume they change. Measured: the hydrostatic settle of
    /// the contact-held box (test `liquid_contact`) diverged with 3×3 points and
    /// converges in nine Newton steps with 4×4, which also integrate the face's cubic
    /// fields exactly (degree 7 per direction).
    pub face_order: usize,
    /// Measure each point's penetration beyond its depth outside the tank in the
    /// reference configuration (see [`crate::liquid::Contact::new`]). For meshes built to
    /// conform to the tank ([`crate::liquid::TankMesh`]), whose cubic faces can only
    /// approximate a curved wall. Default false: penetration from the exact wall, so that
    /// a block set into the walls on purpose is pushed back.
    pub reference_gaps: bool,
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams {
            stiffness: 1e9,
            damping: 3e8,
            friction: 0.5,
            slip_velocity: 0.01,
            face_order: 4,
            reference_gaps: false,
        }
    }
}

impl ContactParams {
    /// Checks ranges, naming the offending field.
    pub fn validate(&self) -> Result<(), LiquidError> {
        let finite_nonneg = |x: f64| x.is_finite() && x >= 0.0;
        let checks = [
            (finite_nonneg(self.stiffness), "contact stiffness must be non-negative"),
            (finite_nonneg(self.damping), "contact damping must be non-negative"),
            (finite_nonneg(self.friction), "friction coefficient must be non-negative"),
            (
                self.slip_velocity.is_finite() && self.slip_velocity > 0.0,
                "slip_velocity must be positive",
            ),
            (self.face_order >= 1, "face_order must be at least 1"),
        ];
        match checks.iter().find(|(ok, _)| !ok) {
            Some((_, msg)) => Err(LiquidError::InvalidParameter(format!("{msg} (got {self:?})"))),
            None => Ok(()),
        }
    }
}
