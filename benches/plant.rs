//! Real-time factor of each backend: 60 s of the severe sea state (eq. 4.1) from the parked
//! pose with all hydraulics on, at the default steps, on one core. Prints simulated seconds
//! per wall second.

use std::sync::atomic::AtomicBool;

use criterion::{criterion_group, criterion_main, Criterion};
use gangway::scenario::{Overrides, Scenario};
use gangway::sim::plant::Backend;
use gangway::studies::run::{run as run_scenario, RunOptions};
use gangway::Model;

const DURATION_S: f64 = 60.0;

/// The shipped severe-waves scenario for 60 s on `backend`, through the one runner.
fn run(model: &Model, backend: Backend) -> f64 {
    let mut overrides = Overrides::new();
    overrides.duration_s(DURATION_S).backend(backend);
    let scenario = Scenario::load_with(model, "severe-waves", &overrides).unwrap();
    let stop = AtomicBool::new(false);
    let opts = RunOptions {
        realtime: false,
        sinks: Vec::new(),
        stop: &stop,
        controller: None,
    };
    run_scenario(model, &scenario, opts).unwrap().sim_time_s
}

fn bench(c: &mut Criterion) {
    let model = Model::embedded().unwrap();
    let mut group = c.benchmark_group("severe_waves_60s");
    group.sample_size(10);
    for backend in [Backend::Multibody, Backend::Equivalent] {
        group.bench_function(backend.name(), |b| b.iter(|| run(&model, backend)));
        let t0 = std::time::Instant::now();
        let reps = 3;
        for _ in 0..reps {
            std::hint::black_box(run(&model, backend));
        }
        let wall = t0.elapsed().as_secs_f64() / reps as f64;
        println!(
            "{}: real-time factor {:.0} (60 s simulated in {:.3} s)",
            backend.name(),
            DURATION_S / wall,
            wall
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
