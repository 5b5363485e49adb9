//! The variable table of fluid.fmu: the one source of its modelDescription.xml, its
//! value-reference dispatch and its documentation page. Port names follow the contract
//! of DESIGN.md, so a scene connects `vehicle.tank.*` to `fluid.tank.*` by name.

use std::sync::OnceLock;

use fmi2::description::{Causality, DefaultExperiment, EnumerationType, Variability};
use fmi2::slave::{leak, Capabilities, Depends, ModelInfo, Var, VarType, VariableTable};

use crate::ancf_fidelity::{FFR_PENALTIES, NEWTON_TOLERANCE};
use crate::liquid::{ContactParams, LiquidParams};
use crate::tank::TankShape;

/// Enumeration `TankShape`: values of the `tank.shape` parameter.
pub const SHAPE_CYLINDER: i32 = 1;
pub const SHAPE_ELLIPSOIDAL: i32 = 2;
pub const SHAPE_BOX: i32 = 3;

/// Enumeration `Fidelity`: the liquid models of this FMU.
pub const FIDELITY_RIGID: i32 = 1;
pub const FIDELITY_ANCF: i32 = 2;
pub const FIDELITY_ANCF_FFR: i32 = 3;
pub const FIDELITY_QUASI_STATIC: i32 = 4;
pub const FIDELITY_PENDULUM: i32 = 5;

/// Enumeration `InputAxes`: values of the `input.axes` parameter.
pub const AXES_WORLD: i32 = 1;
pub const AXES_BODY: i32 = 2;

/// The body-axes inputs ([`crate::body_axes`]).
const BODY_DEPENDENCIES: [&str; 12] = [
    "body.f[1]",
    "body.f[2]",
    "body.f[3]",
    "body.w[1]",
    "body.w[2]",
    "body.w[3]",
    "body.dw[1]",
    "body.dw[2]",
    "body.dw[3]",
    "body.euler[1]",
    "body.euler[2]",
    "body.euler[3]",
];

const WRENCH_DEPENDENCIES: [&str; 13] = [
    "tank.q[1]",
    "tank.q[2]",
    "tank.q[3]",
    "tank.q[4]",
    "tank.w[1]",
    "tank.w[2]",
    "tank.w[3]",
    "tank.a[1]",
    "tank.a[2]",
    "tank.a[3]",
    "tank.dw[1]",
    "tank.dw[2]",
    "tank.dw[3]",
];

fn geometry_parameters() -> Vec<&'static str> {
    vec![
        "tank.shape",
        "tank.radius",
        "tank.length",
        "tank.head_length",
        "tank.width",
        "tank.height",
        "fill",
        "density",
    ]
}

/// A world-frame 3-vector input that starts at rest.
fn input_vector(prefix: &str, what: &str, unit: &'static str) -> Vec<Var> {
    Var::vector(prefix, &format!("{what} (world frame)"), |name, description, _| {
        Var::input(name, description, unit, 0.0)
    })
}

fn parameters() -> Vec<Var> {
    let TankShape::Cylinder { radius, length } = TankShape::truck() else {
        unreachable!("the truck tank is a cylinder")
    };
    // What the model represents (a wider value is refused by fmi2SetReal): a tank of
    // 1 cm to 100 m (a rail tank car is 20 m long); liquids from 1 kg/m3 to 2e4 (mercury
    // is 13,534); gravity within 10 g a component. Beyond, the wrench overflowed to inf
    // or NaN (radius 1e200, density 1e308).
    let size = |v: Var| v.range(Some(0.01), Some(100.0));
    let dimension = |name, description, start| size(Var::parameter(name, description, "m", start));
    let mut v = vec![
        Var::enumeration(
            "fidelity",
            "Liquid model: rigid = frozen at the fill level (thesis Sec. 2.9); ancf = ANCF continuum (box, cylinder and ellipsoidal-head tanks); ancf-ffr = ANCF/FFR continuum (thesis Ch. 4): a reduced liquid, stiffer on coarse meshes, see docs/validation.md; quasi-static = free surface normal to the effective gravity; pendulum = that surface reached through the first sloshing modes",
            "Fidelity",
            FIDELITY_RIGID,
        ),
        Var::enumeration("tank.shape", "Tank geometry", "TankShape", SHAPE_CYLINDER),
        dimension("tank.radius", "Radius of the cylindrical shell (cylinder, ellipsoidal)", radius),
        dimension(
            "tank.length",
            "Length of the cylindrical shell (cylinder, ellipsoidal), or of the box along x",
            length,
        ),
        dimension(
            "tank.head_length",
            "Semi-axis along x of each half-ellipsoid head (ellipsoidal)",
            0.6,
        ),
        dimension("tank.width", "Box width along y (box)", 1.0),
        dimension("tank.height", "Box height along z (box)", 1.0),
        Var::parameter("fill", "Liquid depth over tank height at rest, in (0, 1]", "", 0.5)
            .range(Some(0.0), Some(1.0)),
        Var::parameter("density", "Liquid density (water: 1000)", "kg/m3", 1000.0)
            .range(Some(1.0), Some(2e4)),
    ];
    v.extend(Var::vector("gravity", "Gravity (world frame)", |name, description, i| {
        Var::parameter(name, description, "m/s2", [0.0, 0.0, -9.81][i])
            .range(Some(-100.0), Some(100.0))
    }));
    v
}

