//! A train in motion: the assembled [`Train`], fmu-vehicle's [`Solver`] and the state;
//! stepping with the checks that end a run cleanly (a derailed wheel, a non-finite
//! state), the outputs a rail engineer reads, and the tank port: the tank frame's
//! motion out, the liquid's wrench in.
//!
//! Derailment: a wheel whose tape line has lifted more than [`RailRun::lift_limit`]
//! above its rail is climbing over the flange ([`super::geometry::WheelRail::lift`]);
//! the step ends with [`RailError::Derailment`] naming the wheel, the station and the
//! lift, checked after every step and after a failed one (a climbing wheel is the
//! likeliest reason for Newton to fail).

use dynamics::multibody::rotation;
use dynamics::port::{TankMotion, Wrench};
use dynamics::{Report, State};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3, Vector4};

use super::car::{Train, TrainParams};
#[cfg(doc)]
use super::track::TrackFrame;
use super::wheelset::{PatchForce, WheelsetForces, WheelsetGeometry, SIDES};
use crate::solver::Solver;

/// Lift of a tape line above its rail that ends the run [m]: 5 mm, a fifth of the
/// flange height, where a climbing flange contact has passed its steepest point
/// (the limit of flange-climb tests, EN 14363 [M]).
pub const LIFT_LIMIT: f64 = 5e-3;

/// Why a run cannot go on.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RailError {
    /// The train cannot be built from its parameters.
    #[error("{0}")]
    Build(String),
    /// A wheel climbed over its flange.
    #[error(
        "derailment at t = {t:.3} s: {wheel} lifted {lift_mm:.1} mm above its rail at station \
         {station:.2} m (limit {limit_mm:.1} mm)",
        lift_mm = .lift * 1e3,
        limit_mm = .limit * 1e3
    )]
    Derailment { wheel: String, station: f64, lift: f64, limit: f64, t: f64 },
    /// A wheelset left the track's neighbourhood (the station lookup found no centre
    /// line within a grid cell).
    #[error("at t = {t:.3} s {reason}")]
    OffTrack { reason: String, t: f64 },
    /// Newton failed at the smallest step for another reason.
    #[error("the integrator failed at t = {t:.4} s: {reason}")]
    Integration { t: f64, reason: String },
    /// The state holds a NaN or an infinity.
    #[error("non-finite state at t = {t:.4} s")]
    NonFinite { t: f64 },
}

/// Tread or flange patch of a wheel: normal force N [N] and lateral force [N] (the
/// track-lateral component of the patch's force on the rail, outwards positive).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PatchOutput {
    pub normal: f64,
    pub lateral: f64,
}

/// One wheel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelOutput {
    pub tread: PatchOutput,
    pub flange: PatchOutput,
    /// Vertical force Q on the rail (normal to the track plane, downwards) [N].
    pub vertical: f64,
    /// Lateral force L on the rail (in the track plane, outwards) [N].
    pub lateral: f64,
    /// L/Q [1].
    pub l_over_v: f64,
    /// Wheel unloading ΔQ/Q₀ = (Q₀ − Q)/Q₀ against the static load Q₀ [1].
    pub unloading: f64,
    /// Lift of the tape line above the rail [m].
    pub lift: f64,
}

/// One wheelset: station, lateral displacement and yaw relative to the track.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelsetOutput {
    pub station: f64,
    /// Lateral displacement of the centre from the track centre line, left positive [m].
    pub lateral: f64,
    /// Yaw relative to the track, nose left positive [rad].
    pub yaw: f64,
    /// Left, right.
    pub wheels: [WheelOutput; 2],
}

/// One car.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CarOutput {
    /// Station of the car body's centre of mass [m] and its speed along the track [m/s].
    pub station: f64,
    pub speed: f64,
    /// Lateral offset of the tank origin from the track centre line, in the track
    /// plane, left positive [m].
    pub tank_lateral: f64,
    pub wheelsets: [WheelsetOutput; 4],
    /// Braking force of the car [N] (its wheelsets' torques over r₀).
    pub brake_force: f64,
    /// The track frame at the car's station: its bank [rad] ([`TrackFrame::bank`])
    /// and its orientation quaternion (scalar first, track to world).
    pub track_bank: f64,
    pub track_q: Vector4<f64>,
}

/// The whole train at a state.
#[derive(Clone, Debug, PartialEq)]
pub struct TrainOutput {
    pub t: f64,
    pub cars: Vec<CarOutput>,
    /// Coupler force behind each car but the last, tension positive [N].
    pub couplers: Vec<f64>,
    /// Driving force of the trajectory constraint along the track [N] (0 without one).
    pub traction: f64,
}

