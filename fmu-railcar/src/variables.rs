//! The variable table of railcar.fmu: the one source of its modelDescription.xml, its
//! value-reference dispatch ([`crate::ports`]) and its documentation page. Each car's
//! tank speaks DESIGN.md's port contract under its own prefix (`car[1].tank.*` out,
//! `car[1].wrench.*` in), so a scene pairs car 1 with one fluid.fmu and car 2 with
//! another. FMI 2.0 cannot change the variable set: with `cars = 1` car 2's variables
//! are there and inert.

use std::sync::OnceLock;

use fmi2::description::{Causality, DefaultExperiment, EnumerationType, Variability};
use fmi2::slave::{leak, Capabilities, Depends, ModelInfo, Var, VarType, VariableTable};
use vehicle::rail::brake::{BrakeParams, KMH};
use vehicle::rail::wheelset::ContactParams;
use vehicle::rail::CouplerParams;

/// The most cars a train of this FMU has (the thesis's two-car braking).
pub const MAX_CARS: usize = 2;
/// Wheelsets per car, wheels per wheelset (left, right).
pub const WHEELSETS: usize = 4;
pub const WHEELS: usize = 2;

/// Enumeration `RailManeuver` ([`vehicle::rail::maneuver::Maneuver`]).
pub const MANEUVER_CONSTANT_SPEED: i32 = 1;
pub const MANEUVER_TRACTION: i32 = 2;
pub const MANEUVER_BRAKING: i32 = 3;

/// Enumeration `BrakeSystem`.
pub const BRAKE_CONVENTIONAL: i32 = 1;
pub const BRAKE_ECP: i32 = 2;

/// Enumeration `Track`.
pub const TRACK_TABLE_3_1: i32 = 1;
pub const TRACK_TANGENT: i32 = 2;
pub const TRACK_FILE: i32 = 3;

/// Enumeration `Payload`.
pub const PAYLOAD_LIQUID: i32 = 1;
pub const PAYLOAD_RIGID_WATER: i32 = 2;

/// Internal step [s]. 2 ms (docs/railcar.md, "Speed"): quasi-static curving equals the
/// 1 ms run to 0.01 %, at 0.49 s of wall time per simulated second instead of 0.81;
/// flange-strike peaks differ with the step (they are sampled transients).
pub const SOLVER_STEP: f64 = 2e-3;
/// ρ∞ of generalized-alpha: 0.8, the project's default (fmu-vehicle).
pub const SOLVER_RHO_INF: f64 = 0.8;
/// Newton matrix kept across the sub-steps of a communication step (a fresh one at
/// each step's start, docs/railcar.md "Speed"): the rigid curving scene cut to 10 s
/// took 9.2 s of CPU instead of 15.8 s, its outputs within 3.9e-4 of their largest
/// values (one sample at a flange strike's onset; the median difference 0.004 N).
pub const SOLVER_REUSE_JACOBIAN: bool = true;

/// Station of the lead car's centre at the start [m]: 15 m, on the first tangent of
/// Table 3.1 with the whole car on it (railcar.md K4).
const START: f64 = 15.0;

/// The wheel outputs: name under `car[k].wheelset[j].wheel[i].`, what, unit.
pub const WHEEL_OUTPUTS: [(&str, &str, &str); 9] = [
    ("tread.normal", "Normal force of the tread contact patch", "N"),
    (
        "tread.lateral",
        "Lateral force of the tread patch on the rail (track plane, outwards positive)",
        "N",
    ),
    (
        "flange.normal",
        "Normal force of the flange contact patch (0 while the flange does not touch)",
        "N",
    ),
    (
        "flange.lateral",
        "Lateral force of the flange patch on the rail (track plane, outwards positive)",
        "N",
    ),
    (
        "vertical",
        "Vertical force Q of the wheel on the rail (normal to the track plane, downwards)",
        "N",
    ),
    ("lateral", "Lateral force L of the wheel on the rail (track plane, outwards)", "N"),
    ("l_over_v", "Derailment quotient L/Q", ""),
    ("unloading", "Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0", ""),
    ("lift", "Lift of the tape line above the rail (5 mm ends the step: derailment)", "m"),
];

