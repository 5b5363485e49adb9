//! The liquid's load on the tank body through both ports of the contract: the wrench
//! (`wrench.*`) and, optional, the impulsive-mass port (`impulse.*`, [`dynamics::impulse`]):
//! W₀ added to the wrench and the impulsive mass M carried on the tank body, so that the
//! truck's Newton puts −B M Bᵀ (a, α) on it implicitly. With `impulse.*` at its start
//! values (zero) the load is the wrench alone, bit for bit.

use fmi2::slave::{InputDerivatives, ModelError, Values};
use nalgebra::Matrix6;

use dynamics::port::Wrench;

use super::ports::{invalid, ports};

/// What the liquid puts on the tank body during a sub-step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct TankLoad {
    /// `wrench.*` + `impulse.f`, `impulse.t` (world frame, about the tank origin).
    pub(super) wrench: Wrench,
    /// `impulse.mass` (tank axes), `None` when every entry is zero.
    pub(super) mass: Option<Matrix6<f64>>,
}

impl TankLoad {
    /// The inputs at τ into the current step (their polynomial).
    pub(super) fn at(values: &Values, inputs: &InputDerivatives, tau: f64) -> TankLoad {
        let p = ports();
        let value = |vr: u32| inputs.value_at(values, vr as usize, tau);
        let (rest, mass) = p.impulse.read(value);
        let wrench = p.wrench.read(value);
        let carried = mass.iter().any(|&m| m != 0.0);
        TankLoad {
            // Without the port W₀ is zero and the wrench keeps its bits.
            wrench: if carried || rest != Wrench::default() { wrench + rest } else { wrench },
            mass: carried.then_some(mass),
        }
    }

    /// The inputs at the communication point.
    pub(super) fn now(values: &Values) -> TankLoad {
        TankLoad::at(values, &InputDerivatives::zero(values.real.len()), 0.0)
    }
}

/// A vehicle that does not carry an impulsive mass refuses one.
pub(super) fn refuse_impulse(values: &Values, vehicle: &str) -> Result<(), ModelError> {
    match TankLoad::now(values).mass {
        Some(_) => Err(invalid(format!(
            "impulse.mass is set, but {vehicle} does not carry an impulsive mass: connect wrench.* instead of impulse.*"
        ))),
        None => Ok(()),
    }
}

/// Checks that an impulsive mass is finite (any other matrix is the liquid's to give:
/// the quasi-static liquid's is not symmetric, since its centre of mass shifts with the
/// acceleration).
pub(super) fn check_mass(m: &Matrix6<f64>) -> Result<(), ModelError> {
    if !m.iter().all(|x| x.is_finite()) {
        return Err(invalid("impulse.mass has a non-finite entry"));
    }
    Ok(())
}
