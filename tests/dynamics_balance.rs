//! Dynamics against independent values: statics by hand (J^T F plus link weights through the
//! paper's DH chain), momentum conservation in free floating, the power balance over the
//! walking cycle, and the work outputs and the energy control against a tight Dormand–Prince
//! reference.

// Index loops over legs and joints mirror the equations (and index several arrays at once).
#![allow(clippy::needless_range_loop)]

use nalgebra::{Vector3, Vector4};
use triwheel::Simulation;
use triwheel::dh;
use triwheel::orientation::EulerZyx;
use triwheel::params::{Method, Params};

/// Static joint torques computed independently of the RNEA: for joint j of leg i, the subtree
/// distal of the joint is in equilibrium under the actuator torque, the link weights and the
/// ground force, so tau_j = -z_{j-1} . sum (r - o_{j-1}) x F.
fn static_torques(p: &Params, sim: &Simulation) -> [[f64; 3]; 3] {
    let (pres, d) = sim.evaluate().unwrap();
    let b = &sim.state.base;
    let a_pl = dh::platform_matrix(&b.pos, &EulerZyx::from_quaternion(&b.rot));
    let g = Vector3::new(0.0, 0.0, -p.gravity);
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        let q = pres.legs[i].angles();
        // Frames 0..3 of the leg (frame 0 = mount).
        let mut frames = vec![a_pl * dh::mount_matrix(&p.leg[i])];
        for j in 0..3 {
            let next = frames[j] * dh::row_matrix(&p.leg[i].link[j].dh, q[j]);
            frames.push(next);
        }
        for j in 0..3 {
            let o = frames[j].fixed_view::<3, 1>(0, 3).into_owned();
            let z = frames[j].fixed_view::<3, 1>(0, 2).into_owned();
            let mut moment = Vector3::zeros();
            for k in j..3 {
                let link = &p.leg[i].link[k];
                let c = (frames[k + 1] * Vector4::new(link.body.com[0], link.body.com[1], link.body.com[2], 1.0)).xyz();
                moment += (c - o).cross(&(g * link.body.mass));
            }
            moment += (d.feet[i].point - o).cross(&d.feet[i].contact.force);
            out[i][j] = -z.dot(&moment);
        }
    }
    out
}

#[test]
fn settled_statics_match_a_hand_computation() {
    let p = Params::default();
    let sim = Simulation::new(&p).unwrap();
    let (_, d) = sim.evaluate().unwrap();
    let weight = p.total_mass() * p.gravity;
    let fz: f64 = d.feet.iter().map(|f| f.contact.force.z).sum();
    assert!(((fz - weight) / weight).abs() < 1e-6, "sum Fz = {fz}, m g = {weight}");
    let mut moment = Vector3::zeros();
    for f in &d.feet {
        moment += (f.point - d.bookkeeping.unwrap().com).cross(&f.contact.force);
    }
    assert!(moment.xy().norm() < 1e-6 * weight * 0.2, "contact moment about the COM {moment}");
    let expect = static_torques(&p, &sim);
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (d.tau[i][j] - expect[i][j]).abs() < 1e-6,
                "leg {} joint {}: RNEA {} N m, statics {} N m",
                i + 1,
                j + 1,
                d.tau[i][j],
                expect[i][j]
            );
        }
    }
    // The joints must actually carry load, or the comparison says nothing.
    assert!(expect.iter().flatten().any(|t| t.abs() > 0.5));
}

