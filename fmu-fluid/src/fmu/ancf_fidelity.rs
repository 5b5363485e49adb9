//! fluid.fmu's `fidelity = ancf` and `ancf-ffr`: the ANCF liquid of [`crate::liquid`],
//! in ANCF or ANCF/FFR coordinates ([`Coordinates`]), advanced by the shared
//! generalized-alpha integrator between communication points. In a box tank the
//! walls are imposed exactly (fixed coordinates); in a cylinder with flat or
//! ellipsoidal ends the mesh conforms to the tank at the fill level ([`TankMesh`]) and
//! penalty contact with friction holds it ([`Contact`]).
//!
//! What the FMU keeps of it: the [`LiquidBody`] (mesh, walls, parameters and scratch,
//! rebuilt from the parameters after a state restore), the integrator [`State`] (the
//! whole dynamic state, serialized into FMU states) and the integrator itself, built
//! lazily. A [`GeneralizedAlpha`] holds LU factors and is not `Clone`; by default
//! every window starts from a Newton matrix that is a function of its start state
//! (and shared between re-evaluations of the window: `start_matrix`), so a freshly
//! built integrator continues a restored state bit for bit (the pattern of
//! fmu-vehicle/src/solver.rs). A clone therefore carries no integrator, only its
//! counts. With [`AncfSetup::reuse_jacobian`] the matrix is kept across windows
//! instead: faster, and a restored state then replays to the Newton tolerance.
//!
//! Here: the run ([`AncfLiquid`]: settle, advance, outputs); `setup` holds
//! [`AncfSetup`] and the defaults, `window` the window-matrix cache, `saved` the
//! state's serialization, `derivatives` the output derivatives.

mod derivatives;
mod error;
mod saved;
mod setup;
mod window;

use std::sync::Arc;

use dynamics::{Budget, Error, GeneralizedAlpha, Params, State, Stats};
use nalgebra::Vector3;

use crate::liquid::{
    frame_loads, settle_ramped, settle_with_shifts, LiquidBody, LiquidSystem, ModalBasis,
    Observation, SettleParams, TankMotion, Wrench,
};
use derivatives::{Balance, Past};
pub use derivatives::{FrameInputs, WrenchRates};
pub use error::AncfLiquidError;
pub use setup::{
    AncfSetup, Coordinates, FfrPenalties, WallLayer, CONTACT_SETTLE_SHIFTS, FFR_PENALTIES,
    NEWTON_TOLERANCE, RHO_INF,
};
use window::{start_matrix, WindowMatrix};

/// Load steps of [`settle_ramped`] from rest to a non-rest initial motion: about
/// 0.01 g a step for 0.3 g (the basin the statics module measured).
const RAMP_INCREMENTS: usize = 30;

/// The running ANCF liquid.
pub struct AncfLiquid {
    setup: AncfSetup,
    params: Params,
    body: LiquidSystem,
    state: State,
    integrator: Option<GeneralizedAlpha>,
    /// The first sub-step's Newton matrix of the last window, and what it is a
    /// function of ([`start_matrix`]). Shared by clones: the FMI layer restores a
    /// clone taken before the window for each re-evaluation, and the matrix is a
    /// function of its key, so whichever clone made it may use it.
    window_matrix: WindowMatrix,
    /// The counts of the integrators before the current one (each clone, restore
    /// or [`AncfLiquid::set_state`] builds a new one).
    earlier: Stats,
    /// The two sub-step ends before the current state, latest first (the output
    /// derivatives' trajectory, [`derivatives`]).
    past: [Past; 2],
    /// The accelerations' solver of the derivatives.
    balance: Balance,
}

impl Clone for AncfLiquid {
    fn clone(&self) -> AncfLiquid {
        AncfLiquid {
            setup: self.setup,
            params: self.params,
            body: self.body.clone(),
            state: self.state.clone(),
            integrator: None,
            window_matrix: Arc::clone(&self.window_matrix),
            earlier: self.integrator_stats(),
            past: self.past.clone(),
            balance: Arc::clone(&self.balance),
        }
    }
}

impl std::fmt::Debug for AncfLiquid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AncfLiquid")
            .field("setup", &self.setup)
            .field("t", &self.state.t)
            .field("built", &self.integrator.is_some())
            .finish()
    }
}

/// What the outputs show of the liquid at the current state.
#[derive(Clone, Copy, Debug)]
pub struct AncfOutputs {
    /// World-frame wrench on the tank, torque about the tank origin.
    pub wrench: Wrench,
    /// The same in the tank's axes.
    pub tank_wrench: Wrench,
    /// Volume, det J, centre of mass (tank frame), kinetic energy relative to the tank.
    pub observation: Observation,
}

