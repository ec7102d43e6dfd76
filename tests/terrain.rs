//! The terrain (issue 33 items 1 and 2) against values independent of its code: the general
//! path on a level plane against the flat ground's own code over a walk, a robot resting on a
//! slope against the closed-form statics and creep of the viscous law, the rim's deepest point
//! over a rounded edge against the two circles' closed form and a brute-force search along the
//! rim, its continuity as a wheel passes over the edge, the integrator's contact Jacobian on a
//! slope against differences of the right-hand side, and the parameters' rules by name.

// Index loops over legs mirror the equations.
#![allow(clippy::needless_range_loop)]

mod common;

use nalgebra::Vector3;
use triwheel::Simulation;
use triwheel::error::Error;
use triwheel::ground::Ground;
use triwheel::outputs::OutputSet;
use triwheel::params::{Params, TangentAxes, TerrainKind};

/// Every output every 10 ms of a run to `stop`.
fn outputs(p: &Params, stop: f64) -> Vec<Vec<Option<f64>>> {
    let mut sim = Simulation::new(p).unwrap();
    let mut rows = Vec::new();
    let n = (stop / 0.01).round() as usize;
    for k in 0..=n {
        sim.advance_to(k as f64 * 0.01).unwrap();
        let mut out = Vec::new();
        sim.outputs(OutputSet::All, &mut out).unwrap();
        rows.push(out);
    }
    rows
}

/// The largest difference between two runs' outputs, relative to max(1, |value|).
fn largest_difference(a: &[Vec<Option<f64>>], b: &[Vec<Option<f64>>]) -> f64 {
    let mut worst = 0.0f64;
    for (ra, rb) in a.iter().zip(b) {
        assert_eq!(ra.len(), rb.len());
        for (x, y) in ra.iter().zip(rb) {
            if let (Some(x), Some(y)) = (x, y) {
                worst = worst.max((x - y).abs() / x.abs().max(1.0));
            }
        }
    }
    worst
}

/// The general path (the law along the surface normal and its tangent axes, the rim search,
/// the switches on the normal speed, the Jacobian on the normal) on a level plane (a slope of
/// 0) and on the straight pieces of a ditch 20 m away agrees with the flat ground's own code
/// over the default walk to 1e-12, with the paper's world axes and with the wheel's axes and
/// rolling resistance.
#[test]
fn a_level_slope_and_a_distant_ditch_walk_as_the_flat_ground() {
    let mut wheel = Params::default();
    wheel.contact.tangent_axes = TangentAxes::Wheel;
    wheel.contact.rolling_resistance = 0.02;
    for (label, base, stop) in [("world axes", Params::default(), 4.6), ("wheel axes, rolling", wheel, 2.0)] {
        let flat = outputs(&base, stop);
        let mut slope = base;
        slope.terrain.kind = TerrainKind::Slope;
        let mut ditch = base;
        ditch.terrain.kind = TerrainKind::Ditch;
        ditch.terrain.position = 20.0;
        for (what, p) in [("level slope", slope), ("distant ditch", ditch)] {
            let d = largest_difference(&flat, &outputs(&p, stop));
            println!("{label}, {what}: largest relative difference {d:.2e} over {stop} s");
            assert!(d <= 1e-12, "{label}, {what}: {d:e}");
        }
    }
}