/// The train, its integrator and its state.
pub struct RailRun {
    pub train: Train,
    solver: Solver,
    pub state: State,
    /// Tape-line lift that counts as a derailment [m] ([`LIFT_LIMIT`]).
    pub lift_limit: f64,
}

const IDENTITY: Vector4<f64> = Vector4::new(1.0, 0.0, 0.0, 0.0);

impl Train {
    /// The tank frame's motion of car `car` at a state (origin at the tank origin, axes
    /// the car body's).
    pub fn tank_motion(&self, car: usize, s: &State) -> TankMotion {
        let c = &self.cars[car];
        self.system.mb.frame_motion(c.body, &c.tank_offset, &IDENTITY, &s.q, &s.v, &s.vdot)
    }

    /// Applies the liquid's wrench on car `car`'s tank until changed: force [N] and
    /// torque about the tank origin [N·m], world frame (DESIGN.md's port contract).
    pub fn apply_tank_wrench(&mut self, car: usize, wrench: &Wrench) {
        let c = &self.cars[car];
        self.system.mb.set_load(c.body, wrench.force, c.tank_offset, wrench.torque);
    }
}

impl RailRun {
    /// The train of `params` at its initial state, made consistent, with the internal
    /// step `step` [s] and ρ∞ = `rho_inf`.
    pub fn new(params: TrainParams, step: f64, rho_inf: f64) -> Result<RailRun, RailError> {
        let train = Train::new(params).map_err(RailError::Build)?;
        let solver =
            Solver::new(step, rho_inf).map_err(|e| RailError::Build(format!("solver: {e}")))?;
        let state = train.initial_state();
        let mut run = RailRun { train, solver, state, lift_limit: LIFT_LIMIT };
        run.initialize()?;
        Ok(run)
    }

    /// `train` continuing at `state` with `solver`, as it is (a restored FMU state: with
    /// the solver's fresh Jacobian every sub-step, it continues bit for bit like the run
    /// that saved the state, `tests/rail_replay.rs`).
    pub fn resume(train: Train, solver: Solver, state: State) -> RailRun {
        RailRun { train, solver, state, lift_limit: LIFT_LIMIT }
    }

    /// This run (train and integrator) continuing at `state` instead, as
    /// [`RailRun::resume`] would with a fresh integrator (what it keeps between calls
    /// is dropped).
    pub fn continue_from(&mut self, state: &State) {
        self.state.clone_from(state);
        self.solver.invalidate();
    }

    /// Forgets the Newton matrix the integrator keeps: the next sub-step starts from a
    /// fresh one, as after [`RailRun::continue_from`]. With
    /// [`Solver::reusing_jacobian`], called at every communication step's start, a
    /// restored state replays bit for bit.
    pub fn forget_matrix(&mut self) {
        self.solver.invalidate();
    }

    /// The integrator's cumulative counts (sub-steps, Newton iterations, residuals,
    /// factorizations).
    pub fn solver_stats(&self) -> dynamics::Stats {
        self.solver.stats()
    }

    /// Makes the current state consistent (after changing a load, say).
    pub fn initialize(&mut self) -> Result<(), RailError> {
        let t = self.state.t;
        self.solver
            .initialize(&mut self.train.system, &mut self.state)
            .map_err(|e| RailError::Integration { t, reason: dynamics::chain(&e) })?;
        Ok(())
    }

    /// Integrates to `t_end` [s], then checks the state (see the module doc).
    pub fn advance_to(&mut self, t_end: f64) -> Result<Report, RailError> {
        let result = self.solver.integrate_to(&mut self.train.system, &mut self.state, t_end);
        // A failed step leaves the state at the last accepted sub-step: check it first.
        self.check()?;
        result.map_err(|e| RailError::Integration { t: self.state.t, reason: dynamics::chain(&e) })
    }

    /// Finite state, no wheel lifted beyond the limit.
    pub fn check(&self) -> Result<(), RailError> {
        let s = &self.state;
        if !s.q.iter().chain(&s.v).chain(&s.vdot).all(|x| x.is_finite()) {
            return Err(RailError::NonFinite { t: s.t });
        }
        for ws in &self.train.system.wheelsets {
            let o = 7 * ws.body.0;
            let m =
                super::wheelset::WheelsetMotion::from_coordinates(&s.q[o..o + 7], &s.v[o..o + 7]);
            let g = ws
                .geometry(&m.centre, &m.rotation, None)
                .map_err(|e| RailError::OffTrack { reason: e.why(), t: s.t })?;
            for (side, lift) in ["left", "right"].iter().zip(g.lift) {
                if lift > self.lift_limit {
                    return Err(RailError::Derailment {
                        wheel: format!("{} {side} wheel", ws.name),
                        station: g.frame.station,
                        lift,
                        limit: self.lift_limit,
                        t: s.t,
                    });
                }
            }
        }
        Ok(())
    }