impl AncfLiquid {
    /// The liquid settled to static equilibrium under `motion` (the initial tank
    /// motion): first hydrostatic under the setup's gravity at rest in the motion's
    /// orientation, then by load steps
    /// to `motion` if it is not at rest. Time starts at `t0`.
    pub fn settled(
        setup: AncfSetup,
        motion: TankMotion,
        t0: f64,
    ) -> Result<AncfLiquid, AncfLiquidError> {
        let params = setup.integrator_params()?;
        let mut full = setup.body()?;
        // At rest in the tank's own orientation: the liquid settles under gravity as the
        // tank frame sees it (a tank placed tilted in the world settles tilted).
        let rest = TankMotion { q: motion.q, ..TankMotion::at_rest() };
        full.set_motion(rest);
        let mut q = full.reference_coordinates();
        settle_with_shifts(&mut full, &mut q, setup.settle_shifts(), &SettleParams::default())
            .map_err(|cause| AncfLiquidError::Settle { stage: "hydrostatic settle", cause })?;
        if !at_rest(&motion, &rest, &setup.gravity) {
            // The tolerance of the steady-acceleration test (1e-7 of the load): the
            // default 1e-10 is not reached on a tilted 4 × 1 × 2 surface (measured:
            // 1.1e-6 N after 200 iterations against 4.9e-7 N), while 1e-7 of the weight
            // is far below what any output shows; initialize() then makes the
            // accelerations consistent with the small residual left.
            let ramp_params =
                SettleParams { tolerance: 1e-7, max_iterations: 40, ..SettleParams::default() };
            settle_ramped(&mut full, &mut q, &motion, RAMP_INCREMENTS, &ramp_params).map_err(
                |cause| AncfLiquidError::Settle {
                    stage: "settle under the initial tank motion",
                    cause,
                },
            )?;
        }
        full.set_motion(motion);
        // The modes are those about the settled state, which is then η = 0.
        let basis = match setup.modes {
            0 => None,
            m => Some(Arc::new(ModalBasis::new(&mut full, &q, m).map_err(AncfLiquidError::Modes)?)),
        };
        if basis.is_some() {
            q = vec![0.0; setup.modes];
        }
        let mut body = LiquidSystem::new(full, basis).map_err(AncfLiquidError::Modes)?;
        let v = vec![0.0; q.len()];
        let start = |stage| move |cause| AncfLiquidError::Start { stage, cause };
        let mut state = State::for_system(&body, t0, &q, &v).map_err(start("the state"))?;
        // Consistent accelerations (zero at an equilibrium, to the settle tolerance).
        let mut integrator =
            GeneralizedAlpha::new(&body, params).map_err(start("setup of the integrator"))?;
        integrator
            .initialize(&mut body, &mut state)
            .map_err(start("initialization of the integrator"))?;
        // Settled: as if at rest for all earlier time.
        let past = [1.0, 2.0].map(|k| Past::of(&state, t0 - k * params.h));
        let (integrator, earlier) = (Some(integrator), Stats::default());
        Ok(AncfLiquid::of_parts(setup, params, body, state, integrator, earlier, past))
    }

    /// A liquid of these parts, with no window matrix or mass factorization yet.
    fn of_parts(
        setup: AncfSetup,
        params: Params,
        body: LiquidSystem,
        state: State,
        integrator: Option<GeneralizedAlpha>,
        earlier: Stats,
        past: [Past; 2],
    ) -> AncfLiquid {
        let (window_matrix, balance) = (WindowMatrix::default(), Balance::default());
        AncfLiquid { setup, params, body, state, integrator, window_matrix, earlier, past, balance }
    }

    /// The setup it was built from.
    pub fn setup(&self) -> &AncfSetup {
        &self.setup
    }

    /// The full liquid body, at the tank motion last set (a monolithic solve with a
    /// vehicle builds its system from a clone of it); None when it runs reduced to
    /// modes, whose state is not the body's.
    pub fn body(&self) -> Option<&LiquidBody> {
        match &self.body {
            LiquidSystem::Full(b) => Some(b),
            LiquidSystem::Modal(_) => None,
        }
    }

    /// The integrator state: free coordinates, velocities, accelerations.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The integrator parameters of the setup.
    pub fn integrator_params(&self) -> &Params {
        &self.params
    }

    /// The integrator's counters (sub-steps, rejections, Newton iterations,
    /// factorizations) since initialization, carried by clones and saved states: a
    /// restored state counts on from what it had.
    pub fn integrator_stats(&self) -> Stats {
        self.earlier + self.integrator.as_ref().map(GeneralizedAlpha::stats).unwrap_or_default()
    }

    /// Puts the liquid at `state` under `motion`, after a solve outside
    /// [`AncfLiquid::advance`] moved it; [`AncfLiquid::outputs`] then shows it.
    pub fn set_state(&mut self, state: &State, motion: TankMotion) {
        self.earlier = self.integrator_stats();
        let [latest, before] = &mut self.past;
        std::mem::swap(latest, before);
        latest.set(&self.state);
        self.state.clone_from(state);
        self.body.set_motion(motion);
        self.integrator = None;
    }