/// A robot standing on a slope of 3 degrees (legs still, gait.cycles = 0) creeps down it under
/// the viscous tangential law, which has no static friction: once steady, the ground's forces
/// carry the weight, their components along the normal summing to m g cos(alpha) and along the
/// surface's x tangent to m g sin(alpha), none across the slope; and the platform slides at
/// the closed-form creep speed m g sin(alpha) / (3 c1) (three feet, each -c1 v on that axis).
#[test]
fn a_robot_resting_on_a_slope_matches_the_statics_and_creep_of_the_viscous_law() {
    let alpha = 3f64.to_radians();
    let mut p = Params::default();
    p.gait.cycles = 0;
    p.terrain.kind = TerrainKind::Slope;
    p.terrain.slope = alpha;
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(1.5).unwrap();
    let (_, d) = sim.evaluate().unwrap();
    let m = sim.model().total_mass;
    let w = m * p.gravity;
    let n = Vector3::new(-alpha.sin(), 0.0, alpha.cos());
    let up_slope = Vector3::new(alpha.cos(), 0.0, alpha.sin());
    let (mut normal, mut along, mut across, mut total) = (0.0, 0.0, 0.0, Vector3::zeros());
    for f in &d.feet {
        assert!(f.contact.active, "every foot on the slope");
        assert!((f.normal - n).norm() < 1e-15, "the contact normal is the slope's: {}", f.normal);
        normal += f.contact.force.dot(&n);
        along += f.contact.force.dot(&up_slope);
        across += f.contact.force.y;
        total += f.contact.force;
    }
    println!(
        "normal {normal} N (closed form {}), along {along} N ({}), across {across} N",
        w * alpha.cos(),
        w * alpha.sin()
    );
    assert!((normal - w * alpha.cos()).abs() < 1e-6 * w, "normal {normal} vs {}", w * alpha.cos());
    assert!((along - w * alpha.sin()).abs() < 1e-6 * w, "along {along} vs {}", w * alpha.sin());
    assert!(across.abs() < 1e-6 * w, "across {across}");
    assert!((total - Vector3::new(0.0, 0.0, w)).norm() < 1e-6 * w, "the weight carried: {total}");
    let rot = sim.state.base.rot.to_rotation_matrix().into_inner();
    let v = rot * sim.state.base.twist.v;
    let creep = w * alpha.sin() / (3.0 * p.contact.c1);
    println!("creep {:.6e} m/s along the slope (closed form {creep:.6e}), {:.1e} off it", -v.dot(&up_slope), v.dot(&n));
    assert!((-v.dot(&up_slope) - creep).abs() < 1e-6 * creep, "creep {} vs {creep}", -v.dot(&up_slope));
    assert!(v.dot(&n).abs() < 1e-9 && v.y.abs() < 1e-9, "sliding along the slope: {v}");
}

/// A step of 50 mm with a 10 mm top edge and a 40 mm foot, climbed along +x from x = 0.
fn step_ground() -> (Params, Ground) {
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::Step;
    p.terrain.height = 0.05;
    p.terrain.edge_radius = 0.01;
    p.terrain.corner_radius = 0.04;
    p.validate().unwrap();
    (p, Ground::with_terrain(&p.contact, &p.terrain))
}

