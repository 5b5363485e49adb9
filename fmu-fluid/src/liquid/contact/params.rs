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
    /// Coulomb friction coefficient μ \[1\]. Default 0: water slides along steel, and
    /// what resists the slip is the viscous layer of [`ContactParams::wall_shear`].
    /// 0.5 reproduces the thesis (Sec. 3.3.1: chosen there to approximate no-slip); it
    /// holds a tilted surface at rest and stops sloshing in two swings (issue 19).
    pub friction: f64,
    /// Shear coefficient c \[Pa·s/m\] of the wall's viscous boundary layer, the
    /// traction −c v_t of a tangential slip v_t ([`super::stokes_layer_shear`] gives a
    /// Stokes layer's). Default 0: the walls alone, frictionless; fluid.fmu sets the
    /// Stokes layer's of the liquid and tank.
    pub wall_shear: f64,
    /// Band b \[m\] inside the wall over which the viscous layer's shear fades out
    /// (module doc of [`super::ContactLaw`]). Default 1 mm: beyond the cubic faces'
    /// misfit to the truck's wall at rest (0.16 mm at fill 0.8 on 6 × 4 × 2, 40 µm half
    /// full) and well short of the free surface's nearest points (10 mm at fill 0.1,
    /// 29 mm half full), so the wetted wall feels the whole shear and the free surface
    /// none. The rail car's coarse 4 × 4 × 2 heads leave points up to 8.5 mm inside the
    /// wall at rest; those feel no shear (and no pressure).
    pub wall_band: f64,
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
            friction: 0.0,
            wall_shear: 0.0,
            wall_band: 1e-3,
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
            (finite_nonneg(self.wall_shear), "wall shear must be non-negative"),
            (self.wall_band.is_finite() && self.wall_band > 0.0, "wall band must be positive"),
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

/// The shear coefficient c = ρ √(ν ω / 2) = √(ρ μ ω / 2) \[Pa·s/m\] of a Stokes layer
/// of a liquid of `density` ρ \[kg/m³\] and dynamic `viscosity` μ \[Pa·s\] oscillating
/// at `omega` \[rad/s\].
///
/// Under an outer slip U cos ωt the layer's wall shear is ρ √(νω) U cos(ωt + π/4)
/// (Stokes's second problem; Landau & Lifshitz, *Fluid Mechanics* §24); its part in
/// phase with the slip, ρ √(νω/2) U, does all the work, ½ ρ √(νω/2) U² per unit area
/// on average. A linear shear c v_t with this c dissipates the same at ω. (The part in
/// quadrature is a small added mass, ρ √(ν/2ω) per area: 0.35 mm of water at 4 rad/s,
/// left out.) Water at 4 rad/s: c = 1.41 Pa·s/m.
pub fn stokes_layer_shear(density: f64, viscosity: f64, omega: f64) -> f64 {
    (0.5 * density * viscosity * omega).sqrt()
}
