//! Parameters of the thesis truck: masses and inertias of Table 2.1, suspension
//! coefficients of Table 2.2, wheelbase 4.064 m and track 1.939 m (Sec. 2.6), and the
//! positions the thesis does not give, *chosen* here with the reason at each field.
//!
//! Frame: x forward, y left, z up, origin on the ground below the front axle centre.

use super::steering::SteeringGeometry;
use crate::tire::TireParams;
use nalgebra::{Matrix3, Vector3};

/// Depth of a half-full horizontal cylinder's liquid centroid below its axis, 4R/(3π)
/// \[m\], for the truck tank's R = 0.83 m.
pub const HALF_FULL_CENTROID: f64 = 4.0 * 0.83 / (3.0 * std::f64::consts::PI);

/// Gravity g [m/s²] of [`dynamics::multibody::Multibody::default`].
pub const STANDARD_GRAVITY: f64 = 9.81;

/// A rigid component: mass m \[kg\], principal moments (I_xx, I_yy, I_zz) [kg·m²] about
/// its own centre of mass on axes parallel to the vehicle's, and the position of that
/// centre of mass \[m\] in the reference pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub mass: f64,
    pub inertia: Vector3<f64>,
    pub pos: Vector3<f64>,
}

impl Point {
    const fn new(mass: f64, inertia: [f64; 3], pos: [f64; 3]) -> Point {
        Point {
            mass,
            inertia: Vector3::new(inertia[0], inertia[1], inertia[2]),
            pos: Vector3::new(pos[0], pos[1], pos[2]),
        }
    }
}

/// Mass, centre of mass and inertia (about that centre, vehicle axes, with the
/// products of inertia of the offsets) of rigidly joined components:
/// J = Σ [J_i + m_i (|d_i|² I − d_i d_iᵀ)], d_i = r_i − r_G.
pub fn composite(parts: &[Point]) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let m: f64 = parts.iter().map(|p| p.mass).sum();
    let g = parts.iter().map(|p| p.pos * p.mass).sum::<Vector3<f64>>() / m;
    let mut j = Matrix3::zeros();
    for p in parts {
        let d = p.pos - g;
        j += Matrix3::from_diagonal(&p.inertia)
            + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * p.mass;
    }
    (m, g, j)
}