/// A wheel (axle along y: its plane holds the profile's normal) moved slowly over the rounded
/// top edge of a step at a constant centre height 1 mm below touching the top: where the
/// centre's closest surface point is on the edge's arc, the deepest rim point is on the line
/// between the two circles' centres, at the depth |c - a| - rho - r (closed form to 1e-12);
/// the contact point and the normal force move continuously (their differences over 10 um of
/// travel bounded by what the arc allows); and a cambered wheel (axle tilted 0.3 rad) finds
/// the rim point that a dense search along the rim finds.
#[test]
fn the_contact_point_moves_continuously_over_a_rounded_step_edge() {
    let (p, ground) = step_ground();
    let (r, h, e) = (p.wheel_radius, p.terrain.height, p.terrain.edge_radius);
    let k = p.contact.k;
    let axle = Vector3::y();
    let z = h + r - 1e-3;
    let arc_centre = Vector3::new(e, 0.0, h - e);
    let mut last: Option<(Vector3<f64>, f64)> = None;
    let (mut closed_form_checks, mut largest_jump, mut largest_force_jump) = (0, 0.0f64, 0.0f64);
    let ds = 1e-5;
    let n = (0.06 / ds) as usize;
    for i in 0..=n {
        let c = Vector3::new(0.04 - i as f64 * ds, 0.0, z);
        let rim = ground.rim_contact(&c, &axle, r);
        let f = ground.force_at(&rim, &Vector3::zeros(), &axle, None);
        let rel = c - arc_centre;
        if rel.x < 0.0 && rel.z > 0.0 {
            // The centre over the arc's quarter: the closed form of two circles.
            let u = rel / rel.norm();
            let expect = c - u * r;
            let depth = rel.norm() - e - r;
            assert!((rim.point - expect).norm() < 1e-12, "x {}: point {} vs {}", c.x, rim.point, expect);
            assert!((rim.height - depth).abs() < 1e-12, "x {}: height {} vs {depth}", c.x, rim.height);
            assert!((rim.normal - u).norm() < 1e-12);
            closed_form_checks += 1;
        }
        if let Some((q, fz)) = last {
            largest_jump = largest_jump.max((rim.point - q).norm());
            largest_force_jump = largest_force_jump.max((f.force.norm() - fz).abs());
        }
        last = Some((rim.point, f.force.norm()));
    }
    println!(
        "{closed_form_checks} points on the closed form; largest step of the contact point {largest_jump:.3e} m, of the force {largest_force_jump:.3e} N, over {ds} m of travel"
    );
    assert!(closed_form_checks > 100);
    // Over the arc the contact point turns e / (e + r - 1 mm) as fast as the centre moves.
    assert!(largest_jump <= 1.01 * ds * (e + r) / e, "the contact point jumps {largest_jump} m");
    assert!(largest_force_jump <= 1.01 * k * ds, "the force jumps {largest_force_jump} N");
    // A cambered wheel near the edge: the rim point of greatest penetration by a dense search.
    let axle = Vector3::new(0.0, 0.3f64.cos(), 0.3f64.sin());
    let e1 = Vector3::x().cross(&axle).normalize();
    let e2 = axle.cross(&e1);
    for x in [0.03, 0.01, 0.004, 0.0, -0.004, -0.01] {
        let c = Vector3::new(x, 0.0, z);
        let rim = ground.rim_contact(&c, &axle, r);
        let depth = |q: &Vector3<f64>| ground.rim_contact(q, &axle, 0.0).height;
        let (mut best, mut theta_best) = (f64::INFINITY, 0.0);
        for j in 0..200_000 {
            let theta = j as f64 * std::f64::consts::TAU / 200_000.0;
            let q = c + (e1 * theta.cos() + e2 * theta.sin()) * r;
            let d = depth(&q);
            if d < best {
                best = d;
                theta_best = theta;
            }
        }
        let q = c + (e1 * theta_best.cos() + e2 * theta_best.sin()) * r;
        println!(
            "x {x}: Newton {:.12} m, search {best:.12} m, points {:.1e} m apart",
            rim.height,
            (rim.point - q).norm()
        );
        assert!(rim.height <= best + 1e-15, "x {x}: Newton's point {} is not the deepest ({best})", rim.height);
        assert!((rim.height - best).abs() < 1e-9 && (rim.point - q).norm() < 1e-6, "x {x}");
    }
}

/// The height and normal over a horizontal point: a ditch's top, floor and rounded rim
/// against the profile's closed form.
#[test]
fn the_ditch_surface_has_its_closed_form_height_and_normal() {
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::Ditch;
    p.terrain.position = 0.1;
    p.terrain.direction = 0.5;
    p.terrain.width = 0.08;
    p.terrain.depth = 0.05;
    p.terrain.edge_radius = 0.01;
    p.terrain.corner_radius = 0.03;
    p.contact.ground_height = 0.02;
    p.validate().unwrap();
    let ground = Ground::with_terrain(&p.contact, &p.terrain);
    let dir = Vector3::new(0.5f64.cos(), 0.5f64.sin(), 0.0);
    let across = Vector3::new(-dir.y, dir.x, 0.0);
    let at = |s: f64| dir * (0.1 + s) + across * 0.7;
    let surface = |s: f64| ground.terrain().surface(at(s).x, at(s).y, 0.02);
    for (s, height) in [(-0.5, 0.02), (-0.011, 0.02), (0.04, -0.03), (0.031, -0.03), (0.095, 0.02)] {
        let (z, n) = surface(s);
        assert!((z - height).abs() < 1e-12 && (n - Vector3::z()).norm() < 1e-12, "s {s}: {z} {n}");
    }
    // On the near rim's arc, centre (-e, -e) in the profile: z = -e + sqrt(e^2 - (s + e)^2).
    let e = 0.01;
    for s in [-0.009, -0.005, -0.001] {
        let (z, n) = surface(s);
        let dz = (e * e - (s + e) * (s + e)).sqrt();
        let expect = Vector3::new((s + e) / e, 0.0, dz / e);
        let expect = dir * expect.x + Vector3::z() * expect.z;
        assert!((z - (0.02 - e + dz)).abs() < 1e-12, "s {s}: z {z}");
        assert!((n - expect).norm() < 1e-12, "s {s}: n {n} vs {expect}");
    }
}

