//! A loaded FMU: its unpacked folder, its modelDescription and its library.

use std::ffi::{c_int, CString};
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use crate::description::{from_xml, BaseType, CoSimulation, ModelDescription};
use crate::types::{fmi2Boolean, Type};

use super::archive::{unpack, Limits, UnpackedDir};
use super::callbacks::{callbacks, LogSink};
use super::instance::{Component, Instance};
use super::library::{binary_path, Library};
use super::ImportError;

/// What every instance of an FMU shares, and keeps alive while it exists.
pub(crate) struct Shared {
    pub description: ModelDescription,
    pub archive: PathBuf,
    /// Never unloaded ([`Library`]); its file is deleted with `dir` (the mapping stays).
    pub lib: Library,
    pub dir: UnpackedDir,
    pub resource_uri: String,
    /// Live instances, for canBeInstantiatedOnlyOncePerProcess.
    pub instances: AtomicUsize,
}

impl Shared {
    pub fn co_simulation(&self) -> &CoSimulation {
        self.description.co_simulation.as_ref().expect("checked by Fmu::load")
    }
}

/// An FMI 2.0 Co-Simulation FMU, unpacked and loaded. `Send + Sync`: instances may be
/// created from any thread. Its temporary folder and library live as long as the last of
/// the `Fmu` and its instances.
pub struct Fmu {
    shared: Arc<Shared>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let model = &self.shared.description.model_name;
        f.debug_struct("Fmu").field("model", model).field("archive", &self.shared.archive).finish()
    }
}

/// The number of log records an error carries.
pub(crate) const LOG_TAIL: usize = 5;

impl Fmu {
    /// Unpacks the .fmu at `path` (see [`Limits`] for what is refused), reads its
    /// modelDescription.xml and loads `binaries/<platform>/<modelIdentifier>` of its
    /// Co-Simulation interface.
    ///
    /// Loading runs native code of the FMU: load only FMUs you trust as you would trust a
    /// program.
    pub fn load(path: impl AsRef<Path>) -> Result<Fmu, ImportError> {
        let archive = path.as_ref().to_path_buf();
        let dir = unpack(&archive, &Limits::default())?;
        let description = read_description(&archive, dir.path())?;
        let Some(cs) = &description.co_simulation else {
            return Err(ImportError::NotCoSimulation { archive, model: description.model_name });
        };
        check_model_identifier(&archive, &cs.model_identifier)?;
        let library = binary_path(dir.path(), &cs.model_identifier);
        if !library.is_file() {
            let expected =
                library.strip_prefix(dir.path()).unwrap_or(&library).display().to_string();
            return Err(ImportError::NoBinary { archive, expected });
        }
        check_inside(&archive, dir.path(), &library)?;
        // SAFETY: the FMU is trusted native code (see above).
        let lib = unsafe { Library::load(&library, cs)? };
        let resource_uri = file_uri(&dir.path().join("resources"));
        let shared =
            Shared { description, archive, lib, dir, resource_uri, instances: AtomicUsize::new(0) };
        Ok(Fmu { shared: Arc::new(shared) })
    }

    pub fn description(&self) -> &ModelDescription {
        &self.shared.description
    }

    /// The .fmu file it was loaded from.
    pub fn archive(&self) -> &Path {
        &self.shared.archive
    }

    /// The folder the FMU was unpacked into (deleted when the FMU and its instances are).
    pub fn dir(&self) -> &Path {
        self.shared.dir.path()
    }

