//! No input may hang the twin or crash it: a deterministic mutation suite over the shipped
//! inputs (every scenario, `gangway.toml`, `control.toml`, `gangway.urdf`, the HIL layout,
//! a CSV vessel motion, the operability criteria, the walk-to-work layout and the hull), each
//! mutated file run through the command line as a user would.
//!
//! A case passes if the command runs (exit 0), or exits 2 with one line that names the
//! mutated file. It fails on a panic, any other exit code, more than one line of error, or
//! a run past [`CASE_BOUND`].
//!
//! The mutations, seeded (ChaCha8) so that a failure replays: a number set to NaN, ±inf, 0,
//! −1, ±1e308, a tiny subnormal, a string or an array; a line deleted, duplicated, swapped
//! with another or cut short; a character garbled; two mutations at once. Each kind of file
//! is drawn as often as another. `GANGWAY_FUZZ_CASES` sets how many (default 6000, about
//! two minutes on two cores), `GANGWAY_FUZZ_SEED` the base seed, and
//! `GANGWAY_FUZZ_CASE=K` replays case K alone.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The longest a case may take: a two-second run takes a tenth of a second here; the hangs
/// this suite was written against ran for minutes.
const CASE_BOUND: Duration = Duration::from_secs(20);

/// One input file and how a case runs it.
struct Target {
    /// The file's name as written into the case folder.
    file: &'static str,
    text: String,
    /// The command's arguments, `{}` standing for the case folder.
    args: fn(&Path) -> Vec<String>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap()
}

fn s(dir: &Path, file: &str) -> String {
    dir.join(file).display().to_string()
}

fn run_args(dir: &Path, scenario: &str) -> Vec<String> {
    [
        "--model",
        &dir.display().to_string(),
        "run",
        "--scenario",
        scenario,
        "--no-record",
        "--duration",
        "2",
    ]
    .map(String::from)
    .to_vec()
}

/// `gangway hil` with the HIL layout `file` against a port where no PLC listens: a layout
/// the twin accepts ends in "cannot connect".
fn hil_args(dir: &Path, file: &str) -> Vec<String> {
    [
        "hil",
        "--plc",
        "127.0.0.1.1.1@127.0.0.1:9",
        "--scenario",
        "luff-step",
        "--no-record",
        "--layout",
        &s(dir, file),
    ]
    .map(String::from)
    .to_vec()
}

/// The AMC operability template in a layout, for 2 s.
fn layout_args(layout: &str) -> Vec<String> {
    let template = root().join("model/operability/amc.toml");
    [
        "run",
        "--scenario",
        &template.display().to_string(),
        "--layout",
        layout,
        "--no-record",
        "--duration",
        "2",
    ]
    .map(String::from)
    .to_vec()
}

