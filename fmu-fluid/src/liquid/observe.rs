//! What one can observe of the liquid at a state: volume and its error, the smallest
//! det J, the centre of mass in the tank frame, the kinetic and potential energy
//! relative to the tank.

use nalgebra::Vector3;

use super::body::LiquidBody;
use super::error::LiquidError;
use crate::ancf::ElementCoordinates;

/// Observables at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// v = Σ det J dV0 at the penalty points \[m³\].
    pub volume: f64,
    /// V0 \[m³\].
    pub reference_volume: f64,
    /// v / V0 − 1 \[1\]; about −p̄/k in hydrostatic compression.
    pub volume_error: f64,
    /// The smallest det J over the penalty points of all elements \[1\].
    pub min_det: f64,
    /// Centre of mass (Σ_I m̂_I e_I)/m \[m\], tank frame.
    pub centre_of_mass: Vector3<f64>,
    /// ½ ėᵀ M ė \[J\], relative to the tank frame.
    pub kinetic_energy: f64,
}

impl LiquidBody {
    /// The observables at free coordinates `q` and velocities `v`.
    pub fn observe(&self, q: &[f64], v: &[f64]) -> Result<Observation, LiquidError> {
        let n = self.free_count();
        if q.len() != n || v.len() != n {
            return Err(LiquidError::Length {
                what: "q or v",
                got: q.len().min(v.len()),
                expected: n,
            });
        }
        let e = self.global_coordinates(q);
        let e_dot = self.global_velocities(v);
        let (volume, reference_volume, min_det) = self.volume_and_min_det(&e);
        Ok(Observation {
            volume,
            reference_volume,
            volume_error: volume / reference_volume - 1.0,
            min_det,
            centre_of_mass: self.centre_of_mass(&e),
            kinetic_energy: self.kinetic_energy(&e_dot),
        })
    }

    fn volume_and_min_det(&self, e: &[f64]) -> (f64, f64, f64) {
        let mesh = self.mesh();
        let quads = self.penalty_quadratures();
        let mut el_e = ElementCoordinates::zeros();
        let (mut v, mut v0, mut min_det) = (0.0, 0.0, f64::INFINITY);
        for el in 0..mesh.element_count() {
            mesh.gather(el, e, &mut el_e);
            let quad = &quads[mesh.class_of(el)];
            let (volume, det) = quad.volume_and_min_det(&el_e);
            v += volume;
            v0 += quad.reference_volume();
            min_det = min_det.min(det);
        }
        (v, v0, min_det)
    }

    fn centre_of_mass(&self, e: &[f64]) -> Vector3<f64> {
        let m_hat = self.mass().vector();
        let first: Vector3<f64> = m_hat
            .iter()
            .enumerate()
            .map(|(i, m)| Vector3::from_column_slice(&e[3 * i..3 * i + 3]) * *m)
            .sum();
        first / self.mass().total()
    }

    /// The potential energy V = −m b·c + U \[J\] at free coordinates `q`: the load
    /// m̂ ⊗ b of gravity and the tank's acceleration (b = Aᵀ(g − a), as a uniform field)
    /// at the centre of mass c, and the strain energy U of the penalties and the contact
    /// springs. With the tank at rest the other forces only dissipate, so T + V never
    /// grows. A pass over the elements, as a residual costs: kept out of
    /// [`LiquidBody::observe`], which every communication point calls.
    pub fn potential_energy(&self, q: &[f64]) -> f64 {
        let e = self.global_coordinates(q);
        let load = self.frame_loads().specific_force;
        -self.mass().total() * load.dot(&self.centre_of_mass(&e)) + self.strain_energy(&e)
    }

    fn kinetic_energy(&self, e_dot: &[f64]) -> f64 {
        let mut m_v = vec![0.0; e_dot.len()];
        self.mass().scalar().apply_kron_identity(e_dot, &mut m_v);
        0.5 * e_dot.iter().zip(&m_v).map(|(a, b)| a * b).sum::<f64>()
    }
}