/// The truck's data. `Default` is the thesis truck with the rigid-fluid payload.
#[derive(Clone, Debug)]
pub struct TruckParams {
    /// Wheelbase L \[m\], front axle to the rear tandem centre (thesis Sec. 2.6: 4.064 m;
    /// for a tandem the wheelbase is conventionally measured to the tandem centre).
    pub wheelbase: f64,
    /// Track T \[m\] (thesis: 1.939 m): front wheel centres, and rear dual-pair centres.
    pub track: f64,
    /// Tandem spread \[m\] between the two drive axles. *Chosen*: 1.32 m (52 in), the
    /// common US tandem spread (50-54 in; the 52 in spread is the usual bogie of
    /// medium/heavy tandem drives, Gillespie 1992 ch. 1 and maker spec sheets).
    pub tandem_spread: f64,
    /// Dual spacing \[m\] between the inner and outer rear tire centres. *Chosen*:
    /// 0.33 m (13 in), the usual centre-to-centre of 22.5 in duals on 8.25 in rims.
    pub dual_spacing: f64,
    /// Lateral distance \[m\] between the left and right spring-dampers of an axle.
    /// *Chosen*: 1.0 m, leaf springs just outboard of 34 in (0.86 m) frame rails.
    pub spring_track: f64,
    /// Offset e \[m\] of the points of the x and y spring-dampers from the axle end
    /// (the z ones sit at the axle end, at the axle centre height): the left x point
    /// e above, the right one e below; the left y point e ahead, the right one e
    /// behind. *Chosen*: 0.15 m, about a spring-seat height or a hanger offset.
    ///
    /// Why: each element resists one body-fixed direction only, so the six elements
    /// of an axle must have independent lines of action. With all six at the two axle
    /// ends the two y lines coincide and the axle's wind-up (rotation about y) has no
    /// stiffness at all: the front axle, whose tie rod puts its centre of mass 7 mm
    /// behind that line, spun up under gravity in the first static test. Lifting both
    /// x points alike only moves the free axis up; the ± offsets give rank 6:
    /// y lines → v_y = ω_z = 0, x lines → v_x = ω_y = 0, z lines → v_z = ω_x = 0.
    /// Wind-up stiffness 2 k_x e² = 5.6e7 N·m/rad. At rest the x and y elements are
    /// unloaded, so the offsets do not change the static loads.
    pub windup_arm: f64,
    /// Cab (with engine and drivetrain: 6804 kg is far above a bare cab). *Chosen*
    /// position x = −1.0 m, z = 1.3 m: the engine sits over and behind the front axle
    /// and the cab behind it; this puts ≈ 6.3 t on the steer axle with the payload,
    /// near a 14,600 lb (6.6 t) steer-axle rating.
    pub cab: Point,
    /// Tank shell. *Chosen* centre x = −4.0 m (4.5 m long 3,000 gal barrel, R ≈ 0.9 m,
    /// from behind the cab at −1.8 m to −6.3 m, centred over the tandem as tankers are
    /// laid out), z = 2.0 m (top of the frame at ≈ 1.05 m plus cradle and radius).
    pub tank: Point,
    /// Frame rails. *Chosen* centre x = −2.4 m (rails from +1.2 m to −6.0 m), z = 0.95 m.
    pub frame: Point,
    /// Rigid-fluid payload (Table 2.1 "Rigid Fluid"), welded to the sprung mass when
    /// `payload` is on. *Chosen* position: the half-full tank's liquid centroid,
    /// 4R/(3π) = 0.352 m below the tank axis (R = 0.83 m, the tank of
    /// `fluid::tank::TankShape::truck`), so that the welded payload and a rigid liquid
    /// FMU in the same tank load the truck alike.
    pub fluid: Point,
    /// Include the rigid-fluid payload.
    pub payload: bool,
    /// Extra vertical load W \[N, downward positive\] on the sprung mass at the tank
    /// origin (`tank.pos`) for the reference pose only: the weight of a liquid that
    /// another model carries (a liquid FMU's initial wrench), so that the truck starts
    /// in equilibrium under it. It adds no mass; the load itself is applied as a force.
    pub static_load: f64,
    /// Front axle beam (Table 2.1), centre at the front wheel-centre height.
    pub front_axle: Point,
    /// Steering knuckle with its tie-rod arm (Table 2.1; one body, as in the thesis),
    /// one per side, on a vertical kingpin at the wheel centre (the thesis's kingpins
    /// are t = 1.939 m apart, the track); its centre of mass on the kingpin. `pos` is
    /// ignored.
    pub knuckle: Point,
    /// Tie rod (Table 2.1), h behind the axle (from `steering`). `pos` is ignored.
    pub tie_rod: Point,
    /// The four-bar Ackermann linkage (Sec. 2.6.2).
    pub steering: SteeringGeometry,
    /// Rear (drive) axle (Table 2.1), one per drive axle; `pos` is ignored.
    pub rear_axle: Point,
    /// Wheel (Table 2.1); spin inertia I_yy. `pos` is ignored.
    pub wheel: Point,
    /// Suspension stiffness (k_x, k_y, k_z) [N/m] of each spring-damper (Table 2.2).
    pub stiffness: Vector3<f64>,
    /// Suspension damping (c_x, c_y, c_z) [N·s/m] of each spring-damper (Table 2.2).
    pub damping: Vector3<f64>,
    /// The brush tire of every wheel.
    pub tire: TireParams,
}

