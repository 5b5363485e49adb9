//! Assembly of the train on [`dynamics::multibody`]: per car 7 bodies (car body with
//! its payload, two truck frames, four wheelsets), 32 spring-dampers, two yaw dampers,
//! four wheel/rail contacts and, when braking, four brakes; the couplers between cars;
//! the trajectory constraint of the lead car.
//!
//! The reference pose is the hand-calculated static equilibrium on level tangent
//! track ([`CarParams::static_loads`]): every vertical spring is preloaded with its
//! share of the weight above it (l₀ = W/k, so that F = kδ = −W at δ = −l₀), every
//! wheelset rests at the height where Hertz's normal forces carry its load
//! ([`RestingWheelset`]), and every other element is unloaded. Each car starts on
//! level tangent track (checked), so the pose is exact; a curve ahead is met in motion.
//!
//! Suspension (railcar.md 1.3, [`CarParams`]):
//! - primary, per axle end at ± the primary spacing on the axle line: x, y, z elements
//!   between wheelset and truck frame, axes fixed in the frame. The points lie on the
//!   spin axis, so the wheelset spins freely; its other five freedoms are held (x lines
//!   at both ends: x and yaw; y: lateral; z at both ends: bounce and roll);
//! - secondary, per truck: one x and one y element at the truck centre with both sides'
//!   stiffness, and a z element per side, between frame and car body, axes fixed in the
//!   body: the truck yaws freely under the body (the bolster's revolute joint of the
//!   thesis) but for the yaw damper; its pitch is held by the primaries.

use std::sync::Arc;

use dynamics::multibody::{
    from_axis_angle, rotation, Body, BodyId, BodyMotion, ForceElement, Multibody,
};
use dynamics::port::Wrench;
use dynamics::State;
use nalgebra::{Matrix3, Vector3, Vector4};

use super::brake::{BrakeElement, BrakeParams};
use super::geometry::{Layout, WheelRail};
use super::maneuver::Maneuver;
use super::params::{CarParams, STANDARD_GRAVITY};
use super::profile::Profile;
use super::system::{RailSystem, StationDriver};
use super::track::Track;
use super::wheelset::{ContactParams, RestingWheelset, WheelsetContact};

/// The coupler between two cars: linear spring-damper between the pulling faces, no
/// slack (thesis Sec. 3.6.2.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CouplerParams {
    /// Stiffness [N/m] (300 MN/m, thesis).
    pub stiffness: f64,
    /// Damping [N·s/m] (200 kN·s/m, thesis).
    pub damping: f64,
}

impl Default for CouplerParams {
    fn default() -> CouplerParams {
        CouplerParams { stiffness: 300e6, damping: 200e3 }
    }
}

/// Everything the train is built from.
#[derive(Clone, Debug)]
pub struct TrainParams {
    /// The cars from the front (1 or 2 in the thesis; any number works).
    pub cars: Vec<CarParams>,
    pub layout: Layout,
    pub contact: ContactParams,
    pub wheel: Arc<Profile>,
    pub rail: Arc<Profile>,
    pub track: Arc<Track>,
    /// Station of the lead car's centre at t = 0 [m] (railcar.md K4: 15 m).
    pub start: f64,
    pub maneuver: Maneuver,
    /// The brakes (applied only in the braking maneuver).
    pub brakes: BrakeParams,
    pub coupler: CouplerParams,
}

/// The bodies and elements of one car.
#[derive(Clone, Debug)]
pub struct Car {
    pub params: CarParams,
    pub body: BodyId,
    /// Lead and rear truck frames.
    pub trucks: [BodyId; 2],
    /// Wheelsets from the front.
    pub wheelsets: [BodyId; 4],
    /// Index of each wheelset's contact in [`RailSystem::wheelsets`].
    pub contacts: [usize; 4],
    /// Copies of the brake elements (empty unless braking), to read the brake force.
    pub brakes: Vec<BrakeElement>,
    /// Tank origin from the car body's centre of mass, body frame [m].
    pub tank_offset: Vector3<f64>,
    /// The car body's centre of mass (with a rigid payload) in the car frame [m].
    pub centre_of_mass: Vector3<f64>,
    /// Hand-calculated static wheel loads [N], wheelsets from the front, left then right.
    pub static_wheel_loads: [f64; 8],
    /// Rolling radius of the wheels in the reference pose [m].
    pub rolling_radius: f64,
}

