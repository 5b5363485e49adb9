//! Hook for state-dependent applied forces (a tire, a bushing, a controller): a
//! [`ForceElement`] returns world forces and torques on one or two bodies from their
//! motion; [`Multibody`] maps them to generalized forces Q_r = f, Q_p = 2 E(p)ᵀ n and
//! differentiates them by central differences over the element's own coordinates
//! (at most 14 q and 14 v, so 56 evaluations per tangent, not the whole system's).

use super::body::quat;
use super::model::{BodyId, Multibody};
use super::quat::e_mat;
use crate::port::Wrench;
use crate::system::Block;
use crate::tangent::Tangent;
use nalgebra::{Vector3, Vector4};

/// Raw motion of a body as the force sees it (p is not renormalized, so that the
/// difference quotients are of a smooth function).
#[derive(Clone, Copy, Debug)]
pub struct BodyMotion {
    /// Centre of mass position r [m].
    pub r: Vector3<f64>,
    /// Euler parameters p (unit to the constraint tolerance).
    pub p: Vector4<f64>,
    /// Velocity ṙ [m/s].
    pub v: Vector3<f64>,
    /// World angular velocity ω = 2 E(p) ṗ [rad/s].
    pub w: Vector3<f64>,
}

/// A state-dependent force on one or two bodies.
pub trait ForceElement: Send {
    /// The bodies it acts on; the second may be [`super::GROUND`] (then it gets nothing).
    fn bodies(&self) -> [BodyId; 2];
    /// The wrench on each body at time t [s]: world force f [N] at the centre of mass
    /// and world torque n [N·m] about it. Must be smooth in the motion for the
    /// Newton iteration (smooth a friction law's sign, as the brush tire does).
    fn wrench(&mut self, t: f64, motion: &[BodyMotion; 2]) -> [Wrench; 2];
}

/// Relative step of the central differences: ∛ε ≈ 6e-6, times max(1, |x|).
const STEP: f64 = 6.055_454_452_393_343e-6;

impl Multibody {
    /// Adds a force element; returns its index.
    pub fn add_force(&mut self, f: Box<dyn ForceElement>) -> usize {
        self.forces.push(f);
        self.forces.len() - 1
    }

    fn motion_of(x: &[f64], v: &[f64], b: Option<usize>) -> BodyMotion {
        let Some(b) = b else {
            let z = Vector3::zeros();
            return BodyMotion { r: z, p: Vector4::new(1.0, 0.0, 0.0, 0.0), v: z, w: z };
        };
        let (q, v) = (&x[7 * b..7 * b + 7], &v[7 * b..7 * b + 7]);
        let p = quat(q);
        BodyMotion {
            r: Vector3::new(q[0], q[1], q[2]),
            p,
            v: Vector3::new(v[0], v[1], v[2]),
            w: e_mat(&p) * quat(v) * 2.0,
        }
    }

    /// Generalized force of element `k` at (q, v) into `out` (14, local order).
    fn force_q(&mut self, k: usize, t: f64, q: &[f64], v: &[f64], out: &mut [f64; 14]) {
        let slots = self.forces[k].bodies().map(BodyId::index);
        let m = slots.map(|b| Self::motion_of(q, v, b));
        let w = self.forces[k].wrench(t, &m);
        for s in 0..2 {
            let qp = e_mat(&m[s].p).transpose() * w[s].torque * 2.0;
            for i in 0..3 {
                out[7 * s + i] = w[s].force[i];
            }
            for i in 0..4 {
                out[7 * s + 3 + i] = qp[i];
            }
        }
    }

    /// Adds −Q of every force element into r.
    pub(crate) fn force_residual(&mut self, t: f64, q: &[f64], v: &[f64], r: &mut [f64]) {
        let mut out = [0.0; 14];
        for k in 0..self.forces.len() {
            let slots = self.forces[k].bodies().map(BodyId::index);
            self.force_q(k, t, q, v, &mut out);
            for (l, o) in out.iter().enumerate() {
                if let Some(g) = Self::global(&slots, l) {
                    r[g] -= o;
                }
            }
        }
    }

    /// Adds K = −∂Q/∂q and D = −∂Q/∂v of every force element, by central differences.
    pub(crate) fn force_tangent(&mut self, t: f64, q: &[f64], v: &[f64], jac: &mut Tangent) {
        // Scratch copies kept in the model: no allocation after the first tangent.
        let (mut qw, mut vw) = std::mem::take(&mut self.scratch);
        qw.clear();
        vw.clear();
        qw.extend_from_slice(q);
        vw.extend_from_slice(v);
        let (mut plus, mut minus) = ([0.0; 14], [0.0; 14]);
        for k in 0..self.forces.len() {
            let slots = self.forces[k].bodies().map(BodyId::index);
            for (block, wrt_v) in [(Block::Stiffness, false), (Block::Damping, true)] {
                for lj in 0..14 {
                    let Some(j) = Self::global(&slots, lj) else { continue };
                    let x = if wrt_v { &mut vw } else { &mut qw };
                    let (x0, d) = (x[j], STEP * x[j].abs().max(1.0));
                    x[j] = x0 + d;
                    self.force_q(k, t, &qw, &vw, &mut plus);
                    let x = if wrt_v { &mut vw } else { &mut qw };
                    x[j] = x0 - d;
                    self.force_q(k, t, &qw, &vw, &mut minus);
                    let x = if wrt_v { &mut vw } else { &mut qw };
                    x[j] = x0;
                    for li in 0..14 {
                        if let Some(i) = Self::global(&slots, li) {
                            jac.add(block, i, j, -(plus[li] - minus[li]) / (2.0 * d));
                        }
                    }
                }
            }
        }
        self.scratch = (qw, vw);
    }
}
