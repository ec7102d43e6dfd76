//! Dynamics against independent values: statics by hand (J^T F plus link weights through the
//! paper's DH chain), momentum conservation in free floating, the power balance over the
//! walking cycle, convergence against a tight Dormand–Prince reference, the paper's event
//! times, and parameter validation.

// Index loops over legs and joints mirror the equations (and index several arrays at once).
#![allow(clippy::needless_range_loop)]

mod common;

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

/// Liftoff and landing times of a leg from its contact force: the first loss of contact after
/// `after`, then the first touchdown at least 20 ms later (a wheel chatters for a few ms when
/// it leaves the damped ground, which is not a landing).
fn events(rows: &[(f64, [f64; 3])], leg: usize, after: f64) -> (f64, f64) {
    let mut lift = None;
    for k in 1..rows.len() {
        let (t, was, is) = (rows[k].0, rows[k - 1].1[leg] > 0.0, rows[k].1[leg] > 0.0);
        if t < after {
            continue;
        }
        match lift {
            None if was && !is => lift = Some(t),
            Some(l) if !was && is && t >= l + 0.02 => return (l, t),
            _ => {}
        }
    }
    panic!("no liftoff/landing of leg {} after {after} s", leg + 1)
}

/// (time, Fz per foot) and the nine torques, every 1 ms of the cycle.
type Trace = (Vec<(f64, [f64; 3])>, Vec<[[f64; 3]; 3]>);

fn run(p: &Params) -> Trace {
    let mut sim = Simulation::new(p).unwrap();
    let mut fz = Vec::new();
    let mut tau = Vec::new();
    for k in 0..=4600 {
        sim.advance_to(k as f64 * 1e-3).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        fz.push((sim.time(), [d.feet[0].contact.force.z, d.feet[1].contact.force.z, d.feet[2].contact.force.z]));
        tau.push(d.tau);
    }
    (fz, tau)
}

#[test]
fn gait_events_fall_within_0_1_s_of_the_papers_times() {
    let (fz, _) = run(&Params::default());
    // Paper (Fig. 6): left leg lifts near 0.8 s and lands near 1.1 s; right leg near 2.3 s;
    // rear leg near 4.5 s.
    let (l_up, l_down) = events(&fz, 1, 0.5);
    assert!((l_up - 0.8).abs() <= 0.1 && (l_down - 1.1).abs() <= 0.1, "left leg: liftoff {l_up}, landing {l_down}");
    let (r_up, r_down) = events(&fz, 2, 1.8);
    assert!((r_up - 2.3).abs() <= 0.1 && (r_down - 2.3).abs() <= 0.1, "right leg: liftoff {r_up}, landing {r_down}");
    let (b_up, b_down) = events(&fz, 0, 3.9);
    assert!((b_up - 4.5).abs() <= 0.1 && (b_down - 4.5).abs() <= 0.1, "rear leg: liftoff {b_up}, landing {b_down}");
}

/// Times where some foot's Fz changes sign between two output points.
fn switch_times(fz: &[(f64, [f64; 3])]) -> Vec<f64> {
    let mut switches = Vec::new();
    for w in fz.windows(2) {
        for leg in 0..3 {
            if (w[0].1[leg] > 0.0) != (w[1].1[leg] > 0.0) {
                switches.push(w[1].0);
            }
        }
    }
    switches
}

/// The method of `p` at its tolerance against the reference: main events within 1 ms, torques
/// within `gate` N m outside 5 ms windows around every switch of either run, and peak torques
/// moved by < 1e-4 relative when the tolerance is halved.
fn assert_converges(label: &str, p: &Params, reference: &Trace, gate: f64) {
    let (fz_ref, tau_ref) = reference;
    let (fz, tau) = run(p);
    let switches: Vec<f64> = switch_times(fz_ref).into_iter().chain(switch_times(&fz)).collect();
    for (leg, after) in [(1, 0.5), (2, 1.8), (0, 3.9)] {
        let a = events(fz_ref, leg, after);
        let b = events(&fz, leg, after);
        assert!(
            (a.0 - b.0).abs() <= 1.0001e-3 && (a.1 - b.1).abs() <= 1.0001e-3,
            "{label}, leg {}: reference events {a:?}, got {b:?}",
            leg + 1
        );
    }
    let mut worst = (0.0, 0.0, 0, 0);
    for k in 0..fz.len() {
        let t = fz[k].0;
        if switches.iter().any(|s| (t - s).abs() <= 5e-3) {
            continue;
        }
        for i in 0..3 {
            for j in 0..3 {
                let e = (tau[k][i][j] - tau_ref[k][i][j]).abs();
                if e > worst.0 {
                    worst = (e, t, i + 1, j + 1);
                }
            }
        }
    }
    eprintln!("{label}: worst torque error {:e} N m at t = {} s, leg {} joint {}", worst.0, worst.1, worst.2, worst.3);
    assert!(
        worst.0 < gate,
        "{label}: torque of leg {} joint {} off by {:e} N m at t = {} s",
        worst.2,
        worst.3,
        worst.0,
        worst.1
    );

    let mut half = *p;
    half.solver.rtol *= 0.5;
    half.solver.atol *= 0.5;
    half.solver.atol_velocity *= 0.5;
    let (_, tau_half) = run(&half);
    for i in 0..3 {
        for j in 0..3 {
            let peak = |t: &Vec<[[f64; 3]; 3]>| t.iter().map(|x| x[i][j].abs()).fold(0.0, f64::max);
            let (a, b) = (peak(&tau), peak(&tau_half));
            assert!(
                (a - b).abs() < 1e-4 * a,
                "{label}, leg {} joint {}: peak {a} vs {b} at half tolerance",
                i + 1,
                j + 1
            );
        }
    }
}

