//! The three contact laws (`contact.law`) against values that do not come from the law's own
//! code: the static sinkage each law's closed form gives, Hunt–Crossley's coefficient of
//! restitution from its phase-plane integral, the paper's law reproduced bit for bit by the
//! bounded one where the bound never binds, the power balance, and the integrator's contact
//! Jacobian against finite differences where the friction bound binds.

mod common;

use triwheel::ground::{ContactForce, Ground};
use triwheel::params::{ContactLaw, ContactParams, Params};
use triwheel::simulation::Simulation;

const LAWS: [ContactLaw; 3] = [ContactLaw::Paper, ContactLaw::PaperCoulomb, ContactLaw::HuntCrossley];

fn with_law(law: ContactLaw) -> Params {
    let mut p = Params::default();
    p.contact.law = law;
    p
}

/// `ContactParams::hunt_crossley_like` gives the ground a study compares with the paper's: read
/// through the law's own force (not the mapping's formula), at the paper's static sinkage under
/// the load the Hunt–Crossley ground carries that load, and both resist a sinking rim with the
/// paper's c1 there (central differences in the rim's vertical speed).
#[test]
fn the_like_for_like_hunt_crossley_ground_matches_sinkage_and_damping_at_the_static_point() {
    let load = Params::default().mean_foot_load();
    assert!((load - 16.68).abs() < 0.01, "the default robot's mean foot load: {load} N");
    let fz = |c: &ContactParams, z: f64, w: f64| {
        Ground::new(c)
            .force(
                &nalgebra::Vector3::new(0.0, 0.0, z),
                &nalgebra::Vector3::new(0.0, 0.0, w),
                &nalgebra::Vector3::y(),
                None,
            )
            .force
            .z
    };
    for (k, c1, n) in [(1e5, 800.0, 1.5), (1e4, 261.0, 1.5), (1e8, 26000.0, 1.5), (3e6, 4500.0, 2.0), (2e5, 100.0, 1.0)]
    {
        let paper = ContactParams { k, c1, c2: c1, exponent: n, ..Params::default().contact };
        let hc = paper.hunt_crossley_like(load);
        assert_eq!(hc.law, ContactLaw::HuntCrossley);
        let z = -load / k;
        let (fp, fh) = (fz(&paper, z, 0.0), fz(&hc, z, 0.0));
        assert!((fp - load).abs() <= 1e-12 * load && (fh - load).abs() <= 1e-10 * load, "k {k}, n {n}: {fp} N, {fh} N");
        let dw = 1e-7;
        let damping = |c: &ContactParams| (fz(c, z, -dw) - fz(c, z, dw)) / (2.0 * dw);
        let (dp, dh) = (damping(&paper), damping(&hc));
        assert!(
            (dp - c1).abs() <= 1e-6 * c1 && (dh - c1).abs() <= 1e-6 * c1,
            "k {k}, n {n}: {dp}, {dh} N s/m, want {c1}"
        );
    }
    // At the default ground the figures the docs give: 7.74e6 N/m^1.5 and 31.98 s/m.
    let hc = Params::default().contact.hunt_crossley_like(load);
    assert!(
        (hc.k - 7.743e6).abs() < 1e3 && (hc.hc_damping - 31.98).abs() < 0.01,
        "{} N/m^1.5, {} s/m",
        hc.k,
        hc.hc_damping
    );
}

/// Settled on the ground, each foot carries k delta^n (n = 1 for the paper's laws) at its own
/// penetration, and the three carry the weight.
#[test]
fn every_law_settles_where_its_closed_form_says() {
    for law in LAWS {
        let mut p = with_law(law);
        p.solver.settle = true;
        let sim = Simulation::new(&p).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        let n = if law == ContactLaw::HuntCrossley { p.contact.exponent } else { 1.0 };
        let mut total = 0.0;
        for (i, f) in d.feet.iter().enumerate() {
            let delta = -f.contact.height;
            assert!(delta > 0.0 && f.contact.active, "{law:?} leg {}: not pressing ({delta} m)", i + 1);
            let closed = p.contact.k * delta.powf(n);
            let fz = f.contact.force.z;
            assert!((fz - closed).abs() <= 1e-9 * closed, "{law:?} leg {}: Fz {fz} N, k delta^n {closed} N", i + 1);
            total += fz;
        }
        let weight = sim.model().total_mass * p.gravity;
        assert!((total - weight).abs() <= 1e-9 * weight, "{law:?}: the feet carry {total} N of {weight} N");
    }
}

