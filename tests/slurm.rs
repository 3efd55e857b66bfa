//! The operability study on a real Slurm (Debian's slurm-wlm, which `.ci/run` installs): a
//! single-node cluster on localhost runs `deploy/slurm/operability.sbatch` as a job array
//! of three shards, and their merge must equal the study run locally, bit for bit.
//!
//! The cluster is started only when none answers (`sinfo`), from a configuration of its
//! own in a scratch folder (SLURM_CONF; /etc/slurm is not touched), and stopped again by
//! pid, even when the test fails.
//!
//! It needs what only root can install (Debian's slurm-wlm and munge) and runs the daemons
//! as root, so it is a named group that the manual's test command leaves out (`ignored`):
//! `.ci/run` installs Slurm and runs it with `cargo test --release --test slurm --
//! --ignored`. Without Slurm it fails with one line that says how to get it.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn sh(cmd: &str, args: &[&str], conf: Option<&Path>) -> std::io::Result<Output> {
    let mut c = Command::new(cmd);
    c.args(args);
    if let Some(conf) = conf {
        c.env("SLURM_CONF", conf);
    }
    c.output()
}

fn ok(o: &std::io::Result<Output>) -> bool {
    o.as_ref().is_ok_and(|o| o.status.success())
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// What this test started, stopped on drop.
struct Cluster {
    conf: Option<PathBuf>,
    pids: Vec<PathBuf>,
}

impl Drop for Cluster {
    fn drop(&mut self) {
        for pid_file in &self.pids {
            if let Ok(pid) = std::fs::read_to_string(pid_file) {
                let _ = Command::new("kill").arg(pid.trim()).status();
            }
        }
    }
}

fn node_up(conf: Option<&Path>) -> bool {
    sh("sinfo", &["-h", "-o", "%T"], conf)
        .map(|o| {
            let t = String::from_utf8_lossy(&o.stdout).to_string();
            o.status.success() && ["idle", "mix", "alloc"].iter().any(|s| t.contains(s))
        })
        .unwrap_or(false)
}

/// A cluster that answers: the machine's own, or one started here.
fn cluster(dir: &Path) -> Cluster {
    if node_up(None) {
        return Cluster {
            conf: None,
            pids: vec![],
        };
    }
    let mut cluster = Cluster {
        conf: None,
        pids: vec![],
    };
    // Munge: reuse a running daemon, else start one.
    let munge_works = || {
        Command::new("sh")
            .args(["-c", "munge -n | unmunge"])
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if !munge_works() {
        let setup = "[ -f /etc/munge/munge.key ] || mungekey --create; \
                     mkdir -p /run/munge && chown munge:munge /run/munge /etc/munge/munge.key; \
                     /usr/sbin/munged --force";
        let o = Command::new("sh").args(["-c", setup]).output().unwrap();
        assert!(o.status.success(), "munged: {}", text(&o));
        cluster.pids.push("/run/munge/munged.pid".into());
        let t = Instant::now();
        while !munge_works() {
            assert!(
                t.elapsed() < Duration::from_secs(10),
                "munged does not answer"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }
    // The node as slurmd sees it (CPUs, RealMemory), so that it does not drain.
    let node = sh("slurmd", &["-C"], None).expect("slurmd runs");
    let node = String::from_utf8_lossy(&node.stdout)
        .lines()
        .next()
        .expect("slurmd -C prints the node")
        .split_whitespace()
        .filter(|f| !f.starts_with("UpTime"))
        .collect::<Vec<_>>()
        .join(" ");
    let host = String::from_utf8_lossy(&Command::new("hostname").output().unwrap().stdout)
        .trim()
        .to_string();
    let d = dir.display();
    for sub in ["slurmd", "slurmctld", "log"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
    }
    let conf = dir.join("slurm.conf");
    std::fs::write(
        &conf,
        format!(
            "ClusterName=gangwaytest\nSlurmctldHost={host}\nAuthType=auth/munge\n\
             ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n\
             JobAcctGatherType=jobacct_gather/none\nReturnToService=2\nSlurmUser=root\n\
             SlurmctldPidFile={d}/slurmctld.pid\nSlurmdPidFile={d}/slurmd.pid\n\
             SlurmdSpoolDir={d}/slurmd\nStateSaveLocation={d}/slurmctld\n\
             SlurmctldLogFile={d}/log/slurmctld.log\nSlurmdLogFile={d}/log/slurmd.log\n\
             SchedulerType=sched/backfill\nSelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n{node} State=UNKNOWN\n\
             PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n"
        ),
    )
    .unwrap();
    let c = conf.to_str().unwrap();
    for daemon in ["slurmctld", "slurmd"] {
        let o = sh(&format!("/usr/sbin/{daemon}"), &["-f", c], Some(&conf)).unwrap();
        assert!(o.status.success(), "{daemon}: {}", text(&o));
        cluster.pids.push(dir.join(format!("{daemon}.pid")));
    }
    cluster.conf = Some(conf.clone());
    let t = Instant::now();
    while !node_up(Some(&conf)) {
        assert!(
            t.elapsed() < Duration::from_secs(60),
            "the node does not come up: {}",
            sh("sinfo", &[], Some(&conf))
                .map(|o| text(&o))
                .unwrap_or_default()
        );
        std::thread::sleep(Duration::from_millis(500));
    }
    cluster
}

#[test]
#[ignore = "needs a real Slurm, installed as root: .ci/run runs it (cargo test --release --test slurm -- --ignored)"]
fn a_slurm_job_array_gives_the_local_table_bit_for_bit() {
    assert!(
        ok(&sh(
            "sh",
            &["-c", "command -v sbatch && command -v munged"],
            None
        )),
        "Slurm is not installed: as root, apt-get install slurm-wlm munge (what .ci/run does)"
    );
    let dir = std::env::temp_dir().join(format!("gangway-slurm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let bin = env!("CARGO_BIN_EXE_gangway");
    let local = dir.join("local");
    let mut args = vec!["operability"];
    args.extend_from_slice(&common::SMALL_STUDY);
    args.extend_from_slice(&["--out", local.to_str().unwrap()]);
    let o = Command::new(bin).args(&args).output().unwrap();
    assert!(o.status.success(), "{}", text(&o));

    let cluster = cluster(&dir.join("cluster"));
    let shards = dir.join("shards");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("deploy/slurm/operability.sbatch");
    let export = format!(
        "ALL,GANGWAY={bin},OUT={},STUDY_ARGS={}",
        shards.display(),
        common::SMALL_STUDY.join(" ")
    );
    let o = sh(
        "sbatch",
        &[
            "--wait",
            "--array=1-3",
            "--cpus-per-task=1",
            &format!("--chdir={}", dir.display()),
            &format!("--output={}/task-%a.log", dir.display()),
            &format!("--export={export}"),
            script.to_str().unwrap(),
        ],
        cluster.conf.as_deref(),
    )
    .unwrap();
    let logs: String = (1..=3)
        .map(|k| std::fs::read_to_string(dir.join(format!("task-{k}.log"))).unwrap_or_default())
        .collect();
    assert!(o.status.success(), "sbatch: {}\n{logs}", text(&o));
    for k in 1..=3 {
        assert!(
            shards.join(format!("shard-{k}-of-3.json")).exists(),
            "shard {k}: {logs}"
        );
    }
    let merged = dir.join("merged");
    let o = Command::new(bin)
        .args([
            "operability",
            "merge",
            shards.to_str().unwrap(),
            "--out",
            merged.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    common::assert_same_tables(&local, &merged);
    drop(cluster);
    let _ = std::fs::remove_dir_all(&dir);
}