    /// The base type and value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> Option<(BaseType, u32)> {
        vr(&self.shared.description, name)
    }

    /// Creates a Co-Simulation instance (not visible: no GUI, no interaction) with the GUID
    /// of the modelDescription. `logging_on` asks the FMU to log; its messages are kept per
    /// instance (see [`Instance::take_log`]).
    pub fn instantiate(
        &self,
        instance_name: &str,
        logging_on: bool,
    ) -> Result<Instance, ImportError> {
        let shared = &self.shared;
        let invalid = |reason: &str| ImportError::Call {
            instance: instance_name.to_string(),
            function: "fmi2Instantiate",
            reason: reason.to_string(),
        };
        let name = CString::new(instance_name)
            .map_err(|_| invalid("the instance name contains a NUL byte"))?;
        let guid = CString::new(shared.description.guid.as_str())
            .map_err(|_| invalid("the GUID contains a NUL byte"))?;
        let resources = CString::new(shared.resource_uri.as_str())
            .map_err(|_| invalid("the folder path contains a NUL byte"))?;
        let once = shared.co_simulation().can_be_instantiated_only_once_per_process;
        if shared.instances.fetch_add(1, Ordering::SeqCst) > 0 && once {
            shared.instances.fetch_sub(1, Ordering::SeqCst);
            return Err(ImportError::OnlyOnce { model: shared.description.model_name.clone() });
        }
        // Boxed: the FMU keeps pointers to both until fmi2FreeInstance.
        let sink = Box::new(LogSink::new());
        let callbacks = Box::new(callbacks(&*sink));
        // SAFETY: every pointer is valid for the call; `sink` and `callbacks` move into the
        // Component, which outlives the instance.
        let ptr = unsafe {
            (shared.lib.fns.instantiate)(
                name.as_ptr(),
                Type::CoSimulation as c_int,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                logging_on as fmi2Boolean,
            )
        };
        if ptr.is_null() {
            shared.instances.fetch_sub(1, Ordering::SeqCst);
            return Err(ImportError::Instantiate {
                instance: instance_name.to_string(),
                log: sink.tail(LOG_TAIL),
            });
        }
        let component = Component::new(
            ptr,
            instance_name.to_string(),
            name,
            sink,
            callbacks,
            self.shared.clone(),
        );
        Ok(Instance::new(component))
    }
}

pub(crate) fn vr(description: &ModelDescription, name: &str) -> Option<(BaseType, u32)> {
    description.variable(name).map(|(_, v)| (v.kind.base(), v.value_reference))
}

/// FMI 2.0 (2.3): the modelIdentifier is the library's file name and the prefix of its
/// functions, so it must be a C identifier. Checked before any path is built from it: a
/// `../` or an absolute path would load a library from outside the FMU.
fn check_model_identifier(archive: &Path, id: &str) -> Result<(), ImportError> {
    let mut chars = id.chars();
    let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    if first_ok && chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Ok(());
    }
    let shown: String = id.chars().take(80).collect();
    Err(ImportError::ModelIdentifier { archive: archive.to_path_buf(), identifier: shown })
}

/// The library must lie inside the unpacked folder once links are resolved (the
/// archive holds no links, so this is a second line of defence).
fn check_inside(archive: &Path, dir: &Path, library: &Path) -> Result<(), ImportError> {
    let resolved = |p: &Path| fs::canonicalize(p).ok();
    match (resolved(dir), resolved(library)) {
        (Some(d), Some(l)) if l.starts_with(&d) => Ok(()),
        _ => Err(ImportError::NoBinary {
            archive: archive.to_path_buf(),
            expected: format!("{} inside the unpacked FMU", library.display()),
        }),
    }
}

/// The largest modelDescription.xml read [bytes]. The largest we know of, of models
/// with some 100,000 variables, are tens of MB; the whole text is held in memory.
pub const MAX_DESCRIPTION_BYTES: u64 = 256 << 20;

fn read_description(archive: &Path, dir: &Path) -> Result<ModelDescription, ImportError> {
    let entry = "modelDescription.xml";
    let missing =
        |source| ImportError::MissingEntry { archive: archive.to_path_buf(), entry, source };
    let size = fs::metadata(dir.join(entry)).map_err(missing)?.len();
    if size > MAX_DESCRIPTION_BYTES {
        let reason = format!("{size} bytes, more than the limit of {MAX_DESCRIPTION_BYTES}");
        return Err(missing(std::io::Error::other(reason)));
    }
    let bytes = fs::read(dir.join(entry)).map_err(missing)?;
    // Lossy: a stray Latin-1 byte in a description text is no reason to refuse an FMU.
    from_xml(&String::from_utf8_lossy(&bytes)).map_err(|source| ImportError::Description {
        archive: archive.to_path_buf(),
        source: Box::new(source),
    })
}