const MESH_DESCRIPTION: &str = "ancf: elements of the liquid along x, y, z; 0: the default, the thesis's truck mesh for a round tank (6 x 4 x 2, with ancf-ffr 14 x 4 x 2), 4 x 1 x 2 for a box";

/// Parameters of the ancf and ancf-ffr fidelities (ignored by rigid).
fn ancf_parameters() -> Vec<Var> {
    let defaults = LiquidParams::default();
    let contact = ContactParams::default();
    let mut v =
        // 0: crate::mesh_defaults::default_mesh.
        Var::vector("mesh.n", MESH_DESCRIPTION, |name, description, _| Var {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            ty: VarType::Integer { start: 0, min: Some(0), max: Some(64) },
            depends: Depends::Nothing,
        });
    v.push(Var {
        name: "liquid.modes",
        description: "ancf: modes of the modal reduction about the settled state (0: the full liquid); the lowest ones, near-zero circulation modes first",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        ty: VarType::Integer { start: 0, min: Some(0), max: None },
        depends: Depends::Nothing,
    });
    v.extend([
        Var::parameter(
            "solver.step",
            "ancf: nominal internal step of the generalized-alpha integrator (halved on Newton failure)",
            "s",
            2e-3,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "liquid.bulk_modulus",
            "ancf: incompressibility penalty k of U = k/2 int (J - 1)^2 dV0 (thesis Eq. 2.4)",
            "Pa",
            defaults.bulk_penalty,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "liquid.rotation_penalty",
            "ancf-ffr: irrotationality penalty k_r of k_r/2 int |skew F|^2 dV0, a study (it resists the liquid's turn in a round tank)",
            "Pa",
            FFR_PENALTIES.rotation,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "liquid.node_rotation_penalty",
            "ancf-ffr: holds each node's gradient rotation to its elements' (with one pressure an element, the hydrostatic prestress makes the nodes' own turns unstable without it)",
            "Pa",
            FFR_PENALTIES.node_rotation,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "liquid.hourglass_penalty",
            "ancf-ffr: hourglass penalty on the node positions (the prestress makes hourglass modes unstable without it; larger values stiffen the sloshing)",
            "Pa",
            FFR_PENALTIES.hourglass,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "liquid.barrier_penalty",
            "ancf-ffr: one-sided pointwise penalty on det J below 0.5 (one pressure an element keeps each element's volume, not each point's; this stops violent runs folding elements inside)",
            "Pa",
            FFR_PENALTIES.barrier,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "liquid.viscosity",
            "ancf: dynamic viscosity of the Navier-Stokes stress (water: 1e-3)",
            "Pa.s",
            defaults.viscosity,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "contact.stiffness",
            // Pa/m^1.5 has a half-integer exponent, which an FMI BaseUnit cannot hold.
            "ancf, curved tanks: penalty stiffness K of the wall traction K d^1.5, in Pa/m^1.5 (0.4 mm under the half-full truck tank's 8 kPa)",
            "",
            contact.stiffness,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "contact.friction",
            "ancf, curved tanks: Coulomb friction coefficient between liquid and wall; 0: water slides, held back by the wall's viscous layer alone (0.5 reproduces the thesis, Sec. 3.3.1, and holds a tilted surface at rest)",
            "",
            contact.friction,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "solver.tolerance",
            "ancf: Newton tolerance of each internal step, relative to the liquid's coordinates (positions in m, gradients), with the same value as the absolute part in m for coordinates near zero",
            "",
            NEWTON_TOLERANCE,
        )
        .range(Some(0.0), Some(1e-2)),
    ]);
    v.push(Var {
        name: "solver.reuse_jacobian",
        description: "ancf: keep the Newton matrix across communication points (about 1.5 times faster in fmpy alone); a restored FMU state then replays to the Newton tolerance, not bit for bit, so leave it off under a master that rolls back",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        ty: VarType::Boolean { start: false },
        depends: Depends::Nothing,
    });
    v
}

