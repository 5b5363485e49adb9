//! [`System`] for [`Multibody`]: residual, constraints, pattern and every tangent
//! block analytic (the quadratic-velocity terms included, see [`super::body`]).

use super::body::quat;
use super::expr::NL;
use super::model::Multibody;
use super::quat::et_lin;
use crate::system::{Block, Blocks, ModelError, Point, System};
use crate::tangent::{Pattern, Tangent};
use nalgebra::Matrix4;

impl Multibody {
    /// Adds `s · g` to `r` at the global indices of the local vector `g`.
    fn scatter(r: &mut [f64], slots: &[Option<usize>; 2], g: &super::expr::V14, s: f64) {
        for l in 0..NL {
            if let Some(i) = Self::global(slots, l) {
                r[i] += s * g[l];
            }
        }
    }

    /// Adds the local matrix `m` (14×14) of `block`, scaled by `s`, into `jac`.
    fn scatter_mat(
        jac: &mut Tangent,
        block: Block,
        slots: &[Option<usize>; 2],
        m: &super::expr::M14,
        s: f64,
    ) {
        for j in 0..NL {
            let Some(gj) = Self::global(slots, j) else { continue };
            for i in 0..NL {
                if let (Some(gi), v) = (Self::global(slots, i), m[(i, j)]) {
                    if v != 0.0 {
                        jac.add(block, gi, gj, s * v);
                    }
                }
            }
        }
    }

    /// Body terms of r: inertia, gravity, load, normalization multiplier.
    fn body_residual(&self, x: &Point, r: &mut [f64]) {
        for (i, body) in self.bodies.iter().enumerate() {
            let o = 7 * i;
            let (q, v, a) = (&x.q[o..o + 7], &x.v[o..o + 7], &x.vdot[o..o + 7]);
            body.inertial(q, v, a, &mut r[o..o + 7]);
            let p = quat(q);
            let load = self.load_force(super::model::BodyId(i), x.q);
            for k in 0..3 {
                r[o + k] -= self.gravity[k] * body.mass + load[k];
            }
            for k in 0..4 {
                r[o + 3 + k] += 2.0 * x.lambda[i] * p[k] - load[3 + k];
            }
            if let Some(carried) = self.load_mass_residual(i, x.q, x.v, x.vdot) {
                r[o..o + 7].iter_mut().zip(carried.iter()).for_each(|(r, c)| *r += c);
            }
        }
    }

    /// Body blocks of the tangent.
    fn body_tangent(&self, x: &Point, jac: &mut Tangent) {
        for (i, body) in self.bodies.iter().enumerate() {
            let o = 7 * i;
            let (q, v, a) = (&x.q[o..o + 7], &x.v[o..o + 7], &x.vdot[o..o + 7]);
            let mut m = body.mass_matrix(q);
            if let Some(carried) = self.load_mass_block(i, x.q) {
                m += carried;
            }
            let load = &self.loads[i];
            let mut k = body.stiffness(q, v, a) + Matrix4::identity() * (2.0 * x.lambda[i])
                - et_lin(&load.torque) * 2.0;
            for c in 0..3 {
                k -= load.forms[c] * (2.0 * load.force[c]);
            }
            let d = body.damping(q, v);
            for col in 0..7 {
                for row in 0..7 {
                    jac.add(Block::Mass, o + row, o + col, m[(row, col)]);
                }
            }
            for col in 0..4 {
                jac.add(Block::Constraint, i, o + 3 + col, 2.0 * q[3 + col]);
                for row in 0..4 {
                    jac.add(Block::Damping, o + 3 + row, o + 3 + col, d[(row, col)]);
                    jac.add(Block::Stiffness, o + 3 + row, o + 3 + col, k[(row, col)]);
                }
            }
        }
    }