/// `file:///...` with the bytes a URI may not hold percent-encoded, and a trailing slash
/// (as FMPy passes it: FMUs append file names to it).
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.to_string_lossy().as_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri.push('/');
    uri
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;
    use zip::write::SimpleFileOptions;

    const XML: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <CoSimulation modelIdentifier="m"/><ModelVariables/></fmiModelDescription>"#;

    /// Writes an .fmu holding `entries` and loads it.
    fn load(entries: &[(&str, &[u8])]) -> Result<Fmu, ImportError> {
        let file = tempfile::NamedTempFile::new().unwrap();
        let mut w = zip::ZipWriter::new(file.reopen().unwrap());
        for (name, data) in entries {
            w.start_file(*name, SimpleFileOptions::default()).unwrap();
            w.write_all(data).unwrap();
        }
        w.finish().unwrap();
        Fmu::load(file.path())
    }

    #[test]
    fn load_names_what_is_missing() {
        let err = load(&[]).err().unwrap();
        assert!(
            matches!(err, ImportError::MissingEntry { entry: "modelDescription.xml", .. }),
            "{err}"
        );
        let me_only = XML.replace(r#"<CoSimulation modelIdentifier="m"/>"#, "");
        let err = load(&[("modelDescription.xml", me_only.as_bytes())]).err().unwrap();
        assert!(matches!(err, ImportError::NotCoSimulation { .. }), "{err}");
        let err = load(&[("modelDescription.xml", b"<fmiModelDescription/>")]).err().unwrap();
        assert!(err.to_string().contains("fmiVersion"), "{err}");
        let err = load(&[("modelDescription.xml", XML.as_bytes())]).err().unwrap();
        assert!(err.to_string().contains("binaries/linux64/m.so"), "{err}");
        let not_elf: &[(&str, &[u8])] =
            &[("modelDescription.xml", XML.as_bytes()), ("binaries/linux64/m.so", b"text")];
        assert!(matches!(load(not_elf), Err(ImportError::Load { .. })));
    }

    /// A real shared library without FMI functions: the first one is named.
    #[test]
    fn a_library_without_fmi_functions_is_refused() {
        let Ok(libm) = fs::read("/lib/x86_64-linux-gnu/libm.so.6") else {
            eprintln!("no libm at the Debian path: test not run");
            return;
        };
        let err =
            load(&[("modelDescription.xml", XML.as_bytes()), ("binaries/linux64/m.so", &libm)])
                .err()
                .unwrap();
        assert!(
            matches!(err, ImportError::MissingSymbol { symbol: "fmi2GetTypesPlatform", .. }),
            "{err}"
        );
    }

    /// A modelIdentifier that is a path would load a library from outside the FMU: a
    /// file planted there (here not even a library) must not be reached.
    #[test]
    fn a_model_identifier_must_be_a_c_identifier() {
        let outside = tempfile::tempdir().unwrap();
        let evil = outside.path().join("evil_lib");
        fs::write(evil.with_extension("so"), b"not reached").unwrap();
        let absolute = evil.display().to_string();
        for id in
            ["../../../../../../../../../../x/evil_lib", absolute.as_str(), "", "1m", "m-2", "m.so"]
        {
            let xml = XML.replace(r#"modelIdentifier="m""#, &format!("modelIdentifier={id:?}"));
            let err = load(&[("modelDescription.xml", xml.as_bytes())]).err().unwrap();
            assert!(matches!(err, ImportError::ModelIdentifier { .. }), "{id}: {err}");
            assert!(err.to_string().contains("not a C identifier"), "{err}");
        }
        for id in ["m", "_m2", "Fluid_FMU"] {
            let xml = XML.replace(r#"modelIdentifier="m""#, &format!("modelIdentifier={id:?}"));
            let err = load(&[("modelDescription.xml", xml.as_bytes())]).err().unwrap();
            assert!(matches!(err, ImportError::NoBinary { .. }), "{id}: {err}");
        }
    }

    #[test]
    fn file_uris_are_percent_encoded() {
        assert_eq!(
            file_uri(Path::new("/tmp/fmu-a b/resources")),
            "file:///tmp/fmu-a%20b/resources/"
        );
    }

    #[test]
    fn handles_cross_threads() {
        fn send_sync<T: Send + Sync>() {}
        fn send<T: Send>() {}
        send_sync::<Fmu>();
        send::<Instance>();
        send::<super::super::FmuState>();
        send_sync::<ImportError>();
    }
}