/// The integrator's contact Jacobian measures the height along the slope's normal and the law
/// in its axes: on a 0.3 rad slope its twist-rate rows match central differences of the
/// right-hand side (the flat ground's rows, on z, miss them by far more than the tolerance).
#[test]
fn the_contact_jacobian_follows_the_slope() {
    use triwheel::integrator::{ContactJacobian, System};
    let mut p = Params::default();
    p.gait.cycles = 0;
    p.terrain.kind = TerrainKind::Slope;
    p.terrain.slope = 0.3;
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(0.5).unwrap();
    let sys = System::new(&sim.scene, &sim.input);
    let (_, d0) = sys.rate(&sim.state, &triwheel::dynamics::Options::RATES).unwrap();
    assert!(d0.feet.iter().all(|f| f.contact.active && !f.contact.clamped));
    let jac = ContactJacobian::new(&sim.scene.ground, &sim.state, &d0.feet, &d0.composite).matrix12();
    let fd = common::rhs_jacobian_by_differences(&sys, &sim.state, 1e-9, 1e-7);
    common::assert_twist_rate_blocks_match("slope 0.3 rad", &jac, &fd, 2e-2);
    let flat = ContactJacobian::new(&Ground::new(&p.contact), &sim.state, &d0.feet, &d0.composite).matrix12();
    let miss =
        (flat.fixed_view::<6, 6>(6, 0) - fd.fixed_view::<6, 6>(6, 0)).norm() / fd.fixed_view::<6, 6>(6, 0).norm();
    println!("the flat ground's Jacobian misses the slope's by {miss:.2e}");
    assert!(miss > 0.1, "the test cannot tell the normal from z: {miss}");
}

/// The rules of the terrain's parameters, each refused by the parameter's name: a concave
/// corner tighter than the wheel, an edge that does not fit the depth, two corners wider than
/// the ditch, a negative width (its range), a zero edge radius, a step of no height.
#[test]
fn bad_terrain_is_refused_by_name() {
    let ditch = {
        let mut p = Params::default();
        p.terrain.kind = TerrainKind::Ditch;
        p
    };
    assert!(ditch.validate().is_ok(), "the default ditch is valid");
    let refused = |f: &dyn Fn(&mut Params), name: &str| {
        let mut p = ditch;
        f(&mut p);
        match p.validate() {
            Err(Error::InvalidParameter { name: n, rule, .. }) => {
                println!("{name}: {rule}");
                assert_eq!(n, name);
            }
            other => panic!("expected {name} refused, got {other:?}"),
        }
    };
    refused(&|p| p.terrain.corner_radius = 0.02, "terrain.corner_radius");
    refused(&|p| p.terrain.edge_radius = 0.03, "terrain.edge_radius");
    refused(&|p| p.terrain.width = 0.07, "terrain.corner_radius");
    refused(&|p| p.terrain.width = -0.08, "terrain.width");
    refused(&|p| p.terrain.edge_radius = 0.0, "terrain.edge_radius");
    refused(
        &|p| {
            p.terrain.kind = TerrainKind::Step;
            p.terrain.height = 0.0;
        },
        "terrain.height",
    );
    // The rules are the chosen kind's: the flat ground ignores a ditch's fields.
    let mut flat = ditch;
    flat.terrain.kind = TerrainKind::Flat;
    flat.terrain.corner_radius = 0.0;
    assert!(flat.validate().is_ok());
}

