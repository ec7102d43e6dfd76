//! Planned body and feet against the actual contact points: `plan_feet T0 T1 DT`.
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).take(3).map(|s| s.parse().unwrap()).collect();
    let p = Params::default();
    let mut sim = Simulation::with_plan_check(&p, 0.0, false).unwrap();
    let mut t = 0.0;
    while t < a[1] {
        t += a[2];
        if sim.advance_to(t).is_err() { println!("failed at {t}"); break; }
        if t >= a[0] {
            let (pres, d) = sim.evaluate().unwrap();
            let b = pres.plan.body.origin.pos;
            print!("{t:.2} body ({:+.4},{:+.4})", b.x, b.y);
            for i in 0..3 {
                let f = pres.plan.feet[i].pos;
                print!(" | {} ({:+.4},{:+.4}) act ({:+.4},{:+.4}) v ({:+.4},{:+.4})", i + 1, f.x, f.y, d.feet[i].point.x, d.feet[i].point.y, pres.plan.feet[i].vel.x, pres.plan.feet[i].vel.y);
            }
            println!();
        }
    }
}