/// The assembled train.
pub struct Train {
    pub system: RailSystem,
    pub cars: Vec<Car>,
    /// Spring index of the coupler behind car i.
    pub couplers: Vec<usize>,
    pub params: TrainParams,
}

/// Viscous damping of the yaw between a truck frame and the car body, about the body's
/// vertical axis: T = −c (ω_frame − ω_body)·z on the frame, the opposite on the body.
#[derive(Clone, Debug)]
pub struct YawDamper {
    pub frame: BodyId,
    pub body: BodyId,
    pub damping: f64,
}

impl ForceElement for YawDamper {
    fn bodies(&self) -> [BodyId; 2] {
        [self.frame, self.body]
    }

    fn wrench(&mut self, _t: f64, m: &[BodyMotion; 2]) -> [Wrench; 2] {
        let z = (rotation(&m[1].p) * Vector3::z()).normalize();
        let torque = z * (-self.damping * (m[0].w - m[1].w).dot(&z));
        let force = Vector3::zeros();
        [Wrench { force, torque }, Wrench { force, torque: -torque }]
    }
}

/// The car's frame on the track: origin and rotation at a station of level tangent.
struct Placement {
    origin: Vector3<f64>,
    rotation: Matrix3<f64>,
    quat: Vector4<f64>,
    /// Inward rail cants there (left, right) [rad].
    cant: [f64; 2],
}

impl Placement {
    fn world(&self, p: Vector3<f64>) -> Vector3<f64> {
        self.origin + self.rotation * p
    }
}

impl Train {
    /// Builds the train in its reference pose; fails with a message naming what does
    /// not fit (a car not on level tangent track, a profile pair that finds no rest).
    pub fn new(params: TrainParams) -> Result<Train, String> {
        if params.cars.is_empty() {
            return Err("a train needs at least one car".into());
        }
        params.maneuver.validate().map_err(|e| format!("maneuver: {e}"))?;
        let cants: Vec<f64> = params.track.points().iter().flat_map(|p| p.cant).collect();
        let pair = Arc::new(WheelRail::new(
            params.wheel.clone(),
            params.rail.clone(),
            params.layout,
            &cants,
        )?);
        let mut system = RailSystem::new(Multibody::new(Vector3::new(0.0, 0.0, -STANDARD_GRAVITY)));
        let mut cars = Vec::new();
        let mut station = params.start;
        for (i, car) in params.cars.iter().enumerate() {
            if i > 0 {
                station -= 0.5 * (params.cars[i - 1].length + car.length);
            }
            let place = placement(&params.track, station, car.length, i)?;
            let built = build_car(&mut system, car, &place, &pair, &params, i)?;
            cars.push(built);
        }
        let couplers = couple(&mut system.mb, &params, &cars);
        // The constraint holds the body's centre of mass, ahead of the car's centre by
        // its offset (a payload off centre).
        if let Some(s) = params.maneuver.station(params.start + cars[0].centre_of_mass.x) {
            system.drivers.push(StationDriver {
                body: cars[0].body,
                track: params.track.clone(),
                station: s,
            });
        }
        Ok(Train { system, cars, couplers, params })
    }

    /// The reference pose moving at the maneuver's initial speed along the track, every
    /// wheelset rolling freely, at t = 0 (not yet made consistent: see
    /// [`dynamics::GeneralizedAlpha::initialize`]).
    pub fn initial_state(&self) -> State {
        let mb = &self.system.mb;
        let q = mb.reference_q();
        let speed = self.params.maneuver.initial_speed();
        let frame = self.params.track.frame(self.params.start);
        let (t, axle) = (frame.tangent(), frame.normal());
        let mut motion = vec![(t * speed, Vector3::zeros()); mb.n_bodies()];
        for car in &self.cars {
            for w in car.wheelsets {
                motion[w.0].1 = axle * (speed / car.rolling_radius);
            }
        }
        let v = mb.velocities(&q, &motion);
        State::new(0.0, &q, &v, dynamics::System::n_c(&self.system))
    }
}

