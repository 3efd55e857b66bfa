use gangway::hydraulic_circuits::Circuits;
use gangway::Model;
use hydraulics::mass_load::MassLoad;
use hydraulics::{ActuatorMotion, Integrator};

fn run(dt: f64, iters: u32, print: bool) -> Vec<(f64, f64, f64)> {
    let model = Model::embedded().unwrap();
    let mut c = Circuits::new(&model.params, "x").unwrap().luffing;
    c.set_integrator(Integrator::Implicit { max_iterations: iters, tolerance_pa: 10.0, max_splits: 10 });
    let luff = model.luff_geometry();
    let x0 = luff.length(0.0) - model.params.luffing.cylinder.retracted_length_m;
    let m_eq = 227_000.0;
    let f_g = 717_297.5 / luff.length_rate_per_angle(0.0);
    c.preload(f_g);
    let mut mass = MassLoad::new(m_eq, x0);
    let mut out = vec![];
    let n = (6.0 / dt).round() as usize;
    for k in 0..n {
        let t = k as f64 * dt;
        let u = if t >= 1.0 && t < 4.0 { 0.5 } else { 0.0 };
        let motion = ActuatorMotion { position: mass.position, velocity: mass.velocity };
        let load = c.actuator_load(&motion);
        mass.step_with(&load, -f_g, dt);
        c.step(u, ActuatorMotion { position: mass.position, velocity: mass.velocity }, dt).unwrap();
        out.push((t + dt, c.actuator_a_pressure_pa() / 1e5, mass.position));
        if print && k % ((0.25 / dt) as usize) == 0 {
            let p = c.pressures();
            println!("t {:.3} pA {:.2} pB {:.2} pP {:.2} pVA {:.2} x {:.4} v {:.4} spool {:.3}", t, p[3]/1e5, p[4]/1e5, p[0]/1e5, p[1]/1e5, mass.position, mass.velocity, c.spool_position());
        }
    }
    let w = c.work(); if print || true { println!("dt {dt}: steps {} iterations {} ({:.2}/step) splits {}", w.steps, w.iterations, w.iterations as f64 / w.steps as f64, w.splits); }
    out
}

fn main() {
    let reference = run(1e-3 / 16.0, 6, false);
    for (dt, it) in [(1e-3, 6), (1e-3, 3), (5e-4, 6), (2e-3, 6)] {
        let r = run(dt, it, dt == 1e-3 && it == 6);
        let ratio = (dt / (1e-3 / 16.0)).round() as usize;
        let mut max_err: f64 = 0.0;
        let mut peak: f64 = 0.0;
        for (k, (t, p, _x)) in r.iter().enumerate() {
            let (tr, pr, _) = reference[(k + 1) * ratio - 1];
            assert!((t - tr).abs() < 1e-9);
            max_err = max_err.max((p - pr).abs());
            peak = peak.max(pr);
        }
        let last = r.last().unwrap();
        let lr = reference.last().unwrap();
        println!("dt {dt} it {it}: max pA err {max_err:.3} bar of peak {peak:.2} ({:.3} %), final {:.3} vs {:.3} bar, x {:.5} vs {:.5}", 100.0 * max_err / peak, last.1, lr.1, last.2, lr.2);
    }
}
