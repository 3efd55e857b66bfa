//! The examples build (cargo test builds them) and run, quickly.

use std::path::PathBuf;
use std::process::Command;

fn example(name: &str) -> PathBuf {
    // target/<profile>/deps/examples-<hash> → target/<profile>/examples/<name>
    let exe = std::env::current_exe().unwrap();
    exe.parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples")
        .join(name)
}

fn run_quick(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("gangway-example-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(example(name))
        .arg("--quick")
        .current_dir(&dir)
        .output()
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn hydraulic_luff_step_runs_and_lifts_the_boom() {
    let out = run_quick("hydraulic_luff_step");
    let last: Vec<f64> = out
        .lines()
        .last()
        .unwrap()
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert!(last[4] > 0.7705, "the stroke grew: {out}");
}

#[test]
fn heel_sweep_prints_a_slew_pressure_growing_with_heel() {
    let out = run_quick("heel_sweep");
    let rows: Vec<Vec<String>> = out
        .lines()
        .skip(1)
        .map(|l| l.split_whitespace().map(String::from).collect())
        .collect();
    let dp: Vec<f64> = rows.iter().map(|r| r[2].parse().unwrap()).collect();
    assert!(dp[0].abs() < 0.1 && dp[dp.len() - 1] > 30.0, "{out}");
}

#[test]
fn vessel_motion_records_its_run() {
    let out = run_quick("vessel_motion");
    assert!(out.contains("recorded to vessel_motion.rrd"), "{out}");
}

#[test]
fn step_rig_lifts_the_boom_under_the_commands_it_sets() {
    // The example sets the luff valve to +0.5 from 0.25 s to 1.25 s and reads the encoder:
    // still before, rising during, then held (ringing, but neither falling back nor
    // climbing on: the counterbalance valve holds the boom).
    let out = run_quick("step_rig");
    let rows: Vec<Vec<f64>> = out
        .lines()
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    let at = |t: f64| {
        rows.iter()
            .find(|r| (r[0] - t).abs() < 1e-6)
            .unwrap_or_else(|| panic!("no row at {t} s: {out}"))[2]
    };
    assert_eq!(at(0.0), at(0.25), "still before the command: {out}");
    assert!(at(1.25) - at(0.25) > 2.0, "the boom rose under +0.5: {out}");
    let last = rows.last().unwrap()[2];
    for r in rows.iter().filter(|r| r[0] >= 1.5) {
        assert!((r[2] - last).abs() < 0.5, "held from 1.5 s on: {out}");
    }
}