/// Where car `i` sits: its centre at `station`, the track level and straight over its
/// length.
fn placement(track: &Track, station: f64, length: f64, i: usize) -> Result<Placement, String> {
    let (a, b) = (station - 0.5 * length, station + 0.5 * length);
    if a < 0.0 || b > track.length() {
        return Err(format!(
            "car {} from station {a:.2} to {b:.2} m is not on the track (0 to {:.2} m)",
            i + 1,
            track.length()
        ));
    }
    for s in [a, station, b] {
        let f = track.frame(s);
        if f.curvature != 0.0 || f.superelevation != 0.0 || f.tangent().z.abs() > 1e-12 {
            return Err(format!(
                "car {} must start on level tangent track; at station {s:.2} m the curvature is \
                 {:.3e} 1/m, the superelevation {:.4} m",
                i + 1,
                f.curvature,
                f.superelevation
            ));
        }
    }
    let f = track.frame(station);
    let heading = f.tangent().y.atan2(f.tangent().x);
    let quat = from_axis_angle(&Vector3::z(), heading);
    Ok(Placement { origin: f.origin, rotation: f.rotation, quat, cant: f.cant })
}

fn body(name: String, mass: f64, inertia: Matrix3<f64>) -> Body {
    Body { name, mass, inertia }
}

/// Adds car `i`'s bodies, suspension and contacts.
fn build_car(
    sys: &mut RailSystem,
    car: &CarParams,
    place: &Placement,
    pair: &Arc<WheelRail>,
    params: &TrainParams,
    i: usize,
) -> Result<Car, String> {
    let g = STANDARD_GRAVITY;
    let (trucks_load, wheel_loads) = car.static_loads();
    // The wheelsets of a truck carry equal loads; a payload off centre loads the trucks
    // unequally, so each truck's wheelsets rest at their own height.
    let mut rests = Vec::new();
    for t in 0..2 {
        let rest = RestingWheelset::solve(
            pair,
            &params.contact,
            2.0 * wheel_loads[4 * t],
            0.0,
            0.0,
            place.cant,
        )
        .map_err(|e| format!("car {}: {e}", i + 1))?;
        rests.push(rest);
    }
    let rolling_radius =
        rests[0].contacts[0][0].map_or(pair.layout.wheel_radius, |c| c.0.rolling_radius);
    let (mb_mass, centre, inertia) = car.body_composite();
    let mb = &mut sys.mb;
    let name = |what: &str| format!("car {} {what}", i + 1);
    let car_body =
        mb.add_body(body(name("body"), mb_mass, inertia), place.world(centre), place.quat);
    let (l, a) = (car.truck_half_spacing, car.half_wheelbase);
    let (ws_mass, ws_inertia) = car.wheelset_body();
    let mut trucks = [car_body; 2];
    let mut wheelsets = [car_body; 4];
    let mut contacts = [0; 4];
    let dir = |k: usize| place.rotation * Vector3::ith(k, 1.0);
    for (t, xt) in [l, -l].into_iter().enumerate() {
        let frame_pos = Vector3::new(xt, 0.0, car.truck_frame.pos.z);
        let jf = Matrix3::from_diagonal(&car.truck_frame.inertia);
        let frame = mb.add_body(
            body(name(&format!("truck {}", t + 1)), car.truck_frame.mass, jf),
            place.world(frame_pos),
            place.quat,
        );
        trucks[t] = frame;
        // Secondary: x and y at the centre with both sides' stiffness, z per side.
        let s = &car.secondary;
        let centre_point = place.world(Vector3::new(xt, 0.0, car.secondary_height));
        for k in 0..2 {
            mb.spring_damper(
                (frame, centre_point),
                (car_body, centre_point),
                (car_body, dir(k)),
                2.0 * s.stiffness[k],
                2.0 * s.damping[k],
                0.0,
            );
        }
        let side_load = 0.5 * trucks_load[t];
        for y in [car.secondary_half_spacing, -car.secondary_half_spacing] {
            let p = place.world(Vector3::new(xt, y, car.secondary_height));
            mb.spring_damper(
                (frame, p),
                (car_body, p),
                (car_body, dir(2)),
                s.stiffness[2],
                s.damping[2],
                side_load / s.stiffness[2],
            );
        }
        mb.add_force(Box::new(YawDamper { frame, body: car_body, damping: car.yaw_damping }));
        // Wheelsets and the primary suspension.
        let primary_load = 0.25 * (trucks_load[t] + car.truck_frame.mass * g);
        let rest = &rests[t];
        for (w, xw) in [xt + a, xt - a].into_iter().enumerate() {
            let k = 2 * t + w;
            let centre_w = place.world(Vector3::new(xw, 0.0, rest.height));
            let jw = Matrix3::from_diagonal(&ws_inertia);
            let ws = mb.add_body(
                body(name(&format!("wheelset {}", k + 1)), ws_mass, jw),
                centre_w,
                place.quat,
            );
            wheelsets[k] = ws;
            let p = &car.primary;
            for y in [car.primary_half_spacing, -car.primary_half_spacing] {
                let point = place.world(Vector3::new(xw, y, rest.height));
                for c in 0..3 {
                    let l0 = if c == 2 { primary_load / p.stiffness[2] } else { 0.0 };
                    mb.spring_damper(
                        (ws, point),
                        (frame, point),
                        (frame, dir(c)),
                        p.stiffness[c],
                        p.damping[c],
                        l0,
                    );
                }
            }
            contacts[k] = sys.wheelsets.len();
            sys.wheelsets.push(WheelsetContact {
                body: ws,
                name: name(&format!("wheelset {}", k + 1)),
                pair: pair.clone(),
                track: params.track.clone(),
                params: params.contact,
                damping_mass: 0.5 * ws_mass,
            });
        }
    }
    let brakes = add_brakes(&mut sys.mb, car, params, i, &wheelsets, &trucks, rolling_radius);
    Ok(Car {
        params: car.clone(),
        body: car_body,
        trucks,
        wheelsets,
        contacts,
        brakes,
        tank_offset: car.tank_origin - centre,
        centre_of_mass: centre,
        static_wheel_loads: wheel_loads,
        rolling_radius,
    })
}