/// The power balance on a terrain: the change of kinetic and potential energy is the work of
/// the actuators and the ground (the ground's power F . v on the rim point's material velocity,
/// whose normal part is the height's rate) at every output, for the robot standing on a 3
/// degree slope (creeping) and with both front wheels on the rounded rim of a ditch (10 mm
/// edge radius, the wheel centres 5 mm short of the wall), which push them towards the ditch so
/// that the robot slides into it over the edge's arc. The defect is the integrator's: it falls
/// with the tolerance (rtol 1e-6 to 1e-10, energy_tol 3e-5 to 3e-9 W), to 1e-7 of the integral
/// of |P| at the tight one; at the default one it is within 1e-5 of it (these runs do little
/// work: millijoules, where the walk does joules).
#[test]
fn the_power_balance_holds_on_a_slope_and_over_a_ditch_edge() {
    let mut slope = Params::default();
    slope.gait.cycles = 0;
    slope.terrain.kind = TerrainKind::Slope;
    slope.terrain.slope = 3f64.to_radians();
    let mut edge = Params::default();
    edge.gait.cycles = 0;
    edge.terrain.kind = TerrainKind::Ditch;
    edge.terrain.position = 0.115;
    edge.terrain.edge_radius = 0.01;
    for (label, p) in [("slope", slope), ("ditch edge", edge)] {
        let mut ratios = Vec::new();
        for (rtol, energy_tol) in [(1e-6, 3e-5), (1e-10, 3e-9)] {
            let mut p = p;
            p.solver.rtol = rtol;
            p.solver.energy_tol = energy_tol;
            let b = triwheel::walk_metrics::energy_balance(&p, 1.5, 1e-3).unwrap();
            let worst = b.errors.iter().fold(0.0f64, |m, e| m.max(e.abs()));
            println!(
                "{label}, rtol {rtol:e}: largest |dE - W| {worst:.3e} J, integral |P| {:.3e} J, ratio {:.2e}",
                b.abs_work,
                worst / b.abs_work
            );
            assert!(b.abs_work > 1e-3, "{label}: the ground must do work ({} J)", b.abs_work);
            ratios.push(worst / b.abs_work);
        }
        assert!(ratios[0] < 1e-5 && ratios[1] < 1e-7, "{label}: {ratios:?}");
    }
    // Over the edge the front contacts stay on the arc, their normals tilted towards the ditch.
    let mut sim = Simulation::new(&edge).unwrap();
    sim.advance_to(1.5).unwrap();
    let (_, d) = sim.evaluate().unwrap();
    for f in &d.feet[1..] {
        let tilt = f.normal.x.atan2(f.normal.z);
        println!("front contact at x {:.5} m, normal tilted {:.2} degrees", f.point.x, tilt.to_degrees());
        assert!(f.contact.active && tilt > 0.05 && tilt < std::f64::consts::FRAC_PI_2, "tilt {tilt}");
    }
}

