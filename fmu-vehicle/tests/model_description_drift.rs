//! The committed modelDescription/vehicle.xml must be exactly what the variable table
//! generates, so that every interface change shows up in review.

use fmi2::description::to_xml;

#[test]
fn committed_vehicle_xml_equals_the_generated_one() {
    let committed = include_str!("../../modelDescription/vehicle.xml");
    let check = fmi2::package::check_committed_description(vehicle::variables::info(), committed);
    if let Err(how) = check {
        panic!("{how}");
    }
}

/// Every variable the model reads or writes by name is in the table (the packaging
/// tool refuses to build the FMU otherwise).
#[test]
fn the_model_handles_resolve_from_the_table() {
    assert_eq!(vehicle::model::check_ports(), Ok(()));
}

#[test]
fn guid_is_derived_from_the_interface() {
    let info = vehicle::variables::info();
    let md = info.model_description();
    assert!(to_xml(&md).contains(&info.guid));
    assert_eq!(info.guid.len(), 38);
}

#[test]
fn the_description_parses_back_with_the_ports_of_design_md() {
    let xml = to_xml(&vehicle::variables::info().model_description());
    let md = fmi2::description::from_xml(&xml).expect("our own description parses");
    let causality = |name: &str| {
        md.variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.causality.as_str())
            .unwrap_or("missing")
    };
    for (prefix, n, c) in [
        ("tank.r", 3, "output"),
        ("tank.q", 4, "output"),
        ("tank.v", 3, "output"),
        ("tank.w", 3, "output"),
        ("tank.a", 3, "output"),
        ("tank.dw", 3, "output"),
        ("wrench.f", 3, "input"),
        ("wrench.t", 3, "input"),
    ] {
        for i in 1..=n {
            assert_eq!(causality(&format!("{prefix}[{i}]")), c, "{prefix}[{i}]");
        }
    }
}
