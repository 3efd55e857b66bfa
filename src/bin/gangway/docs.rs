//! `gangway docs --out DIR` (hidden): the command line's reference, `DIR/cli.md`, and its
//! man pages, `DIR/man/gangway*.1`, generated from the same clap definitions that parse
//! it, so that neither can drift from `--help` (tests/cli.rs regenerates both and compares
//! them with the committed `docs/`).

use std::path::{Path, PathBuf};

use clap_markdown::MarkdownOptions;
use gangway::{Error, Result};

#[derive(clap::Args)]
pub struct DocsArgs {
    /// The folder to write cli.md and man/ into, made if missing.
    #[arg(long, value_name = "DIR", default_value = "docs")]
    out: PathBuf,
}

fn io(file: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |source| Error::Io {
        file: file.display().to_string(),
        source,
    }
}

pub fn main(a: DocsArgs) -> Result<()> {
    let command = crate::command();
    let options = MarkdownOptions::new()
        .title("The gangway command line".to_string())
        .show_footer(false);
    let markdown = clap_markdown::help_markdown_command_custom(&command, &options);
    let man = a.out.join("man");
    std::fs::create_dir_all(&man).map_err(io(&man))?;
    let cli = a.out.join("cli.md");
    std::fs::write(&cli, markdown).map_err(io(&cli))?;
    clap_mangen::generate_to(command, &man).map_err(io(&man))?;
    println!("{}", cli.display());
    println!("{}", man.display());
    Ok(())
}
