//! The driving mode (issue 32) against values independent of the simulation: the closed-form
//! slip a straight run needs for its rolling resistance, the rigid-body kinematics of a steady
//! circle (yaw rate v / R, centripetal force m Omega^2 R_com), the error to that kinematic
//! prediction falling like 1/c, the power balance with the wheels' work, the invariance of the
//! wheel-axis outputs under a yaw of the whole scenario, the steering-rate limit, and the
//! refusals naming the parameter.

use nalgebra::Vector3;
use triwheel::Simulation;
use triwheel::outputs::output_table;
use triwheel::params::{Mode, Params, TurnSide};

fn drive() -> Params {
    Params { mode: Mode::Drive, ..Default::default() }
}

/// The output `name` of `sim` now.
fn out(sim: &Simulation, name: &str) -> f64 {
    let k = output_table().iter().position(|o| o.name == name).unwrap_or_else(|| panic!("no output {name}"));
    let mut v = Vec::new();
    sim.outputs(triwheel::simulation::OutputSet::All, &mut v).unwrap();
    v[k].unwrap()
}

/// Straight at constant wheel speed: the driven wheels' slip carries the rolling resistance of
/// all three, 2 c dv = C_rr s(v) m g (s the law's smooth sign), so the platform runs at
/// omega r - dv; with C_rr = 0 it runs at omega r to the integrator's tolerance. The heading
/// holds to 0.1 degree over 10 s.
#[test]
fn a_straight_run_slips_by_what_the_rolling_resistance_needs() {
    for crr in [0.0, 0.01] {
        let mut p = drive();
        p.contact.rolling_resistance = crr;
        let mut sim = Simulation::new(&p).unwrap();
        sim.advance_to(10.0).unwrap();
        let v = out(&sim, "body.speed");
        let omega_r = -out(&sim, "leg[2].wheel.qd") * p.wheel_radius;
        let weight = sim.model().total_mass * p.gravity;
        let eps = triwheel::ground::ROLLING_EPS;
        let dv = crr * weight * (v / (v * v + eps * eps).sqrt()) / (2.0 * p.contact.c1);
        let want = omega_r - dv;
        let tol = if crr == 0.0 { 1e-6 } else { 0.01 * dv };
        assert!((v - want).abs() < tol, "C_rr = {crr}: v = {v}, omega r - dv = {want} (dv = {dv:e})");
        assert!(
            out(&sim, "body.yaw").abs() < 0.1f64.to_radians(),
            "heading drifted {} deg",
            out(&sim, "body.yaw").to_degrees()
        );
        // The slip ratio says the same: kappa = dv / v on the driven wheels.
        let kappa = out(&sim, "leg[2].wheel.slip_ratio");
        assert!((kappa - dv / v).abs() < 0.01 * dv / v + 1e-6, "kappa {kappa} against {}", dv / v);
        // The free rear wheel rolls at the platform's speed.
        let rear = out(&sim, "leg[1].wheel.qd") * p.wheel_radius;
        assert!((rear - v).abs() < 1e-6, "rear rolls at {rear} m/s, the platform {v} m/s");
    }
}

/// The steady circle at the plan's end: the platform turns at v / R and the ground's horizontal
/// forces carry the centre of mass round its circle, m Omega^2 |com - C|, each to 1 %.
fn circle(c: f64) -> (f64, f64, f64) {
    let mut p = drive();
    p.contact.c1 = c;
    p.contact.c2 = c;
    p.driving.speed = 0.5;
    p.driving.turn_radius = 1.0;
    p.driving.turn_start = 1.2;
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(6.0).unwrap();
    let wz = out(&sim, "body.wz");
    let plan = out(&sim, "plan.yaw_rate");
    let (_, d) = sim.evaluate().unwrap();
    let force: Vector3<f64> = d.feet.iter().map(|f| f.contact.force).sum();
    let com = d.bookkeeping.unwrap().com;
    // The turn centre: on the platform's left, where the origin's velocity's normal meets it.
    let rot = sim.state.base.rot;
    let origin = sim.state.base.pos;
    let x_rear = d.feet[0].point_in_base.x;
    let y_c = (1.0f64 - x_rear * x_rear).sqrt();
    let centre = origin + rot * Vector3::new(x_rear, y_c, 0.0);
    let r_com = (com - centre).xy().norm();
    let want = sim.model().total_mass * wz * wz * r_com;
    (wz, plan, force.xy().norm() / want)
}