/// A step of 20 mm, lower than its 10 mm edge and 40 mm corner together, is an S of the two
/// arcs: its height rises from 0 to 20 mm with the slope and the normal turning continuously
/// (the height's differences over 1 um of s bounded by the steepest slope, the normal's by the
/// tighter arc's curvature at that slope), steepest at the inflection s = 0, whose slope is the closed form
/// sin(a) = sqrt(1 - (1 - h / (k + e))^2) of two tangent circles; a wheel rolled over it at a
/// constant centre height sees its contact point and force move continuously.
#[test]
fn a_step_lower_than_its_radii_is_a_smooth_s() {
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::Step;
    p.terrain.height = 0.02;
    p.terrain.edge_radius = 0.01;
    p.terrain.corner_radius = 0.04;
    p.validate().unwrap();
    let ground = Ground::with_terrain(&p.contact, &p.terrain);
    let (h, e, k) = (0.02f64, 0.01, 0.04);
    let steepest = (1.0 - (1.0 - h / (k + e)) * (1.0 - h / (k + e))).sqrt().asin();
    let ds = 1e-6;
    let (mut prev, mut max_tilt, mut tilt_at) = (ground.terrain().surface(-0.05, 0.0, 0.0), 0.0f64, 0.0);
    let (mut max_dz, mut max_dn) = (0.0f64, 0.0f64);
    for i in 1..=100_000 {
        let s = -0.05 + i as f64 * ds;
        let now = ground.terrain().surface(s, 0.0, 0.0);
        max_dz = max_dz.max((now.0 - prev.0).abs());
        max_dn = max_dn.max((now.1 - prev.1).norm());
        let tilt = (-now.1.x).atan2(now.1.z);
        if tilt > max_tilt {
            (max_tilt, tilt_at) = (tilt, s);
        }
        prev = now;
    }
    println!(
        "steepest {:.6} rad at s = {tilt_at:.2e} m (closed form {steepest:.6}); largest steps per um: height {max_dz:.2e} m, normal {max_dn:.2e}",
        max_tilt
    );
    assert!((prev.0 - h).abs() < 1e-15 && (ground.terrain().surface(-0.05, 0.0, 0.0).0).abs() < 1e-15);
    assert!((max_tilt - steepest).abs() < 1e-6 && tilt_at.abs() < 2e-6, "steepest {max_tilt} at {tilt_at}");
    // Over an arc of radius e the normal turns ds / (e cos(tilt)) per horizontal ds.
    assert!(max_dz <= ds * steepest.tan() * 1.001 && max_dn <= ds / (e * steepest.cos()) * 1.001, "{max_dz} {max_dn}");
    let r = p.wheel_radius;
    // (Clear of the ground the deepest rim point may jump, from facing the lower level to facing
    // the riser: where the force is zero on both sides. In contact it may not.)
    let (mut last, mut jump, mut force_jump) = (None::<(Vector3<f64>, f64, f64)>, 0.0f64, 0.0f64);
    let mut in_contact = 0;
    for i in 0..=20_000 {
        let c = Vector3::new(-0.1 + i as f64 * 1e-5, 0.0, h + r - 1e-3);
        let rim = ground.rim_contact(&c, &Vector3::y(), r);
        let f = ground.force_at(&rim, &Vector3::zeros(), &Vector3::y(), None).force.norm();
        if let Some((q, f0, h0)) = last {
            if rim.height < 0.0 || h0 < 0.0 {
                jump = jump.max((rim.point - q).norm());
                in_contact += 1;
            }
            force_jump = force_jump.max((f - f0).abs());
        }
        last = Some((rim.point, f, rim.height));
    }
    println!(
        "rolled over the S ({in_contact} positions in contact): the contact point steps at most {jump:.2e} m, the force {force_jump:.2e} N per 10 um"
    );
    assert!(in_contact > 1000);
    assert!(jump <= 1e-5 * (e + r) / e * 1.01 && force_jump <= p.contact.k * 1e-5 * 1.01, "{jump} {force_jump}");
}

