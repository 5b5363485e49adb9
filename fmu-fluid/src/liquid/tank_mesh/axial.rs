//! The axial (x) part of the tank meshes: node planes along the tank, and for
//! ellipsoidal heads the end faces that follow the head surface.
//!
//! Both tanks are cylinders in cross-section, so every node (i, j, k) shares its (y, z)
//! with the cross-section node (j, k) and only x depends on i. The ANCF brick then keeps
//! that product structure exactly (the incomplete tricubic reproduces fields that do not
//! depend on ξ), so det J_o = (∂x/∂ξ) · det ∂(y, z)/∂(η, ζ), and each element's volume is
//! ∫∫ (x_back − x_front) dA over its cross-section: the x-slopes along the tank do not
//! change the volume, only the end faces do.
//!
//! Ellipsoidal heads: the liquid is {(y, z) in the segment, |x| ≤ L/2 + d(ρ)} with the
//! head depth d(ρ) = a √(1 − ρ²/R²), ρ² = y² + z². So the end layer of elements spans
//! from a plane x_p inside the shell to the head surface x = L/2 + d(ρ). At the wall
//! (ρ = R, the seam circle) d has a square-root end, d ≈ a √(2δ/R) at distance δ from
//! the wall, and its slope is infinite: no cubic edge with the exact slope exists.

use nalgebra::{Vector1, Vector2};

use super::section::{SectionPoint, Segment};
use crate::quadrature::integrate;

/// Gauss points of the edge integral ∫ d dt in [`Heads::wall_slope`]. After t = τ² the
/// integrand d(τ²) 2τ is smooth (the square root is gone), so 16 points reach rounding.
const EDGE_POINTS: usize = 16;

/// Where the nodes sit along x, and the x-slopes of the end faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Axial {
    /// Flat ends at x = ±L/2, nodes evenly spaced by Δ = L / n_x.
    Flat { half_length: f64, spacing: f64 },
    /// Half-ellipsoid heads (semi-axis a along x) on a shell of half-length L/2.
    Heads(Heads),
}

/// Ellipsoidal heads: inner planes evenly spaced by Δ on \[−x_p, x_p\], end layers from
/// ±x_p to the head surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Heads {
    pub half_shell: f64,
    pub head_length: f64,
    pub radius: f64,
    /// Δ \[m\]: the inner layers' length, and every layer's straight length a.
    pub spacing: f64,
    /// x_p = (n_x − 2) Δ / 2 \[m\].
    pub plane: f64,
}

/// The x-coordinate of a node and its derivatives: along the tank per straight metre
/// (∂x/∂x_s) and across the section per unit of the square's u and v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct AxialPoint {
    pub x: f64,
    pub dx_dstraight: f64,
    pub du: f64,
    pub dv: f64,
}

/// A cross-section node (j, k) of a grid `counts` = (n_y, n_z), with the directions
/// along which it lies on the wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct SectionNode {
    pub j: usize,
    pub k: usize,
    pub counts: [usize; 2],
}

impl SectionNode {
    fn uv(&self) -> (f64, f64) {
        (self.j as f64 / self.counts[0] as f64, self.k as f64 / self.counts[1] as f64)
    }

    fn on_side_wall(&self) -> bool {
        self.j == 0 || self.j == self.counts[0]
    }

    fn on_bottom(&self) -> bool {
        self.k == 0
    }

    /// Step (Δu, Δv) of one element from this wall node into the liquid along u (the
    /// side walls' inward direction), or None off the side walls.
    fn inward_u(&self) -> Option<Vector2<f64>> {
        let step = 1.0 / self.counts[0] as f64;
        match self.j {
            0 => Some(Vector2::new(step, 0.0)),
            j if j == self.counts[0] => Some(Vector2::new(-step, 0.0)),
            _ => None,
        }
    }
}

impl Axial {
    /// Flat ends: n_x layers over the shell length L.
    pub fn flat(length: f64, along: usize) -> Axial {
        Axial::Flat { half_length: 0.5 * length, spacing: length / along as f64 }
    }

    /// Heads on a shell of `length` L, n_x = `along` ≥ 2 layers.
    ///
    /// Δ = (L + 2κa)/n_x with κ = 2/3, the mean head depth over the disc
    /// (∫ √(1 − ρ²) 2ρ dρ = 2/3), so an end element is Δ long on average. Its length at the
    /// wall, Δ − κa, must stay above Δ/2, or the cubic from slope Δ at the plane to the
    /// short secant at the wall overshoots (Fritsch–Carlson: slopes over secant ≤ 3 in
    /// sum); when n_x is that large, Δ = L/(n_x − 1) puts the end plane Δ/2 inside the
    /// shell instead.
    pub fn heads(length: f64, head_length: f64, radius: f64, along: usize) -> Axial {
        let kappa = 2.0 / 3.0;
        let mean = (length + 2.0 * kappa * head_length) / along as f64;
        let spacing =
            if kappa * head_length <= 0.5 * mean { mean } else { length / (along - 1) as f64 };
        let plane = 0.5 * (along - 2) as f64 * spacing;
        Axial::Heads(Heads { half_shell: 0.5 * length, head_length, radius, spacing, plane })
    }

    /// Every layer's straight length a = Δ \[m\]: equal lengths make ∂x/∂x_s = 1 on all
    /// inner planes, shared by the elements on both sides.
    pub fn spacing(&self) -> f64 {
        match self {
            Axial::Flat { spacing, .. } => *spacing,
            Axial::Heads(h) => h.spacing,
        }
    }