    /// The outputs at the current state.
    pub fn outputs(&self) -> Result<TrainOutput, RailError> {
        let s = &self.state;
        let sys = &self.train.system;
        let fail = |e: dynamics::ModelError| RailError::Integration { t: s.t, reason: e.why() };
        let mut cars = Vec::new();
        for (i, car) in self.train.cars.iter().enumerate() {
            let body = sys.mb.motion(car.body, &s.q, &s.v, &s.vdot);
            let track = &self.train.params.track;
            let station = track.station(&body.r).unwrap_or(f64::NAN);
            let frame = track.frame(station);
            let tank = self.train.tank_motion(i, s);
            let tank_frame = track.frame(track.station(&tank.r).unwrap_or(station));
            let mut wheelsets = [WheelsetOutput::default(); 4];
            for (k, &c) in car.contacts.iter().enumerate() {
                let (g, f) = sys.wheelset_forces(c, &s.q, &s.v).map_err(fail)?;
                let loads = [car.static_wheel_loads[2 * k], car.static_wheel_loads[2 * k + 1]];
                wheelsets[k] = wheelset_output(
                    &g,
                    &f,
                    &sys.mb.motion(car.wheelsets[k], &s.q, &s.v, &s.vdot),
                    loads,
                );
            }
            let brake_force = car
                .brakes
                .iter()
                .map(|b| {
                    let m = sys.mb.motion(b.wheelset, &s.q, &s.v, &s.vdot);
                    let bm = dynamics::multibody::BodyMotion { r: m.r, p: m.q, v: m.v, w: m.w };
                    b.torque(s.t, &bm) / b.radius
                })
                .sum();
            cars.push(CarOutput {
                station,
                speed: body.v.dot(&frame.tangent()),
                tank_lateral: tank_frame.normal().dot(&(tank.r - tank_frame.origin)),
                wheelsets,
                brake_force,
                track_bank: frame.bank,
                track_q: quaternion(&frame.rotation),
            });
        }
        let couplers =
            self.train.couplers.iter().map(|&i| sys.mb.spring_state(i, &s.q, &s.v).2).collect();
        let traction = if sys.drivers.is_empty() { 0.0 } else { -s.lambda[sys.driver_row(0)] };
        Ok(TrainOutput { t: s.t, cars, couplers, traction })
    }
}

/// The unit quaternion (scalar first, w ≥ 0) of rotation matrix `m`.
fn quaternion(m: &Matrix3<f64>) -> Vector4<f64> {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*m));
    let q = if q.w < 0.0 { -q.into_inner() } else { q.into_inner() };
    Vector4::new(q.w, q.i, q.j, q.k)
}

/// The outputs of one wheelset from its geometry and forces.
fn wheelset_output(
    g: &WheelsetGeometry,
    f: &WheelsetForces,
    m: &TankMotion,
    static_loads: [f64; 2],
) -> WheelsetOutput {
    let (n, b) = (g.frame.normal(), g.frame.binormal());
    let local = g.frame.rotation.transpose();
    let axle = local * rotation(&m.q) * Vector3::y();
    let mut wheels = [WheelOutput::default(); 2];
    for (k, sigma) in SIDES.into_iter().enumerate() {
        // Forces ON the rail: the opposite of the patch forces on the wheel.
        let lateral = |p: &PatchForce| -sigma * p.force.dot(&n);
        let patch = |p: &Option<PatchForce>| {
            p.map_or(PatchOutput::default(), |p| PatchOutput {
                normal: p.normal_force,
                lateral: lateral(&p),
            })
        };
        let total: Vector3<f64> = f.patches[k].iter().flatten().map(|p| p.force).sum();
        let vertical = total.dot(&b);
        let l = -sigma * total.dot(&n);
        wheels[k] = WheelOutput {
            tread: patch(&f.patches[k][0]),
            flange: patch(&f.patches[k][1]),
            vertical,
            lateral: l,
            l_over_v: if vertical > 0.0 { l / vertical } else { 0.0 },
            unloading: (static_loads[k] - vertical) / static_loads[k],
            lift: g.lift[k],
        };
    }
    WheelsetOutput {
        station: g.frame.station,
        lateral: n.dot(&(m.r - g.frame.origin)),
        yaw: (-axle.x).atan2(axle.y),
        wheels,
    }
}
