//! Right-hand sides and accepted steps per window: `step_sizes T1 WINDOW [NAME=VALUE..]`.
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).take(2).map(|s| s.parse().unwrap()).collect();
    let mut p = Params::default();
    for a in std::env::args().skip(3) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let mut sim = Simulation::with_plan_check(&p, 0.0, false).unwrap();
    let (mut t, mut last) = (0.0, sim.integrator.stats());
    while t < a[0] - 1e-12 {
        t += a[1];
        sim.advance_to(t).unwrap();
        let s = sim.integrator.stats();
        println!("{t:.2}: rhs {:6} accepted {:5} rejected {:4}", s.evaluations - last.evaluations, s.accepted - last.accepted, s.rejected - last.rejected);
        last = s;
    }
}
