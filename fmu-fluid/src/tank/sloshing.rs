//! Linear potential-flow sloshing of the liquid at rest in any of our tanks: the first
//! lateral and the first longitudinal mode, by Rayleigh–Ritz.
//!
//! Inviscid, irrotational small motion has a velocity potential φ harmonic in the
//! liquid, ∂φ/∂n = 0 on the wetted wall and ∂φ/∂z = (ω²/g) φ on the free surface
//! z = z_s. Its variational form (Ibrahim 2005, *Liquid Sloshing Dynamics*, Ch. 2):
//!
//! ```text
//!   ∫_V ∇φ·∇ψ dV = λ ∫_F φ ψ dA   for all ψ,    ω² = g λ
//! ```
//!
//! Ritz on Legendre polynomials of the scaled coordinates, odd in y (lateral modes) or
//! in x (longitudinal modes) so that the constant, which has no restoring force, is
//! left out and the stiffness matrix is definite. The integrals are Gauss rules on
//! smooth maps of the liquid, its free surface and its wetted wall: the round tanks by
//! the angle from the bottom (z = −R cos ϑ, as in the mass properties), so that the
//! square-root ends of the circular sections vanish from the integrands.
//!
//! From the mode come:
//! - the effective (sloshing) mass of the mode along its axis,
//!   m_1 = ρ λ (∫_F φ x_a dA)² / ∫_F φ² dA (for a rectangular tank
//!   8 tanh(πh/L)/(π³h/L) of the liquid's mass);
//! - the wall's share of the mode's kinetic energy, ∫_W |∇_t φ|² dA / ∫_V |∇φ|² dV
//!   \[1/m\], which sets the damping of the viscous (Stokes) boundary layer on the
//!   wall: a layer of thickness √(2ν/ω) under a slip velocity U dissipates
//!   ½ ρ √(νω/2) U² per unit area on average (Lamb 1932 §347, Landau & Lifshitz *Fluid
//!   Mechanics* §24), so the mode's damping ratio is
//!   ζ = ½ √(ν/(2ω)) ∫_W |∇_t φ|² dA / ∫_V |∇φ|² dV (Case & Parkinson 1957's wall term).
//!   Written by hand: no crate solves potential-flow sloshing in a tank.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{DMatrix, DVector, Vector3};
use num_dual::{DualNum, DualSVec64};

use super::{GeometryError, TankShape};
use crate::quadrature::GaussLegendre;

/// The horizontal direction a mode sloshes along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SloshAxis {
    /// Along the tank's axis x (braking, traction).
    Longitudinal,
    /// Across it, y (cornering, lane changes).
    Lateral,
}

impl SloshAxis {
    fn index(self) -> usize {
        match self {
            SloshAxis::Longitudinal => 0,
            SloshAxis::Lateral => 1,
        }
    }
}

/// The first sloshing mode along one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SloshingMode {
    pub axis: SloshAxis,
    /// λ = ω²/g \[1/m\].
    pub lambda: f64,
    /// ω \[rad/s\].
    pub omega: f64,
    /// Effective mass of the mode along its axis over the liquid's mass.
    pub mass_fraction: f64,
    /// ∫_W |∇_t φ|² dA / ∫_V |∇φ|² dV \[1/m\]: the wetted wall's share of the mode.
    pub wall_ratio: f64,
}

impl SloshingMode {
    /// The damping ratio of a Stokes layer of kinematic viscosity ν \[m²/s\] tuned to
    /// the frequency `layer_omega` \[rad/s\], i.e. a wall shear c v_t with
    /// c = ρ √(ν ω_l / 2): ζ = c ∫_W |u_t|² / (2 ω ρ ∫_V |u|²). At ω_l = ω it is the
    /// boundary layer's own, [`SloshingMode::boundary_layer_damping`].
    pub fn damping_with_layer(&self, nu: f64, layer_omega: f64) -> f64 {
        0.5 * (0.5 * nu * layer_omega).sqrt() / self.omega * self.wall_ratio
    }

