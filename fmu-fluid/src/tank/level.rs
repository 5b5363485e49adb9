//! The liquid under a tilted plane: exact mass properties of the liquid on one side of
//! any plane, and the plane normal to a given direction that holds a given volume (the
//! free surface of a liquid at rest under a steady effective gravity).
//!
//! A tilted plane breaks the horizontal slicing of `slice.rs`, so the liquid is sliced
//! across the tank axis instead: at each x the tank's section is a disc (the cylinder
//! shell, the ellipsoidal heads with a smaller radius) or the box's rectangle, and the
//! plane cuts it along a line. A disc segment's area moments have closed forms in the
//! angle α it subtends; a rectangle cut by a line is a polygon, integrated by Green's
//! theorem. Along x the moments are smooth except where the line touches the section
//! (is tangent to the disc, passes a corner of the rectangle) and where a head meets
//! the shell: the x range is cut at those points and each piece is integrated with
//! Gauss–Legendre after a smoothstep change of variable, whose zero slope at both ends
//! turns the segment's (r − c)^{3/2} onset into an analytic integrand, so that the
//! error falls exponentially as for the horizontal surface.

use nalgebra::{Matrix3, RealField, SVector, Vector2, Vector3};

use super::{GeometryError, MassProperties, TankShape, DEFAULT_QUADRATURE_POINTS};
use crate::quadrature::integrate;

/// A plane n·p = d in the tank frame, with unit normal n; the liquid is on the side
/// n·p ≤ d, so for a free surface n points "up" (against the effective gravity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// n, unit length.
    pub normal: Vector3<f64>,
    /// d \[m\]: the plane's signed distance from the tank centre along n.
    pub offset: f64,
}

/// Volume moments of the liquid about the tank centre: V, ∫p, and ∫p pᵀ (the six
/// entries xx, yy, zz, xy, xz, yz); then the same ten moments of the free surface's
/// area (A, ∫p dA, ∫p pᵀ dA); then its ten third moments ∫pᵢpⱼpₖ dA (i ≤ j ≤ k in
/// the order of `THIRD`).
type Moments = SVector<f64, 30>;

/// The index triples of the surface's third moments, in their order in `Moments`.
const THIRD: [[usize; 3]; 10] = [
    [0, 0, 0],
    [0, 0, 1],
    [0, 0, 2],
    [0, 1, 1],
    [0, 1, 2],
    [0, 2, 2],
    [1, 1, 1],
    [1, 1, 2],
    [1, 2, 2],
    [2, 2, 2],
];

/// The free surface: the part of the plane inside the tank.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeSurface {
    /// A \[m²\]
    pub area: f64,
    /// Its centroid \[m\], tank frame.
    pub centroid: Vector3<f64>,
    /// ∫(p − p̄)(p − p̄)ᵀ dA about the centroid \[m⁴\]. A volume-preserving turn δn of
    /// the plane's normal moves the liquid's centre of mass by −J δn / V.
    pub second_moment: Matrix3<f64>,
}

/// The liquid under a plane and its free surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiquidBelow {
    pub properties: MassProperties,
    pub surface: FreeSurface,
    /// The surface's ∫p pᵀ dA about the tank centre and its third moments, for
    /// [`LiquidBelow::inertia_turn`].
    surface_second_raw: Matrix3<f64>,
    surface_third: [f64; 10],
}

impl LiquidBelow {
    fn from_moments(moments: &Moments, density: f64) -> Self {
        let s = moments.as_slice();
        let mut surface_third = [0.0; 10];
        surface_third.copy_from_slice(&s[20..30]);
        LiquidBelow {
            properties: mass_properties(moments, density),
            surface: free_surface(moments),
            surface_second_raw: symmetric(&s[10..20]),
            surface_third,
        }
    }

    /// The com's shift −J δn / V under a volume-preserving turn δn of the surface.
    pub fn com_turn<T: RealField + Copy>(&self, dn: &Vector3<T>) -> Vector3<T> {
        let per_turn = -self.surface.second_moment / self.properties.volume;
        per_turn.map(|x| T::from_f64(x).expect("f64 converts")) * dn
    }

