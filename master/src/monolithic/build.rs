//! From a plan to the monolithic system: our two models built in-process from the
//! scene's parameters, initialized the way the FMUs are, and joined at the tank port.
//!
//! The liquid is the physics itself: its [`FluidConfig`] read from the scene's
//! parameters over fluid.fmu's description (the names of its variable table), and the
//! [`AncfLiquid`] of that setup. The truck comes from its FMU's model type
//! ([`VehicleModel`]), configured with the value arrays an FMU instance holds. So the
//! parameters mean exactly what they mean in the FMUs, and the outputs are written by
//! the same code (the liquid's by [`fluid::model::write_ancf_outputs`]).
//! Initialization follows the coupled run's: the truck's tank motion at rest goes to
//! the liquid, which settles. The liquid's weight goes back to the truck, whose
//! reference pose takes it as its static load.

use dynamics::port::TankPort;
use dynamics::{Coupled, Landing, LinearSolver, NewtonParams, Params, State, System};
use fluid::ancf_fidelity::{AncfLiquid, AncfSetup, Coordinates};
use fluid::fmu::config::{FluidConfig, InputAxes, Parameters};
use fluid::liquid::LiquidBody;
use fluid::FluidModel;
use fmi2::description::{ModelDescription, VariableType};
use fmi2::slave::{Model, ModelError, Values};
use vehicle::VehicleModel;

use super::link::{Carrier, TankLink};
use crate::scene::{Parameter, Plan, Value};

/// The liquid and the truck as one system.
pub type Joined = Coupled<LiquidBody, Carrier, TankLink>;

/// One of our models as the scene configured it.
pub struct Side<M> {
    /// Index of its participant in the plan.
    pub participant: usize,
    pub model: M,
    /// Its variable values, as its FMU would hold them.
    pub values: Values,
}

/// The liquid as the scene configured it.
pub struct FluidSide {
    /// Index of its participant in the plan.
    pub participant: usize,
    pub config: FluidConfig,
    /// The running liquid (its state set from the joined system's for each record).
    pub liquid: AncfLiquid,
    /// fluid.fmu's variable values, for the record: the parameters as the scene set
    /// them, the outputs as the FMU writes them.
    pub values: Values,
}

/// The monolithic system, its start state and the models that write the outputs.
pub struct Monolithic {
    pub system: Joined,
    /// On the maneuver's clock (0 at the scene's start).
    pub state: State,
    pub params: Params,
    pub fluid: FluidSide,
    pub vehicle: Side<VehicleModel>,
}

/// The port variables the monolithic link replaces, vehicle → fluid and back.
const MOTION_PORTS: [(&str, usize); 6] =
    [("tank.r", 3), ("tank.q", 4), ("tank.v", 3), ("tank.w", 3), ("tank.a", 3), ("tank.dw", 3)];
const WRENCH_PORTS: [(&str, usize); 2] = [("wrench.f", 3), ("wrench.t", 3)];

fn model_error(what: &str) -> impl Fn(ModelError) -> String + '_ {
    move |e| format!("{what}: {e}")
}

/// The start values of model `M` (those of the FMU's description, which `master
/// set-start` may have changed) with the participant's parameters set.
fn configured_values<M: Model>(plan: &Plan, participant: usize) -> Result<Values, String> {
    let md = plan.participants[participant].fmu.description();
    let mut values = fmi2::slave::described_values::<M>(md)?;
    for p in &plan.participants[participant].parameters {
        let i = p.vr as usize;
        match &p.value {
            Value::Real(x) => values.real[i] = *x,
            Value::Integer(n) => values.integer[i] = *n,
            Value::Boolean(b) => values.boolean[i] = *b,
            Value::String(_) => return Err(format!("{}: string parameters are not ours", p.name)),
        }
    }
    Ok(values)
}

/// A participant's parameters by name: the scene's (the last setting of a name), else
/// the start value of its FMU's description (which `master set-start` may have changed).
struct SceneParameters<'a> {
    md: &'a ModelDescription,
    set: &'a [Parameter],
}

