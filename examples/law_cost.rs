//! The default cycle's cost under each contact law over the ground stiffness (issue 15's table):
//! right-hand sides, steps, wall time, and the worst torque error against Dormand–Prince at
//! rtol 1e-10 (every velocity to 1e-12 m/s) outside 5 ms of the switches.
//!
//!     cargo run --release --example law_cost [K ...] [NAME=VALUE ...]
//!
//! K defaults to 1e4 ... 1e8 N/m, the accuracy contract's range. The NAME=VALUE settings apply
//! after the law's ground, to the tested run and its reference alike (the reference then takes
//! its own method and tolerances): `solver.energy_tol=4e-5` measures another energy tolerance
//! over the range. Each row also gives the power balance (the
//! largest over the 1 ms outputs, of the integral of |P|).
//!
//! At each k the paper's laws get critical damping for a third of the robot's mass
//! (c1 = c2 = 2 sqrt(k m / 3)); Hunt–Crossley gets the k that gives the paper's static sinkage
//! under the mean foot load F = m g / 3 (k_hc = k^n F^(1-n)) and the alpha that gives that c1 at
//! the static point (alpha = 2 c1 / (3 F)), with c2 the same c.

use triwheel::params::{ContactLaw, Method, Params};
use triwheel::simulation::Simulation;

/// (RHS, accepted, rejected, wall s, the nine torques every 1 ms, contact switch times, the
/// largest power balance over the outputs of the integral of |P|).
type Run = (u64, u64, u64, f64, Vec<[[f64; 3]; 3]>, Vec<f64>, f64);

fn run(p: &Params) -> triwheel::error::Result<Run> {
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(p)?;
    let mut tau = Vec::with_capacity(4601);
    let mut contact = Vec::with_capacity(4601);
    let mut balance = None;
    for k in 0..=4600 {
        sim.advance_to(k as f64 * 1e-3)?;
        let (_, d) = sim.evaluate()?;
        match &mut balance {
            None => balance = Some(triwheel::walk_metrics::BalanceTracker::new(&d, 1e-3)),
            Some(b) => b.record(&sim, &d),
        }
        tau.push(d.tau);
        contact.push(d.feet.map(|f| f.contact.force.z > 0.0));
    }
    let wall = t0.elapsed().as_secs_f64();
    let s = sim.integrator.stats();
    let switches = (1..contact.len()).filter(|&k| contact[k] != contact[k - 1]).map(|k| k as f64 * 1e-3).collect();
    // The power balance from the outputs: the largest |kinetic + potential change - work| at any
    // 1 ms output over the integral of |P| (the contract's 1e-6).
    let b = balance.expect("at least the start").finish();
    let worst_balance = b.errors.iter().fold(0.0f64, |a, e| a.max(e.abs())) / b.abs_work;
    Ok((s.evaluations, s.accepted, s.rejected, wall, tau, switches, worst_balance))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let sets: Vec<(String, String)> =
        args.iter().filter_map(|a| a.split_once('=').map(|(n, v)| (n.to_string(), v.to_string()))).collect();
    let ks: Vec<f64> = {
        let a: Vec<f64> = args.iter().filter(|a| !a.contains('=')).map(|s| s.parse().expect("k")).collect();
        if a.is_empty() { vec![1e4, 1e5, 1e6, 1e7, 1e8] } else { a }
    };
    let base = Params::default();
    let mass = base.total_mass();
    let load = base.mean_foot_load();
    println!(
        "law            k (N/m)   c (N s/m)  RHS      accepted rejected  wall (s)  worst |dtau| (N m)                  power balance"
    );
    for &k in &ks {
        let c = 2.0 * (k * mass / 3.0).sqrt();
        for law in [ContactLaw::Paper, ContactLaw::PaperCoulomb, ContactLaw::HuntCrossley] {
            let mut p = base;
            p.contact.law = law;
            (p.contact.k, p.contact.c1, p.contact.c2) = (k, c, c);
            if law == ContactLaw::HuntCrossley {
                p.contact = p.contact.hunt_crossley_like(load);
            }
            for (n, v) in &sets {
                p.set_by_name(n, v).expect("parameter");
            }
            let name = triwheel::params::LAW_CHOICES[law as usize];
            let mut r = p;
            // Every velocity to 1e-12 m/s too: left to the default it would be atol_force / c,
            // the tested run's own velocity tolerance (6e-7 m/s on the default ground).
            (r.solver.method, r.solver.rtol, r.solver.atol, r.solver.atol_velocity) =
                (Method::Dopri5, 1e-10, 1e-12, 1e-12);
            let ((rhs, acc, rej, wall, tau, switches, worst_bal), (_, _, _, _, ref_tau, ref_switches, _)) =
                match (run(&p), run(&r)) {
                    (Ok(a), Ok(b)) => (a, b),
                    (Err(e), _) | (_, Err(e)) => {
                        println!("{name:<14} {k:<9.0e} {c:<10.0} failed: {e}");
                        continue;
                    }
                };
            let (mut worst, mut at) = (0.0f64, (0.0, 0, 0));
            for (n, (a, b)) in tau.iter().zip(&ref_tau).enumerate() {
                let t = n as f64 * 1e-3;
                if switches.iter().chain(&ref_switches).any(|s| (t - s).abs() <= 5e-3) {
                    continue;
                }
                for i in 0..3 {
                    for j in 0..3 {
                        let e = (a[i][j] - b[i][j]).abs();
                        if e > worst {
                            (worst, at) = (e, (t, i + 1, j + 1));
                        }
                    }
                }
            }
            let (t, i, j) = at;
            println!(
                "{name:<14} {k:<9.0e} {c:<10.0} {rhs:<8} {acc:<8} {rej:<9} {wall:<9.3} {worst:.1e} (leg {i} joint {j}, {t:.3} s) {worst_bal:.2e}"
            );
        }
    }
}
