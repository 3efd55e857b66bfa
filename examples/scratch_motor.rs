use gangway::hydraulic_circuits::Circuits;
use gangway::Model;
use hydraulics::mass_load::MassLoad;
use hydraulics::ActuatorMotion;
use std::time::Instant;

fn main() {
    let model = Model::embedded().unwrap();
    let cs = Circuits::new(&model.params, "x").unwrap();
    // slew: inertia ~1.05e6 kg m2; telescope: mass 2911 kg (+ winch)
    for (mut c, inertia, name) in [(cs.slew.clone(), 1.05e6, "slew"), (cs.telescope.clone(), 2911.0, "telescope")] {
        let dt = 1e-3;
        let mut m = MassLoad::new(inertia, 1.0);
        let t0 = Instant::now();
        let n = 20_000;
        for k in 0..n {
            let t = k as f64 * dt;
            let u = if t >= 1.0 && t < 11.0 { 1.0 } else { 0.0 };
            let load = c.actuator_load(&ActuatorMotion { position: m.position, velocity: m.velocity });
            m.step_with(&load, 0.0, dt);
            c.step(u, ActuatorMotion { position: m.position, velocity: m.velocity }, dt).unwrap();
            if k % 1000 == 999 { let w = c.work(); println!("  splits so far {} iters {}", w.splits, w.iterations); }
            if k % 1000 == 0 {
                let p = c.pressures();
                println!("{name} t {t:.1} p {:.1?} bar v {:.4} x {:.3}", p.map(|x| (x / 1e4).round() / 10.0), m.velocity, m.position);
            }
        }
        let el = t0.elapsed();
        let w = c.work();
        println!("{name}: {:.0} ns/step, iterations/step {:.2}, splits {}", el.as_nanos() as f64 / n as f64, w.iterations as f64 / w.steps as f64, w.splits);
    }
}