fn inputs() -> Vec<Var> {
    let mut v = input_vector("tank.r", "Position of the tank origin", "m");
    for (i, part) in ["w", "x", "y", "z"].into_iter().enumerate() {
        let description = format!(
            "Orientation quaternion of the tank frame, {part} (scalar first, tank to world)"
        );
        let start = if i == 0 { 1.0 } else { 0.0 };
        v.push(Var::input(leak(format!("tank.q[{}]", i + 1)), leak(description), "", start));
    }
    v.extend(input_vector("tank.v", "Velocity of the tank origin", "m/s"));
    v.extend(input_vector("tank.w", "Angular velocity of the tank", "rad/s"));
    v.extend(input_vector("tank.a", "Acceleration of the tank origin", "m/s2"));
    v.extend(input_vector("tank.dw", "Angular acceleration of the tank", "rad/s2"));
    v
}

/// Nominal magnitude of the wrench outputs [N, N·m]: the scale of a tank-truck load
/// (the half-full truck tank weighs 5.4e4 N), against which a master measures the
/// convergence of a wrench component that is near zero (a lateral force, a torque
/// on a level road) instead of against 1.
const WRENCH_NOMINAL: f64 = 1e4;

/// What the wrench outputs depend on: the motion inputs of both conventions (the
/// parameter `input.axes` picks one; the structure is static).
fn on_motion(name: &'static str, description: &'static str, unit: &'static str) -> Var {
    let inputs = [&WRENCH_DEPENDENCIES[..], &BODY_DEPENDENCIES[..]].concat();
    Var::output(name, description, unit, Depends::On(inputs)).nominal(WRENCH_NOMINAL)
}

fn outputs() -> Vec<Var> {
    let mut v =
        Var::vector("wrench.f", "Force of the liquid on the tank (world frame)", |n, d, _| {
            on_motion(n, d, "N")
        });
    v.extend(Var::vector(
        "wrench.t",
        "Torque of the liquid on the tank about its origin (world frame)",
        |n, d, _| on_motion(n, d, "N.m"),
    ));
    v.extend(Var::vector("liquid.com", "Centre of mass of the liquid (tank frame)", |n, d, _| {
        Var::output(n, d, "m", Depends::Nothing)
    }));
    v
}

/// Observables of the liquid's deformation (constant for rigid).
fn observables() -> Vec<Var> {
    vec![
        Var::output(
            "liquid.volume_error",
            "Relative volume error v/V0 - 1 of the liquid (0 for rigid)",
            "",
            Depends::Nothing,
        ),
        Var::output(
            "liquid.min_det_j",
            "Smallest element Jacobian determinant det J at the penalty points (1 for rigid)",
            "",
            Depends::Nothing,
        ),
        Var::output(
            "liquid.kinetic_energy",
            "Kinetic energy of the liquid relative to the tank frame (0 for rigid)",
            "J",
            Depends::Nothing,
        ),
    ]
}

/// The ancf integrator's effort since initialization (0 for rigid), counted on by a
/// restored FMU state from what it had; a communication step that failed is not
/// counted (the FMU rolls it back).
fn solver_statistics() -> Vec<Var> {
    [
        ("solver.steps", "ancf: internal sub-steps taken"),
        ("solver.rejections", "ancf: internal sub-steps rejected and retried at half the size"),
        ("solver.newton_iterations", "ancf: Newton iterations"),
        ("solver.factorizations", "ancf: Jacobian evaluations and sparse LU factorizations"),
    ]
    .into_iter()
    .map(|(name, description)| Var {
        name,
        description,
        causality: Causality::Output,
        variability: Variability::Discrete,
        ty: VarType::Integer { start: 0, min: Some(0), max: None },
        depends: Depends::Nothing,
    })
    .collect()
}

