//! Cost of building a simulation (the initial gait plan and its check): `build_cost N`.
use triwheel::{Params, Simulation};
fn main() {
    let n: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(10);
    let p = Params::default();
    for check in [true, false] {
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            let _ = Simulation::with_plan_check(&p, 0.0, check).unwrap();
        }
        println!("plan check {check}: {:.2} ms per simulation", t0.elapsed().as_secs_f64() * 1e3 / n as f64);
    }
}
