//! Linear potential-flow sloshing of a rectangular tank shaken sideways: the analytic
//! reference of the forced sloshing box (the test `liquid_forced_box`, the box study
//! `examples/sloshing_box.rs`).
//!
//! The tank, L long and filled to h, moves along x as X(t) = A sin(ω t) from rest.
//! In the tank frame the liquid feels −Ẍ, so with s = x + L/2 ∈ [0, L] the linearized
//! free-surface conditions at z = 0 are η_t = φ_z and φ_t + g η + Ẍ (s − L/2) = 0.
//! The sloshing modes φ_n = cos(k_n s) cosh(k_n (z + h)) / cosh(k_n h), k_n = nπ/L,
//! ω_n² = g k_n tanh(k_n h), and s − L/2 = Σ c_n cos(k_n s) with c_n = −4L/(nπ)² for
//! odd n (zero for even n: the forcing is antisymmetric) give for φ = Σ α_n φ_n
//!
//! ```text
//!   α_n'' + ω_n² α_n = −c_n X⃛ = c_n A ω³ cos(ω t),   α_n(0) = α_n'(0) = 0
//!   α_n = P_n (cos ω t − cos ω_n t),   P_n = c_n A ω³ / (ω_n² − ω²)
//! ```
//!
//! The wall elevation at s = 0 is η = −(Σ α_n' − Ẍ L/2) / g, and the momentum of the
//! liquid relative to the tank, ρ ∫ ∇φ dV, gives the centre of mass's shift
//! x_c = −(2 / (L h)) Σ tanh(k_n h)/k_n ∫₀ᵗ α_n. Viscosity is left out (water's
//! damps these modes by about 1e-3 over the runs compared), and so is every term of
//! second order in η/L.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::motion::STANDARD_GRAVITY;
use super::TankMotion;

/// Odd modes [`ForcedBox::new`] sums: the wall elevation's terms fall as 1/n³, so 200
/// leave about 1e-7 of it.
const MODES: usize = 200;

/// The shaken tank, its liquid and the series' length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForcedBox {
    /// Tank length along the forcing \[m\].
    pub length: f64,
    /// Liquid depth at rest \[m\].
    pub depth: f64,
    /// Displacement amplitude A \[m\].
    pub amplitude: f64,
    /// Forcing frequency ω \[rad/s\].
    pub omega: f64,
    /// Gravity \[m/s²\].
    pub gravity: f64,
    /// Odd modes summed (the wall elevation's terms fall as 1/n³).
    pub modes: usize,
}

impl ForcedBox {
    /// A tank `length` long filled to `depth` \[m\], shaken as A sin(ω t), under
    /// standard gravity, with 200 modes.
    pub fn new(length: f64, depth: f64, amplitude: f64, omega: f64) -> ForcedBox {
        let gravity = STANDARD_GRAVITY;
        ForcedBox { length, depth, amplitude, omega, gravity, modes: MODES }
    }

    /// The tank's motion at t as the liquid sees it: Ẍ along x, level, at rest.
    pub fn tank_motion(&self, t: f64) -> TankMotion {
        TankMotion { a: Vector3::new(self.acceleration(t), 0.0, 0.0), ..TankMotion::at_rest() }
    }

    /// Wave number k_n and frequency ω_n of mode n.
    pub fn mode(&self, n: usize) -> (f64, f64) {
        let k = n as f64 * PI / self.length;
        (k, (self.gravity * k * (k * self.depth).tanh()).sqrt())
    }

    /// The tank's acceleration Ẍ at t.
    pub fn acceleration(&self, t: f64) -> f64 {
        -self.amplitude * self.omega.powi(2) * (self.omega * t).sin()
    }

    /// Odd modes n with k_n, ω_n and P_n.
    fn terms(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        let w = self.omega;
        (0..self.modes).map(move |i| {
            let n = 2 * i + 1;
            let (k, wn) = self.mode(n);
            let c = -4.0 * self.length / (n as f64 * PI).powi(2);
            (k, wn, c * self.amplitude * w.powi(3) / (wn * wn - w * w))
        })
    }

    /// Free-surface elevation at the wall x = −L/2 \[m\].
    pub fn wall_elevation(&self, t: f64) -> f64 {
        let w = self.omega;
        let rate: f64 =
            self.terms().map(|(_, wn, p)| p * (wn * (wn * t).sin() - w * (w * t).sin())).sum();
        -(rate - self.acceleration(t) * 0.5 * self.length) / self.gravity
    }

    /// Shift of the liquid's centre of mass along x from rest \[m\].
    pub fn centre_of_mass_shift(&self, t: f64) -> f64 {
        let w = self.omega;
        let sum: f64 = self
            .terms()
            .map(|(k, wn, p)| {
                let integral = p * ((w * t).sin() / w - (wn * t).sin() / wn);
                (k * self.depth).tanh() / k * integral
            })
            .sum();
        -2.0 * sum / (self.length * self.depth)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shaken(omega: f64) -> ForcedBox {
        ForcedBox::new(1.0, 1.0, 0.01, omega)
    }

    /// Forced far below the first mode, the surface follows the quasi-static tilt:
    /// the wall at x = −L/2 rises by Ẍ L / (2 g), and the centre of mass moves by
    /// the tilted-surface wedge, −Ẍ L² / (12 g h), up to the free oscillation the
    /// start from rest leaves, of relative size ω/ω_1.
    #[test]
    fn slow_forcing_tilts_the_surface_quasi_statically() {
        let b = shaken(0.05);
        let t = 0.5 * PI / b.omega; // Ẍ at its most negative
        let a = b.acceleration(t);
        let tilt = a * b.length / (2.0 * b.gravity);
        let ratio = b.omega / b.mode(1).1;
        assert!((b.wall_elevation(t) / tilt - 1.0).abs() < ratio, "{}", b.wall_elevation(t));
        let wedge = -a * b.length.powi(2) / (12.0 * b.gravity * b.depth);
        let shift = b.centre_of_mass_shift(t);
        assert!((shift / wedge - 1.0).abs() < ratio, "{shift} vs {wedge}");
    }

    /// Starting from rest: level, and not moving.
    #[test]
    fn starts_level_at_rest() {
        let b = shaken(8.0);
        assert!(b.wall_elevation(0.0).abs() < 1e-15);
        assert!(b.centre_of_mass_shift(0.0).abs() < 1e-15);
        let dt = 1e-4;
        assert!(b.wall_elevation(dt).abs() < 1e-6);
    }
}
