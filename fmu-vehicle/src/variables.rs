//! The variable table of vehicle.fmu: the one source of its modelDescription.xml, its
//! value-reference dispatch and its documentation page. Port names follow the contract
//! of DESIGN.md, so a scene connects `vehicle.tank.*` to `fluid.tank.*` and
//! `fluid.wrench.*` to `vehicle.wrench.*` by name.

use std::sync::OnceLock;

use fmi2::description::{DefaultExperiment, EnumerationType};
use fmi2::slave::{leak, Capabilities, Depends, ModelInfo, Var, VariableTable};

use dynamics::impulse;

use crate::spring_tank::SpringTankParams;
use crate::truck::{Maneuver, Road, Speed, TruckParams};

/// Enumeration `Vehicle`: values of the `vehicle` parameter, one per vehicle model.
pub const VEHICLE_SPRING_TANK: i32 = 1;
/// The thesis's tanker truck ([`crate::truck`]).
pub const VEHICLE_TRUCK: i32 = 2;

/// Enumeration `Maneuver`: what drives the truck ([`crate::truck::Maneuver`]).
pub const MANEUVER_STRAIGHT: i32 = 1;
pub const MANEUVER_BRAKING: i32 = 2;
pub const MANEUVER_LANE_CHANGE: i32 = 3;
pub const MANEUVER_CURVE: i32 = 4;
pub const MANEUVER_TILT_TABLE: i32 = 5;
pub const MANEUVER_RAMP_STEER: i32 = 6;
pub const MANEUVER_DOUBLE_LANE_CHANGE: i32 = 7;

/// Vehicle width of the double lane change's cone layout [m]: 2.44 m (8 ft), the body
/// width of a US medium-duty tanker (the thesis gives the track, 1.939 m, not the width).
pub const DLC_WIDTH: f64 = 2.44;

/// Tilt rate of the tilt table [rad/s]: 0.5 °/s, slow enough to be quasi-static (the
/// platform's rotation adds ω² r ≈ 2e-4 m/s² at the tank, 2e-5 g, left out) and to
/// reach the truck's threshold (about 25°) in under a minute of simulated time.
pub const TILT_RATE: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// Time the ramp steer's lateral acceleration takes from 0 to 1 g [s]: 20 s, 0.05 g/s
/// (0.49 m/s³), so that the roll lags the steady state by the roll mode's time only.
pub const RAMP_STEER_DURATION: f64 = 20.0;

/// Number of wheels of the truck (tire outputs 1..10).
pub const TIRE_COUNT: usize = 10;

/// Internal step of the integrator [s]. 1 ms: the spring tank's 0.43-1 Hz modes get
/// over 1000 steps per period, a phase error of generalized-alpha of (ωh)²/12 ≈ 3e-6
/// per period.
const SOLVER_STEP: f64 = 1e-3;
/// Spectral radius at infinity of generalized-alpha. 0.8, the shared default: it damps
/// modes far above the band of interest (a tanker truck's tyre and suspension modes,
/// a co-simulation partner's noise in the wrench), while the spring tank's resolved
/// modes lose only O((ωh)³) of their energy per step.
const SOLVER_RHO_INF: f64 = 0.8;

/// A world-frame 3-vector port `prefix[1..3]`, built by `make(name, description, i)`.
fn world_vector(
    prefix: &str,
    what: &str,
    make: impl Fn(&'static str, &'static str, usize) -> Var,
) -> Vec<Var> {
    Var::vector(prefix, &format!("{what} (world frame)"), make)
}

fn output_vector(
    prefix: &str,
    what: &str,
    unit: &'static str,
    depends: impl Fn(usize) -> Depends,
) -> Vec<Var> {
    world_vector(prefix, what, |name, description, i| {
        Var::output(name, description, unit, depends(i))
    })
}

fn input_vector(prefix: &str, what: &str, unit: &'static str) -> Vec<Var> {
    world_vector(prefix, what, |name, description, _| Var::input(name, description, unit, 0.0))
}

