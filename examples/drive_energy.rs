//! The driving mode's energy control (docs/driving.md): the power balance of a 5 s drive into
//! a 1 m circle at 0.5 m/s against `driving.energy_tol`, with the right-hand sides each costs.
//! `cargo run --release --example drive_energy`
use triwheel::params::{Mode, Params};

fn main() {
    for etol in [3e-5, 3e-6, 2e-6, 1e-6] {
        let mut p = Params { mode: Mode::Drive, ..Default::default() };
        p.driving.speed = 0.5;
        p.driving.turn_radius = 1.0;
        p.driving.turn_start = 1.2;
        p.driving.energy_tol = etol;
        let b = triwheel::walk_metrics::energy_balance(&p, 5.0, 1e-3).expect("energy balance");
        let err = b.errors.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let mut sim = triwheel::Simulation::new(&p).expect("simulation");
        sim.advance_to(5.0).expect("advance");
        println!(
            "driving.energy_tol {etol:e} W: balance {:.2e} of the integral of |P| ({:.4} J), {} right-hand sides",
            err / b.abs_work,
            b.abs_work,
            sim.integrator.stats().evaluations
        );
    }
}
