//! Joints, drivers and spring-dampers, given in world coordinates of the reference
//! configuration (the poses passed to [`Multibody::add_body`]). A joint between a body
//! and [`super::GROUND`] attaches it to the world. Each method returns the index of
//! its first constraint row in λ (the multipliers of a joint are its reaction in
//! the units of its rows: N for point rows, N·m for perpendicularity rows).

use super::element::{Element, Equation, PathFn, TimeFn};
use super::model::{BodyId, Multibody};
use super::spring::SpringDamper;
use nalgebra::Vector3;
use std::sync::Arc;

/// Two unit vectors completing the unit `a` to a right-handed orthonormal triad.
fn triad(a: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let a = a.normalize();
    let t = if a.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let b = a.cross(&t).normalize();
    (b, a.cross(&b))
}

impl Multibody {
    fn slots(a: BodyId, b: BodyId) -> [Option<usize>; 2] {
        assert!(a != b, "a joint needs two different bodies");
        [a.index(), b.index()]
    }

    fn push(&mut self, slots: [Option<usize>; 2], eq: Equation) {
        self.elements.push(Element { slots, eq });
    }

    /// Row index (into λ) of the next constraint.
    fn next_row(&self) -> usize {
        self.bodies.len() + self.elements.len()
    }

    /// Spherical joint: the point `x` [m] of `a` and of `b` coincide (3 rows).
    pub fn spherical(&mut self, a: BodyId, b: BodyId, x: Vector3<f64>) -> usize {
        let row = self.next_row();
        let s = Self::slots(a, b);
        for k in 0..3 {
            let (pa, pb) = (self.anchor(a, &s, x, true), self.anchor(b, &s, x, true));
            self.push(s, Equation::Gap { a: pa, b: pb, k });
        }
        row
    }

    /// u fixed in `a` stays perpendicular to w fixed in `b` (1 row).
    pub fn perpendicular(
        &mut self,
        a: BodyId,
        u: Vector3<f64>,
        b: BodyId,
        w: Vector3<f64>,
    ) -> usize {
        self.dot(a, u, b, w, None)
    }

    /// Driver of a relative orientation: the unit u fixed in `a` and the unit w fixed
    /// in `b` have u · w = f(t) (1 row). With u ⟂ w in the reference pose and b
    /// turning by θ(t) about u × w relative to a, f = −sin θ drives that angle (e.g.
    /// a steering knuckle: u = the axle's forward x, w = the knuckle's lateral y).
    pub fn drive_dot(
        &mut self,
        a: BodyId,
        u: Vector3<f64>,
        b: BodyId,
        w: Vector3<f64>,
        f: TimeFn,
    ) -> usize {
        self.dot(a, u, b, w, Some(f))
    }

    fn dot(
        &mut self,
        a: BodyId,
        u: Vector3<f64>,
        b: BodyId,
        w: Vector3<f64>,
        f: Option<TimeFn>,
    ) -> usize {
        let row = self.next_row();
        let s = Self::slots(a, b);
        let (u, w) =
            (self.anchor(a, &s, u.normalize(), false), self.anchor(b, &s, w.normalize(), false));
        self.push(s, Equation::Dot { u, w, f });
        row
    }

    /// Revolute joint at `x` [m] about `axis`: spherical plus axis_a ⟂ b_b, axis_a ⟂ c_b
    /// with (axis, b, c) orthonormal (5 rows).
    pub fn revolute(&mut self, a: BodyId, b: BodyId, x: Vector3<f64>, axis: Vector3<f64>) -> usize {
        let row = self.spherical(a, b, x);
        let (e2, e3) = triad(&axis);
        self.perpendicular(a, axis, b, e2);
        self.perpendicular(a, axis, b, e3);
        row
    }

