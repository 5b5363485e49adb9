//! The liquid's instantaneous (impulsive) mass for the optional impulsive-mass port
//! ([`dynamics::impulse`]): M = −∂W/∂(a, α), 6 × 6 about the tank origin in tank axes,
//! with the liquid's own state held, and W₀ = W + B M Bᵀ (a, α), the wrench less its
//! instantaneous part.
//!
//! - rigid: exact (the wrench is affine in the accelerations): the liquid's rigid-body
//!   mass matrix about the tank origin;
//! - quasi-static: exact at the current accelerations (the surface follows them, so M
//!   is the wrench's tangent there, not symmetric in general, and changes with them);
//! - pendulum: the part that responds at once, the pendulums' state held (the liquid
//!   that does not slosh, and the bobs' constraint reaction);
//! - ancf, ancf-ffr, modal: declared absent, M = 0 and W₀ = W (the continuum's wrench
//!   is that of its state, which responds to the tank over a step, not at once), so a
//!   scene that connects the port couples as through `wrench.*`.
//!
//! Each column is one forward dual-number pass of the fidelity's own wrench, seeded
//! along one tank-axis acceleration: exact to rounding.

use dynamics::impulse::{rest_wrench, to_world};
use dynamics::port::{TankMotion, Wrench};
use fmi2::slave::{ModelError, Var};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use num_dual::Dual64;

/// (W₀, M) of a liquid whose tank-axes wrench along a tank-axes acceleration seed
/// (a, α) is `seeded(seed)` (dual numbers: value and derivative), at the tank's
/// `motion` (world frame).
pub(crate) fn impulse(
    motion: &TankMotion,
    world_wrench: &Wrench,
    seeded: impl Fn(&Vector6<f64>) -> Result<Wrench<Dual64>, ModelError>,
) -> Result<(Wrench, Matrix6<f64>), ModelError> {
    let mut m = Matrix6::zeros();
    for k in 0..6 {
        let w = seeded(&Vector6::ith(k, 1.0))?;
        for i in 0..3 {
            m[(i, k)] = -w.force[i].eps;
            m[(3 + i, k)] = -w.torque[i].eps;
        }
    }
    let a = crate::rigid::rotation(&motion.q);
    let acc = Vector6::from_iterator(motion.a.iter().chain(motion.dw.iter()).copied());
    Ok((rest_wrench(world_wrench, &to_world(&m, &a), &acc), m))
}

/// The seed of one input of the world convention (`tank.a`, `tank.dw`) for the tank-axes
/// acceleration seed `seed`: A (a, α).
pub(crate) fn world_seed(a: &Matrix3<f64>, seed: &Vector6<f64>) -> [Vector3<f64>; 2] {
    [a * seed.fixed_rows::<3>(0), a * seed.fixed_rows::<3>(3)]
}

/// The port's outputs: W₀ (world frame) and the 36 entries of M, made by `output(name,
/// description, unit)` (the wrench outputs' dependencies and nominal).
pub fn variables(output: impl Fn(&'static str, &'static str, &'static str) -> Var) -> Vec<Var> {
    use dynamics::impulse::{mass_description, mass_name, mass_unit, MASS_ENTRIES};
    use fmi2::slave::leak;
    let mut v = Var::vector(
        "impulse.f",
        "Force of the liquid on the tank at zero tank acceleration, W0 = W + B M B^T (a, dw) (world frame; impulsive-mass port)",
        |n, d, _| output(n, d, "N"),
    );
    v.extend(Var::vector(
        "impulse.t",
        "Torque of the liquid about the tank origin at zero tank acceleration, W0 (world frame; impulsive-mass port)",
        |n, d, _| output(n, d, "N.m"),
    ));
    v.extend((0..MASS_ENTRIES).map(|k| {
        let what = format!("{}; 0 for ancf, ancf-ffr and modal", mass_description(k));
        output(leak(mass_name(k)), leak(what), mass_unit(k))
    }));
    v
}