#[test]
fn a_steady_circle_turns_at_v_over_r_and_its_error_falls_like_one_over_c() {
    let mut errors = Vec::new();
    for c in [400.0, 800.0, 1600.0] {
        let (wz, plan, force_ratio) = circle(c);
        assert!((plan - 0.5).abs() < 1e-12, "the plan's yaw rate {plan}");
        assert!((wz - 0.5).abs() < 0.005, "c = {c}: yaw rate {wz} against v/R = 0.5");
        assert!((force_ratio - 1.0).abs() < 0.01, "c = {c}: horizontal force / m Omega^2 R_com = {force_ratio}");
        errors.push((wz - plan).abs());
    }
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((1.8..2.2).contains(&ratio), "doubling c divides the yaw-rate error by {ratio} (errors {errors:?})");
    }
}

/// Work done equals energy gained, the wheels' drives included, through speed-up, steering and
/// the circle.
#[test]
fn the_power_balance_holds_on_a_drive_into_a_turn() {
    let mut p = drive();
    p.driving.speed = 0.5;
    p.driving.turn_radius = 1.0;
    p.driving.turn_start = 1.2;
    p.contact.rolling_resistance = 0.005;
    let b = triwheel::walk_metrics::energy_balance(&p, 5.0, 1e-3).unwrap();
    let err = b.errors.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    assert!(b.abs_work > 0.01, "the drive must do work: {} J", b.abs_work);
    assert!(err < 1e-6 * b.abs_work, "dE - work = {err} J, integral |P| = {} J", b.abs_work);
}

/// A yaw of the whole scenario (the start heading) turns the world outputs with it and leaves
/// the wheel-axis ones alone (c1 = c2: the law is isotropic).
#[test]
fn yawing_the_scenario_rotates_the_outputs_with_it() {
    let run = |heading: f64| {
        let mut p = drive();
        p.driving.speed = 0.5;
        p.driving.turn_radius = 1.0;
        p.driving.turn_start = 1.2;
        p.driving.heading = heading;
        let mut sim = Simulation::new(&p).unwrap();
        sim.advance_to(3.0).unwrap();
        sim
    };
    let (a, b) = (run(0.0), run(30f64.to_radians()));
    let (s, c) = 30f64.to_radians().sin_cos();
    let (x, y) = (out(&a, "body.x"), out(&a, "body.y"));
    let (xb, yb) = (out(&b, "body.x"), out(&b, "body.y"));
    assert!((xb - (c * x - s * y)).abs() < 1e-8 && (yb - (s * x + c * y)).abs() < 1e-8, "({x}, {y}) -> ({xb}, {yb})");
    assert!((out(&b, "body.yaw") - out(&a, "body.yaw") - 30f64.to_radians()).abs() < 1e-9);
    for name in [
        "leg[1].wheel.force_lat",
        "leg[2].wheel.force_long",
        "leg[3].wheel.slip_angle",
        "leg[2].joint[1].tau",
        "travel.path_length",
        "body.wz",
    ] {
        let (u, v) = (out(&a, name), out(&b, name));
        assert!((u - v).abs() < 1e-7 * (1.0 + u.abs()), "{name}: {u} against {v}");
    }
}

