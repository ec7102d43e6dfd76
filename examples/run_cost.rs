//! Where one study run's model time goes, as a worker's run spends it: building the simulation
//! (the initial plan), advancing 1 ms at a time, and the outputs at each point as fmi2DoStep computes them.
//! `cargo run --release --example run_cost -- [RUNS] [NAME=VALUE ...] [stop=SECONDS]` (the stop
//! time defaults to the walk's cycles; a drive, `mode=drive`, needs one).
use std::time::Instant;
use triwheel::{Params, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: usize = args.first().map(|s| s.parse().expect("runs")).unwrap_or(10);
    let mut p = Params::default();
    let mut stop = None;
    for a in args.iter().skip(1) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        if n == "stop" {
            stop = Some(v.parse::<f64>().expect("stop time"));
            continue;
        }
        p.set_by_name(n, v).expect("parameter");
    }
    let stop = stop.unwrap_or(p.gait.cycles as f64 * p.gait.cycle_period);
    let n = (stop / 1e-3).round() as usize;
    let (mut t_new, mut t_adv, mut t_out) = (0.0, 0.0, 0.0);
    let mut out = Vec::new();
    let mut evaluations = 0;
    for _ in 0..runs {
        let t = Instant::now();
        let mut sim = Simulation::new(&p).expect("simulation");
        t_new += t.elapsed().as_secs_f64();
        for i in 1..=n {
            let t = Instant::now();
            sim.advance_to(i as f64 * 1e-3).expect("advance");
            let t1 = Instant::now();
            // As the FMU's fmi2DoStep computes them (the bookkeeping waits for a host to ask).
            sim.outputs(triwheel::outputs::OutputSet::WithoutBookkeeping, &mut out).expect("outputs");
            t_adv += (t1 - t).as_secs_f64();
            t_out += t1.elapsed().as_secs_f64();
        }
        evaluations = sim.integrator.stats().evaluations;
    }
    let r = runs as f64 * 1e-3;
    println!(
        "per run: new {:.1} ms, advance {:.1} ms, outputs {:.1} ms, total {:.1} ms",
        t_new / r,
        t_adv / r,
        t_out / r,
        (t_new + t_adv + t_out) / r
    );
    println!(
        "right-hand sides per run: {evaluations} over {stop} s ({:.0} per simulated second)",
        evaluations as f64 / stop
    );
    // Instruction counts depend on the sweep's path (TRIWHEEL_CPU_PATH forces one).
    println!("cpu path: {}", triwheel::dynamics::cpu_dispatch::path().name());
}