    /// The damping ratio of the wall's viscous boundary layer at the mode's own frequency.
    pub fn boundary_layer_damping(&self, nu: f64) -> f64 {
        self.damping_with_layer(nu, self.omega)
    }
}

/// Polynomial degrees of the Ritz basis and Gauss points of the quadratures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RitzOrder {
    /// Highest Legendre degree along x.
    pub axial: usize,
    /// Highest total degree in (y, z).
    pub section: usize,
    /// Gauss points per parameter of every map.
    pub points: usize,
}

/// Converged to 1e-6 in λ on every tank and fill the tests try (`tests.rs`): the
/// half-full canal's λ₁ R = 1.355727 (McIver 1989: 1.3557), a box's within 3e-8 of
/// g k tanh(kh).
impl Default for RitzOrder {
    fn default() -> Self {
        RitzOrder { axial: 10, section: 12, points: 20 }
    }
}

impl TankShape {
    /// The first sloshing mode along `axis` of the liquid at `fill` (in (0, 1)) under
    /// gravity of magnitude `gravity` \[m/s²\].
    pub fn sloshing_mode(
        &self,
        fill: f64,
        gravity: f64,
        axis: SloshAxis,
    ) -> Result<SloshingMode, GeometryError> {
        self.sloshing_mode_with(fill, gravity, axis, RitzOrder::default())
    }

    /// As [`TankShape::sloshing_mode`] with a chosen basis and quadrature.
    pub fn sloshing_mode_with(
        &self,
        fill: f64,
        gravity: f64,
        axis: SloshAxis,
        order: RitzOrder,
    ) -> Result<SloshingMode, GeometryError> {
        self.validate()?;
        if !(fill > 0.0 && fill < 1.0) {
            return Err(GeometryError::NoFreeSurface(fill));
        }
        if !(gravity.is_finite() && gravity > 0.0) {
            return Err(GeometryError::InvalidGravity(gravity));
        }
        let rule = GaussLegendre::new(order.points)
            .ok_or(GeometryError::QuadraturePoints(order.points))?;
        let liquid = Liquid { shape: *self, fill };
        let basis = Basis::new(&liquid, axis, order);
        Ok(basis.first_mode(&liquid, &rule, gravity))
    }
}

/// The liquid at rest: the tank and its fill.
struct Liquid {
    shape: TankShape,
    fill: f64,
}

impl Liquid {
    /// The free surface's height z_s \[m\].
    fn surface(&self) -> f64 {
        self.shape.free_surface_height(self.fill)
    }

    /// The box that bounds the liquid: (centre, half-extents), which scale the basis.
    fn bounds(&self) -> (Vector3<f64>, Vector3<f64>) {
        let Dims { radius, half_length, head } = dims(&self.shape);
        let bottom = -0.5 * self.shape.height();
        let half_z = 0.5 * (self.surface() - bottom);
        // The widest section of a round tank's liquid: the surface's, or the diameter.
        let width = match self.shape {
            TankShape::Box { .. } => 1.0,
            _ if self.fill < 0.5 => self.surface_angle().sin(),
            _ => 1.0,
        };
        let half = Vector3::new(half_length + head * width, radius * width, half_z);
        (Vector3::new(0.0, 0.0, bottom + half_z), half)
    }

    /// ϑ_s: the angle from the bottom of the round tanks' free surface.
    fn surface_angle(&self) -> f64 {
        2.0 * self.fill.sqrt().asin()
    }

    /// The maps that cover the liquid, its free surface and its wetted wall.
    fn patches(&self) -> Vec<Patch> {
        use Patch::*;
        let mut p = Vec::new();
        match self.shape {
            TankShape::Cylinder { .. } => {
                p.extend([ShellVolume, ShellSurface, ShellWall]);
                p.extend([FlatEndWall(1.0), FlatEndWall(-1.0)]);
            }
            TankShape::EllipsoidalEnds { .. } => {
                p.extend([ShellVolume, ShellSurface, ShellWall]);
                for side in [1.0, -1.0] {
                    p.extend([HeadVolume(side), HeadSurface(side), HeadWall(side)]);
                }
            }
            TankShape::Box { .. } => {
                p.extend([BoxVolume, BoxSurface, BoxFloor]);
                for side in [1.0, -1.0] {
                    p.extend([BoxSide(0, side), BoxSide(1, side)]);
                }
            }
        }
        p
    }
}

