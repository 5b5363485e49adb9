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

mod derivatives;
mod error;

use std::sync::{Arc, Mutex};

use dynamics::{
    Budget, Error, GeneralizedAlpha, LinearSolver, NewtonParams, Params, State, Stats, StepMatrix,
    System,
};
use nalgebra::{DMatrix, Vector3};

use crate::liquid::{
    frame_loads, settle_ramped, settle_with_shifts, stokes_layer_shear, BoxMesh, Contact,
    ContactParams, Dofs, FfrBasis, LiquidBody, LiquidParams, LiquidSystem, ModalBasis, Observation,
    PressureSpace, SettleParams, TankMesh, TankMotion, WallConditions, Wrench, INITIAL_SHIFT,
    WALL_TOLERANCE,
};
use crate::tank::{SloshAxis, TankShape};
use derivatives::{past_len, Balance, Past};
pub use derivatives::{FrameInputs, WrenchRates};
pub use error::AncfLiquidError;

/// Spectral radius at infinity ρ∞ of the integrator: 0.8 damps the penalty's acoustic
/// modes (≈ 1e3 rad/s at k = 1e8 Pa, far above the sloshing band) by 0.8 a step while
/// the period error of the resolved sloshing modes stays second order and small.
pub const RHO_INF: f64 = 0.8;

/// Load steps of [`settle_ramped`] from rest to a non-rest initial motion: about
/// 0.01 g a step for 0.3 g (the basin the statics module measured).
const RAMP_INCREMENTS: usize = 30;

/// Starting shifts ε of the hydrostatic settle of a contact-held liquid \[1/s²\],
/// tried in turn from the stress-free mesh until one settles. At the stress-free start
/// the contact law K δ^1.5 has no stiffness, so the first steps are a pseudo-time march
/// of Δ ≈ g/ε = 1 mm against gravity until the wetted wall pushes back (the truck
/// tank: 11 iterations, 0.43 mm penetration). The default 1 of a box with exact walls
/// would throw the whole liquid metres out of the tank. Finer meshes need a slower
/// march: the truck tank's 6 × 8 × 4 mesh stalls at 1.3e6 N from 1e4 and settles in 51
/// iterations from 1e5 (280 from 1e6).
pub const CONTACT_SETTLE_SHIFTS: [f64; 3] = [1e4, 1e5, 1e6];

/// Iterations a kept Newton matrix may still need before it is refactored, with
/// `reuse_jacobian`: a tangent and its LU cost about 40 residuals on the 48-element
/// truck liquid, so a stale matrix that converges in 8 more iterations is cheaper
/// (measured on the prescribed lane change: 586 factorizations and 4,336 iterations
/// in 29 s against 732 and 3,429 in 38 s at the default 3; without reuse 1,093 and
/// 2,454 in 48 s). Since the block LU and the weighted tangents (2026-12-17) a tangent
/// and its factorization cost about 20 residuals and solves; 4, 6, 8 and 12 then gave
/// 404, 344, 322 and 322 factorizations and run times within the machine's noise.
const REUSED_REFACTOR: u32 = 8;

/// Default Newton tolerance of the liquid's steps (`solver.tolerance`), relative to
/// its coordinates, and in metres (gradient units) for those near zero: 1 µm on a
/// tank of metres. The step's truncation error is a hundred times larger (the 10 ms
/// lane change is 0.2 % of its 45 mm swing off the 5 ms one). Measured against
/// dynamics' default (1e-8 relative, 1e-10 absolute), every output's error against
/// the 5 ms run stayed the same to the digits shown, and the lane change's Newton
/// iterations fell from 3,761 to 1,988. Every hard case of docs/validation.md ran to
/// its end at 1e-6; at 1e-7 the shallow (fill 0.1) braking did not (fmi2Discard at
/// the impact on the head, 2.9 s). The half-full braking is slower at 1e-6 than at
/// 1e-7 or 1e-8 (more steps rejected at its impacts; docs/performance.md, "Real time
/// reached").
pub const NEWTON_TOLERANCE: f64 = 1e-6;

/// Increments of a kept Newton matrix that Anderson acceleration combines. The
/// prescribed lane change measured 2 as good as 3 or 4 (Newton iterations within
/// 1 %); see docs/performance.md for what it saves.
const ANDERSON_DEPTH: usize = 2;