/// The brakes of car `i` when the maneuver brakes and the system brakes this car.
fn add_brakes(
    mb: &mut Multibody,
    car: &CarParams,
    params: &TrainParams,
    i: usize,
    wheelsets: &[BodyId; 4],
    trucks: &[BodyId; 2],
    radius: f64,
) -> Vec<BrakeElement> {
    let Maneuver::Braking { .. } = params.maneuver else { return Vec::new() };
    let Some(delay) = params.brakes.delay(i, car.length) else { return Vec::new() };
    wheelsets
        .iter()
        .enumerate()
        .map(|(k, &w)| {
            let e = BrakeElement {
                wheelset: w,
                frame: trucks[k / 2],
                law: params.brakes,
                car_mass: car.gross_mass(),
                gravity: STANDARD_GRAVITY,
                delay,
                radius,
                wheelsets: 4.0,
            };
            mb.add_force(Box::new(e.clone()));
            e
        })
        .collect()
}

/// Couplers between consecutive cars: from car i+1's front face to car i's rear face,
/// along car i's x axis, free length 0 (the faces touch in the reference pose). The
/// spring's force kδ + cδ̇ is then the tension.
fn couple(mb: &mut Multibody, params: &TrainParams, cars: &[Car]) -> Vec<usize> {
    let mut out = Vec::new();
    for i in 0..cars.len().saturating_sub(1) {
        let (front, back) = (&cars[i], &cars[i + 1]);
        let r = mb.reference_q();
        let o = 7 * front.body.0;
        let p = Vector4::new(r[o + 3], r[o + 4], r[o + 5], r[o + 6]);
        let rot = rotation(&p);
        let centre = Vector3::new(r[o], r[o + 1], r[o + 2])
            - rot * (front.params.tank_origin - front.tank_offset);
        let face = centre
            + rot * Vector3::new(-0.5 * front.params.length, 0.0, front.params.coupler_height);
        let c = &params.coupler;
        out.push(mb.spring_damper(
            (back.body, face),
            (front.body, face),
            (front.body, rot * Vector3::x()),
            c.stiffness,
            c.damping,
            0.0,
        ));
    }
    out
}
