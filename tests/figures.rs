//! docs/figures.md against the pages it indexes: every table of the README and of docs/ is
//! listed there with what its figures are; every number of a table listed as tested appears
//! there; every figure stated in the prose of a page indexed in full is quoted there, each
//! quote still on its page; every test it names exists.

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
    // A table may stand indented in a list item.
    let lines: Vec<&str> = lines.iter().map(|l| l.trim_start()).collect();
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
        let test_dirs = ["tests/", "fmu/tests/", "python/tests/"];
        if !test_dirs.iter().any(|d| file.starts_with(d)) || !file.ends_with(".rs") {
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

/// A page's text with its lines joined, whitespace collapsed: where a quote is looked for.
fn flat(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A page's prose, flat: its lines outside code blocks and tables.
fn prose(text: &str) -> String {
    let mut in_code = false;
    let mut kept = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if !in_code && !line.trim_start().starts_with('|') {
            kept.push(line);
        }
    }
    flat(&kept.join("\n"))
}

/// The units a figure is stated in, longest first.
const UNITS: &[&str] = &[
    "minutes", "kN·m", "MN·m", "l/min", "bar", "kHz", "kN", "mm", "ms", "µs", "Hz", "MB", "kg",
    "deg", "min", "m/s", "m", "s", "N", "%", "×", "°",
];

/// The figures of `text`: a number (digits, with `.`, `,`, `–` or `-` between digits) and
/// the unit after it, with at most one space between; each with its byte range.
fn figures(text: &str) -> Vec<(usize, usize, String)> {
    let mut out = Vec::new();
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut i = 0;
    while i < chars.len() {
        let (start, c) = chars[i];
        // Inside a word or a name: `L3`, `v0.36`, `cos-2s`, `1e-5`.
        let after_word = i > 0
            && (chars[i - 1].1.is_alphanumeric()
                || chars[i - 1].1 == '.'
                || (chars[i - 1].1 == '-' && i > 1 && chars[i - 2].1.is_alphabetic()));
        if !c.is_ascii_digit() || after_word {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < chars.len()
            && (chars[j].1.is_ascii_digit()
                || (matches!(chars[j].1, '.' | ',' | '–' | '-')
                    && chars.get(j + 1).is_some_and(|n| n.1.is_ascii_digit())))
        {
            j += 1;
        }
        let mut k = j;
        if chars.get(k).is_some_and(|c| c.1 == ' ') {
            k += 1;
        }
        let at = chars.get(k).map_or(text.len(), |c| c.0);
        let rest = &text[at..];
        let unit = UNITS.iter().find(|u| {
            rest.starts_with(*u)
                && !rest[u.len()..]
                    .chars()
                    .next()
                    .is_some_and(|n| n.is_alphanumeric() && u.chars().all(char::is_alphabetic))
        });
        match unit {
            Some(u) => {
                let end = at + u.len();
                out.push((start, end, text[start..end].to_string()));
                i = k + u.chars().count();
            }
            None => i = j.max(i + 1),
        }
    }
    out
}

/// A page's entries in the index's prose section.
struct ProsePage {
    page: String,
    /// Whether every figure of its prose must be quoted.
    full: bool,
    /// (quote, status).
    quotes: Vec<(String, String)>,
}

/// Ends the entry being read (`- "quote": status`, over one or more lines) into its page.
fn flush(entry: &mut String, out: &mut [ProsePage]) {
    if let Some(e) = entry.strip_prefix("- \"") {
        let (quote, status) = e
            .split_once("\": ")
            .unwrap_or_else(|| panic!("an entry without a status: {e}"));
        out.last_mut()
            .expect("an entry before its page's heading")
            .quotes
            .push((quote.replace("\\\"", "\""), status.to_string()));
    }
    entry.clear();
}

/// The index's prose section, page by page.
fn prose_listing(index: &str) -> Vec<ProsePage> {
    let section = index
        .split("\n## Figures stated in prose\n")
        .nth(1)
        .expect("docs/figures.md has a section \"Figures stated in prose\"");
    let section = section.split("\n## ").next().unwrap();
    let mut out: Vec<ProsePage> = Vec::new();
    let mut entry = String::new();
    for line in section.lines() {
        if let Some(h) = line.strip_prefix("### ") {
            flush(&mut entry, &mut out);
            out.push(ProsePage {
                page: h.trim_end_matches(", in full").to_string(),
                full: h.ends_with(", in full"),
                quotes: Vec::new(),
            });
        } else if line.starts_with("- ") {
            flush(&mut entry, &mut out);
            entry.push_str(line);
        } else if !entry.is_empty() && !line.trim().is_empty() {
            entry.push(' ');
            entry.push_str(line.trim());
        } else {
            flush(&mut entry, &mut out);
        }
    }
    flush(&mut entry, &mut out);
    out
}

#[test]
fn every_figure_in_the_prose_of_a_page_indexed_in_full_is_quoted_and_each_quote_is_on_its_page() {
    let index = read(&root().join("docs/figures.md"));
    let listing = prose_listing(&index);
    let pages = pages();
    for (page, _) in &pages {
        assert!(
            listing.iter().any(|p| p.page == *page && p.full),
            "docs/figures.md does not index {page}'s prose in full"
        );
    }
    let mut unquoted = Vec::new();
    for ProsePage { page, full, quotes } in &listing {
        let text = &pages
            .iter()
            .find(|(p, _)| p == page)
            .unwrap_or_else(|| panic!("docs/figures.md quotes {page}, which is not a page"))
            .1;
        let whole = flat(text);
        for (quote, status) in quotes {
            assert!(
                whole.contains(quote.as_str()),
                "{page} no longer says \"{quote}\""
            );
            let known = [
                "tested",
                "measured",
                "input",
                "spec",
                "published",
                "closed form",
            ];
            assert!(
                known.iter().any(|k| status.starts_with(k)),
                "{page}, \"{quote}\": status {status}"
            );
            assert!(
                !status.starts_with("tested") || status.contains("::"),
                "{page}, \"{quote}\": tested by what?"
            );
        }
        if !full {
            continue;
        }
        let prose = prose(text);
        // The byte ranges the quotes cover in the prose.
        let mut covered = vec![false; prose.len()];
        for (quote, _) in quotes {
            for (at, _) in prose.match_indices(quote.as_str()) {
                covered[at..at + quote.len()]
                    .iter_mut()
                    .for_each(|c| *c = true);
            }
        }
        for (start, end, figure) in figures(&prose) {
            if !covered[start..end].iter().all(|c| *c) {
                let (mut from, mut to) = (start.saturating_sub(40), (end + 20).min(prose.len()));
                while !prose.is_char_boundary(from) {
                    from -= 1;
                }
                while !prose.is_char_boundary(to) {
                    to += 1;
                }
                let context = &prose[from..to];
                unquoted.push(format!("{page}: {figure} (…{context}…)"));
            }
        }
    }
    assert!(
        unquoted.is_empty(),
        "figures in the prose that docs/figures.md does not quote:\n{}",
        unquoted.join("\n")
    );
}

#[test]
fn the_prose_reader_finds_figures_with_their_units() {
    let found: Vec<String> =
        figures("at 4.25 Hz, 72–102 bar and 200× in 13–19 minutes; eq. 2.80, L3 5 m, 1,5 ms")
            .into_iter()
            .map(|f| f.2)
            .collect();
    assert_eq!(
        found,
        [
            "4.25 Hz",
            "72–102 bar",
            "200×",
            "13–19 minutes",
            "5 m",
            "1,5 ms"
        ]
    );
    assert!(figures("mass 2.80 kgs, the 3 mode, cos-2s spreading, 1e-5 s").is_empty());
}
