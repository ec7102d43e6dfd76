//! Where a run's right-hand sides go: counts per time window (and the step sizes there),
//! the table issue 13 asks for when the cost target is missed.
//! `cargo run --release --example rhs_profile -- [WINDOW_S] [NAME=VALUE ...]`
use triwheel::{Params, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let window: f64 = args.first().map(|s| s.parse().expect("window")).unwrap_or(0.1);
    let mut p = Params::default();
    for a in args.iter().skip(1) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let stop = p.gait.cycles as f64 * p.gait.cycle_period;
    let mut sim = Simulation::new(&p).expect("simulation");
    let n = (stop / window).round() as usize;
    let (mut rhs0, mut acc0, mut rej0) = (0, 0, 0);
    println!("{:>7} {:>7} {:>6} {:>5} {:>9}", "t0 (s)", "rhs", "steps", "rej", "mean h");
    let mut rows = Vec::new();
    for i in 0..n {
        for j in 1..=100 {
            sim.advance_to((i as f64 + j as f64 / 100.0) * window).expect("advance");
        }
        let st = sim.integrator.stats();
        let (rhs, acc, rej) = (st.evaluations - rhs0, st.accepted - acc0, st.rejected - rej0);
        (rhs0, acc0, rej0) = (st.evaluations, st.accepted, st.rejected);
        rows.push((i as f64 * window, rhs, acc, rej));
        println!("{:7.3} {:7} {:6} {:5} {:7.3}ms", i as f64 * window, rhs, acc, rej, 1e3 * window / acc.max(1) as f64);
    }
    println!("total rhs {rhs0}, steps {acc0} accepted, {rej0} rejected");
}
