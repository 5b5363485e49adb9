//! Writes fluid.fmu's files from the variable table:
//!   fluid-fmu description              prints modelDescription.xml
//!   fluid-fmu package LIB.so OUT.fmu   writes the FMU archive around a built library

use std::process::ExitCode;

const TITLE: &str = "fluid.fmu: the tank-fluid body";
const INTRO: &str = include_str!("../../doc/intro.html");

fn main() -> ExitCode {
    // A handle the model looks up that its table lacks fails the FMU's build here.
    if let Err(e) = fluid::model::check_ports() {
        eprintln!("fluid-fmu: the model's variable handles: {e}");
        return ExitCode::FAILURE;
    }
    fmi2::package::tool_main(fluid::variables::info(), TITLE, INTRO)
}
