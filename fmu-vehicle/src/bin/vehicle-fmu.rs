//! Writes vehicle.fmu's files from the variable table:
//!   vehicle-fmu description              prints modelDescription.xml
//!   vehicle-fmu package LIB.so OUT.fmu   writes the FMU archive around a built library

use std::process::ExitCode;

const TITLE: &str = "vehicle.fmu: the vehicle carrying the tank";
const INTRO: &str = include_str!("../../doc/intro.html");

fn main() -> ExitCode {
    // A handle the model looks up that its table lacks fails the FMU's build here.
    if let Err(e) = vehicle::model::check_ports() {
        eprintln!("vehicle-fmu: the model's variable handles: {e}");
        return ExitCode::FAILURE;
    }
    fmi2::package::tool_main(vehicle::variables::info(), TITLE, INTRO)
}