/// The law's axes on a tilted plane (0.2 rad, rising along 0.7 rad): with c1 = c2 the paper's
/// axes (world x, y projected on the plane) and the wheel's (rolling lat x n, lateral lat: the
/// axle projected) give the same force, to 1e-12; with c1 != c2 the wheel's put c1 along the
/// rolling direction and c2 along the lateral one, the normal force -c1 vn - k h along n; and
/// the force's Jacobian in the velocity (D = -dF/dv, what the integrator's W uses) is the
/// central difference of the law, for both axes.
#[test]
fn the_wheel_axes_on_a_slope_are_consistent_with_the_world_axes() {
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::Slope;
    p.terrain.slope = 0.2;
    p.terrain.direction = 0.7;
    let n = Vector3::new(-0.2f64.sin() * 0.7f64.cos(), -0.2f64.sin() * 0.7f64.sin(), 0.2f64.cos());
    let centre = Vector3::new(0.3, -0.1, 0.0);
    for axle in [Vector3::new(0.1, 1.0, 0.05).normalize(), Vector3::new(-0.8, 0.5, -0.3).normalize()] {
        for vel in [Vector3::new(0.01, -0.02, 0.003), Vector3::new(-0.3, 0.1, -0.05)] {
            for (c1, c2) in [(800.0, 800.0), (800.0, 200.0)] {
                let mut world = p;
                world.contact.c1 = c1;
                world.contact.c2 = c2;
                let mut wheel = world;
                wheel.contact.tangent_axes = TangentAxes::Wheel;
                let (gw, gh) = (
                    Ground::with_terrain(&world.contact, &world.terrain),
                    Ground::with_terrain(&wheel.contact, &wheel.terrain),
                );
                // A wheel centre 1 mm closer to the plane than its radius (the plane through the origin).
                let below = centre - n * n.dot(&centre) + n * (p.wheel_radius - 1e-3);
                let rim = gw.rim_contact(&below, &axle, p.wheel_radius);
                assert!((rim.normal - n).norm() < 1e-15 && rim.height < 0.0);
                let (fw, fh) = (gw.force_at(&rim, &vel, &axle, None), gh.force_at(&rim, &vel, &axle, None));
                let lat = (axle - n * n.dot(&axle)).normalize();
                let long = lat.cross(&n);
                let normal = -c1 * vel.dot(&n) - p.contact.k * rim.height;
                assert!((fh.force.dot(&n) - normal).abs() < 1e-9 * normal.abs(), "normal force");
                assert!((fw.force.dot(&n) - normal).abs() < 1e-9 * normal.abs(), "normal force");
                assert!((fh.force.dot(&long) + c1 * vel.dot(&long)).abs() < 1e-12, "rolling: c1");
                assert!((fh.force.dot(&lat) + c2 * vel.dot(&lat)).abs() < 1e-12, "lateral: c2");
                if c1 == c2 {
                    assert!((fw.force - fh.force).norm() < 1e-12 * fw.force.norm(), "{} vs {}", fw.force, fh.force);
                }
                for (g, f) in [(&gw, &fw), (&gh, &fh)] {
                    let (d, _) = g.force_jacobian_at(f, &rim.normal, &vel, &axle, 1.0);
                    for col in 0..3 {
                        let mut dv = Vector3::zeros();
                        dv[col] = 1e-7;
                        let plus = g.force_at(&rim, &(vel + dv), &axle, None).force;
                        let minus = g.force_at(&rim, &(vel - dv), &axle, None).force;
                        let fd = -(plus - minus) / 2e-7;
                        assert!((d.column(col) - fd).norm() < 1e-6 * c1, "D column {col}: {} vs {fd}", d.column(col));
                    }
                }
            }
        }
    }
}

/// Newton's rim point is the deepest one: for 400 wheels around a ditch (over its top, rims,
/// walls, floor and floor corners; centres a random 0 to 3 mm lower than resting on the surface
/// below them; axles tilted up to 0.5 rad at any heading), against a search along the rim (20,000
/// samples, then golden sections on the best one's bracket) to 1e-10 m, and never higher than
/// the search's (a local minimum that is not the deepest would be). Many cut deep into the
/// edges' blocks (an oblique wheel beside a wall), where Newton alone cycled between a straight
/// piece and an arc (hence its bracket) or stopped in a shallower minimum (hence the samples).
#[test]
fn newton_finds_the_deepest_rim_point_around_a_ditch() {
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::Ditch;
    p.terrain.width = 0.08;
    p.terrain.depth = 0.05;
    p.terrain.edge_radius = 0.008;
    p.terrain.corner_radius = 0.035;
    p.validate().unwrap();
    let ground = Ground::with_terrain(&p.contact, &p.terrain);
    let r = p.wheel_radius;
    // A small deterministic generator (xorshift), so that a failure repeats.
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut worst, mut in_contact) = (0.0f64, 0);
    for _ in 0..400 {
        let s = -0.03 + 0.14 * uniform();
        let (tilt, heading) = (0.5 * (2.0 * uniform() - 1.0), std::f64::consts::TAU * uniform());
        let axle = Vector3::new(heading.cos() * tilt.cos(), heading.sin() * tilt.cos(), tilt.sin());
        let (top, _) = ground.terrain().surface(s, 0.0, 0.0);
        // Resting on the surface below: the centre r above it where it is level; lower by 0 to 3 mm.
        let c = Vector3::new(s, 0.0, top + r - 3e-3 * uniform());
        let rim = ground.rim_contact(&c, &axle, r);
        let e1 = (Vector3::z() - axle * axle.z).normalize();
        let e2 = axle.cross(&e1);
        let depth =
            |theta: f64| ground.rim_contact(&(c + (e1 * theta.cos() + e2 * theta.sin()) * r), &axle, 0.0).height;
        let n = 20_000;
        let step = std::f64::consts::TAU / n as f64;
        let (mut best, mut at) = (f64::INFINITY, 0.0);
        for j in 0..n {
            let d = depth(j as f64 * step);
            if d < best {
                (best, at) = (d, j as f64 * step);
            }
        }
        let (mut a, mut b) = (at - step, at + step);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..80 {
            let (x1, x2) = (b - g * (b - a), a + g * (b - a));
            if depth(x1) < depth(x2) { b = x2 } else { a = x1 }
        }
        let search = depth(0.5 * (a + b)).min(best);
        if search < 0.0 {
            in_contact += 1;
        }
        worst = worst.max((rim.height - search).abs());
        assert!(
            rim.height <= search + 1e-10,
            "s {s}, axle {axle:?}, centre {c:?}: Newton {} m, search {search} m",
            rim.height
        );
    }
    println!("{in_contact} of 400 wheels pressing; largest |Newton - search| {worst:.2e} m");
    assert!(worst < 1e-10 && in_contact > 100);
}