    /// The change of the central inertia under a volume-preserving turn δn of the
    /// surface, to first order. The plane rises by δh = δn·(p̄ − p) over the surface
    /// point p (p̄ its centroid), so ∫p pᵀ dV changes by ∫ p pᵀ δh dA, a contraction
    /// of the surface's second and third moments; the shift of the com is then taken
    /// out as the parallel-axis term.
    pub fn inertia_turn<T: RealField + Copy>(&self, dn: &Vector3<T>) -> Matrix3<T> {
        let t = |x: f64| T::from_f64(x).expect("f64 converts");
        let rise_at_centroid = self.surface.centroid.map(t).dot(dn);
        let mut second = self.surface_second_raw.map(t) * rise_at_centroid;
        for (&[i, j, k], &value) in THIRD.iter().zip(&self.surface_third) {
            // Each distinct ordering of (i, j, k) contributes to the (row, column) pair
            // it names, once.
            for (row, column, along) in distinct_orderings(i, j, k) {
                second[(row, column)] -= t(value) * dn[along];
            }
        }
        let volume = self.properties.volume;
        let com = self.properties.com.map(t);
        let shift = self.com_turn(dn);
        let central = second - (shift * com.transpose() + com * shift.transpose()) * t(volume);
        let density = t(self.properties.mass / volume);
        (Matrix3::identity() * central.trace() - central) * density
    }
}

/// The (row, column, contracted index) of every distinct permutation of (i, j, k).
fn distinct_orderings(i: usize, j: usize, k: usize) -> Vec<(usize, usize, usize)> {
    let mut all = vec![(i, j, k), (i, k, j), (j, i, k), (j, k, i), (k, i, j), (k, j, i)];
    all.sort_unstable();
    all.dedup();
    all
}

/// Relative volume tolerance of [`TankShape::level_plane`]: the root search stops when
/// the volume is within this fraction of the tank's capacity (its rounding is ~1e-16).
const LEVEL_VOLUME_TOLERANCE: f64 = 1e-14;

/// Iterations the level search may take; safeguarded Newton converges quadratically
/// from a warm start (two or three steps), and 100 halvings of a bracket would reach
/// rounding anyway.
const LEVEL_MAX_ITERATIONS: usize = 200;

/// Below this |(n_y, n_z)| the plane is taken as normal to the tank axis: the surface is
/// a whole section, which slicing across the axis cannot integrate.
const AXIAL_NORMAL: f64 = 1e-12;

impl TankShape {
    /// Mass properties of liquid of `density` filling the tank on the side n·p ≤ d of
    /// `plane`. An empty side gives zero volume and a NaN centre of mass.
    pub fn liquid_below(
        &self,
        plane: &Plane,
        density: f64,
    ) -> Result<MassProperties, GeometryError> {
        Ok(self.liquid_and_surface_below(plane, density)?.properties)
    }

    /// As [`TankShape::liquid_below`], with the free surface's area moments.
    pub fn liquid_and_surface_below(
        &self,
        plane: &Plane,
        density: f64,
    ) -> Result<LiquidBelow, GeometryError> {
        self.validate()?;
        check_plane(plane)?;
        check_density(density)?;
        let moments = self.moments_below(plane, DEFAULT_QUADRATURE_POINTS);
        Ok(LiquidBelow::from_moments(&moments, density))
    }

    /// The free surface of `volume` \[m³\] of liquid at rest under an effective gravity
    /// along −`up`: the plane normal to `up` that holds that volume. `guess`, a previous
    /// offset, only shortens the search.
    pub fn level_plane(
        &self,
        up: &Vector3<f64>,
        volume: f64,
        guess: Option<f64>,
    ) -> Result<Plane, GeometryError> {
        Ok(self.level_moments(up, volume, guess)?.0)
    }

    /// As [`TankShape::level_plane`], with the liquid of `density` under the plane and
    /// its free surface, from the search's last evaluation.
    pub fn level_liquid(
        &self,
        up: &Vector3<f64>,
        volume: f64,
        guess: Option<f64>,
        density: f64,
    ) -> Result<(Plane, LiquidBelow), GeometryError> {
        check_density(density)?;
        let (plane, moments) = self.level_moments(up, volume, guess)?;
        Ok((plane, LiquidBelow::from_moments(&moments, density)))
    }

