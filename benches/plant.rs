//! Real-time factor of each backend: 60 s of the severe sea state (eq. 4.1) from the parked
//! pose with all hydraulics on, at the default steps, on one core. Prints simulated seconds
//! per wall second.

use criterion::{criterion_group, criterion_main, Criterion};
use gangway::plant::Backend;
use gangway::simulation::{Simulation, Stepping};
use gangway::vessel_motion::MotionSource;
use gangway::{JointPositions, Model};

const DURATION_S: f64 = 60.0;

fn run(model: &Model, backend: Backend) -> Simulation {
    let motion = MotionSource::sea_state(&model.params.sea_states["severe"], 0.0, 0.0);
    let mut s = Simulation::new(
        model,
        backend,
        &JointPositions::default(),
        motion,
        Stepping::from_model(model),
    )
    .unwrap();
    while s.time_s < DURATION_S - 1e-9 {
        s.step([0.0; 3]).unwrap();
    }
    s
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
