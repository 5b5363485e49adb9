//! The variable table: a model declares each variable once, and the table derives from it
//! the value references, the get/set checks, the modelDescription.xml and the docs.

use std::collections::HashMap;

use crate::description::{
    BaseType, Causality, CoSimulation, DefaultExperiment, EnumerationType, Initial, LogCategory,
    ModelDescription, ModelStructure, ScalarVariable, Unit, Unknown, Variability, VariableType,
};

/// The type and range of a declared variable.
#[derive(Clone, Debug)]
pub enum VarType {
    Real {
        unit: &'static str,
        start: f64,
        min: Option<f64>,
        max: Option<f64>,
        /// Nominal magnitude (the scale a tool measures errors against), if declared.
        nominal: Option<f64>,
    },
    Integer {
        start: i32,
        min: Option<i32>,
        max: Option<i32>,
    },
    /// An enumeration of the model's `enumerations`, read and written as Integer.
    Enumeration {
        type_name: &'static str,
        start: i32,
    },
    Boolean {
        start: bool,
    },
    /// A String (a file name, say): its value is copied in at fmi2SetString.
    String {
        start: &'static str,
    },
}

/// Which variables an output or calculated parameter depends on (ModelStructure).
#[derive(Clone, Debug)]
pub enum Depends {
    /// Depends on no input: the `dependencies` list is empty.
    Nothing,
    /// Depends on these variables (by name), and on no other.
    On(Vec<&'static str>),
}

/// One row of the table.
#[derive(Clone, Debug)]
pub struct Var {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub ty: VarType,
    /// Used for outputs and calculated parameters only.
    pub depends: Depends,
}

impl Var {
    fn base(&self) -> BaseType {
        match self.ty {
            VarType::Real { .. } => BaseType::Real,
            VarType::Integer { .. } | VarType::Enumeration { .. } => BaseType::Integer,
            VarType::Boolean { .. } => BaseType::Boolean,
            VarType::String { .. } => BaseType::String,
        }
    }

    /// The `initial` attribute implied by causality (FMI 2.0 Table on p. 49), written out.
    fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
            Causality::Input | Causality::Independent | Causality::Local => None,
        }
    }

    fn has_start(&self) -> bool {
        self.initial() != Some(Initial::Calculated)
    }
}

/// A resolved table entry: the declaration, its value reference and 1-based index.
#[derive(Clone, Debug)]
pub struct Entry {
    pub var: Var,
    pub vr: u32,
    pub index: usize,
}

/// The model's variables with value references assigned per base type, in declaration order.
#[derive(Debug)]
pub struct VariableTable {
    entries: Vec<Entry>,
    by_base: HashMap<BaseType, Vec<usize>>,
    by_name: HashMap<&'static str, usize>,
}

