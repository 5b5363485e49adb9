//! The train in motion behind the FMI layer: each car's wrench applied at its tank
//! origin sub-step by sub-step (following the inputs' polynomial), the integration, the
//! outputs, the FMU state and the directional derivatives.
//!
//! Time: the train's clock starts at the first fmi2DoStep (the model is not told the
//! start time before), as vehicle.fmu's truck.
//!
//! Not cloned with the run: the assembled train (its multibody holds boxed force
//! elements and is not `Clone`) and the integrator's factors. A clone keeps the
//! parameters and the state and rebuilds the train on first use; with the solver's
//! fresh Jacobian every sub-step the rebuilt train continues bit for bit.
//!
//! Building a train and its integrator costs 1.3 ms (a third of a 10 ms macro step at
//! 60 km/h), and a
//! strongly coupled master restores a state before every iteration (19,540 times in
//! the 50 s curving scene). So a run and its clones share a pool of spare trains: a
//! dropped run gives its train back, a clone takes one. A train holds no state between
//! evaluations (its forces are functions of (t, q, v) and of the wrenches, which are
//! applied before every use), and its integrator drops what it keeps between calls
//! ([`RailRun::continue_from`]), so a reused train continues bit for bit too
//! (tests/test_railcar.py replays restored states through it).

use std::sync::{Arc, Mutex};

use fmi2::slave::{
    Derivative, InputDerivatives, ModelError, StateError, StateReader, StateWriter, Step, Values,
};

use dynamics::port::{TankMotion, Wrench};
use dynamics::State;
use vehicle::rail::{RailError, RailRun, Train, TrainOutput, TrainParams};
use vehicle::solver::Solver;

use crate::build::{car_count, train_params};
use crate::ports::{invalid, ports, CarVrs};
use crate::variables::MAX_CARS;

/// Norm of the scaled seed of the directional derivative \[N or N·m\]: the
/// accelerations are affine in the wrench, so the difference quotient is exact up to
/// rounding; 1e4 N is a few percent of a car's weight (5e5 N), as the truck's.
const SEED_NORM: f64 = 1e4;

/// Spare trains kept per pool: a master holds a few states at once (the step's start,
/// an iterate), more are never in use together.
const SPARE_TRAINS: usize = 4;

/// Trains (with their integrators) built for one set of parameters and no longer in
/// use (see the module doc).
type Spares = Arc<Mutex<Vec<Box<RailRun>>>>;

pub struct RailcarRun {
    params: TrainParams,
    solver: Solver,
    /// q, v, v̇, λ on the train's clock.
    state: State,
    /// FMU time of the train's t = 0 (None before the first step).
    origin: Option<f64>,
    /// The weight of each car's liquid the train was built for \[N\] (its initial −f_z).
    static_loads: Vec<f64>,
    run: Option<Box<RailRun>>,
    spares: Spares,
}

impl Drop for RailcarRun {
    fn drop(&mut self) {
        if let (Some(run), Ok(mut spares)) = (self.run.take(), self.spares.lock()) {
            if spares.len() < SPARE_TRAINS {
                spares.push(run);
            }
        }
    }
}

impl Clone for RailcarRun {
    fn clone(&self) -> RailcarRun {
        RailcarRun {
            params: self.params.clone(),
            solver: self.solver.clone(),
            state: self.state.clone(),
            origin: self.origin,
            static_loads: self.static_loads.clone(),
            run: None,
            spares: self.spares.clone(),
        }
    }
}

impl std::fmt::Debug for RailcarRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RailcarRun")
            .field("cars", &self.params.cars.len())
            .field("t", &self.state.t)
            .field("built", &self.run.is_some())
            .finish()
    }
}

/// Car `k`'s wrench inputs τ into the current step.
fn wrench_at(values: &Values, inputs: &InputDerivatives, k: usize, tau: f64) -> Wrench {
    ports().car[k].wrench.read(|vr| inputs.value_at(values, vr as usize, tau))
}

/// What a failed step means at the FMI boundary: a train that cannot be built is a
/// configuration error; everything else ends the step (fmi2Discard) with the reason
/// (a derailment names the wheel, the station and the lift).
fn step_error(e: RailError) -> ModelError {
    match e {
        RailError::Build(m) => invalid(m),
        other => ModelError::Discard(other.to_string()),
    }
}

impl RailcarRun {
    /// From the parameters: the train in its reference pose under each car's initial
    /// wrench (a coupled liquid's weight), at the maneuver's initial speed.
    pub fn from(values: &Values) -> Result<RailcarRun, ModelError> {
        let zero = InputDerivatives::zero(values.real.len());
        let loads: Vec<f64> =
            (0..car_count(values)?).map(|k| -wrench_at(values, &zero, k, 0.0).force.z).collect();
        Self::with_static_loads(values, loads)
    }

