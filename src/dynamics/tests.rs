//! Unit tests that need the sweep's private instances: the rim height's acceleration against
//! finite differences along an accurate trajectory. In their own file so that `dynamics.rs`
//! holds only the entry point.

use super::*;
use crate::params::Method;
use crate::{Params, Simulation};

/// The rim height's acceleration against the central difference of the rim point's vertical
/// velocity along an accurate trajectory (DoPri5 at rtol 1e-11), for a wheel in the air and
/// wheels on the ground. The rate of the height itself is the material point's vertical
/// velocity (the lowest point is an extremum along the rim), checked the same way.
#[test]
fn rim_height_acceleration_is_the_rate_of_the_rim_points_vertical_velocity() {
    let mut p = Params::default();
    p.solver.method = Method::Dopri5;
    p.solver.rtol = 1e-11;
    p.solver.atol = 1e-13;
    p.solver.atol_velocity = 1e-13;
    let dt = 2e-5;
    // Away from the replan times (2.1 s is one: the plan's third derivative jumps there).
    for t in [0.5, 0.95, 2.13] {
        let mut sim = Simulation::new(&p).unwrap();
        let at = |sim: &mut Simulation, t: f64| {
            sim.advance_to(t).unwrap();
            let pres = sim.input.evaluate(&sim.scene, t).unwrap();
            cpu_dispatch::lanes::<false, true>(&sim.scene.model, &sim.scene.ground, &sim.state.base, &pres.legs, None)
                .feet
        };
        // Fourth-order central differences: the swing foot's jerk (hundreds of m/s^3 in
        // its fast descent) leaves a second-order difference 1e-7 m/s off.
        let before2 = at(&mut sim, t - 2.0 * dt);
        let before = at(&mut sim, t - dt);
        let mid = at(&mut sim, t);
        let after = at(&mut sim, t + dt);
        let after2 = at(&mut sim, t + 2.0 * dt);
        for i in 0..3 {
            let fd_acc =
                (8.0 * (after[i].vel.z - before[i].vel.z) - (after2[i].vel.z - before2[i].vel.z)) / (12.0 * dt);
            let fd_vel =
                (8.0 * (after[i].point.z - before[i].point.z) - (after2[i].point.z - before2[i].point.z)) / (12.0 * dt);
            let height_acc = mid[i].height_acc.unwrap();
            let scale = 1.0 + height_acc.abs();
            assert!(
                (fd_acc - height_acc).abs() < 1e-5 * scale,
                "t {t} foot {}: h'' {height_acc} vs difference {fd_acc}",
                i + 1,
            );
            assert!(
                (fd_vel - mid[i].vel.z).abs() < 1e-8,
                "t {t} foot {}: h' {} vs difference {fd_vel}",
                i + 1,
                mid[i].vel.z
            );
        }
    }
}