/// The body-axes convention (`input.axes = body`, [`crate::body_axes`]): its switch, its
/// inputs and the wrench in tank axes (written in both conventions).
fn body_axes() -> Vec<Var> {
    let mut v = vec![Var::enumeration(
        "input.axes",
        "Which inputs give the tank's motion: world = tank.* (pose, velocities and accelerations in the world frame); body = body.* (accelerometer specific force, rates, their derivatives and Euler angles, tank axes)",
        "InputAxes",
        AXES_WORLD,
    )];
    let body = |prefix, what, unit: &'static str, start: [f64; 3]| {
        Var::vector(prefix, what, move |name, description, i| {
            Var::input(name, description, unit, start[i])
        })
    };
    v.extend(body(
        "body.f",
        "input.axes = body: specific force f = A^T (a - g), what an accelerometer on the tank reads (tank axes; level at rest: 0, 0, 9.81)",
        "m/s2",
        [0.0, 0.0, 9.81],
    ));
    v.extend(body(
        "body.w",
        "input.axes = body: angular velocity (tank axes: roll, pitch, yaw rate)",
        "rad/s",
        [0.0; 3],
    ));
    v.extend(body(
        "body.dw",
        "input.axes = body: angular acceleration (tank axes)",
        "rad/s2",
        [0.0; 3],
    ));
    v.extend(body(
        "body.euler",
        "input.axes = body: Euler angles of the tank, ISO 8855 z-y'-x'' (1 roll about x, 2 pitch about y, 3 yaw about z; A = Rz(yaw) Ry(pitch) Rx(roll))",
        "rad",
        [0.0; 3],
    ));
    v.extend(Var::vector(
        "body.wrench.f",
        "Force of the liquid on the tank (tank axes)",
        |n, d, _| on_motion(n, d, "N"),
    ));
    v.extend(Var::vector(
        "body.wrench.t",
        "Torque of the liquid on the tank about its origin (tank axes)",
        |n, d, _| on_motion(n, d, "N.m"),
    ));
    v
}

/// Parameters added after the table was first published (appended so that earlier
/// value references stay).
fn later_parameters() -> Vec<Var> {
    vec![
        Var::parameter(
            "contact.layer_frequency",
            "ancf: frequency the wall's viscous (Stokes) boundary layer is tuned to, a wall shear rho sqrt(nu omega / 2) per unit slip velocity; 0: the geometric mean of the tank's first lateral and longitudinal sloshing frequencies (potential theory)",
            "rad/s",
            0.0,
        )
        .range(Some(0.0), None),
        Var::parameter(
            "pendulum.damping",
            "pendulum: damping ratio of both sloshing modes; 0: the wall's Stokes layer for liquid.viscosity, each mode at its own frequency (about 2.4e-4 for water half-filling the truck's tank)",
            "",
            0.0,
        )
        .range(Some(0.0), Some(1.0)),
    ]
}

fn calculated_parameters() -> Vec<Var> {
    let geometry = || Depends::On(geometry_parameters());
    let shape_only = Depends::On(geometry_parameters()[..6].to_vec());
    let mut v = vec![
        Var::calculated_parameter("tank.capacity", "Volume of the full tank", "m3", shape_only),
        Var::calculated_parameter("liquid.volume", "Volume of the liquid", "m3", geometry()),
        Var::calculated_parameter("liquid.mass", "Mass of the liquid", "kg", geometry()),
    ];
    for (r, c) in [(1, 1), (2, 2), (3, 3), (1, 2), (1, 3), (2, 3)] {
        v.push(Var::calculated_parameter(
            leak(format!("liquid.inertia[{r},{c}]")),
            "Inertia tensor of the liquid about its centre of mass (tank axes)",
            "kg.m2",
            geometry(),
        ));
    }
    v
}

/// Default `solver.max_substeps`: sub-step attempts (accepted and rejected) of one
/// communication step. 200 is 0.4 s of liquid time at the nominal 2 ms: 40 times a
/// 10 ms step's 5, 4 times the 50 ms macro steps of docs/speed-vs-error.md. Under a
/// 100 g lateral step a 4 x 2 x 2 truck tank took 320 to 480 attempts (6 to 11 s) for
/// each 10 ms step; now it stops at 200 with fmi2Discard.
pub const MAX_SUBSTEPS: i32 = 200;

