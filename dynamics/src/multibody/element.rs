//! Scalar constraint equations C_k(q, t) = 0 between at most two bodies: the rows
//! joints and drivers are assembled from, each with its exact gradient (a row of
//! C_q) and Hessian (for ∂(C_qᵀλ)/∂q = Σ λ_k ∇²C_k).

use super::expr::{Anchor, Grad, Scalar, M14, V14};
use std::sync::Arc;

/// A prescribed function of time f(t) (a path coordinate [m], an angle [rad], ...).
pub type TimeFn = Arc<dyn Fn(f64) -> f64 + Send + Sync>;

/// A path by arc length s [m]: its centre-line point c(s) [m] and unit tangent τ(s).
pub type PathFn =
    Arc<dyn Fn(f64) -> (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>) + Send + Sync>;

/// One scalar equation.
#[derive(Clone)]
pub enum Equation {
    /// (x_a − x_b)_k = 0: one component k of the gap between two points [m].
    Gap { a: Anchor, b: Anchor, k: usize },
    /// u · w − f(t) = 0 for two directions [1]: perpendicularity (no f, 0), or a
    /// driven relative angle (f = cos of it, or sin of its complement).
    Dot { u: Anchor, w: Anchor, f: Option<TimeFn> },
    /// (x_a)_k − f(t) = 0: a point's world coordinate k driven [m].
    Target { a: Anchor, k: usize, f: TimeFn },
    /// q_i − f(t) = 0 for local coordinate `index` (0..7) of the body in slot 0.
    Coordinate { index: usize, f: TimeFn },
}

/// One constraint row between the bodies of `slots` (body indices; None: ground).
#[derive(Clone)]
pub struct Element {
    pub slots: [Option<usize>; 2],
    pub eq: Equation,
}

impl Element {
    /// C and ∇C at time t and the slot coordinates `qs` (residual path).
    pub fn eval1(&self, t: f64, qs: &[&[f64]; 2]) -> Grad {
        match &self.eq {
            Equation::Gap { a, b, k } => a.eval1(qs).sub(&b.eval1(qs)).component(*k),
            Equation::Dot { u, w, f } => {
                let mut s = u.eval1(qs).dot(&w.eval1(qs));
                s.val -= f.as_ref().map_or(0.0, |f| f(t));
                s
            }
            Equation::Target { a, k, f } => {
                let mut s = a.eval1(qs).component(*k);
                s.val -= f(t);
                s
            }
            Equation::Coordinate { index, f } => {
                let mut grad = V14::zeros();
                grad[*index] = 1.0;
                Grad { val: qs[0][*index] - f(t), grad }
            }
        }
    }

    /// C, ∇C and ∇²C (tangent path).
    pub fn eval(&self, t: f64, qs: &[&[f64]; 2]) -> Scalar {
        match &self.eq {
            Equation::Gap { a, b, k } => a.eval(qs).sub(&b.eval(qs)).component(*k),
            Equation::Dot { u, w, f } => {
                let mut s = u.eval(qs).dot(&w.eval(qs));
                s.val -= f.as_ref().map_or(0.0, |f| f(t));
                s
            }
            Equation::Target { a, k, .. } => {
                let mut s = a.eval(qs).component(*k);
                s.val = self.eval1(t, qs).val;
                s
            }
            Equation::Coordinate { .. } => {
                let g = self.eval1(t, qs);
                Scalar { val: g.val, grad: g.grad, hess: M14::zeros() }
            }
        }
    }
}