/// The steering ramp keeps |qd1| within driving.steer_rate and the joint motion is C2: the
/// acceleration has no jump between 1 ms samples larger than its rate of change allows.
#[test]
fn the_steering_rate_stays_within_its_limit() {
    let mut p = drive();
    p.driving.speed = 0.5;
    p.driving.turn_radius = 0.6;
    p.driving.turn_side = TurnSide::Right;
    p.driving.turn_start = 1.2;
    p.driving.steer_rate = 0.4;
    let scene = triwheel::scene::Scene::new(&p).unwrap();
    let plan = triwheel::drive_plan::DrivePlan::new(&p, &scene.model).unwrap();
    let (mut peak, mut last_qdd) = (0.0f64, None::<f64>);
    let mut max_jump = 0.0f64;
    for k in 0..6000 {
        let t = k as f64 * 1e-3;
        let s = plan.sample(t, false).unwrap();
        for i in [1, 2] {
            peak = peak.max(s.legs[i].qd[0].abs());
        }
        let qdd = s.legs[1].qdd[0];
        if let Some(l) = last_qdd {
            max_jump = max_jump.max((qdd - l).abs());
        }
        last_qdd = Some(qdd);
    }
    assert!(peak <= 0.4 + 1e-12 && peak > 0.3, "peak steering rate {peak} rad/s against the limit 0.4");
    assert!(max_jump < 0.02, "joint-1 acceleration jumps by {max_jump} rad/s2 in 1 ms");
}

#[test]
fn bad_drive_parameters_are_refused_by_name() {
    let refused = |p: &Params, name: &str| {
        let e = Simulation::new(p).err().unwrap_or_else(|| panic!("{name} accepted"));
        assert!(e.to_string().contains(name), "{e} does not name {name}");
    };
    let mut p = drive();
    p.driving.turn_radius = 0.25;
    refused(&p, "driving.turn_radius");
    let mut p = drive();
    p.driving.turn_radius = -1.0;
    refused(&p, "driving.turn_radius");
    let mut p = drive();
    p.driving.speed = 7.0;
    refused(&p, "driving.speed");
    let mut p = drive();
    p.driving.turn_radius = 1.0;
    p.driving.turn_start = 0.3;
    refused(&p, "driving.turn_start");
    let mut p = drive();
    p.input.source = triwheel::params::InputSource::JointAngles;
    refused(&p, "input.source");
}

/// The ride posture's default is the walk's standing posture on undeformed ground.
#[test]
fn the_ride_posture_defaults_to_the_walks_stance() {
    let p = Params::default();
    let scene = triwheel::scene::Scene::new(&p).unwrap();
    let leg = &scene.model.legs[1];
    let u = p.gait.stance_radius - (leg.mount.x.hypot(leg.mount.y));
    let target = Vector3::new(u, 0.0, p.wheel_radius - p.gait.body_height);
    // The leg along its own azimuth (q1 = 0) in its own frame: rotate the target by the azimuth.
    let (s, c) = leg.links[0].theta_offset.sin_cos();
    let t = Vector3::new(c * target.x, s * target.x, target.z);
    let q = triwheel::ik::solve_position(leg, 2, &t, p.gait.knee, 0.0).unwrap();
    assert!((q[1] - p.driving.ride_q2).abs() < 1e-12 && (q[2] - p.driving.ride_q3).abs() < 1e-12, "{q:?}");
}