fn variables() -> Vec<Var> {
    let d = SpringTankParams::default();
    let mut v = vec![
        Var::enumeration(
            "vehicle",
            "Vehicle model: truck = the thesis's tanker truck (the default); spring_tank = a tank on springs to ground, forced laterally (the added-mass test rig)",
            "Vehicle",
            VEHICLE_TRUCK,
        ),
        Var::parameter(
            "tank.mass",
            "Mass of the empty tank body, m_s (spring_tank; thesis Table 2.1: 1301 kg)",
            "kg",
            d.mass,
        )
        ,
    ];
    for (i, axis) in ["x (longitudinal)", "y (lateral)"].into_iter().enumerate() {
        v.push(Var::parameter(
            leak(format!("spring.stiffness[{}]", i + 1)),
            leak(format!("Stiffness of the spring to ground along {axis}, k (spring_tank)")),
            "N/m",
            d.stiffness[i],
        ));
    }
    for (i, axis) in ["x (longitudinal)", "y (lateral)"].into_iter().enumerate() {
        v.push(Var::parameter(
            leak(format!("spring.damping[{}]", i + 1)),
            leak(format!("Rate of the damper to ground along {axis}, c (spring_tank)")),
            "N.s/m",
            d.damping[i],
        ));
    }
    v.extend([
        Var::parameter("forcing.amplitude", "Amplitude F0 of the lateral force F0 sin(2 pi f (t - t_start)) on the tank (spring_tank)", "N", d.amplitude),
        Var::parameter("forcing.frequency", "Frequency f of the lateral forcing (spring_tank)", "Hz", d.frequency),
        Var::parameter("tank.x0", "Initial x of the tank origin (springs relaxed at 0)", "m", 0.0),
        Var::parameter("tank.y0", "Initial y of the tank origin (springs relaxed at 0)", "m", 0.0),
        Var::parameter("tank.z0", "Height of the tank origin, fixed (spring_tank)", "m", d.z0),
        Var::parameter("tank.vx0", "Initial x velocity of the tank origin", "m/s", 0.0),
        Var::parameter("tank.vy0", "Initial y velocity of the tank origin", "m/s", 0.0),
        Var::parameter("solver.step", "Internal step of the implicit generalized-alpha integrator (at most; communication steps are met exactly)", "s", SOLVER_STEP),
        Var::parameter("solver.rho_inf", "Spectral radius at infinity of generalized-alpha: 1 = trapezoidal rule, no numerical damping", "", SOLVER_RHO_INF),
    ]);
    v.extend(truck_parameters());
    v.extend(input_vector("wrench.f", "Force of the liquid on the tank", "N"));
    v.extend(input_vector(
        "wrench.t",
        "Torque of the liquid on the tank about its origin (no effect on spring_tank)",
        "N.m",
    ));
    let nothing = |_| Depends::Nothing;
    v.extend(output_vector("tank.r", "Position of the tank origin", "m", nothing));
    for (i, part) in ["w", "x", "y", "z"].into_iter().enumerate() {
        v.push(Var::output(
            leak(format!("tank.q[{}]", i + 1)),
            leak(format!(
                "Orientation quaternion of the tank frame, {part} (scalar first, tank to world)"
            )),
            "",
            Depends::Nothing,
        ));
    }
    v.extend(output_vector("tank.v", "Velocity of the tank origin", "m/s", nothing));
    v.extend(output_vector("tank.w", "Angular velocity of the tank", "rad/s", nothing));
    // The accelerations follow from the wrench at once (M v̇ + C_qᵀλ = Q(wrench)):
    // direct feedthrough. The spring tank uses only f_x and f_y; the truck all six.
    let wrench = || Depends::On(load_inputs());
    v.extend(output_vector("tank.a", "Acceleration of the tank origin", "m/s2", |_| wrench()));
    v.extend(output_vector("tank.dw", "Angular acceleration of the tank", "rad/s2", |_| wrench()));
    for (i, axis) in ["x", "y"].into_iter().enumerate() {
        v.push(Var::output(
            leak(format!("spring.force[{}]", i + 1)),
            leak(format!(
                "Force of the spring on the tank, -k r, {axis} component (dampers not included)"
            )),
            "N",
            Depends::Nothing,
        ));
    }
    v.push(Var::output(
        "vehicle.energy",
        "Kinetic energy plus the energy stored in the springs (truck: and the potential energy of gravity, zero at ground level)",
        "J",
        Depends::Nothing,
    ));
    v.extend(truck_outputs());
    // Last, so that the value references of the variables before keep theirs.
    v.extend(impulse_inputs());
    v
}

