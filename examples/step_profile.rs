//! Integrator statistics of one default walking cycle: wall time, accepted and rejected steps,
//! right-hand sides. `cargo run --release --example step_profile -- [OUT_DT] [K] [RTOL] [METHOD] [sliding]`
//! (METHOD: ros34pw2, the default; rosenbrock, the triple; dopri5; `sliding` sets solver.sliding)
//! (K with critical damping c1 = c2 = 2 sqrt(1.7 K); RTOL with atol = rtol / 100).
use triwheel::{Params, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| args.get(i).map(|s| s.parse().expect("a number")).unwrap_or(d);
    let (dt, k) = (arg(1, 1e-3), arg(2, 1e5));
    let mut p = Params::default();
    if let Some(r) = args.get(3) {
        p.solver.rtol = r.parse().expect("a number");
        p.solver.atol = p.solver.rtol * 1e-2;
    }
    if let Some(m) = args.get(4) {
        p.solver.method = match m.as_str() {
            "dopri5" => triwheel::params::Method::Dopri5,
            "rosenbrock" => triwheel::params::Method::Rosenbrock,
            "ros34pw2" => triwheel::params::Method::Ros34pw2,
            other => panic!("unknown method {other}: ros34pw2, rosenbrock or dopri5"),
        };
    }
    p.solver.sliding = args.get(5).map(|s| s == "sliding").unwrap_or(false);
    if k != 1e5 {
        p.contact.k = k;
        let c = 2.0 * (k * 1.7f64).sqrt();
        p.contact.c1 = c;
        p.contact.c2 = c;
    }
    let t = std::time::Instant::now();
    let mut s = Simulation::new(&p).unwrap();
    let n = (4.6 / dt).round() as usize;
    for i in 1..=n {
        s.advance_to(i as f64 * dt).unwrap();
    }
    let e = t.elapsed().as_secs_f64();
    println!(
        "output step {dt:e} s, k {k:e} N/m: wall {e:.4} s ({:.1}x real time); {:?}",
        4.6 / e,
        s.integrator.stats()
    );
}
