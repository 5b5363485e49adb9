//! The continuum liquid's derivatives at a communication point, for fluid.fmu's
//! fmi2GetDirectionalDerivative and fmi2GetRealOutputDerivatives.
//!
//! **Directional derivatives** are those of the outputs as the FMU computes them, with
//! the liquid's state held (FMI 2.0 Co-Simulation: the feedthrough the ModelStructure
//! declares). The state is the coordinates and velocities; the accelerations are what
//! balances them under the loads (M v̇ = Q(q, v, loads), the mass matrix constant), so
//! the wrench's feedthrough is the liquid's instantaneous response: the limit of a step
//! of vanishing length, which is what finite differences of stepped runs converge to.
//! For a box with exact walls that is the walls' share of the consistent mass; for a
//! liquid held by penalty contact the contact force answers only to penetration, so
//! the tank-frame wrench does not move at once (the world wrench still turns with the
//! tank). With q and v held the residual, hence v̇ and the tank-frame wrench, are
//! affine in the specific force b = Aᵀ(g − a), the Coriolis operator 2ω̃ and the
//! transport operator α̃ + ω̃ω̃ ([`crate::liquid::motion`]: the inertial loads; the
//! internal and contact forces do not see the frame): a polynomial of degree 2 in the
//! tank-frame loads (b, ω, α). A central difference along their tangent is then exact
//! to rounding, whatever its size: dW_tank = (W(l + s dl) − W(l − s dl)) / 2s. The
//! world wrench A W_tank adds dA W_tank. The tangent (dA, dl) comes from the inputs by
//! dual numbers, so the quaternion's normalization and the body-axes Euler angles are
//! differentiated exactly. A call costs three balances (a residual and a solve with
//! the mass matrix, factored once per liquid) and three wrench evaluations, whatever
//! the seed.
//!
//! **Output derivatives** are those of the wrench along the liquid's own trajectory:
//! the wrench at the current state and at the two sub-step ends before it (q and v,
//! balanced as above), each under the tank motion the inputs' polynomial gives at that
//! time (extended backwards), and
//! the derivatives at the communication point of the parabola through the three
//! (first order: error O(h²) in the sub-step h; second order: O(h)). Before the first
//! step the liquid is settled, as if at rest for all earlier time: its two past points
//! are the settled state, one and two nominal steps back.

use dynamics::{GeneralizedAlpha, State};
use nalgebra::{Matrix3, RealField, Vector3};
use num_dual::Dual64;

use super::{AncfLiquid, AncfLiquidError};
use crate::liquid::{TankMotion, Wrench};

/// One earlier sub-step end of the integrator: time, coordinates and velocities (the
/// integrator's, modal for a reduced liquid).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Past {
    pub t: f64,
    pub q: Vec<f64>,
    pub v: Vec<f64>,
}

/// Values a [`Past`] takes in a saved state: t, q, v.
pub(super) fn past_len(n: usize) -> usize {
    1 + 2 * n
}

impl Past {
    /// The state `s` as if it had held since `t`.
    pub fn of(s: &State, t: f64) -> Past {
        Past { t, q: s.q.clone(), v: s.v.clone() }
    }

    /// Overwrites this one with `s` (no allocation).
    pub fn set(&mut self, s: &State) {
        self.t = s.t;
        self.q.copy_from_slice(&s.q);
        self.v.copy_from_slice(&s.v);
    }

    pub fn write(&self, out: &mut Vec<f64>) {
        out.push(self.t);
        out.extend_from_slice(&self.q);
        out.extend_from_slice(&self.v);
    }

    /// Reads what [`Past::write`] wrote for `n` coordinates.
    pub fn read(values: &[f64], n: usize) -> Past {
        let part = |k: usize| values[1 + k * n..1 + (k + 1) * n].to_vec();
        Past { t: values[0], q: part(0), v: part(1) }
    }
}

/// The solver of [`AncfLiquid::balanced`], its mass matrix factored on first use and
/// shared by clones (the same liquid, the same constant mass matrix).
pub(super) type Balance = std::sync::Arc<std::sync::Mutex<Option<GeneralizedAlpha>>>;