/// Every target, with the model folder copied into each case's folder.
fn targets() -> Vec<Target> {
    let mut t = vec![
        Target {
            file: "gangway.toml",
            text: read("model/gangway.toml"),
            args: |d| run_args(d, "luff-step"),
        },
        Target {
            file: "control.toml",
            text: read("model/control.toml"),
            args: |d| run_args(d, "operation-normal"),
        },
        Target {
            file: "gangway.urdf",
            text: read("model/gangway.urdf"),
            args: |d| run_args(d, "slew-step"),
        },
        Target {
            file: "hil-twin.toml",
            text: read("model/hil/twin.toml"),
            args: |d| hil_args(d, "hil-twin.toml"),
        },
        Target {
            file: "hil-spec.toml",
            text: read("model/hil/spec.toml"),
            args: |d| hil_args(d, "hil-spec.toml"),
        },
        Target {
            file: "motion.csv",
            text: motion_csv(),
            args: |d| {
                let scenario = s(d, "csv-scenario.toml");
                std::fs::write(
                    &scenario,
                    "duration_s = 2.0\ndynamics = \"equivalent\"\ncontrol = \"valves\"\n[vessel]\ncsv = \"motion.csv\"\n",
                )
                .unwrap();
                ["run", "--scenario", &scenario, "--no-record"]
                    .map(String::from)
                    .to_vec()
            },
        },
        Target {
            file: "criteria.toml",
            text: read("model/operability/criteria.toml"),
            args: |d| {
                [
                    "operability",
                    "--criteria",
                    &s(d, "criteria.toml"),
                    "--hs-m",
                    "1:1:1",
                    "--tp-s",
                    "8:8:1",
                    "--heading-deg",
                    "180:180:1",
                    "--duration-s",
                    "1",
                    "--jobs",
                    "1",
                    "--out",
                    &s(d, "study"),
                ]
                .map(String::from)
                .to_vec()
            },
        },
        Target {
            file: "layout.toml",
            text: read("model/layouts/walk-to-work.toml"),
            args: |d| layout_args(&s(d, "layout.toml")),
        },
        Target {
            file: "hull.toml",
            text: read("model/vessel/sov88.toml"),
            // The walk-to-work layout on this hull file.
            args: |d| {
                let layout = s(d, "hull-layout.toml");
                std::fs::write(
                    &layout,
                    read("model/layouts/walk-to-work.toml")
                        .replace("hull = \"sov88\"", "hull = \"hull.toml\""),
                )
                .unwrap();
                layout_args(&layout)
            },
        },
    ];
    for (name, text) in gangway::scenario::EMBEDDED {
        let _ = name;
        t.push(Target {
            file: "scenario.toml",
            text: text.to_string(),
            args: |d| {
                let mut a = run_args(d, &s(d, "scenario.toml"));
                a.drain(0..2); // the embedded model
                a
            },
        });
    }
    t
}

/// A vessel motion as a CSV: 2 s of heave and roll.
fn motion_csv() -> String {
    let mut out = String::from("time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n");
    for k in 0..=40 {
        let t = k as f64 * 0.05;
        out += &format!(
            "{t},0,0,{:.4},{:.4},0,0\n",
            (0.5 * t).sin(),
            2.0 * (0.4 * t).sin()
        );
    }
    out
}

const NUMBERS: [&str; 11] = [
    "nan", "inf", "-inf", "0", "-1", "1e308", "-1e308", "5e-324", "\"x\"", "[1, 2]", "1e20",
];