impl SceneParameters<'_> {
    fn value(&self, name: &str) -> Result<Value, String> {
        if let Some(p) = self.set.iter().rev().find(|p| p.name == name) {
            return Ok(p.value.clone());
        }
        let var = self.md.variables.iter().find(|v| v.name == name);
        let var = var.ok_or_else(|| format!("the FMU's description has no variable {name}"))?;
        match var.kind {
            VariableType::Real { start: Some(x), .. } => Ok(Value::Real(x)),
            VariableType::Integer { start: Some(n), .. }
            | VariableType::Enumeration { start: Some(n), .. } => Ok(Value::Integer(n)),
            VariableType::Boolean { start: Some(b) } => Ok(Value::Boolean(b)),
            _ => Err(format!("{name} has no start value in the FMU's description")),
        }
    }

    fn wrong(name: &str, what: &str, value: &Value) -> String {
        format!("{name} = {value:?} is not {what}")
    }
}

impl Parameters for SceneParameters<'_> {
    fn real(&self, name: &str) -> Result<f64, String> {
        match self.value(name)? {
            Value::Real(x) => Ok(x),
            v => Err(Self::wrong(name, "a Real", &v)),
        }
    }

    fn integer(&self, name: &str) -> Result<i32, String> {
        match self.value(name)? {
            Value::Integer(n) => Ok(n),
            v => Err(Self::wrong(name, "an Integer", &v)),
        }
    }

    fn boolean(&self, name: &str) -> Result<bool, String> {
        match self.value(name)? {
            Value::Boolean(b) => Ok(b),
            v => Err(Self::wrong(name, "a Boolean", &v)),
        }
    }
}

/// The liquid's configuration from the scene's parameters of participant `fi`, and
/// its setup: the full ANCF liquid, driven through the tank port.
fn fluid_config(plan: &Plan, fi: usize) -> Result<(FluidConfig, AncfSetup), String> {
    let p = &plan.participants[fi];
    let scene = SceneParameters { md: p.fmu.description(), set: &p.parameters };
    let config = FluidConfig::from_parameters(&scene).map_err(|e| format!("fluid: {e}"))?;
    let Some(setup) = config.ancf else {
        return Err("the monolithic mode needs fluid fidelity = ancf: a rigid liquid is the \
                    truck's payload (vehicle payload.mass, payload.inertia, payload.offset)"
            .into());
    };
    if setup.coordinates == Coordinates::AncfFfr {
        return Err("the monolithic mode needs fluid fidelity = ancf: its mass coupling \
                    with the truck is built for ANCF coordinates, not ancf-ffr's"
            .into());
    }
    if setup.modes != 0 {
        return Err("the monolithic mode needs the full liquid: set fluid liquid.modes = 0 \
                    (a modal liquid's state is not the body's)"
            .into());
    }
    if config.axes != InputAxes::World {
        return Err("the monolithic mode joins the liquid to the truck at the tank port: set \
                    fluid input.axes = world"
            .into());
    }
    Ok((config, setup))
}

/// Copies the Real variables `ports` (vector names and lengths) from one table to another.
fn copy_ports<A: Model, B: Model>(ports: &[(&str, usize)], from: &Values, to: &mut Values) {
    let (ta, tb) = (&A::info().variables, &B::info().variables);
    for &(name, n) in ports {
        for i in 1..=n {
            let full = format!("{name}[{i}]");
            to.real[tb.real_vr(&full) as usize] = from.real[ta.real_vr(&full) as usize];
        }
    }
}

/// Which participant runs which of our models, by GUID.
pub(super) fn find_ours(plan: &Plan) -> Result<(usize, usize), String> {
    let (mut fluid, mut vehicle) = (None, None);
    for (i, p) in plan.participants.iter().enumerate() {
        let guid = &p.fmu.description().guid;
        if *guid == FluidModel::info().guid {
            fluid = Some(i);
        } else if *guid == VehicleModel::info().guid {
            vehicle = Some(i);
        } else {
            return Err(format!(
                "FMU {} (model {:?}) is not this build's fluid.fmu or vehicle.fmu: the \
                 monolithic mode links our models as Rust libraries, so it runs only scenes of \
                 our two FMUs (rebuild them with scripts/build-fmus if they are ours)",
                p.name,
                p.fmu.description().model_name
            ));
        }
    }
    match (fluid, vehicle) {
        (Some(f), Some(v)) if plan.participants.len() == 2 => Ok((f, v)),
        _ => Err("the monolithic mode needs exactly one fluid.fmu and one vehicle.fmu".into()),
    }
}

