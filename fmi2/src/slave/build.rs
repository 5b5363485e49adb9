//! Constructors for the rows of a variable table and for units and enumerations, so a
//! model's table reads as a list of declarations.

use super::table::{Depends, Var, VarType};
use crate::description::{BaseUnit, Causality, EnumerationType, Unit, Variability};

/// The component names of a 3-vector port.
pub const AXES: [&str; 3] = ["x", "y", "z"];

/// A name made at run time for a table that lives for the whole process (tables are
/// built once, in a `OnceLock`), so the few bytes are never freed.
pub fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

fn real(
    name: &'static str,
    description: &'static str,
    causality: Causality,
    variability: Variability,
    unit: &'static str,
    start: f64,
    depends: Depends,
) -> Var {
    Var {
        name,
        description,
        causality,
        variability,
        ty: VarType::Real { unit, start, min: None, max: None, nominal: None },
        depends,
    }
}

/// A parameter fixed after instantiation, of any type.
fn fixed_parameter(name: &'static str, description: &'static str, ty: VarType) -> Var {
    Var {
        name,
        description,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        ty,
        depends: Depends::Nothing,
    }
}

impl Var {
    /// A fixed Real parameter without bounds (add them with [`Var::range`]).
    pub fn parameter(
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        start: f64,
    ) -> Var {
        real(
            name,
            description,
            Causality::Parameter,
            Variability::Fixed,
            unit,
            start,
            Depends::Nothing,
        )
    }

    /// A fixed Enumeration parameter of the declared type `type_name`.
    pub fn enumeration(
        name: &'static str,
        description: &'static str,
        type_name: &'static str,
        start: i32,
    ) -> Var {
        fixed_parameter(name, description, VarType::Enumeration { type_name, start })
    }

    /// A fixed String parameter (a file name, say).
    pub fn string_parameter(
        name: &'static str,
        description: &'static str,
        start: &'static str,
    ) -> Var {
        fixed_parameter(name, description, VarType::String { start })
    }

    /// A continuous Real input.
    pub fn input(
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        start: f64,
    ) -> Var {
        real(
            name,
            description,
            Causality::Input,
            Variability::Continuous,
            unit,
            start,
            Depends::Nothing,
        )
    }

    /// A continuous Real output with the inputs it depends on directly.
    pub fn output(
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        depends: Depends,
    ) -> Var {
        real(name, description, Causality::Output, Variability::Continuous, unit, 0.0, depends)
    }

    /// A fixed Real calculated parameter with the parameters it follows from.
    pub fn calculated_parameter(
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        depends: Depends,
    ) -> Var {
        real(
            name,
            description,
            Causality::CalculatedParameter,
            Variability::Fixed,
            unit,
            0.0,
            depends,
        )
    }

    /// The same variable with declared bounds (Real only).
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Var {
        if let VarType::Real { min: lo, max: hi, .. } = &mut self.ty {
            (*lo, *hi) = (min, max);
        }
        self
    }

    /// The same variable with a declared nominal magnitude (Real only): the scale a
    /// master measures its convergence against when the value itself is near zero.
    pub fn nominal(mut self, value: f64) -> Var {
        if let VarType::Real { nominal, .. } = &mut self.ty {
            *nominal = Some(value);
        }
        self
    }

    /// The three components `prefix[1..3]` of a vector port, described as
    /// "`what`, x component" and so on; `make(name, description, i)` builds each.
    pub fn vector(
        prefix: &str,
        what: &str,
        make: impl Fn(&'static str, &'static str, usize) -> Var,
    ) -> Vec<Var> {
        AXES.iter()
            .enumerate()
            .map(|(i, axis)| {
                let name = leak(format!("{prefix}[{}]", i + 1));
                make(name, leak(format!("{what}, {axis} component")), i)
            })
            .collect()
    }
}

/// The SI units our variables use, by name: (name, kg, m, s, rad exponents). A model
/// names units on its variables only; the UnitDefinitions follow from this table.
const SI_UNITS: &[(&str, i32, i32, i32, i32)] = &[
    ("s", 0, 0, 1, 0),
    ("Hz", 0, 0, -1, 0),
    ("m", 0, 1, 0, 0),
    ("m2", 0, 2, 0, 0),
    ("m3", 0, 3, 0, 0),
    ("m/s", 0, 1, -1, 0),
    ("m/s2", 0, 1, -2, 0),
    ("rad", 0, 0, 0, 1),
    ("rad/s", 0, 0, -1, 1),
    ("rad/s2", 0, 0, -2, 1),
    ("kg", 1, 0, 0, 0),
    ("kg/m3", 1, -3, 0, 0),
    ("kg.m", 1, 1, 0, 0),
    ("kg.m2", 1, 2, 0, 0),
    ("N", 1, 1, -2, 0),
    ("N.m", 1, 2, -2, 0),
    ("N/m", 1, 0, -2, 0),
    ("N.s/m", 1, 0, -1, 0),
    ("J", 1, 2, -2, 0),
    ("W", 1, 2, -3, 0),
    ("Pa", 1, -1, -2, 0),
    ("Pa.s", 1, -1, -1, 0),
];

impl Unit {
    /// The SI unit of this name from [`SI_UNITS`], factor 1, offset 0.
    pub fn si(name: &str) -> Option<Unit> {
        let &(_, kg, m, s, rad) = SI_UNITS.iter().find(|u| u.0 == name)?;
        Some(Unit {
            name: name.into(),
            base: Some(BaseUnit { kg, m, s, rad, factor: 1.0, ..BaseUnit::default() }),
        })
    }
}

impl EnumerationType {
    /// An enumeration type from (item name, value, description) triples.
    pub fn new(name: &str, description: &str, items: &[(&str, i32, &str)]) -> EnumerationType {
        EnumerationType {
            name: name.into(),
            description: description.into(),
            items: items.iter().map(|(n, v, d)| (n.to_string(), *v, d.to_string())).collect(),
        }
    }
}