impl VariableTable {
    /// Builds the table; fails on a repeated name or a dependency on an unknown name.
    pub fn new(vars: Vec<Var>) -> Result<VariableTable, String> {
        let mut entries = Vec::with_capacity(vars.len());
        let mut by_base: HashMap<BaseType, Vec<usize>> = HashMap::new();
        let mut by_name = HashMap::new();
        for (i, var) in vars.into_iter().enumerate() {
            if by_name.insert(var.name, i).is_some() {
                return Err(format!("variable '{}' declared twice", var.name));
            }
            let list = by_base.entry(var.base()).or_default();
            entries.push(Entry { vr: list.len() as u32, index: i + 1, var });
            list.push(i);
        }
        for e in &entries {
            if let VarType::Real { unit, .. } = e.var.ty {
                if !unit.is_empty() && Unit::si(unit).is_none() {
                    return Err(format!(
                        "'{}' has unit '{unit}', which is not in SI_UNITS",
                        e.var.name
                    ));
                }
            }
        }
        let table = VariableTable { entries, by_base, by_name };
        for e in &table.entries {
            if let Depends::On(names) = &e.var.depends {
                for n in names {
                    if !table.by_name.contains_key(n) {
                        return Err(format!("'{}' depends on unknown variable '{n}'", e.var.name));
                    }
                }
            }
        }
        Ok(table)
    }

    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// The Real parameters declared without a min or a max: each model's tests ask for
    /// none, so that every parameter states the range of what the model represents.
    pub fn unbounded_real_parameters(&self) -> Vec<&'static str> {
        let unbounded = |e: &&Entry| match e.var.ty {
            VarType::Real { min, max, .. } => min.is_none() || max.is_none(),
            _ => false,
        };
        let parameters = self.entries.iter().filter(|e| e.var.causality == Causality::Parameter);
        parameters.filter(unbounded).map(|e| e.var.name).collect()
    }

    /// The unit definitions of the Real variables, in order of first use.
    pub fn units(&self) -> Vec<Unit> {
        let mut names: Vec<&str> = Vec::new();
        for e in &self.entries {
            if let VarType::Real { unit, .. } = e.var.ty {
                if !unit.is_empty() && !names.contains(&unit) {
                    names.push(unit);
                }
            }
        }
        names.into_iter().map(|n| Unit::si(n).expect("checked by VariableTable::new")).collect()
    }

    /// Number of variables of a base type (= the size of its value array).
    pub fn count(&self, base: BaseType) -> usize {
        self.by_base.get(&base).map_or(0, Vec::len)
    }

    /// The entry of a value reference of a base type.
    pub fn get(&self, base: BaseType, vr: u32) -> Option<&Entry> {
        let i = *self.by_base.get(&base)?.get(vr as usize)?;
        Some(&self.entries[i])
    }

    pub fn by_name(&self, name: &str) -> Option<&Entry> {
        self.by_name.get(name).map(|&i| &self.entries[i])
    }

    /// The value reference of a Real variable; panics on an unknown name (for tests: a
    /// model resolves its handles with [`VariableTable::find_real`], and its packaging
    /// tool refuses to build the FMU when one is missing).
    pub fn real_vr(&self, name: &str) -> u32 {
        self.find_real(name).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The value reference of an Integer or Enumeration variable (panics as `real_vr`).
    pub fn integer_vr(&self, name: &str) -> u32 {
        self.find_integer(name).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The value reference of a Boolean variable (panics as `real_vr`).
    pub fn boolean_vr(&self, name: &str) -> u32 {
        self.find_boolean(name).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The value reference of a variable of base type `base`, or an error naming it.
    fn find(&self, name: &str, base: BaseType) -> Result<u32, String> {
        match self.by_name(name) {
            Some(e) if e.var.base() == base => Ok(e.vr),
            _ => Err(format!("no {base:?} variable '{name}' in the table")),
        }
    }

    /// The value reference of a Real variable, or an error naming the missing one.
    pub fn find_real(&self, name: &str) -> Result<u32, String> {
        self.find(name, BaseType::Real)
    }

    /// The value reference of an Integer or Enumeration variable, or an error.
    pub fn find_integer(&self, name: &str) -> Result<u32, String> {
        self.find(name, BaseType::Integer)
    }

    /// The value reference of a Boolean variable, or an error.
    pub fn find_boolean(&self, name: &str) -> Result<u32, String> {
        self.find(name, BaseType::Boolean)
    }

    /// The value reference of a String variable, or an error.
    pub fn find_string(&self, name: &str) -> Result<u32, String> {
        self.find(name, BaseType::String)
    }

    /// The value references of the Real variables `{prefix}[1]` .. `{prefix}[N]`.
    pub fn find_real_vector<const N: usize>(&self, prefix: &str) -> Result<[u32; N], String> {
        let mut vrs = [0; N];
        for (i, vr) in vrs.iter_mut().enumerate() {
            *vr = self.find_real(&format!("{prefix}[{}]", i + 1))?;
        }
        Ok(vrs)
    }

    fn scalar_variable(&self, e: &Entry) -> ScalarVariable {
        let v = &e.var;
        let start = v.has_start();
        let kind = match &v.ty {
            VarType::Real { unit, start: s, min, max, nominal } => VariableType::Real {
                declared_type: None,
                unit: (!unit.is_empty()).then(|| unit.to_string()),
                start: start.then_some(*s),
                min: *min,
                max: *max,
                nominal: *nominal,
                derivative: None,
            },
            VarType::Integer { start: s, min, max } => {
                VariableType::Integer { start: start.then_some(*s), min: *min, max: *max }
            }
            VarType::Enumeration { type_name, start: s } => VariableType::Enumeration {
                declared_type: type_name.to_string(),
                start: start.then_some(*s),
            },
            VarType::Boolean { start: s } => VariableType::Boolean { start: start.then_some(*s) },
            VarType::String { start: s } => {
                VariableType::String { start: start.then(|| s.to_string()) }
            }
        };
        ScalarVariable {
            name: v.name.to_string(),
            value_reference: e.vr,
            description: v.description.to_string(),
            causality: v.causality,
            variability: v.variability,
            initial: v.initial(),
            can_handle_multiple_set_per_time_instant: None,
            kind,
        }
    }

    fn dependencies(&self, e: &Entry) -> Vec<usize> {
        match &e.var.depends {
            Depends::Nothing => Vec::new(),
            Depends::On(names) => {
                let mut list: Vec<usize> = names.iter().map(|n| self.by_name[n] + 1).collect();
                list.sort_unstable();
                list
            }
        }
    }

    /// Outputs in index order, and the initial unknowns of Co-Simulation (outputs and
    /// calculated parameters, FMI 2.0 p. 60), each with its dependencies. During
    /// initialization an output also depends on the parameters (its start follows from
    /// them), so an initial unknown lists its declared dependencies plus every parameter:
    /// a superset is correct, a missing dependency would not be.
    fn model_structure(&self) -> ModelStructure {
        let unknown =
            |e: &Entry| Unknown { index: e.index, dependencies: Some(self.dependencies(e)) };
        let outputs = self
            .entries
            .iter()
            .filter(|e| e.var.causality == Causality::Output)
            .map(unknown)
            .collect();
        let parameters: Vec<usize> = self
            .entries
            .iter()
            .filter(|e| e.var.causality == Causality::Parameter)
            .map(|e| e.index)
            .collect();
        let initial_unknowns = self
            .entries
            .iter()
            .filter(|e| {
                matches!(e.var.causality, Causality::Output | Causality::CalculatedParameter)
            })
            .map(|e| {
                let mut deps = self.dependencies(e);
                if e.var.causality == Causality::Output {
                    deps.extend(&parameters);
                    deps.sort_unstable();
                    deps.dedup();
                }
                Unknown { index: e.index, dependencies: Some(deps) }
            })
            .collect();
        ModelStructure { outputs, derivatives: Vec::new(), initial_unknowns }
    }
}

/// What a model supports beyond the basic Co-Simulation calls. Everything is off by
/// default: a model opts in to what it really does.
#[derive(Clone, Debug, Default)]
pub struct Capabilities {
    pub variable_step_size: bool,
    pub interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub get_set_state: bool,
    pub serialize_state: bool,
    pub directional_derivatives: bool,
}

/// The log categories every instance offers (declared in the model description).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard (a smaller step may succeed)"),
    ("logStatusError", "Calls that return fmi2Error or fmi2Fatal (always logged)"),
    ("logCalls", "Every call of the FMI API, with its arguments"),
    ("logModel", "Messages of the model: solver statistics, adapted step sizes"),
];

/// Everything static about a model: identity, capabilities, units, variables.
#[derive(Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub enumerations: Vec<EnumerationType>,
    pub default_experiment: DefaultExperiment,
    pub capabilities: Capabilities,
    pub variables: VariableTable,
    /// Derived from the interface: see [`ModelInfo::new`].
    pub guid: String,
}

