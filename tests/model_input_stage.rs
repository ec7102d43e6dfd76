//! The two external sources of the input stage: the filter against an independent numerical
//! solution of its ODE, and pose targets reproducing the gait's own stance.

use triwheel::Simulation;
use triwheel::input_stage::{InputStage, TargetFilter};
use triwheel::params::{InputSource, Params};

#[test]
fn target_filter_matches_a_fine_rk4_solution_of_its_ode() {
    // x'' = w^2 (u - x) - 2 w x', from x = 0.3, x' = -0.7 toward u = 1.2.
    let w = 2.0 * std::f64::consts::PI * 3.0;
    let mut f = TargetFilter::new(w, 0.0, &[0.3]);
    f.xd[0] = -0.7;
    f.u[0] = 1.2;
    let rhs = |x: f64, v: f64| (v, w * w * (1.2 - x) - 2.0 * w * v);
    let (mut x, mut v) = (0.3, -0.7);
    let h = 1e-5;
    for k in 1..=50_000 {
        let (a1, b1) = rhs(x, v);
        let (a2, b2) = rhs(x + 0.5 * h * a1, v + 0.5 * h * b1);
        let (a3, b3) = rhs(x + 0.5 * h * a2, v + 0.5 * h * b2);
        let (a4, b4) = rhs(x + h * a3, v + h * b3);
        x += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        v += h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
        if k % 5000 == 0 {
            let t = k as f64 * h;
            let (fx, fv, fa) = f.eval(0, t);
            assert!((fx - x).abs() < 1e-10 && (fv - v).abs() < 1e-8, "t = {t}: filter ({fx}, {fv}) vs RK4 ({x}, {v})");
            let (_, acc) = rhs(x, v);
            assert!((fa - acc).abs() < 1e-6, "t = {t}: acceleration {fa} vs {acc}");
        }
    }
    // Advancing the state and evaluating later gives the same as evaluating directly.
    let direct = f.eval(0, 0.37);
    f.advance(0.2);
    let stepped = f.eval(0, 0.37);
    assert!((direct.0 - stepped.0).abs() < 1e-14 && (direct.1 - stepped.1).abs() < 1e-12);
}

#[test]
fn pose_targets_at_the_stance_stand_like_the_gait_start() {
    let mut p = Params::default();
    p.gait.cycles = 0;
    let still = Simulation::new(&p).unwrap();
    let mut q = p;
    q.input.source = InputSource::PoseTargets;
    let mut sim = Simulation::new(&q).unwrap();
    let (a, da) = still.evaluate().unwrap();
    let (b, db) = sim.evaluate().unwrap();
    for i in 0..3 {
        for j in 0..3 {
            assert!((a.legs[i].angles()[j] - b.legs[i].angles()[j]).abs() < 1e-12);
            assert!((da.tau[i][j] - db.tau[i][j]).abs() < 1e-9);
        }
    }
    // Held targets: after a second the robot still stands where it started.
    sim.advance_to(1.0).unwrap();
    let z0 = still.state.base.pos.z;
    assert!(
        (sim.state.base.pos - still.state.base.pos).norm() < 1e-9,
        "drifted to {} from z = {z0}",
        sim.state.base.pos
    );
}

#[test]
fn joint_angle_targets_move_the_joint_through_the_filter() {
    let mut p = Params::default();
    p.input.source = InputSource::JointAngles;
    let mut sim = Simulation::new(&p).unwrap();
    let q0 = sim.input.filter().unwrap().u[1];
    // Raise the rear leg's middle joint by 0.05 rad from t = 0.
    sim.input.set_target(1, q0 + 0.05, 0.0).unwrap();
    sim.advance_to(0.5).unwrap();
    let (pres, _) = sim.evaluate().unwrap();
    let w = 2.0 * std::f64::consts::PI * p.input.filter_frequency;
    let expect = q0 + 0.05 * (1.0 - (1.0 + w * 0.5) * (-w * 0.5f64).exp());
    assert!((pres.legs[0].angles()[1] - expect).abs() < 1e-12, "{} vs {expect}", pres.legs[0].angles()[1]);
    assert!(matches!(sim.input, InputStage::JointAngles(_)));
    assert!(sim.input.set_target(1, f64::NAN, 0.5).is_err());
}
