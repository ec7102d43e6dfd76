//! The wheel joint (joint 4) against values independent of the sweep: Euler's equations of a
//! gyrostat (a rigid body carrying spinning rotors) in free flight, the rim point's material
//! velocity, the power balance with the wheels' work, the ground law's wheel axes (equal to the
//! world's for c1 = c2, turning with the wheel), the rolling resistance, and the validation.

// Index loops over legs mirror the equations.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix3, Vector3};
use triwheel::Simulation;
use triwheel::dynamics::{DynamicsResult, Options, evaluate};
use triwheel::ground::Ground;
use triwheel::ik::{JointMotion, WheelMotion};
use triwheel::input_stage::WheelPlan;
use triwheel::params::{Method, Params, TangentAxes};

/// A robot in free flight (no gravity, no ground), its legs held still in the start pose.
fn free_flight() -> (Simulation, [JointMotion; 3]) {
    let mut p = Params { gravity: 0.0, ..Default::default() };
    p.contact.k = 0.0;
    p.contact.c1 = 0.0;
    p.contact.c2 = 0.0;
    p.solver.settle = false;
    let sim = Simulation::new(&p).unwrap();
    let (pres, _) = sim.evaluate().unwrap();
    let legs = pres.legs.map(|mut l| {
        l.qd = [0.0; 3];
        l.qdd = [0.0; 3];
        l
    });
    (sim, legs)
}

fn eval(sim: &Simulation, w: Vector3<f64>, legs: &[JointMotion; 3]) -> DynamicsResult {
    let mut base = sim.state.base;
    base.twist.w = w;
    base.twist.v = Vector3::new(0.1, -0.2, 0.05);
    evaluate(&sim.scene.model, &sim.scene.ground, &base, legs, &Options::OUTPUTS)
}

/// With the legs still, the robot is a rigid body with three rotors: about its centre of mass,
/// I_c w' + w x (I_c w + h) + h' = 0 with h = sum I_axial qd4 u (platform axes), and each
/// wheel's torque is its rotor's I_axial (u . w' + qdd4). Checked for a spin-up (qdd4 != 0)
/// and at constant spin, from rest (tau4 = I_axial qdd4 less the body's reaction, 0 at
/// constant spin) and tumbling (the gyroscopic terms).
#[test]
fn spinning_wheels_in_free_flight_obey_the_gyrostat_equations() {
    let (sim, still) = free_flight();
    let ia = sim.params().wheel.axial;
    assert!(ia > 0.0);
    let rb = sim.state.base.rot.to_rotation_matrix().into_inner();
    for (w, qd, qdd) in [
        (Vector3::zeros(), [0.0; 3], [0.0; 3]),
        (Vector3::zeros(), [30.0, -20.0, 10.0], [0.0; 3]),
        (Vector3::zeros(), [0.0; 3], [400.0, -250.0, 100.0]),
        (Vector3::new(0.3, -0.2, 0.5), [30.0, -20.0, 10.0], [0.0; 3]),
        (Vector3::new(-1.0, 0.7, 2.0), [50.0, 10.0, -40.0], [300.0, 200.0, -100.0]),
    ] {
        let mut legs = still;
        for i in 0..3 {
            legs[i].wheel = WheelMotion { q: 0.4 * i as f64, qd: qd[i], qdd: qdd[i] };
        }
        let d = eval(&sim, w, &legs);
        let ic: Matrix3<f64> = d.composite.i_com();
        let u: [Vector3<f64>; 3] = std::array::from_fn(|i| rb.transpose() * d.feet[i].axle);
        let h: Vector3<f64> = (0..3).map(|i| u[i] * (ia * qd[i])).sum();
        let hd: Vector3<f64> = (0..3).map(|i| u[i] * (ia * qdd[i])).sum();
        let alpha = -ic.try_inverse().unwrap() * (w.cross(&(ic * w + h)) + hd);
        let scale = alpha.norm().max(1e-3);
        assert!(
            (d.base_acc.w - alpha).norm() < 1e-10 * scale,
            "w {w:?} qd {qd:?} qdd {qdd:?}: angular acceleration {:?}, Euler {alpha:?}",
            d.base_acc.w
        );
        for i in 0..3 {
            let expect = ia * (u[i].dot(&alpha) + qdd[i]);
            assert!(
                (d.tau_wheel[i] - expect).abs() < 1e-10 * (ia * 400.0),
                "leg {}: tau4 {} N m, gyrostat {expect} N m",
                i + 1,
                d.tau_wheel[i]
            );
        }
        if w == Vector3::zeros() && qdd == [0.0; 3] {
            // Constant spin from rest: nothing accelerates, the wheels need no torque.
            assert!(d.base_acc.w.norm() < 1e-14, "{:?}", d.base_acc.w);
            assert!(d.tau_wheel.iter().all(|t| t.abs() < 1e-15), "{:?}", d.tau_wheel);
        }
        if w == Vector3::zeros() && qd == [0.0; 3] && qdd != [0.0; 3] {
            // A spin-up from rest: I_axial qdd4 less the body's reaction (a fraction I_axial / I
            // of it, small against the robot's inertia but not zero).
            for i in 0..3 {
                let rel = (d.tau_wheel[i] - ia * qdd[i]).abs() / (ia * qdd[i].abs());
                assert!(rel > 0.0 && rel < 0.05, "leg {}: tau4 {} vs I qdd {}", i + 1, d.tau_wheel[i], ia * qdd[i]);
            }
        }
    }
}