/// What the models represent, per Real parameter (fmi2SetReal refuses the rest): a
/// tank of up to 1e6 kg, a road vehicle's speeds (to 100 m/s), distances and times on a
/// road's scale. Beyond them a run only overflows or means nothing.
const RANGES: &[(&str, f64, f64)] = &[
    ("tank.mass", 0.0, 1e6),
    ("spring.stiffness[1]", 0.0, 1e10),
    ("spring.stiffness[2]", 0.0, 1e10),
    ("spring.damping[1]", 0.0, 1e9),
    ("spring.damping[2]", 0.0, 1e9),
    ("forcing.amplitude", -1e8, 1e8),
    ("forcing.frequency", 0.0, 1e3),
    ("tank.x0", -1e4, 1e4),
    ("tank.y0", -1e4, 1e4),
    ("tank.z0", -1e4, 1e4),
    ("tank.vx0", -1e3, 1e3),
    ("tank.vy0", -1e3, 1e3),
    ("solver.step", 0.0, 1.0),
    ("solver.rho_inf", 0.0, 1.0),
    ("maneuver.speed", 0.0, 100.0),
    ("maneuver.start", 0.0, 1e4),
    ("lane_change.offset", -100.0, 100.0),
    ("lane_change.duration", 0.0, 1e3),
    ("braking.speed", 0.0, 100.0),
    ("braking.duration", 0.0, 1e3),
    ("curve.radius", -1e5, 1e5),
    ("curve.speed", 0.0, 100.0),
    ("curve.spiral", 0.0, 1e4),
    ("tilt.rate", 0.0, 1.0),
    ("ramp_steer.duration", 0.0, 1e3),
    ("double_lane_change.width", 0.0, 10.0),
    ("payload.mass", 0.0, 1e5),
    ("payload.inertia[1]", 0.0, 1e7),
    ("payload.inertia[2]", 0.0, 1e7),
    ("payload.inertia[3]", 0.0, 1e7),
    ("payload.offset[1]", -10.0, 10.0),
    ("payload.offset[2]", -10.0, 10.0),
    ("payload.offset[3]", -10.0, 10.0),
    ("tank.position[1]", -20.0, 20.0),
    ("tank.position[2]", -20.0, 20.0),
    ("tank.position[3]", -20.0, 20.0),
];

/// The variables with the bounds of [`RANGES`].
fn bounded(vars: Vec<Var>) -> Vec<Var> {
    vars.into_iter()
        .map(|v| match RANGES.iter().find(|r| r.0 == v.name) {
            Some(&(_, lo, hi)) => v.range(Some(lo), Some(hi)),
            None => v,
        })
        .collect()
}

/// The six wrench inputs, on which the accelerations depend directly.
const WRENCH_INPUTS: [&str; 6] =
    ["wrench.f[1]", "wrench.f[2]", "wrench.f[3]", "wrench.t[1]", "wrench.t[2]", "wrench.t[3]"];

/// The wrench inputs and the impulsive-mass port's, on all of which the accelerations
/// depend directly.
fn load_inputs() -> Vec<&'static str> {
    let rest = [
        "impulse.f[1]",
        "impulse.f[2]",
        "impulse.f[3]",
        "impulse.t[1]",
        "impulse.t[2]",
        "impulse.t[3]",
    ];
    let mass = (0..impulse::MASS_ENTRIES).map(|k| leak(impulse::mass_name(k)));
    WRENCH_INPUTS.into_iter().chain(rest).chain(mass).collect()
}

/// The optional impulsive-mass port ([`dynamics::impulse`]): W₀ and the liquid's
/// impulsive mass M, which the truck carries on its tank body (zero: not connected).
fn impulse_inputs() -> Vec<Var> {
    let mut v = input_vector(
        "impulse.f",
        "Force of the liquid on the tank at zero tank acceleration, W0 (impulsive-mass port; add to wrench.f, do not connect both)",
        "N",
    );
    v.extend(input_vector(
        "impulse.t",
        "Torque of the liquid about the tank origin at zero tank acceleration, W0 (impulsive-mass port)",
        "N.m",
    ));
    v.extend((0..impulse::MASS_ENTRIES).map(|k| {
        let what = format!("{}: carried on the tank body (truck)", impulse::mass_description(k));
        Var::input(leak(impulse::mass_name(k)), leak(what), impulse::mass_unit(k), 0.0)
    }));
    v
}