/// A smooth map of parameters u ∈ [−1, 1]ᵈ onto part of the liquid (d = 3), of its free
/// surface or of its wetted wall (d = 2).
#[derive(Clone, Copy, Debug)]
enum Patch {
    /// The cylindrical part, by (ϑ from the bottom, x, y across the section).
    ShellVolume,
    ShellSurface,
    /// The wetted shell, by (ϑ ∈ [−ϑ_s, ϑ_s] around the axis, x).
    ShellWall,
    /// The flat end at x = ±L/2.
    FlatEndWall(f64),
    /// The half-ellipsoid head at x ≷ ±L/2, by (ϑ, r, θ): polar within each
    /// horizontal half-ellipse section.
    HeadVolume(f64),
    HeadSurface(f64),
    /// The head's wetted wall by (ϑ, θ).
    HeadWall(f64),
    BoxVolume,
    BoxSurface,
    BoxFloor,
    /// The box's wall normal to axis 0 (x) or 1 (y) on the given side.
    BoxSide(usize, f64),
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Volume,
    Surface,
    Wall,
}

/// Tank dimensions as (R or W/2, L/2 of the shell, head length a, box height).
struct Dims {
    radius: f64,
    half_length: f64,
    head: f64,
}

fn dims(shape: &TankShape) -> Dims {
    match *shape {
        TankShape::Cylinder { radius, length } => {
            Dims { radius, half_length: 0.5 * length, head: 0.0 }
        }
        TankShape::EllipsoidalEnds { radius, length, head_length } => {
            Dims { radius, half_length: 0.5 * length, head: head_length }
        }
        TankShape::Box { length, width, .. } => {
            Dims { radius: 0.5 * width, half_length: 0.5 * length, head: 0.0 }
        }
    }
}

impl Patch {
    fn kind(self) -> Kind {
        use Patch::*;
        match self {
            ShellVolume | HeadVolume(_) | BoxVolume => Kind::Volume,
            ShellSurface | HeadSurface(_) | BoxSurface => Kind::Surface,
            _ => Kind::Wall,
        }
    }

    /// The point of parameters `u` (the last unused on 2-parameter maps).
    fn map<D: DualNum<Primitive = f64> + Copy>(self, liquid: &Liquid, u: [D; 3]) -> [D; 3] {
        use Patch::*;
        let Dims { radius: r, half_length: hl, head: a } = dims(&liquid.shape);
        let ts = liquid.surface_angle();
        let zs = liquid.surface();
        // ϑ over (0, ϑ_s) from a parameter, and the section at it.
        let angle = |s: D| (s + 1.0) * (0.5 * ts);
        let lerp = |s: D, lo: f64, hi: f64| (s + 1.0) * (0.5 * (hi - lo)) + lo;
        match self {
            ShellVolume => {
                let t = angle(u[0]);
                [u[1] * hl, t.sin() * r * u[2], -t.cos() * r]
            }
            ShellSurface => {
                let w = r * ts.sin();
                [u[0] * hl, u[1] * w, D::from(zs)]
            }
            ShellWall => {
                let t = u[0] * ts;
                [u[1] * hl, t.sin() * r, -t.cos() * r]
            }
            FlatEndWall(side) => {
                let t = angle(u[0]);
                [D::from(side * hl), t.sin() * r * u[1], -t.cos() * r]
            }
            HeadVolume(side) => {
                let (t, rho, th) = (angle(u[0]), (u[1] + 1.0) * 0.5, u[2] * FRAC_PI_2);
                let s = t.sin();
                [(s * rho * th.cos() * a + hl) * side, s * rho * th.sin() * r, -t.cos() * r]
            }
            HeadSurface(side) => {
                let (rho, th) = ((u[0] + 1.0) * 0.5, u[1] * FRAC_PI_2);
                let s = ts.sin();
                [(rho * th.cos() * (s * a) + hl) * side, rho * th.sin() * (s * r), D::from(zs)]
            }
            HeadWall(side) => {
                let (t, th) = (angle(u[0]), u[1] * FRAC_PI_2);
                let s = t.sin();
                [(s * th.cos() * a + hl) * side, s * th.sin() * r, -t.cos() * r]
            }
            BoxVolume => {
                let h = liquid.shape.height();
                [u[0] * hl, u[1] * r, lerp(u[2], -0.5 * h, zs)]
            }
            BoxSurface => [u[0] * hl, u[1] * r, D::from(zs)],
            BoxFloor => [u[0] * hl, u[1] * r, D::from(-0.5 * liquid.shape.height())],
            BoxSide(axis, side) => {
                let h = liquid.shape.height();
                let z = lerp(u[1], -0.5 * h, zs);
                if axis == 0 {
                    [D::from(side * hl), u[0] * r, z]
                } else {
                    [u[0] * hl, D::from(side * r), z]
                }
            }
        }
    }