    /// Fixed joint (weld) at `x` [m]: revolute about world x plus e_y,a ⟂ e_z,b (6 rows).
    pub fn fixed(&mut self, a: BodyId, b: BodyId, x: Vector3<f64>) -> usize {
        let row = self.revolute(a, b, x, Vector3::x());
        self.perpendicular(a, Vector3::y(), b, Vector3::z());
        row
    }

    /// Driver: world coordinate `k` (0, 1, 2 = x, y, z) of the point `x` [m] of
    /// `body` equals f(t) (1 row). For path following, three of these with
    /// f = the components of X(t) = c(s(t)) + n(s(t)) d(t) + e_z h(t) (path centre
    /// line c, its horizontal normal n, arc length s, lateral offset d, height h).
    pub fn drive_point(&mut self, body: BodyId, x: Vector3<f64>, k: usize, f: TimeFn) -> usize {
        let row = self.next_row();
        let s = [body.index(), None];
        let a = self.anchor(body, &s, x, true);
        self.push(s, Equation::Target { a, k, f });
        row
    }

    /// Path driver (thesis Sec. 2.7): the point `x` [m] of `body` at
    /// X(t) = c(s(t)) + n(s(t)) d(t) + e_z h(t), with the path centre line c and unit
    /// tangent τ by arc length ([`PathFn`]), n = e_z × τ its left normal, arc length
    /// s(t) [m], lateral offset d(t) [m, left positive] and height h(t) [m]
    /// (3 rows, world x, y, z). With `h` None the height stays free (2 rows, x and y):
    /// a vehicle's driven axle keeps its suspension travel. Returns the first row.
    pub fn drive_path(
        &mut self,
        body: BodyId,
        x: Vector3<f64>,
        path: PathFn,
        s: TimeFn,
        d: TimeFn,
        h: Option<TimeFn>,
    ) -> usize {
        let rows = if h.is_some() { 3 } else { 2 };
        let target = Arc::new(move |t: f64| {
            let (c, tau) = path(s(t));
            c + Vector3::z().cross(&tau) * d(t) + Vector3::z() * h.as_ref().map_or(0.0, |h| h(t))
        });
        let row = self.next_row();
        for k in 0..rows {
            let f = target.clone();
            self.drive_point(body, x, k, Arc::new(move |t: f64| f(t)[k]));
        }
        row
    }

    /// Driver: coordinate `index` (0..7 = r_x, r_y, r_z, p_w, p_x, p_y, p_z) of
    /// `body` equals f(t) (1 row).
    pub fn drive_coordinate(&mut self, body: BodyId, index: usize, f: TimeFn) -> usize {
        assert!(
            index < 7 && body.index().is_some(),
            "drive_coordinate needs a body coordinate 0..7"
        );
        let row = self.next_row();
        self.push([body.index(), None], Equation::Coordinate { index, f });
        row
    }

    /// Spring-damper from point `xa` of `a` to point `xb` of `b` [m] along `axis`
    /// fixed in `axis_on` (a, b or the ground), stiffness `k` [N/m], damping `c`
    /// [N·s/m], free length `l0` [m] measured along the axis. Returns its index.
    #[allow(clippy::too_many_arguments)]
    pub fn spring_damper(
        &mut self,
        (a, xa): (BodyId, Vector3<f64>),
        (b, xb): (BodyId, Vector3<f64>),
        (axis_on, axis): (BodyId, Vector3<f64>),
        k: f64,
        c: f64,
        l0: f64,
    ) -> usize {
        let s = Self::slots(a, b);
        assert!(
            axis_on == a || axis_on == b || axis_on.index().is_none(),
            "the axis must be fixed in a, b or the ground"
        );
        let spring = SpringDamper {
            slots: s,
            axis: self.anchor(axis_on, &s, axis.normalize(), false),
            a: self.anchor(a, &s, xa, true),
            b: self.anchor(b, &s, xb, true),
            l0,
            k,
            c,
        };
        self.springs.push(spring);
        self.springs.len() - 1
    }
}