    /// The level plane and the moments below it.
    fn level_moments(
        &self,
        up: &Vector3<f64>,
        volume: f64,
        guess: Option<f64>,
    ) -> Result<(Plane, Moments), GeometryError> {
        self.validate()?;
        let norm = up.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(GeometryError::InvalidGravity(norm));
        }
        let capacity = self.capacity();
        if !(volume > 0.0 && volume <= capacity) {
            return Err(GeometryError::InvalidFill(volume / capacity));
        }
        let normal = up / norm;
        let moments =
            |offset: f64| self.moments_below(&Plane { normal, offset }, DEFAULT_QUADRATURE_POINTS);
        let reach = self.bounding_radius();
        let (offset, moments) =
            newton_root(moments, volume, -reach, reach, guess, LEVEL_VOLUME_TOLERANCE * capacity);
        Ok((Plane { normal, offset }, moments))
    }

    /// The volume and free-surface moments below `plane` with `points` Gauss points per
    /// piece.
    pub(super) fn moments_below(&self, plane: &Plane, points: usize) -> Moments {
        let mut cuts = self.axial_breaks(plane);
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let sliced: Moments = cuts
            .windows(2)
            .filter(|piece| piece[1] > piece[0])
            .map(|piece| {
                smoothstep_integral(points, piece[0], piece[1], |x| self.section(plane, x))
            })
            .sum();
        let n = plane.normal;
        if n.y.hypot(n.z) >= AXIAL_NORMAL {
            return sliced;
        }
        // The surface is the whole section at x = d/n_x.
        let mut moments = sliced;
        let x = plane.offset / n.x;
        let section = self.section_at(&Vector2::zeros(), 1.0, x).area;
        moments.fixed_rows_mut::<10>(10).copy_from(&section.swept_at(x));
        moments.fixed_rows_mut::<10>(20).copy_from(&section.whole_third_at(x));
        moments
    }

    /// What the section at x adds per unit length: its wetted area's moments (weighted
    /// by x for the x-moments) and its chord's, per unit length of the surface's
    /// projection on the axis.
    fn section(&self, plane: &Plane, x: f64) -> Moments {
        let n = plane.normal;
        let across = Vector2::new(n.y, n.z);
        // The line across the section: across·(y, z) ≤ offset_here.
        let cut = self.section_at(&across, plane.offset - n.x * x, x);
        let mut moments = Moments::zeros();
        moments.fixed_rows_mut::<10>(0).copy_from(&cut.area.swept_at(x));
        let norm = across.norm();
        if norm >= AXIAL_NORMAL {
            moments.fixed_rows_mut::<10>(10).copy_from(&(cut.chord.swept_at(x) / norm));
            moments.fixed_rows_mut::<10>(20).copy_from(&(cut.chord.third_at(x) / norm));
        }
        moments
    }

    /// The section at x cut by across·(y, z) ≤ offset.
    fn section_at(&self, across: &Vector2<f64>, offset: f64, x: f64) -> SectionCut {
        match *self {
            TankShape::Box { width, height, .. } => {
                rectangle_below(0.5 * width, 0.5 * height, across, offset)
            }
            _ => match self.section_radius(x) {
                Some(radius) => disc_below(radius, across, offset),
                None => SectionCut::default(),
            },
        }
    }

    /// Radius of a round tank's section at x (None beyond the heads).
    fn section_radius(&self, x: f64) -> Option<f64> {
        match *self {
            TankShape::Cylinder { radius, length } => (x.abs() <= 0.5 * length).then_some(radius),
            TankShape::EllipsoidalEnds { radius, length, head_length } => {
                let beyond = (x.abs() - 0.5 * length).max(0.0) / head_length;
                (beyond <= 1.0).then(|| radius * (1.0 - beyond * beyond).max(0.0).sqrt())
            }
            TankShape::Box { .. } => None,
        }
    }

    /// The x at which the section's moments are not smooth: the tank's ends, the
    /// shell-head joints, and where the plane's line touches the section.
    fn axial_breaks(&self, plane: &Plane) -> Vec<f64> {
        let n = plane.normal;
        let across = n.y.hypot(n.z);
        let d = plane.offset;
        // Where d − n_x x = s (for a touching value s of across·(y, z)).
        let through = |s: f64| (n.x != 0.0).then(|| (d - s) / n.x);
        match *self {
            TankShape::Cylinder { radius, length } => {
                let half = 0.5 * length;
                let touching = [across * radius, -across * radius].map(through);
                within(&[-half, half], touching.into_iter().flatten(), -half, half)
            }
            TankShape::Box { length, width, height } => {
                let half = 0.5 * length;
                let corners = [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
                    .map(|(sy, sz)| through(n.y * sy * 0.5 * width + n.z * sz * 0.5 * height));
                within(&[-half, half], corners.into_iter().flatten(), -half, half)
            }
            TankShape::EllipsoidalEnds { radius, length, head_length } => {
                let (half, a) = (0.5 * length, head_length);
                let shell = [across * radius, -across * radius].map(through);
                let mut breaks = within(
                    &[-half - a, -half, half, half + a],
                    shell.into_iter().flatten(),
                    -half,
                    half,
                );
                for side in [1.0, -1.0] {
                    let tips = head_touchings(side * n.x, across, d - side * n.x * half, radius, a);
                    breaks.extend(tips.into_iter().map(|u| side * (half + u)));
                }
                breaks
            }
        }
    }

    /// Radius of a sphere about the tank centre that holds the tank.
    fn bounding_radius(&self) -> f64 {
        match *self {
            TankShape::Cylinder { radius, length } => radius.hypot(0.5 * length),
            TankShape::EllipsoidalEnds { radius, length, head_length } => {
                radius.hypot(0.5 * length) + head_length
            }
            TankShape::Box { length, width, height } => {
                0.5 * Vector3::new(length, width, height).norm()
            }
        }
    }
}

