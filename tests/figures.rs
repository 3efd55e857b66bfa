//! docs/figures.md against the pages it indexes: every table of the README and of docs/ is
//! listed there with what its figures are; every number of a table listed as tested appears
//! there; every test it names exists.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The pages: the README and docs/*.md, less the generated CLI reference and this index.
fn pages() -> Vec<(String, String)> {
    let mut pages = vec![("README.md".to_string(), read(&root().join("README.md")))];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .filter(|p| !["cli.md", "figures.md"].contains(&p.file_name().unwrap().to_str().unwrap()))
        .collect();
    docs.sort();
    for p in docs {
        let name = format!("docs/{}", p.file_name().unwrap().to_str().unwrap());
        pages.push((name, read(&p)));
    }
    pages
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// A Markdown table: its header's cells joined by " / ", and its body's lines.
struct Table {
    key: String,
    body: Vec<String>,
}

fn tables(text: &str) -> Vec<Table> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut in_code = false;
    let mut i = 0;
    while i < lines.len() {
        if lines[i].starts_with("```") {
            in_code = !in_code;
        }
        let starts = lines[i].starts_with('|') && (i == 0 || !lines[i - 1].starts_with('|'));
        if !in_code
            && starts
            && lines
                .get(i + 1)
                .is_some_and(|l| l.starts_with("| ---") || l.starts_with("|---"))
        {
            let cells: Vec<&str> = lines[i]
                .trim()
                .trim_matches('|')
                .split('|')
                .map(str::trim)
                .collect();
            let mut body = Vec::new();
            let mut j = i + 2;
            while j < lines.len() && lines[j].starts_with('|') {
                body.push(lines[j].to_string());
                j += 1;
            }
            out.push(Table {
                key: cells.join(" / "),
                body,
            });
            i = j;
            continue;
        }
        i += 1;
    }
    out
}

/// The index's listing: (page, table key, status).
fn listing(index: &str) -> Vec<(String, String, String)> {
    index
        .lines()
        .filter_map(|l| {
            let l = l.strip_prefix("- ")?;
            let (page, rest) = l.split_once(", \"")?;
            let (key, status) = rest.split_once("\": ")?;
            Some((page.to_string(), key.to_string(), status.to_string()))
        })
        .collect()
}

/// The numbers in `text`: runs of digits with an optional decimal part.
fn numbers(text: &str) -> Vec<String> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() {
            let start = i;
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
            if i + 1 < b.len() && b[i] == b'.' && b[i + 1].is_ascii_digit() {
                i += 1;
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
            }
            out.push(text[start..i].to_string());
        } else {
            i += 1;
        }
    }
    out
}

/// `n` stands in `text` as a whole number (not inside a longer one).
fn stated(text: &str, n: &str) -> bool {
    numbers(text).iter().any(|m| m == n)
}

#[test]
fn every_table_is_indexed_and_every_tested_tables_figures_are_on_the_index() {
    let index = read(&root().join("docs/figures.md"));
    let listed = listing(&index);
    assert!(listed.len() > 10, "the index lists {} tables", listed.len());
    let mut missing = Vec::new();
    let mut unstated = Vec::new();
    let mut found = Vec::new();
    for (page, text) in pages() {
        for t in tables(&text) {
            let Some((_, _, status)) = listed.iter().find(|(p, k, _)| *p == page && *k == t.key)
            else {
                missing.push(format!("{page}, \"{}\"", t.key));
                continue;
            };
            found.push((page.clone(), t.key.clone()));
            if status.starts_with("tested") {
                for row in &t.body {
                    for n in numbers(row) {
                        if !stated(&index, &n) {
                            unstated.push(format!("{page}: {n} in {row}"));
                        }
                    }
                }
            } else {
                let known = ["measured", "published", "no figures"];
                assert!(
                    known.iter().any(|k| status.starts_with(k)),
                    "{page}, \"{}\": status {status}",
                    t.key
                );
            }
        }
    }
    assert!(
        missing.is_empty(),
        "tables docs/figures.md does not list:\n{}",
        missing.join("\n")
    );
    assert!(
        unstated.is_empty(),
        "figures of tested tables that docs/figures.md does not state:\n{}",
        unstated.join("\n")
    );
    for (page, key, _) in &listed {
        assert!(
            found.iter().any(|(p, k)| p == page && k == key),
            "docs/figures.md lists {page}, \"{key}\", which is not a table there"
        );
    }
}

#[test]
fn every_test_the_index_names_exists() {
    let index = read(&root().join("docs/figures.md"));
    let mut named = 0;
    for part in index.split('`').skip(1).step_by(2) {
        let Some((file, function)) = part.split_once("::") else {
            continue;
        };
        if !(file.starts_with("tests/") || file.starts_with("fmu/tests/")) || !file.ends_with(".rs")
        {
            continue;
        }
        named += 1;
        let text = read(&root().join(file));
        let at = text.find(&format!("fn {function}(")).unwrap_or_else(|| {
            panic!("docs/figures.md names {file}::{function}, which is not there")
        });
        let before = &text[..at];
        let attributes = before.rsplit("\n\n").next().unwrap_or(before);
        assert!(
            attributes.contains("#[test]"),
            "{file}::{function} is not a test"
        );
    }
    assert!(named >= 10, "the index names {named} tests");
}

#[test]
fn the_index_reader_finds_tables_and_numbers() {
    // The reader on a page it must read: a table inside a code block is not one.
    let page = "text\n\n| a | b |\n| --- | --- |\n| x | 3.20 Hz / 95.5 bar |\n\n```\n| c | d |\n| --- | --- |\n```\n";
    let t = tables(page);
    assert_eq!(t.len(), 1);
    assert_eq!(t[0].key, "a / b");
    assert_eq!(numbers(&t[0].body[0]), ["3.20", "95.5"]);
    assert!(
        stated("at 3.20 Hz", "3.20") && !stated("at 13.20 Hz", "3.20") && !stated("3.205", "3.20")
    );
}