/// Hunt–Crossley's restitution from its phase-plane integral: with m delta'' = -k delta^n
/// (1 + b delta'), b = 3/2 alpha, the integral of m v dv / (1 + b v) equals minus the spring's
/// potential, which is the same at entry and exit (delta = 0), so x = b v obeys
/// x - ln(1 + x) = const: the exit speed solves x_o - ln(1 + x_o) = x_i - ln(1 + x_i) with
/// x_o in (-1, 0), whatever m, k and n. A point mass dropped on the law (RK4, no gravity during
/// the impact) must leave at that speed.
/// The restitution the phase-plane integral below gives for damping alpha and entry speed v:
/// x_o in (-1, 0) with x_o - ln(1 + x_o) = x_i - ln(1 + x_i), x = 3/2 alpha v, found by
/// bisection (g decreases from infinity to 0 on that interval); e = -x_o / x_i.
fn hunt_crossley_restitution(alpha: f64, v: f64) -> f64 {
    let xi = 1.5 * alpha * v;
    let g = |x: f64| x - (1.0 + x).ln();
    let (mut lo, mut hi) = (-1.0 + 1e-15, 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > g(xi) { lo = mid } else { hi = mid }
    }
    -0.5 * (lo + hi) / xi
}

#[test]
fn hunt_crossley_restitution_matches_its_phase_plane_integral() {
    for (n, alpha, v_in, mass, k) in [(1.5, 0.5, 0.4, 1.7, 1e5), (1.5, 32.0, 0.05, 0.2, 3e6), (1.0, 2.0, 0.3, 5.0, 1e4)]
    {
        let mut p = with_law(ContactLaw::HuntCrossley);
        p.contact.exponent = n;
        p.contact.hc_damping = alpha;
        p.contact.k = k;
        p.contact.c1 = 0.0;
        p.contact.c2 = 0.0;
        let e_closed = hunt_crossley_restitution(alpha, v_in);

        // The impact: height z (< 0 pressing), vertical speed w, force from the FMU's law.
        let force = |z: f64, w: f64| -> f64 {
            let f: ContactForce = Ground::new(&p.contact).force(
                &nalgebra::Vector3::new(0.0, 0.0, z),
                &nalgebra::Vector3::new(0.0, 0.0, w),
                &nalgebra::Vector3::y(),
                None,
            );
            f.force.z
        };
        let acc = |z: f64, w: f64| if z <= 0.0 { force(z, w) / mass } else { 0.0 };
        let (mut z, mut w) = (0.0, -v_in);
        let period = std::f64::consts::PI * (mass / k).sqrt();
        let h = period * 1e-5;
        let mut t = 0.0;
        while z <= 0.0 && t < 100.0 * period {
            let (k1z, k1w) = (w, acc(z, w));
            let (k2z, k2w) = (w + 0.5 * h * k1w, acc(z + 0.5 * h * k1z, w + 0.5 * h * k1w));
            let (k3z, k3w) = (w + 0.5 * h * k2w, acc(z + 0.5 * h * k2z, w + 0.5 * h * k2w));
            let (k4z, k4w) = (w + h * k3w, acc(z + h * k3z, w + h * k3w));
            z += h / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
            w += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
            t += h;
        }
        let e = w / v_in;
        assert!(z > 0.0, "n {n}, alpha {alpha}: the mass did not leave the ground");
        assert!((e - e_closed).abs() < 1e-4, "n {n}, alpha {alpha}, v {v_in}: restitution {e}, closed form {e_closed}");
    }
}

/// Below the friction bound the bounded law is the paper's to the bit: a stance with mu = 1e6
/// (0..0.8 s, before the first liftoff) gives the same torques and platform state, and the
/// paper's run confirms that |Ft| < mu Fz held at every sample (else the check proves nothing).
#[test]
fn a_bound_that_never_binds_leaves_the_papers_law_bit_for_bit() {
    let paper = with_law(ContactLaw::Paper);
    let mut bounded = with_law(ContactLaw::PaperCoulomb);
    bounded.contact.mu = 1e6;
    let (mut a, mut b) = (Simulation::new(&paper).unwrap(), Simulation::new(&bounded).unwrap());
    for k in 0..=800 {
        let t = k as f64 * 1e-3;
        a.advance_to(t).unwrap();
        b.advance_to(t).unwrap();
        let ((_, da), (_, db)) = (a.evaluate().unwrap(), b.evaluate().unwrap());
        for f in &da.feet {
            let ft = f.contact.force.x.hypot(f.contact.force.y);
            assert!(
                ft < bounded.contact.mu * f.contact.force.z,
                "t = {t}: the bound binds ({ft} N at Fz {} N)",
                f.contact.force.z
            );
        }
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(da.tau[i][j].to_bits(), db.tau[i][j].to_bits(), "t = {t}: leg {} joint {}", i + 1, j + 1);
            }
        }
        assert_eq!(a.state, b.state, "t = {t}");
    }
}

