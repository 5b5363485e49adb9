//! The liquid's cross-section in a round tank: the circular segment below the free
//! surface, mapped from the unit square by a transfinite (Coons) patch.
//!
//! The segment {y² + z² ≤ R², z ≤ z_s} has only two corners, where the free-surface
//! chord meets the wall at the angle ψ with cos ψ = −z_s/R (37° at fill 0.1, 90° at 0.5,
//! 143° at 0.9). A square has four, so no smooth map of a square onto the segment is
//! regular everywhere: two square corners must land on smooth wall points. Mapping a
//! whole side onto a chord end instead (the polar map) collapses the corner column of
//! elements along an entire edge. We put the two extra corners on the wall at ±φ_c
//! from the bottom, so the four sides are the chord, two side arcs φ_c..φ_s up to the
//! chord ends, and the bottom arc −φ_c..φ_c. The patch is then regular (det > 0)
//! everywhere except exactly at those two wall points, where the side and bottom arcs
//! are tangent (a 180° corner): det = 0 at those two nodes only, never at a Gauss point.
//!
//! Angles φ are measured from the bottom, positive towards +y: wall point
//! R (sin φ, −cos φ); the chord ends are at ±φ_s, φ_s = 2 asin √fill.

use nalgebra::Vector2;

/// φ_c / φ_s of well-filled sections (fill ≥ 0.65; [`Segment::new`]). Measured on the
/// 4 × 2 section at fill 0.8 (first lateral mode against potential theory's 5.0104
/// rad/s and 26.1 % of the mass): 0.5 (equal arcs) split, 0.71 (φ_c = 90°) 4.84 rad/s
/// with 19.5 %, 0.8 5.021 with 22.8 %, 0.854 5.124 with 24.8 %, 0.9 5.219. At fill
/// 0.65, 0.8 gives 4.309 rad/s (−1.2 %) with 99 % of the mass. The price is the
/// longer bottom edges' volume error: at fill 0.7 −7.3e-4 of the liquid (truck 6 × 4 ×
/// 2; −1.4e-4 with equal arcs), −1.35e-3 on the rail car. At 0.9 no share tried gave
/// one mode on two layers and 0.8 quintupled the volume error (−1.8e-3), so the rule
/// stops short of it. The 6 × 3 and 6 × 2 sections at fill 0.8 still split with it.
pub(super) const CORNER_SHARE: f64 = 0.8;

/// A point of the cross-section map and its derivatives with respect to the square's
/// coordinates (u across, v up, both in \[0, 1\]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct SectionPoint {
    /// (y, z) \[m\]
    pub position: Vector2<f64>,
    /// ∂(y, z)/∂u \[m\]
    pub du: Vector2<f64>,
    /// ∂(y, z)/∂v \[m\]
    pub dv: Vector2<f64>,
}

/// The Coons patch of the segment below the free surface of a round tank.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Segment {
    /// Tank radius R \[m\].
    radius: f64,
    /// Angle of the chord ends from the bottom, φ_s \[rad\].
    surface_angle: f64,
    /// Angle of the two wall corners of the patch, φ_c < φ_s \[rad\].
    corner_angle: f64,
}

impl Segment {
    /// The segment at `fill` (depth over diameter) with its boundary split so that the
    /// `across` bottom edges and the 2 × `depth` side edges all span the same arc:
    /// φ_c = φ_s · across / (across + 2 depth). Equal arcs keep the cubic edges equally
    /// accurate (each edge's error grows with its arc to the fourth power) and give
    /// square-ish corner elements at fill 0.5 (4 × 2: eight 22.5° edges, φ_c = 45°).
    ///
    /// Above half full the wall overhangs the liquid, and equal arcs put the side edges
    /// across the wall's vertical tangent at 90°: bent side elements whose first
    /// sloshing mode splits (4 × 2 at fill 0.8: 4.44 and 5.59 rad/s with 14 % and 7 % of
    /// the lateral mass, against the potential theory's one mode at 5.01 rad/s with
    /// 26 %). Lifting the patch's corners there, to φ_c = 0.8 φ_s over fills 0.65–0.8
    /// (blended from and back to equal arcs over 0.5–0.65 and 0.8–0.9), gives one mode:
    /// 4 × 2 at fill 0.65 within −1.2 %, at 0.8 within +0.2 % with 87 % of the theory's
    /// mass ([`CORNER_SHARE`]).
    pub fn new(radius: f64, fill: f64, across: usize, depth: usize) -> Segment {
        let surface_angle = 2.0 * fill.sqrt().asin();
        let equal_arcs = across as f64 / (across + 2 * depth) as f64;
        // Up over 0.5–0.65, down over 0.8–0.9: see CORNER_SHARE for why not beyond.
        let blend = ((fill - 0.5) / 0.15).min((0.9 - fill) / 0.1).clamp(0.0, 1.0);
        let share = equal_arcs + (CORNER_SHARE - equal_arcs).max(0.0) * blend;
        Segment { radius, surface_angle, corner_angle: surface_angle * share }
    }

