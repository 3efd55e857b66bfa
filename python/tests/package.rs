//! The Python package's tests (`python/tests/test_*.py`, pytest) against the extension
//! module this workspace's build made: the package assembled from `py/gangway/` and the
//! built `lib_native.so` in a fresh folder, run by the tests' peers' Python (which has
//! numpy, gymnasium, pandas and pytest; `tests/peers/requirements.txt`). `.ci/run` also
//! installs the package as a user does (`pip install ./python`) and runs the examples.

#[path = "../../tests/python_peers/mod.rs"]
mod python_peers;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The folder cargo builds this profile's artifacts into (this test's binary is in its
/// `deps/`).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().parent().unwrap().to_path_buf()
}

/// The extension module cargo built for this test: `deps/lib_native.so` (`cargo test`
/// builds it there; `cargo build` also copies it up a folder, where an older one may lie).
fn native_module() -> PathBuf {
    let profile = profile_dir();
    let newest = [
        profile.join("deps/lib_native.so"),
        profile.join("lib_native.so"),
    ]
    .into_iter()
    .filter(|p| p.is_file())
    .max_by_key(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok());
    newest.unwrap_or_else(|| panic!("no lib_native.so in {}", profile.display()))
}

/// `py/gangway/` with the built module, as an installed package is laid out.
fn assembled() -> PathBuf {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-package");
    let _ = std::fs::remove_dir_all(&root);
    let package = root.join("gangway");
    std::fs::create_dir_all(&package).unwrap();
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("py/gangway");
    for entry in std::fs::read_dir(&source).unwrap() {
        let path = entry.unwrap().path();
        if path.is_file() {
            std::fs::copy(&path, package.join(path.file_name().unwrap())).unwrap();
        }
    }
    std::fs::copy(native_module(), package.join("_native.abi3.so")).unwrap();
    root
}

#[test]
fn the_python_packages_pytest_suite_passes() {
    let Some(python) = python_peers::python("the_python_packages_pytest_suite_passes") else {
        return;
    };
    let root = assembled();
    let tests = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    // The command line the package is held to: the workspace's build of it.
    let cli = profile_dir().join("gangway");
    assert!(
        cli.is_file(),
        "{} is missing: the package's tests compare it with the CLI; build the workspace \
         (`cargo test --release --workspace` builds both)",
        cli.display()
    );
    let out = Command::new(&python)
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
        .arg(&tests)
        .env("PYTHONPATH", &root)
        .env("GANGWAY_BIN", &cli)
        .env(
            "GANGWAY_EXAMPLES",
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/python"),
        )
        .current_dir(&root)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "pytest failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // pytest's last line: "N passed in …"; none skipped or deselected.
    let last = stdout.lines().last().unwrap_or_default().to_string();
    assert!(
        last.contains(" passed") && !last.contains("skipped") && !last.contains("deselected"),
        "{last}"
    );
    println!("{last}");
}
