//! Body and point motion from a state, and initial coordinates and velocities.
//!
//! World angular velocity ω = 2 E(p) ṗ; angular acceleration α = 2 E(p) p̈ (exactly,
//! since Ė ṗ = E(ṗ) ṗ = 0). Inversely, for unit p, ṗ = ½ E(p)ᵀ ω (E Eᵀ = I, E p = 0,
//! so pᵀṗ = 0 and the normalization holds at velocity level).

use super::body::quat;
use super::model::{BodyId, Multibody};
use super::quat::{e_mat, rotation};
use crate::port::TankMotion;
use nalgebra::{Vector3, Vector4};

impl Multibody {
    /// Motion of the centre of mass frame of `body` at coordinates q, velocities v
    /// and accelerations vdot (the integrator's `State` fields), in the port's type
    /// (the tank port is a body frame's motion). The Euler parameters are reported
    /// normalized (they are unit to the constraint tolerance anyway).
    pub fn motion(&self, body: BodyId, q: &[f64], v: &[f64], vdot: &[f64]) -> TankMotion {
        let o = 7 * body.0;
        let (q, v, a) = (&q[o..o + 7], &v[o..o + 7], &vdot[o..o + 7]);
        let e = e_mat(&quat(q));
        TankMotion {
            r: Vector3::new(q[0], q[1], q[2]),
            q: quat(q).normalize(),
            v: Vector3::new(v[0], v[1], v[2]),
            w: e * quat(v) * 2.0,
            a: Vector3::new(a[0], a[1], a[2]),
            dw: e * quat(a) * 2.0,
        }
    }

    /// Motion of the frame at body point s' [m, body frame] with orientation
    /// `p_rel` relative to the body (e.g. the tank frame on the sprung mass):
    /// x = r + A s', ẋ = ṙ + ω × A s', ẍ = r̈ + α × A s' + ω × (ω × A s').
    pub fn frame_motion(
        &self,
        body: BodyId,
        s: &Vector3<f64>,
        p_rel: &Vector4<f64>,
        q: &[f64],
        v: &[f64],
        vdot: &[f64],
    ) -> TankMotion {
        let m = self.motion(body, q, v, vdot);
        let d = rotation(&m.q) * s;
        TankMotion {
            r: m.r + d,
            q: quat_mul(&m.q, p_rel),
            v: m.v + m.w.cross(&d),
            w: m.w,
            a: m.a + m.dw.cross(&d) + m.w.cross(&m.w.cross(&d)),
            dw: m.dw,
        }
    }

    /// Coordinates q of the reference configuration.
    pub fn reference_q(&self) -> Vec<f64> {
        let mut q = Vec::with_capacity(7 * self.bodies.len());
        for (r, p) in &self.reference {
            q.extend(r.iter().chain(p.iter()));
        }
        q
    }

    /// Velocities v from each body's (ṙ, ω) [m/s, rad/s, world] at coordinates q:
    /// ṗ = ½ Eᵀ ω.
    pub fn velocities(&self, q: &[f64], motion: &[(Vector3<f64>, Vector3<f64>)]) -> Vec<f64> {
        assert_eq!(motion.len(), self.bodies.len(), "one (velocity, ω) per body");
        let mut v = Vec::with_capacity(q.len());
        for (i, (rd, w)) in motion.iter().enumerate() {
            let pd = e_mat(&quat(&q[7 * i..7 * i + 7])).transpose() * w * 0.5;
            v.extend(rd.iter().chain(pd.iter()));
        }
        v
    }

    /// Kinetic energy T = Σ ½ m ṙ² + ½ ω'ᵀ J ω' [J] and potential energy of gravity
    /// and the springs' elastic part V = −Σ m g·r + Σ ½ k δ² [J].
    pub fn energy(&self, q: &[f64], v: &[f64]) -> (f64, f64) {
        let (mut t, mut u) = (0.0, 0.0);
        for (i, b) in self.bodies.iter().enumerate() {
            let (qb, vb) = (&q[7 * i..7 * i + 7], &v[7 * i..7 * i + 7]);
            let wb = super::quat::g_mat(&quat(qb)) * quat(vb) * 2.0;
            let rd = Vector3::new(vb[0], vb[1], vb[2]);
            t += 0.5 * b.mass * rd.norm_squared() + 0.5 * wb.dot(&(b.inertia * wb));
            u -= b.mass * self.gravity.dot(&Vector3::new(qb[0], qb[1], qb[2]));
        }
        for s in &self.springs {
            let st = s.eval1(&Self::gather(q, &s.slots), &Self::local(v, &s.slots));
            u += 0.5 * s.k * st.delta.val * st.delta.val;
        }
        (t, u)
    }
}

impl Multibody {
    /// Spring-damper `index`: deflection δ [m], rate δ̇ [m/s] and force F = kδ + cδ̇ [N].
    pub fn spring_state(&self, index: usize, q: &[f64], v: &[f64]) -> (f64, f64, f64) {
        let s = &self.springs[index];
        let st = s.eval1(&Self::gather(q, &s.slots), &Self::local(v, &s.slots));
        (st.delta.val, st.rate, st.force)
    }
}

/// Quaternion product a ⊗ b (scalar first).
pub fn quat_mul(a: &Vector4<f64>, b: &Vector4<f64>) -> Vector4<f64> {
    let (av, bv) = (a.fixed_rows::<3>(1), b.fixed_rows::<3>(1));
    let v = bv * a[0] + av * b[0] + av.cross(&bv);
    Vector4::new(a[0] * b[0] - av.dot(&bv), v[0], v[1], v[2])
}