/// The power balance from the outputs (kinetic + potential change against the integrated
/// actuator and contact work) to 1e-6 of the integral of |P| at the default tolerance, for
/// each law over the default cycle.
#[test]
fn every_law_keeps_the_power_balance_at_the_default_tolerance() {
    for law in [ContactLaw::PaperCoulomb, ContactLaw::HuntCrossley] {
        let b = triwheel::walk_metrics::energy_balance(&with_law(law), 4.6, 1e-3).unwrap();
        let drift = b.errors.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        assert!(b.abs_work > 1.0, "{law:?}: the cycle must do work ({} J)", b.abs_work);
        assert!(drift < 1e-6 * b.abs_work, "{law:?}: dE - work up to {drift} J, integral |P| {} J", b.abs_work);
    }
}

/// The integrator's contact Jacobian carries the bounded laws' terms: in a stance where the
/// friction bound binds at every foot (mu = 0.02) and on Hunt–Crossley ground, its twist-rate
/// rows match central differences of the right-hand side.
#[test]
fn contact_jacobian_carries_the_bound_and_hunt_crossley() {
    use triwheel::integrator::{ContactJacobian, System};
    let mut coulomb = with_law(ContactLaw::PaperCoulomb);
    coulomb.contact.mu = 0.02;
    for (label, p, binds) in
        [("paper_coulomb at mu 0.02", coulomb, true), ("hunt_crossley", with_law(ContactLaw::HuntCrossley), false)]
    {
        let mut sim = Simulation::new(&p).unwrap();
        sim.advance_to(0.5).unwrap();
        let sys = System::new(&sim.scene, &sim.input);
        let (_, d0) = sys.rate(&sim.state, &triwheel::dynamics::Options::RATES).unwrap();
        for f in &d0.feet {
            assert!(f.contact.active && !f.contact.clamped, "{label}: expected three pressing feet at 0.5 s");
            let (ft, cv) =
                (f.contact.force.x.hypot(f.contact.force.y), (p.contact.c1 * f.vel.x).hypot(p.contact.c2 * f.vel.y));
            assert_eq!(cv > ft * (1.0 + 1e-12), binds, "{label}: the bound binds: {binds} ({ft} N of {cv} N)");
        }
        let jac = ContactJacobian::new(&sim.scene.ground, &sim.state, &d0.feet, &d0.composite).matrix12();
        let fd = common::rhs_jacobian_by_differences(&sys, &sim.state, 1e-9, 1e-7);
        common::assert_twist_rate_blocks_match(label, &jac, &fd, 2e-2);
    }
}

/// `solver.sliding` is the paper's law's remedy; with a bounded law it is refused by name.
#[test]
fn sliding_is_refused_with_the_bounded_laws() {
    let mut p = with_law(ContactLaw::HuntCrossley);
    p.solver.sliding = true;
    match p.validate() {
        Err(triwheel::error::Error::InvalidParameter { name, .. }) => assert_eq!(name, "solver.sliding"),
        other => panic!("expected solver.sliding refused, got {other:?}"),
    }
    let mut q = with_law(ContactLaw::Paper);
    q.contact.k = 1e9;
    assert!(matches!(q.validate(), Err(triwheel::error::Error::InvalidParameter { name, .. }) if name == "contact.k"));
    q.contact.law = ContactLaw::HuntCrossley;
    assert!(q.validate().is_ok(), "1e9 N/m^n is a Hunt–Crossley stiffness");
}

