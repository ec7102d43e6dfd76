//! Prescribed joint motion just before and after a time: `continuity T [EPS]`.
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (t, eps) = (a[0], *a.get(1).unwrap_or(&1e-9));
    let p = Params::default();
    let mut sim = Simulation::with_plan_check(&p, 0.0, false).unwrap();
    sim.advance_to(t - 0.001).unwrap();
    let b = sim.input.evaluate(&sim.model, t - eps).unwrap();
    let c = sim.input.evaluate(&sim.model, t + eps).unwrap();
    for i in 0..3 {
        for j in 0..3 {
            println!("leg {} joint {}: dq {:+.3e} dqd {:+.3e} dqdd {:+.3e}", i + 1, j + 1, c.legs[i].q[j] - b.legs[i].q[j], c.legs[i].qd[j] - b.legs[i].qd[j], c.legs[i].qdd[j] - b.legs[i].qdd[j]);
        }
    }
    println!("body vel jump {:?}", (c.plan.body.origin.vel - b.plan.body.origin.vel).as_slice());
    for i in 0..3 { println!("foot {} vel jump {:?} acc jump {:?}", i + 1, (c.plan.feet[i].vel - b.plan.feet[i].vel).as_slice(), (c.plan.feet[i].acc - b.plan.feet[i].acc).as_slice()); }
}
