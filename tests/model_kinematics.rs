//! Kinematics against independent references: the paper's DH matrix product (FK) for the
//! closed-form IK, finite differences for the joint rates, and exact rotation identities; and
//! which parameter changes keep the gait plan (its trajectories and inverse kinematics).

use nalgebra::{Matrix3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use triwheel::dh;
use triwheel::ik;
use triwheel::model::Model;
use triwheel::orientation::EulerZyx;
use triwheel::params::{KneeBranch, Method, Params};
use triwheel::{Error, Simulation};

#[test]
fn ik_round_trip_on_random_reachable_targets_all_legs_both_branches() {
    let p = Params::default();
    let model = Model::new(&p).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut worst = 0.0f64;
    let mut n = 0;
    for leg in 0..3 {
        for knee in [KneeBranch::Up, KneeBranch::Down] {
            while n < 2000 * (2 * leg + if knee == KneeBranch::Up { 1 } else { 2 }) {
                // Random joint angles away from the stretched/folded singularities; the FK of
                // the paper's DH product gives a reachable target.
                let q: [f64; 3] = [
                    rng.random_range(-2.5..2.5),
                    rng.random_range(-2.0..2.0),
                    rng.random_range(0.05..3.0) * if knee == KneeBranch::Up { -1.0 } else { 1.0 },
                ];
                // The closed form covers feet in front of the joint-1 axis (u > 0), which is
                // where a walking leg's foot is; behind it the same foot is reached with q1 + pi.
                let l = &p.leg[leg].link;
                let u = l[0].dh.a + l[1].dh.a * q[1].cos() + l[2].dh.a * (q[1] + q[2]).cos();
                if u < 1e-3 {
                    continue;
                }
                let a_pl = dh::platform_matrix(&Vector3::zeros(), &EulerZyx::default());
                let t = dh::foot_matrix(&a_pl, &p.leg[leg], &q);
                let target = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]) - model.legs[leg].mount;
                let sol = ik::solve_position(&model.legs[leg], leg + 1, &target, knee, 0.0).unwrap();
                let back = dh::foot_matrix(&a_pl, &p.leg[leg], &sol);
                let err =
                    (Vector3::new(back[(0, 3)], back[(1, 3)], back[(2, 3)]) - model.legs[leg].mount - target).norm();
                worst = worst.max(err);
                n += 1;
            }
        }
    }
    assert!(n >= 10_000, "{n} targets");
    assert!(worst < 1e-12, "worst FK/IK round-trip error {worst:e} m");
}

#[test]
fn unreachable_target_is_a_typed_error_naming_the_leg() {
    let model = Model::new(&Params::default()).unwrap();
    let far = Vector3::new(1.0, 0.0, -0.1);
    match ik::solve_position(&model.legs[1], 2, &far, KneeBranch::Up, 1.5) {
        Err(Error::Unreachable { leg, reach_max, distance, .. }) => {
            assert_eq!(leg, 2);
            assert!(distance.is_some_and(|d| d > reach_max), "{distance:?}");
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    let msg = ik::solve_position(&model.legs[0], 1, &far, KneeBranch::Up, 0.0).unwrap_err().to_string();
    assert!(msg.contains("leg 1") && msg.contains("reach"), "{msg}");
}

#[test]
fn joint_rates_match_finite_differences_of_the_prescribed_angles() {
    // qd and qdd come from the Jacobian and its derivative; an independent check is the
    // fourth-order central difference of q(t) (and of qd(t)) along the built-in gait: its
    // error is h^4 q^(5) / 30, where the second-order one's, h^2 q''' / 6, is 1e-6 rad/s already
    // (the swing knee's jerk reaches 6.6e4 rad/s^3 where the foot slows into its landing glide).
    // The gait replans from the state at its replan times, so the plan is sampled as the run
    // reaches it.
    let mut sim = Simulation::new(&Params::default()).unwrap();
    let h = 1e-5;
    let mut worst_v = 0.0f64;
    let mut worst_a = 0.0f64;
    // f at t - 2h, t - h, t + h, t + 2h.
    let d4 = |f: [f64; 4]| (8.0 * (f[2] - f[1]) - (f[3] - f[0])) / (12.0 * h);
    for k in 1..460 {
        let t = k as f64 * 0.01 + 0.0033;
        sim.advance_to(t).unwrap();
        let m = sim.input.evaluate(&sim.scene, t).unwrap();
        let near = [-2.0, -1.0, 1.0, 2.0].map(|n| sim.input.evaluate(&sim.scene, t + n * h).unwrap());
        for i in 0..3 {
            for j in 0..3 {
                let fd_v = d4(near.each_ref().map(|x| x.legs[i].angles()[j]));
                let fd_a = d4(near.each_ref().map(|x| x.legs[i].qd[j]));
                worst_v = worst_v.max((fd_v - m.legs[i].qd[j]).abs());
                worst_a = worst_a.max((fd_a - m.legs[i].qdd[j]).abs());
            }
        }
    }
    assert!(worst_v < 1e-6, "qd vs finite difference: {worst_v:e} rad/s");
    // (The plan's jerk jumps at its knots and replans: a difference across one is off by
    // about jump x h / 2.)
    assert!(worst_a < 5e-4, "qdd vs finite difference: {worst_a:e} rad/s^2");
}

#[test]
fn joint_angles_are_continuous_over_the_cycle() {
    let mut sim = Simulation::new(&Params::default()).unwrap();
    let mut prev = sim.input.evaluate(&sim.scene, 0.0).unwrap();
    for k in 1..=4600 {
        let t = k as f64 * 1e-3;
        sim.advance_to(t).unwrap();
        let m = sim.input.evaluate(&sim.scene, t).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let jump = (m.legs[i].angles()[j] - prev.legs[i].angles()[j]).abs();
                assert!(jump < 0.05, "leg {} joint {} jumps by {jump} rad at t = {t}", i + 1, j + 1);
            }
        }
        prev = m;
    }
}

