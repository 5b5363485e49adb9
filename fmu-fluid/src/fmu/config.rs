//! [`FluidConfig`]: what fluid.fmu's parameters fix (the tank, the frozen liquid,
//! gravity, the input convention and the fidelity's setup), read by the variable
//! table's names through [`Parameters`]. The FMU reads them from its value arrays; the
//! master's monolithic mode from the scene's parameters over the FMU's description,
//! and then runs the physics with the parts (an [`AncfSetup`] for
//! [`crate::ancf_fidelity::AncfLiquid`]) without the FMU's model.

use dynamics::Budget;
use nalgebra::Vector3;

use super::ancf_fidelity::{AncfSetup, Coordinates, FfrPenalties, WallLayer};
use super::mesh_defaults::mesh_counts;
use super::surface_fidelity::SurfaceKind;
use super::variables::{
    AXES_BODY, AXES_WORLD, FIDELITY_ANCF, FIDELITY_ANCF_FFR, FIDELITY_PENDULUM,
    FIDELITY_QUASI_STATIC, FIDELITY_RIGID, SHAPE_BOX, SHAPE_CYLINDER, SHAPE_ELLIPSOIDAL,
};
use crate::liquid::{ContactParams, LiquidParams};
use crate::tank::{MassProperties, TankShape};

/// The parameter values by the names of fluid.fmu's variable table; an error names
/// a variable the source does not have.
pub trait Parameters {
    fn real(&self, name: &str) -> Result<f64, String>;
    /// An Integer or Enumeration parameter.
    fn integer(&self, name: &str) -> Result<i32, String>;
    fn boolean(&self, name: &str) -> Result<bool, String>;

    /// The Reals `{prefix}[1]` .. `{prefix}[3]`.
    fn vector(&self, prefix: &str) -> Result<Vector3<f64>, String> {
        let mut v = Vector3::zeros();
        for (i, x) in v.iter_mut().enumerate() {
            *x = self.real(&format!("{prefix}[{}]", i + 1))?;
        }
        Ok(v)
    }
}

/// Which inputs give the tank's motion (`input.axes`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputAxes {
    /// `tank.*`: pose and motion in the world frame (DESIGN.md's port contract).
    World,
    /// `body.*`: specific force, rates and Euler angles in the tank's axes.
    Body,
}

/// What the parameters fix: the tank, the frozen liquid, gravity, the input
/// convention and the fidelity (`ancf` = Some(setup of the continuum liquid)).
#[derive(Clone, Debug)]
pub struct FluidConfig {
    pub shape: TankShape,
    pub liquid: MassProperties,
    pub gravity: Vector3<f64>,
    pub axes: InputAxes,
    pub ancf: Option<AncfSetup>,
    /// The surface fidelities' kind (quasi-static, pendulum) and fill.
    pub surface: Option<(SurfaceKind, f64)>,
    /// What bounds an ancf communication step.
    pub budget: Budget,
}

/// `solver.max_substeps` and `solver.max_step_time` (0: none).
fn step_budget(p: &impl Parameters) -> Result<Budget, String> {
    let attempts = p.integer("solver.max_substeps")?.max(1) as u64;
    let seconds = p.real("solver.max_step_time")?;
    // Past Duration's range (about 5.8e11 years) is no limit.
    let wall =
        (seconds > 0.0).then(|| std::time::Duration::try_from_secs_f64(seconds).ok()).flatten();
    Ok(Budget { attempts, wall })
}