/// The wall's viscous boundary layer of a liquid in a tank: the frequency it is tuned
/// to and the shear coefficient that follows ([`crate::liquid::stokes_layer_shear`]).
///
/// A Stokes layer's shear per unit slip grows as √ω, and one linear coefficient has to
/// serve every mode. The default tunes it to the geometric mean of the first lateral
/// and the first longitudinal sloshing frequencies (potential theory,
/// [`TankShape::sloshing_mode`]), so that each of the two modes is damped within a
/// factor (ω_lat/ω_long)^¼ of its own boundary layer's: 1.27 on the half-full truck
/// (4.00 and 1.53 rad/s), 1.41 on the rail car (3.27 and 0.83). A tank full to the
/// roof (fill ≥ 0.95) has no sloshing worth the name; it is tuned as at 0.95.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallLayer {
    /// ω the layer is tuned to \[rad/s\].
    pub omega: f64,
    /// c = ρ √(ν ω / 2) \[Pa·s/m\].
    pub shear: f64,
}

/// The highest fill whose sloshing modes tune the wall layer (see [`WallLayer`]).
const LAYER_FILL_LIMIT: f64 = 0.95;

impl WallLayer {
    /// The layer of `params`'s liquid (density, viscosity) in `shape` at `fill` under
    /// gravity `gravity` \[m/s²\], tuned to `frequency` \[rad/s\] (0: the default).
    pub fn new(
        shape: &TankShape,
        fill: f64,
        gravity: f64,
        params: &LiquidParams,
        frequency: f64,
    ) -> Result<WallLayer, String> {
        let omega = if frequency > 0.0 {
            frequency
        } else if params.viscosity == 0.0 {
            return Ok(WallLayer { omega: 0.0, shear: 0.0 });
        } else {
            let fill = fill.min(LAYER_FILL_LIMIT);
            let mode = |axis| {
                shape.sloshing_mode(fill, gravity, axis).map(|m| m.omega).map_err(|e| {
                    format!("contact.layer_frequency = 0: no sloshing frequency to tune to: {e}")
                })
            };
            (mode(SloshAxis::Lateral)? * mode(SloshAxis::Longitudinal)?).sqrt()
        };
        if !omega.is_finite() {
            return Err(format!("contact.layer_frequency = {frequency} must be finite"));
        }
        let shear = stokes_layer_shear(params.density, params.viscosity, omega);
        Ok(WallLayer { omega, shear })
    }
}

/// The element's coordinates: fully parameterized ANCF (`fidelity = ancf`), or
/// ANCF/FFR (`fidelity = ancf-ffr`: a node's position and an infinitesimal rotation
/// of its gradients in the tank frame, [`crate::liquid::ffr`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Coordinates {
    #[default]
    Ancf,
    AncfFfr,
}

/// The moduli \[Pa\] of the penalties that hold the ANCF/FFR liquid statically stable
/// ([`crate::liquid::stabilization`]) and of the irrotationality study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FfrPenalties {
    /// ½ k_r ∫ |skew F|² ([`crate::liquid::rotation`]): off; it resists the liquid's
    /// turn in a round tank (the steady 0.3 g tilt 36 % short at 1e4 Pa).
    pub rotation: f64,
    /// Node rotation k_n: 1e5 Pa. From 1e5 to 1e7 Pa the box's first mode moves by
    /// at most 0.13 points (+5.65 to +5.78 % on 4 × 1 × 2, `liquid_sloshing_frequency`);
    /// at 1e4 an unstable mode returns on 16 × 1 × 8.
    pub node_rotation: f64,
    /// Hourglass k_h: 1e2 Pa. 1e1 and 3e1 leave unstable modes on the box at depth
    /// 0.5 m; the stiffening grows with it (+0.29 % at 1e2, +0.65 % at 1e3 on
    /// 16 × 1 × 8).
    pub hourglass: f64,
    /// The one-sided det J barrier k_b ([`LiquidParams::barrier_penalty`]): 1e6 Pa,
    /// a hundred times the hydrostatic pressure at a metre, zero where J ≥ 0.5.
    pub barrier: f64,
}

/// fluid.fmu's defaults of the ancf-ffr penalties.
pub const FFR_PENALTIES: FfrPenalties =
    FfrPenalties { rotation: 0.0, node_rotation: 1e5, hourglass: 1e2, barrier: 1e6 };

impl Default for FfrPenalties {
    fn default() -> Self {
        FFR_PENALTIES
    }
}

impl Coordinates {
    /// The element's parameters from the material ones (`base`): ANCF takes them as
    /// they are. The ANCF/FFR gradients only turn, and the pointwise penalty locks
    /// them (docs/validation.md), so they get one pressure an element, held statically
    /// stable by the `penalties`.
    pub fn liquid_params(self, base: LiquidParams, penalties: FfrPenalties) -> LiquidParams {
        match self {
            Coordinates::Ancf => base,
            Coordinates::AncfFfr => LiquidParams {
                pressure: PressureSpace::Constant,
                rotation_penalty: penalties.rotation,
                node_rotation_penalty: penalties.node_rotation,
                hourglass_penalty: penalties.hourglass,
                barrier_penalty: penalties.barrier,
                ..base
            },
        }
    }
}