/// The spin moves the rim point: its material velocity gains qd4 u x (P - C), |.| = r qd4 for
/// an upright wheel, and a braked wheel's angle changes nothing (the disc is symmetric).
#[test]
fn the_spin_moves_the_rim_point_and_a_braked_wheels_angle_changes_nothing() {
    let sim = Simulation::new(&Params::default()).unwrap();
    let (pres, d0) = sim.evaluate().unwrap();
    let r = sim.params().wheel_radius;
    let mut legs = pres.legs;
    for (i, l) in legs.iter_mut().enumerate() {
        l.wheel = WheelMotion::braked(1.0 + i as f64);
    }
    let base = sim.state.base;
    let braked = evaluate(&sim.scene.model, &sim.scene.ground, &base, &legs, &Options::OUTPUTS);
    assert_eq!(braked, d0, "a braked wheel's angle changed the evaluation");
    for (i, l) in legs.iter_mut().enumerate() {
        l.wheel.qd = 10.0 * (i as f64 + 1.0);
    }
    let spun = evaluate(&sim.scene.model, &sim.scene.ground, &base, &legs, &Options::OUTPUTS);
    for i in 0..3 {
        let f = &d0.feet[i];
        let centre_dir = (f.point - spun.feet[i].point).norm();
        assert_eq!(centre_dir, 0.0, "the lowest rim point does not depend on the spin");
        let centre = f.point + (Vector3::z() - f.axle * f.axle.z).normalize() * r;
        let expect = f.vel + f.axle.cross(&(f.point - centre)) * legs[i].wheel.qd;
        assert!((spun.feet[i].vel - expect).norm() < 1e-12, "leg {}: {:?} vs {expect:?}", i + 1, spun.feet[i].vel);
        assert!(((spun.feet[i].vel - f.vel).norm() - r * legs[i].wheel.qd).abs() < 1e-3 * r * legs[i].wheel.qd);
    }
}