/// The wrench inputs of every car, on which the accelerations depend directly.
fn wrench_inputs() -> Vec<&'static str> {
    let mut names = Vec::new();
    for k in 1..=MAX_CARS {
        for (part, n) in [("f", 3), ("t", 3)] {
            for i in 1..=n {
                names.push(leak(format!("car[{k}].wrench.{part}[{i}]")));
            }
        }
    }
    names
}

fn bounded(
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    start: f64,
    lo: f64,
    hi: f64,
) -> Var {
    Var::parameter(name, description, unit, start).range(Some(lo), Some(hi))
}

fn boolean(name: &'static str, description: &'static str, start: bool) -> Var {
    Var {
        name,
        description,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        ty: VarType::Boolean { start },
        depends: Depends::Nothing,
    }
}

fn parameters() -> Vec<Var> {
    let b = BrakeParams::default();
    let c = CouplerParams::default();
    let contact = ContactParams::default();
    vec![
        Var {
            name: "cars",
            description: "Number of cars: 1 (car 2's ports present and inert) or 2 (coupled behind car 1)",
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            ty: VarType::Integer { start: 1, min: Some(1), max: Some(MAX_CARS as i32) },
            depends: Depends::Nothing,
        },
        Var::enumeration("payload", "What the tanks carry: liquid = a liquid FMU at the wrench ports (its weight, the initial -wrench.f[3], sets the static loads); rigid_water = the half-full tank of water welded in (the car alone)", "Payload", PAYLOAD_LIQUID),
        Var::enumeration("maneuver", "How the train moves forward (thesis Sec. 3.6)", "RailManeuver", MANEUVER_CONSTANT_SPEED),
        bounded("maneuver.speed", "Speed along the track: constant_speed's, braking's initial speed (thesis: 40, 60, 90 km/h curving; braking from 40 km/h)", "m/s", 60.0 * KMH, 0.0, 100.0),
        bounded("traction.acceleration", "traction: acceleration from rest (thesis: 0.3 m/s2)", "m/s2", 0.3, 0.0, 10.0),
        bounded("traction.speed", "traction: the speed held once reached (thesis: 20 km/h)", "m/s", 20.0 * KMH, 0.0, 100.0),
        bounded("start", "Station of the lead car's centre at the start (Table 3.1: 15 m, on the first tangent)", "m", START, 0.0, 1e5),
        Var::enumeration("track", "The track: table_3_1 (the thesis's, built in), tangent (level and straight, track.length long) or file (track.file)", "Track", TRACK_TABLE_3_1),
        bounded("track.length", "tangent: length of the track", "m", 1000.0, 1.0, 1e5),
        Var::string_parameter("track.file", "file: a track in the layout of Table 3.1 (scenes/tracks/thesis_table_3_1.txt documents it); relative paths from the current directory", ""),
        Var::string_parameter("wheel.profile", "Wheel profile file, two columns y z in mm ('#' comments); empty: the built-in 1:20 freight wheel (scenes/profiles/freight_wheel_1in20.txt)", ""),
        Var::string_parameter("rail.profile", "Rail profile file, as wheel.profile; empty: the built-in UIC 60 (scenes/profiles/uic60.txt), laid at the track file's cant", ""),
        bounded("contact.friction", "Coefficient of friction of wheel on rail (dry rail: 0.3)", "", contact.friction, 0.0, 2.0),
        Var::enumeration("brake.system", "braking: conventional (the lead car, or every car after the brake pipe's delay) or ECP (every car at once)", "BrakeSystem", BRAKE_CONVENTIONAL),
        boolean("brake.lead_only", "conventional: only the lead car brakes (the thesis's model); false: every car, car i after i L / brake.propagation_speed", b.lead_only),
        bounded("brake.propagation_speed", "conventional without lead_only: the brake signal's speed along the train (0: no delay; 244 m/s = 800 ft/s, ALTRIOS)", "m/s", 0.0, 0.0, 1e4),
        bounded("brake.build_up", "Brake cylinder build-up time, linear", "s", b.build_up, 0.0, 60.0),
        bounded("brake.ecp_skew", "ECP: car i applies i times this later (an asymmetry for studies)", "s", b.ecp_skew, 0.0, 60.0),
        bounded("brake.ratio", "A_b: brake force per gross weight and speed factor (0.090178: 40 -> 5 km/h in 40 s, two cars, lead car only, as the thesis's)", "", b.ratio, 0.0, 1.0),
        bounded("brake.release_speed", "Speed below which the brakes release (5 km/h)", "m/s", b.release_speed, 0.0, 100.0),
        bounded("brake.start", "Time after the first step at which the brakes apply", "s", b.start, 0.0, 1e4),
        bounded("coupler.stiffness", "Coupler stiffness (thesis: 300 MN/m)", "N/m", c.stiffness, 0.0, 1e11),
        bounded("coupler.damping", "Coupler damping (thesis: 200 kN.s/m)", "N.s/m", c.damping, 0.0, 1e9),
        bounded("solver.step", "Internal step of the implicit generalized-alpha integrator (at most; communication steps are met exactly)", "s", SOLVER_STEP, 1e-5, 0.1),
        bounded("solver.rho_inf", "Spectral radius at infinity of generalized-alpha", "", SOLVER_RHO_INF, 0.0, 1.0),
        boolean("solver.reuse_jacobian", "Keep the Newton matrix from sub-step to sub-step within a communication step (each step starts from a fresh one, so restored states replay bit for bit); false: a fresh matrix every sub-step", SOLVER_REUSE_JACOBIAN),
    ]
}