/// Issue 15's cost target on Hunt–Crossley: on the like-for-like ground of the paper's
/// k = 1e7 N/m at critical damping the default cycle takes at most twice the right-hand sides
/// of Hunt–Crossley's default ground, at one velocity tolerance for both (1e-8 m/s,
/// `solver.atol_force` 0): what this checks is that the continuous law has no chatter for the
/// integrator to resolve on stiff ground. Before the grazing test measured the clamp's distance
/// as a penetration, every foot under k * 1e-9 = 7.7 N counted as grazing there and took the
/// triple's short steps: 67k. The default force tolerance holds the velocities to 5e-4 N / c,
/// tighter on the stiff ground by its damping, for the same torque accuracy: 2.6 times the
/// right-hand sides there (docs/contact-laws.md).
#[test]
fn hunt_crossley_on_stiff_ground_costs_at_most_twice_its_default() {
    let rhs = |p: &Params| {
        let mut sim = Simulation::new(p).unwrap();
        sim.advance_to(4.6).unwrap();
        sim.integrator.stats().evaluations
    };
    let mut base = Params::default();
    base.solver.atol_force = 0.0;
    let load = base.mean_foot_load();
    base.contact = base.contact.hunt_crossley_like(load);
    let (k, c) = (1e7f64, 2.0 * (1e7 * base.total_mass() / 3.0).sqrt());
    let mut stiff = base;
    let paper = ContactParams { law: ContactLaw::Paper, k, c1: c, c2: c, ..base.contact };
    stiff.contact = paper.hunt_crossley_like(load);
    let (n0, n1) = (rhs(&base), rhs(&stiff));
    assert!(n1 <= 2 * n0, "right-hand sides: {n1} on the stiff ground, {n0} on the default");
}

/// A drop test of the platform on one wheel: the robot, its joints held (input.source =
/// joint_angles at their start values), tilted 6 deg so that the right wheel is 0.5 mm above the
/// ground and the others a centimetre or more, falls at 0.3 m/s without gravity (so that only
/// the ground acts) on frictionless Hunt–Crossley ground (mu = 0). Over the impact (about a
/// millisecond) the wheel point moves like a mass on the law, so it must leave at the speed of
/// the phase-plane root above, whatever the robot's effective mass there; what the closed form
/// leaves out (the platform's rotation during the impact, the velocity-product terms) is a
/// few parts in ten thousand here (measured: e = 0.86987 against 0.86934).
#[test]
fn the_platform_dropped_on_one_wheel_rebounds_at_hunt_crossleys_restitution() {
    use triwheel::params::InputSource;
    let mut p = with_law(ContactLaw::HuntCrossley);
    p.input.source = InputSource::JointAngles;
    p.gravity = 0.0;
    p.contact.mu = 0.0;
    p.contact.k = 1e9;
    p.contact.hc_damping = 0.5;
    let v_in = 0.3;
    let mut sim = Simulation::new(&p).unwrap();
    // Tilt about the platform's x axis, then put the lowest wheel 0.5 mm above the ground.
    let tilt = nalgebra::UnitQuaternion::from_euler_angles(6f64.to_radians(), 0.0, 0.0);
    sim.state.base.rot = tilt * sim.state.base.rot;
    let heights = |sim: &Simulation| sim.evaluate().unwrap().1.feet.map(|f| f.contact.height);
    let h = heights(&sim);
    let low = (0..3).min_by(|&a, &b| h[a].total_cmp(&h[b])).unwrap();
    sim.state.base.pos.z -= h[low] - 5e-4;
    let h = heights(&sim);
    assert!((0..3).filter(|&i| i != low).all(|i| h[i] > 5e-3), "one wheel low: heights {h:?}");
    let world_down = sim.state.base.rot.inverse() * nalgebra::Vector3::new(0.0, 0.0, -v_in);
    sim.state.base.twist.v = world_down;
    let (mut before, mut after, mut touched) = (None, None, false);
    let dt = 2e-6;
    for k in 1..5000 {
        sim.advance_to(k as f64 * dt).unwrap();
        let (_, d) = sim.evaluate().unwrap();
        let f = d.feet[low];
        if !touched && f.contact.active {
            touched = true;
        } else if !touched {
            before = Some(f.vel.z);
        } else if !f.contact.active {
            after = Some(f.vel.z);
            break;
        }
        assert!((0..3).filter(|&i| i != low).all(|i| !d.feet[i].contact.active), "another wheel touched");
    }
    let (vi, vo) = (-before.expect("fell"), after.expect("left the ground"));
    let e_closed = hunt_crossley_restitution(p.contact.hc_damping, vi);
    let e = vo / vi;
    assert!(
        (e - e_closed).abs() < 2e-3,
        "leg {}: restitution {e} (in {vi} m/s, out {vo} m/s), closed form {e_closed}",
        low + 1
    );
}