/// The walk's footholds against a ditch before the walk starts (the gait does not yet place
/// its feet around one). A side leg's rim lies in its plane at 60 deg to the walk, so along x it
/// spans r cos 60 deg either side of the contact point, the rear leg's r: the closed forms
/// below. The left foot's first step, from x = 0.22 cos 60 deg = 0.11 m to 0.17 m, is refused by
/// a ditch whose near edge (position - edge radius) is 0.115 m, naming terrain.width, the leg and
/// the step a crossing needs (w + 2 (e + r cos 60 deg)); the default ditch between the feet is
/// accepted for one cycle, and refused at five, where the rear foot's fourth step lands on it
/// (k = ceil((p - e - r + 0.22) / 0.06) = 4); a drive over the same ditch is not a walk, and a
/// robot put down on the edge and not walking (gait.cycles = 0) is not refused either.
#[test]
fn a_walk_whose_footholds_fall_in_a_ditch_is_refused_before_it_starts() {
    let ditch = |position: f64, cycles: u32| {
        let mut p = Params::default();
        p.terrain.kind = TerrainKind::Ditch;
        p.terrain.position = position;
        p.gait.cycles = cycles;
        p
    };
    let refusal = |p: &Params| match Simulation::new(p) {
        Err(Error::InvalidParameter { name, rule, .. }) => (name, rule),
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("accepted"),
    };
    let p = ditch(0.12, 1);
    let (e, r, w) = (p.terrain.edge_radius, p.wheel_radius, p.terrain.width);
    let (name, rule) = refusal(&p);
    let needed = w + 2.0 * (e + r * (std::f64::consts::PI / 3.0).cos());
    assert_eq!(name, "terrain.width");
    assert!(rule.contains("leg 2's wheel") && rule.contains("after swing 1"), "{rule}");
    assert!(rule.contains(&format!("{needed:.4} m")), "{rule}");
    Simulation::new(&ditch(0.0, 1)).expect("the default ditch lies between the feet of one cycle");
    let k = ((0.0 - e - r + 0.22) / 0.06f64).ceil();
    assert_eq!(k, 4.0);
    let (name, rule) = refusal(&ditch(0.0, 5));
    assert!(name == "terrain.width" && rule.contains("leg 1's wheel") && rule.contains("after swing 4"), "{rule}");
    let mut drive = ditch(0.12, 1);
    drive.mode = triwheel::params::Mode::Drive;
    Simulation::new(&drive).expect("a drive is not refused for the walk's footholds");
    Simulation::new(&ditch(0.1, 0)).expect("standing on the ditch's edge is not a walk into it");
}
