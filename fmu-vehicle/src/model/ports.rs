//! Value references of the variables the models read and write, resolved once from
//! the variable table by name.

use std::sync::OnceLock;

use dynamics::port::{TankPort, WrenchPort};
use fmi2::slave::ModelError;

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
}

pub(super) fn vector<const N: usize>(prefix: &str) -> [u32; N] {
    let t = &variables::info().variables;
    std::array::from_fn(|i| t.real_vr(&format!("{prefix}[{}]", i + 1)))
}

pub(super) fn ports() -> &'static Ports {
    static PORTS: OnceLock<Ports> = OnceLock::new();
    PORTS.get_or_init(|| {
        let t = &variables::info().variables;
        Ports {
            vehicle: t.integer_vr("vehicle"),
            mass: t.real_vr("tank.mass"),
            stiffness: vector("spring.stiffness"),
            damping: vector("spring.damping"),
            amplitude: t.real_vr("forcing.amplitude"),
            frequency: t.real_vr("forcing.frequency"),
            x0: t.real_vr("tank.x0"),
            y0: t.real_vr("tank.y0"),
            z0: t.real_vr("tank.z0"),
            vx0: t.real_vr("tank.vx0"),
            vy0: t.real_vr("tank.vy0"),
            step: t.real_vr("solver.step"),
            rho_inf: t.real_vr("solver.rho_inf"),
            tank: TankPort::resolve("tank", |name| t.find_real(name))
                .unwrap_or_else(|e| panic!("{e}")),
            wrench: WrenchPort::resolve("wrench", |name| t.find_real(name))
                .unwrap_or_else(|e| panic!("{e}")),
            spring: vector("spring.force"),
            energy: t.real_vr("vehicle.energy"),
            maneuver: t.integer_vr("maneuver"),
            speed: t.real_vr("maneuver.speed"),
            start: t.real_vr("maneuver.start"),
            lane_offset: t.real_vr("lane_change.offset"),
            lane_duration: t.real_vr("lane_change.duration"),
            braking_speed: t.real_vr("braking.speed"),
            braking_duration: t.real_vr("braking.duration"),
            curve_radius: t.real_vr("curve.radius"),
            curve_spiral: t.real_vr("curve.spiral"),
            curve_speed: t.real_vr("curve.speed"),
            payload_mass: t.real_vr("payload.mass"),
            payload_inertia: vector("payload.inertia"),
            payload_offset: vector("payload.offset"),
            tank_position: vector("tank.position"),
            tire_normal: vector("tire.normal"),
            tire_lateral: vector("tire.lateral"),
            tire_longitudinal: vector("tire.longitudinal"),
            vehicle_speed: t.real_vr("vehicle.speed"),
            path_error: t.real_vr("path.error"),
            steering: vector("steering.angle"),
        }
    })
}

/// A parameter or input the model cannot take.
pub(super) fn invalid(e: impl std::fmt::Display) -> ModelError {
    ModelError::Invalid(e.to_string())
}