    /// The wall's outward unit normal at `p` (wall patches only).
    fn normal(self, liquid: &Liquid, p: &Vector3<f64>) -> Vector3<f64> {
        use Patch::*;
        let Dims { radius: r, half_length: hl, head: a } = dims(&liquid.shape);
        let n = match self {
            ShellWall => Vector3::new(0.0, p.y, p.z),
            FlatEndWall(side) => Vector3::new(side, 0.0, 0.0),
            HeadWall(side) => {
                let u = side * p.x - hl;
                Vector3::new(side * u / (a * a), p.y / (r * r), p.z / (r * r))
            }
            BoxFloor => -Vector3::z(),
            BoxSide(axis, side) => Vector3::ith(axis, side),
            _ => Vector3::z(),
        };
        n.normalize()
    }

    /// The parameter that runs along x on a prism's patches (None: x fixed, or a head).
    fn axial_parameter(self) -> Option<usize> {
        use Patch::*;
        match self {
            ShellVolume | ShellWall => Some(1),
            ShellSurface | BoxVolume | BoxSurface | BoxFloor | BoxSide(1, _) => Some(0),
            _ => None,
        }
    }

    /// Quadrature points of the patch: (position, weight, wall normal), with `rule` in
    /// every parameter but x on a prism, which takes `axial`.
    fn points(
        self,
        liquid: &Liquid,
        rule: &GaussLegendre,
        axial: &GaussLegendre,
    ) -> Vec<(Vector3<f64>, f64, Vector3<f64>)> {
        type D3 = DualSVec64<3>;
        let dims = if self.kind() == Kind::Volume { 3 } else { 2 };
        let rules: [Vec<(f64, f64)>; 3] = std::array::from_fn(|i| match i {
            _ if i >= dims => vec![(0.0, 1.0)],
            _ if self.axial_parameter() == Some(i) => axial.iter().collect(),
            _ => rule.iter().collect(),
        });
        let mut out = Vec::new();
        for &(u0, w0) in &rules[0] {
            for &(u1, w1) in &rules[1] {
                for &(u2, w2) in &rules[2] {
                    let seed = [
                        D3::from_re(u0).derivative(0),
                        D3::from_re(u1).derivative(1),
                        D3::from_re(u2).derivative(2),
                    ];
                    let x = self.map(liquid, seed);
                    let jac = nalgebra::Matrix3::from_fn(|i, j| x[i].eps.0.map_or(0.0, |e| e[j]));
                    let measure = if dims == 3 {
                        jac.determinant().abs()
                    } else {
                        jac.column(0).cross(&jac.column(1)).norm()
                    };
                    let p = Vector3::new(x[0].re, x[1].re, x[2].re);
                    out.push((p, w0 * w1 * w2 * measure, self.normal(liquid, &p)));
                }
            }
        }
        out
    }
}