/// `fixed` and the `candidates` inside [lo, hi].
fn within(fixed: &[f64], candidates: impl Iterator<Item = f64>, lo: f64, hi: f64) -> Vec<f64> {
    let mut breaks = fixed.to_vec();
    breaks.extend(candidates.filter(|x| x.is_finite() && *x > lo && *x < hi));
    breaks
}

/// Where, in a head's axial coordinate u ∈ (0, a) beyond the shell, the line
/// across·(y, z) = d' − n_x u touches the head's section of radius R √(1 − u²/a²):
/// (d' − n_x u)² = across² R² (1 − u²/a²), a quadratic in u.
fn head_touchings(n_x: f64, across: f64, d: f64, radius: f64, a: f64) -> Vec<f64> {
    let k = across * radius;
    let qa = n_x * n_x + k * k / (a * a);
    let qb = -2.0 * d * n_x;
    let qc = d * d - k * k;
    let discriminant = qb * qb - 4.0 * qa * qc;
    if qa <= 0.0 || discriminant < 0.0 {
        return Vec::new();
    }
    let root = discriminant.sqrt();
    [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)]
        .into_iter()
        .filter(|u| *u > 0.0 && *u < a)
        .collect()
}

/// ∫_a^b f dx by Gauss–Legendre in τ ∈ [0, 1] with x = a + (b − a)(3τ² − 2τ³), whose
/// zero slope at both ends smooths the integrand's algebraic onset there.
fn smoothstep_integral(points: usize, a: f64, b: f64, f: impl Fn(f64) -> Moments) -> Moments {
    integrate(points, 0.0, 1.0, |tau| {
        let step = tau * tau * (3.0 - 2.0 * tau);
        let slope = 6.0 * tau * (1.0 - tau);
        f(a + (b - a) * step) * ((b - a) * slope)
    })
}

/// Area moments of the wetted part of a section about the tank axis: A, ∫y, ∫z, ∫y²,
/// ∫z², ∫yz.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct AreaMoments {
    area: f64,
    y: f64,
    z: f64,
    yy: f64,
    zz: f64,
    yz: f64,
}