/// The host drives (input.source = drive_targets): the wheel rates and steering angles of the
/// built-in plan's circle, set once as targets, bring the robot to the same steady circle (the
/// filter's transient aside) as the plan itself.
#[test]
fn drive_targets_from_the_host_reach_the_plans_circle() {
    let mut planned = drive();
    planned.driving.speed = 0.5;
    planned.driving.turn_radius = 1.0;
    planned.driving.turn_start = 1.2;
    let mut a = Simulation::new(&planned).unwrap();
    a.advance_to(6.0).unwrap();
    let (pres, _) = a.evaluate().unwrap();
    let mut p = drive();
    p.input.source = triwheel::params::InputSource::DriveTargets;
    let mut b = Simulation::new(&p).unwrap();
    let first = triwheel::simulation::TARGET_CHANNELS - 4;
    for (k, i) in [1, 2].into_iter().enumerate() {
        b.set_target(first + k, pres.legs[i].wheel.qd).unwrap();
        b.set_target(first + 2 + k, pres.legs[i].angles()[0]).unwrap();
    }
    b.advance_to(8.0).unwrap();
    for name in ["body.wz", "body.speed", "leg[2].joint[1].q", "leg[3].wheel.qd", "leg[2].wheel.force_lat"] {
        let (u, v) = (out(&a, name), out(&b, name));
        assert!((u - v).abs() < 1e-6 * (1.0 + u.abs()), "{name}: plan {u}, host {v}");
    }
    // The host-driven wheel's angle integrates its rate: over the last 2 s at a constant rate.
    let q0 = out(&b, "leg[2].wheel.q");
    b.advance_to(9.0).unwrap();
    let dq = out(&b, "leg[2].wheel.q") - q0;
    assert!((dq - pres.legs[1].wheel.qd).abs() < 1e-9 * dq.abs(), "{dq} against {}", pres.legs[1].wheel.qd);
}

/// A drive saved and restored (the FMU state's simulation part) goes on bit for bit: the dense
/// step ahead, the travel log and the plan (a function of the parameters) come back alike.
#[test]
fn a_saved_drive_resumes_bit_for_bit() {
    let mut p = drive();
    p.driving.turn_radius = 1.0;
    p.driving.turn_start = 2.5;
    let mut sim = Simulation::new(&p).unwrap();
    let h = 0.05;
    for k in 1..=40 {
        sim.advance_to(k as f64 * h).unwrap();
    }
    let mut bytes = Vec::new();
    sim.write_saved(&mut bytes);
    let mut fresh = Simulation::for_saved_run(&p, 0.0).unwrap();
    fresh.read_saved(&mut triwheel::byte_codec::Reader::new(&bytes)).unwrap();
    let mut a = Vec::new();
    let mut b = Vec::new();
    for k in 41..=80 {
        sim.advance_to(k as f64 * h).unwrap();
        fresh.advance_to(k as f64 * h).unwrap();
        sim.outputs(triwheel::simulation::OutputSet::All, &mut a).unwrap();
        fresh.outputs(triwheel::simulation::OutputSet::All, &mut b).unwrap();
        let bits = |v: &Vec<Option<f64>>| v.iter().map(|x| x.unwrap().to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b), "step {k}");
    }
}

/// Driving up a 3 degree slope (issue 33's terrain under issue 32's drive): the free rear wheel
/// pulls nothing, so the two driven wheels' slip carries the weight's component down the slope,
/// 2 c dv = m g sin(alpha): the platform climbs at omega r - dv (to 1 % of dv), pitched with the
/// plane and holding its heading.
#[test]
fn driving_up_a_slope_slips_by_what_the_climb_needs() {
    let alpha = 3f64.to_radians();
    let mut p = drive();
    p.terrain.kind = triwheel::params::TerrainKind::Slope;
    p.terrain.slope = alpha;
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(8.0).unwrap();
    let v = Vector3::new(out(&sim, "body.vx"), out(&sim, "body.vy"), out(&sim, "body.vz")).norm();
    let omega_r = -out(&sim, "leg[2].wheel.qd") * p.wheel_radius;
    let dv = sim.model().total_mass * p.gravity * alpha.sin() / (2.0 * p.contact.c1);
    assert!((v - (omega_r - dv)).abs() < 0.01 * dv, "v = {v}, omega r - dv = {} (dv = {dv:e})", omega_r - dv);
    assert!((out(&sim, "body.pitch") + alpha).abs() < 1e-3, "pitch {} against -{alpha}", out(&sim, "body.pitch"));
    assert!(out(&sim, "body.yaw").abs() < 0.1f64.to_radians());
    assert!(out(&sim, "body.vz") > 0.0, "it climbs");
}