/// Parameters of the truck and its maneuver (defaults: the thesis's, see
/// [`Maneuver`] and [`TruckParams`]).
fn truck_parameters() -> Vec<Var> {
    let p = TruckParams::default();
    let (lane, braking, curve) = (Maneuver::lane_change(), Maneuver::braking(), Maneuver::curve());
    let Road::LaneChange { offset, length, .. } = lane.road else { unreachable!() };
    let Speed::Braking { to, duration, start, .. } = braking.speed else { unreachable!() };
    let Road::Curve { radius, spiral, .. } = curve.road else { unreachable!() };
    let v0 = lane.speed.initial();
    let mut v = vec![
        Var::enumeration("maneuver", "What drives the truck (the front axle centre follows the road at the speed profile, the steering the road's curvature)", "Maneuver", MANEUVER_LANE_CHANGE),
        Var::parameter("maneuver.speed", "Initial speed of the truck for the straight, braking and lane-change maneuvers (thesis Table 2.3: 55 mph)", "m/s", v0),
        Var::parameter("maneuver.start", "Time after the first step at which the lane change, the braking or the curve begins (straight driving before)", "s", start),
        Var::parameter("lane_change.offset", "Lateral offset of the lane change, positive to the left (thesis: 3.7 m)", "m", offset),
        Var::parameter("lane_change.duration", "Duration of the lane change at the initial speed (thesis: 4 s)", "s", length / v0),
        Var::parameter("braking.speed", "Speed at the end of the braking (thesis: 20 mph = 8.9408 m/s)", "m/s", to),
        Var::parameter("braking.duration", "Duration of the braking; the deceleration is (V0 - V1) pi/(2T) sin(pi t/T)", "s", duration),
        Var::parameter("curve.radius", "Radius of the curve, positive for a left-hand curve, negative for a right-hand one (thesis: 150 ft = 45.72 m)", "m", radius),
        Var::parameter("curve.speed", "Speed of the truck through the curve (thesis Table 2.3: 25 mph)", "m/s", curve.speed.initial()),
        Var::parameter("curve.spiral", "Length of the clothoid that leads into the curve", "m", spiral),
        Var::parameter("tilt.rate", "Tilt rate of the tilt table (maneuver = tilt_table): the left side rises from maneuver.start until every left wheel has lifted off", "rad/s", TILT_RATE),
        Var::parameter("ramp_steer.duration", "Time the lateral acceleration V^2 kappa of the ramp steer (maneuver = ramp_steer, a left turn at maneuver.speed) takes to rise from 0 to 1 g", "s", RAMP_STEER_DURATION),
        Var::parameter("double_lane_change.width", "Vehicle width that sets the cone lanes of the ISO 3888-1 double lane change (maneuver = double_lane_change, at maneuver.speed)", "m", DLC_WIDTH),
        Var::parameter("payload.mass", "Rigid payload welded to the tank at its origin (thesis Table 2.1, rigid fluid: 5464 kg); 0 when a liquid FMU is coupled", "kg", p.fluid.mass),
    ];
    for (i, axis) in ["x", "y", "z"].into_iter().enumerate() {
        v.push(
            Var::parameter(
                leak(format!("payload.inertia[{}]", i + 1)),
                leak(format!("Principal moment of inertia of the payload about its centre of mass, {axis} axis (Table 2.1 rigid fluid: 1204, 11877, 12555 kg.m2)")),
                "kg.m2",
                p.fluid.inertia[i],
            )
            ,
        );
    }
    for (i, axis) in ["x", "y", "z"].into_iter().enumerate() {
        v.push(Var::parameter(
            leak(format!("payload.offset[{}]", i + 1)),
            leak(format!("Centre of mass of the payload from the tank origin, tank frame, {axis} (default: the half-full truck tank's liquid centroid, 4R/(3 pi) = 0.352 m below the axis)")),
            "m",
            p.fluid.pos[i] - p.tank.pos[i],
        ));
    }
    for (i, axis) in ["x (forward)", "y (left)", "z (up)"].into_iter().enumerate() {
        v.push(Var::parameter(
            leak(format!("tank.position[{}]", i + 1)),
            leak(format!("Tank origin in the truck's reference pose, {axis}: from the ground below the front axle centre (truck)")),
            "m",
            p.tank.pos[i],
        ));
    }
    v
}