/// Issue 33 item 5: ground that cannot carry the robot is refused before the walk, naming the
/// parameter (and, for a ground too soft, the sinkage it gives), where it was accepted and the
/// walk failed a second later with "leg 1 cannot reach target". The threshold comes from the
/// closed form here, not from the rule's code: on two feet each carries m g / 2, so the
/// paper's laws sink m g / (2 k) and the softest k that keeps that within the wheel's radius is
/// m g / (2 r); a ground 1 % softer is refused with that sinkage in the message, 1 % stiffer
/// is accepted. Without gravity nothing needs carrying and no ground at all stays legal.
#[test]
fn ground_that_cannot_carry_the_robot_is_refused_naming_the_parameter() {
    fn refused(p: &Params) -> (String, String) {
        match p.validate() {
            Err(e) => match &e {
                triwheel::error::Error::InvalidParameter { name, .. } => (name.clone(), e.to_string()),
                _ => panic!("expected a parameter refusal, got {e:?}"),
            },
            Ok(()) => panic!("expected a refusal, got Ok"),
        }
    }
    let d = Params::default();
    // The robot's mass summed here from its parts, not through the rule's helper.
    let mut m = d.platform.mass;
    for leg in &d.leg {
        for link in &leg.link {
            m += link.body.mass;
        }
    }
    assert!((m - d.total_mass()).abs() < 1e-12 && (5.0..5.2).contains(&m), "mass {m}");
    for law in LAWS {
        let mut p = with_law(law);
        p.contact.k = 0.0;
        let (name, msg) = refused(&p);
        assert_eq!(name, "contact.k", "{law:?}: {msg}");
        assert!(msg.contains("cannot carry the robot") && msg.contains("falls through"), "{msg}");
        let mut p = with_law(law);
        p.contact.c1 = 0.0;
        let (name, msg) = refused(&p);
        assert_eq!(name, "contact.c1", "{law:?}: {msg}");
        assert!(msg.contains("no damping on x"), "{msg}");
        // The study's softest ground and the default stay legal (k = 1e3 N/m^1.5 would sink a
        // Hunt–Crossley foot 86 mm: its like-for-like ground of 1e3 N/m is much stiffer).
        let mut p = with_law(law);
        p.contact.k =
            if law == ContactLaw::HuntCrossley { 1e3_f64.powf(1.5) * (m * d.gravity / 2.0).powf(-0.5) } else { 1e3 };
        assert!(p.validate().is_ok(), "{law:?} at k = {}", p.contact.k);
        assert!(with_law(law).validate().is_ok(), "{law:?} default");
    }
    let mut p = with_law(ContactLaw::HuntCrossley);
    p.contact.hc_damping = 0.0;
    assert_eq!(refused(&p).0, "contact.hc_damping");

    let k_min = m * d.gravity / (2.0 * d.wheel_radius);
    for law in [ContactLaw::Paper, ContactLaw::PaperCoulomb] {
        let mut p = with_law(law);
        p.contact.k = 0.99 * k_min;
        let (name, msg) = refused(&p);
        assert_eq!(name, "contact.k", "{msg}");
        let sinkage = m * d.gravity / (2.0 * p.contact.k);
        assert!(msg.contains(&format!("{sinkage:.4} m")) && msg.contains("wheel.radius"), "{msg} ({sinkage})");
        p.contact.k = 1.01 * k_min;
        assert!(p.validate().is_ok(), "k = 1.01 m g / (2 r) = {} N/m", p.contact.k);
    }
    // Hunt–Crossley sinks (m g / (2 k))^(1/n): its threshold is k = m g / 2 / r^n.
    let mut p = with_law(ContactLaw::HuntCrossley);
    let k_hc = m * d.gravity / 2.0 / d.wheel_radius.powf(p.contact.exponent);
    p.contact.k = 0.99 * k_hc;
    assert_eq!(refused(&p).0, "contact.k");
    p.contact.k = 1.01 * k_hc;
    assert!(p.validate().is_ok());

    let mut free = Params { gravity: 0.0, ..Default::default() };
    free.contact.k = 0.0;
    free.contact.c1 = 0.0;
    assert!(free.validate().is_ok(), "no gravity, no ground: the free-floating checks' robot");
}

