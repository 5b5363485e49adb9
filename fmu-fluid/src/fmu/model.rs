//! fluid.fmu's model behind the FMI layer: its parameters read by name into a
//! [`FluidConfig`] at configuration, its inputs read and its outputs written by value
//! references resolved once from the table.
//!
//! The fidelities: rigid (the liquid frozen at its fill level, closed-form wrench);
//! quasi-static and pendulum (a plane free surface, [`crate::surface_fidelity`]); ancf,
//! ancf-ffr and the modal liquid (the continuum of [`crate::liquid`], advanced by
//! [`crate::ancf_fidelity`]).

use std::sync::OnceLock;

use dynamics::impulse::ImpulsePort;
use dynamics::port::{TankMotion, TankPort, Wrench, WrenchPort};
use fmi2::slave::{
    Derivative, InputDerivatives, Model, ModelError, ModelInfo, StateError, StateReader,
    StateWriter, Step, Values, VariableTable,
};
use nalgebra::Vector3;
use num_dual::{Dual2_64, Dual64, DualNum};

use super::config::{FluidConfig, InputAxes, Parameters};
use crate::ancf_fidelity::{AncfLiquid, AncfLiquidError, FrameInputs, WrenchRates};
use crate::body_axes::world_motion;
use crate::rigid::{rotation, wrench};
use crate::surface_fidelity::{SurfaceLiquid, RATE_STEP};
use crate::variables::{
    self, FIDELITY_ANCF, FIDELITY_ANCF_FFR, FIDELITY_PENDULUM, FIDELITY_QUASI_STATIC,
    FIDELITY_RIGID, SHAPE_BOX, SHAPE_CYLINDER, SHAPE_ELLIPSOIDAL,
};

/// Value references of the inputs the model reads and the outputs it writes (the
/// parameters it reads by name into a [`FluidConfig`]).
struct Ports {
    volume_error: u32,
    min_det_j: u32,
    kinetic_energy: u32,
    /// solver.steps, .rejections, .newton_iterations, .factorizations.
    solver_counts: [u32; 4],
    /// The tank port (DESIGN.md's contract): the motion in, the wrench out.
    tank: TankPort,
    wrench: WrenchPort,
    /// The body-axes inputs: specific force, angular velocity and acceleration, Euler
    /// angles ([`crate::body_axes`]).
    body_f: [u32; 3],
    body_w: [u32; 3],
    body_dw: [u32; 3],
    body_euler: [u32; 3],
    /// The wrench in tank axes.
    body_wrench: WrenchPort,
    /// The impulsive-mass port ([`crate::fmu::instantaneous_mass`]).
    impulse: ImpulsePort,
    com: [u32; 3],
    capacity: u32,
    volume: u32,
    mass: u32,
    /// (row, column, vr) of the six independent inertia entries.
    inertia: [(usize, usize, u32); 6],
}

impl Ports {
    /// Every handle from the variable table, or the first name the table lacks.
    fn resolve(t: &VariableTable) -> Result<Ports, String> {
        let real = |name: &str| t.find_real(name);
        let mut inertia = [(0, 0, 0); 6];
        for (entry, (r, c)) in
            inertia.iter_mut().zip([(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)])
        {
            *entry = (r, c, real(&format!("liquid.inertia[{},{}]", r + 1, c + 1))?);
        }
        let mut solver_counts = [0; 4];
        for (vr, c) in solver_counts.iter_mut().zip([
            "steps",
            "rejections",
            "newton_iterations",
            "factorizations",
        ]) {
            *vr = t.find_integer(&format!("solver.{c}"))?;
        }
        Ok(Ports {
            volume_error: real("liquid.volume_error")?,
            min_det_j: real("liquid.min_det_j")?,
            kinetic_energy: real("liquid.kinetic_energy")?,
            solver_counts,
            tank: TankPort::resolve("tank", real)?,
            wrench: WrenchPort::resolve("wrench", real)?,
            body_f: t.find_real_vector("body.f")?,
            body_w: t.find_real_vector("body.w")?,
            body_dw: t.find_real_vector("body.dw")?,
            body_euler: t.find_real_vector("body.euler")?,
            body_wrench: WrenchPort::resolve("body.wrench", real)?,
            impulse: ImpulsePort::resolve(real)?,
            com: t.find_real_vector("liquid.com")?,
            capacity: real("tank.capacity")?,
            volume: real("liquid.volume")?,
            mass: real("liquid.mass")?,
            inertia,
        })
    }
}