/// The tank's motion as the liquid sees it, over a scalar `T` (dual numbers carry a
/// tangent): the rotation A (tank to world) and the tank-frame loads.
#[derive(Clone, Copy, Debug)]
pub struct FrameInputs<T> {
    pub rotation: Matrix3<T>,
    /// b = Aᵀ (g − a) \[m/s²\].
    pub specific_force: Vector3<T>,
    /// ω and α in the tank frame.
    pub omega: Vector3<T>,
    pub alpha: Vector3<T>,
}

impl<T: RealField + Copy> FrameInputs<T> {
    /// The loads of a world-frame tank motion under gravity `g`: A = A(q) normalized,
    /// b = Aᵀ (g − a), ω_t = Aᵀ ω, α_t = Aᵀ α.
    pub fn of(m: &TankMotion<T>, g: &Vector3<f64>) -> FrameInputs<T> {
        let rotation = crate::rigid::rotation(&m.q);
        let to_tank = rotation.transpose();
        let g = g.map(|x| T::from_f64(x).expect("f64 converts"));
        FrameInputs {
            rotation,
            specific_force: to_tank * (g - m.a),
            omega: to_tank * m.w,
            alpha: to_tank * m.dw,
        }
    }
}

impl FrameInputs<Dual64> {
    fn part(&self, f: impl Fn(Dual64) -> f64) -> FrameInputs<f64> {
        FrameInputs {
            rotation: self.rotation.map(&f),
            specific_force: self.specific_force.map(&f),
            omega: self.omega.map(&f),
            alpha: self.alpha.map(&f),
        }
    }
}

impl FrameInputs<f64> {
    /// A tank motion and gravity with these loads, in the tank's own axes (identity
    /// orientation, gravity b, no acceleration): what the liquid's residual sees of
    /// `self`.
    fn as_tank_motion(&self) -> (TankMotion, Vector3<f64>) {
        let motion = TankMotion { w: self.omega, dw: self.alpha, ..TankMotion::at_rest() };
        (motion, self.specific_force)
    }

    /// The loads `self + s · d` (the rotation is not moved).
    fn along(&self, d: &FrameInputs<f64>, s: f64) -> FrameInputs<f64> {
        FrameInputs {
            rotation: self.rotation,
            specific_force: self.specific_force + d.specific_force * s,
            omega: self.omega + d.omega * s,
            alpha: self.alpha + d.alpha * s,
        }
    }

    fn load_norm(&self) -> f64 {
        self.specific_force.amax().max(self.omega.amax()).max(self.alpha.amax())
    }
}

/// A wrench's derivative in the world and in the tank frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WrenchRates {
    pub world: Wrench,
    pub tank: Wrench,
}

impl AncfLiquid {
    /// The tank-frame wrench at the coordinates and velocities of `at` under the loads
    /// `frame`, with the accelerations that balance them there.
    fn balanced(
        &mut self,
        at: &mut State,
        frame: &FrameInputs<f64>,
    ) -> Result<Wrench, AncfLiquidError> {
        let (motion, gravity) = frame.as_tank_motion();
        self.body.set_motion(motion);
        self.body.set_gravity(gravity);
        let fail = AncfLiquidError::Derivatives;
        let mut slot = self.balance.lock().unwrap_or_else(|e| e.into_inner());
        let fresh = slot.is_none();
        let solver = match slot.take() {
            Some(solver) => solver,
            None => GeneralizedAlpha::new(&self.body, self.params).map_err(fail)?,
        };
        let solver = slot.insert(solver);
        solver.balance_accelerations(&mut self.body, at, fresh).map_err(fail)?;
        drop(slot);
        let wrench = self.body.wrench(&at.point());
        wrench.map(|w| w.tank).map_err(|cause| AncfLiquidError::Output { what: "wrench", cause })
    }

    /// Runs `f` and puts the body's tank motion and gravity back as they were.
    fn keeping_motion<R>(&mut self, f: impl FnOnce(&mut AncfLiquid) -> R) -> R {
        let (motion, gravity) = (*self.body.body().motion(), self.body.body().gravity());
        let r = f(self);
        self.body.set_motion(motion);
        self.body.set_gravity(gravity);
        r
    }