    /// Advances from the communication point `t` to `t_end` in even sub-steps of at
    /// most the nominal step, the tank's motion at each sub-step's end from
    /// `motion_at(τ)`, τ the time into the step (the inputs' polynomial when the master
    /// sets input derivatives: generalized-alpha balances the loads at the end of its
    /// step). The FMU's time is authoritative: the state's time is set to `t` (it
    /// differs only before the first step when the experiment does not start at 0).
    /// Newton failing at the smallest step is an error that is a discard
    /// ([`AncfLiquidError::is_discard`]).
    pub fn advance(
        &mut self,
        motion_at: impl Fn(f64) -> TankMotion,
        t: f64,
        t_end: f64,
    ) -> Result<(), AncfLiquidError> {
        self.advance_within(motion_at, t, t_end, None)
    }

    /// [`AncfLiquid::advance`] within `budget` (sub-step attempts, wall time): a step
    /// that needs more, or runs out of it, is a discard
    /// ([`AncfLiquidError::is_discard`]) with the liquid left as it was at `t` by the
    /// caller's rollback (a 100 g step input once took 83 s a 10 ms step, a 1,000 s
    /// step hours).
    pub fn advance_within(
        &mut self,
        motion_at: impl Fn(f64) -> TankMotion,
        t: f64,
        t_end: f64,
        budget: Option<Budget>,
    ) -> Result<(), AncfLiquidError> {
        self.state.t = t;
        let h = t_end - t;
        let n = ((h / self.params.h) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        if let Some(b) = budget.filter(|b| n as u64 > b.attempts) {
            let (step, budget) = (self.params.h, b.attempts);
            return Err(AncfLiquidError::OverBudget { h, substeps: n, step, budget });
        }
        // A kept matrix carries on into this window; without one (first window, or a
        // clone or restore built no integrator yet) it starts from the window's.
        let keep = self.setup.reuse_jacobian && self.integrator.is_some();
        let AncfLiquid { body, state, params, integrator, window_matrix, past, .. } = self;
        for k in 1..=n {
            // The step's start becomes the latest past point (a failed step is rolled
            // back with the whole model by the FMI layer).
            let [latest, before] = past;
            std::mem::swap(latest, before);
            latest.set(state);
            let tau = if k == n { h } else { h * k as f64 / n as f64 };
            let target = if k == n { t_end } else { t + tau };
            let result = liquid_integrator(integrator, body, params).and_then(|i| {
                if k == 1 {
                    i.set_budget(budget);
                }
                if k == 1 && !keep {
                    let mut cache = window_matrix.lock().unwrap_or_else(|e| e.into_inner());
                    start_matrix(i, body, state, &mut cache, motion_at(0.0), target)?;
                }
                body.set_motion(motion_at(tau));
                i.integrate_to(body, state, target)
            });
            result.map_err(AncfLiquidError::Step)?;
        }
        Ok(())
    }

    /// Kinetic plus potential energy of the liquid relative to the tank at the current
    /// state \[J\] ([`crate::liquid::LiquidBody::potential_energy`]).
    pub fn energy(&self) -> Result<f64, AncfLiquidError> {
        let o = self.body.observe(&self.state.q, &self.state.v).map_err(observation)?;
        Ok(o.kinetic_energy + self.body.potential_energy(&self.state.q))
    }

    /// Wrench and observables at the current state and motion.
    pub fn outputs(&mut self) -> Result<AncfOutputs, AncfLiquidError> {
        let x = self.state.point();
        let wrench = self
            .body
            .wrench(&x)
            .map_err(|cause| AncfLiquidError::Output { what: "wrench", cause })?;
        let observation = self.body.observe(&self.state.q, &self.state.v).map_err(observation)?;
        Ok(AncfOutputs { wrench: wrench.world, tank_wrench: wrench.tank, observation })
    }
}

/// Whether `motion` loads the liquid as `rest` does, to 1e-9 of gravity: a vehicle
/// model's reference pose reports accelerations of 1e-13 m/s², which must not start
/// the load-stepped settle (on coarse meshes it then stalls at its tolerance).
fn at_rest(motion: &TankMotion, rest: &TankMotion, gravity: &Vector3<f64>) -> bool {
    let (m, r) = (frame_loads(motion, gravity), frame_loads(rest, gravity));
    let g = gravity.norm().max(1.0);
    // The transport term scales with the liquid's extent: take 10 m as a bound.
    let load = (m.specific_force - r.specific_force).norm() + 10.0 * m.transport.norm();
    load <= 1e-9 * g
}

/// The observables' failure at the current state.
fn observation(cause: crate::liquid::LiquidError) -> AncfLiquidError {
    AncfLiquidError::Output { what: "observation", cause }
}

fn liquid_integrator<'a>(
    slot: &'a mut Option<GeneralizedAlpha>,
    body: &LiquidSystem,
    params: &Params,
) -> Result<&'a mut GeneralizedAlpha, Error> {
    let integrator = match slot.take() {
        Some(integrator) => integrator,
        None => GeneralizedAlpha::new(body, *params)?,
    };
    Ok(slot.insert(integrator))
}