/// The Ritz basis: products of Legendre polynomials P_i(ξ) P_j(η) P_k(ζ) of the scaled
/// coordinates, with i odd (longitudinal) or j odd (lateral) and the other even.
///
/// On a prism (a flat-ended cylinder, a box) the modes separate, φ = X(x) Y(y, z) with
/// X'(±L/2) = 0, and the first has X = 1 (lateral) or X = sin(πx/L) (longitudinal):
/// then X is taken exactly and only Y is polynomial, a two-dimensional problem.
struct Basis {
    centre: Vector3<f64>,
    half: Vector3<f64>,
    terms: Vec<[usize; 3]>,
    axis: SloshAxis,
    /// The wavenumber k of the prism's exact X (0: X = 1), or None off prisms.
    separated: Option<f64>,
}

/// Gauss points along x of a prism's separated basis: X = 1 needs one; sin(πx/L) and
/// its products with x and with cos, 12 (their error there is below 1e-15).
const SEPARATED_AXIAL_POINTS: usize = 12;

impl Basis {
    fn new(liquid: &Liquid, axis: SloshAxis, order: RitzOrder) -> Basis {
        let (centre, half) = liquid.bounds();
        let separated = match liquid.shape {
            TankShape::EllipsoidalEnds { .. } => None,
            _ => Some(match axis {
                SloshAxis::Lateral => 0.0,
                SloshAxis::Longitudinal => std::f64::consts::PI / (2.0 * half.x),
            }),
        };
        let odd = axis.index();
        let axial_degree = if separated.is_some() { 0 } else { order.axial };
        let mut terms = Vec::new();
        for i in 0..=axial_degree {
            for j in 0..=order.section {
                for k in 0..=order.section - j {
                    let t = [i, j, k];
                    // On a prism X carries the x-parity; Y is even in y.
                    let (odd_ok, even_ok) = match separated {
                        Some(_) if odd == 0 => (true, j % 2 == 0),
                        _ => (t[odd] % 2 == 1, t[1 - odd] % 2 == 0),
                    };
                    if odd_ok && even_ok {
                        terms.push(t);
                    }
                }
            }
        }
        Basis { centre, half, terms, axis, separated }
    }

    /// The Gauss rule along x of prisms (see [`SEPARATED_AXIAL_POINTS`]).
    fn axial_rule(&self, rule: &GaussLegendre) -> GaussLegendre {
        let points = match self.separated {
            None => return *rule,
            Some(0.0) => 1,
            Some(_) => SEPARATED_AXIAL_POINTS,
        };
        GaussLegendre::new(points).expect("a valid point count")
    }

    /// Values and gradients of every basis function at `p`.
    fn eval(&self, p: &Vector3<f64>) -> (DVector<f64>, DMatrix<f64>) {
        let degree = self.terms.iter().flatten().copied().max().unwrap_or(0);
        let scaled: Vec<(Vec<f64>, Vec<f64>)> = (0..3)
            .map(|a| legendre_up_to(degree, (p[a] - self.centre[a]) / self.half[a]))
            .collect();
        // X(x) and X'(x): the exact factor on a prism, else the polynomial's.
        let axial = |i: usize| match self.separated {
            Some(0.0) => (1.0, 0.0),
            Some(k) => ((k * p.x).sin(), k * (k * p.x).cos()),
            None => (scaled[0].0[i], scaled[0].1[i] / self.half.x),
        };
        let n = self.terms.len();
        let mut values = DVector::zeros(n);
        let mut grads = DMatrix::zeros(3, n);
        for (c, t) in self.terms.iter().enumerate() {
            let (vx, dx) = axial(t[0]);
            let v = [vx, scaled[1].0[t[1]], scaled[2].0[t[2]]];
            let d = [dx, scaled[1].1[t[1]] / self.half.y, scaled[2].1[t[2]] / self.half.z];
            values[c] = v[0] * v[1] * v[2];
            grads[(0, c)] = d[0] * v[1] * v[2];
            grads[(1, c)] = v[0] * d[1] * v[2];
            grads[(2, c)] = v[0] * v[1] * d[2];
        }
        (values, grads)
    }