/// The power balance with the wheels spun up during the walk and rolling resistance on:
/// |dE - W_actuators - W_contact| <= 1e-6 of the integral of |P|, tau4 qd4 in the actuators'
/// power and the rolling resistance's C_rr N v in the contact's. Without tau4 qd4 (or with the
/// spin's kinetic energy left out) the balance fails by the wheels' work, a large share here.
#[test]
fn power_balance_with_spinning_wheels_and_rolling_resistance() {
    let mut p = Params::default();
    p.solver.method = Method::Dopri5;
    p.solver.rtol = 1e-10;
    p.solver.atol = 1e-12;
    p.solver.atol_velocity = 1e-12;
    p.contact.rolling_resistance = 0.05;
    p.contact.tangent_axes = TangentAxes::Wheel;
    let mut sim = Simulation::new(&p).unwrap();
    sim.set_wheel_plan(WheelPlan::SpinUp { rate: [1.0, -0.6, 0.8], start: 0.2, rise: 0.5 });
    let energy = |d: &DynamicsResult| {
        let b = d.bookkeeping.unwrap();
        b.kinetic_energy + b.potential_energy
    };
    let (_, d0) = sim.evaluate().unwrap();
    let e0 = energy(&d0);
    let (dt, n) = (1e-3, 1500);
    let wheel_power = |d: &DynamicsResult, legs: &[JointMotion; 3]| -> f64 {
        (0..3).map(|i| d.tau_wheel[i] * legs[i].wheel.qd).sum()
    };
    let mut prev = d0.power_actuators.abs() + d0.power_contact.abs();
    let (mut abs_work, mut wheel_work, mut prev_wheel, mut worst) = (0.0, 0.0, 0.0, 0.0f64);
    for k in 1..=n {
        sim.advance_to(k as f64 * dt).unwrap();
        let (pres, d) = sim.evaluate().unwrap();
        let now = d.power_actuators.abs() + d.power_contact.abs();
        abs_work += 0.5 * (prev + now) * dt;
        prev = now;
        let pw = wheel_power(&d, &pres.legs);
        wheel_work += 0.5 * (prev_wheel + pw) * dt;
        prev_wheel = pw;
        let err = energy(&d) - e0 - sim.state.work_actuators - sim.state.work_contact;
        worst = worst.max(err.abs());
    }
    let (pres, _) = sim.evaluate().unwrap();
    assert!(pres.legs.iter().all(|l| l.wheel.qd != 0.0 && l.wheel.qdd == 0.0), "the wheels spin at their rates");
    println!(
        "power balance: worst {worst:e} J, integral abs P {abs_work} J ({:e}), wheel work {wheel_work} J",
        worst / abs_work
    );
    assert!(worst < 1e-6 * abs_work, "power balance {worst:e} J against integral |P| = {abs_work} J");
    assert!(wheel_work.abs() > 1e-3 * abs_work, "the wheels must do work: {wheel_work} J of {abs_work} J");
    assert!(wheel_work.abs() > 1e3 * worst, "the balance would see the wheels' work: {wheel_work} J, {worst:e} J");
}