#[test]
fn free_floating_robot_conserves_momentum_while_the_legs_walk() {
    let mut p = Params { gravity: 0.0, ..Default::default() };
    p.contact.k = 0.0;
    p.contact.c1 = 0.0;
    p.contact.c2 = 0.0;
    p.solver.settle = false;
    // The drift left is the integrator's: over the cycle it is 1.0e-7, 1.8e-8 and 9.5e-10 of
    // the angular momentum at rtol 1e-11, 1e-12 and 1e-13 (the swing legs' jerk reaches
    // 6.6e4 rad/s^3 as the feet slow into their landings; the old gait's stayed under 1e-9 at
    // 1e-11), and 6.9e-10 at 1e-13 with the steps stopped every millisecond, as here. That
    // drift sits at the landings' jerk and moves with any change of the swing (2.8e-9 at 1e-13
    // once the shifts aimed from the lifting foot's foothold), so the steps are also held to
    // 0.2 ms: 6.5e-10 at worst, and a momentum bug would show at 1e-6 and over.
    p.solver.method = Method::Dopri5;
    p.solver.rtol = 1e-13;
    p.solver.atol = 1e-15;
    p.solver.atol_velocity = 1e-15;
    p.solver.max_step = 2e-4;
    let mut sim = Simulation::new(&p).unwrap();
    // Give the platform an initial twist so that the momenta are not zero.
    sim.state.base.twist.w = Vector3::new(0.3, -0.2, 0.5);
    // Upward, faster than any foot moves down: no foot ever reaches the ground, which the gait
    // would take for a stance to replan from (with no foot down the plan goes on as made).
    sim.state.base.twist.v = Vector3::new(0.1, 0.05, 0.3);
    let (_, d0) = sim.evaluate().unwrap();
    let momenta = |d: &triwheel::dynamics::DynamicsResult| {
        let b = d.bookkeeping.unwrap();
        (b.momentum_linear, b.momentum_angular)
    };
    let (l0, h0) = momenta(&d0);
    for k in 1..=4600 {
        sim.advance_to(1e-3 * k as f64).unwrap();
        if k % 100 != 0 {
            continue;
        }
        let (l, h) = momenta(&sim.evaluate().unwrap().1);
        // Angular momentum about the world origin: with L constant it is conserved too.
        assert!((l - l0).norm() < 1e-9 * l0.norm(), "t = {}: linear momentum drift {:e}", sim.time(), (l - l0).norm());
        assert!((h - h0).norm() < 1e-9 * h0.norm(), "t = {}: angular momentum drift {:e}", sim.time(), (h - h0).norm());
    }
}

#[test]
fn power_balance_over_the_default_cycle() {
    let mut p = Params::default();
    p.solver.method = Method::Dopri5;
    p.solver.rtol = 1e-10;
    p.solver.atol = 1e-12;
    p.solver.atol_velocity = 1e-12;
    let b = triwheel::walk_metrics::energy_balance(&p, 4.6, 1e-3).unwrap();
    let err = *b.errors.last().unwrap();
    assert!(b.abs_work > 1.0, "the cycle must do work: {} J", b.abs_work);
    assert!(err.abs() < 1e-6 * b.abs_work, "dE - work = {err} J, integral |P| = {} J", b.abs_work);
}

/// The velocities' tolerance in force units is the lever on the walk's cost, and the energy
/// control is what keeps the power balance when it is loose. On the default cycle the default
/// (velocities to 5e-4 N / c = 6.3e-7 m/s, each step's energy defect to 3e-5 W + rtol |P|) takes
/// under 70 % of the right-hand sides of every velocity to 1e-8 m/s (measured 17.5k against
/// 28.3k) and holds the power balance to 1e-6 of the integral of |P| at every output (5.6e-7);
/// the same velocity tolerance without the energy control takes 10.0k and lets the balance drift
/// to 4.5e-5.
#[test]
fn the_force_tolerance_and_the_energy_control_trade_right_hand_sides_for_the_power_balance() {
    let rhs = |p: &Params| {
        let mut sim = Simulation::new(p).unwrap();
        sim.advance_to(4.6).unwrap();
        sim.integrator.stats().evaluations
    };
    let drift = |p: &Params| {
        let b = triwheel::walk_metrics::energy_balance(p, 4.6, 1e-3).unwrap();
        b.errors.iter().fold(0.0f64, |m, e| m.max(e.abs())) / b.abs_work
    };
    let p = Params::default();
    assert!(p.solver.atol_force > 0.0 && p.solver.energy_tol > 0.0 && p.solver.atol_velocity == 0.0);
    let mut uncontrolled = p;
    uncontrolled.solver.energy_tol = 0.0;
    let mut tight = uncontrolled;
    tight.solver.atol_force = 0.0;
    let (n, n_uncontrolled, n_tight) = (rhs(&p), rhs(&uncontrolled), rhs(&tight));
    assert!(10 * n < 7 * n_tight, "right-hand sides: {n} at the default, {n_tight} with every velocity to 1e-8 m/s");
    assert!(n_uncontrolled < n, "right-hand sides: {n_uncontrolled} without the energy control, {n} with it");
    let (d, d_uncontrolled, d_tight) = (drift(&p), drift(&uncontrolled), drift(&tight));
    assert!(d < 1e-6, "power balance at the default tolerance: {d:e} of the integral of |P|");
    assert!(d_tight < 1e-6, "power balance with every velocity to 1e-8 m/s: {d_tight:e}");
    assert!(d_uncontrolled > 1e-5, "without the energy control the balance should drift: {d_uncontrolled:e}");
}