/// Checks that every handle the model uses is in its variable table, and that every
/// name [`FluidConfig::from_parameters`] reads is (configured from the table's start
/// values with each fidelity, and each tank shape): the packaging tool runs it, so that
/// a misspelt name fails the FMU's build.
pub fn check_ports() -> Result<(), String> {
    let table = &variables::info().variables;
    Ports::resolve(table)?;
    // The shapes differ in the dimensions they read, the fidelities in their setups
    // (the same for every shape: the ancf ones on the default tank only, since their
    // wall layer solves for the tank's sloshing modes).
    let cases = [
        (FIDELITY_RIGID, SHAPE_ELLIPSOIDAL),
        (FIDELITY_RIGID, SHAPE_BOX),
        (FIDELITY_RIGID, SHAPE_CYLINDER),
        (FIDELITY_QUASI_STATIC, SHAPE_CYLINDER),
        (FIDELITY_PENDULUM, SHAPE_CYLINDER),
        (FIDELITY_ANCF, SHAPE_CYLINDER),
        (FIDELITY_ANCF_FFR, SHAPE_CYLINDER),
    ];
    for (fidelity, shape) in cases {
        let mut values = Values::start(table);
        values.integer[table.find_integer("fidelity")? as usize] = fidelity;
        values.integer[table.find_integer("tank.shape")? as usize] = shape;
        FluidConfig::from_parameters(&TableValues { table, values: &values })
            .map_err(|e| format!("fidelity {fidelity}, tank.shape {shape}: {e}"))?;
    }
    Ok(())
}

fn ports() -> &'static Ports {
    static PORTS: OnceLock<Ports> = OnceLock::new();
    // Checked when the FMU was packaged (check_ports) and by the tests.
    PORTS.get_or_init(|| Ports::resolve(&variables::info().variables).expect("checked at build"))
}

/// fluid.fmu's value arrays by the table's names, for [`FluidConfig::from_parameters`].
struct TableValues<'a> {
    table: &'a VariableTable,
    values: &'a Values,
}

impl Parameters for TableValues<'_> {
    fn real(&self, name: &str) -> Result<f64, String> {
        Ok(self.values.real[self.table.find_real(name)? as usize])
    }

    fn integer(&self, name: &str) -> Result<i32, String> {
        Ok(self.values.integer[self.table.find_integer(name)? as usize])
    }

    fn boolean(&self, name: &str) -> Result<bool, String> {
        Ok(self.values.boolean[self.table.find_boolean(name)? as usize])
    }
}

/// The configuration that the parameters in `values` give.
fn configuration(values: &Values) -> Result<FluidConfig, ModelError> {
    let table = &variables::info().variables;
    FluidConfig::from_parameters(&TableValues { table, values }).map_err(ModelError::Invalid)
}

impl FluidConfig {
    /// The tank's motion in the world frame from the inputs of the configured
    /// convention, each built from its value reference by `lift` (dual numbers carry a
    /// seed or the inputs' rates through).
    fn motion<T: nalgebra::RealField + Copy>(&self, lift: impl Fn(u32) -> T) -> TankMotion<T> {
        let p = ports();
        let v = |vrs: [u32; 3]| Vector3::from(vrs.map(&lift));
        match self.axes {
            InputAxes::World => p.tank.read(&lift),
            InputAxes::Body => {
                world_motion(v(p.body_f), v(p.body_w), v(p.body_dw), v(p.body_euler), &self.gravity)
            }
        }
    }