/// How the ANCF liquid is built: the tank, the fill, the mesh and the solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AncfSetup {
    /// ANCF or ANCF/FFR coordinates.
    pub coordinates: Coordinates,
    /// The tank (box: walls exact; otherwise penalty contact).
    pub shape: TankShape,
    /// Liquid depth over tank height at rest.
    pub fill: f64,
    /// Elements along x, y, z.
    pub counts: [usize; 3],
    /// Material and quadrature parameters.
    pub params: LiquidParams,
    /// Fluid-tank contact (curved tanks).
    pub contact: ContactParams,
    /// Nominal internal step \[s\].
    pub step: f64,
    /// Newton tolerance of a step: relative to the coordinates, and in metres (or
    /// gradient units) near zero ([`NEWTON_TOLERANCE`]).
    pub tolerance: f64,
    /// Keep the Newton matrix across communication points (`REUSED_REFACTOR`);
    /// off, every window starts from a matrix that is a function of its start state
    /// alone, so a restored state replays bit for bit.
    pub reuse_jacobian: bool,
    /// Modes of the modal reduction ([`crate::liquid::ModalLiquid`]); 0: the full liquid.
    pub modes: usize,
    /// Gravity g \[m/s²\], world frame.
    pub gravity: Vector3<f64>,
}

impl AncfSetup {
    /// The integrator parameters: generalized-alpha with ρ∞ = [`RHO_INF`], steps
    /// halved on a Newton failure down to step/1024 (then fmi2Discard), Newton to
    /// `tolerance`, accelerated over [`ANDERSON_DEPTH`] increments, and the Newton
    /// matrix kept across sub-steps only with `reuse_jacobian`.
    fn integrator_params(&self) -> Result<Params, AncfLiquidError> {
        if !(self.tolerance > 0.0 && self.tolerance <= 1e-2) {
            return Err(AncfLiquidError::Setup(format!(
                "solver.tolerance = {}: need 0 < tolerance <= 1e-2",
                self.tolerance
            )));
        }
        let accelerated = NewtonParams {
            anderson_depth: ANDERSON_DEPTH,
            rtol: self.tolerance,
            atol: self.tolerance,
            // Measured on the lane change: the residual check at the converged iterate
            // never overruled the increment's estimate (the same iterations and outputs
            // to the bit without it), so the step skips that evaluation.
            verify_residual: false,
            ..NewtonParams::default()
        };
        let newton = if self.reuse_jacobian {
            NewtonParams {
                refactor_iterations: REUSED_REFACTOR,
                max_reuse_backoff: 0,
                ..accelerated
            }
        } else {
            accelerated
        };
        let p = Params {
            h: self.step,
            h_min: self.step / 1024.0,
            rho_inf: RHO_INF,
            reuse_jacobian: self.reuse_jacobian,
            newton,
            linear_solver: self.linear_solver(),
            ..Params::default()
        };
        let invalid = |e| AncfLiquidError::Setup(format!("solver.step = {}: {e}", self.step));
        p.validate().map_err(invalid)?;
        Ok(p)
    }

    /// The Newton matrix's factorization: the LDLᵀ of its symmetric part when the
    /// matrix is symmetric but for small terms (a box with exact walls, or
    /// frictionless contact: measured, the same iterations as the LU on the truck
    /// lane change, at 0.7 of its wall time), the exact matrix's block-tridiagonal LU
    /// otherwise. Friction's dependence on the normal pressure is unsymmetric and as
    /// large as μ times the contact stiffness: with it, the symmetric part doubles the
    /// factorizations. The block LU gives the sparse LU's iterates to rounding (the
    /// same counts on the lane change) at about 0.8 of its wall time, since it keeps
    /// the fill within neighbouring levels of the mesh (docs/performance.md). The
    /// modal liquid's small dense matrix keeps the sparse LU.
    fn linear_solver(&self) -> LinearSolver {
        let frictionless =
            matches!(self.shape, TankShape::Box { .. }) || self.contact.friction == 0.0;
        match (self.modes, frictionless) {
            (0, true) => LinearSolver::SymmetricLdlt,
            (0, false) => LinearSolver::BlockTridiagonal,
            _ => LinearSolver::Lu,
        }
    }