/// The free surface's chord across a section: the segment `midpoint` ± ℓ/2 `direction`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Chord {
    length: f64,
    midpoint: Vector2<f64>,
    direction: Vector2<f64>,
}

/// A section cut by the plane's line: the wetted area and the chord on the line.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct SectionCut {
    area: AreaMoments,
    chord: Chord,
}

/// The ten moments (V or A, ∫p, ∫p pᵀ as xx, yy, zz, xy, xz, yz) a section at x adds
/// per unit length, from its area moments in (y, z).
#[allow(clippy::too_many_arguments)]
fn swept(x: f64, a: f64, y: f64, z: f64, yy: f64, zz: f64, yz: f64) -> SVector<f64, 10> {
    SVector::<f64, 10>::from_column_slice(&[a, x * a, y, z, x * x * a, yy, zz, x * y, x * z, yz])
}

impl AreaMoments {
    fn swept_at(&self, x: f64) -> SVector<f64, 10> {
        swept(x, self.area, self.y, self.z, self.yy, self.zz, self.yz)
    }

    /// The third moments of a whole section at x, symmetric in y and z (the odd
    /// moments in y, z vanish): a surface normal to the tank axis.
    fn whole_third_at(&self, x: f64) -> SVector<f64, 10> {
        SVector::<f64, 10>::from_fn(|n, _| match THIRD[n] {
            [0, 0, 0] => x * x * x * self.area,
            [0, 1, 1] => x * self.yy,
            [0, 1, 2] => x * self.yz,
            [0, 2, 2] => x * self.zz,
            _ => 0.0,
        })
    }
}

impl Chord {
    /// ∫ pᵢpⱼpₖ dv over the chord, p = a + v b with a = (x, q̄), b = (0, t):
    /// ℓ aᵢaⱼaₖ + ℓ³/12 (aᵢbⱼbₖ + bᵢaⱼbₖ + bᵢbⱼaₖ) (the odd powers of v vanish).
    fn third_at(&self, x: f64) -> SVector<f64, 10> {
        let l = self.length;
        let a = [x, self.midpoint.x, self.midpoint.y];
        let b = [0.0, self.direction.x, self.direction.y];
        let spread = l * l * l / 12.0;
        SVector::<f64, 10>::from_fn(|n, _| {
            let [i, j, k] = THIRD[n];
            l * a[i] * a[j] * a[k]
                + spread * (a[i] * b[j] * b[k] + b[i] * a[j] * b[k] + b[i] * b[j] * a[k])
        })
    }

    /// The chord's line moments: ∫dv = ℓ, ∫q dv = ℓ q̄, ∫q qᵀ dv = ℓ q̄ q̄ᵀ + ℓ³/12 t tᵀ.
    fn swept_at(&self, x: f64) -> SVector<f64, 10> {
        let (l, q, t) = (self.length, self.midpoint, self.direction);
        let spread = l * l * l / 12.0;
        swept(
            x,
            l,
            l * q.x,
            l * q.y,
            l * q.x * q.x + spread * t.x * t.x,
            l * q.y * q.y + spread * t.y * t.y,
            l * q.x * q.y + spread * t.x * t.y,
        )
    }
}