    /// The liquid's tank-frame loads and rotation from the input values given by `lift`.
    fn frame<T: nalgebra::RealField + Copy>(&self, lift: impl Fn(u32) -> T) -> FrameInputs<T> {
        FrameInputs::of(&self.motion(lift), &self.gravity)
    }
}

/// The tank-fluid body of fluid.fmu.
#[derive(Clone, Debug, Default)]
pub struct FluidModel {
    config: Option<FluidConfig>,
    /// The running continuum liquid (fidelity ancf, after initialization).
    ancf: Option<AncfLiquid>,
    /// The running surface liquid (quasi-static, pendulum, after initialization).
    surface: Option<SurfaceLiquid>,
    /// The volume error is past [`VOLUME_WARNING`] (warned of on getting there).
    volume_warned: bool,
    warnings: Vec<String>,
}

/// Relative volume error of the full ANCF liquid that is warned of: the
/// incompressibility penalty holds it to the hydrostatic compression p/K (at most
/// 5.3e-4 in the runs of docs/validation.md), so 1 % means the liquid is not the liquid
/// any more. Not for the modal liquid, a linearization that does not keep its volume
/// beyond first order (1.1 % in a box under 0.3 g, `ancf_fmu.rs`).
const VOLUME_WARNING: f64 = 1e-2;

/// Input step of the impulsive-mass port's directional derivatives (a central
/// difference along the unit seed): W₀ and M are smooth in the attitude, angular velocity
/// and accelerations, so the O(h²) error is ~1e-10 of them while the difference of the
/// wrench (5e4 N) stays 1e-7 of it above rounding.
const IMPULSE_STEP: f64 = 1e-5;

/// Checks that the orientation input is a unit quaternion (within 1 %): anything else is
/// a wiring error upstream, not a rounding error to normalize away. The body-axes
/// convention takes Euler angles instead: any value is an attitude.
fn check_quaternion(c: &FluidConfig, values: &Values) -> Result<(), ModelError> {
    if c.axes == InputAxes::Body {
        return Ok(());
    }
    let n = ports().tank.q.iter().map(|&vr| values.real[vr as usize].powi(2)).sum::<f64>().sqrt();
    if (n - 1.0).abs() > 0.01 {
        return Err(ModelError::Invalid(format!(
            "tank.q has norm {n}: the orientation must be a unit quaternion (w, x, y, z)"
        )));
    }
    Ok(())
}

fn not_configured() -> ModelError {
    ModelError::Invalid("model used before configuration".into())
}

/// The outputs fluid.fmu shows of the continuum liquid `liquid` of `config` at its
/// current state, into `values`: for the FMU, and for a host that runs the liquid
/// itself (the master's monolithic mode records the FMU's variables).
pub fn write_ancf_outputs(
    config: &FluidConfig,
    liquid: &mut AncfLiquid,
    values: &mut Values,
) -> Result<(), ModelError> {
    let p = ports();
    let o = liquid.outputs().map_err(ancf_error)?;
    FluidModel::write_wrenches(values, &[o.wrench, o.tank_wrench]);
    // Declared absent: W₀ = W, M = 0 (crate::fmu::instantaneous_mass).
    p.impulse.write(&o.wrench, &nalgebra::Matrix6::zeros(), &mut values.real);
    for i in 0..3 {
        values.real[p.com[i] as usize] = o.observation.centre_of_mass[i];
    }
    values.real[p.volume_error as usize] = o.observation.volume_error;
    values.real[p.min_det_j as usize] = o.observation.min_det;
    values.real[p.kinetic_energy as usize] = o.observation.kinetic_energy;
    let s = liquid.integrator_stats();
    let counts = [s.steps, s.rejections, s.newton_iterations, s.factorizations];
    for (&vr, count) in p.solver_counts.iter().zip(counts) {
        // An FMI Integer is 32 bits: a count beyond it stays at the largest.
        values.integer[vr as usize] = i32::try_from(count).unwrap_or(i32::MAX);
    }
    FluidModel::write_calculated(config, values);
    Ok(())
}