/// What bounds an ancf communication step in time (fmi2Discard past it).
fn budget_parameters() -> Vec<Var> {
    vec![
        Var {
            name: "solver.max_substeps",
            description: "ancf: most internal sub-step attempts (accepted and rejected) in one communication step; past it fmi2DoStep returns fmi2Discard with the reason",
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            ty: VarType::Integer { start: MAX_SUBSTEPS, min: Some(1), max: None },
            depends: Depends::Nothing,
        },
        Var::parameter(
            "solver.max_step_time",
            "ancf: most wall-clock time of one communication step (0: no limit); past it fmi2DoStep returns fmi2Discard with the reason. Off by default: a limit makes the result depend on the machine's speed",
            "s",
            0.0,
        )
        .range(Some(0.0), None),
    ]
}

fn variables() -> Vec<Var> {
    // The ancf rows come last so that the value references of the earlier rows stay.
    [
        parameters(),
        inputs(),
        outputs(),
        calculated_parameters(),
        ancf_parameters(),
        observables(),
        solver_statistics(),
        body_axes(),
        budget_parameters(),
        later_parameters(),
        crate::fmu::instantaneous_mass::variables(on_motion),
    ]
    .concat()
}

/// The model description data of fluid.fmu.
pub fn info() -> &'static ModelInfo {
    static INFO: OnceLock<ModelInfo> = OnceLock::new();
    INFO.get_or_init(|| {
        ModelInfo::new(ModelInfo {
            model_name: "tankslosh.fluid",
            model_identifier: "fluid",
            description: "Liquid cargo in a vehicle tank: takes the tank's motion, returns the wrench of the liquid on the tank",
            version: env!("CARGO_PKG_VERSION"),
            enumerations: vec![
                EnumerationType::new("Fidelity", "Liquid model", &[
                    ("rigid", FIDELITY_RIGID, "Liquid frozen at its fill level (equivalent rigid body)"),
                    ("ancf", FIDELITY_ANCF, "ANCF continuum liquid (thesis Ch. 2-3): box tanks with exact walls, curved tanks with penalty contact"),
                    ("ancf-ffr", FIDELITY_ANCF_FFR, "ANCF/FFR continuum liquid (thesis Ch. 4): nodal positions and infinitesimal rotations in the tank frame, one pressure an element, held stable by node-rotation and hourglass penalties. Needs a finer mesh than ANCF: on the thesis's 112-element truck mesh a steady 0.3 g tilt is 1.4 % short but a spurious mode at 0.6 of the sloshing frequency takes a fifth of its lateral mass; on 14 x 8 x 4 (mesh.n) the sloshing mode is 2.6 % high and the tilt 0.4 % short (docs/validation.md); for comparison with the thesis, not for loads"),
                    ("quasi-static", FIDELITY_QUASI_STATIC, "Free surface at every instant the plane normal to the effective gravity that holds the liquid's volume (any tank shape and fill): steady states exact, no sloshing"),
                    ("pendulum", FIDELITY_PENDULUM, "The quasi-static surface reached through the first lateral and longitudinal sloshing modes (potential theory for the tank and fill) as damped pendulums: an equivalent mechanical model"),
                ]),
                EnumerationType::new("InputAxes", "Convention of the motion inputs", &[
                    ("world", AXES_WORLD, "tank.*: position, orientation quaternion, velocities and accelerations in the world frame (DESIGN.md's port contract); wrench.* in the world frame"),
                    ("body", AXES_BODY, "body.*: specific force, angular velocity and acceleration in tank axes, Euler angles z-y'-x''; body.wrench.* is the wrench in tank axes"),
                ]),
                EnumerationType::new("TankShape", "Tank geometry", &[
                    ("cylinder", SHAPE_CYLINDER, "Horizontal cylinder with flat ends (truck, thesis Fig. 2.3)"),
                    ("ellipsoidal", SHAPE_ELLIPSOIDAL, "Cylinder with half-ellipsoid heads (rail tank car, thesis Sec. 3.5.2)"),
                    ("box", SHAPE_BOX, "Rectangular box"),
                ]),
            ],
            default_experiment: DefaultExperiment { start_time: Some(0.0), stop_time: Some(10.0), tolerance: None, step_size: Some(0.01) },
            capabilities: Capabilities {
                variable_step_size: true,
                interpolate_inputs: true,
                max_output_derivative_order: 2,
                get_set_state: true,
                serialize_state: true,
                directional_derivatives: true,
            },
            variables: VariableTable::new(variables()).expect("the fluid variable table is consistent"),
            guid: String::new(),
        })
    })
}
