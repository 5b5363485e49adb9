//! The committed modelDescription/fluid.xml must be exactly what the variable table
//! generates, so that every interface change shows up in review.

use fmi2::description::to_xml;

#[test]
fn committed_fluid_xml_equals_the_generated_one() {
    let committed = include_str!("../../modelDescription/fluid.xml");
    let check = fmi2::package::check_committed_description(fluid::variables::info(), committed);
    if let Err(how) = check {
        panic!("{how}");
    }
}

/// Every variable the model reads or writes by name is in the table (the packaging
/// tool refuses to build the FMU otherwise).
#[test]
fn the_model_handles_resolve_from_the_table() {
    assert_eq!(fluid::model::check_ports(), Ok(()));
}

#[test]
fn guid_is_derived_from_the_interface() {
    let info = fluid::variables::info();
    let md = info.model_description();
    assert!(to_xml(&md).contains(&info.guid));
    assert_eq!(info.guid.len(), 38);
}
