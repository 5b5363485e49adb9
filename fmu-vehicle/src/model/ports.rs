//! Value references of the variables the models read and write, resolved once from
//! the variable table by name; [`check_ports`] fails the FMU's build on a name the
//! table lacks.

use std::sync::OnceLock;

use dynamics::impulse::ImpulsePort;
use dynamics::port::{TankPort, WrenchPort};
use fmi2::slave::{ModelError, VariableTable};

use crate::variables::{self, TIRE_COUNT};

/// Value references of the variables the model reads and writes.
pub(super) struct Ports {
    pub(super) vehicle: u32,
    pub(super) mass: u32,
    pub(super) stiffness: [u32; 2],
    pub(super) damping: [u32; 2],
    pub(super) amplitude: u32,
    pub(super) frequency: u32,
    pub(super) x0: u32,
    pub(super) y0: u32,
    pub(super) z0: u32,
    pub(super) vx0: u32,
    pub(super) vy0: u32,
    pub(super) step: u32,
    pub(super) rho_inf: u32,
    /// The tank port's motion (outputs) and wrench (inputs), DESIGN.md's contract.
    pub(super) tank: TankPort,
    pub(super) wrench: WrenchPort,
    /// The optional impulsive-mass port (`impulse.*`, [`dynamics::impulse`]).
    pub(super) impulse: ImpulsePort,
    pub(super) spring: [u32; 2],
    pub(super) energy: u32,
    // The truck.
    pub(super) maneuver: u32,
    pub(super) speed: u32,
    pub(super) start: u32,
    pub(super) lane_offset: u32,
    pub(super) lane_duration: u32,
    pub(super) braking_speed: u32,
    pub(super) braking_duration: u32,
    pub(super) curve_radius: u32,
    pub(super) curve_spiral: u32,
    pub(super) curve_speed: u32,
    pub(super) payload_mass: u32,
    pub(super) payload_inertia: [u32; 3],
    pub(super) payload_offset: [u32; 3],
    pub(super) tank_position: [u32; 3],
    pub(super) tire_normal: [u32; TIRE_COUNT],
    pub(super) tire_lateral: [u32; TIRE_COUNT],
    pub(super) tire_longitudinal: [u32; TIRE_COUNT],
    pub(super) vehicle_speed: u32,
    pub(super) path_error: u32,
    pub(super) steering: [u32; 2],
    pub(super) tilt_rate: u32,
    pub(super) ramp_duration: u32,
    pub(super) dlc_width: u32,
    pub(super) ltr: u32,
    pub(super) lateral: u32,
    pub(super) wheels_lifted: u32,
    pub(super) lift_off: u32,
    pub(super) lift_off_time: u32,
    pub(super) threshold: u32,
    pub(super) platform_angle: u32,
}

impl Ports {
    /// Every handle from the variable table, or the first name the table lacks.
    fn resolve(t: &VariableTable) -> Result<Ports, String> {
        let real = |name: &str| t.find_real(name);
        Ok(Ports {
            vehicle: t.find_integer("vehicle")?,
            mass: real("tank.mass")?,
            stiffness: t.find_real_vector("spring.stiffness")?,
            damping: t.find_real_vector("spring.damping")?,
            amplitude: real("forcing.amplitude")?,
            frequency: real("forcing.frequency")?,
            x0: real("tank.x0")?,
            y0: real("tank.y0")?,
            z0: real("tank.z0")?,
            vx0: real("tank.vx0")?,
            vy0: real("tank.vy0")?,
            step: real("solver.step")?,
            rho_inf: real("solver.rho_inf")?,
            tank: TankPort::resolve("tank", real)?,
            wrench: WrenchPort::resolve("wrench", real)?,
            impulse: ImpulsePort::resolve(real)?,
            spring: t.find_real_vector("spring.force")?,
            energy: real("vehicle.energy")?,
            maneuver: t.find_integer("maneuver")?,
            speed: real("maneuver.speed")?,
            start: real("maneuver.start")?,
            lane_offset: real("lane_change.offset")?,
            lane_duration: real("lane_change.duration")?,
            braking_speed: real("braking.speed")?,
            braking_duration: real("braking.duration")?,
            curve_radius: real("curve.radius")?,
            curve_spiral: real("curve.spiral")?,
            curve_speed: real("curve.speed")?,
            payload_mass: real("payload.mass")?,
            payload_inertia: t.find_real_vector("payload.inertia")?,
            payload_offset: t.find_real_vector("payload.offset")?,
            tank_position: t.find_real_vector("tank.position")?,
            tire_normal: t.find_real_vector("tire.normal")?,
            tire_lateral: t.find_real_vector("tire.lateral")?,
            tire_longitudinal: t.find_real_vector("tire.longitudinal")?,
            vehicle_speed: real("vehicle.speed")?,
            path_error: real("path.error")?,
            steering: t.find_real_vector("steering.angle")?,
            tilt_rate: real("tilt.rate")?,
            ramp_duration: real("ramp_steer.duration")?,
            dlc_width: real("double_lane_change.width")?,
            ltr: real("rollover.ltr")?,
            lateral: real("rollover.lateral")?,
            wheels_lifted: real("rollover.wheels_lifted")?,
            lift_off: real("rollover.lift_off")?,
            lift_off_time: real("rollover.time")?,
            threshold: real("rollover.threshold")?,
            platform_angle: real("platform.angle")?,
        })
    }
}

/// Checks that every handle the models use is in the variable table: the packaging
/// tool runs it, so that a misspelt name fails the FMU's build.
pub fn check_ports() -> Result<(), String> {
    Ports::resolve(&variables::info().variables).map(|_| ())
}

pub(super) fn ports() -> &'static Ports {
    static PORTS: OnceLock<Ports> = OnceLock::new();
    // Checked when the FMU was packaged (check_ports) and by the tests.
    PORTS.get_or_init(|| Ports::resolve(&variables::info().variables).expect("checked at build"))
}

/// A parameter or input the model cannot take.
pub(super) fn invalid(e: impl std::fmt::Display) -> ModelError {
    ModelError::Invalid(e.to_string())
}
