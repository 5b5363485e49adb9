//! The thesis truck ([`crate::truck`]) behind the FMI layer: its parameters and
//! maneuver from the value arrays, the liquid's wrench applied at the tank origin, the
//! integration of a step sub-step by sub-step (the wrench following the inputs'
//! polynomial), and the outputs: the tank frame's motion, tire forces, speed, path
//! error and steering angles.
//!
//! Time: the maneuver's clock starts at the first fmi2DoStep (the model is not told
//! the start time before); the integrator runs on that clock.

use fmi2::slave::{
    Derivative, InputDerivatives, ModelError, StateError, StateReader, StateWriter, Step, Values,
};
use nalgebra::{Vector3, Vector4};

use dynamics::multibody::rotation;
use dynamics::port::TankMotion;
use dynamics::{State, System};

use super::impulse::TankLoad;
use super::ports::{invalid, ports, Ports};
use super::validity::Validity;
use crate::solver::Solver;
use crate::truck::{rollover, Maneuver, ManeuverKind, Truck, TruckParams, STANDARD_GRAVITY};
use crate::variables::{
    MANEUVER_BRAKING, MANEUVER_CURVE, MANEUVER_DOUBLE_LANE_CHANGE, MANEUVER_LANE_CHANGE,
    MANEUVER_RAMP_STEER, MANEUVER_STRAIGHT, MANEUVER_TILT_TABLE, TIRE_COUNT,
};

const IDENTITY: Vector4<f64> = Vector4::new(1.0, 0.0, 0.0, 0.0);

/// Norm of the scaled seed of the directional derivative \[N or N·m\]: the
/// accelerations are affine in the wrench, so the difference quotient is exact up to
/// rounding, and 1e4 N (a few percent of the truck's weight) keeps the cancellation
/// at ~1e-15 of the accelerations' size.
const SEED_NORM: f64 = 1e4;

/// Norm of the scaled seed along the impulsive mass \[kg\]: 1 kg against the truck's
/// 15 t and a liquid's tonnes, so the central difference's O(δ²) error is ~1e-8 of the
/// derivative while the difference of the accelerations stays well above rounding.
const MASS_SEED_NORM: f64 = 1.0;

/// Time step \[s\] of the output derivatives' differences along the trajectory: the
/// truncation error ε² y'''/6 stays below 1e-6 of the outputs for the truck's
/// motions (jerks of tens of m/s³), the rounding of the consistent accelerations
/// (~1e-12 relative) below 1e-5 of the second derivatives.
const TRAJECTORY_STEP: f64 = 1e-3;

/// What a solve outside the FMU needs of the truck (the master's monolithic mode).
#[derive(Debug)]
pub struct TruckParts {
    /// The truck with the FMU's parameters and maneuver, no wrench applied.
    pub truck: Truck,
    /// The tank frame's origin from the sprung mass's centre of mass, in its frame \[m\];
    /// the frame's axes are the sprung mass's. The wrench acts there.
    pub tank_offset: Vector3<f64>,
    /// q, v, v̇ on the maneuver's clock (t = 0 at the first step).
    pub state: State,
    /// The integrator parameters of the FMU (solver.step, solver.rho_inf, tolerances).
    pub solver: dynamics::Params,
}

/// The truck in motion. Not cloned with it: the assembled multibody (rebuilt from the
/// parameters on first use, which is cheap) and the integrator's factors.
#[derive(Debug)]
pub(super) struct TruckRun {
    params: TruckParams,
    maneuver: Maneuver,
    solver: Solver,
    /// q, v, v̇ on the maneuver's clock.
    state: State,
    /// FMU time of the maneuver's t = 0 (None before the first step).
    origin: Option<f64>,
    /// Tank origin from the sprung mass's centre of mass, sprung-mass frame \[m\].
    tank_offset: Vector3<f64>,
    truck: Option<Box<Truck>>,
    validity: Validity,
    /// When every wheel of one side had lifted off: the run ends there.
    lift_off: Option<LiftOff>,
}

/// The lift-off of one side's wheels.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LiftOff {
    /// FMU time \[s\].
    t: f64,
    /// The lateral acceleration then \[g\] (`rollover.lateral`).
    lateral: f64,
    /// 0: the left side, 1: the right side.
    side: u8,
}

impl Clone for TruckRun {
    fn clone(&self) -> TruckRun {
        TruckRun {
            params: self.params.clone(),
            maneuver: self.maneuver,
            solver: self.solver.clone(),
            state: self.state.clone(),
            origin: self.origin,
            tank_offset: self.tank_offset,
            truck: None,
            validity: self.validity.clone(),
            lift_off: self.lift_off,
        }
    }
}

