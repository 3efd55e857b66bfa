//! The cluster jobs as their schedulers read them. The Slurm array runs on a real Slurm in
//! tests/slurm.rs; no Kubernetes runs here, so its manifest is read as YAML and held to what
//! the manual says it does: an Indexed Job whose pods each run shard index + 1 of
//! `completions` into one shared volume.

use yaml_rust2::{Yaml, YamlLoader};

fn manifest() -> Yaml {
    let text = include_str!("../deploy/k8s/operability-job.yaml");
    let mut docs = YamlLoader::load_from_str(text).expect("the manifest is YAML");
    assert_eq!(docs.len(), 1, "one document");
    docs.remove(0)
}

#[test]
fn the_kubernetes_manifest_is_an_indexed_job_of_one_shard_per_completion() {
    let m = manifest();
    assert_eq!(m["apiVersion"].as_str(), Some("batch/v1"));
    assert_eq!(m["kind"].as_str(), Some("Job"));
    assert_eq!(m["metadata"]["name"].as_str(), Some("gangway-operability"));
    let spec = &m["spec"];
    assert_eq!(spec["completionMode"].as_str(), Some("Indexed"));
    let completions = spec["completions"].as_i64().expect("completions");
    assert!(completions >= 1);
    assert!(spec["parallelism"].as_i64().unwrap() <= completions);
    let pod = &spec["template"]["spec"];
    assert_eq!(pod["restartPolicy"].as_str(), Some("Never"));
    let containers = pod["containers"].as_vec().unwrap();
    assert_eq!(containers.len(), 1);
    let c = &containers[0];
    // The shard count the command divides by is the job's completions.
    let env: Vec<(&str, &str)> = c["env"]
        .as_vec()
        .unwrap()
        .iter()
        .map(|e| (e["name"].as_str().unwrap(), e["value"].as_str().unwrap()))
        .collect();
    let shards = env.iter().find(|(n, _)| *n == "SHARDS").expect("SHARDS").1;
    assert_eq!(shards.parse::<i64>().unwrap(), completions);
    // Shard index + 1 of SHARDS, into the shared volume, with both cores.
    assert_eq!(
        c["command"].as_vec().unwrap(),
        &vec![Yaml::String("/bin/sh".into()), Yaml::String("-c".into())]
    );
    let args = c["args"].as_vec().unwrap()[0].as_str().unwrap();
    for part in [
        "gangway operability $STUDY_ARGS",
        "--shard \"$((JOB_COMPLETION_INDEX + 1))/$SHARDS\"",
        "--out /results",
        "--jobs 2",
    ] {
        assert!(args.contains(part), "{part:?} not in {args:?}");
    }
    assert_eq!(c["resources"]["requests"]["cpu"].as_str(), Some("2"));
    let mount = &c["volumeMounts"].as_vec().unwrap()[0];
    assert_eq!(mount["mountPath"].as_str(), Some("/results"));
    let volume = &pod["volumes"].as_vec().unwrap()[0];
    assert_eq!(mount["name"], volume["name"]);
    assert!(volume["persistentVolumeClaim"]["claimName"]
        .as_str()
        .is_some());
}

/// The shard arguments the pods build are what `gangway operability` takes: every index of
/// the job, 0 to completions − 1, gives a shard K/N that the study runs.
#[test]
fn every_shard_the_pods_name_is_one_the_study_takes() {
    let m = manifest();
    let n = m["spec"]["completions"].as_i64().unwrap();
    let shards: Vec<String> = (0..n).map(|index| format!("{}/{n}", index + 1)).collect();
    for s in &shards {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_gangway"))
            .args([
                "operability",
                "--shard",
                s,
                "--hs-m",
                "1:1:1",
                "--tp-s",
                "8:8:1",
            ])
            .args(["--heading-deg", "180:180:1", "--duration-s", "1", "--out"])
            .arg(std::env::temp_dir().join(format!("gangway-k8s-{}", std::process::id())))
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "--shard {s}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let _ = std::fs::remove_dir_all(
        std::env::temp_dir().join(format!("gangway-k8s-{}", std::process::id())),
    );
}
