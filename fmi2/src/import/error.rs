//! Errors of the import side. Each carries what a user needs to act: the archive and
//! entry, the library and symbol, or the instance, function, status and the last log lines.

use std::fmt::Write as _;
use std::io;
use std::path::PathBuf;

use crate::description::ReadError;
use crate::types::Status;

use super::callbacks::LogRecord;

#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("cannot read FMU archive {archive}: {source}")]
    Archive { archive: PathBuf, source: io::Error },
    #[error("{archive} is not a valid zip archive: {source}")]
    Zip { archive: PathBuf, source: zip::result::ZipError },
    #[error("{archive}: refused entry {entry:?}: {reason}")]
    UnsafeEntry { archive: PathBuf, entry: String, reason: String },
    #[error("{archive}: cannot unpack entry {entry:?}: {source}")]
    Unpack { archive: PathBuf, entry: String, source: io::Error },
    #[error("{archive} has several entries of the same name: which copy is meant is ambiguous, so it is refused")]
    DuplicateEntries { archive: PathBuf },
    #[error("{archive} has {entries} entries, more than the limit of {limit}")]
    TooManyEntries { archive: PathBuf, entries: usize, limit: usize },
    #[error("{archive}: cannot read {entry}: {source}")]
    MissingEntry { archive: PathBuf, entry: &'static str, source: io::Error },
    /// Boxed: the reader's error (which line, which field) is most of this enum's size
    /// otherwise, and every import call returns the enum (clippy's result_large_err).
    #[error("{archive}: modelDescription.xml: {source}")]
    Description { archive: PathBuf, source: Box<ReadError> },
    #[error(
        "{archive}: model {model:?} does not support Co-Simulation (no <CoSimulation> element)"
    )]
    NotCoSimulation { archive: PathBuf, model: String },
    #[error("{archive}: modelIdentifier {identifier:?} is not a C identifier (letters, digits and '_', not starting with a digit), as FMI 2.0 requires: it names the library and its functions")]
    ModelIdentifier { archive: PathBuf, identifier: String },
    #[error("{archive}: no binary {expected} for this platform")]
    NoBinary { archive: PathBuf, expected: String },
    /// `reason`: the dynamic loader's own message (dlerror), with a hint where it
    /// points at a known cause.
    #[error("cannot load {library}: {reason}")]
    Load { library: PathBuf, reason: String },
    #[error("{library} does not export {symbol}, which FMI 2.0 Co-Simulation requires")]
    MissingSymbol { library: PathBuf, symbol: &'static str },
    #[error("{library}: {function} returned {found:?}, expected {expected:?}")]
    Version { library: PathBuf, function: &'static str, found: String, expected: &'static str },
    #[error(
        "model {model:?} declares canBeInstantiatedOnlyOncePerProcess and already has an instance"
    )]
    OnlyOnce { model: String },
    #[error("{instance}: fmi2Instantiate returned NULL{}", tail(.log))]
    Instantiate { instance: String, log: Vec<LogRecord> },
    #[error(
        "{instance}: {function} not available: the modelDescription does not declare {capability}"
    )]
    Unsupported { instance: String, function: &'static str, capability: &'static str },
    /// A call refused before reaching the FMU (wrong lengths, a NUL in a string), or a
    /// result that breaks the standard (a NULL state after fmi2OK).
    #[error("{instance}: {function}: {reason}")]
    Call { instance: String, function: &'static str, reason: String },
    #[error("{instance}: {function} returned fmi2Discard{}", tail(.log))]
    Discard { instance: String, function: &'static str, log: Vec<LogRecord> },
    #[error("{instance}: {function} returned {}{}", .status.name(), tail(.log))]
    Fmu { instance: String, function: &'static str, status: Status, log: Vec<LogRecord> },
    #[error(
        "{instance}: {function} returned fmi2Pending, but asynchronous doStep is not used here"
    )]
    Pending { instance: String, function: &'static str },
    #[error("{instance}: {function} not called: the FMU reported fmi2Fatal earlier, so no FMI function may be called")]
    Dead { instance: String, function: &'static str },
    #[error("{instance}: {function}: the FMU state belongs to instance {owner}")]
    ForeignState { instance: String, function: &'static str, owner: String },
}

/// The last log lines of an instance, appended to an error message.
fn tail(log: &[LogRecord]) -> String {
    let mut s = String::new();
    for r in log {
        let _ = write!(s, "\n  [{} {}] {}", r.status.name(), r.category, r.message);
    }
    s
}