/// The maneuver of the parameters, its errors named by the FMU's variables.
fn maneuver(values: &Values, wheelbase: f64) -> Result<Maneuver, ModelError> {
    let p = ports();
    let r = |vr: u32| values.real[vr as usize];
    let mut speed = (r(p.speed), "maneuver.speed");
    let (kind, names): (ManeuverKind, &[(&str, &str)]) = match values.integer[p.maneuver as usize] {
        MANEUVER_STRAIGHT => (ManeuverKind::Straight, &[]),
        MANEUVER_BRAKING => (
            ManeuverKind::Braking { to: r(p.braking_speed), duration: r(p.braking_duration) },
            &[("to", "braking.speed"), ("duration", "braking.duration")],
        ),
        MANEUVER_LANE_CHANGE => (
            ManeuverKind::LaneChange { offset: r(p.lane_offset), duration: r(p.lane_duration) },
            &[("offset", "lane_change.offset"), ("duration", "lane_change.duration")],
        ),
        MANEUVER_CURVE => {
            speed = (r(p.curve_speed), "curve.speed");
            (
                ManeuverKind::Curve { radius: r(p.curve_radius), spiral: r(p.curve_spiral) },
                &[("radius", "curve.radius"), ("spiral", "curve.spiral")],
            )
        }
        MANEUVER_TILT_TABLE => {
            (ManeuverKind::TiltTable { rate: r(p.tilt_rate) }, &[("rate", "tilt.rate")])
        }
        MANEUVER_RAMP_STEER => {
            let duration = r(p.ramp_duration);
            (ManeuverKind::RampSteer { duration }, &[("duration", "ramp_steer.duration")])
        }
        MANEUVER_DOUBLE_LANE_CHANGE => (
            ManeuverKind::DoubleLaneChange { width: r(p.dlc_width) },
            &[("width", "double_lane_change.width")],
        ),
        other => return Err(invalid(format!("maneuver = {other} is not a Maneuver"))),
    };
    Maneuver::new(kind, speed.0, r(p.start), wheelbase).map_err(|e| {
        let common = [("speed", speed.1), ("start", "maneuver.start")];
        let name =
            common.iter().chain(names).find(|(f, _)| *f == e.field).map_or(e.field, |(_, n)| *n);
        invalid(format!("{name} = {}: {}", e.value, e.reason))
    })
}

/// The truck's data from the parameters: the thesis truck with the payload and the
/// tank where they say.
fn truck_params(values: &Values) -> Result<TruckParams, ModelError> {
    let p = ports();
    let r = |vr: u32| values.real[vr as usize];
    let mut params = TruckParams::default();
    let mass = r(p.payload_mass);
    let inertia = Vector3::from(p.payload_inertia.map(r));
    let position = Vector3::from(p.tank_position.map(r));
    let offset = Vector3::from(p.payload_offset.map(r));
    if !(mass >= 0.0 && mass.is_finite()) {
        return Err(invalid(format!("payload.mass = {mass} kg must be finite and >= 0")));
    }
    if !inertia.iter().all(|j| *j >= 0.0 && j.is_finite()) {
        return Err(invalid(format!("payload.inertia = {inertia:?}: moments must be >= 0")));
    }
    // The moments of a rigid body obey the triangle inequality J_a ≤ J_b + J_c.
    let (a, b, c) = (inertia.x, inertia.y, inertia.z);
    if mass > 0.0 && (a > b + c || b > a + c || c > a + b) {
        return Err(invalid(format!(
            "payload.inertia = ({a}, {b}, {c}) kg.m2 is not a rigid body's (J_a <= J_b + J_c)"
        )));
    }
    if !position.iter().all(|x| x.is_finite()) || position.z <= 0.0 {
        return Err(invalid(format!(
            "tank.position = {position:?} m must be finite and above the ground"
        )));
    }
    params.payload = mass > 0.0;
    params.fluid.mass = mass;
    params.fluid.inertia = inertia;
    if !offset.iter().all(|x| x.is_finite()) {
        return Err(invalid(format!("payload.offset = {offset:?} m must be finite")));
    }
    params.fluid.pos = position + offset;
    params.tank.pos = position;
    Ok(params)
}