/// The same rule for a tunable change mid-run: the retune is refused by name and the run goes
/// on, bit for bit, as if it had not been asked.
#[test]
fn a_retune_to_ground_that_cannot_carry_the_robot_is_refused_and_the_run_goes_on() {
    let p = Params::default();
    let mut a = Simulation::new(&p).unwrap();
    let mut b = Simulation::new(&p).unwrap();
    a.advance_to(0.2).unwrap();
    b.advance_to(0.2).unwrap();
    let mut soft = p;
    soft.contact.k = 0.0;
    let e = a.retune(&soft).expect_err("k = 0 mid-run");
    assert!(e.to_string().contains("contact.k"), "{e}");
    // Ground 1 % softer than the two-foot limit m g / (2 r): refused naming k and the radius.
    soft.contact.k = 0.99 * p.total_mass() * p.gravity / (2.0 * p.wheel_radius);
    let e = a.retune(&soft).expect_err("too soft mid-run");
    assert!(e.to_string().contains("contact.k") && e.to_string().contains("wheel.radius"), "{e}");
    a.advance_to(0.5).unwrap();
    b.advance_to(0.5).unwrap();
    assert_eq!(a.state, b.state, "the refused retune changed the run");
}

/// A legal retune to soft ground at a communication point (k = 3e3 N/m at critical damping,
/// 0.3 s into the default walk): the plans made after it adapt to the new sinkage, so the
/// swings planned after it (legs 3 and 1, planned at the shifts after the first landing) lift
/// and land once each, softly; the first swing (leg 2) was planned at t = 0 for the stiff
/// ground and lands as on it (15 ms early at 0.09 m/s, four contact switches), and the walk
/// completes with the tilt within 3 deg.
#[test]
fn a_retune_to_soft_ground_mid_walk_is_walked_on() {
    let p = Params::default();
    let mut sim = Simulation::new(&p).unwrap();
    sim.trace_contacts();
    sim.advance_to(0.3).unwrap();
    let mut soft = p;
    let c = 2.0 * (1.7f64 * 3e3).sqrt();
    (soft.contact.k, soft.contact.c1, soft.contact.c2) = (3e3, c, c);
    sim.retune(&soft).unwrap();
    let mut tilt: f64 = 0.0;
    for k in 1..=475 {
        sim.advance_to(0.3 + k as f64 * 0.01).unwrap();
        let e = sim.state.base.rot.euler_angles();
        tilt = tilt.max(e.0.abs()).max(e.1.abs());
    }
    let (events, bounces) = triwheel::walk_metrics::cluster(&sim.contact_trace.take().unwrap().switches);
    assert!(bounces.iter().all(|b| b.leg == 2), "{bounces:?}");
    assert!(events.iter().any(|e| e.leg == 2 && e.touchdown), "{events:?}");
    for leg in [3, 1] {
        let mine: Vec<_> = events.iter().filter(|e| e.leg == leg).collect();
        assert_eq!(mine.len(), 2, "leg {leg}: {events:?}");
        assert!(-mine[1].vel[2] <= 0.05, "leg {leg}: {events:?}");
    }
    assert!(tilt.to_degrees() <= 3.0, "tilt {} deg", tilt.to_degrees());
}

/// Issue 33 item 5, the run-time half: on soft ground (k = 1e3 N/m at critical damping) a walk
/// that runs out of reach during the run (here its steps, 0.12 m, are too long for the rear leg: the walk of
/// the default steps completes since the gait adapts to the sinkage, tests/soft_ground.rs) must
/// name the ground and its sinkage besides the gait's parameters, because the sinkage is what
/// the legs reach down into. The sinkages are checked against m g / (3k) and m g / (2k).
#[test]
fn a_reach_failure_on_soft_ground_names_the_ground_and_its_sinkage() {
    let mut p = Params::default();
    p.contact.k = 1e3;
    p.contact.c1 = 82.5;
    p.contact.c2 = 82.5;
    p.gait.step_length = 0.12;
    let mut sim = Simulation::new(&p).unwrap();
    let e = sim.advance_to(p.gait.cycle_period).expect_err("0.12 m steps are out of the legs' reach");
    assert!(matches!(e, triwheel::error::Error::Unreachable { .. }), "{e}");
    let w = p.total_mass() * p.gravity;
    let msg = format!("{e}{}", p.culprits(&e));
    for want in [
        "contact.k = 1e3".to_string(),
        "contact.c1 = 8.25e1".to_string(),
        format!("sinks {:.4} m on three feet and {:.4} m on two", w / 3e3, w / 2e3),
        "gait.body_height".to_string(),
    ] {
        assert!(msg.contains(&want), "{want:?} not in {msg}");
    }
}
