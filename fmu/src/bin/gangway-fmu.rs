//! `gangway-fmu --out DIR` (or `cargo fmu --out DIR`): writes gangway-plant.fmu,
//! gangway-controller.fmu and gangway.fmu from the library built beside this binary.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use gangway::{Error, Model, Result};
use gangway_fmu::osp::system_structure;
use gangway_fmu::package::{write_fmu, ModelFiles, LIBRARY_FILE};
use gangway_fmu::Kind;

/// Writes the gangway twin's three FMI 2.0 co-simulation FMUs.
#[derive(Parser)]
#[command(name = "gangway-fmu", version)]
struct Args {
    /// The folder to write the .fmu files (and OspSystemStructure.xml) into, made if
    /// missing.
    #[arg(long, value_name = "DIR", required_unless_present = "variables_table")]
    out: Option<PathBuf>,
    /// Print the FMUs' variables as a Markdown table (docs/fmu.md's) and write nothing.
    #[arg(long)]
    variables_table: bool,
    /// The model to ship in the FMUs' resources/model (default: the embedded one): a
    /// folder with gangway.urdf, gangway.toml and control.toml.
    #[arg(long, value_name = "DIR")]
    model_dir: Option<PathBuf>,
    /// The FMU library (default: libgangway_fmu.so beside this binary, or in its deps/, as
    /// cargo builds it).
    #[arg(long, value_name = "FILE")]
    library: Option<PathBuf>,
}

fn run(a: Args) -> Result<()> {
    if a.variables_table {
        print!("{}", gangway_fmu::table::variables_table());
        return Ok(());
    }
    let out = a.out.expect("clap requires --out");
    let library = match a.library {
        Some(l) => l,
        None => {
            let exe = std::env::current_exe().map_err(|source| Error::Io {
                file: "gangway-fmu (its own path)".into(),
                source,
            })?;
            // `cargo build` puts the library beside the binary; `cargo test` leaves it
            // in `deps/`, where both are built from the same compilation.
            let beside = exe.with_file_name(LIBRARY_FILE);
            let in_deps = exe.with_file_name("deps").join(LIBRARY_FILE);
            if !beside.is_file() && in_deps.is_file() {
                in_deps
            } else {
                beside
            }
        }
    };
    let bytes = std::fs::read(&library).map_err(|e| {
        Error::argument(
            "--library",
            library.display(),
            format!("cannot be read ({e}); build it with `cargo build --release -p gangway-fmu`"),
        )
    })?;
    let (model, files) = match &a.model_dir {
        Some(dir) => ModelFiles::load(dir)?,
        None => {
            let model = Model::embedded()?;
            let files = ModelFiles::embedded(&model);
            (model, files)
        }
    };
    std::fs::create_dir_all(&out).map_err(|source| Error::Io {
        file: out.display().to_string(),
        source,
    })?;
    for kind in Kind::ALL {
        let path = write_fmu(kind, &bytes, &model, &files, &out)?;
        println!("{}", path.display());
    }
    let osp = out.join("OspSystemStructure.xml");
    std::fs::write(&osp, system_structure("")).map_err(|source| Error::Io {
        file: osp.display().to_string(),
        source,
    })?;
    println!("{}", osp.display());
    Ok(())
}

fn main() -> ExitCode {
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gangway-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