impl TruckRun {
    /// From the parameters: the truck in its reference pose (the hand-calculated
    /// equilibrium, under the payload and the initial wrench's vertical force: the
    /// weight of a coupled liquid), moving at the initial speed with every wheel
    /// rolling freely.
    pub(super) fn from(values: &Values) -> Result<TruckRun, ModelError> {
        let static_load = -TankLoad::now(values).wrench.force.z;
        Self::with_static_load(values, static_load)
    }

    /// As [`TruckRun::from`], the reference pose under the vertical load `static_load`
    /// \[N, down\] at the tank origin (the load the pose was built for travels with an FMU
    /// state: it sets the spring preloads).
    fn with_static_load(values: &Values, static_load: f64) -> Result<TruckRun, ModelError> {
        let p = ports();
        let mut params = truck_params(values)?;
        if !static_load.is_finite() {
            return Err(invalid(format!("wrench.f[3] = {} N must be finite", -static_load)));
        }
        params.static_load = static_load;
        let maneuver = maneuver(values, params.wheelbase)?;
        let solver = Solver::new(values.real[p.step as usize], values.real[p.rho_inf as usize])
            .map_err(|e| invalid(format!("solver.step, solver.rho_inf: {e}")))?;
        let truck = Truck::new(params.clone(), Some(maneuver));
        let q = truck.mb.reference_q();
        let v = truck.rolling_velocities(&q, maneuver.speed.initial());
        let sprung = truck.sprung.0;
        let centre = Vector3::new(q[7 * sprung], q[7 * sprung + 1], q[7 * sprung + 2]);
        Ok(TruckRun {
            tank_offset: params.tank.pos - centre,
            state: State::new(0.0, &q, &v, truck.mb.n_c()),
            params,
            maneuver,
            solver,
            origin: None,
            truck: Some(Box::new(truck)),
            validity: Validity::new(centre.z),
            lift_off: None,
        })
    }

    fn build(&self) -> Truck {
        Truck::new(self.params.clone(), Some(self.maneuver))
    }

    fn truck_and_solver(&mut self) -> (&mut Truck, &mut Solver, &mut State) {
        if self.truck.is_none() {
            self.truck = Some(Box::new(self.build()));
        }
        let truck = self.truck.as_mut().expect("built above");
        (truck, &mut self.solver, &mut self.state)
    }

    /// The load `l` at the tank origin at time `t` of the maneuver's clock: its wrench
    /// (world axes; on a tilt table, in the platform's axes, with gravity tilted there)
    /// and its impulsive mass (tank axes, the same on a tilt table).
    fn apply(truck: &mut Truck, offset: Vector3<f64>, l: &TankLoad, t: f64) {
        let w = &l.wrench;
        truck.mb.set_load_mass(truck.sprung, l.mass);
        let w = match truck.maneuver.and_then(|m| m.platform) {
            Some(p) => {
                truck.mb.gravity = p.gravity(t, Vector3::new(0.0, 0.0, -STANDARD_GRAVITY));
                p.wrench_in_platform(t, w)
            }
            None => *w,
        };
        truck.mb.set_load(truck.sprung, w.force, offset, w.torque);
    }

    /// Consistent accelerations at the start, from the current inputs.
    pub(super) fn initialize(&mut self, values: &Values) -> Result<(), ModelError> {
        let load = TankLoad::now(values);
        load.check()?;
        let offset = self.tank_offset;
        let (truck, solver, state) = self.truck_and_solver();
        Self::apply(truck, offset, &load, state.t);
        solver
            .initialize(&mut truck.mb, state)
            .map_err(|e| invalid(format!("initial state: {}", dynamics::chain(&e))))?;
        Ok(())
    }