/// The ancf or ancf-ffr setup from the parameters.
fn ancf_setup(
    p: &impl Parameters,
    shape: &TankShape,
    fill: f64,
    coordinates: Coordinates,
) -> Result<AncfSetup, String> {
    let mut given = [0usize; 3];
    for (i, c) in given.iter_mut().enumerate() {
        let n = p.integer(&format!("mesh.n[{}]", i + 1))?;
        *c = usize::try_from(n)
            .map_err(|_| format!("mesh.n = {n}: need 0 (the default) or more elements"))?;
    }
    let counts = mesh_counts(given, shape, coordinates);
    let material = LiquidParams {
        density: p.real("density")?,
        bulk_penalty: p.real("liquid.bulk_modulus")?,
        viscosity: p.real("liquid.viscosity")?,
        ..LiquidParams::default()
    };
    let penalties = FfrPenalties {
        rotation: p.real("liquid.rotation_penalty")?,
        node_rotation: p.real("liquid.node_rotation_penalty")?,
        hourglass: p.real("liquid.hourglass_penalty")?,
        barrier: p.real("liquid.barrier_penalty")?,
    };
    let params = coordinates.liquid_params(material, penalties);
    params.validate().map_err(|e| e.to_string())?;
    let step = p.real("solver.step")?;
    if !(step.is_finite() && step > 0.0) {
        return Err(format!("solver.step = {step} must be positive"));
    }
    let gravity = p.vector("gravity")?;
    let layer =
        WallLayer::new(shape, fill, gravity.norm(), &params, p.real("contact.layer_frequency")?)?;
    let contact = ContactParams {
        stiffness: p.real("contact.stiffness")?,
        friction: p.real("contact.friction")?,
        wall_shear: layer.shear,
        ..ContactParams::default()
    };
    contact.validate().map_err(|e| e.to_string())?;
    let modes = p.integer("liquid.modes")?;
    let modes = usize::try_from(modes)
        .map_err(|_| format!("liquid.modes = {modes} must not be negative"))?;
    Ok(AncfSetup {
        coordinates,
        shape: *shape,
        fill,
        counts,
        params,
        contact,
        step,
        tolerance: p.real("solver.tolerance")?,
        reuse_jacobian: p.boolean("solver.reuse_jacobian")?,
        modes,
        gravity,
    })
}

/// `tank.shape` and its dimensions.
fn tank_shape(p: &impl Parameters) -> Result<TankShape, String> {
    let r = |name: &str| p.real(name);
    Ok(match p.integer("tank.shape")? {
        SHAPE_CYLINDER => {
            TankShape::Cylinder { radius: r("tank.radius")?, length: r("tank.length")? }
        }
        SHAPE_ELLIPSOIDAL => TankShape::EllipsoidalEnds {
            radius: r("tank.radius")?,
            length: r("tank.length")?,
            head_length: r("tank.head_length")?,
        },
        SHAPE_BOX => TankShape::Box {
            length: r("tank.length")?,
            width: r("tank.width")?,
            height: r("tank.height")?,
        },
        other => return Err(format!("tank.shape = {other} is not a TankShape")),
    })
}

impl FluidConfig {
    /// The configuration the parameters `p` give, or what is wrong with them.
    pub fn from_parameters(p: &impl Parameters) -> Result<FluidConfig, String> {
        let shape = tank_shape(p)?;
        let fill = p.real("fill")?;
        let liquid = shape.liquid(fill, p.real("density")?).map_err(|e| e.to_string())?;
        let gravity = p.vector("gravity")?;
        let fidelity = p.integer("fidelity")?;
        let ancf = match fidelity {
            FIDELITY_RIGID | FIDELITY_QUASI_STATIC | FIDELITY_PENDULUM => None,
            FIDELITY_ANCF => Some(ancf_setup(p, &shape, fill, Coordinates::Ancf)?),
            FIDELITY_ANCF_FFR => Some(ancf_setup(p, &shape, fill, Coordinates::AncfFfr)?),
            other => return Err(format!("fidelity = {other} is not a Fidelity")),
        };
        // A full tank has no free surface: the liquid fills it and moves with it, so the
        // quasi-static and pendulum liquids are the rigid one (their levelling and modes
        // need a surface, and fill 1 is valid for the rigid liquid).
        let full = fill >= 1.0;
        let surface = match fidelity {
            _ if full => None,
            FIDELITY_QUASI_STATIC => Some((SurfaceKind::QuasiStatic, fill)),
            FIDELITY_PENDULUM => {
                let zeta = p.real("pendulum.damping")?;
                let nu = p.real("liquid.viscosity")? / p.real("density")?;
                let damping = (zeta > 0.0).then_some(zeta);
                Some((SurfaceKind::Pendulum { damping, nu }, fill))
            }
            _ => None,
        };
        let axes = match p.integer("input.axes")? {
            AXES_WORLD => InputAxes::World,
            AXES_BODY => InputAxes::Body,
            other => return Err(format!("input.axes = {other} is not an InputAxes")),
        };
        let budget = step_budget(p)?;
        Ok(FluidConfig { shape, liquid, gravity, axes, ancf, surface, budget })
    }
}