/// (actuators' work, the ground's work, kinetic + potential energy) every 10 ms of the cycle.
fn work_and_energy(p: &Params) -> Vec<(f64, f64, f64)> {
    let mut sim = Simulation::new(p).unwrap();
    (0..=460)
        .map(|k| {
            sim.advance_to(k as f64 * 1e-2).unwrap();
            let (_, d) = sim.evaluate().unwrap();
            let b = d.bookkeeping.expect("the outputs' evaluation keeps the books");
            (sim.state.work_actuators, sim.state.work_contact, b.kinetic_energy + b.potential_energy)
        })
        .collect()
}

/// The work outputs are right, not only consistent with the energies: against Dormand–Prince at
/// rtol 1e-10 the default tolerance keeps both work integrals within 2e-6 of the integral of |P|
/// at every 10 ms (measured 8.3e-7 and 6.2e-7: 5.5e-6 J and 4.2e-6 J of 6.7 J), and the state's
/// energy change within 1e-6 (1.4e-7). Without the energy control the actuators' work drifts to
/// 3.9e-5 (2.6e-4 J), twenty times the state's energy (1.9e-6): the stage quadrature of the work
/// is what the control holds (docs/decisions.md, "the work quadratures tried").
#[test]
fn the_work_outputs_match_the_dopri5_reference_at_the_default_tolerance() {
    let p = Params::default();
    let mut reference = p;
    reference.solver.method = Method::Dopri5;
    (reference.solver.rtol, reference.solver.atol, reference.solver.atol_velocity) = (1e-10, 1e-12, 1e-12);
    let reference = work_and_energy(&reference);
    let abs_work = triwheel::walk_metrics::energy_balance(&p, 4.6, 1e-3).unwrap().abs_work;
    // The largest deviation from the reference of each work integral and of the energy change.
    let worst = |p: &Params| {
        let run = work_and_energy(p);
        let (e0, r0) = (run[0].2, reference[0].2);
        run.iter()
            .zip(&reference)
            .fold([0.0f64; 3], |m, (a, r)| {
                [m[0].max((a.0 - r.0).abs()), m[1].max((a.1 - r.1).abs()), m[2].max(((a.2 - e0) - (r.2 - r0)).abs())]
            })
            .map(|x| x / abs_work)
    };
    let [act, ground, energy] = worst(&p);
    assert!(act < 2e-6 && ground < 2e-6, "work off the reference by {act:e} (actuators), {ground:e} (ground)");
    assert!(energy < 1e-6, "energy change off the reference by {energy:e}");
    let mut uncontrolled = p;
    uncontrolled.solver.energy_tol = 0.0;
    let [act, _, energy] = worst(&uncontrolled);
    assert!(act > 1e-5, "without the energy control the actuators' work should drift: {act:e}");
    assert!(
        act > 10.0 * energy,
        "without the energy control the work ({act:e}), not the state's energy ({energy:e}), should drift"
    );
}