/// A random unit vector from a seed, and a small generator.
fn rng(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

/// With c1 = c2 the wheel-axis law is the world-axis law (to rounding, 1e-12), for every law and
/// any tilt and heading of the wheel; with c1 != c2 they differ, and the wheel-axis law turns
/// with the wheel (yawing axle and velocity yaws the force), which the world-axis law does not.
#[test]
fn wheel_axes_equal_world_axes_for_c1_eq_c2_and_turn_with_the_wheel() {
    let mut rnd = rng(0x2545_f491_4f6c_dd1d);
    for &law in triwheel::params::ContactLaw::ALL {
        let mut c = Params::default().contact;
        c.law = law;
        c.mu = 0.3;
        let world = Ground::new(&c);
        let wheel = Ground::new(&triwheel::params::ContactParams { tangent_axes: TangentAxes::Wheel, ..c });
        let mut bound = 0;
        for _ in 0..500 {
            let axle = Vector3::new(rnd(), rnd(), 0.3 * rnd()).normalize();
            let point = Vector3::new(rnd(), rnd(), -1e-3 * (rnd() + 0.5));
            let vel = Vector3::new(rnd(), rnd(), 0.01 * rnd());
            let (a, b) = (world.force(&point, &vel, &axle, None), wheel.force(&point, &vel, &axle, None));
            assert!((a.force - b.force).norm() <= 1e-12 * a.force.norm(), "{law:?}: {:?} vs {:?}", a.force, b.force);
            let (ja, jb) = (world.force_jacobian(&a, &vel, &axle, 1.0), wheel.force_jacobian(&b, &vel, &axle, 1.0));
            assert!((ja.0 - jb.0).norm() <= 1e-9 * ja.0.norm() && (ja.1 - jb.1).norm() <= 1e-9 * ja.1.norm().max(1.0));
            bound += (a.force.xy().norm() < c.c1 * vel.xy().norm() * (1.0 - 1e-9)) as usize;
        }
        if law != triwheel::params::ContactLaw::Paper {
            assert!(bound > 50, "{law:?}: the friction bound must bind in some samples ({bound})");
        }
    }
    let mut c = Params::default().contact;
    c.c2 = 0.25 * c.c1;
    let world = Ground::new(&c);
    let wheel = Ground::new(&triwheel::params::ContactParams { tangent_axes: TangentAxes::Wheel, ..c });
    let yaw = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 0.7);
    let (point, axle, vel) = (Vector3::new(0.0, 0.0, -1e-4), Vector3::new(0.6, 0.8, 0.0), Vector3::new(0.3, -0.1, 0.0));
    let f = wheel.force(&point, &vel, &axle, None).force;
    let fy = wheel.force(&point, &(yaw * vel), &(yaw * axle), None).force;
    assert!((fy - yaw * f).norm() < 1e-12 * f.norm(), "the wheel-axis law turns with the wheel");
    // Along the rolling direction (axle x up) c1, across it (along the axle) c2.
    let long = Vector3::new(0.8, -0.6, 0.0);
    let fl = wheel.force(&point, &(long * 0.2), &axle, None).force;
    assert!((fl.xy() - (long * (-c.c1 * 0.2)).xy()).norm() < 1e-12 * c.c1);
    let fa = wheel.force(&point, &(axle * 0.2), &axle, None).force;
    assert!((fa.xy() - (axle * (-c.c2 * 0.2)).xy()).norm() < 1e-12 * c.c1);
    let fw = world.force(&point, &(yaw * vel), &(yaw * axle), None).force;
    assert!((fw - yaw * world.force(&point, &vel, &axle, None).force).norm() > 1.0, "the world-axis law does not turn");
}

/// The rolling resistance: C_rr Fz against the hub's rolling velocity, smooth through zero
/// (v / sqrt(v^2 + eps^2)), nothing across the rolling direction, none with C_rr = 0 or off the
/// ground.
#[test]
fn rolling_resistance_opposes_rolling_with_c_rr_times_the_load() {
    let mut c = Params::default().contact;
    assert_eq!(c.rolling_resistance, 0.0, "off by default, so the energy checks stay exact");
    let axle = Vector3::new(0.6, 0.8, 0.0);
    let long = Vector3::new(0.8, -0.6, 0.0);
    assert!(Ground::new(&c).rolling_resistance(&axle, &(long * 1.0), 20.0).norm() == 0.0);
    c.rolling_resistance = 0.02;
    let g = Ground::new(&c);
    let eps = triwheel::ground::ROLLING_EPS;
    for v in [2.0, 0.5, -0.5, eps, 0.0, -3.0 * eps] {
        let f = g.rolling_resistance(&axle, &(long * v + axle * 0.3), 20.0);
        let expect = -0.02 * 20.0 * v / (v * v + eps * eps).sqrt();
        assert!((f - long * expect).norm() < 1e-15, "v {v}: {f:?}, expected {expect} along {long:?}");
    }
    assert!((g.rolling_resistance(&axle, &(long * 1.0), 20.0).norm() - 0.4).abs() < 1e-6);
    assert_eq!(g.rolling_resistance(&axle, &(long * 1.0), 0.0).norm(), 0.0);
}