/// DESIGN.md's port of car `k` (1-based): the tank's motion out, the wrench in.
fn car_ports(k: usize, wrench: &[&'static str]) -> Vec<Var> {
    let tank = |name: &str| format!("car[{k}].tank.{name}");
    let depends = || Depends::On(wrench.to_vec());
    let out = |name: &str, what: &str, unit: &'static str, feed: bool| {
        Var::vector(&tank(name), &format!("Car {k}: {what} (world frame)"), |n, d, _| {
            Var::output(n, d, unit, if feed { depends() } else { Depends::Nothing })
        })
    };
    let mut v = Vec::new();
    for (part, what, unit) in [
        ("f", "Force of the liquid on the tank", "N"),
        ("t", "Torque of the liquid on the tank about its origin", "N.m"),
    ] {
        v.extend(Var::vector(
            &format!("car[{k}].wrench.{part}"),
            &format!("Car {k}: {what} (world frame; ignored for a car the train lacks)"),
            |n, d, _| Var::input(n, d, unit, 0.0),
        ));
    }
    v.extend(out("r", "Position of the tank origin", "m", false));
    v.extend(quaternion(
        &tank("q"),
        &format!("Car {k}: orientation quaternion of the tank frame"),
        "scalar first, tank to world",
    ));
    v.extend(out("v", "Velocity of the tank origin", "m/s", false));
    v.extend(out("w", "Angular velocity of the tank", "rad/s", false));
    v.extend(out("a", "Acceleration of the tank origin", "m/s2", true));
    v.extend(out("dw", "Angular acceleration of the tank", "rad/s2", true));
    v
}

/// The outputs `{name}[1..4]` of an orientation quaternion: "{what}, w ({note})", x, y, z.
fn quaternion(name: &str, what: &str, note: &str) -> Vec<Var> {
    let parts = ["w", "x", "y", "z"].into_iter().enumerate();
    parts
        .map(|(i, part)| {
            let (n, d) = (format!("{name}[{}]", i + 1), format!("{what}, {part} ({note})"));
            Var::output(leak(n), leak(d), "", Depends::Nothing)
        })
        .collect()
}

