//! Outputs (1 ms) with a wheel on the sliding branch, and when: `sliding_count [NAME=VALUE..]`.
use triwheel::{Params, Simulation};
fn main() {
    let mut p = Params::default();
    p.solver.sliding = true;
    for a in std::env::args().skip(1) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let mut sim = Simulation::new(&p).unwrap();
    let mut times = Vec::new();
    for k in 1..=4600 {
        sim.advance_to(k as f64 * 1e-3).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        for (i, f) in d.feet.iter().enumerate() {
            if f.contact.sliding.is_some() {
                times.push((sim.time(), i + 1));
            }
        }
    }
    println!("{} sliding outputs; first {:?}; last {:?}; rhs {}", times.len(), times.first(), times.last(), sim.integrator.stats().evaluations);
}