impl FluidModel {
    fn config(&self) -> Result<&FluidConfig, ModelError> {
        self.config.as_ref().ok_or_else(not_configured)
    }

    /// The wrench (world frame) and the same in tank axes for the motion given by
    /// `lift` (one value per input reference).
    fn wrench_of<T: DualNum<Primitive = f64> + nalgebra::RealField + Copy>(
        &self,
        lift: impl Fn(u32) -> T,
    ) -> Result<[Wrench<T>; 2], ModelError> {
        let c = self.config()?;
        let m = c.motion(lift);
        let world = match &self.surface {
            Some(liquid) => liquid.wrench(&c.gravity, &m).map_err(surface_error)?,
            None => wrench(&c.liquid, &c.gravity, &m),
        };
        let tank = world.rotated(&rotation(&m.q).transpose());
        Ok([world, tank])
    }

    /// `impulse.*` at the inputs given by `lift` (not for the continuum liquid).
    fn write_impulse(
        &self,
        values: &mut Values,
        lift: impl Fn(u32) -> f64,
    ) -> Result<(), ModelError> {
        let (rest, mass) = self.impulse_at(lift)?;
        ports().impulse.write(&rest, &mass, &mut values.real);
        Ok(())
    }

    /// (W₀, M) at the inputs given by `lift` ([`crate::fmu::instantaneous_mass`]).
    fn impulse_at(
        &self,
        lift: impl Fn(u32) -> f64,
    ) -> Result<(Wrench, nalgebra::Matrix6<f64>), ModelError> {
        let (c, p) = (self.config()?, ports());
        let world = self.wrench_of(&lift)?[0];
        let motion = c.motion(&lift);
        let a = rotation(&motion.q);
        let (lin, ang) = match c.axes {
            InputAxes::World => (p.tank.a, p.tank.dw),
            InputAxes::Body => (p.body_f, p.body_dw),
        };
        let seeded = |seed: &nalgebra::Vector6<f64>| {
            let [sa, sw] = match c.axes {
                InputAxes::World => crate::fmu::instantaneous_mass::world_seed(&a, seed),
                InputAxes::Body => [seed.fixed_rows::<3>(0).into(), seed.fixed_rows::<3>(3).into()],
            };
            let eps = |vr: u32| match (
                lin.iter().position(|&v| v == vr),
                ang.iter().position(|&v| v == vr),
            ) {
                (Some(i), _) => sa[i],
                (_, Some(i)) => sw[i],
                _ => 0.0,
            };
            Ok(self.wrench_of(|vr| Dual64::new(lift(vr), eps(vr)))?[1])
        };
        crate::fmu::instantaneous_mass::impulse(&motion, &world, seeded)
    }

    /// The directional derivative of the `impulse.*` output `vr` along `seed`, by a
    /// central difference of (W₀, M) over the inputs ([`IMPULSE_STEP`]).
    fn impulse_directional(
        &self,
        values: &Values,
        seed: &[f64],
        vr: u32,
    ) -> Result<f64, ModelError> {
        let p = ports();
        let norm = seed.iter().map(|s| s * s).sum::<f64>().sqrt();
        if norm == 0.0 {
            return Ok(0.0);
        }
        let h = IMPULSE_STEP / norm;
        let at = |s: f64| self.impulse_at(|v| values.real[v as usize] + s * seed[v as usize]);
        let ((w1, m1), (w0, m0)) = (at(h)?, at(-h)?);
        let part = |w: &Wrench, m: &nalgebra::Matrix6<f64>| {
            p.impulse.rest.component(vr, w).unwrap_or_else(|| {
                let k = p.impulse.mass.iter().position(|&v| v == vr).expect("an impulse output");
                m[(k / 6, k % 6)]
            })
        };
        Ok((part(&w1, &m1) - part(&w0, &m0)) / (2.0 * h))
    }