    /// K c = λ S c for the least λ, and what the mode gives.
    fn first_mode(&self, liquid: &Liquid, rule: &GaussLegendre, gravity: f64) -> SloshingMode {
        let n = self.terms.len();
        let (mut k, mut s) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        let (mut surface_moment, mut volume) = (DVector::zeros(n), 0.0);
        let a = self.axis.index();
        let mut walls = Vec::new();
        let axial = self.axial_rule(rule);
        for patch in liquid.patches() {
            let points = patch.points(liquid, rule, &axial);
            match patch.kind() {
                Kind::Volume => {
                    // K = Gᵀ W G over the stacked gradient rows of every point.
                    let mut g = DMatrix::zeros(3 * points.len(), n);
                    for (i, (p, w, _)) in points.iter().enumerate() {
                        let (_, grads) = self.eval(p);
                        g.rows_mut(3 * i, 3).copy_from(&(grads * w.sqrt()));
                        volume += w;
                    }
                    k += g.transpose() * &g;
                }
                Kind::Surface => {
                    for (p, w, _) in &points {
                        let (v, _) = self.eval(p);
                        s += &v * v.transpose() * *w;
                        surface_moment += &v * (w * p[a]);
                    }
                }
                Kind::Wall => walls.extend(points),
            }
        }
        let k = (&k + k.transpose()) * 0.5;
        let (t, reduced) = whitening(&k);
        let eig = (t.transpose() * &s * &t).symmetric_eigen();
        let top = eig.eigenvalues.imax();
        let lambda = 1.0 / eig.eigenvalues[top];
        let c = &t * eig.eigenvectors.column(top);
        debug_assert!(reduced <= n);
        let surface_norm = (c.transpose() * &s * &c)[0];
        let energy = (c.transpose() * &k * &c)[0];
        let wall: f64 = walls
            .iter()
            .map(|(p, w, normal)| {
                let (_, grads) = self.eval(p);
                let grad = grads * &c;
                let grad = Vector3::new(grad[0], grad[1], grad[2]);
                (grad - normal * normal.dot(&grad)).norm_squared() * w
            })
            .sum();
        SloshingMode {
            axis: self.axis,
            lambda,
            omega: (gravity * lambda).sqrt(),
            mass_fraction: lambda * surface_moment.dot(&c).powi(2) / (surface_norm * volume),
            wall_ratio: wall / energy,
        }
    }
}

/// T with Tᵀ K T = I on the numerically independent part of the basis: K's
/// eigenvectors scaled by λ^(−1/2), those below 1e-12 of the largest dropped (high
/// degrees over a shallow or narrow liquid are nearly dependent). Returns T and its
/// column count.
fn whitening(k: &DMatrix<f64>) -> (DMatrix<f64>, usize) {
    let eig = k.clone().symmetric_eigen();
    let top = eig.eigenvalues.max();
    let kept: Vec<usize> = (0..k.nrows()).filter(|&i| eig.eigenvalues[i] > 1e-12 * top).collect();
    let t = DMatrix::from_fn(k.nrows(), kept.len(), |r, c| {
        eig.eigenvectors[(r, kept[c])] / eig.eigenvalues[kept[c]].sqrt()
    });
    (t, kept.len())
}

/// P_0..P_n(x) and their derivatives, by the three-term recurrence.
fn legendre_up_to(n: usize, x: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut p, mut d) = (vec![1.0; n + 1], vec![0.0; n + 1]);
    if n >= 1 {
        p[1] = x;
        d[1] = 1.0;
    }
    for m in 1..n {
        let mf = m as f64;
        p[m + 1] = ((2.0 * mf + 1.0) * x * p[m] - mf * p[m - 1]) / (mf + 1.0);
        // P'_{m+1} = P'_{m−1} + (2m + 1) P_m.
        d[m + 1] = d[m - 1] + (2.0 * mf + 1.0) * p[m];
    }
    (p, d)
}