impl Monolithic {
    /// Builds and initializes the system of `plan` (see the module doc).
    pub fn new(plan: &Plan) -> Result<Monolithic, String> {
        let (fi, vi) = find_ours(plan)?;
        let mut vv = configured_values::<VehicleModel>(plan, vi)?;
        let mut fv = configured_values::<FluidModel>(plan, fi)?;
        let mut vehicle = VehicleModel::new(&vv);
        vehicle.configure(&vv).map_err(model_error("vehicle"))?;
        vehicle.calculate(&mut vv).map_err(model_error("vehicle"))?;
        let Some(parts) = vehicle.truck_parts() else {
            return Err("the monolithic mode couples the liquid to vehicle = truck".into());
        };
        if parts.truck.maneuver.is_some_and(|m| m.platform.is_some()) {
            return Err("the monolithic mode solves the truck under the world's gravity, so it \
                        cannot tilt the platform of maneuver = tilt_table: run it coupled"
                .into());
        }
        let (config, setup) = fluid_config(plan, fi)?;
        copy_ports::<VehicleModel, FluidModel>(&MOTION_PORTS, &vv, &mut fv);
        let vehicle_table = &VehicleModel::info().variables;
        let motion = TankPort::resolve("tank", |n| vehicle_table.find_real(n))?
            .read(|vr| vv.real[vr as usize]);
        let mut liquid = AncfLiquid::settled(setup, motion, 0.0)
            .map_err(|e| format!("fluid: {}", dynamics::chain(&e)))?;
        fluid::model::write_ancf_outputs(&config, &mut liquid, &mut fv)
            .map_err(model_error("fluid"))?;
        let body = liquid.body().cloned().ok_or("fluid: a modal liquid has no body")?;
        let liquid_state = liquid.state().clone();
        let liquid_params = *liquid.integrator_params();
        // The truck again, its reference pose under the settled liquid's weight.
        copy_ports::<FluidModel, VehicleModel>(&WRENCH_PORTS, &fv, &mut vv);
        vehicle.configure(&vv).map_err(model_error("vehicle"))?;
        vehicle.calculate(&mut vv).map_err(model_error("vehicle"))?;
        let parts = vehicle.truck_parts().expect("checked above");
        let carrier = Carrier { truck: parts.truck, tank_offset: parts.tank_offset };
        let system = Coupled::new(body, carrier, TankLink);
        let state = joined_state(&system, &liquid_state, &parts.state);
        let params = joined_params(&liquid_params, &parts.solver, plan.step);
        Ok(Monolithic {
            system,
            state,
            params,
            fluid: FluidSide { participant: fi, config, liquid, values: fv },
            vehicle: Side { participant: vi, model: vehicle, values: vv },
        })
    }

    /// The liquid's and the truck's parts of the joined state `s`.
    pub fn split(&self, s: &State) -> (State, State) {
        let (nqa, nca) = (self.system.a.n_q(), self.system.a.n_c());
        let ncb = self.system.b.n_c();
        let part = |q: std::ops::Range<usize>, c: std::ops::Range<usize>| State {
            q: s.q[q.clone()].to_vec(),
            v: s.v[q.clone()].to_vec(),
            vdot: s.vdot[q.clone()].to_vec(),
            a: s.a[q].to_vec(),
            lambda: s.lambda[c].to_vec(),
            t: s.t,
            h: s.h,
            h_last: s.h_last,
            easy_steps: s.easy_steps,
        };
        let n = s.q.len();
        (part(0..nqa, 0..nca), part(nqa..n, nca..nca + ncb))
    }
}

/// [liquid; truck] coordinates and velocities, accelerations to be made consistent.
fn joined_state(system: &Joined, liquid: &State, truck: &State) -> State {
    let q = [liquid.q.as_slice(), &truck.q].concat();
    let v = [liquid.v.as_slice(), &truck.v].concat();
    State::new(truck.t, &q, &v, system.n_c())
}

/// One time grid: the smaller of the two internal steps, dividing the macro step;
/// the liquid's numerical damping; the truck's absolute position tolerance (its
/// coordinates grow along the road), relative 1e-10 for the liquid's; Jacobian reuse,
/// since nothing needs bitwise replay here; the exact LU and plain modified Newton,
/// which the vehicle's constraints need whatever the liquid's own solver uses.
fn joined_params(liquid: &Params, truck: &Params, macro_step: f64) -> Params {
    let h = liquid.h.min(truck.h).min(macro_step);
    Params {
        h,
        h_min: h / 1024.0,
        rho_inf: liquid.rho_inf,
        reuse_jacobian: true,
        landing: Landing::Even,
        linear_solver: LinearSolver::Lu,
        newton: NewtonParams {
            rtol: 1e-10,
            atol: truck.newton.atol,
            anderson_depth: 0,
            ..liquid.newton
        },
        ..*liquid
    }
}
