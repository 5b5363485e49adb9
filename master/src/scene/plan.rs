//! A scene resolved against its FMUs: what the run needs, every name checked.

use std::ops::Range;
use std::path::PathBuf;

use fmi2::description::BaseType;
use fmi2::import::Fmu;

use super::file::Coupling;
use super::Source;

/// A value for a parameter or an input's start, of the variable's base type.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Clone, Debug)]
pub struct Parameter {
    pub name: String,
    pub vr: u32,
    pub value: Value,
}

/// One FMU of the scene, loaded (unpacked, its library open), not yet instantiated.
#[derive(Debug)]
pub struct ParticipantSpec {
    pub name: String,
    pub fmu: Fmu,
    pub parameters: Vec<Parameter>,
}

/// A Real variable of one participant.
#[derive(Clone, Debug, PartialEq)]
pub struct Port {
    pub participant: usize,
    pub vr: u32,
    /// The FMU's name of the variable (`tank.a[2]`).
    pub name: String,
    /// Its 1-based index in ModelVariables (what ModelStructure refers to); for a
    /// derived signal, its source's (it depends on what the source depends on).
    pub index: usize,
    /// A derived signal ([`Plan::derived`] index): computed by the master, not read.
    pub derived: Option<usize>,
}

/// A virtual output computed by the master: `d/dt` of an FMU output (`[[derive]]`).
#[derive(Clone, Debug)]
pub struct Derived {
    /// The FMU it belongs to (that of its source).
    pub participant: usize,
    /// As the connection checks see it: an output, Real, with its unit; the value
    /// reference is the source's.
    pub var: fmi2::description::ScalarVariable,
    /// The output differentiated.
    pub base: Port,
    /// 1 or 2: of the backward difference.
    pub order: u8,
    /// Its value at the start time.
    pub initial: f64,
    /// Base units of `var`'s unit, when known (for the unit check).
    pub base_unit: Option<fmi2::description::BaseUnit>,
}

/// One connection, output to input.
#[derive(Clone, Debug)]
pub struct Link {
    pub from: Port,
    pub to: Port,
    /// The `[[connect]]` entry it came from (0-based).
    pub group: usize,
    pub unit: Option<String>,
    /// The source's nominal value (1 when not declared).
    pub nominal: f64,
}

/// A variable written to the CSV or plotted.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    pub participant: usize,
    pub base: BaseType,
    pub vr: u32,
    /// `instance.name`, the CSV column.
    pub label: String,
    /// Its unit in the modelDescription (Real variables that declare one).
    pub unit: Option<String>,
    /// A derived signal ([`Plan::derived`] index), not read from the FMU.
    pub derived: Option<usize>,
}

/// `[output] plot`: where the image goes and what it shows.
#[derive(Clone, Debug)]
pub struct PlotSpec {
    pub path: PathBuf,
    /// One panel each, top to bottom; none twice.
    pub probes: Vec<Probe>,
}

#[derive(Debug)]
pub struct Plan {
    pub source: Source,
    pub participants: Vec<ParticipantSpec>,
    pub links: Vec<Link>,
    /// `[[derive]]`, expanded: one per virtual output.
    pub derived: Vec<Derived>,
    pub probes: Vec<Probe>,
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub coupling: Coupling,
    /// Where `[coupling]` is, for errors about it.
    pub coupling_span: Option<Range<usize>>,
    /// `coupling.order` resolved to participant indices.
    pub order: Option<Vec<usize>>,
    pub csv: Option<PathBuf>,
    pub plot: Option<PlotSpec>,
    /// `[output] reference`, read.
    pub reference: Option<crate::output::Reference>,
    pub warnings: Vec<String>,
}

impl Plan {
    /// `instance.variable`.
    pub fn label(&self, port: &Port) -> String {
        format!("{}.{}", self.participants[port.participant].name, port.name)
    }

    /// An error about the `[coupling]` table.
    pub fn coupling_error(&self, field: &str, message: impl Into<String>) -> super::SceneError {
        match &self.coupling_span {
            Some(span) => self.source.error(span.clone(), field, message),
            None => super::SceneError { field: Some(field.into()), ..self.source.whole(message) },
        }
    }
}