    /// The liquid body: in a box the walls imposed exactly (fixed ANCF coordinates, or
    /// held FFR translations and tilts) with the wall's viscous layer as a shear-only
    /// contact, in a curved tank held by contact alone.
    fn body(&self) -> Result<LiquidBody, AncfLiquidError> {
        let mut body = self.body_of_shape()?;
        body.set_gravity(self.gravity);
        Ok(body)
    }

    fn body_of_shape(&self) -> Result<LiquidBody, AncfLiquidError> {
        let fail = AncfLiquidError::Body;
        if let TankShape::Box { length, width, height } = self.shape {
            let block =
                BoxMesh::in_box_tank(length, width, height, self.fill * height, self.counts);
            return self.box_body(&block).map_err(fail);
        }
        let mesh = TankMesh::new(self.shape, self.fill, self.counts)
            .map_err(fail)?
            .build()
            .map_err(fail)?;
        // The mesh conforms to the tank: its reference boundary is the wall at rest.
        let params = ContactParams { reference_gaps: true, ..self.contact };
        let contact = Contact::new(&mesh, self.shape, params).map_err(fail)?;
        let body = match self.coordinates {
            Coordinates::Ancf => {
                let dofs = Dofs::from_mask(&vec![false; mesh.coordinate_count()]);
                LiquidBody::with_contact(mesh, dofs, self.params, contact)
            }
            Coordinates::AncfFfr => FfrBasis::new(&mesh, &[], WallConditions::Exact, 0.0)
                .and_then(|basis| LiquidBody::ffr(mesh, basis, self.params, Some(contact))),
        };
        body.map_err(fail)
    }

    /// A box tank's liquid: the walls exact, and their viscous layer (if any) as a
    /// contact without normal stiffness or Coulomb friction.
    fn box_body(&self, block: &BoxMesh) -> Result<LiquidBody, crate::liquid::LiquidError> {
        let (mesh, walls) = (block.build()?, block.walls());
        let layer = (self.contact.wall_shear > 0.0).then_some(ContactParams {
            stiffness: 0.0,
            damping: 0.0,
            friction: 0.0,
            ..self.contact
        });
        let contact = layer.map(|p| Contact::new(&mesh, self.shape, p)).transpose()?;
        match (self.coordinates, contact) {
            (Coordinates::Ancf, None) => LiquidBody::box_tank(block, self.params),
            (Coordinates::Ancf, Some(c)) => {
                let dofs = Dofs::walls(&mesh, &walls, WALL_TOLERANCE)?;
                LiquidBody::with_contact(mesh, dofs, self.params, c)
            }
            (Coordinates::AncfFfr, contact) => {
                let basis = FfrBasis::new(&mesh, &walls, WallConditions::Exact, WALL_TOLERANCE)?;
                LiquidBody::ffr(mesh, basis, self.params, contact)
            }
        }
    }

    /// Coordinates the integrator advances for a liquid of `n`: n, or the modes.
    fn integrated_count(&self, n: usize) -> usize {
        if self.modes == 0 {
            n
        } else {
            self.modes
        }
    }

    /// The starting shifts of the hydrostatic settle: a box's default, or
    /// [`CONTACT_SETTLE_SHIFTS`] for a contact-held liquid.
    fn settle_shifts(&self) -> &'static [f64] {
        match self.shape {
            TankShape::Box { .. } => &[INITIAL_SHIFT],
            _ => &CONTACT_SETTLE_SHIFTS,
        }
    }
}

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

type WindowMatrix = Arc<Mutex<Option<(WindowKey, StepMatrix)>>>;

/// What a window's first Newton matrix depends on: the state it starts from, the tank
/// motion at its start and the sub-step size, compared bit for bit.
#[derive(Clone, Debug, PartialEq)]
struct WindowKey {
    state: Vec<u64>,
    motion: Vec<u64>,
    h: u64,
}

impl WindowKey {
    fn new(state: &State, motion: &TankMotion, h: f64) -> WindowKey {
        let m = motion;
        let values = m.q.iter().chain(&m.a).chain(&m.w).chain(&m.dw);
        let motion = values.map(|x| x.to_bits()).collect();
        let state = state.to_vec().iter().map(|x| x.to_bits()).collect();
        WindowKey { state, motion, h: h.to_bits() }
    }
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