impl Default for TruckParams {
    fn default() -> TruckParams {
        // Axle positions x are overwritten by `axle_x`; z by the static tire deflection.
        TruckParams {
            wheelbase: 4.064,
            track: 1.939,
            tandem_spread: 1.32,
            dual_spacing: 0.33,
            spring_track: 1.0,
            windup_arm: 0.15,
            cab: Point::new(6804.0, [3685.0, 5265.0, 6425.0], [-1.0, 0.0, 1.3]),
            tank: Point::new(1301.0, [567.0, 2324.0, 2299.0], [-4.0, 0.0, 2.0]),
            frame: Point::new(1579.0, [151.0, 3340.0, 3340.0], [-2.4, 0.0, 0.95]),
            fluid: Point::new(
                5464.0,
                [1204.0, 11877.0, 12555.0],
                [-4.0, 0.0, 2.0 - HALF_FULL_CENTROID],
            ),
            payload: true,
            static_load: 0.0,
            front_axle: Point::new(313.0, [797.0, 85.1, 797.0], [0.0, 0.0, 0.0]),
            knuckle: Point::new(86.8, [3.63, 3.43, 5.41], [0.0, 0.0, 0.0]),
            tie_rod: Point::new(25.0, [5.75, 0.0077, 5.75], [0.0, 0.0, 0.0]),
            steering: SteeringGeometry::default(),
            rear_axle: Point::new(410.0, [202.0, 10.6, 202.0], [0.0, 0.0, 0.0]),
            wheel: Point::new(56.7, [4.25, 7.77, 4.25], [0.0, 0.0, 0.0]),
            // Table 2.2: k = 1.25e9, 5e8, 7.5e6 N/m; c = 1e4, 1e4, 5e5 N·s/m (x, y, z).
            stiffness: Vector3::new(1.25e9, 5.0e8, 7.5e6),
            damping: Vector3::new(1.0e4, 1.0e4, 5.0e5),
            tire: TireParams::default(),
        }
    }
}

impl TruckParams {
    /// x \[m\] of the front, first and second drive axle: 0, −(L − s/2), −(L + s/2).
    pub fn axle_x(&self) -> [f64; 3] {
        let (l, s) = (self.wheelbase, self.tandem_spread);
        [0.0, -(l - 0.5 * s), -(l + 0.5 * s)]
    }

    /// Components of the sprung mass (cab, tank, frame rails, and the fluid if on).
    pub fn sprung_parts(&self) -> Vec<Point> {
        let mut parts = vec![self.cab, self.tank, self.frame];
        if self.payload {
            parts.push(self.fluid);
        }
        parts
    }

    /// Unsprung mass \[kg\] of each axle (axle body and its wheels: 2 front, 4 rear).
    pub fn unsprung_mass(&self) -> [f64; 3] {
        let front = self.front_axle.mass + 2.0 * self.knuckle.mass + self.tie_rod.mass;
        let rear = self.rear_axle.mass + 4.0 * self.wheel.mass;
        [front + 2.0 * self.wheel.mass, rear, rear]
    }

    /// Total mass \[kg\].
    pub fn total_mass(&self) -> f64 {
        let sprung: f64 = self.sprung_parts().iter().map(|p| p.mass).sum();
        sprung + self.unsprung_mass().iter().sum::<f64>()
    }

    /// Sprung weight \[N\] on the springs of each axle, by moment balance about the rear
    /// tandem centre x_t = −L: W_f = m_s g (x_G − x_t)/L on the steer axle and the rest
    /// shared equally by the two drive axles (the tandem is statically indeterminate;
    /// the spring preloads below model an equalizing tandem, as the thesis's
    /// "initially compressed" rear springs do).
    pub fn sprung_axle_loads(&self) -> [f64; 3] {
        let (m, g, _) = composite(&self.sprung_parts());
        let (weight, load) = (m * STANDARD_GRAVITY, self.static_load);
        let w = weight + load;
        let moment = weight * (g.x + self.wheelbase) + load * (self.tank.pos.x + self.wheelbase);
        let front = moment / self.wheelbase;
        let rear = 0.5 * (w - front);
        [front, rear, rear]
    }

    /// Hand calculation of the static axle loads \[N\] (sum of that axle's tire normal
    /// forces): sprung share (with the `static_load`) plus the axle's unsprung weight.
    pub fn axle_loads(&self) -> [f64; 3] {
        let s = self.sprung_axle_loads();
        let u = self.unsprung_mass();
        [0, 1, 2].map(|i| s[i] + u[i] * STANDARD_GRAVITY)
    }

    /// Static tire deflection δ = (F_z/K)^(2/3) \[m\] of each axle's tires (F_z = K δ^1.5).
    pub fn tire_deflection(&self) -> [f64; 3] {
        let loads = self.axle_loads();
        let n = [2.0, 4.0, 4.0];
        [0, 1, 2].map(|i| (loads[i] / n[i] / self.tire.radial_stiffness).powf(2.0 / 3.0))
    }
}
