//! Value references of the variables the model reads and writes, resolved once from
//! the variable table by name; [`check_ports`] fails the FMU's build on a name the
//! table lacks.

use std::sync::OnceLock;

use dynamics::port::{TankPort, WrenchPort};
use fmi2::slave::{ModelError, VariableTable};

use crate::variables::{self, MAX_CARS, WHEELS, WHEELSETS, WHEEL_OUTPUTS};

/// One wheel's outputs, in the order of [`WHEEL_OUTPUTS`].
pub type WheelVrs = [u32; WHEEL_OUTPUTS.len()];

/// One wheelset's outputs.
pub struct WheelsetVrs {
    pub lateral: u32,
    pub yaw: u32,
    pub wheels: [WheelVrs; WHEELS],
}

/// One car's port and outputs.
pub struct CarVrs {
    pub tank: TankPort,
    pub wrench: WrenchPort,
    pub station: u32,
    pub speed: u32,
    pub lateral: u32,
    pub brake_force: u32,
    pub track_bank: u32,
    pub track_q: [u32; 4],
    pub wheelsets: Vec<WheelsetVrs>,
}

/// Value references of the variables the model reads and writes.
pub struct Ports {
    pub cars: u32,
    pub payload: u32,
    pub maneuver: u32,
    pub speed: u32,
    pub traction_acceleration: u32,
    pub traction_speed: u32,
    pub start: u32,
    pub track: u32,
    pub track_length: u32,
    pub track_file: u32,
    pub wheel_profile: u32,
    pub rail_profile: u32,
    pub friction: u32,
    pub brake_system: u32,
    pub brake_lead_only: u32,
    pub brake_propagation_speed: u32,
    pub brake_build_up: u32,
    pub brake_ecp_skew: u32,
    pub brake_ratio: u32,
    pub brake_release_speed: u32,
    pub brake_start: u32,
    pub coupler_stiffness: u32,
    pub coupler_damping: u32,
    pub step: u32,
    pub rho_inf: u32,
    pub reuse_jacobian: u32,
    pub car: Vec<CarVrs>,
    pub coupler_force: u32,
    pub traction_force: u32,
}

fn car(t: &VariableTable, k: usize) -> Result<CarVrs, String> {
    let real = |name: &str| t.find_real(name);
    let c = format!("car[{k}]");
    let mut wheelsets = Vec::new();
    for j in 1..=WHEELSETS {
        let ws = format!("{c}.wheelset[{j}]");
        let mut wheels = [[0; WHEEL_OUTPUTS.len()]; WHEELS];
        for (i, wheel) in wheels.iter_mut().enumerate() {
            for (vr, (name, _, _)) in wheel.iter_mut().zip(WHEEL_OUTPUTS) {
                *vr = real(&format!("{ws}.wheel[{}].{name}", i + 1))?;
            }
        }
        wheelsets.push(WheelsetVrs {
            lateral: real(&format!("{ws}.lateral"))?,
            yaw: real(&format!("{ws}.yaw"))?,
            wheels,
        });
    }
    Ok(CarVrs {
        tank: TankPort::resolve(&format!("{c}.tank"), real)?,
        wrench: WrenchPort::resolve(&format!("{c}.wrench"), real)?,
        station: real(&format!("{c}.station"))?,
        speed: real(&format!("{c}.speed"))?,
        lateral: real(&format!("{c}.lateral"))?,
        brake_force: real(&format!("{c}.brake.force"))?,
        track_bank: real(&format!("{c}.track.bank"))?,
        track_q: [
            real(&format!("{c}.track.q[1]"))?,
            real(&format!("{c}.track.q[2]"))?,
            real(&format!("{c}.track.q[3]"))?,
            real(&format!("{c}.track.q[4]"))?,
        ],
        wheelsets,
    })
}

impl Ports {
    /// Every handle from the variable table, or the first name the table lacks.
    fn resolve(t: &VariableTable) -> Result<Ports, String> {
        let real = |name: &str| t.find_real(name);
        let integer = |name: &str| t.find_integer(name);
        Ok(Ports {
            cars: integer("cars")?,
            payload: integer("payload")?,
            maneuver: integer("maneuver")?,
            speed: real("maneuver.speed")?,
            traction_acceleration: real("traction.acceleration")?,
            traction_speed: real("traction.speed")?,
            start: real("start")?,
            track: integer("track")?,
            track_length: real("track.length")?,
            track_file: t.find_string("track.file")?,
            wheel_profile: t.find_string("wheel.profile")?,
            rail_profile: t.find_string("rail.profile")?,
            friction: real("contact.friction")?,
            brake_system: integer("brake.system")?,
            brake_lead_only: t.find_boolean("brake.lead_only")?,
            brake_propagation_speed: real("brake.propagation_speed")?,
            brake_build_up: real("brake.build_up")?,
            brake_ecp_skew: real("brake.ecp_skew")?,
            brake_ratio: real("brake.ratio")?,
            brake_release_speed: real("brake.release_speed")?,
            brake_start: real("brake.start")?,
            coupler_stiffness: real("coupler.stiffness")?,
            coupler_damping: real("coupler.damping")?,
            step: real("solver.step")?,
            rho_inf: real("solver.rho_inf")?,
            reuse_jacobian: t.find_boolean("solver.reuse_jacobian")?,
            car: (1..=MAX_CARS).map(|k| car(t, k)).collect::<Result<_, _>>()?,
            coupler_force: real("coupler.force")?,
            traction_force: real("traction.force")?,
        })
    }
}

/// Checks that every handle the model uses is in the variable table: the packaging
/// tool runs it, so that a misspelt name fails the FMU's build.
pub fn check_ports() -> Result<(), String> {
    Ports::resolve(&variables::info().variables).map(|_| ())
}

pub fn ports() -> &'static Ports {
    static PORTS: OnceLock<Ports> = OnceLock::new();
    // Checked when the FMU was packaged (check_ports) and by the tests.
    PORTS.get_or_init(|| Ports::resolve(&variables::info().variables).expect("checked at build"))
}

/// A parameter or input the model cannot take.
pub fn invalid(e: impl std::fmt::Display) -> ModelError {
    ModelError::Invalid(e.to_string())
}