    /// The liquid for `setup` with its state read from `saved` (what
    /// [`AncfLiquid::saved_state`] wrote), the integrator rebuilt on first use.
    pub fn restored(setup: AncfSetup, saved: &[f64]) -> Result<AncfLiquid, AncfLiquidError> {
        let params = setup.integrator_params()?;
        let full = setup.body()?;
        let n = full.n_q();
        let len = saved_len_of(&setup, n);
        if saved.len() != len {
            let what = format!("{} values, expected {len}", saved.len());
            return Err(AncfLiquidError::State(what));
        }
        let m = setup.integrated_count(n);
        let mut state = State::new(0.0, &vec![0.0; m], &vec![0.0; m], 0);
        let (counts, saved) = saved.split_at(STATS_LEN);
        let (state_part, saved) = saved.split_at(state.serialized_len());
        state.read_from(state_part).map_err(|e| AncfLiquidError::State(e.to_string()))?;
        let (past_part, basis_part) = saved.split_at(2 * past_len(m));
        let past = [0, 1].map(|k| Past::read(&past_part[k * past_len(m)..], m));
        let basis = (setup.modes > 0).then(|| Arc::new(read_basis(basis_part, n, m)));
        let body = LiquidSystem::new(full, basis).map_err(AncfLiquidError::Modes)?;
        let earlier = read_stats(counts);
        Ok(AncfLiquid::of_parts(setup, params, body, state, None, earlier, past))
    }

    /// Length of [`AncfLiquid::saved_state`] for `setup`: the integrator state, the two
    /// sub-step ends before it, and with modes the basis (q_s, Φ, ω²: a fresh instance
    /// cannot rebuild it without settling again).
    pub fn saved_len(setup: &AncfSetup) -> Result<usize, AncfLiquidError> {
        Ok(saved_len_of(setup, setup.body()?.n_q()))
    }

    /// The integrator's counts, its state and the modal basis, serialized.
    pub fn saved_state(&self) -> Vec<f64> {
        let mut saved = write_stats(&self.integrator_stats());
        saved.extend(self.state.to_vec());
        self.past.iter().for_each(|p| p.write(&mut saved));
        if let Some(b) = self.body.basis() {
            saved.extend_from_slice(&b.rest);
            saved.extend_from_slice(b.shapes.as_slice());
            saved.extend_from_slice(&b.eigenvalues);
        }
        saved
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

/// Gives the window's first sub-step its Newton matrix: the one evaluated at the
/// predictor under the tank motion at the window's start (`start`), which is a
/// function of the state and the start motion alone. A strongly coupled master
/// re-steps a window from the same state with inputs that differ only in their slope,
/// so every re-evaluation reuses the factorization of the first (`cache`), and a
/// restored state replays bit for bit whether the cache is there or not.
fn start_matrix(
    integrator: &mut GeneralizedAlpha,
    body: &mut LiquidSystem,
    state: &State,
    cache: &mut Option<(WindowKey, StepMatrix)>,
    start: TankMotion,
    target: f64,
) -> Result<(), Error> {
    let h = integrator.next_step_size(state, target);
    let key = WindowKey::new(state, &start, h);
    if let Some((k, m)) = cache {
        if *k == key {
            integrator.set_step_matrix(m.clone());
            return Ok(());
        }
    }
    body.set_motion(start);
    integrator.prepare_step_matrix(body, state, h)?;
    *cache = integrator.step_matrix().map(|m| (key, m));
    Ok(())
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

/// [`AncfLiquid::saved_len`] for a liquid of `n` coordinates.
fn saved_len_of(setup: &AncfSetup, n: usize) -> usize {
    let m = setup.integrated_count(n);
    let state = State::new(0.0, &vec![0.0; m], &vec![0.0; m], 0).serialized_len();
    let basis = if setup.modes == 0 { 0 } else { n + n * m + m };
    STATS_LEN + state + 2 * past_len(m) + basis
}

/// Counters of [`Stats`] in a saved state.
const STATS_LEN: usize = 5;

/// The counters as f64 (exact below 2^53).
fn write_stats(s: &Stats) -> Vec<f64> {
    [s.steps, s.rejections, s.newton_iterations, s.factorizations, s.residual_evaluations]
        .map(|c| c as f64)
        .to_vec()
}

fn read_stats(values: &[f64]) -> Stats {
    let c = |i: usize| values[i] as u64;
    Stats {
        steps: c(0),
        rejections: c(1),
        newton_iterations: c(2),
        factorizations: c(3),
        residual_evaluations: c(4),
    }
}

/// The modal basis of `n` coordinates and `m` modes from its serialized values.
fn read_basis(values: &[f64], n: usize, m: usize) -> ModalBasis {
    let (rest, tail) = values.split_at(n);
    let (shapes, eigenvalues) = tail.split_at(n * m);
    ModalBasis {
        rest: rest.to_vec(),
        shapes: DMatrix::from_column_slice(n, m, shapes),
        eigenvalues: eigenvalues.to_vec(),
    }
}
