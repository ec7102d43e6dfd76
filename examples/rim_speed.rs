//! Material speed of each rim point while on the ground, max per window: `rim_speed T1 WINDOW`.
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).take(2).map(|s| s.parse().unwrap()).collect();
    let p = Params::default();
    let mut sim = Simulation::with_plan_check(&p, 0.0, false).unwrap();
    let (mut t, dt) = (0.0, 1e-3);
    let mut worst = [0.0f64; 3];
    let mut path = [0.0f64; 3];
    let mut next = a[1];
    while t < a[0] - 1e-12 {
        t += dt;
        sim.advance_to(t).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        for i in 0..3 {
            if d.feet[i].contact.force.z > 0.0 {
                let v = d.feet[i].vel.xy().norm();
                worst[i] = worst[i].max(v);
                path[i] += v * dt;
            }
        }
        if t >= next - 1e-12 {
            println!("{t:.2}: max rim speed on ground (mm/s) {:.1} {:.1} {:.1}  path (mm) {:.2} {:.2} {:.2}", worst[0] * 1e3, worst[1] * 1e3, worst[2] * 1e3, path[0] * 1e3, path[1] * 1e3, path[2] * 1e3);
            worst = [0.0; 3];
            next += a[1];
        }
    }
}