    fn with_static_loads(
        values: &Values,
        static_loads: Vec<f64>,
    ) -> Result<RailcarRun, ModelError> {
        let p = ports();
        let params = train_params(values, &static_loads)?;
        let (step, rho_inf) = (values.real[p.step as usize], values.real[p.rho_inf as usize]);
        let solver = if values.boolean[p.reuse_jacobian as usize] {
            Solver::reusing_jacobian(step, rho_inf)
        } else {
            Solver::new(step, rho_inf)
        }
        .map_err(|e| invalid(format!("solver.step, solver.rho_inf: {e}")))?;
        let train = Train::new(params.clone()).map_err(|e| invalid(format!("the train: {e}")))?;
        let state = train.initial_state();
        let run = RailRun::resume(train, solver.clone(), state.clone());
        Ok(RailcarRun {
            params,
            solver,
            state,
            origin: None,
            static_loads,
            run: Some(Box::new(run)),
            spares: Spares::default(),
        })
    }

    fn cars(&self) -> usize {
        self.params.cars.len()
    }

    /// The assembled train at the current state: after a clone a spare one, or one
    /// built anew.
    fn rail(&mut self) -> Result<&mut RailRun, ModelError> {
        if self.run.is_none() {
            let spare = self.spares.lock().ok().and_then(|mut s| s.pop());
            let run = match spare {
                Some(mut run) => {
                    run.continue_from(&self.state);
                    run
                }
                None => {
                    let train = Train::new(self.params.clone())
                        .map_err(|e| invalid(format!("the train: {e}")))?;
                    Box::new(RailRun::resume(train, self.solver.clone(), self.state.clone()))
                }
            };
            self.run = Some(run);
        }
        Ok(self.run.as_mut().expect("built above"))
    }

    /// The built train's state becomes the run's (what a clone carries).
    fn keep_state(&mut self) {
        if let Some(run) = &self.run {
            self.state.clone_from(&run.state);
        }
    }

    fn apply(run: &mut RailRun, wrenches: &[Wrench]) {
        for (k, w) in wrenches.iter().enumerate() {
            run.train.apply_tank_wrench(k, w);
        }
    }

    fn wrenches(&self, values: &Values, inputs: &InputDerivatives, tau: f64) -> Vec<Wrench> {
        (0..self.cars()).map(|k| wrench_at(values, inputs, k, tau)).collect()
    }

    /// Consistent accelerations at the start, from the current inputs.
    pub fn initialize(&mut self, values: &Values) -> Result<(), ModelError> {
        let w = self.wrenches(values, &InputDerivatives::zero(values.real.len()), 0.0);
        let run = self.rail()?;
        Self::apply(run, &w);
        run.initialize().map_err(|e| invalid(format!("initial state: {e}")))?;
        self.keep_state();
        Ok(())
    }

    /// Integrates over the step in even sub-steps of at most solver.step, each car's
    /// wrench at each sub-step's end from the inputs' polynomial.
    pub fn step(&mut self, values: &Values, step: &Step) -> Result<(), ModelError> {
        let origin = *self.origin.get_or_insert(step.t);
        let h_max = self.solver.params().h;
        let n = ((step.h / h_max) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let wrenches: Vec<Vec<Wrench>> = (1..=n)
            .map(|k| {
                let tau = if k == n { step.h } else { step.h * k as f64 / n as f64 };
                self.wrenches(values, step.inputs, tau)
            })
            .collect();
        let t0 = self.state.t;
        let t_end = step.t + step.h - origin;
        let run = self.rail()?;
        // Every step from a fresh Newton matrix (solver.reuse_jacobian keeps it over
        // the sub-steps only): the step is a function of its start state and inputs.
        run.forget_matrix();
        for (k, w) in wrenches.iter().enumerate() {
            Self::apply(run, w);
            let target = if k + 1 == n { t_end } else { t0 + step.h * (k + 1) as f64 / n as f64 };
            run.advance_to(target).map_err(step_error)?;
        }
        self.keep_state();
        Ok(())
    }

    /// Writes every output at the current state.
    pub fn write_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let cars = self.cars();
        let run = self.rail()?;
        let out = run.outputs().map_err(step_error)?;
        let motions: Vec<TankMotion> =
            (0..cars).map(|k| run.train.tank_motion(k, &run.state)).collect();
        write_train(&out, &motions, values);
        Ok(())
    }