    /// Spring-damper terms of r and, with `jac`, of D and K.
    fn spring_terms(&self, x: &Point, r: Option<&mut [f64]>, jac: Option<&mut Tangent>) {
        let (mut r, mut jac) = (r, jac);
        for s in &self.springs {
            let qs = Self::gather(x.q, &s.slots);
            let vl = Self::local(x.v, &s.slots);
            if let Some(r) = r.as_deref_mut() {
                let st = s.eval1(&qs, &vl);
                Self::scatter(r, &s.slots, &st.delta.grad, st.force);
            }
            if let Some(jac) = jac.as_deref_mut() {
                let st = s.eval(&qs, &vl);
                let g = &st.delta.grad;
                let gg = g * g.transpose();
                let kmat = gg * s.k
                    + st.delta.hess * st.force
                    + g * (st.delta.hess * vl).transpose() * s.c;
                Self::scatter_mat(jac, Block::Damping, &s.slots, &gg, s.c);
                Self::scatter_mat(jac, Block::Stiffness, &s.slots, &kmat, 1.0);
            }
        }
    }
}

impl System for Multibody {
    fn n_q(&self) -> usize {
        7 * self.bodies.len()
    }

    fn n_c(&self) -> usize {
        self.bodies.len() + self.elements.len()
    }

    fn residual(&mut self, t: f64, x: &Point, r: &mut [f64]) -> Result<(), ModelError> {
        self.body_residual(x, r);
        self.spring_terms(x, Some(r), None);
        self.force_residual(t, x.q, x.v, r);
        let nb = self.bodies.len();
        for (k, e) in self.elements.iter().enumerate() {
            let c = e.eval1(t, &Self::gather(x.q, &e.slots));
            Self::scatter(r, &e.slots, &c.grad, x.lambda[nb + k]);
        }
        Ok(())
    }

    fn constraints(&mut self, t: f64, q: &[f64], c: &mut [f64]) -> Result<(), ModelError> {
        let nb = self.bodies.len();
        for i in 0..nb {
            c[i] = quat(&q[7 * i..7 * i + 7]).norm_squared() - 1.0;
        }
        for (k, e) in self.elements.iter().enumerate() {
            c[nb + k] = e.eval1(t, &Self::gather(q, &e.slots)).val;
        }
        Ok(())
    }

    fn pattern(&self, p: &mut Pattern) {
        let body = |b: usize| (7 * b..7 * b + 7).collect::<Vec<_>>();
        let nb = self.bodies.len();
        for i in 0..nb {
            p.block(&body(i), &body(i));
            (3..7).for_each(|j| p.cq(i, 7 * i + j));
        }
        let coupled = |slots: &[Option<usize>; 2]| {
            slots.iter().flatten().flat_map(|&b| body(b)).collect::<Vec<_>>()
        };
        for s in &self.springs {
            let idx = coupled(&s.slots);
            p.block(&idx, &idx);
        }
        for f in &self.forces {
            let idx = coupled(&f.bodies().map(super::model::BodyId::index));
            p.block(&idx, &idx);
        }
        for (k, e) in self.elements.iter().enumerate() {
            let idx = coupled(&e.slots);
            p.block(&idx, &idx);
            idx.iter().for_each(|&j| p.cq(nb + k, j));
        }
    }

    fn tangent(&mut self, t: f64, x: &Point, jac: &mut Tangent) -> Result<Blocks, ModelError> {
        self.body_tangent(x, jac);
        self.spring_terms(x, None, Some(jac));
        self.force_tangent(t, x.q, x.v, jac);
        let nb = self.bodies.len();
        for (k, e) in self.elements.iter().enumerate() {
            let c = e.eval(t, &Self::gather(x.q, &e.slots));
            Self::scatter_mat(jac, Block::Stiffness, &e.slots, &c.hess, x.lambda[nb + k]);
            for l in 0..NL {
                if let (Some(j), g) = (Self::global(&e.slots, l), c.grad[l]) {
                    if g != 0.0 {
                        jac.add(Block::Constraint, nb + k, j, g);
                    }
                }
            }
        }
        Ok(Blocks::ALL)
    }
}
