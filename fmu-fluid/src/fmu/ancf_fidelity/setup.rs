//! [`AncfSetup`]: how the ANCF liquid is built from fluid.fmu's parameters (the tank,
//! the fill, the mesh, the material, the contact and the solver), with the defaults
//! the FMU ships and the wall layer they tune.

use dynamics::{LinearSolver, NewtonParams, Params};
use nalgebra::Vector3;

use super::AncfLiquidError;
use crate::liquid::{
    stokes_layer_shear, BoxMesh, Contact, ContactParams, Dofs, FfrBasis, LiquidBody, LiquidParams,
    PressureSpace, TankMesh, WallConditions, INITIAL_SHIFT, WALL_TOLERANCE,
};
use crate::tank::{SloshAxis, TankShape};

/// Spectral radius at infinity ρ∞ of the integrator: 0.8 damps the penalty's acoustic
/// modes (≈ 1e3 rad/s at k = 1e8 Pa, far above the sloshing band) by 0.8 a step while
/// the period error of the resolved sloshing modes stays second order and small.
pub const RHO_INF: f64 = 0.8;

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
    pub(super) fn integrator_params(&self) -> Result<Params, AncfLiquidError> {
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
    pub(super) fn linear_solver(&self) -> LinearSolver {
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
    pub(super) fn body(&self) -> Result<LiquidBody, AncfLiquidError> {
        let mut body = self.body_of_shape()?;
        body.set_gravity(self.gravity);
        Ok(body)
    }

    pub(super) fn body_of_shape(&self) -> Result<LiquidBody, AncfLiquidError> {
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
    pub(super) fn box_body(
        &self,
        block: &BoxMesh,
    ) -> Result<LiquidBody, crate::liquid::LiquidError> {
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
    pub(super) fn integrated_count(&self, n: usize) -> usize {
        if self.modes == 0 {
            n
        } else {
            self.modes
        }
    }

    /// The starting shifts of the hydrostatic settle: a box's default, or
    /// [`CONTACT_SETTLE_SHIFTS`] for a contact-held liquid.
    pub(super) fn settle_shifts(&self) -> &'static [f64] {
        match self.shape {
            TankShape::Box { .. } => &[INITIAL_SHIFT],
            _ => &CONTACT_SETTLE_SHIFTS,
        }
    }
}
