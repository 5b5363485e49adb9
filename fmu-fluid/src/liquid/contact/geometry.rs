//! Signed penetration δ(r) \[m\] and outward unit normal n(r) of the tank walls, in the
//! tank frame (origin at the geometric centre, x along the axis; thesis Sec. 3.3.2–3.3.4,
//! 4.4.1).
//!
//! A tank is the intersection of a few convex walls, and each wall is checked on its own
//! (as the thesis checks radial and longitudinal contact separately), so a point in a
//! corner of a box or at the rim of a flat end touches two or three walls at once and
//! feels the sum. δ > 0 means outside that wall (penetrating); δ ≤ 0 inside, no force.
//!
//! - Cylinder (radius R, shell length L): the radial wall δ = ρ − R, n = (0, y, z)/ρ
//!   with ρ = √(y² + z²) (Sec. 4.4.1.1), and the flat ends δ = |x| − L/2, n = ±x̂
//!   (Sec. 4.4.1.2). Both are exact distances.
//! - Ellipsoidal ends: the radial wall over the shell |x| ≤ L/2; beyond it the half
//!   ellipsoid of semi-axes (a, R, R) centred at x = ±L/2 (Sec. 3.3.4). Its distance is
//!   approximated by the level function ψ = s − 1, s = √((x'/a)² + (ρ/R)²), scaled by
//!   its gradient norm: δ ≈ ψ/|∇ψ|, n = ∇ψ/|∇ψ|. This is first-order accurate in the
//!   distance (the error is O(δ²) times the curvature mismatch), and exact on the axis
//!   (δ = x' − a) and on the seam x' = 0, where it equals ρ − R with the cylinder's
//!   normal, so the contact force is continuous across the seam. Using s − 1 rather than
//!   s² − 1 is what makes the seam match: s² − 1 scaled gives (ρ² − R²)/(2ρ).
//! - Box (L, W, H): the six planes, roof included (a full tank touches it), δ = ±r_a −
//!   h_a, n = ±ê_a.
//!
//! The functions are generic over the dual numbers of `num_dual`, so the tangent of the
//! contact law is differentiated exactly through them (see [`super::ContactLaw`]).

use nalgebra::{Matrix3, Vector3};
use num_dual::DualNum;

use crate::tank::TankShape;

/// A 3-vector of (possibly dual) numbers.
pub type Vec3<D> = [D; 3];

/// One wall touched by a point: penetration δ \[m\] (> 0) and outward unit normal n.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallContact<D> {
    pub depth: D,
    pub normal: Vec3<D>,
}

/// At most three walls are touched at once (a box corner).
pub type WallContacts<D> = [Option<WallContact<D>>; 3];

/// The walls of `shape` that the point `r` \[m, tank frame\] penetrates (δ > 0).
pub fn penetrations<D: DualNum<Primitive = f64> + Copy>(
    shape: &TankShape,
    r: &Vec3<D>,
) -> WallContacts<D> {
    nearest_walls(shape, r).map(|w| w.filter(|w| w.depth.re() > 0.0))
}

/// The walls of `shape` within `distance` \[m\] of the point `r` or beyond them (δ >
/// −distance): the penetrated ones, and those the wall's viscous layer reaches.
pub fn walls_within<D: DualNum<Primitive = f64> + Copy>(
    shape: &TankShape,
    r: &Vec3<D>,
    distance: f64,
) -> WallContacts<D> {
    nearest_walls(shape, r).map(|w| w.filter(|w| w.depth.re() > -distance))
}

/// A wall through a point: its outward unit normal n and the normal's gradient
/// W = ∂n/∂r there (the shape operator: zero on a flat wall, (I − n nᵀ − x̂ x̂ᵀ)/R on a
/// cylinder's shell).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallFrame {
    pub normal: Vector3<f64>,
    pub shape_operator: Matrix3<f64>,
}

/// The walls of `shape` within `tolerance` \[m\] of the point `r` (inside or out): none
/// inside the tank, one on a wall, two or three on an edge or a corner. W is taken by
/// central differences of the wall's normal 1 µm apart (every wall defines its normal
/// off its surface too).
pub fn walls_at(shape: &TankShape, r: &Vector3<f64>, tolerance: f64) -> Vec<WallFrame> {
    const STEP: f64 = 1e-6;
    let walls = |x: &Vector3<f64>| nearest_walls(shape, &[x.x, x.y, x.z]);
    let here = walls(r);
    (0..here.len())
        .filter_map(|i| here[i].filter(|w| w.depth.abs() <= tolerance).map(|w| (i, w.normal)))
        .map(|(i, normal)| {
            let normal_at =
                |x: Vector3<f64>| Vector3::from(walls(&x)[i].map_or(normal, |w| w.normal));
            let column = |j: usize| {
                let h = Vector3::ith(j, STEP);
                (normal_at(r + h) - normal_at(r - h)) / (2.0 * STEP)
            };
            let shape_operator = Matrix3::from_columns(&[column(0), column(1), column(2)]);
            WallFrame { normal: Vector3::from(normal), shape_operator }
        })
        .collect()
}