    fn write_outputs(&self, values: &mut Values, w: &[Wrench<f64>; 2]) -> Result<(), ModelError> {
        let p = ports();
        let c = self.config()?;
        Self::write_wrenches(values, w);
        let com = self.surface.as_ref().map_or(c.liquid.com, SurfaceLiquid::com);
        for i in 0..3 {
            values.real[p.com[i] as usize] = com[i];
        }
        values.real[p.volume_error as usize] = 0.0;
        values.real[p.min_det_j as usize] = 1.0;
        values.real[p.kinetic_energy as usize] = 0.0;
        Self::write_calculated(c, values);
        Ok(())
    }

    /// `wrench.*` from the world-frame wrench, `body.wrench.*` from the tank-axes one.
    fn write_wrenches(values: &mut Values, [world, tank]: &[Wrench<f64>; 2]) {
        let p = ports();
        p.wrench.write(world, &mut values.real);
        p.body_wrench.write(tank, &mut values.real);
    }

    /// The calculated parameters (the exact mass properties at the fill level).
    fn write_calculated(c: &FluidConfig, values: &mut Values) {
        let p = ports();
        values.real[p.capacity as usize] = c.shape.capacity();
        values.real[p.volume as usize] = c.liquid.volume;
        values.real[p.mass as usize] = c.liquid.mass;
        for (r, col, vr) in p.inertia {
            values.real[vr as usize] = c.liquid.inertia[(r, col)];
        }
    }

    fn surface_liquid(&mut self) -> Result<&mut SurfaceLiquid, ModelError> {
        self.surface
            .as_mut()
            .ok_or_else(|| ModelError::Invalid("surface liquid used before initialization".into()))
    }

    fn liquid(&mut self) -> Result<&mut AncfLiquid, ModelError> {
        self.ancf
            .as_mut()
            .ok_or_else(|| ModelError::Invalid("ancf liquid used before initialization".into()))
    }

    /// The outputs of the continuum liquid at its current state.
    fn write_ancf_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let liquid = self
            .ancf
            .as_mut()
            .ok_or_else(|| ModelError::Invalid("ancf liquid used before initialization".into()))?;
        let c = self.config.as_ref().ok_or_else(not_configured)?;
        write_ancf_outputs(c, liquid, values)
    }

    /// Warns once on the volume error passing [`VOLUME_WARNING`] at `t`.
    fn check_volume(&mut self, error: f64, t: f64) {
        let past = error.abs() > VOLUME_WARNING;
        if past && !self.volume_warned {
            self.warnings.push(format!(
                "t = {t} s: the liquid's volume error is {error:.3e}, past {VOLUME_WARNING}: the mesh is compressed beyond what the liquid model represents"
            ));
        }
        self.volume_warned = past;
    }

    /// `d(output vr)`: the part picked by `pick` of the world or tank-axes wrench's
    /// component that `vr` names.
    fn wrench_part<T: nalgebra::RealField + Copy>(
        vr: u32,
        w: &[Wrench<T>; 2],
        pick: impl Fn(T) -> f64,
    ) -> f64 {
        let p = ports();
        let [world, tank] = w;
        p.wrench
            .component(vr, world)
            .or_else(|| p.body_wrench.component(vr, tank))
            .map(pick)
            // Every other output (the centre of mass, the observables, the calculated
            // parameters) does not depend on the inputs.
            .unwrap_or(0.0)
    }

    /// The continuum liquid's directional derivative: the state held, the inputs
    /// moved along `seed` (per value reference).
    fn ancf_directional(
        &mut self,
        values: &Values,
        seed: &[f64],
    ) -> Result<[Wrench<f64>; 2], ModelError> {
        let c = self.config()?;
        let frame = c.frame(|vr| Dual64::new(values.real[vr as usize], seed[vr as usize]));
        let rates = self.liquid()?.wrench_derivative(&frame).map_err(ancf_error)?;
        Ok(as_wrenches(&rates))
    }

    /// The continuum liquid's first and second output derivatives along its trajectory,
    /// the inputs following their polynomial (extended back over the past sub-steps).
    fn ancf_output_rates(
        &mut self,
        values: &Values,
        inputs: &InputDerivatives,
    ) -> Result<[[Wrench<f64>; 2]; 2], ModelError> {
        let c = self.config()?.clone();
        let frame_at = |tau: f64| c.frame(|vr| inputs.value_at(values, vr as usize, tau));
        let rates = self.liquid()?.wrench_rates(frame_at).map_err(ancf_error)?;
        Ok(rates.map(|r| as_wrenches(&r)))
    }
}