/// The part of the disc |(y, z)| ≤ r with across·(y, z) ≤ offset.
///
/// In the line's own axes (u along across, v along the line) the segment spans
/// u ∈ [−r, c], c = offset/|across|; with u = −r cos φ it subtends φ ∈ [0, α],
/// cos α = −c/r, and A = r²(α − sin α cos α), ∫u = −⅔ r³ sin³α,
/// ∫u² = r⁴/4 (α − sin 4α/4), ∫v² = ⅔ r⁴ (3α/8 − sin 2α/4 + sin 4α/32); ∫v and ∫uv
/// vanish by symmetry. The chord at u = c is 2 r sin α long.
fn disc_below(r: f64, across: &Vector2<f64>, offset: f64) -> SectionCut {
    let norm = across.norm();
    let cos_alpha =
        if norm > 0.0 { (-offset / (norm * r)).clamp(-1.0, 1.0) } else { offset_side(offset) };
    let alpha = cos_alpha.acos();
    // sin α ≥ 0 on [0, π]; the multiple angles by identities, which saves three sines
    // per section (the level search's cost is these sections).
    let sin_alpha = ((1.0 - cos_alpha) * (1.0 + cos_alpha)).sqrt();
    let sin_2 = 2.0 * sin_alpha * cos_alpha;
    let sin_4 = 2.0 * sin_2 * (1.0 - 2.0 * sin_alpha * sin_alpha);
    let r2 = r * r;
    let area = r2 * (alpha - sin_alpha * cos_alpha);
    let first_u = -2.0 / 3.0 * r2 * r * sin_alpha.powi(3);
    let second_u = 0.25 * r2 * r2 * (alpha - sin_4 / 4.0);
    let second_v = 2.0 / 3.0 * r2 * r2 * (0.375 * alpha - sin_2 / 4.0 + sin_4 / 32.0);
    // The line's axes: u along m = across/|across| (any unit m when the line is absent).
    let m = if norm > 0.0 { across / norm } else { Vector2::new(0.0, 1.0) };
    let area = AreaMoments {
        area,
        y: m.x * first_u,
        z: m.y * first_u,
        yy: m.x * m.x * second_u + m.y * m.y * second_v,
        zz: m.y * m.y * second_u + m.x * m.x * second_v,
        yz: m.x * m.y * (second_u - second_v),
    };
    let chord = Chord {
        length: 2.0 * r * sin_alpha,
        midpoint: m * (-r * cos_alpha),
        direction: Vector2::new(-m.y, m.x),
    };
    SectionCut { area, chord }
}