impl ModelInfo {
    /// Completes the info by computing its GUID as a hash of the rest of the model
    /// description, so that the GUID changes exactly when the interface does.
    pub fn new(mut info: ModelInfo) -> ModelInfo {
        info.guid.clear();
        let text = crate::description::to_xml(&info.model_description());
        info.guid = guid_of(&text);
        info
    }

    pub fn model_description(&self) -> ModelDescription {
        let caps = &self.capabilities;
        let t = &self.variables;
        ModelDescription {
            model_name: self.model_name.to_string(),
            guid: self.guid.clone(),
            description: self.description.to_string(),
            author: "tankslosh".to_string(),
            version: self.version.to_string(),
            generation_tool: format!("tankslosh fmi2 {}", env!("CARGO_PKG_VERSION")),
            variable_naming_convention_structured: true,
            co_simulation: Some(CoSimulation {
                model_identifier: self.model_identifier.to_string(),
                can_handle_variable_communication_step_size: caps.variable_step_size,
                can_interpolate_inputs: caps.interpolate_inputs,
                max_output_derivative_order: caps.max_output_derivative_order,
                can_get_and_set_fmu_state: caps.get_set_state,
                can_serialize_fmu_state: caps.serialize_state,
                provides_directional_derivative: caps.directional_derivatives,
                ..CoSimulation::default()
            }),
            model_exchange_identifier: None,
            units: self.variables.units(),
            enumerations: self.enumerations.clone(),
            log_categories: LOG_CATEGORIES
                .iter()
                .map(|(n, d)| LogCategory { name: n.to_string(), description: d.to_string() })
                .collect(),
            default_experiment: Some(self.default_experiment.clone()),
            variables: t.entries.iter().map(|e| t.scalar_variable(e)).collect(),
            model_structure: t.model_structure(),
        }
    }
}