    /// Integrates over the step in even sub-steps of at most solver.step, the wrench at
    /// each sub-step's end from the inputs' polynomial.
    pub(super) fn step(&mut self, values: &Values, step: &Step) -> Result<(), ModelError> {
        let origin = *self.origin.get_or_insert(step.t);
        let offset = self.tank_offset;
        let h_max = self.solver.params().h;
        let n = ((step.h / h_max) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let (truck, solver, state) = self.truck_and_solver();
        let t0 = state.t;
        let t_end = step.t + step.h - origin;
        for k in 1..=n {
            let tau = if k == n { step.h } else { step.h * k as f64 / n as f64 };
            let target = if k == n { t_end } else { t0 + tau };
            let load = TankLoad::at(values, step.inputs, tau);
            load.check()?;
            Self::apply(truck, offset, &load, target);
            match solver.integrate_to(&mut truck.mb, state, target) {
                Ok(_) => {}
                Err(e @ dynamics::Error::NewtonFailure { .. }) => {
                    let why = dynamics::chain(&e);
                    return Err(ModelError::Discard(format!("truck integrator failed: {why}")));
                }
                Err(e) => {
                    return Err(invalid(format!("truck integrator: {}", dynamics::chain(&e))))
                }
            }
        }
        if !state.q.iter().chain(&state.v).chain(&state.vdot).all(|x| x.is_finite()) {
            return Err(ModelError::Discard(format!(
                "non-finite truck state at t = {} s",
                step.t + step.h
            )));
        }
        let truck = self.truck.as_deref().expect("built by truck_and_solver");
        self.validity.check(truck, &self.state, step.t + step.h)?;
        let normals = truck.normal_forces(&self.state.q, &self.state.v);
        if let Some(side) = rollover::lifted_side(&normals) {
            let lateral = self.lateral(truck, &self.state);
            let side = u8::from(side == "right");
            self.lift_off.get_or_insert(LiftOff { t: step.t + step.h, lateral, side });
        }
        Ok(())
    }

    /// Why the run cannot go on: one side's wheels have all lifted off, and past that
    /// the truck rolls over, which the model does not represent (no roll-over contact).
    pub(super) fn finished(&self) -> Option<String> {
        let l = self.lift_off?;
        let side = ["left", "right"][l.side as usize];
        let at = match self.maneuver.platform {
            Some(p) => format!(" (tilt {:.3}°)", p.angle(self.state.t).to_degrees()),
            None => String::new(),
        };
        Some(format!(
            "t = {} s: every {side} wheel has lifted off at a lateral acceleration of {:.4} g{at}: the truck rolls over, so the run stops here (rollover.lift_off = 1)",
            l.t, l.lateral
        ))
    }

    /// Lateral acceleration \[g\]: tan θ on a tilt table, else the sprung mass's
    /// horizontal acceleration to the left of its heading.
    fn lateral(&self, truck: &Truck, s: &State) -> f64 {
        if let Some(p) = self.maneuver.platform {
            return p.angle(s.t).tan();
        }
        let m = truck.mb.motion(truck.sprung, &s.q, &s.v, &s.vdot);
        let x = rotation(&m.q) * Vector3::x();
        let left = Vector3::new(-x.y, x.x, 0.0);
        let norm = left.norm();
        if norm > 0.0 {
            m.a.dot(&left) / norm / STANDARD_GRAVITY
        } else {
            0.0
        }
    }

    /// Warnings of states the model does not represent, since the last call.
    pub(super) fn take_warnings(&mut self) -> Vec<String> {
        self.validity.take()
    }

    /// The truck (no wrench applied), its tank frame and its state, for a solve outside
    /// the FMU.
    pub(super) fn parts(&self) -> TruckParts {
        TruckParts {
            truck: self.build(),
            tank_offset: self.tank_offset,
            state: self.state.clone(),
            solver: *self.solver.params(),
        }
    }

    /// Writes the outputs at `state` (on the maneuver's clock), which becomes the state.
    pub(super) fn write_outputs_at(
        &mut self,
        state: &State,
        values: &mut Values,
    ) -> Result<(), ModelError> {
        self.state.clone_from(state);
        self.write_outputs(values)
    }

    /// Motion of the tank frame (origin `tank_offset` on the sprung mass, axes the
    /// sprung mass's).
    /// On a tilt table, seen from the world (the platform's rotation composed).
    fn tank_motion(&self, truck: &Truck, s: &State) -> TankMotion {
        let m =
            truck.mb.frame_motion(truck.sprung, &self.tank_offset, &IDENTITY, &s.q, &s.v, &s.vdot);
        match self.maneuver.platform {
            Some(p) => p.to_world(s.t, &m),
            None => m,
        }
    }

    pub(super) fn write_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let truck = match self.truck.take() {
            Some(t) => t,
            None => Box::new(self.build()),
        };
        let result = self.write_outputs_of(&truck, &self.state.clone(), values);
        self.truck = Some(truck);
        result
    }