/// The walls that bound `shape` near `r`, each with its signed depth (negative inside).
fn nearest_walls<D: DualNum<Primitive = f64> + Copy>(
    shape: &TankShape,
    r: &Vec3<D>,
) -> WallContacts<D> {
    match *shape {
        TankShape::Cylinder { radius, length } => [
            radial(radius, r),
            Some(flat_end(0, 0.5 * length, 1.0, r)),
            Some(flat_end(0, 0.5 * length, -1.0, r)),
        ],
        TankShape::EllipsoidalEnds { radius, length, head_length } => {
            let beyond = r[0].re().abs() - 0.5 * length;
            if beyond <= 0.0 {
                [radial(radius, r), None, None]
            } else {
                [head(radius, length, head_length, r), None, None]
            }
        }
        TankShape::Box { length, width, height } => {
            let half = [0.5 * length, 0.5 * width, 0.5 * height];
            let face = |a: usize| {
                let side = if r[a].re() >= 0.0 { 1.0 } else { -1.0 };
                Some(flat_end(a, half[a], side, r))
            };
            [face(0), face(1), face(2)]
        }
    }
}

/// The signed penetration δ \[m\] of `r`: the largest over the walls, negative inside
/// (minus the distance to the nearest wall; for the heads the module doc's
/// approximation, δ = (s − 1) s / √(x'²/a⁴ + ρ²/R⁴)). For reports and tests; the
/// force uses [`penetrations`].
pub fn max_penetration(shape: &TankShape, r: &Vec3<f64>) -> f64 {
    let rho = r[1].hypot(r[2]);
    match *shape {
        TankShape::Cylinder { radius, length } => (rho - radius).max(r[0].abs() - 0.5 * length),
        TankShape::EllipsoidalEnds { radius, length, head_length } => {
            let ax = r[0].abs() - 0.5 * length;
            if ax <= 0.0 {
                return rho - radius;
            }
            let (a2, r2) = (head_length * head_length, radius * radius);
            let s = (ax * ax / a2 + rho * rho / r2).sqrt();
            (s - 1.0) * s / (ax * ax / (a2 * a2) + rho * rho / (r2 * r2)).sqrt()
        }
        TankShape::Box { length, width, height } => {
            let half = [0.5 * length, 0.5 * width, 0.5 * height];
            (0..3).map(|a| r[a].abs() - half[a]).fold(f64::NEG_INFINITY, f64::max)
        }
    }
}

/// The radial wall ρ = R of a cylinder along x.
fn radial<D: DualNum<Primitive = f64> + Copy>(radius: f64, r: &Vec3<D>) -> Option<WallContact<D>> {
    let rho = (r[1] * r[1] + r[2] * r[2]).sqrt();
    let depth = rho - radius;
    (rho.re() > 0.0).then(|| WallContact { depth, normal: [D::zero(), r[1] / rho, r[2] / rho] })
}

/// The plane r_axis = side · half with outward normal side · ê_axis.
fn flat_end<D: DualNum<Primitive = f64> + Copy>(
    axis: usize,
    half: f64,
    side: f64,
    r: &Vec3<D>,
) -> WallContact<D> {
    let depth = r[axis] * side - half;
    let mut normal = [D::zero(); 3];
    normal[axis] = D::from(side);
    WallContact { depth, normal }
}

/// The half-ellipsoid head beyond |x| = L/2 (module doc: δ ≈ ψ/|∇ψ|).
fn head<D: DualNum<Primitive = f64> + Copy>(
    radius: f64,
    length: f64,
    head_length: f64,
    r: &Vec3<D>,
) -> Option<WallContact<D>> {
    let side = if r[0].re() >= 0.0 { 1.0 } else { -1.0 };
    // Axial distance beyond the seam, x' ≥ 0 on this side.
    let ax = r[0] * side - 0.5 * length;
    let (a2, r2) = (head_length * head_length, radius * radius);
    let s = (ax * ax / a2 + (r[1] * r[1] + r[2] * r[2]) / r2).sqrt();
    if s.re() == 0.0 {
        return None;
    }
    // ∇ψ = (side x'/a², y/R², z/R²) / s.
    let g = [ax * side / (s * a2), r[1] / (s * r2), r[2] / (s * r2)];
    let norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    let depth = (s - 1.0) / norm;
    Some(WallContact { depth, normal: g.map(|gi| gi / norm) })
}