/// A GUID-formatted 128-bit FNV-1a hash of `text` (stable across platforms and builds).
fn guid_of(text: &str) -> String {
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    for b in text.bytes() {
        h ^= b as u128;
        h = h.wrapping_mul(PRIME);
    }
    let hex = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn real(name: &'static str, causality: Causality) -> Var {
        Var {
            name,
            description: "",
            causality,
            variability: if causality == Causality::Parameter {
                Variability::Fixed
            } else {
                Variability::Continuous
            },
            ty: VarType::Real { unit: "", start: 0.0, min: None, max: None, nominal: None },
            depends: Depends::Nothing,
        }
    }

    #[test]
    fn value_references_count_per_base_type() {
        let mut flag = real("flag", Causality::Parameter);
        flag.ty = VarType::Boolean { start: false };
        let t = VariableTable::new(vec![
            real("a", Causality::Input),
            flag,
            real("b", Causality::Output),
        ])
        .unwrap();
        assert_eq!(t.real_vr("a"), 0);
        assert_eq!(t.real_vr("b"), 1);
        assert_eq!(t.by_name("flag").unwrap().vr, 0);
        assert_eq!(t.count(BaseType::Real), 2);
        assert_eq!(t.get(BaseType::Real, 1).unwrap().var.name, "b");
        assert!(t.get(BaseType::Real, 2).is_none());
    }

    #[test]
    fn unknown_dependency_and_repeated_name_are_rejected() {
        let mut y = real("y", Causality::Output);
        y.depends = Depends::On(vec!["nope"]);
        assert!(VariableTable::new(vec![y]).unwrap_err().contains("nope"));
        let e = VariableTable::new(vec![real("x", Causality::Input), real("x", Causality::Input)]);
        assert!(e.unwrap_err().contains("twice"));
    }

    #[test]
    fn units_follow_from_the_variables_and_unknown_ones_are_refused() {
        let mut speed = real("v", Causality::Input);
        speed.ty = VarType::Real { unit: "m/s", start: 0.0, min: None, max: None, nominal: None };
        let mut again = real("w", Causality::Output);
        again.ty = speed.ty.clone();
        let t = VariableTable::new(vec![speed, again, real("plain", Causality::Input)]).unwrap();
        assert_eq!(t.units(), vec![Unit::si("m/s").unwrap()]);
        let mut odd = real("x", Causality::Input);
        odd.ty = VarType::Real { unit: "furlong", start: 0.0, min: None, max: None, nominal: None };
        assert!(VariableTable::new(vec![odd]).unwrap_err().contains("furlong"));
    }

    #[test]
    fn guid_is_stable_and_sensitive() {
        assert_eq!(guid_of("abc"), guid_of("abc"));
        assert_ne!(guid_of("abc"), guid_of("abd"));
        assert_eq!(guid_of("").len(), 38);
    }

    /// A Real parameter lacking min or max is named; bounded ones, an unbounded input
    /// and a non-Real parameter are not.
    #[test]
    fn unbounded_real_parameters_are_named() {
        let vars = vec![
            Var::parameter("bounded", "", "", 1.0).range(Some(0.0), Some(2.0)),
            Var::parameter("open", "", "", 1.0).range(Some(0.0), None),
            Var::parameter("free", "", "", 1.0),
            Var::input("u", "", "", 0.0),
            Var::enumeration("kind", "", "Kind", 1),
        ];
        let table = VariableTable::new(vars).unwrap();
        assert_eq!(table.unbounded_real_parameters(), ["open", "free"]);
    }
}
