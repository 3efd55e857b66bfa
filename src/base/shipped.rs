//! Inputs that ship compiled in and can be named, or read from a file instead: the
//! scenarios (`model/scenarios/`) and the layouts (`model/layouts/`).

use std::path::{Path, PathBuf};

use crate::base::error::{Error, Result};

/// A text to parse: a shipped one or a file's.
#[derive(Debug, Clone)]
pub struct Source {
    /// The shipped name, or the file's stem.
    pub name: String,
    /// The file as errors name it (`model/layouts/spec.toml (embedded)`).
    pub file: String,
    pub text: String,
    /// The file's folder, for paths inside it (None: shipped).
    pub dir: Option<PathBuf>,
}

/// `name_or_file`: one of `shipped` (name, text), which live in `folder`, or a file's path;
/// `kind` ("scenario", "layout") and `flag` name them in errors.
pub fn shipped_or_file(
    name_or_file: &str,
    shipped: &[(&str, &str)],
    folder: &str,
    kind: &str,
    flag: &str,
) -> Result<Source> {
    if let Some((name, text)) = shipped.iter().find(|(n, _)| *n == name_or_file) {
        return Ok(Source {
            name: name.to_string(),
            file: format!("{folder}/{name}.toml (embedded)"),
            text: text.to_string(),
            dir: None,
        });
    }
    let path = Path::new(name_or_file);
    if !path.exists() && !name_or_file.ends_with(".toml") {
        let names: Vec<&str> = shipped.iter().map(|(n, _)| *n).collect();
        return Err(Error::argument(
            flag,
            name_or_file,
            format!("no such file or {kind}; shipped: {}", names.join(", ")),
        ));
    }
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        file: file.clone(),
        source,
    })?;
    Ok(Source {
        name: path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or(kind)
            .to_string(),
        file,
        text,
        dir: path.parent().map(Path::to_path_buf),
    })
}
