//! The walk as a robot engineer reads it: every liftoff and touchdown with its contact
//! switches and rim speed against the plan, slip, tilt, progress, torques, cost.
//! `cargo run --release --example walk_report -- [CYCLES] [K] [NAME=VALUE ...]`
//! (K with critical damping c1 = c2 = 2 sqrt(1.7 K), as the step_profile example).
use triwheel::{Params, walk_metrics};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut p = Params::default();
    let cycles: u32 = args.first().map(|s| s.parse().expect("cycles")).unwrap_or(1);
    p.gait.cycles = cycles;
    if let Some(k) = args.get(1).map(|s| s.parse::<f64>().expect("k"))
        && k != 1e5
    {
        let c = 2.0 * (k * 1.7f64).sqrt();
        (p.contact.k, p.contact.c1, p.contact.c2) = (k, c, c);
    }
    for a in args.iter().skip(2) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let stop =
        std::env::var("STOP").ok().map(|s| s.parse().expect("STOP")).unwrap_or(cycles as f64 * p.gait.cycle_period);
    let t0 = std::time::Instant::now();
    let r = walk_metrics::run(&p, stop, 1e-3).expect("run");
    print!("{}", r.describe(&p));
    println!("wall {:.3} s (with the contact trace)", t0.elapsed().as_secs_f64());
}
