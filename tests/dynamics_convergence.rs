//! The integrators against a tight Dormand–Prince reference: the paper's event times,
//! convergence of the torques and events, dense output independent of the output grid, and the
//! Rosenbrock matrix's contact Jacobian against finite differences.

// Index loops over legs and joints mirror the equations (and index several arrays at once).
#![allow(clippy::needless_range_loop)]

mod common;

use triwheel::Simulation;
use triwheel::params::{Method, Params};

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
    let (_, d0) = sys.rate(&sim.state, &triwheel::dynamics::Options::RATES).unwrap();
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