impl FluidModel {
    /// d/dt and d²/dt² of the wrench (world and tank axes) along the surface liquid's
    /// trajectory under the inputs' polynomial ([`SurfaceLiquid::wrench_rates`]).
    fn surface_output_rates(
        &self,
        values: &Values,
        inputs: &InputDerivatives,
    ) -> Result<[[Wrench<f64>; 2]; 2], ModelError> {
        let c = self.config()?;
        let liquid = self.surface.as_ref().ok_or_else(|| {
            ModelError::Invalid("surface liquid used before initialization".into())
        })?;
        let motion_at = |tau: f64| c.motion(|vr| inputs.value_at(values, vr as usize, tau));
        // Both frames' wrench a moment before, at and after the communication point.
        let at = |tau: f64| -> Result<[Wrench<f64>; 2], crate::tank::GeometryError> {
            let m = motion_at(tau);
            let world = liquid.advanced(&c.gravity, motion_at, tau)?.wrench(&c.gravity, &m)?;
            Ok([world, world.rotated(&rotation(&m.q).transpose())])
        };
        let h = RATE_STEP;
        let (minus, now, plus) = (
            at(-h).map_err(surface_error)?,
            at(0.0).map_err(surface_error)?,
            at(h).map_err(surface_error)?,
        );
        let rate = |k: usize| {
            let first = (plus[k] + -minus[k]).scaled(0.5 / h);
            let second = (plus[k] + minus[k] + now[k].scaled(-2.0)).scaled(1.0 / (h * h));
            [first, second]
        };
        let (world, tank) = (rate(0), rate(1));
        Ok([[world[0], tank[0]], [world[1], tank[1]]])
    }
}

/// A surface liquid's geometry refused (a fill or gravity it cannot level).
/// The ANCF liquid's error as the FMU reports it: its chain of causes (an inverted
/// element's element, point and det J at the end), fmi2Discard when a smaller step
/// may pass.
fn ancf_error(e: AncfLiquidError) -> ModelError {
    let text = dynamics::chain(&e);
    if e.is_discard() {
        ModelError::Discard(text)
    } else {
        ModelError::Invalid(text)
    }
}

fn surface_error(e: crate::tank::GeometryError) -> ModelError {
    ModelError::Invalid(format!("surface liquid: {e}"))
}

fn as_wrenches(r: &WrenchRates) -> [Wrench<f64>; 2] {
    [r.world, r.tank]
}