    /// Exact area of the segment, R² (2φ_s − sin 2φ_s) / 2 \[m²\].
    pub fn area(&self) -> f64 {
        let twice = 2.0 * self.surface_angle;
        0.5 * self.radius * self.radius * (twice - twice.sin())
    }

    /// Depth of the liquid h = R (1 − cos φ_s) \[m\].
    pub fn depth(&self) -> f64 {
        let half = (0.5 * self.surface_angle).sin();
        2.0 * self.radius * half * half
    }

    /// The wall point at angle φ and its derivative d/dφ \[m\].
    fn wall(&self, angle: f64) -> (Vector2<f64>, Vector2<f64>) {
        let (s, c) = angle.sin_cos();
        (Vector2::new(s, -c) * self.radius, Vector2::new(c, s) * self.radius)
    }

    /// Bottom side B(u) and dB/du.
    fn bottom(&self, u: f64) -> (Vector2<f64>, Vector2<f64>) {
        let span = 2.0 * self.corner_angle;
        let (p, d) = self.wall(-self.corner_angle + span * u);
        (p, d * span)
    }

    /// Free-surface chord T(u) and dT/du.
    fn top(&self, u: f64) -> (Vector2<f64>, Vector2<f64>) {
        let (corner, _) = self.wall(self.surface_angle);
        let half_width = corner.x;
        (Vector2::new(half_width * (2.0 * u - 1.0), corner.y), Vector2::new(2.0 * half_width, 0.0))
    }

    /// Side arc at side `sign` (−1 left, +1 right) S(v) and dS/dv.
    fn side(&self, sign: f64, v: f64) -> (Vector2<f64>, Vector2<f64>) {
        let span = self.surface_angle - self.corner_angle;
        let (p, d) = self.wall(sign * (self.corner_angle + span * v));
        (p, d * (sign * span))
    }

    /// The Coons patch F(u, v) = (1−v) B + v T + (1−u) S₋ + u S₊ − (bilinear of the
    /// corners), which reproduces all four sides exactly, and its derivatives.
    pub fn at(&self, u: f64, v: f64) -> SectionPoint {
        let ((b, db), (t, dt)) = (self.bottom(u), self.top(u));
        let ((l, dl), (r, dr)) = (self.side(-1.0, v), self.side(1.0, v));
        let (c00, c10) = (self.bottom(0.0).0, self.bottom(1.0).0);
        let (c01, c11) = (self.top(0.0).0, self.top(1.0).0);
        let bilinear = c00 * ((1.0 - u) * (1.0 - v))
            + c10 * (u * (1.0 - v))
            + c01 * ((1.0 - u) * v)
            + c11 * (u * v);
        let position = b * (1.0 - v) + t * v + l * (1.0 - u) + r * u - bilinear;
        let bilinear_du = (c10 - c00) * (1.0 - v) + (c11 - c01) * v;
        let bilinear_dv = (c01 - c00) * (1.0 - u) + (c11 - c10) * u;
        SectionPoint {
            position,
            du: db * (1.0 - v) + dt * v + r - l - bilinear_du,
            dv: t - b + dl * (1.0 - u) + dr * u - bilinear_dv,
        }
    }
}
