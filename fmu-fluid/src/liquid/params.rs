//! Material and discretization parameters of the ANCF liquid, each default explained.

use super::error::LiquidError;
use super::pressure::PressureSpace;

/// What the liquid is made of and how its forces are integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiquidParams {
    /// Density ρ \[kg/m³\]. Default 1000 (water).
    pub density: f64,
    /// Dynamic viscosity μ \[Pa·s\] of σ = 2μ D_dev (thesis Eq. 2.1–2.3). Default 1e-3,
    /// water at 20 °C (the thesis's 0.001 kg/(m·s), White 2011).
    pub viscosity: f64,
    /// Bulk penalty k \[Pa\] of U = ½ k ∫ (J − 1)² dV0 (thesis Eq. 2.4, 3.9).
    ///
    /// Default 1e8 Pa. The hydrostatic compression is J − 1 = −p/k, so at the bottom of
    /// the 0.83 m truck tank (p = ρ g h = 8.1 kPa) the volume error is 8e-5, far inside
    /// the 0.1 % of the issue. The sloshing restoring force is the prestress −p ∂²J/∂e²,
    /// which does not depend on k (p is set by gravity), and the liquid's compressibility
    /// shifts gravity waves by O(g h / (k/ρ)) = 5e-5 at h = 0.5 m: k need only be large.
    /// Larger k only stiffens the acoustic modes, whose frequency √(k/ρ) π/(2h) is already
    /// about 1e3 rad/s at h = 0.5 m and must be damped by the integrator. DESIGN.md measured the
    /// first sloshing frequency unchanged over 1e8..1e10; the thesis's 1e9 is per element
    /// in its own units. Real water (2.2e9 Pa) would only cost conditioning.
    pub bulk_penalty: f64,
    /// Velocity-level penalty c \[Pa·s\] of the dissipation ½ c ∫ J̇² dV0 (thesis
    /// Eq. 2.5): a bulk viscosity acting on the volume rate only.
    ///
    /// Default 1e4 Pa·s (the thesis's value). For an acoustic mode of frequency ω the
    /// dashpot in parallel with k gives a damping ratio ζ = c ω / (2 k): 0.05 for the
    /// first compression mode of a 0.5 m deep box (ω ≈ 1e3 rad/s at k = 1e8), rising to
    /// O(1) for element-scale volumetric chatter, while isochoric sloshing (J̇ = 0) is
    /// not damped at all.
    pub volume_damping: f64,
    /// Gauss points per direction of the mass matrix. Default 4: M̄ of a straight brick
    /// is exact from 4 (s_i s_j is of degree 6 per direction); curved elements want 5–6.
    pub mass_order: usize,
    /// Gauss points per direction of the incompressibility penalty. Default 4: with
    /// 4×4×4 points the first sloshing mode is within 0.3 % (DESIGN.md, and the test
    /// `liquid_sloshing_frequency`); 3×3×3 shows spurious low modes, 2×2×2 and one
    /// point give wrong frequencies. It does not lock: the test shows it.
    pub penalty_order: usize,
    /// Gauss points per direction of the viscous stress. Default 4, the penalty's
    /// points, so both come out of one pass over the points; a lower order (the thesis
    /// reduced it) would leave more of the isochoric spurious modes undamped.
    pub viscous_order: usize,
    /// Where the penalty pressure lives ([`super::pressure`]). Default pointwise, at
    /// the penalty's points (the thesis's form). The ANCF/FFR element's gradients only
    /// turn, and the pointwise constraint locks it (the box's first sloshing mode at
    /// 30–80 × its frequency, `liquid_sloshing_frequency`).
    pub pressure: PressureSpace,
    /// With a projected pressure: a pointwise penalty of this bulk modulus \[Pa\] on
    /// the penalty's points besides (a selective penalty), which stiffens the volume
    /// changes the projection does not see. Default 0.
    pub stabilization_penalty: f64,
    /// Irrotationality penalty k_r \[Pa\] of ½ k_r ∫ |skew F|² dV0
    /// ([`super::rotation`]), a study. Default 0.
    pub rotation_penalty: f64,
    /// Node-rotation penalty k_n \[Pa\] ([`super::stabilization`]): each node's
    /// gradient rotation held to its elements'. Default 0; ANCF/FFR needs it.
    pub node_rotation_penalty: f64,
    /// Hourglass penalty k_h \[Pa\] on the node positions
    /// ([`super::stabilization`]). Default 0; ANCF/FFR needs it.
    pub hourglass_penalty: f64,
    /// With a projected pressure: a one-sided pointwise barrier of this modulus \[Pa\]
    /// on det J below [`BARRIER_DET`], π = k_b min(J − 0.5, 0). One pressure an element
    /// holds each element's volume, not each point's, and violent runs fold elements
    /// inside; the barrier is zero wherever J ≥ 0.5, so sloshing does not feel it.
    /// Default 0.
    pub barrier_penalty: f64,
}

/// The det J below which [`LiquidParams::barrier_penalty`] acts.
pub const BARRIER_DET: f64 = 0.5;

impl Default for LiquidParams {
    fn default() -> Self {
        LiquidParams {
            density: 1000.0,
            viscosity: 1e-3,
            bulk_penalty: 1e8,
            volume_damping: 1e4,
            mass_order: 4,
            penalty_order: 4,
            viscous_order: 4,
            pressure: PressureSpace::Pointwise,
            stabilization_penalty: 0.0,
            rotation_penalty: 0.0,
            node_rotation_penalty: 0.0,
            hourglass_penalty: 0.0,
            barrier_penalty: 0.0,
        }
    }
}

impl LiquidParams {
    /// Checks ranges, naming the offending field.
    pub fn validate(&self) -> Result<(), LiquidError> {
        let finite_nonneg = |x: f64| x.is_finite() && x >= 0.0;
        let checks = [
            (self.density.is_finite() && self.density > 0.0, "density must be positive"),
            (finite_nonneg(self.viscosity), "viscosity must be non-negative"),
            (finite_nonneg(self.bulk_penalty), "bulk_penalty must be non-negative"),
            (finite_nonneg(self.volume_damping), "volume_damping must be non-negative"),
            (
                finite_nonneg(self.stabilization_penalty),
                "stabilization_penalty must be non-negative",
            ),
            (finite_nonneg(self.rotation_penalty), "rotation_penalty must be non-negative"),
            (
                finite_nonneg(self.node_rotation_penalty),
                "node_rotation_penalty must be non-negative",
            ),
            (finite_nonneg(self.hourglass_penalty), "hourglass_penalty must be non-negative"),
            (finite_nonneg(self.barrier_penalty), "barrier_penalty must be non-negative"),
            (self.mass_order >= 4, "mass_order below 4 gives a singular mass matrix"),
            (self.penalty_order >= 1, "penalty_order must be at least 1"),
            (self.viscous_order >= 1, "viscous_order must be at least 1"),
        ];
        match checks.iter().find(|(ok, _)| !ok) {
            Some((_, msg)) => Err(LiquidError::InvalidParameter(format!("{msg} (got {self:?})"))),
            None => Ok(()),
        }
    }
}