impl Model for FluidModel {
    fn info() -> &'static ModelInfo {
        variables::info()
    }

    fn new(_values: &Values) -> Self {
        FluidModel::default()
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn configure(&mut self, values: &Values) -> Result<(), ModelError> {
        self.config = Some(configuration(values)?);
        self.ancf = None;
        self.surface = None;
        Ok(())
    }

    /// Rigid: the wrench of the current inputs. Ancf: the liquid meshed at the fill
    /// level and settled to static equilibrium under the current (initial) tank motion.
    fn calculate(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let c = self.config()?;
        check_quaternion(c, values)?;
        if let Some(setup) = c.ancf {
            let motion = c.motion(|vr| values.real[vr as usize]);
            self.ancf = Some(AncfLiquid::settled(setup, motion, 0.0).map_err(ancf_error)?);
            return self.write_ancf_outputs(values);
        }
        if let Some((kind, fill)) = c.surface {
            let motion = c.motion(|vr| values.real[vr as usize]);
            let density = c.liquid.mass / c.liquid.volume;
            let liquid = SurfaceLiquid::settled(kind, c.shape, fill, density, &c.gravity, &motion);
            self.surface = Some(liquid.map_err(surface_error)?);
        }
        let w = self.wrench_of(|vr| values.real[vr as usize])?;
        let now = values.clone();
        self.write_impulse(values, |vr| now.real[vr as usize])?;
        self.write_outputs(values, &w)
    }

    /// The frozen liquid has no dynamics of its own: the wrench at `t + h` follows from
    /// the inputs extrapolated to `t + h` (held constant unless input derivatives are set).
    ///
    /// Ancf: the integrator sub-steps to land on `t + h`, the tank motion at each
    /// sub-step's end following the inputs (held, or their polynomial when input
    /// derivatives are set); Newton failing at the smallest sub-step is fmi2Discard.
    fn do_step(&mut self, values: &mut Values, step: &Step) -> Result<(), ModelError> {
        let at_end = |vr: u32| step.inputs.value_at(values, vr as usize, step.h);
        let mut end = values.clone();
        for vr in ports().tank.q {
            end.real[vr as usize] = at_end(vr);
        }
        let c = self.config()?.clone();
        check_quaternion(&c, &end)?;
        if c.ancf.is_some() {
            let budget = c.budget;
            let full = c.ancf.is_some_and(|setup| setup.modes == 0);
            let motion_at =
                |tau: f64| c.motion(|vr| step.inputs.value_at(values, vr as usize, tau));
            let t_end = step.t + step.h;
            let advanced = self.liquid()?.advance_within(motion_at, step.t, t_end, Some(budget));
            advanced.map_err(ancf_error)?;
            self.write_ancf_outputs(values)?;
            if full {
                self.check_volume(values.real[ports().volume_error as usize], t_end);
            }
            return Ok(());
        }
        if c.surface.is_some() {
            let motion_at =
                |tau: f64| c.motion(|vr| step.inputs.value_at(values, vr as usize, tau));
            self.surface_liquid()?.advance(&c.gravity, motion_at, step.h).map_err(surface_error)?;
        }
        let w = self.wrench_of(at_end)?;
        let before = values.clone();
        let at_end = |vr: u32| step.inputs.value_at(&before, vr as usize, step.h);
        self.write_impulse(values, at_end)?;
        self.write_outputs(values, &w)
    }

    /// The outputs' derivatives along `d.seed` on the knowns, at the current inputs.
    /// Rigid: exact, by forward-mode dual numbers. Ancf: the liquid's state held,
    /// exact to rounding ([`AncfLiquid::wrench_derivative`]).
    fn directional_derivative(
        &mut self,
        values: &Values,
        d: &Derivative,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let mut seed = vec![0.0; values.real.len()];
        for (&vr, &s) in d.knowns.iter().zip(d.seed) {
            seed[vr as usize] += s;
        }
        let p = ports();
        let impulse = |vr: u32| {
            p.impulse.rest.component(vr, &Wrench::<f64>::default()).is_some()
                || p.impulse.mass.contains(&vr)
        };
        if self.config()?.ancf.is_some() {
            let w = self.ancf_directional(values, &seed)?;
            // The continuum's W₀ is its wrench (M = 0): the same component's derivative.
            let as_wrench = |vr: u32| {
                (0..3).find_map(|i| {
                    let rest = [p.impulse.rest.force[i], p.impulse.rest.torque[i]];
                    rest.iter()
                        .position(|&r| r == vr)
                        .map(|k| [p.wrench.force[i], p.wrench.torque[i]][k])
                })
            };
            for (o, &vr) in out.iter_mut().zip(d.unknowns) {
                *o = Self::wrench_part(as_wrench(vr).unwrap_or(vr), &w, |x| x);
            }
            return Ok(());
        }
        let w =
            self.wrench_of(|vr| Dual2_64::new(values.real[vr as usize], seed[vr as usize], 0.0))?;
        for (o, &vr) in out.iter_mut().zip(d.unknowns) {
            *o = if impulse(vr) {
                self.impulse_directional(values, &seed, vr)?
            } else {
                Self::wrench_part(vr, &w, |x| x.v1)
            };
        }
        Ok(())
    }

    /// d^k/dt^k of the wrench. Rigid: along the inputs' polynomial, a second-order dual
    /// number carrying (u, u', u'') through the wrench. Ancf: along the liquid's
    /// trajectory ([`AncfLiquid::wrench_rates`]).
    fn output_derivatives(
        &mut self,
        values: &Values,
        inputs: &InputDerivatives,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        if self.config()?.ancf.is_some() {
            let rates = self.ancf_output_rates(values, inputs)?;
            for ((o, &vr), &order) in out.iter_mut().zip(vrs).zip(orders) {
                *o = Self::wrench_part(vr, &rates[order as usize - 1], |x| x);
            }
            return Ok(());
        }
        if self.surface.is_some() {
            let rates = self.surface_output_rates(values, inputs)?;
            for ((o, &vr), &order) in out.iter_mut().zip(vrs).zip(orders) {
                *o = Self::wrench_part(vr, &rates[order as usize - 1], |x| x);
            }
            return Ok(());
        }
        let w = self.wrench_of(|vr| {
            let (d1, d2) = inputs.rates_at(vr as usize, 0.0);
            Dual2_64::new(values.real[vr as usize], d1, d2)
        })?;
        for ((o, &vr), &order) in out.iter_mut().zip(vrs).zip(orders) {
            *o = Self::wrench_part(vr, &w, |x| if order == 1 { x.v1 } else { x.v2 });
        }
        Ok(())
    }

    /// Whether the model was configured (1) or not (0); the rigid liquid has no state
    /// beyond its parameters. The ancf and surface liquids then write a flag (0: not
    /// initialized, 1: running) and their state.
    fn write_state(&self, w: &mut StateWriter) {
        w.u8(self.config.is_some().into());
        if self.config.as_ref().is_some_and(|c| c.surface.is_some()) {
            w.option(self.surface.as_ref(), |w, liquid| w.f64s(&liquid.saved_state()));
        }
        if self.config.as_ref().is_some_and(|c| c.ancf.is_some()) {
            w.option(self.ancf.as_ref(), |w, liquid| w.f64s(&liquid.saved_state()));
        }
    }

    fn read_state(&mut self, r: &mut StateReader, values: &Values) -> Result<(), StateError> {
        // A state taken before configuration leaves the model unconfigured, as it was;
        // one taken after must configure again from its parameters, or it is refused
        // now, saying why (not later, as "model used before configuration").
        self.config = match r.u8()? {
            0 => None,
            1 => Some(configuration(values).map_err(|e| {
                StateError::Invalid(format!("its parameters do not configure the model: {e}"))
            })?),
            b => return Err(StateError::Invalid(format!("configuration flag {b}"))),
        };
        self.ancf = None;
        self.surface = None;
        if let Some(c) = self.config.as_ref().filter(|c| c.surface.is_some()) {
            let (kind, fill) = c.surface.expect("filtered on it");
            self.surface = r.option("surface", |r| {
                let saved = r.f64s(SurfaceLiquid::saved_len(&kind))?;
                let density = c.liquid.mass / c.liquid.volume;
                let start = TankMotion::at_rest();
                let invalid = |e: String| StateError::Invalid(e);
                let mut liquid =
                    SurfaceLiquid::settled(kind, c.shape, fill, density, &c.gravity, &start)
                        .map_err(|e| invalid(e.to_string()))?;
                liquid.restore(&saved).map_err(invalid)?;
                Ok(liquid)
            })?;
        }
        if let Some(setup) = self.config.as_ref().and_then(|c| c.ancf) {
            self.ancf = r.option("ancf", |r| {
                let invalid = |e: AncfLiquidError| StateError::Invalid(dynamics::chain(&e));
                let saved = r.f64s(AncfLiquid::saved_len(&setup).map_err(invalid)?)?;
                AncfLiquid::restored(setup, &saved).map_err(invalid)
            })?;
        }
        Ok(())
    }
}

#[cfg(feature = "export")]
fmi2::export_fmu!(crate::model::FluidModel);
