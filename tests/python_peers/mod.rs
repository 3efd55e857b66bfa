//! The Python that runs the tests' third-party peers (pyads' ADS server, yourdfpy): a
//! virtual environment under `target/` with the pinned packages of
//! `tests/peers/requirements.txt`, made on first use and reused after (remade when the
//! requirements change). Test binaries and threads that ask at once wait for one another
//! on a lock file, so it is made once.
//!
//! A peer that cannot be had fails the test with one line saying how to get it. The one
//! opt-out is `GANGWAY_SKIP_PEERS=1`: the tests that need a peer then print that they were
//! skipped, on the terminal past the harness's capture, and return.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The opt-out variable.
pub const SKIP_VARIABLE: &str = "GANGWAY_SKIP_PEERS";

/// The workspace's pinned list (the FMU crate's tests include this module from `fmu/`).
fn requirements() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let own = here.join("tests/peers/requirements.txt");
    if own.exists() {
        own
    } else {
        here.join("../tests/peers/requirements.txt")
    }
}

/// The environment's folder: `target/tmp/python-peers`.
pub fn venv_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-peers")
}

/// The interpreter of the peers' environment, made if need be; `None` (after a line on the
/// terminal) when `GANGWAY_SKIP_PEERS` is set, in which case `test` does not run.
pub fn python(test: &str) -> Option<PathBuf> {
    if std::env::var_os(SKIP_VARIABLE).is_some_and(|v| !v.is_empty() && v != "0") {
        // Past the capture: the harness would otherwise swallow it and report `ok` alone.
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED {test}: {SKIP_VARIABLE} is set (its Python peer was not installed)"
        );
        return None;
    }
    Some(ensure().unwrap_or_else(|why| {
        panic!(
            "the Python test peers are not available: {why}. They need Python 3 with venv and \
             pip, and PyPI; or set {SKIP_VARIABLE}=1 to skip the tests that need them"
        )
    }))
}

fn ensure() -> Result<PathBuf, String> {
    let dir = venv_dir();
    std::fs::create_dir_all(dir.parent().unwrap()).map_err(|e| e.to_string())?;
    let lock = std::fs::File::create(dir.with_extension("lock")).map_err(|e| e.to_string())?;
    lock.lock()
        .map_err(|e| format!("locking {}: {e}", dir.display()))?;
    let python = dir.join("bin/python");
    let wanted = std::fs::read_to_string(requirements()).map_err(|e| e.to_string())?;
    let stamp = dir.join("gangway-requirements.txt");
    if python.exists() && std::fs::read_to_string(&stamp).is_ok_and(|s| s == wanted) {
        return Ok(python);
    }
    run(
        Command::new("python3")
            .args(["-m", "venv", "--clear"])
            .arg(&dir),
        "python3 -m venv",
    )?;
    run(
        Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "--no-deps",
                "-r",
            ])
            .arg(requirements()),
        "pip install --no-deps -r tests/peers/requirements.txt",
    )?;
    std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    Ok(python)
}

fn run(c: &mut Command, what: &str) -> Result<(), String> {
    let o = c.output().map_err(|e| format!("{what}: {e}"))?;
    if o.status.success() {
        return Ok(());
    }
    let stderr = String::from_utf8_lossy(&o.stderr);
    let last = stderr.lines().rev().find(|l| !l.trim().is_empty());
    Err(format!("{what} failed: {}", last.unwrap_or("no output")))
}
