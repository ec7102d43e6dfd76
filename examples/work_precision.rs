//! Work-precision of the integrators on the default walking cycle: wall time and steps against
//! the worst joint-torque error (outside 5 ms windows around contact switches) relative to
//! Dormand–Prince at rtol 1e-10. `cargo run --release --example work_precision`.
#![allow(clippy::needless_range_loop)]

use triwheel::params::Method;
use triwheel::{Params, Simulation};

type Rows = (Vec<[f64; 3]>, Vec<[[f64; 3]; 3]>);

fn run(p: &Params) -> (Rows, f64, u64) {
    let t = std::time::Instant::now();
    let mut sim = Simulation::new(p).unwrap();
    let mut fz = Vec::new();
    let mut tau = Vec::new();
    for k in 0..=4600 {
        sim.advance_to(k as f64 * 1e-3).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        fz.push([d.feet[0].contact.force.z, d.feet[1].contact.force.z, d.feet[2].contact.force.z]);
        tau.push(d.tau);
    }
    ((fz, tau), t.elapsed().as_secs_f64(), sim.integrator.stats().evaluations)
}

fn switches(fz: &[[f64; 3]]) -> Vec<usize> {
    let mut s = Vec::new();
    for k in 1..fz.len() {
        for l in 0..3 {
            if (fz[k - 1][l] > 0.0) != (fz[k][l] > 0.0) {
                s.push(k);
            }
        }
    }
    s
}

fn main() {
    // K=<N/m> runs the comparison on that ground stiffness at critical damping (c1 = c2 = 2 sqrt(1.7 K)).
    let mut base = Params::default();
    if let Ok(k) = std::env::var("K") {
        let k: f64 = k.parse().expect("K");
        let c = 2.0 * (1.7 * k).sqrt();
        (base.contact.k, base.contact.c1, base.contact.c2) = (k, c, c);
    }
    let mut r = base;
    r.solver.method = Method::Dopri5;
    r.solver.rtol = 1e-10;
    r.solver.atol = 1e-12;
    r.solver.atol_velocity = 1e-12;
    let ((fz_ref, tau_ref), _, _) = run(&r);
    let sw_ref = switches(&fz_ref);
    let args: Vec<String> = std::env::args().skip(1).collect();
    let method = |a: &str| match a {
        "dopri5" => Method::Dopri5,
        "rosenbrock" => Method::Rosenbrock,
        _ => Method::Ros34pw2,
    };
    let methods: Vec<Method> = if args.is_empty() {
        vec![Method::Ros34pw2, Method::Rosenbrock, Method::Dopri5]
    } else {
        args.iter().map(|a| method(a)).collect()
    };
    println!(
        "{:<11} {:>8} {:>8} {:>9} {:>9} {:>12} {:>10}",
        "method", "rtol", "atol", "wall s", "rhs", "max err N m", "at t s"
    );
    for m in methods {
        // PAIRS="rtol:atol,..." replaces the default grid (e.g. to scan atol at a fixed rtol).
        let pairs: Vec<(f64, f64)> = match std::env::var("PAIRS") {
            Ok(s) => s
                .split(',')
                .map(|p| {
                    let (r, a) = p.split_once(':').expect("PAIRS: rtol:atol,...");
                    (r.parse().expect("rtol"), a.parse().expect("atol"))
                })
                .collect(),
            Err(_) => vec![(1e-4, 1e-6), (1e-5, 1e-7), (1e-6, 1e-8), (1e-7, 1e-9)],
        };
        for (rtol, atol) in pairs {
            let mut p = base;
            p.solver.method = m;
            p.solver.rtol = rtol;
            p.solver.atol = atol;
            // VATOL=<m/s> sets solver.atol_velocity (default 0: solver.atol).
            if let Ok(v) = std::env::var("VATOL") {
                p.solver.atol_velocity = v.parse().expect("VATOL");
            }
            let ((fz, tau), wall, rhs) = run(&p);
            let mut sw = switches(&fz);
            sw.extend(&sw_ref);
            let mut worst = (0.0, 0.0);
            for k in 0..tau.len() {
                if sw.iter().any(|&s| (k as i64 - s as i64).abs() <= 5) {
                    continue;
                }
                for i in 0..3 {
                    for j in 0..3 {
                        let e = (tau[k][i][j] - tau_ref[k][i][j]).abs();
                        if e > worst.0 {
                            worst = (e, k as f64 * 1e-3);
                        }
                    }
                }
            }
            println!(
                "{:<11} {:>8.0e} {:>8.0e} {:>9.4} {:>9} {:>12.3e} {:>10.3}",
                format!("{m:?}"),
                rtol,
                atol,
                wall,
                rhs,
                worst.0,
                worst.1
            );
        }
    }
}