/// The spans of the numbers in `text`.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = (b[i].is_ascii_digit() || b[i] == b'-' || b[i] == b'.')
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
        if starts {
            let mut j = i + 1;
            while j < b.len()
                && (b[j].is_ascii_digit() || matches!(b[j], b'.' | b'e' | b'E' | b'-' | b'+'))
            {
                j += 1;
            }
            if b[i..j].iter().any(|c| c.is_ascii_digit()) {
                out.push((i, j));
            }
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// One mutation of `text`, and what it did.
fn mutate(text: &str, rng: &mut ChaCha8Rng) -> (String, String) {
    let lines: Vec<&str> = text.lines().collect();
    match rng.random_range(0..10) {
        0..=4 => {
            let spans = numbers(text);
            let (a, b) = spans[rng.random_range(0..spans.len())];
            let v = NUMBERS[rng.random_range(0..NUMBERS.len())];
            (
                format!("{}{v}{}", &text[..a], &text[b..]),
                format!("number {:?} at byte {a} set to {v}", &text[a..b]),
            )
        }
        5 => {
            let k = rng.random_range(0..lines.len());
            let mut l = lines.clone();
            l.remove(k);
            (l.join("\n"), format!("line {} deleted", k + 1))
        }
        6 => {
            let k = rng.random_range(0..lines.len());
            let mut l = lines.clone();
            l.insert(k, lines[k]);
            (l.join("\n"), format!("line {} duplicated", k + 1))
        }
        7 => {
            let (i, j) = (
                rng.random_range(0..lines.len()),
                rng.random_range(0..lines.len()),
            );
            let mut l = lines.clone();
            l.swap(i, j);
            (
                l.join("\n"),
                format!("lines {} and {} swapped", i + 1, j + 1),
            )
        }
        8 => {
            let k = rng.random_range(0..lines.len());
            let cut = rng.random_range(0..=lines[k].len());
            let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            l[k] = lines[k].chars().take(cut).collect();
            (
                l.join("\n"),
                format!("line {} cut after {cut} characters", k + 1),
            )
        }
        _ => {
            let chars: Vec<char> = text.chars().collect();
            let k = rng.random_range(0..chars.len());
            let c = (rng.random_range(33u8..127)) as char;
            let mut out = chars.clone();
            out[k] = c;
            (
                out.into_iter().collect(),
                format!("character {k} garbled to {c:?}"),
            )
        }
    }
}

/// Runs case `k`: whether it ran (or was refused with its one line), or what went wrong
/// with its replay line.
fn case(k: usize, seed: u64, targets: &[Target], scratch: &Path) -> Result<bool, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_add(k as u64));
    // Each kind of file as often as another (the scenarios are one kind of 21 files).
    let kinds: Vec<&str> = {
        let mut k: Vec<&str> = targets.iter().map(|t| t.file).collect();
        k.dedup();
        k
    };
    let kind = kinds[rng.random_range(0..kinds.len())];
    let of_kind: Vec<&Target> = targets.iter().filter(|t| t.file == kind).collect();
    let target = of_kind[rng.random_range(0..of_kind.len())];
    let (mut text, mut what) = mutate(&target.text, &mut rng);
    if rng.random_range(0..5) == 0 {
        let (t, w) = mutate(&text, &mut rng);
        text = t;
        what = format!("{what}; {w}");
    }
    let dir = scratch.join(format!("case-{k}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["gangway.urdf", "gangway.toml", "control.toml"] {
        std::fs::copy(root().join("model").join(f), dir.join(f)).unwrap();
    }
    copy_dir(&root().join("model/meshes"), &dir.join("meshes"));
    std::fs::write(dir.join(target.file), &text).unwrap();
    let args = (target.args)(&dir);
    let replay = format!(
        "case {k} (GANGWAY_FUZZ_CASE={k} GANGWAY_FUZZ_SEED={seed}): {} {what}; gangway {}",
        target.file,
        args.join(" ")
    );
    let mut child = Command::new(env!("CARGO_BIN_EXE_gangway"))
        .args(&args)
        .current_dir(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > CASE_BOUND {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("{replay}: still running after {CASE_BOUND:?}"));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let mut stderr = String::new();
    use std::io::Read;
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    match status.code() {
        Some(0) => Ok(true),
        Some(2) => {
            let named = lines.first().is_some_and(|l| {
                l.contains(target.file)
                    || l.contains("cannot connect") && target.file.starts_with("hil-")
            });
            if lines.len() == 1 && named && !stderr.contains("panicked") {
                Ok(false)
            } else {
                Err(format!("{replay}: exit 2 with {stderr:?}"))
            }
        }
        other => Err(format!("{replay}: exit {other:?}, {stderr:?}")),
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
    }
}

#[test]
fn no_mutated_input_hangs_or_crashes_the_twin() {
    let env = |name: &str| std::env::var(name).ok().and_then(|v| v.parse::<u64>().ok());
    let seed = env("GANGWAY_FUZZ_SEED").unwrap_or(23_30);
    let cases = env("GANGWAY_FUZZ_CASES").unwrap_or(6000) as usize;
    let only = env("GANGWAY_FUZZ_CASE").map(|k| k as usize);
    let targets = targets();
    let scratch = std::env::temp_dir().join(format!("gangway-fuzz-{}", std::process::id()));
    let next = AtomicUsize::new(0);
    let ran = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    let started = Instant::now();
    let indices: Vec<usize> = match only {
        Some(k) => vec![k],
        None => (0..cases).collect(),
    };
    std::thread::scope(|sc| {
        for _ in 0..2 {
            sc.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(&k) = indices.get(i) else { break };
                match case(k, seed, &targets, &scratch) {
                    Ok(true) => {
                        ran.fetch_add(1, Ordering::Relaxed);
                    }
                    Ok(false) => {}
                    Err(e) => failures.lock().unwrap().push(e),
                }
            });
        }
    });
    let _ = std::fs::remove_dir_all(&scratch);
    let failures = failures.into_inner().unwrap();
    let ran = ran.into_inner();
    eprintln!(
        "fuzz: {} cases in {:.1} s: {ran} ran, {} refused with one line, {} failed",
        indices.len(),
        started.elapsed().as_secs_f64(),
        indices.len() - ran - failures.len(),
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