    fn write_outputs_of(
        &self,
        truck: &Truck,
        s: &State,
        values: &mut Values,
    ) -> Result<(), ModelError> {
        let p: &Ports = ports();
        p.tank.write(&self.tank_motion(truck, s), &mut values.real);
        let mut set = |vr: u32, x: f64| values.real[vr as usize] = x;
        let tires = truck.tire_outputs(&s.q, &s.v);
        for (k, tire) in tires.iter().enumerate().take(TIRE_COUNT) {
            let (fz, fy, fx) = tire.map_or((0.0, 0.0, 0.0), |o| (o.fz, o.brush.fy, o.brush.fx));
            set(p.tire_normal[k], fz);
            set(p.tire_lateral[k], fy);
            set(p.tire_longitudinal[k], fx);
        }
        let sprung = truck.mb.motion(truck.sprung, &s.q, &s.v, &s.vdot);
        set(p.vehicle_speed, (rotation(&sprung.q).transpose() * sprung.v).x);
        set(p.path_error, truck.path_error(s.t, &s.q));
        let angles = truck.steering_angles(&s.q);
        set(p.steering[0], angles[0]);
        set(p.steering[1], angles[1]);
        set(p.spring[0], 0.0);
        set(p.spring[1], 0.0);
        let (kinetic, potential) = truck.mb.energy(&s.q, &s.v);
        let energy = kinetic + potential;
        if !energy.is_finite() {
            return Err(ModelError::Discard(format!("truck energy overflowed: {energy}")));
        }
        set(p.energy, energy);
        let normals: Vec<f64> = tires.iter().map(|o| o.map_or(0.0, |o| o.fz)).collect();
        set(p.ltr, rollover::load_transfer_ratio(&normals));
        set(p.lateral, self.lateral(truck, s));
        set(p.wheels_lifted, rollover::wheels_lifted(&normals) as f64);
        let l = self.lift_off;
        set(p.lift_off, if l.is_some() { 1.0 } else { 0.0 });
        set(p.lift_off_time, l.map_or(0.0, |l| l.t));
        set(p.threshold, l.map_or(0.0, |l| l.lateral));
        set(p.platform_angle, self.maneuver.platform.map_or(0.0, |pl| pl.angle(s.t)));
        Ok(())
    }

    /// Consistent accelerations at (t, q, v) of `state` under `load`, on a fresh
    /// truck and integrator (the query methods take `&self`).
    fn accelerations(&self, state: &State, load: &TankLoad) -> Result<State, ModelError> {
        let mut truck = self.build();
        Self::apply(&mut truck, self.tank_offset, load, state.t);
        let mut solver = self.solver.clone();
        let mut s = state.clone();
        solver.initialize(&mut truck.mb, &mut s).map_err(|e| {
            invalid(format!("accelerations at t = {}: {}", s.t, dynamics::chain(&e)))
        })?;
        Ok(s)
    }

    /// J·seed for tank.a and tank.dw over the wrench inputs and the impulsive-mass port
    /// (every other pair is 0): the accelerations are affine in the wrench at fixed
    /// (t, q, v), so one scaled difference of two consistent-acceleration solves is exact
    /// up to rounding; along the impulsive mass, in which they are not, a central
    /// difference of [`MASS_SEED_NORM`].
    pub(super) fn directional_derivative(
        &self,
        values: &Values,
        d: &Derivative,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let p = ports();
        let wrench_vrs = [p.wrench.force, p.wrench.torque].concat();
        let rest_vrs = [p.impulse.rest.force, p.impulse.rest.torque].concat();
        let (mut seed, mut mass_seed) = ([0.0; 6], [0.0; 36]);
        for (&known, &s) in d.knowns.iter().zip(d.seed) {
            if let Some(k) = wrench_vrs.iter().chain(&rest_vrs).position(|&vr| vr == known) {
                seed[k % 6] += s;
            } else if let Some(k) = p.impulse.mass.iter().position(|&vr| vr == known) {
                mass_seed[k] += s;
            }
        }
        out.fill(0.0);
        let norm = |v: &[f64]| v.iter().map(|s| s * s).sum::<f64>().sqrt();
        let (norm_w, norm_m) = (norm(&seed), norm(&mass_seed));
        if norm_w == 0.0 && norm_m == 0.0 {
            return Ok(());
        }
        let base = TankLoad::now(values);
        let pushed = |scale: f64| {
            let mut l = base;
            l.wrench.force += Vector3::from_fn(|k, _| scale * seed[k]);
            l.wrench.torque += Vector3::from_fn(|k, _| scale * seed[3 + k]);
            if norm_m > 0.0 {
                let m = l.mass.unwrap_or_default()
                    + nalgebra::Matrix6::from_row_slice(&mass_seed) * scale;
                l.mass = Some(m);
            }
            l
        };
        let (lo, hi, scale) = if norm_m > 0.0 {
            let scale = MASS_SEED_NORM / norm_m;
            (pushed(-scale), pushed(scale), 2.0 * scale)
        } else {
            (base, pushed(SEED_NORM / norm_w), SEED_NORM / norm_w)
        };
        let truck = self.build();
        let (a0, a1) =
            (self.accelerations(&self.state, &lo)?, self.accelerations(&self.state, &hi)?);
        let (m0, m1) = (self.tank_motion(&truck, &a0), self.tank_motion(&truck, &a1));
        for (o, &unknown) in out.iter_mut().zip(d.unknowns) {
            for i in 0..3 {
                if unknown == p.tank.a[i] {
                    *o = (m1.a[i] - m0.a[i]) / scale;
                } else if unknown == p.tank.dw[i] {
                    *o = (m1.dw[i] - m0.dw[i]) / scale;
                }
            }
        }
        Ok(())
    }

