//! Writes the `.fmu` files: `modelDescription.xml`, `binaries/linux64/<id>.so` (the one
//! library under each model identifier) and `resources/model/` (the model's files, which
//! an instance loads unless its `model_dir` names another).
//!
//! Platforms: the library is built for the machine that builds it; only linux64 is
//! packaged (the `binaries/` folder is named for it). Another platform builds the
//! workspace there (`cargo build --release -p gangway-fmu`) and packages with its own
//! `gangway-fmu`, which would need its folder name (`win64`, `darwin64`) and library
//! suffix added here.

use std::io::Write;
use std::path::{Path, PathBuf};

use gangway::{Error, Model, Result};

use crate::kind::Kind;
use crate::model_description::model_description;

/// The library file's name as cargo builds it on this platform.
pub const LIBRARY_FILE: &str = "libgangway_fmu.so";

fn io(file: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |source| Error::Io {
        file: file.display().to_string(),
        source,
    }
}

fn zip_error(file: &Path) -> impl Fn(zip::result::ZipError) -> Error + '_ {
    move |e| Error::Io {
        file: file.display().to_string(),
        source: std::io::Error::other(e),
    }
}

/// The model's three files as text, for `resources/model/`.
pub struct ModelFiles {
    pub urdf: String,
    pub params: String,
    pub control: String,
}

impl ModelFiles {
    /// The model compiled into the library.
    pub fn embedded(model: &Model) -> ModelFiles {
        ModelFiles {
            urdf: gangway::model::EMBEDDED_URDF.to_string(),
            params: model.params_text().to_string(),
            control: model.control_text().to_string(),
        }
    }

    /// A model folder's (the model is loaded from it first, so that a bad file is refused
    /// here, not in the importer).
    pub fn load(dir: &Path) -> Result<(Model, ModelFiles)> {
        let model = Model::load_dir(dir)?;
        let read = |name: &str| {
            let path = dir.join(name);
            std::fs::read_to_string(&path).map_err(io(&path))
        };
        let files = ModelFiles {
            urdf: read("gangway.urdf")?,
            params: read("gangway.toml")?,
            control: read("control.toml")?,
        };
        Ok((model, files))
    }
}

/// Writes `kind`'s FMU into `out_dir` from `library` (the built cdylib) and the model's
/// files; returns its path.
pub fn write_fmu(
    kind: Kind,
    library: &[u8],
    model: &Model,
    files: &ModelFiles,
    out_dir: &Path,
) -> Result<PathBuf> {
    let path = out_dir.join(kind.file_name());
    let file = std::fs::File::create(&path).map_err(io(&path))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let step_s = match kind {
        Kind::Controller => model.control.cycle_s,
        Kind::Plant | Kind::Twin => model.params.simulation.mechanics_step_s,
    };
    let entries: Vec<(String, Vec<u8>)> = vec![
        (
            "modelDescription.xml".to_string(),
            model_description(kind, step_s).into_bytes(),
        ),
        (
            format!("binaries/linux64/{}.so", kind.model_identifier()),
            library.to_vec(),
        ),
        (
            "resources/model/gangway.urdf".to_string(),
            files.urdf.clone().into_bytes(),
        ),
        (
            "resources/model/gangway.toml".to_string(),
            files.params.clone().into_bytes(),
        ),
        (
            "resources/model/control.toml".to_string(),
            files.control.clone().into_bytes(),
        ),
    ];
    for (name, bytes) in entries {
        zip.start_file(name, options).map_err(zip_error(&path))?;
        zip.write_all(&bytes).map_err(io(&path))?;
    }
    zip.finish().map_err(zip_error(&path))?;
    Ok(path)
}