    /// The x-part of node (i, node) of `along` layers, given the cross-section map.
    pub fn at(
        &self,
        i: usize,
        along: usize,
        node: SectionNode,
        segment: &Segment,
        point: &SectionPoint,
    ) -> AxialPoint {
        match self {
            Axial::Flat { half_length, spacing } => AxialPoint {
                x: -half_length + i as f64 * spacing,
                dx_dstraight: 1.0,
                du: 0.0,
                dv: 0.0,
            },
            Axial::Heads(h) if i == 0 || i == along => {
                let sign = if i == 0 { -1.0 } else { 1.0 };
                h.end_face(sign, node, segment, point)
            }
            Axial::Heads(h) => AxialPoint {
                x: -h.plane + (i - 1) as f64 * h.spacing,
                dx_dstraight: 1.0,
                du: 0.0,
                dv: 0.0,
            },
        }
    }
}

impl Heads {
    /// Head depth d(ρ) = a √(1 − ρ²/R²) at the section point p \[m\] (0 on and beyond
    /// the wall, where rounding may put ρ a hair above R).
    fn depth(&self, p: &Vector2<f64>) -> f64 {
        let r2 = self.radius * self.radius;
        self.head_length * (1.0 - p.norm_squared() / r2).max(0.0).sqrt()
    }

    /// dd/dα along dp/dα = `dp` at p, away from the wall: −(a/R²)(p·dp)/√(1 − ρ²/R²).
    fn depth_slope(&self, p: &Vector2<f64>, dp: &Vector2<f64>) -> f64 {
        let r2 = self.radius * self.radius;
        let root = (1.0 - p.norm_squared() / r2).sqrt();
        -self.head_length / r2 * p.dot(dp) / root
    }

    /// The node on the end face x = sign (L/2 + d): exact position; x-slope along the
    /// tank the secant (L/2 + d − x_p)/Δ of the end element, so the cubic along x runs
    /// from slope 1 at the plane to the mean slope at the head; across the section the
    /// head's slope, regularized on the wall (see [`Heads::wall_slope`]).
    fn end_face(
        &self,
        sign: f64,
        node: SectionNode,
        segment: &Segment,
        point: &SectionPoint,
    ) -> AxialPoint {
        let d = self.depth(&point.position);
        let (du, dv) = if node.on_side_wall() || node.on_bottom() {
            self.wall_slopes(node, segment)
        } else {
            (
                self.depth_slope(&point.position, &point.du),
                self.depth_slope(&point.position, &point.dv),
            )
        };
        AxialPoint {
            x: sign * (self.half_shell + d),
            dx_dstraight: (self.half_shell + d - self.plane) / self.spacing,
            du: sign * du,
            dv: sign * dv,
        }
    }

    /// (∂d/∂u, ∂d/∂v) at a wall node. Along the wall d ≡ 0, so the tangential slope is 0
    /// (at the two 180° patch corners both directions are tangential). The inward slope
    /// (u on the side walls and at the chord ends, v on the bottom) is infinite, so it
    /// is replaced by the slope m₀ that makes the edge's cubic Hermite enclose the exact
    /// area: with g(t) = d along the edge (t ∈ [0, 1] into the liquid, g(0) = 0),
    /// ∫g dt = (g₀ + g₁)/2 + (m₀ − m₁)/12, so m₀ = 12 (∫g − g₁/2) + m₁ with m₁ = g'(1)
    /// exact. For a pure √t this gives m₀ = 5/2 and the monotone cubic
    /// 2.5t − 2.5t² + t³; a plain secant (m₀ = 1) would lose ∫(√t − t) ≈ 1/6 of the
    /// edge's area under the head, about 1.7 % of the rail car's liquid at 4 × 4 × 2.
    /// The price: between t ≈ 0.3 and 1 the cubic lies above √t (by 0.043 g₁ at t = ½),
    /// so the head faces bulge up to 18 mm through the head at 4 × 4 × 2, fill 0.5
    /// (32 mm at fill 0.9), where contact will see a small initial penetration.
    fn wall_slopes(&self, node: SectionNode, segment: &Segment) -> (f64, f64) {
        if node.on_side_wall() && node.on_bottom() {
            return (0.0, 0.0); // 180° corner: u and v both run along the wall
        }
        if let Some(step) = node.inward_u() {
            return (self.wall_slope(node, segment, step) / step.x, 0.0);
        }
        let step = Vector2::new(0.0, 1.0 / node.counts[1] as f64);
        (0.0, self.wall_slope(node, segment, step) / step.y)
    }

    /// m₀ = dg/dt at the wall node for the edge (u, v) + t·`step`, t ∈ [0, 1].
    fn wall_slope(&self, node: SectionNode, segment: &Segment, step: Vector2<f64>) -> f64 {
        let (u, v) = node.uv();
        let g = |t: f64| self.depth(&segment.at(u + t * step.x, v + t * step.y).position);
        // t = τ², dt = 2τ dτ removes the square root at t = 0.
        let area =
            integrate(EDGE_POINTS, 0.0, 1.0, |tau| Vector1::new(g(tau * tau) * 2.0 * tau))[0];
        let far = segment.at(u + step.x, v + step.y);
        let far_slope = self.depth_slope(&far.position, &(far.du * step.x + far.dv * step.y));
        12.0 * (area - 0.5 * g(1.0)) + far_slope
    }
}
