//! The entries of the parameter table ([`fields`](super::fields::fields)), by group, in the
//! table's order (the FMU's value references follow it, so the order is part of the
//! interface; `tests/golden_files.rs` holds it). Split from `fields.rs`, which keeps the
//! field types, their constructors and the lookups.

use super::fields::{Field, LEG_NAMES, LINK_NAMES, boolean, choice, int, mass_fields, real};
use super::{ContactLaw, LAW_CHOICES, METHOD_CHOICES, SOURCE_CHOICES};
use super::{DhRow, GaitParams, InputSource, KNEE_CHOICES, KneeBranch, Method, SolverParams};

/// Gravity, the platform, the legs (mounts, DH rows, bodies) and the wheels.
pub(super) fn robot(f: &mut Vec<Field>) {
    f.push(real(
        "gravity".into(),
        "m/s2",
        "Gravitational acceleration along -z".into(),
        true,
        |p| p.gravity,
        |p, v| p.gravity = v,
    ));
    mass_fields(f, "platform", "platform", |p, _, _| &mut p.platform, 0, 0);
    for i in 0..3 {
        for (k, axis) in ["x", "y", "z"].into_iter().enumerate() {
            f.push(real(
                format!("leg[{}].mount.{axis}", i + 1),
                "m",
                format!("Mount point O_{}0 of the {} leg in the platform frame, {axis}", i + 1, LEG_NAMES[i]),
                false,
                move |p| p.leg[i].mount[k],
                move |p, v| p.leg[i].mount[k] = v,
            ));
        }
        for j in 0..3 {
            let prefix = format!("leg[{}].link[{}]", i + 1, j + 1);
            type Acc = fn(&mut DhRow) -> &mut f64;
            let dh: [(&str, &'static str, Acc); 4] = [
                ("theta_offset", "rad", |d| &mut d.theta_offset),
                ("d", "m", |d| &mut d.d),
                ("a", "m", |d| &mut d.a),
                ("alpha", "rad", |d| &mut d.alpha),
            ];
            for (n, unit, acc) in dh {
                f.push(real(
                    format!("{prefix}.dh.{n}"),
                    unit,
                    format!("Standard DH parameter {n} of the {} link of the {} leg", LINK_NAMES[j], LEG_NAMES[i]),
                    false,
                    move |p| *acc(&mut p.leg[i].link[j].dh.clone()),
                    move |p, v| *acc(&mut p.leg[i].link[j].dh) = v,
                ));
            }
            let what = format!("{} link of the {} leg", LINK_NAMES[j], LEG_NAMES[i]);
            mass_fields(f, &prefix, &what, |p, i, j| &mut p.leg[i].link[j].body, i, j);
        }
    }
    f.push(real(
        "wheel.radius".into(),
        "m",
        "Wheel radius (contact at the lowest point of the rim; 0 = point foot)".into(),
        false,
        |p| p.wheel_radius,
        |p, v| p.wheel_radius = v,
    ));
}

/// The ground: the law and its coefficients.
pub(super) fn contact(f: &mut Vec<Field>) {
    f.push(real(
        "contact.k".into(),
        "N/m",
        "Ground stiffness k per foot (paper: Fz = -c1 zdot - k z; hunt_crossley: k delta^n, in N/m^n)".into(),
        true,
        |p| p.contact.k,
        |p, v| p.contact.k = v,
    ));
    f.push(real(
        "contact.c1".into(),
        "N.s/m",
        "Ground damping c1 on x and z per foot".into(),
        true,
        |p| p.contact.c1,
        |p, v| p.contact.c1 = v,
    ));
    f.push(real(
        "contact.c2".into(),
        "N.s/m",
        "Ground damping c2 on y per foot".into(),
        true,
        |p| p.contact.c2,
        |p, v| p.contact.c2 = v,
    ));
    f.push(boolean(
        "contact.no_adhesion",
        "Clamp the normal force to Fz >= 0 (false: the paper's literal law, the ground may pull)",
        true,
        |p| p.contact.no_adhesion,
        |p, v| p.contact.no_adhesion = v,
    ));
    f.push(real(
        "contact.ground_height".into(),
        "m",
        "Height of the ground plane".into(),
        false,
        |p| p.contact.ground_height,
        |p, v| p.contact.ground_height = v,
    ));
    f.push(choice(
        "contact.law",
        "Ground contact law",
        LAW_CHOICES,
        |p| p.contact.law as usize,
        |p, v| p.contact.law = ContactLaw::ALL[v.min(ContactLaw::ALL.len() - 1)],
    ));
    f.push(real(
        "contact.mu".into(),
        "1",
        "Friction coefficient of paper_coulomb and hunt_crossley: |Ft| <= mu Fz".into(),
        true,
        |p| p.contact.mu,
        |p, v| p.contact.mu = v,
    ));
    f.push(real(
        "contact.exponent".into(),
        "1",
        "Hunt-Crossley exponent n of Fz = k delta^n (1 + 3/2 alpha delta_dot)".into(),
        true,
        |p| p.contact.exponent,
        |p, v| p.contact.exponent = v,
    ));
    f.push(real(
        "contact.hc_damping".into(),
        "s/m",
        "Hunt-Crossley damping alpha of Fz = k delta^n (1 + 3/2 alpha delta_dot)".into(),
        true,
        |p| p.contact.hc_damping,
        |p, v| p.contact.hc_damping = v,
    ));
}

/// The built-in gait.
pub(super) fn gait(f: &mut Vec<Field>) {
    let g = |name: &str, unit: &'static str, desc: &str, get: fn(&GaitParams) -> f64, set: fn(&mut GaitParams, f64)| {
        real(format!("gait.{name}"), unit, desc.into(), false, move |p| get(&p.gait), move |p, v| set(&mut p.gait, v))
    };
    f.push(g("cycle_period", "s", "Period of one walking cycle", |g| g.cycle_period, |g, v| g.cycle_period = v));
    f.push(g(
        "swing_duration",
        "s",
        "Duration of one swing, liftoff to landing",
        |g| g.swing_duration,
        |g, v| g.swing_duration = v,
    ));
    f.push(g("liftoff_speed", "m/s", "Upward speed of the swing foot at the end of its 10 ms push-off ramp (the rim leaves the ground with about this speed)", |g| g.liftoff_speed, |g, v| g.liftoff_speed = v));
    f.push(g(
        "landing_speed",
        "m/s",
        "Downward speed of the swing foot's rim over the ground at the planned touchdown (horizontal speed zero)",
        |g| g.landing_speed,
        |g, v| g.landing_speed = v,
    ));
    f.push(g(
        "load_time",
        "s",
        "Time over which a landed leg takes up its load (decelerates from gait.landing_speed to rest)",
        |g| g.load_time,
        |g, v| g.load_time = v,
    ));
    for k in 0..3 {
        f.push(real(
            format!("gait.swing_start[{}]", k + 1),
            "s",
            format!("Time in the cycle at which swing {} of gait.leg_order starts", k + 1),
            false,
            move |p| p.gait.swing_start[k],
            move |p, v| p.gait.swing_start[k] = v,
        ));
    }
    f.push(g(
        "step_length",
        "m",
        "Forward advance of each foot per swing (+x)",
        |g| g.step_length,
        |g, v| g.step_length = v,
    ));
    f.push(g("step_height", "m", "Apex height of the swinging foot", |g| g.step_height, |g, v| g.step_height = v));
    f.push(g(
        "body_height",
        "m",
        "Height of the platform origin above the ground",
        |g| g.body_height,
        |g, v| g.body_height = v,
    ));
    f.push(g(
        "stance_radius",
        "m",
        "Distance of each foot from the platform centre in the initial stance",
        |g| g.stance_radius,
        |g, v| g.stance_radius = v,
    ));
    for k in 0..3 {
        f.push(int(
            &format!("gait.leg_order[{}]", k + 1),
            &format!("Leg that makes swing {} of each cycle (1 rear, 2 left, 3 right)", k + 1),
            1,
            3,
            move |p| p.gait.leg_order[k] as i64,
            move |p, v| p.gait.leg_order[k] = v as usize,
        ));
    }
    f.push(g("body_shift", "1", "Body shift before a swing, as a fraction of the way from the feet's centroid to the midpoint of the two stance feet", |g| g.body_shift, |g, v| g.body_shift = v));
    f.push(int(
        "gait.cycles",
        "Number of walking cycles; the robot stands still afterwards",
        0,
        1_000_000,
        |p| p.gait.cycles as i64,
        |p, v| p.gait.cycles = v as u32,
    ));
    f.push(choice(
        "gait.knee",
        "Knee branch of the closed-form IK",
        KNEE_CHOICES,
        |p| p.gait.knee as usize,
        |p, v| p.gait.knee = KneeBranch::ALL[v.min(KneeBranch::ALL.len() - 1)],
    ));
}