fn refusal(p: &Params) -> String {
    match p.validate() {
        Err(triwheel::Error::InvalidParameter { name, .. }) => name,
        other => panic!("expected a refusal, got {other:?}"),
    }
}

#[test]
fn bad_wheel_values_are_refused_naming_the_parameter() {
    let ok = Params::default();
    assert!(ok.validate().is_ok());
    // The default disc is the 0.1 kg uniform disc of radius 0.03 m lumped into link 3.
    assert_eq!(ok.wheel.mass, 0.1);
    assert!((ok.wheel.axial - 0.5 * 0.1 * 0.03 * 0.03).abs() < 1e-18);
    assert!((ok.wheel.diametral - 0.25 * 0.1 * 0.03 * 0.03).abs() < 1e-18);
    // What stays of the default link 3 is its 0.2 kg rod: centre at the rod's middle.
    let rest = ok.link3_without_wheel(0);
    assert!((rest.mass - 0.2).abs() < 1e-15 && (rest.com[0] + 0.075).abs() < 1e-15, "{rest:?}");
    let mut p = ok;
    p.wheel.mass = 0.31;
    assert_eq!(refusal(&p), "wheel.mass");
    let mut p = ok;
    p.wheel.mass = -0.01;
    assert_eq!(refusal(&p), "wheel.mass");
    let mut p = ok;
    p.wheel.axial = -1e-6;
    assert_eq!(refusal(&p), "wheel.inertia.axial");
    let mut p = ok;
    p.wheel.diametral = -1e-6;
    assert_eq!(refusal(&p), "wheel.inertia.diametral");
    let mut p = ok;
    p.wheel.axial = 3.0 * p.wheel.diametral;
    assert_eq!(refusal(&p), "wheel.inertia.axial");
    let mut p = ok;
    p.wheel.diametral = 1e-2;
    p.wheel.axial = 1e-2;
    assert_eq!(refusal(&p), "wheel.inertia.{axial,diametral}");
    let mut p = ok;
    p.contact.rolling_resistance = -0.01;
    assert_eq!(refusal(&p), "contact.rolling_resistance");
}

/// While the wheels are braked the split of link 3 into rod and disc does not enter: another
/// disc (lighter, of other inertias) gives the same walk to the bit, as the walk of before the
/// wheel joint (whose CSV the default run reproduces byte for byte, measured against 2abdd92).
#[test]
fn a_braked_walk_does_not_depend_on_the_split_of_link_3() {
    let run = |p: &Params| {
        let mut sim = Simulation::new(p).unwrap();
        sim.advance_to(1.2).unwrap();
        let (pres, d) = sim.evaluate().unwrap();
        assert!(pres.legs.iter().all(|l| l.wheel == WheelMotion::default()));
        (sim.state, d)
    };
    let p = Params::default();
    let mut q = p;
    q.wheel.mass = 0.04;
    q.wheel.axial = 1e-5;
    q.wheel.diametral = 0.8e-5;
    assert!(q.validate().is_ok());
    let (a, mut b) = (run(&p), run(&q));
    // The brakes' torques are the ground's moment about the axle plus I_axial u . alpha3: they
    // are the only outputs that see the disc's own inertia.
    assert!(a.1.tau_wheel.iter().any(|t| t.abs() > 1e-3), "{:?}", a.1.tau_wheel);
    let dt: Vec<f64> = (0..3).map(|i| b.1.tau_wheel[i] - a.1.tau_wheel[i]).collect();
    assert!(dt.iter().all(|d| d.abs() < 1e-3) && dt.iter().any(|d| *d != 0.0), "{dt:?}");
    b.1.tau_wheel = a.1.tau_wheel;
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}