/// Driving over a small irregularity, what the driving mode is for: a rounded 10 mm step across
/// the path. Every wheel climbs it (the platform ends 10 mm higher, level), the robot keeps its
/// heading and speed, and no wheel leaves the ground for good.
#[test]
fn driving_climbs_a_small_rounded_step() {
    let mut p = drive();
    p.terrain.kind = triwheel::params::TerrainKind::Step;
    p.terrain.position = 0.6;
    p.terrain.height = 0.01;
    let mut sim = Simulation::new(&p).unwrap();
    let z0 = out(&sim, "body.z");
    let mut worst_tilt = 0.0f64;
    for k in 1..=100 {
        sim.advance_to(0.1 * k as f64).unwrap();
        worst_tilt = worst_tilt.max(out(&sim, "body.pitch").abs()).max(out(&sim, "body.roll").abs());
    }
    // The rear wheel starts 0.22 m behind the origin: all three are past the step by 10 s.
    assert!(out(&sim, "leg[1].foot.x") > 1.0, "rear wheel at {}", out(&sim, "leg[1].foot.x"));
    assert!((out(&sim, "body.z") - z0 - 0.01).abs() < 1e-4, "rose {} m", out(&sim, "body.z") - z0);
    assert!(out(&sim, "body.pitch").abs() < 1e-4 && out(&sim, "body.yaw").abs() < 0.1f64.to_radians());
    assert!((out(&sim, "body.speed") - 0.3).abs() < 1e-3, "speed {}", out(&sim, "body.speed"));
    // The tilt while climbing: a 10 mm rise under a 0.37 m wheelbase, about 1.6 degrees.
    assert!(worst_tilt < 3f64.to_radians(), "tilted {} deg", worst_tilt.to_degrees());
}

/// The friction-bounded law while driving (`paper_coulomb`): with mu = 0.05 the two driven
/// wheels cannot give the 1 m/s^2 of the speed ramp (m a = 5.1 N against mu (N2 + N3) = 1.6 N),
/// so they spin faster than the platform travels, the tangential force on every wheel stays
/// within mu N, the platform accelerates at most mu (N2 + N3) / m, and once the wheels hold a
/// constant rate the slip dies out and the platform rolls at omega r.
#[test]
fn a_friction_bounded_drive_spins_its_wheels_and_catches_up() {
    let mut p = drive();
    p.contact.law = triwheel::params::ContactLaw::PaperCoulomb;
    p.contact.mu = 0.05;
    let mut sim = Simulation::new(&p).unwrap();
    let m = sim.model().total_mass;
    let (dt, mut peak_slip, mut prev_v) = (1e-3, 0.0f64, 0.0);
    for k in 1..=8000 {
        sim.advance_to(k as f64 * dt).unwrap();
        let mut normal = 0.0;
        for i in 1..=3 {
            let n = out(&sim, &format!("leg[{i}].wheel.force_normal"));
            let ft =
                out(&sim, &format!("leg[{i}].wheel.force_long")).hypot(out(&sim, &format!("leg[{i}].wheel.force_lat")));
            assert!(
                ft <= p.contact.mu * n * (1.0 + 1e-9) + 1e-12,
                "wheel {i} at {k} ms: |Ft| {ft} > mu N {}",
                p.contact.mu * n
            );
            if i > 1 {
                normal += n;
            }
        }
        let v = out(&sim, "body.speed");
        let accel = (v - prev_v) / dt;
        assert!(accel <= p.contact.mu * normal / m * 1.01 + 1e-3, "at {k} ms the platform accelerates at {accel} m/s2");
        prev_v = v;
        peak_slip = peak_slip.max(out(&sim, "leg[2].wheel.slip_ratio"));
    }
    assert!(peak_slip > 0.5, "the driven wheels spin: peak slip ratio {peak_slip}");
    let omega_r = -out(&sim, "leg[2].wheel.qd") * p.wheel_radius;
    let v = out(&sim, "body.speed");
    assert!((v - omega_r).abs() < 1e-4, "after the spin the platform rolls at omega r: {v} against {omega_r}");
}