/// The input stage: where the joint motion comes from.
pub(super) fn input(f: &mut Vec<Field>) {
    f.push(choice(
        "input.source",
        "Source of the prescribed joint motion",
        SOURCE_CHOICES,
        |p| p.input.source as usize,
        |p, v| p.input.source = InputSource::ALL[v.min(InputSource::ALL.len() - 1)],
    ));
    f.push(real(
        "input.filter_frequency".into(),
        "Hz",
        "Natural frequency of the critically damped 2nd-order filter on external targets".into(),
        false,
        |p| p.input.filter_frequency,
        |p, v| p.input.filter_frequency = v,
    ));
}

/// The integrators.
pub(super) fn solver(f: &mut Vec<Field>) {
    f.push(choice(
        "solver.method",
        "Integrator",
        METHOD_CHOICES,
        |p| p.solver.method as usize,
        |p, v| p.solver.method = Method::ALL[v.min(Method::ALL.len() - 1)],
    ));
    let s =
        |name: &str, unit: &'static str, desc: &str, get: fn(&SolverParams) -> f64, set: fn(&mut SolverParams, f64)| {
            real(
                format!("solver.{name}"),
                unit,
                desc.into(),
                false,
                move |p| get(&p.solver),
                move |p, v| set(&mut p.solver, v),
            )
        };
    f.push(s("rtol", "1", "Relative tolerance of the adaptive integrators", |s| s.rtol, |s, v| s.rtol = v));
    f.push(s(
        "atol",
        "1",
        "Absolute tolerance of the adaptive integrators: positions and angles (m, rad), and velocities unless solver.atol_velocity is set",
        |s| s.atol,
        |s, v| s.atol = v,
    ));
    f.push(s(
        "atol_velocity",
        "1",
        "Absolute tolerance of the platform's velocities (m/s, rad/s); 0: solver.atol. 1e-6 takes a third of the right-hand sides on the default ground (torque error 2e-4 N m) but lets the power balance drift to 3e-5 of the integral of |P|",
        |s| s.atol_velocity,
        |s, v| s.atol_velocity = v,
    ));
    f.push(s(
        "atol_force",
        "N",
        "Absolute tolerance of the platform's velocities in force units: unless solver.atol_velocity is set they are held to atol_force / c, c the larger of contact.c1 and contact.c2 (6.3e-7 m/s on the default ground); 0: solver.atol",
        |s| s.atol_force,
        |s, v| s.atol_force = v,
    ));
    f.push(s(
        "energy_tol",
        "W",
        "Rosenbrock methods (ROS34PW2, the triple): largest energy-balance defect of one step (kinetic + potential change minus the work of actuators and ground) per unit of its length; 0: not controlled",
        |s| s.energy_tol,
        |s, v| s.energy_tol = v,
    ));
    f.push(s(
        "max_step",
        "s",
        "Largest internal step of the adaptive integrators",
        |s| s.max_step,
        |s, v| s.max_step = v,
    ));
    f.push(s(
        "min_step",
        "s",
        "Smallest internal step before the adaptive integrators fail",
        |s| s.min_step,
        |s, v| s.min_step = v,
    ));
    f.push(s("switch_step", "s", "Longest step the Rosenbrock triple (also ROS34PW2's steps at grazing feet) accepts across a contact switch whatever its error estimate (0: never)", |s| s.switch_step, |s, v| s.switch_step = v));
    f.push(s("fixed_step", "s", "Step of the fixed-step RK4 integrator", |s| s.fixed_step, |s, v| s.fixed_step = v));
    f.push(boolean(
        "solver.dense_output",
        "Step past output times and interpolate the outputs there (Rosenbrock with the built-in gait; false: land on every output time)",
        false,
        |p| p.solver.dense_output,
        |p, v| p.solver.dense_output = v,
    ));
    f.push(boolean(
        "solver.sliding",
        "ROS34PW2: wheels resting on the ground slide on it (Filippov) instead of chattering across it; far cheaper on stiff ground",
        false,
        |p| p.solver.sliding,
        |p, v| p.solver.sliding = v,
    ));
    f.push(boolean(
        "solver.settle",
        "Start from the static equilibrium on the ground",
        false,
        |p| p.solver.settle,
        |p, v| p.solver.settle = v,
    ));
}
