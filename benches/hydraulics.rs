//! One hydraulic step of each circuit, in ns, on its fixed equivalent load at the default
//! 1 ms step, in three states: holding (valve centred, the common case in wave scenarios),
//! moving steadily at half command, and the luffing step cycle of fig. 4.5.

use criterion::{criterion_group, criterion_main, Criterion};
use gangway::studies::component_rates::{hydraulic_rigs, HydraulicRig};
use gangway::Model;
use hydraulics::mass_load::MassLoad;
use hydraulics::ActuatorMotion;

fn rigs(model: &Model) -> [HydraulicRig; 3] {
    hydraulic_rigs(model).unwrap()
}

fn bench(c: &mut Criterion) {
    let model = Model::embedded().unwrap();
    let dt = gangway::sim::simulation::Stepping::from_params(&model.params).hydraulic_step_s();
    let names = ["slew", "luffing", "telescope"];
    for (state, command) in [("hold", 0.0), ("moving", 0.5)] {
        let mut all = rigs(&model);
        for rig in all.iter_mut() {
            for _ in 0..3000 {
                rig.step(command, dt); // reach the steady state first
            }
        }
        for (rig, name) in all.iter_mut().zip(names) {
            c.bench_function(&format!("{name}/{state}"), |b| {
                b.iter(|| rig.step(command, dt))
            });
        }
        c.bench_function(&format!("all_three/{state}"), |b| {
            b.iter(|| {
                for rig in all.iter_mut() {
                    rig.step(command, dt);
                }
            })
        });
    }
    // The whole luffing step cycle: 6 s, half command from 1 s to 4 s.
    c.bench_function("luffing/step_cycle_6000_steps", |b| {
        b.iter_batched(
            || rigs(&model).into_iter().nth(1).unwrap(),
            |mut rig| {
                for k in 0..6000 {
                    let t = k as f64 * dt;
                    rig.step(if (1.0..4.0).contains(&t) { 0.5 } else { 0.0 }, dt);
                }
                rig
            },
            criterion::BatchSize::SmallInput,
        )
    });
    // The linear solve alone.
    let jac = [
        [-3e-9, 1e-9, 0.0, 0.0, 0.0],
        [1e-9, -2e-9, 1e-9, 0.0, 0.0],
        [0.0, 1e-9, -2e-9, 1e-9, 2e-10],
        [0.0, 0.0, 1e-9, -2e-9, 1e-9],
        [0.0, 0.0, 0.0, 1e-9, -2e-9],
    ];
    let cdt = [1.1e-9; 5];
    c.bench_function("solve_5x5", |b| {
        b.iter(|| {
            let mut rhs = std::hint::black_box([1e-3, 2e-3, -1e-3, 0.0, 5e-4]);
            hydraulics::network::solve_shifted(5, &cdt, std::hint::black_box(&jac), &mut rhs);
            rhs
        })
    });
    // The mechanical side alone, to separate it out.
    let load = rigs(&model)[0]
        .circuit
        .actuator_load(&ActuatorMotion::default());
    let mut m = MassLoad::new(1e6, 0.0);
    c.bench_function("mass_load_implicit_friction", |b| {
        b.iter(|| m.step_with(&load, 0.0, dt))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
