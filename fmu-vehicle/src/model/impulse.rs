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
    /// Both ports carry a load: the liquid counted twice ([`TankLoad::check`]).
    both_ports: bool,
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
            both_ports: carried && wrench != Wrench::default(),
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

impl TankLoad {
    /// Refuses an impulsive mass with a non-finite entry (any other matrix is the
    /// liquid's to give: the quasi-static liquid's is not symmetric, since its centre of
    /// mass shifts with the acceleration), and a load through both ports at once: the
    /// contract's `wrench.*` is the whole liquid's wrench and `impulse.*` its split, so a
    /// scene that connects both counts the liquid twice.
    pub(super) fn check(&self) -> Result<(), ModelError> {
        let Some(m) = &self.mass else { return Ok(()) };
        if !m.iter().all(|x| x.is_finite()) {
            return Err(invalid("impulse.mass has a non-finite entry"));
        }
        if self.both_ports {
            return Err(invalid(
                "wrench.* and impulse.* both carry the liquid's load (the liquid would count twice): connect one of them",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables;

    /// Start values with `mass[0]` on the impulsive mass's first entry and `force` on
    /// wrench.f[3].
    fn inputs(mass: f64, force: f64) -> Values {
        let mut values = Values::start(&variables::info().variables);
        let p = ports();
        values.real[p.impulse.mass[0] as usize] = mass;
        values.real[p.wrench.force[2] as usize] = force;
        values
    }

    #[test]
    fn one_port_at_a_time_is_a_load() {
        assert!(TankLoad::now(&inputs(0.0, -5e4)).check().is_ok(), "wrench.* alone");
        assert!(TankLoad::now(&inputs(5e3, 0.0)).check().is_ok(), "impulse.* alone");
    }

    #[test]
    fn both_ports_at_once_are_refused() {
        let e = TankLoad::now(&inputs(5e3, -5e4)).check().unwrap_err();
        assert!(e.to_string().contains("count twice"), "{e}");
    }

    #[test]
    fn a_non_finite_mass_is_refused() {
        let e = TankLoad::now(&inputs(f64::NAN, 0.0)).check().unwrap_err();
        assert!(e.to_string().contains("non-finite"), "{e}");
    }
}
