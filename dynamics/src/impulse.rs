//! The optional impulsive-mass port of the tank contract (docs/coupling.md, "The
//! impulsive-mass port"): the liquid's wrench split into what responds at once to the
//! tank's accelerations and the rest,
//!
//! ```text
//!     W = W₀ − B M Bᵀ (a, α),     B = diag(A, A)  (tank axes to world),
//! ```
//!
//! with M the liquid's instantaneous (impulsive) mass, 6 × 6 about the tank origin in
//! tank axes (−∂W/∂(a, α) with the liquid's own state held), and W₀ the wrench it would
//! exert at the same state and zero tank acceleration (world frame, about the tank
//! origin). `fluid.fmu` outputs `impulse.f[1..3]`, `impulse.t[1..3]` (W₀) and
//! `impulse.mass[1..36]` (M, row-major: rows f₁..t₃, columns a₁..α₃); a vehicle that
//! takes them carries M on its tank body, so its own Newton solves the loop that a
//! co-simulation would otherwise iterate on.

use nalgebra::{Matrix3, Matrix6, RealField, Vector6};

use crate::port::{Wrench, WrenchPort};

/// Entries of the mass matrix, 6 × 6 row-major.
pub const MASS_ENTRIES: usize = 36;

/// The port's group prefix.
pub const PREFIX: &str = "impulse";

/// Name of entry `k` (0-based, row-major) of the mass matrix: `impulse.mass[k + 1]`.
pub fn mass_name(k: usize) -> String {
    format!("{PREFIX}.mass[{}]", k + 1)
}

/// Unit of entry (row, column): force over acceleration kg, force over angular
/// acceleration and torque over acceleration kg·m, torque over angular acceleration kg·m².
pub fn mass_unit(k: usize) -> &'static str {
    match (k / 6 >= 3, k % 6 >= 3) {
        (false, false) => "kg",
        (true, true) => "kg.m2",
        _ => "kg.m",
    }
}

/// What entry `k` is, for the variable's description.
pub fn mass_description(k: usize) -> String {
    let rows = ["f1", "f2", "f3", "t1", "t2", "t3"];
    let cols = ["a1", "a2", "a3", "dw1", "dw2", "dw3"];
    format!(
        "Impulsive mass of the liquid, -d{}/d{} (tank axes, about the tank origin; row-major 6 x 6)",
        rows[k / 6],
        cols[k % 6]
    )
}

/// Value references of the port: W₀ and the 36 entries of M.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImpulsePort {
    pub rest: WrenchPort,
    pub mass: [u32; MASS_ENTRIES],
}

impl ImpulsePort {
    /// The port's value references by name (`vr`), or the first name it lacks.
    pub fn resolve<E>(vr: impl Fn(&str) -> Result<u32, E>) -> Result<ImpulsePort, E> {
        let rest = WrenchPort::resolve(PREFIX, &vr)?;
        let mut mass = [0; MASS_ENTRIES];
        for (k, m) in mass.iter_mut().enumerate() {
            *m = vr(&mass_name(k))?;
        }
        Ok(ImpulsePort { rest, mass })
    }

    /// (W₀, M) from the values `value` gives by value reference.
    pub fn read(&self, value: impl Fn(u32) -> f64) -> (Wrench, Matrix6<f64>) {
        (self.rest.read(&value), Matrix6::from_row_iterator(self.mass.map(&value)))
    }

    /// Writes W₀ and M into the Real values `real` (indexed by value reference).
    pub fn write(&self, rest: &Wrench, mass: &Matrix6<f64>, real: &mut [f64]) {
        self.rest.write(rest, real);
        for (k, &vr) in self.mass.iter().enumerate() {
            real[vr as usize] = mass[(k / 6, k % 6)];
        }
    }
}

/// B M Bᵀ: the tank-axes mass `m` in the world, `a` the tank's rotation (tank to world).
pub fn to_world<T: RealField + Copy>(m: &Matrix6<T>, a: &Matrix3<T>) -> Matrix6<T> {
    let mut b = Matrix6::zeros();
    b.fixed_view_mut::<3, 3>(0, 0).copy_from(a);
    b.fixed_view_mut::<3, 3>(3, 3).copy_from(a);
    b * m * b.transpose()
}

/// W₀ = W + B M Bᵀ (a, α): the wrench less its instantaneous part (world frame).
pub fn rest_wrench<T: RealField + Copy>(
    w: &Wrench<T>,
    m_world: &Matrix6<T>,
    accelerations: &Vector6<T>,
) -> Wrench<T> {
    let i = m_world * accelerations;
    Wrench { force: w.force + i.fixed_rows::<3>(0), torque: w.torque + i.fixed_rows::<3>(3) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_follow_the_blocks() {
        assert_eq!(
            [mass_unit(0), mass_unit(5), mass_unit(18), mass_unit(35)],
            ["kg", "kg.m", "kg.m", "kg.m2"]
        );
        assert_eq!(mass_name(35), "impulse.mass[36]");
    }
}
