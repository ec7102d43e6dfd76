//! The sliding branch (`solver.sliding`): a resting wheel's vertical acceleration is its hold's,
//! an unloaded wheel at the surface is not held, and sliding takes the chatter out of a grazing
//! cycle.

use triwheel::Simulation;
use triwheel::params::Params;

/// A wheel on the sliding branch gets the platform acceleration that gives its rim point the
/// hold's target vertical acceleration -(2 zdot / T + z / T^2): checked by the central
/// difference of the rim point's vertical velocity (the natural kinematics, not the mixture the
/// share is solved from) between states a moment before and after, moved along that rate.
/// The default gait never grazes the ground (it pushes off and lands at a speed); this is
/// [`grazing`], every 0.25 ms, checked wherever a wheel rests.
#[test]
fn a_sliding_wheel_gets_the_vertical_acceleration_of_its_hold() {
    use triwheel::dynamics::{self, SLIDING_HOLD_TIME};
    use triwheel::ground::{Branch, Feet};
    use triwheel::state::StateRate;
    let mut p = grazing();
    p.solver.sliding = true;
    let mut sim = Simulation::new(&p).unwrap();
    let mut checked = 0;
    for k in 1..=18400 {
        let t = k as f64 * 2.5e-4;
        sim.advance_to(t).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        let modes = d.feet.map(|f| f.contact.branch());
        let Some(i) = modes.iter().position(|m| *m == Branch::Sliding) else { continue };
        let f = &d.feet[i];
        let lambda = f.contact.sliding.unwrap();
        assert!(
            (0.0..=1.0).contains(&lambda) && f.contact.height.abs() <= dynamics::RESTING_BAND,
            "t {t}: lambda {lambda}, height {}",
            f.contact.height
        );
        let target = -(2.0 * f.vel.z / SLIDING_HOLD_TIME + f.contact.height / (SLIDING_HOLD_TIME * SLIDING_HOLD_TIME));
        let s = sim.state;
        let rot = s.base.rot.to_rotation_matrix().into_inner();
        let rate = StateRate {
            pos: rot * s.base.twist.v,
            ang: s.base.twist.w,
            twist: d.base_acc,
            power_actuators: 0.0,
            power_contact: 0.0,
        };
        let dt = 1e-6;
        let vz = |sign: f64| {
            let y = s.retract(&rate.scaled(sign * dt), sign * dt);
            let pr = sim.input.evaluate(&sim.scene, y.time).unwrap();
            let held = dynamics::Options { feet: Feet::Held(modes), ..dynamics::Options::RATES };
            dynamics::evaluate(&sim.scene.model, &sim.scene.ground, &y.base, &pr.legs, &held).feet[i].vel.z
        };
        let fd = (vz(1.0) - vz(-1.0)) / (2.0 * dt);
        assert!(
            (fd - target).abs() < 1e-6 + 1e-4 * target.abs(),
            "t {t} foot {}: vertical acceleration {fd} vs the hold's {target} (lambda {lambda})",
            i + 1
        );
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} sliding states in the grazing cycle");
}

/// An unloaded wheel at the surface is not resting: with `solver.settle = false` the robot starts
/// with its wheels touching the ground and carrying nothing, where the sliding branch's hold has
/// no force to hold them with (a singular share system). Such a wheel stays on its own branch, so
/// with `solver.sliding` the unsettled default cycle runs (it failed at t = 0 before) and, the
/// default gait never grazing, takes the same steps to the same state as the run without sliding,
/// bit for bit.
#[test]
fn unloaded_wheels_at_the_surface_are_not_held_by_the_sliding_branch() {
    let mut p = Params::default();
    p.solver.settle = false;
    let run = |p: &Params| {
        let mut sim = Simulation::new(p).unwrap();
        sim.advance_to(4.6).unwrap();
        (sim.state, sim.integrator.stats())
    };
    let mut sliding = p;
    sliding.solver.sliding = true;
    let ((ya, sa), (yb, sb)) = (run(&p), run(&sliding));
    assert_eq!(ya, yb, "unsettled start with and without solver.sliding");
    // The same steps; the sliding run pays for its resting checks in evaluations only.
    assert_eq!((sa.accepted, sa.rejected), (sb.accepted, sb.rejected));
}

/// A cycle whose wheels graze the ground: the swing feet land at zero speed
/// (`gait.landing_speed` 0), so a wheel comes back to the surface with um/s after its landing
/// (the right one at 2.65 s) and the raw law bounces it (chatter; the default gait lands at
/// 20 mm/s and never grazes).
fn grazing() -> Params {
    let mut p = Params::default();
    p.gait.landing_speed = 0.0;
    p
}

/// Sliding takes the chatter out: fewer right-hand sides per grazing cycle (measured 23.7k
/// against 53.7k at the default tolerance; 37.4k against 60.6k with every velocity to 1e-8 m/s),
/// and the resting wheels are on the sliding branch at some outputs.
#[test]
fn sliding_wheels_take_the_chatter_out_of_a_grazing_cycle() {
    let cost = |sliding: bool| {
        let mut p = grazing();
        p.solver.sliding = sliding;
        let mut sim = Simulation::new(&p).unwrap();
        let mut resting = 0;
        for k in 1..=4600 {
            sim.advance_to(k as f64 * 1e-3).unwrap();
            let (_, d) = sim.evaluate().unwrap();
            resting += d.feet.iter().filter(|f| f.contact.sliding.is_some()).count();
        }
        (sim.integrator.stats().evaluations, resting)
    };
    let (raw, none) = cost(false);
    let (smooth, resting) = cost(true);
    assert_eq!(none, 0, "no sliding without solver.sliding");
    assert!(resting >= 10, "only {resting} outputs with a sliding wheel");
    assert!((smooth as f64) < 0.75 * raw as f64, "{smooth} right-hand sides with sliding, {raw} without");
}