    /// The state τ along the trajectory by Taylor's series to the jerk j, made
    /// consistent in acceleration under the inputs at τ.
    fn state_along(
        &self,
        values: &Values,
        inputs: &InputDerivatives,
        tau: f64,
        jerk: &[f64],
    ) -> Result<State, ModelError> {
        let s = &self.state;
        let mut x = s.clone();
        x.t = s.t + tau;
        for (i, &j) in jerk.iter().enumerate().take(s.q.len()) {
            let (v, a) = (s.v[i], s.vdot[i]);
            x.q[i] += tau * v + tau * tau / 2.0 * a + tau.powi(3) / 6.0 * j;
            x.v[i] += tau * a + tau * tau / 2.0 * j;
        }
        self.accelerations(&x, &TankLoad::at(values, inputs, tau))
    }

    /// d^k/dt^k (k = 1, 2) of outputs by central differences along the trajectory over
    /// ±ε ([`TRAJECTORY_STEP`]): the state extrapolated by Taylor's series with the
    /// jerk (itself a difference of consistent accelerations), the inputs following
    /// their rates. O(ε²) accurate for every output.
    pub(super) fn output_derivatives(
        &self,
        values: &Values,
        inputs: &InputDerivatives,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let e = TRAJECTORY_STEP;
        let zero = vec![0.0; self.state.q.len()];
        let (ap, am) = (
            self.state_along(values, inputs, e, &zero)?,
            self.state_along(values, inputs, -e, &zero)?,
        );
        let jerk: Vec<f64> =
            ap.vdot.iter().zip(&am.vdot).map(|(p, m)| (p - m) / (2.0 * e)).collect();
        let truck = self.build();
        let sample = |tau: f64| -> Result<Values, ModelError> {
            let s = self.state_along(values, inputs, tau, &jerk)?;
            let mut v = values.clone();
            self.write_outputs_of(&truck, &s, &mut v)?;
            Ok(v)
        };
        let (yp, y0, ym) = (sample(e)?, sample(0.0)?, sample(-e)?);
        for ((o, &vr), &order) in out.iter_mut().zip(vrs).zip(orders) {
            let (p, c, m) = (yp.real[vr as usize], y0.real[vr as usize], ym.real[vr as usize]);
            *o = if order == 1 { (p - m) / (2.0 * e) } else { (p - 2.0 * c + m) / (e * e) };
        }
        Ok(())
    }

    pub(super) fn write_state(&self, w: &mut StateWriter) {
        w.f64(self.params.static_load);
        w.option(self.origin.as_ref(), |w, &t| w.f64(t));
        w.f64s(&self.state.to_vec());
        match self.lift_off {
            None => w.u8(0),
            Some(l) => {
                w.u8(1 + l.side);
                w.f64(l.t);
                w.f64(l.lateral);
            }
        }
    }

    /// The run of `values`' parameters at the saved state.
    pub(super) fn read_state(r: &mut StateReader, values: &Values) -> Result<TruckRun, StateError> {
        let static_load = r.f64()?;
        let mut run = TruckRun::with_static_load(values, static_load)
            .map_err(|e| StateError::Invalid(format!("parameters: {e}")))?;
        run.origin = r.option("origin", |r| r.f64())?;
        let saved = r.f64s(run.state.serialized_len())?;
        run.state
            .read_from(&saved)
            .map_err(|e| StateError::Invalid(format!("integrator state: {e}")))?;
        run.lift_off = match r.u8()? {
            0 => None,
            b @ (1 | 2) => Some(LiftOff { side: b - 1, t: r.f64()?, lateral: r.f64()? }),
            b => return Err(StateError::Invalid(format!("lift-off flag {b}"))),
        };
        Ok(run)
    }
}
