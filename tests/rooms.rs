//! The rooms of `src/` and their rule (`src/lib.rs`): a room imports only from rooms below
//! it, and no file depends on itself through others. Read from the sources' code (comments
//! left out): every `crate::room` path, and every `super::` and `crate::` path resolved to
//! the file it names; re-exports (`pub use`, `mod`) are not dependencies.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The rooms from the ground up.
const ROOMS: [&str; 10] = [
    "base",
    "params",
    "model",
    "control",
    "sim",
    "runtime",
    "scenario",
    "hil",
    "recording",
    "studies",
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The file's code: comments removed, re-export and module lines dropped.
fn code(text: &str) -> String {
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .filter(|l| {
            let t = l.trim_start();
            !(t.starts_with("pub use ")
                || t.starts_with("pub mod ")
                || t.starts_with("mod ")
                || t.starts_with("pub(crate) use "))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every `prefix::a::b::…` path in `code`, as its segments.
fn paths(code: &str, prefix: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find(prefix) {
        let before = rest[..i].chars().last();
        rest = &rest[i + prefix.len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        // Segments while each is a whole identifier; the last may end the path.
        let mut segs = Vec::new();
        for s in rest.split("::") {
            let ident: String = s
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            let whole = ident.len() == s.len();
            if !ident.is_empty() {
                segs.push(ident);
            }
            if !whole || segs.is_empty() {
                break;
            }
        }
        out.push(segs);
    }
    out
}

/// The file a module path (segments from `base`, a folder) names, as deep as files go.
fn resolve(base: &Path, segs: &[String]) -> Option<PathBuf> {
    let mut dir = base.to_path_buf();
    let mut found = None;
    for s in segs {
        let file = dir.join(format!("{s}.rs"));
        let folder = dir.join(s).join("mod.rs");
        if file.exists() {
            found = Some(file);
            break;
        } else if folder.exists() {
            found = Some(folder);
            dir = dir.join(s);
        } else {
            break;
        }
    }
    found
}

/// The room a file of `src/` is in (None: the crate root, the binary).
fn room(file: &Path) -> Option<&'static str> {
    let rel = file.strip_prefix(src()).ok()?;
    let first = rel.components().next()?.as_os_str().to_str()?;
    let first = first.strip_suffix(".rs").unwrap_or(first);
    ROOMS.iter().find(|r| **r == first).copied()
}

#[test]
fn every_room_imports_only_from_rooms_below_it_and_no_file_imports_itself() {
    let mut all = Vec::new();
    files(&src(), &mut all);
    all.retain(|f| !f.starts_with(src().join("bin")));
    let rank = |r: &str| ROOMS.iter().position(|x| *x == r).unwrap();
    let mut wrong = Vec::new();
    let mut edges: BTreeMap<PathBuf, BTreeSet<PathBuf>> = BTreeMap::new();
    for f in &all {
        let text = code(&std::fs::read_to_string(f).unwrap());
        let here = room(f);
        let rel = f.strip_prefix(src()).unwrap().display().to_string();
        if here.is_none() && rel != "lib.rs" {
            wrong.push(format!("{rel} is in no room"));
        }
        for segs in paths(&text, "crate::") {
            let Some(target) = segs.first() else { continue };
            if let (Some(h), Some(t)) = (here, ROOMS.iter().find(|r| *r == target)) {
                if rank(t) > rank(h) {
                    wrong.push(format!(
                        "{rel} (room {h}) uses crate::{} (room {t}, above it)",
                        segs.join("::")
                    ));
                }
            }
            if let Some(to) = resolve(&src(), &segs) {
                edges.entry(f.clone()).or_default().insert(to);
            }
        }
        // super:: from a file names its folder's module (a mod.rs names its parent's).
        let module_dir = if f.file_name().is_some_and(|n| n == "mod.rs") {
            f.parent().unwrap().parent().unwrap().to_path_buf()
        } else {
            f.parent().unwrap().to_path_buf()
        };
        for segs in paths(&text, "super::") {
            let to = resolve(&module_dir, &segs).unwrap_or_else(|| module_dir.join("mod.rs"));
            if to.exists() && &to != f {
                edges.entry(f.clone()).or_default().insert(to);
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports against the rule:\n{}",
        wrong.join("\n")
    );
    // Cycles: a depth-first search for a path back to where it started.
    let mut cycles = Vec::new();
    for start in edges.keys() {
        let mut stack = vec![(start.clone(), vec![start.clone()])];
        let mut seen = BTreeSet::new();
        while let Some((at, path)) = stack.pop() {
            for next in edges.get(&at).into_iter().flatten() {
                if next == start {
                    let names: Vec<String> = path
                        .iter()
                        .chain([next])
                        .map(|p| p.strip_prefix(src()).unwrap().display().to_string())
                        .collect();
                    cycles.push(names.join(" → "));
                } else if seen.insert(next.clone()) {
                    let mut p = path.clone();
                    p.push(next.clone());
                    stack.push((next.clone(), p));
                }
            }
        }
    }
    assert!(cycles.is_empty(), "import cycles:\n{}", cycles.join("\n"));
}

/// The rule as `lib.rs` states it: its doc lists the rooms, in this order.
#[test]
fn lib_rs_lists_the_rooms_in_their_order() {
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
    let mut at = 0;
    for r in ROOMS {
        let key = format!("[`{r}`]");
        let i = lib[at..].find(&key).unwrap_or_else(|| {
            panic!("lib.rs's doc does not list {key} after the rooms before it")
        });
        at += i + key.len();
    }
    assert!(lib.contains("a room imports only from rooms below it"));
}