/// Outputs of the truck (zero for the spring tank).
fn truck_outputs() -> Vec<Var> {
    let mut v = Vec::new();
    let kinds = [
        ("tire.normal", "Normal force F_z of the ground on tire", "N"),
        ("tire.lateral", "Lateral force F_y of the ground on tire", "N"),
        ("tire.longitudinal", "Longitudinal force F_x of the ground on tire", "N"),
    ];
    for (prefix, what, unit) in kinds {
        for k in 1..=TIRE_COUNT {
            v.push(Var::output(
                leak(format!("{prefix}[{k}]")),
                leak(format!("{what} {k} (contact frame: x along the wheel's heading, y to its left; tire numbers in the documentation)")),
                unit,
                Depends::Nothing,
            ));
        }
    }
    v.extend([
        Var::output(
            "vehicle.speed",
            "Forward speed of the sprung mass (velocity along its x axis)",
            "m/s",
            Depends::Nothing,
        ),
        Var::output(
            "path.error",
            "Horizontal distance of the driven front axle centre from its target on the road",
            "m",
            Depends::Nothing,
        ),
        Var::output(
            "steering.angle[1]",
            "Steering angle of the left front wheel relative to the axle, left turns positive",
            "rad",
            Depends::Nothing,
        ),
        Var::output(
            "steering.angle[2]",
            "Steering angle of the right front wheel relative to the axle, left turns positive",
            "rad",
            Depends::Nothing,
        ),
        Var::output("rollover.ltr", "Load transfer ratio |sum F_z left - sum F_z right| / sum F_z of the tire normal forces (1: one side lifted off)", "", Depends::Nothing),
        Var::output("rollover.lateral", "Lateral acceleration of the truck in g: tan of the tilt angle on the tilt table, else the sprung mass's horizontal acceleration to the left of its heading", "", Depends::Nothing),
        Var::output("rollover.wheels_lifted", "Number of tires with no normal force", "", Depends::Nothing),
        Var::output("rollover.lift_off", "1 once every wheel of one side has lifted off (the run then stops), else 0", "", Depends::Nothing),
        Var::output("rollover.time", "Time of the lift-off (0 before)", "s", Depends::Nothing),
        Var::output("rollover.threshold", "rollover.lateral at the lift-off, in g: the static roll threshold on the tilt table, the steady-state one in the ramp steer (0 before)", "", Depends::Nothing),
        Var::output("platform.angle", "Tilt angle of the tilt table, left side up (0 for the other maneuvers)", "rad", Depends::Nothing),
    ]);
    v
}

/// The model description data of vehicle.fmu.
pub fn info() -> &'static ModelInfo {
    static INFO: OnceLock<ModelInfo> = OnceLock::new();
    INFO.get_or_init(|| {
        ModelInfo::new(ModelInfo {
            model_name: "tankslosh.vehicle",
            model_identifier: "vehicle",
            description: "Vehicle carrying a liquid tank: takes the wrench of the liquid on the tank, returns the tank's motion",
            version: env!("CARGO_PKG_VERSION"),
            enumerations: vec![
                EnumerationType::new(
                    "Vehicle",
                    "Vehicle model",
                    &[
                        (
                            "spring_tank",
                            VEHICLE_SPRING_TANK,
                            "Rigid tank translating in x and y on springs and dampers to ground, forced laterally (added-mass test)",
                        ),
                        (
                            "truck",
                            VEHICLE_TRUCK,
                            "The thesis's medium-duty tanker truck: 18 rigid bodies, Ackermann steering, brush tires, driven along a maneuver",
                        ),
                    ],
                ),
                EnumerationType::new(
                    "Maneuver",
                    "What drives the truck",
                    &[
                        ("straight", MANEUVER_STRAIGHT, "Straight road at constant speed"),
                        ("braking", MANEUVER_BRAKING, "Straight road, braking from maneuver.speed to braking.speed"),
                        ("lane_change", MANEUVER_LANE_CHANGE, "Lane change by lane_change.offset in lane_change.duration"),
                        ("curve", MANEUVER_CURVE, "Constant-radius curve entered through a clothoid"),
                        ("tilt_table", MANEUVER_TILT_TABLE, "Parked on a platform tilted at tilt.rate, left side up, until the left wheels lift off: the static roll threshold"),
                        ("ramp_steer", MANEUVER_RAMP_STEER, "Left turn at maneuver.speed, the lateral acceleration rising to 1 g in ramp_steer.duration, until the inner wheels lift off: the steady-state roll threshold"),
                        ("double_lane_change", MANEUVER_DOUBLE_LANE_CHANGE, "ISO 3888-1 double lane change at maneuver.speed: 15 m entry, 30 m change, 25 m side lane 3.5 m to the left, 25 m back, 15 m exit; stops if one side's wheels lift off"),
                    ],
                ),
            ],
            default_experiment: DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(10.0),
                tolerance: None,
                step_size: Some(0.01),
            },
            capabilities: Capabilities {
                variable_step_size: true,
                interpolate_inputs: true,
                max_output_derivative_order: 2,
                get_set_state: true,
                serialize_state: true,
                directional_derivatives: true,
            },
            variables: VariableTable::new(bounded(variables()))
                .expect("the vehicle variable table is consistent"),
            guid: String::new(),
        })
    })
}

#[cfg(test)]
mod tests {
    /// Every Real parameter states what the model represents.
    #[test]
    fn every_real_parameter_is_bounded() {
        assert_eq!(super::info().variables.unbounded_real_parameters(), Vec::<&str>::new());
    }
}