/// The default integrator (ROS34PW2 with its located contact switches), and the triple, each at
/// the default tolerance, against Dormand–Prince at rtol 1e-10; and ROS34PW2 with sliding wheels,
/// held to 1e-2 N m, the gate for a Filippov solution that smooths out a raw law's micro-bounces
/// (the old gait's, after the left liftoff: 7.2e-4 N m). Measured at the 1 ms outputs: 1.3e-4
/// (default), 2.1e-4 (triple), 1.3e-4 (sliding: this gait's wheels never rest at the surface
/// long enough to slide), 1.9e-4 (velocities at 1e-6 m/s).
#[test]
fn default_integrator_converges_to_the_dopri5_reference() {
    let p = Params::default();
    let mut reference = p;
    reference.solver.method = Method::Dopri5;
    reference.solver.rtol = 1e-10;
    reference.solver.atol = 1e-12;
    reference.solver.atol_velocity = 1e-12;
    let reference = run(&reference);
    assert_converges("default", &p, &reference, 1e-3);
    assert_eq!(p.solver.method, Method::Ros34pw2);
    let mut q = p;
    q.solver.method = Method::Rosenbrock;
    assert_converges("triple", &q, &reference, 1e-3);
    let mut q = p;
    q.solver.sliding = true;
    assert_converges("sliding", &q, &reference, 1e-2);
    let mut q = p;
    q.solver.atol_velocity = 1e-6;
    assert_converges("velocities at 1e-6", &q, &reference, 1e-3);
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

#[test]
fn dense_output_makes_the_steps_independent_of_the_output_grid() {
    let p = Params::default();
    assert!(p.solver.dense_output);
    let run = |dt: f64, n: usize| {
        let mut sim = Simulation::new(&p).unwrap();
        let mut at = Vec::new();
        for k in 1..=n {
            sim.advance_to(k as f64 * dt).unwrap();
            let (_, d) = sim.evaluate().unwrap();
            at.push((sim.time(), d.tau, sim.state));
        }
        (sim, at)
    };
    let (a, ra) = run(1e-3, 1200);
    let (b, rb) = run(7e-4, 1714);
    let (c, _) = run(1.2, 1);
    // The same internal step sequence: the integrator stands at the same state, bit for bit.
    let (ya, yb) = (a.dense.as_ref().unwrap().step.y1, b.dense.as_ref().unwrap().step.y1);
    let yc = c.dense.as_ref().unwrap().step.y1;
    assert!(ya.time >= 1.2 && ya == yc, "1 ms grid {:?} vs one step to 1.2 s {:?}", ya.time, yc.time);
    assert_eq!(a.integrator.stats(), c.integrator.stats());
    assert!(yb.time >= 1.1998 && (yb.time <= ya.time), "7e-4 grid ends at {}", yb.time);
    // Where the grids meet (every 7 ms) the interpolated states and torques agree to round-off.
    let mut compared = 0;
    for (k, (t, tau, s)) in ra.iter().enumerate() {
        if (k + 1) % 7 != 0 {
            continue;
        }
        let j = (k + 1) / 7 * 10 - 1;
        let (t2, tau2, s2) = &rb[j];
        assert!((t - t2).abs() < 1e-12);
        assert!((s.base.pos - s2.base.pos).norm() < 1e-12, "t = {t}: {:e}", (s.base.pos - s2.base.pos).norm());
        for i in 0..3 {
            for jj in 0..3 {
                assert!(
                    (tau[i][jj] - tau2[i][jj]).abs() < 1e-6,
                    "t = {t}: tau[{i}][{jj}] {} vs {}",
                    tau[i][jj],
                    tau2[i][jj]
                );
            }
        }
        compared += 1;
    }
    assert!(compared > 150);
    // Landing on every output time instead (dense_output = false) takes more steps.
    let mut q = p;
    q.solver.dense_output = false;
    let mut sim = Simulation::new(&q).unwrap();
    for k in 1..=1200 {
        sim.advance_to(k as f64 * 1e-3).unwrap();
    }
    assert!(
        sim.integrator.stats().evaluations > a.integrator.stats().evaluations,
        "{:?} vs {:?}",
        sim.integrator.stats(),
        a.integrator.stats()
    );
}

/// The Rosenbrock matrix's Jacobian against central differences of the right-hand side, with
/// the robot on three pressing feet: the contact blocks (twist rate against twist and against
/// pose) carry k/m ~ 1e4 and c/m ~ 1e2 and must match; what the Jacobian leaves out (gravity's
/// moment, gyroscopic and leg-motion terms) is small next to them. Also: its blockwise product
/// equals the matrix product bit for bit.
#[test]
fn contact_jacobian_matches_finite_differences_in_stance() {
    use triwheel::integrator::{ContactJacobian, System};
    let p = Params::default();
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(0.5).unwrap();
    let sys = System::new(&sim.scene, &sim.input);
    let (_, d0) = sys.rate(&sim.state).unwrap();
    assert!(d0.feet.iter().all(|f| f.contact.active && !f.contact.clamped), "expected three pressing feet at 0.5 s");
    let jac = ContactJacobian::new(&sim.scene.ground, &sim.state, &d0.feet, &d0.composite).matrix12();
    let fd = common::rhs_jacobian_by_differences(&sys, &sim.state, 1e-8, 1e-6);
    common::assert_twist_rate_blocks_match("stance", &jac, &fd, 2e-2);
    // The kinematic rows are exact.
    let rel =
        (jac.fixed_view::<6, 12>(0, 0) - fd.fixed_view::<6, 12>(0, 0)).norm() / fd.fixed_view::<6, 12>(0, 0).norm();
    assert!(rel < 1e-6, "kinematic rows: relative difference {rel:.2e}");

    // The blockwise product the secant df/dt uses equals the full matrix's, bit for bit.
    let blocks = ContactJacobian::new(&sim.scene.ground, &sim.state, &d0.feet, &d0.composite);
    let v = nalgebra::SVector::<f64, 12>::from_fn(|i, _| (i as f64 * 0.37).sin() * 10f64.powi(i as i32 % 4 - 2));
    let (a, b) = (blocks.apply(&v), jac * v);
    for i in 0..12 {
        assert_eq!(a[i].to_bits(), b[i].to_bits(), "J v row {i}: {} by blocks vs {} by the matrix", a[i], b[i]);
    }
}

/// The plan-check cache of the FMU relies on this: only the no-adhesion clamp and the solver
/// may differ between two parameter sets that share a gait plan (the plan reads the ground's
/// k, c1, c2 for the stance feet's penetration and creep).
#[test]
fn same_gait_plan_ignores_only_the_clamp_and_the_solver() {
    let p = Params::default();
    let mut q = p;
    q.contact.no_adhesion = false;
    q.solver.rtol = 1e-8;
    q.solver.method = Method::Dopri5;
    assert!(p.same_gait_plan(&q));
    // and the plans are indeed the same, to the bit.
    let (a, b) = (
        triwheel::gait::OpenLoop::until(&triwheel::scene::Scene::new(&p).unwrap(), 4.7).unwrap(),
        triwheel::gait::OpenLoop::until(&triwheel::scene::Scene::new(&q).unwrap(), 4.7).unwrap(),
    );
    for k in 0..=470 {
        let t = k as f64 * 0.01;
        assert_eq!(a.sample(t), b.sample(t), "t = {t}");
    }
    for change in [
        (|r: &mut Params| r.contact.ground_height = 0.01) as fn(&mut Params),
        |r| r.contact.k = 3e6,
        |r| r.contact.c1 = 10.0,
        |r| r.contact.c2 = 20.0,
        |r| r.gait.step_length *= 1.1,
        |r| r.leg[1].link[2].body.mass *= 1.1,
        |r| r.gravity = 9.0,
        |r| r.wheel_radius = 0.02,
    ] {
        let mut r = p;
        change(&mut r);
        assert!(!p.same_gait_plan(&r), "{r:?}");
    }
    // With a NaN the plans are never taken as equal.
    let mut n = p;
    n.gait.body_shift = f64::NAN;
    assert!(!n.same_gait_plan(&n));
}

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