    /// The derivative of the wrench along the tangent carried by `frame` (dual numbers
    /// seeded with the direction), the state held: see the module doc.
    pub fn wrench_derivative(
        &mut self,
        frame: &FrameInputs<Dual64>,
    ) -> Result<WrenchRates, AncfLiquidError> {
        let (value, tangent) = (frame.part(|x| x.re), frame.part(|x| x.eps));
        let mut at = self.state.clone();
        self.keeping_motion(|liquid| {
            let w0 = liquid.balanced(&mut at, &value)?;
            let size = tangent.load_norm();
            let tank = if size > 0.0 {
                // Exact for any s: s |dl| = 1 keeps the two loads of the size of the tangent.
                let s = 1.0 / size;
                let plus = liquid.balanced(&mut at, &value.along(&tangent, s))?;
                let minus = liquid.balanced(&mut at, &value.along(&tangent, -s))?;
                Wrench { force: plus.force - minus.force, torque: plus.torque - minus.torque }
                    .scaled(0.5 / s)
            } else {
                Wrench::default()
            };
            let world = w0.rotated(&tangent.rotation) + tank.rotated(&value.rotation);
            Ok(WrenchRates { world, tank })
        })
    }

    /// First and second time derivatives of the wrench at the communication point
    /// along the liquid's trajectory, the tank motion at a time τ from now (τ ≤ 0)
    /// given by `frame_at(τ)`: see the module doc.
    pub fn wrench_rates(
        &mut self,
        frame_at: impl Fn(f64) -> FrameInputs<f64>,
    ) -> Result<[WrenchRates; 2], AncfLiquidError> {
        let now = self.state.t;
        let mut at = self.state.clone();
        let past = self.past.clone();
        self.keeping_motion(|liquid| {
            let mut w = Vec::with_capacity(3);
            let mut taus = Vec::with_capacity(3);
            for p in [None, Some(&past[0]), Some(&past[1])] {
                if let Some(p) = p {
                    at.q.copy_from_slice(&p.q);
                    at.v.copy_from_slice(&p.v);
                }
                let tau = p.map_or(0.0, |p| p.t - now);
                let frame = frame_at(tau);
                let tank = liquid.balanced(&mut at, &frame)?;
                w.push(WrenchRates { world: tank.rotated(&frame.rotation), tank });
                taus.push(tau);
            }
            let weights = parabola_weights(taus[1], taus[2]);
            let combine = |k: usize, pick: fn(&WrenchRates) -> &Wrench| {
                w.iter()
                    .zip(&weights[k])
                    .fold(Wrench::default(), |acc, (x, &c)| acc + pick(x).scaled(c))
            };
            let rates = |k: usize| WrenchRates {
                world: combine(k, |x| &x.world),
                tank: combine(k, |x| &x.tank),
            };
            Ok([rates(0), rates(1)])
        })
    }
}

/// Weights of the first and second derivative at 0 of the parabola through values at
/// 0, τ₁ and τ₂ (τ₂ < τ₁ < 0), by Lagrange's basis.
fn parabola_weights(t1: f64, t2: f64) -> [[f64; 3]; 2] {
    [
        [-(t1 + t2) / (t1 * t2), -t2 / (t1 * (t1 - t2)), -t1 / (t2 * (t2 - t1))],
        [2.0 / (t1 * t2), 2.0 / (t1 * (t1 - t2)), 2.0 / (t2 * (t2 - t1))],
    ]
}

#[cfg(test)]
mod tests {
    use super::parabola_weights;

    /// The weights differentiate a parabola exactly, on uneven spacing too.
    #[test]
    fn parabola_weights_are_exact_on_parabolas() {
        let f = |t: f64| 3.0 - 2.0 * t + 0.75 * t * t;
        for (t1, t2) in [(-0.01, -0.02), (-0.004, -0.01)] {
            let [d1, d2] = parabola_weights(t1, t2);
            let values = [f(0.0), f(t1), f(t2)];
            let dot = |w: [f64; 3]| w.iter().zip(values).map(|(w, v)| w * v).sum::<f64>();
            assert!((dot(d1) + 2.0).abs() < 1e-9, "{}", dot(d1));
            assert!((dot(d2) - 1.5).abs() < 1e-6, "{}", dot(d2));
        }
    }
}