#[test]
fn euler_quaternion_matrix_round_trips_including_near_gimbal_lock() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let half_pi = std::f64::consts::FRAC_PI_2;
    for k in 0..20000 {
        let pitch = match k % 4 {
            0 => half_pi - rng.random_range(0.0..1e-6),
            1 => -half_pi + rng.random_range(0.0..1e-6),
            _ => rng.random_range(-half_pi..half_pi),
        };
        let e = EulerZyx::new(rng.random_range(-3.1..3.1), pitch, rng.random_range(-3.1..3.1));
        let m = e.to_matrix();
        // Matrix from the quaternion equals the paper's product Rz Ry Rx.
        let mq = e.to_quaternion().to_rotation_matrix().into_inner();
        assert!((m - mq).norm() < 1e-14, "quaternion vs matrix at {e:?}");
        // Back to angles and forward again reproduces the rotation (angles themselves are not
        // unique at gimbal lock, the rotation is).
        let back = EulerZyx::from_matrix(&m);
        assert!(
            (back.to_matrix() - m).norm() < 1e-9 * (1.0 + (1.0 / (half_pi - pitch.abs()).max(1e-9)).min(1.0)),
            "round trip at {e:?}"
        );
        if (half_pi - pitch.abs()) > 1e-3 {
            assert!(
                (back.yaw - e.yaw).abs() < 1e-12
                    && (back.pitch - e.pitch).abs() < 1e-12
                    && (back.roll - e.roll).abs() < 1e-12,
                "{e:?} -> {back:?}"
            );
        }
        let orth: Matrix3<f64> = m * m.transpose();
        assert!((orth - Matrix3::identity()).norm() < 1e-14);
    }
}

#[test]
fn body_rates_match_finite_differences_of_the_rotation() {
    // omega_body from Euler rates must satisfy R' = R [omega]x.
    let e = EulerZyx::new(0.3, -0.4, 0.7);
    let rates = Vector3::new(0.2, -0.5, 0.9);
    let (w, _) = e.body_rates(&rates, &Vector3::zeros());
    let h = 1e-6;
    let ep = EulerZyx::new(e.yaw + h * rates.x, e.pitch + h * rates.y, e.roll + h * rates.z);
    let em = EulerZyx::new(e.yaw - h * rates.x, e.pitch - h * rates.y, e.roll - h * rates.z);
    let rdot = (ep.to_matrix() - em.to_matrix()) / (2.0 * h);
    let wx = e.to_matrix().transpose() * rdot;
    let w_fd = Vector3::new(wx[(2, 1)], wx[(0, 2)], wx[(1, 0)]);
    assert!((w - w_fd).norm() < 1e-8, "{w} vs {w_fd}");
}

/// Issue 17: a knee within 0.006 degrees of the stretched leg (|sin q3| < 1e-4, where the
/// Jacobian's conditioning is 10^4 worse than at a right angle) is refused as the typed error
/// naming the leg; it passed the old exact `det == 0` test. One a hundred times further away
/// is solved, and the FK of the paper's DH product is the independent source of both targets.
#[test]
fn near_stretched_knee_is_refused_naming_the_leg() {
    let p = Params::default();
    let model = Model::new(&p).unwrap();
    let leg = 1;
    let a_pl = dh::platform_matrix(&Vector3::zeros(), &EulerZyx::default());
    let target_of = |q3: f64| {
        let t = dh::foot_matrix(&a_pl, &p.leg[leg], &[0.3, -0.4, q3]);
        Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]) - model.legs[leg].mount
    };
    match ik::solve_position(&model.legs[leg], leg + 1, &target_of(-2e-5), KneeBranch::Up, 0.0) {
        Err(Error::Unreachable { leg: 2, .. }) => {}
        other => panic!("expected leg 2 unreachable, got {other:?}"),
    }
    let q = ik::solve_position(&model.legs[leg], leg + 1, &target_of(-2e-3), KneeBranch::Up, 0.0).unwrap();
    assert!((q[2] + 2e-3).abs() < 1e-6, "{q:?}");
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