    /// J·seed for each car's tank.a and tank.dw over the wrench inputs (every other
    /// pair is 0): the accelerations are affine in the wrenches at fixed (t, q, v), so
    /// one scaled difference of two consistent-acceleration solves is exact up to
    /// rounding. The state is restored afterwards.
    pub fn directional_derivative(
        &mut self,
        values: &Values,
        d: &Derivative,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let p = ports();
        let cars = self.cars();
        let mut seed = vec![Wrench::default(); cars];
        for (&known, &s) in d.knowns.iter().zip(d.seed) {
            for (k, w) in seed.iter_mut().enumerate() {
                let port = &p.car[k].wrench;
                for i in 0..3 {
                    if port.force[i] == known {
                        w.force[i] += s;
                    } else if port.torque[i] == known {
                        w.torque[i] += s;
                    }
                }
            }
        }
        out.fill(0.0);
        let norm = seed
            .iter()
            .map(|w| w.force.norm_squared() + w.torque.norm_squared())
            .sum::<f64>()
            .sqrt();
        if norm == 0.0 {
            return Ok(());
        }
        let scale = SEED_NORM / norm;
        let base = self.wrenches(values, &InputDerivatives::zero(values.real.len()), 0.0);
        let pushed: Vec<Wrench> =
            base.iter().zip(&seed).map(|(b, s)| *b + s.scaled(scale)).collect();
        let saved = self.state.clone();
        let run = self.rail()?;
        let mut motions = |w: &[Wrench]| -> Result<Vec<TankMotion>, ModelError> {
            Self::apply(run, w);
            run.state.clone_from(&saved);
            run.initialize().map_err(|e| invalid(format!("accelerations: {e}")))?;
            Ok((0..cars).map(|k| run.train.tank_motion(k, &run.state)).collect())
        };
        let (m1, m0) = (motions(&pushed)?, motions(&base)?);
        run.state.clone_from(&saved);
        for (o, &unknown) in out.iter_mut().zip(d.unknowns) {
            for k in 0..cars {
                let tank = &p.car[k].tank;
                for i in 0..3 {
                    if unknown == tank.a[i] {
                        *o = (m1[k].a[i] - m0[k].a[i]) / scale;
                    } else if unknown == tank.dw[i] {
                        *o = (m1[k].dw[i] - m0[k].dw[i]) / scale;
                    }
                }
            }
        }
        Ok(())
    }

    pub fn write_state(&self, w: &mut StateWriter) {
        w.f64s(&self.static_loads);
        w.option(self.origin.as_ref(), |w, &t| w.f64(t));
        w.f64s(&self.state.to_vec());
    }

    /// The run of `values`' parameters at the saved state.
    pub fn read_state(r: &mut StateReader, values: &Values) -> Result<RailcarRun, StateError> {
        let cars = car_count(values).map_err(|e| StateError::Invalid(e.to_string()))?;
        let loads = r.f64s(cars)?;
        let mut run = RailcarRun::with_static_loads(values, loads)
            .map_err(|e| StateError::Invalid(format!("parameters: {e}")))?;
        run.origin = r.option("origin", |r| r.f64())?;
        let saved = r.f64s(run.state.serialized_len())?;
        run.state
            .read_from(&saved)
            .map_err(|e| StateError::Invalid(format!("integrator state: {e}")))?;
        run.run = None;
        Ok(run)
    }
}

/// The train's outputs into `values`; a car the train lacks (cars = 1) shows a tank at
/// rest and zero forces.
fn write_train(out: &TrainOutput, motions: &[TankMotion], values: &mut Values) {
    let p = ports();
    for k in 0..MAX_CARS {
        let vrs = &p.car[k];
        match (out.cars.get(k), motions.get(k)) {
            (Some(car), Some(m)) => {
                vrs.tank.write(m, &mut values.real);
                write_car(vrs, car, values);
            }
            _ => {
                vrs.tank.write(&TankMotion::at_rest(), &mut values.real);
                let at_rest = vehicle::rail::run::CarOutput {
                    track_q: TankMotion::at_rest().q,
                    ..Default::default()
                };
                write_car(vrs, &at_rest, values);
            }
        }
    }
    let mut set = |vr: u32, x: f64| values.real[vr as usize] = x;
    set(p.coupler_force, out.couplers.first().copied().unwrap_or(0.0));
    set(p.traction_force, out.traction);
}

fn write_car(vrs: &CarVrs, car: &vehicle::rail::run::CarOutput, values: &mut Values) {
    let mut set = |vr: u32, x: f64| values.real[vr as usize] = x;
    set(vrs.station, car.station);
    set(vrs.speed, car.speed);
    set(vrs.lateral, car.tank_lateral);
    set(vrs.brake_force, car.brake_force);
    set(vrs.track_bank, car.track_bank);
    for (&vr, &x) in vrs.track_q.iter().zip(car.track_q.iter()) {
        set(vr, x);
    }
    for (ws_vrs, ws) in vrs.wheelsets.iter().zip(&car.wheelsets) {
        set(ws_vrs.lateral, ws.lateral);
        set(ws_vrs.yaw, ws.yaw);
        for (wheel_vrs, w) in ws_vrs.wheels.iter().zip(&ws.wheels) {
            let xs = [
                w.tread.normal,
                w.tread.lateral,
                w.flange.normal,
                w.flange.lateral,
                w.vertical,
                w.lateral,
                w.l_over_v,
                w.unloading,
                w.lift,
            ];
            for (&vr, x) in wheel_vrs.iter().zip(xs) {
                set(vr, x);
            }
        }
    }
}