/// cos α of a section the plane does not cross: 1 (empty) or −1 (full).
fn offset_side(offset: f64) -> f64 {
    if offset >= 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// The part of the rectangle |y| ≤ w, |z| ≤ h with across·(y, z) ≤ offset: the
/// rectangle clipped by the half-plane (a convex polygon), integrated by Green's
/// theorem, and the line's chord through the rectangle.
fn rectangle_below(w: f64, h: f64, across: &Vector2<f64>, offset: f64) -> SectionCut {
    let corners =
        [Vector2::new(w, h), Vector2::new(-w, h), Vector2::new(-w, -h), Vector2::new(w, -h)];
    let area = polygon_moments(&clip(&corners, across, offset));
    let norm = across.norm();
    if norm == 0.0 {
        return SectionCut { area, chord: Chord::default() };
    }
    // The line c m + v t, clipped to |y| ≤ w and |z| ≤ h one coordinate at a time.
    let (m, c) = (across / norm, offset / norm);
    let t = Vector2::new(-m.y, m.x);
    let base = m * c;
    let (mut low, mut high) = (f64::NEG_INFINITY, f64::INFINITY);
    for (start, step, half) in [(base.x, t.x, w), (base.y, t.y, h)] {
        if step == 0.0 {
            if start.abs() > half {
                return SectionCut { area, chord: Chord::default() };
            }
        } else {
            let (a, b) = ((-half - start) / step, (half - start) / step);
            low = low.max(a.min(b));
            high = high.min(a.max(b));
        }
    }
    let length = (high - low).max(0.0);
    let midpoint = if length > 0.0 { base + t * (0.5 * (low + high)) } else { base };
    SectionCut { area, chord: Chord { length, midpoint, direction: t } }
}

/// Sutherland–Hodgman against one half-plane n·p ≤ c.
fn clip(polygon: &[Vector2<f64>], n: &Vector2<f64>, c: f64) -> Vec<Vector2<f64>> {
    let mut clipped = Vec::with_capacity(polygon.len() + 1);
    for (i, p) in polygon.iter().enumerate() {
        let q = polygon[(i + 1) % polygon.len()];
        let (sp, sq) = (n.dot(p) - c, n.dot(&q) - c);
        if sp <= 0.0 {
            clipped.push(*p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            clipped.push(p + (q - p) * (sp / (sp - sq)));
        }
    }
    clipped
}

/// Area moments of a counter-clockwise polygon by Green's theorem, edge by edge with
/// cross = y_i z_{i+1} − y_{i+1} z_i.
fn polygon_moments(vertices: &[Vector2<f64>]) -> AreaMoments {
    let mut m = AreaMoments::default();
    for (i, p) in vertices.iter().enumerate() {
        let q = vertices[(i + 1) % vertices.len()];
        let cross = p.x * q.y - q.x * p.y;
        m.area += cross / 2.0;
        m.y += cross * (p.x + q.x) / 6.0;
        m.z += cross * (p.y + q.y) / 6.0;
        m.yy += cross * (p.x * p.x + p.x * q.x + q.x * q.x) / 12.0;
        m.zz += cross * (p.y * p.y + p.y * q.y + q.y * q.y) / 12.0;
        m.yz += cross * (2.0 * p.x * p.y + p.x * q.y + q.x * p.y + 2.0 * q.x * q.y) / 24.0;
    }
    m
}

/// ∫p pᵀ of ten moments as `swept` orders them.
fn symmetric(s: &[f64]) -> Matrix3<f64> {
    #[rustfmt::skip]
    let second = Matrix3::new(
        s[4], s[7], s[8],
        s[7], s[5], s[9],
        s[8], s[9], s[6],
    );
    second
}

/// The measure (V or A), centroid and central second moment ∫(p − p̄)(p − p̄)ᵀ of ten
/// moments as `swept` orders them, by the parallel-axis shift.
fn centred(s: &[f64]) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let measure = s[0];
    let centroid = Vector3::new(s[1], s[2], s[3]) / measure;
    (measure, centroid, symmetric(s) - centroid * centroid.transpose() * measure)
}

/// Mass, centre of mass and central inertia from the volume moments.
fn mass_properties(s: &Moments, density: f64) -> MassProperties {
    let (volume, com, second) = centred(&s.as_slice()[..10]);
    let inertia = Matrix3::identity() * second.trace() - second;
    MassProperties { volume, mass: density * volume, com, inertia: density * inertia }
}

/// The free surface from its area moments (a NaN centroid when the plane misses the
/// tank).
fn free_surface(s: &Moments) -> FreeSurface {
    let (area, centroid, second_moment) = centred(&s.as_slice()[10..20]);
    FreeSurface { area, centroid, second_moment }
}

fn check_plane(plane: &Plane) -> Result<(), GeometryError> {
    let norm = plane.normal.norm();
    if (norm - 1.0).abs() < 1e-9 && plane.offset.is_finite() {
        Ok(())
    } else {
        Err(GeometryError::InvalidPlane { normal_norm: norm, offset: plane.offset })
    }
}

fn check_density(density: f64) -> Result<(), GeometryError> {
    if density.is_finite() && density > 0.0 {
        Ok(())
    } else {
        Err(GeometryError::InvalidDensity(density))
    }
}

/// The offset in [lo, hi] at which the volume below the plane (`moments(offset)[0]`,
/// increasing) is `volume`: Newton with the free surface's area (`[10]`) as the slope,
/// kept inside a bracket that every step narrows and bisected where Newton would leave
/// it or the area vanishes (a plane that misses the tank). Starts from `guess` when it
/// lies inside, else from the middle; stops when the volume is within `tolerance` or
/// the bracket closes, and returns the moments found there.
fn newton_root(
    moments: impl Fn(f64) -> Moments,
    volume: f64,
    lo: f64,
    hi: f64,
    guess: Option<f64>,
    tolerance: f64,
) -> (f64, Moments) {
    let (mut a, mut b) = (lo, hi);
    let mut x = guess.filter(|g| *g > lo && *g < hi).unwrap_or(0.5 * (lo + hi));
    let mut m = moments(x);
    for _ in 0..LEVEL_MAX_ITERATIONS {
        let (excess, area) = (m[0] - volume, m[10]);
        if excess.abs() <= tolerance || b - a <= f64::EPSILON * (a.abs() + b.abs()) {
            break;
        }
        if excess < 0.0 {
            a = x;
        } else {
            b = x;
        }
        let newton = x - excess / area;
        x = if area > 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
        m = moments(x);
    }
    (x, m)
}
