//! vehicle.fmu's model behind the FMI layer: the `vehicle` parameter selects the
//! spring tank ([`spring_tank`]) or the thesis truck ([`truck`]); each reads its
//! parameters and inputs from the value arrays (by value references resolved once
//! from the table, [`ports`]), integrates with the shared generalized-alpha
//! integrator and writes the tank's motion.

mod impulse;
mod ports;
mod spring_tank;
#[cfg(test)]
mod tests;
mod truck;
#[cfg(test)]
mod truck_tests;
mod validity;

use fmi2::slave::{
    Derivative, InputDerivatives, Model, ModelError, ModelInfo, StateError, StateReader,
    StateWriter, Step, Values,
};

use crate::variables::{self, VEHICLE_SPRING_TANK, VEHICLE_TRUCK};
pub use ports::check_ports;
use ports::{invalid, ports};
use spring_tank::SpringTankRun;
pub use truck::TruckParts;
use truck::TruckRun;

/// A configured vehicle in motion.
#[derive(Clone, Debug)]
enum Run {
    SpringTank(Box<SpringTankRun>),
    Truck(Box<TruckRun>),
}

impl Run {
    fn from(values: &Values) -> Result<Run, ModelError> {
        match values.integer[ports().vehicle as usize] {
            VEHICLE_SPRING_TANK => Ok(Run::SpringTank(Box::new(SpringTankRun::from(values)?))),
            VEHICLE_TRUCK => Ok(Run::Truck(Box::new(TruckRun::from(values)?))),
            other => Err(invalid(format!("vehicle = {other} is not a Vehicle"))),
        }
    }

    fn initialize(&mut self, values: &Values) -> Result<(), ModelError> {
        match self {
            Run::SpringTank(r) => {
                impulse::refuse_impulse(values, "vehicle = spring_tank")?;
                r.initialize(values)
            }
            Run::Truck(r) => r.initialize(values),
        }
    }

    fn step(&mut self, values: &Values, step: &Step) -> Result<(), ModelError> {
        match self {
            Run::SpringTank(r) => {
                impulse::refuse_impulse(values, "vehicle = spring_tank")?;
                r.step(values, step)
            }
            Run::Truck(r) => r.step(values, step),
        }
    }

    fn write_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        match self {
            Run::SpringTank(r) => r.write_outputs(values),
            Run::Truck(r) => r.write_outputs(values),
        }
    }
}

/// The vehicle of vehicle.fmu.
#[derive(Clone, Debug, Default)]
pub struct VehicleModel {
    run: Option<Run>,
}

impl VehicleModel {
    fn run(&self) -> Result<&Run, ModelError> {
        self.run.as_ref().ok_or_else(|| invalid("model used before configuration"))
    }

    fn run_mut(&mut self) -> Result<&mut Run, ModelError> {
        self.run.as_mut().ok_or_else(|| invalid("model used before configuration"))
    }

    /// The truck's parts after initialization, for a solve outside the FMU (the
    /// master's monolithic mode); None for another vehicle or before configuration.
    pub fn truck_parts(&self) -> Option<TruckParts> {
        match &self.run {
            Some(Run::Truck(r)) => Some(r.parts()),
            _ => None,
        }
    }

    /// The truck's outputs at `state` (on the maneuver's clock) into `values`.
    pub fn write_truck_outputs(
        &mut self,
        state: &dynamics::State,
        values: &mut Values,
    ) -> Result<(), ModelError> {
        match &mut self.run {
            Some(Run::Truck(r)) => r.write_outputs_at(state, values),
            _ => Err(invalid("write_truck_outputs: the vehicle is not the truck")),
        }
    }
}

/// State format: a flag byte (0 unconfigured, 1 spring tank, 2 truck), then the run's.
const STATE_SPRING_TANK: u8 = 1;
const STATE_TRUCK: u8 = 2;

impl Model for VehicleModel {
    fn info() -> &'static ModelInfo {
        variables::info()
    }

    fn new(_values: &Values) -> Self {
        VehicleModel::default()
    }

    /// Only called before the first step: every parameter is fixed, and inputs set
    /// after initialization do not reconfigure.
    fn configure(&mut self, values: &Values) -> Result<(), ModelError> {
        self.run = Some(Run::from(values)?);
        Ok(())
    }

    fn calculate(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let run = self.run_mut()?;
        run.initialize(values)?;
        run.write_outputs(values)
    }

    fn do_step(&mut self, values: &mut Values, step: &Step) -> Result<(), ModelError> {
        let run = self.run_mut()?;
        run.step(values, step)?;
        run.write_outputs(values)
    }

    fn finished(&self) -> Option<String> {
        match &self.run {
            Some(Run::Truck(r)) => r.finished(),
            _ => None,
        }
    }

    fn take_warnings(&mut self) -> Vec<String> {
        match &mut self.run {
            Some(Run::Truck(r)) => r.take_warnings(),
            _ => Vec::new(),
        }
    }

    fn directional_derivative(
        &mut self,
        values: &Values,
        d: &Derivative,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        match self.run()? {
            Run::SpringTank(r) => {
                r.directional_derivative(d, out);
                Ok(())
            }
            Run::Truck(r) => r.directional_derivative(values, d, out),
        }
    }

    fn output_derivatives(
        &mut self,
        values: &Values,
        inputs: &InputDerivatives,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        match self.run()? {
            Run::SpringTank(r) => {
                r.output_derivatives(inputs, vrs, orders, out);
                Ok(())
            }
            Run::Truck(r) => r.output_derivatives(values, inputs, vrs, orders, out),
        }
    }

    fn write_state(&self, w: &mut StateWriter) {
        match &self.run {
            None => w.u8(0),
            Some(Run::SpringTank(r)) => {
                w.u8(STATE_SPRING_TANK);
                r.write_state(w);
            }
            Some(Run::Truck(r)) => {
                w.u8(STATE_TRUCK);
                r.write_state(w);
            }
        }
    }

    fn read_state(&mut self, r: &mut StateReader, values: &Values) -> Result<(), StateError> {
        self.run = match r.u8()? {
            0 => None,
            STATE_SPRING_TANK => {
                Some(Run::SpringTank(Box::new(SpringTankRun::read_state(r, values)?)))
            }
            STATE_TRUCK => Some(Run::Truck(Box::new(TruckRun::read_state(r, values)?))),
            b => return Err(StateError::Invalid(format!("model flag {b}"))),
        };
        Ok(())
    }
}

#[cfg(feature = "export")]
fmi2::export_fmu!(crate::model::VehicleModel);