/// What a rail engineer reads of car `k`.
fn car_outputs(k: usize) -> Vec<Var> {
    let mut v = vec![
        Var::output(leak(format!("car[{k}].station")), leak(format!("Car {k}: station of the car body's centre of mass along the track")), "m", Depends::Nothing),
        Var::output(leak(format!("car[{k}].speed")), leak(format!("Car {k}: speed of the car body along the track")), "m/s", Depends::Nothing),
        Var::output(leak(format!("car[{k}].lateral")), leak(format!("Car {k}: lateral offset of the tank origin from the track centre line, in the track plane, left positive")), "m", Depends::Nothing),
        Var::output(leak(format!("car[{k}].brake.force")), leak(format!("Car {k}: braking force of its four wheelsets")), "N", Depends::Nothing),
        Var::output(leak(format!("car[{k}].track.bank")), leak(format!("Car {k}: bank of the track at the car's station, the roll of the track plane about the track's direction of travel, right-handed: -asin(h/G), negative where the right rail is raised (Table 3.1's left-hand curve)")), "rad", Depends::Nothing),
    ];
    v.extend(quaternion(
        &format!("car[{k}].track.q"),
        &format!("Car {k}: orientation quaternion of the track frame at the car's station"),
        "scalar first, track to world; axes: along the track, left in the banked track plane, normal to it",
    ));
    for j in 1..=WHEELSETS {
        let ws = format!("car[{k}].wheelset[{j}]");
        v.push(Var::output(leak(format!("{ws}.lateral")), leak(format!("Car {k}, wheelset {j} (from the front): lateral displacement from the track centre line, left positive")), "m", Depends::Nothing));
        v.push(Var::output(
            leak(format!("{ws}.yaw")),
            leak(format!("Car {k}, wheelset {j}: yaw relative to the track, nose left positive")),
            "rad",
            Depends::Nothing,
        ));
        for (i, side) in ["left", "right"].into_iter().enumerate() {
            for (name, what, unit) in WHEEL_OUTPUTS {
                v.push(Var::output(
                    leak(format!("{ws}.wheel[{}].{name}", i + 1)),
                    leak(format!("Car {k}, wheelset {j}, {side} wheel: {what}")),
                    unit,
                    Depends::Nothing,
                ));
            }
        }
    }
    v
}

fn variables() -> Vec<Var> {
    let wrench = wrench_inputs();
    let mut v = parameters();
    for k in 1..=MAX_CARS {
        v.extend(car_ports(k, &wrench));
    }
    for k in 1..=MAX_CARS {
        v.extend(car_outputs(k));
    }
    v.push(Var::output(
        "coupler.force",
        "Force of the coupler between car 1 and car 2, tension positive (0 with one car)",
        "N",
        Depends::Nothing,
    ));
    // The constraint's force follows from the accelerations: direct feedthrough.
    v.push(Var::output(
        "traction.force",
        "Driving force of the trajectory constraint on the lead car along the track (0 in braking)",
        "N",
        Depends::On(wrench),
    ));
    v
}

/// The model description data of railcar.fmu.
pub fn info() -> &'static ModelInfo {
    static INFO: OnceLock<ModelInfo> = OnceLock::new();
    INFO.get_or_init(|| {
        ModelInfo::new(ModelInfo {
            model_name: "tankslosh.railcar",
            model_identifier: "railcar",
            description: "The thesis's rail tank car (Ch. 3), one car or a two-car train on the track of Table 3.1: takes each tank's liquid wrench, returns each tank's motion",
            version: env!("CARGO_PKG_VERSION"),
            enumerations: vec![
                EnumerationType::new("Payload", "What the tanks carry", &[
                    ("liquid", PAYLOAD_LIQUID, "A liquid FMU at the wrench ports; its initial weight sets the static loads"),
                    ("rigid_water", PAYLOAD_RIGID_WATER, "The half-full tank of water as a rigid body welded in"),
                ]),
                EnumerationType::new("RailManeuver", "How the train moves forward", &[
                    ("constant_speed", MANEUVER_CONSTANT_SPEED, "The lead car's centre of mass held at maneuver.speed along the track"),
                    ("traction", MANEUVER_TRACTION, "From rest at traction.acceleration to traction.speed, then constant"),
                    ("braking", MANEUVER_BRAKING, "Free running from maneuver.speed, braked from brake.start"),
                ]),
                EnumerationType::new("Track", "The track", &[
                    ("table_3_1", TRACK_TABLE_3_1, "The thesis's Table 3.1: spirals, 3 degree curve, reverse curve; 2800 ft"),
                    ("tangent", TRACK_TANGENT, "Level straight track of track.length"),
                    ("file", TRACK_FILE, "The track of track.file"),
                ]),
                EnumerationType::new("BrakeSystem", "The brake system", &[
                    ("conventional", BRAKE_CONVENTIONAL, "Pneumatic: the lead car, or car i after the signal's delay"),
                    ("ecp", BRAKE_ECP, "Electronically controlled pneumatic: every car at once"),
                ]),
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
                max_output_derivative_order: 0,
                get_set_state: true,
                serialize_state: true,
                directional_derivatives: true,
            },
            variables: VariableTable::new(variables())
                .expect("the railcar variable table is consistent"),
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
