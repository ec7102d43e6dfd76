//! The power balance from the outputs over a run at the configured solver: kinetic + potential
//! change minus the integrated work of actuators and ground, against the integral of |P|.
//! `cargo run --release --example energy_balance -- [NAME=VALUE ...]`
use triwheel::{Params, Simulation};

fn main() {
    let mut p = Params::default();
    for a in std::env::args().skip(1) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let mut sim = Simulation::new(&p).unwrap();
    let (_, d0) = sim.evaluate().unwrap();
    let e0 = d0.kinetic_energy + d0.potential_energy;
    let (mut abs_work, mut prev) = (0.0, d0.power_actuators.abs() + d0.power_contact.abs());
    let dt = 1e-3;
    let mut last_err = 0.0;
    for k in 1..=4600 {
        sim.advance_to(k as f64 * dt).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        let now = d.power_actuators.abs() + d.power_contact.abs();
        abs_work += 0.5 * (prev + now) * dt;
        prev = now;
        let err = d.kinetic_energy + d.potential_energy - e0 - sim.state.work_actuators - sim.state.work_contact;
        if (err - last_err).abs() > 1e-6 {
            println!("t {:.3}: balance error {err:+.3e} J (step {:+.2e})", sim.time(), err - last_err);
        }
        last_err = err;
    }
    println!("end: balance error {last_err:+.3e} J, integral |P| {abs_work:.4} J, ratio {:.2e}", last_err.abs() / abs_work);
}
