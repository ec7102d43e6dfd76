//! The power balance from the outputs over a run at the configured solver: kinetic + potential
//! change minus the integrated work of actuators and ground, where it moves by more than 1 uJ
//! in one output step, against the integral of |P|, at the end and at its largest.
//! `cargo run --release --example energy_balance -- [NAME=VALUE ...]`
use triwheel::{Params, walk_metrics};

fn main() {
    let mut p = Params::default();
    for a in std::env::args().skip(1) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let b = walk_metrics::energy_balance(&p, p.gait.cycle_period, 1e-3).expect("run");
    let mut last = 0.0;
    let (mut worst, mut worst_t) = (0.0f64, 0.0);
    for (t, err) in b.times.iter().zip(&b.errors) {
        if (err - last).abs() > 1e-6 {
            println!("t {t:.3}: balance error {err:+.3e} J (step {:+.2e})", err - last);
        }
        if err.abs() > worst {
            (worst, worst_t) = (err.abs(), *t);
        }
        last = *err;
    }
    println!(
        "end: balance error {last:+.3e} J, integral |P| {:.4} J, ratio {:.2e}; largest {worst:.3e} J at {worst_t:.3} s, ratio {:.2e}",
        b.abs_work,
        last.abs() / b.abs_work,
        worst / b.abs_work
    );
}
