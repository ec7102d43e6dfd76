//! The parameter table: every scalar parameter once, with its name, unit, description, range and
//! access, in the table's order (the FMU's value references follow it, so the order is part of
//! the interface; `tests/golden_files.rs` holds it). The setters by name, the FMU's variables,
//! the generated docs/variables.md and the range checks all read it through
//! `fields()` in `fields.rs`. Adding a parameter is adding a row here.

use super::ranges::{FIXED_STEP_MIN, Range};
use super::rows::{At, Entry, FIXED, Row, TUNABLE, boolean, choice, int, real};
use super::{ContactLaw, Handover, InputSource, KneeBranch, MassProps, Method, Params, TangentAxes};
use super::{HANDOVER_CHOICES, KNEE_CHOICES, LAW_CHOICES, METHOD_CHOICES, SOURCE_CHOICES, TANGENT_AXES_CHOICES};

pub(super) const TABLE: &[Entry] = &[
    Entry::Rows(&[real(
        "gravity",
        "m/s2",
        "Gravitational acceleration along -z",
        TUNABLE,
        Range::new(0.0, 100.0, "0 (no gravity) to ten times the Earth's"),
        |p, _| &mut p.gravity,
    )]),
    // The platform's body: `{body}` is `platform` outside the legs.
    Entry::Rows(BODY),
    Entry::EachLeg(&[Entry::Rows(MOUNT), Entry::EachLink(&[Entry::Rows(DH), Entry::Rows(BODY)])]),
    Entry::Rows(&[real(
        "wheel.radius",
        "m",
        "Wheel radius (contact at the lowest point of the rim; 0 = point foot)",
        FIXED,
        Range::new(0.0, 0.5, "0 (point foot) to 0.5 m, and below the lower links' length"),
        |p, _| &mut p.wheel_radius,
    )]),
    Entry::Rows(WHEEL),
    Entry::Rows(CONTACT),
    Entry::Rows(GAIT_TIMES),
    Entry::EachSwing(&[Entry::Rows(&[real(
        "gait.swing_start[{k}]",
        "s",
        "Time in the cycle at which swing {k} of gait.leg_order starts",
        FIXED,
        Range::new(0.0, 1e3, "a time in the cycle, 0 to 1000 s"),
        |p, at| &mut p.gait.swing_start[at.swing()],
    )])]),
    Entry::Rows(GAIT_GEOMETRY),
    Entry::EachSwing(&[Entry::Rows(&[int(
        "gait.leg_order[{k}]",
        "Leg that makes swing {k} of each cycle (1 rear, 2 left, 3 right)",
        (1, 3),
        |p, at| p.gait.leg_order[at.swing()] as i64,
        |p, at, v| p.gait.leg_order[at.swing()] = v as usize,
    )])]),
    Entry::Rows(GAIT_REST),
    Entry::Rows(INPUT),
    Entry::Rows(SOLVER),
    // Last, so that the earlier parameters keep their places (value references are append-only).
    Entry::EachDrive(&[Entry::Rows(super::drive_rows::DRIVE)]),
    // The terrain after the drives, for the same reason.
    Entry::Rows(super::terrain_rows::TERRAIN),
    Entry::Rows(super::driving_rows::DRIVING),
];

/// The body a mass row is inside: the link's inside a link's repetition, else the platform.
fn body(p: &mut Params, at: At) -> &mut MassProps {
    match at.link {
        Some(j) => &mut p.leg[at.leg()].link[j].body,
        None => &mut p.platform,
    }
}

const COM: Range = Range::new(-1.0, 1.0, "within 1 m of the body's frame");
const MOMENT: Range = Range::new(0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m");
const PRODUCT: Range = Range::new(-1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m");
const INERTIA: &str = "kg.m2";

/// Mass, centre of mass and inertia of one rigid body (the platform, or a link).
const BODY: &[Row] = &[
    real("{body}.mass", "kg", "Mass of the {what}", FIXED, Range::new(1e-3, 1e3, "a body of 1 g to 1 t"), |p, at| {
        &mut body(p, at).mass
    }),
    real("{body}.com.x", "m", "Centre of mass of the {what}, x in its own frame", FIXED, COM, |p, at| {
        &mut body(p, at).com[0]
    }),
    real("{body}.com.y", "m", "Centre of mass of the {what}, y in its own frame", FIXED, COM, |p, at| {
        &mut body(p, at).com[1]
    }),
    real("{body}.com.z", "m", "Centre of mass of the {what}, z in its own frame", FIXED, COM, |p, at| {
        &mut body(p, at).com[2]
    }),
    real(
        "{body}.inertia.xx",
        INERTIA,
        "Inertia tensor of the {what} about its centre of mass, xx in its own frame",
        FIXED,
        MOMENT,
        |p, at| &mut body(p, at).inertia.xx,
    ),
    real(
        "{body}.inertia.yy",
        INERTIA,
        "Inertia tensor of the {what} about its centre of mass, yy in its own frame",
        FIXED,
        MOMENT,
        |p, at| &mut body(p, at).inertia.yy,
    ),
    real(
        "{body}.inertia.zz",
        INERTIA,
        "Inertia tensor of the {what} about its centre of mass, zz in its own frame",
        FIXED,
        MOMENT,
        |p, at| &mut body(p, at).inertia.zz,
    ),
    real(
        "{body}.inertia.xy",
        INERTIA,
        "Inertia tensor of the {what} about its centre of mass, xy in its own frame",
        FIXED,
        PRODUCT,
        |p, at| &mut body(p, at).inertia.xy,
    ),
    real(
        "{body}.inertia.xz",
        INERTIA,
        "Inertia tensor of the {what} about its centre of mass, xz in its own frame",
        FIXED,
        PRODUCT,
        |p, at| &mut body(p, at).inertia.xz,
    ),
    real(
        "{body}.inertia.yz",
        INERTIA,
        "Inertia tensor of the {what} about its centre of mass, yz in its own frame",
        FIXED,
        PRODUCT,
        |p, at| &mut body(p, at).inertia.yz,
    ),
];

const MOUNT_RANGE: Range = Range::new(-1.0, 1.0, "a mount within 1 m of the platform origin");

const MOUNT: &[Row] = &[
    real(
        "leg[{i}].mount.x",
        "m",
        "Mount point O_{i}0 of the {leg} leg in the platform frame, x",
        FIXED,
        MOUNT_RANGE,
        |p, at| &mut p.leg[at.leg()].mount[0],
    ),
    real(
        "leg[{i}].mount.y",
        "m",
        "Mount point O_{i}0 of the {leg} leg in the platform frame, y",
        FIXED,
        MOUNT_RANGE,
        |p, at| &mut p.leg[at.leg()].mount[1],
    ),
    real(
        "leg[{i}].mount.z",
        "m",
        "Mount point O_{i}0 of the {leg} leg in the platform frame, z",
        FIXED,
        MOUNT_RANGE,
        |p, at| &mut p.leg[at.leg()].mount[2],
    ),
];

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;
const TURN: Range = Range::new(-TWO_PI, TWO_PI, "an angle of at most one turn");

/// One link's standard Denavit–Hartenberg row.
const DH: &[Row] = &[
    real(
        "leg[{i}].link[{j}].dh.theta_offset",
        "rad",
        "Standard DH parameter theta_offset of the {link} link of the {leg} leg",
        FIXED,
        TURN,
        |p, at| &mut p.leg[at.leg()].link[at.link()].dh.theta_offset,
    ),
    real(
        "leg[{i}].link[{j}].dh.d",
        "m",
        "Standard DH parameter d of the {link} link of the {leg} leg",
        FIXED,
        Range::new(-1.0, 1.0, "a link offset of at most 1 m"),
        |p, at| &mut p.leg[at.leg()].link[at.link()].dh.d,
    ),
    real(
        "leg[{i}].link[{j}].dh.a",
        "m",
        "Standard DH parameter a of the {link} link of the {leg} leg",
        FIXED,
        Range::new(0.0, 1.0, "a link length of at most 1 m"),
        |p, at| &mut p.leg[at.leg()].link[at.link()].dh.a,
    ),
    real(
        "leg[{i}].link[{j}].dh.alpha",
        "rad",
        "Standard DH parameter alpha of the {link} link of the {leg} leg",
        FIXED,
        TURN,
        |p, at| &mut p.leg[at.leg()].link[at.link()].dh.alpha,
    ),
];

const DAMPING: Range =
    Range::new(0.0, 1e5, "0 to 1e5 N.s/m, several times the critical damping of the stiffest ground");

/// The wheel disc (joint 4's body), split off each link 3: `leg[i].link[3].*` stay the lower
/// link with its wheel, so the braked robot is the one before the wheel joint.
const WHEEL: &[Row] = &[
    real(
        "wheel.mass",
        "kg",
        "Mass of each wheel disc, the part of leg[i].link[3].mass that spins about the axle (joint 4)",
        FIXED,
        Range::new(0.0, 1e3, "0 to 1000 kg, and at most each leg[i].link[3].mass"),
        |p, _| &mut p.wheel.mass,
    ),
    real(
        "wheel.inertia.axial",
        "kg.m2",
        "Inertia of each wheel disc about its axle (the spin axis, joint 4), part of leg[i].link[3].inertia",
        FIXED,
        Range::new(0.0, 1e3, "0 to 1000 kg.m2, and at most twice wheel.inertia.diametral"),
        |p, _| &mut p.wheel.axial,
    ),
    real(
        "wheel.inertia.diametral",
        "kg.m2",
        "Inertia of each wheel disc about a diameter through its centre, part of leg[i].link[3].inertia",
        FIXED,
        Range::new(0.0, 1e3, "0 to 1000 kg.m2"),
        |p, _| &mut p.wheel.diametral,
    ),
];

/// The ground: the law and its coefficients.
const CONTACT: &[Row] = &[
    real(
        "contact.k",
        "N/m",
        "Ground stiffness k per foot (paper: Fz = -c1 zdot - k z; hunt_crossley: k delta^n, in N/m^n)",
        TUNABLE,
        Range::new(
            0.0,
            1e12,
            "0 (no ground: warned at initialisation) up to 1e8 N/m for the paper's laws, the stiffest ground the integrators are built for (1e12 N/m^n for hunt_crossley, which needs k = k_paper^n F^(1-n) for the same sinkage)",
        ),
        |p, _| &mut p.contact.k,
    ),
    real("contact.c1", "N.s/m", "Ground damping c1 on x and z per foot", TUNABLE, DAMPING, |p, _| &mut p.contact.c1),
    real("contact.c2", "N.s/m", "Ground damping c2 on y per foot", TUNABLE, DAMPING, |p, _| &mut p.contact.c2),
    boolean(
        "contact.no_adhesion",
        "Clamp the normal force to Fz >= 0 (false: the paper's literal law, the ground may pull)",
        TUNABLE,
        |p| &mut p.contact.no_adhesion,
    ),
    real(
        "contact.ground_height",
        "m",
        "Height of the ground plane",
        FIXED,
        Range::new(-100.0, 100.0, "within 100 m of the world origin"),
        |p, _| &mut p.contact.ground_height,
    ),
    choice(
        "contact.law",
        "Ground contact law",
        LAW_CHOICES,
        |p| p.contact.law as usize,
        |p, v| p.contact.law = ContactLaw::ALL[v.min(ContactLaw::ALL.len() - 1)],
    ),
    real(
        "contact.mu",
        "1",
        "Friction coefficient of paper_coulomb and hunt_crossley: |Ft| <= mu Fz",
        TUNABLE,
        Range::new(0.0, 1e6, "0 (no friction) to 1e6 (the bound never binds)"),
        |p, _| &mut p.contact.mu,
    ),
    real(
        "contact.exponent",
        "1",
        "Hunt-Crossley exponent n of Fz = k delta^n (1 + 3/2 alpha delta_dot)",
        TUNABLE,
        Range::new(1.0, 3.0, "1 (linear) to 3"),
        |p, _| &mut p.contact.exponent,
    ),
    real(
        "contact.hc_damping",
        "s/m",
        "Hunt-Crossley damping alpha of Fz = k delta^n (1 + 3/2 alpha delta_dot)",
        TUNABLE,
        Range::new(0.0, 1e4, "0 to 1e4 s/m"),
        |p, _| &mut p.contact.hc_damping,
    ),
    choice(
        "contact.tangent_axes",
        "Axes of the tangential law (c1, c2): world = the paper's x, y; wheel = the wheel's rolling and lateral directions on the ground",
        TANGENT_AXES_CHOICES,
        |p| p.contact.tangent_axes as usize,
        |p, v| p.contact.tangent_axes = TangentAxes::ALL[v.min(TangentAxes::ALL.len() - 1)],
    ),
    real(
        "contact.rolling_resistance",
        "1",
        "Rolling-resistance coefficient C_rr: a force C_rr Fz at the wheel centre against its rolling direction",
        TUNABLE,
        Range::new(0.0, 1.0, "0 (none) to 1"),
        |p, _| &mut p.contact.rolling_resistance,
    ),
];

/// The built-in gait's timing (the swing starts follow, per swing).
const GAIT_TIMES: &[Row] = &[
    real(
        "gait.cycle_period",
        "s",
        "Period of one walking cycle",
        FIXED,
        Range::new(0.1, 1e3, "0.1 s to 1000 s"),
        |p, _| &mut p.gait.cycle_period,
    ),
    real(
        "gait.swing_duration",
        "s",
        "Duration of one swing, liftoff to landing",
        FIXED,
        Range::new(0.01, 1e3, "0.01 s to 1000 s, and at most gait.cycle_period"),
        |p, _| &mut p.gait.swing_duration,
    ),
    real(
        "gait.liftoff_speed",
        "m/s",
        "Upward speed of the swing foot at the end of its 10 ms push-off ramp (the rim leaves the ground with about this speed)",
        FIXED,
        Range::new(0.0, 0.5, "0 to 0.5 m/s"),
        |p, _| &mut p.gait.liftoff_speed,
    ),
    real(
        "gait.landing_speed",
        "m/s",
        "Downward speed of the swing foot's rim over the ground at the planned touchdown (horizontal speed zero)",
        FIXED,
        Range::new(0.0, 0.5, "0 to 0.5 m/s"),
        |p, _| &mut p.gait.landing_speed,
    ),
    real(
        "gait.load_time",
        "s",
        "Time over which a landed leg takes up its load (decelerates from gait.landing_speed to rest)",
        FIXED,
        Range::new(0.005, 0.5, "5 ms to 0.5 s"),
        |p, _| &mut p.gait.load_time,
    ),
];

/// The built-in gait's steps and stance (the leg order follows, per swing).
const GAIT_GEOMETRY: &[Row] = &[
    real(
        "gait.step_length",
        "m",
        "Forward advance of each foot per swing (+x)",
        FIXED,
        Range::new(-0.5, 0.5, "at most 0.5 m per swing"),
        |p, _| &mut p.gait.step_length,
    ),
    real(
        "gait.step_height",
        "m",
        "Apex height of the swinging foot",
        FIXED,
        Range::new(0.0, 0.5, "0 to 0.5 m"),
        |p, _| &mut p.gait.step_height,
    ),
    real(
        "gait.body_height",
        "m",
        "Height of the platform origin above the ground",
        FIXED,
        Range::new(1e-3, 1.0, "1 mm to 1 m"),
        |p, _| &mut p.gait.body_height,
    ),
    real(
        "gait.stance_radius",
        "m",
        "Distance of each foot from the platform centre in the initial stance",
        FIXED,
        Range::new(1e-3, 1.0, "1 mm to 1 m"),
        |p, _| &mut p.gait.stance_radius,
    ),
];

const GAIT_REST: &[Row] = &[
    real(
        "gait.body_shift",
        "1",
        "Body shift before a swing, as a fraction of the way from the feet's centroid to the midpoint of the two stance feet",
        FIXED,
        Range::new(0.0, 1.0, "a fraction, 0 to 1 (1 = centre of mass over the stance line)"),
        |p, _| &mut p.gait.body_shift,
    ),
    int(
        "gait.cycles",
        "Number of walking cycles; the robot stands still afterwards",
        (0, 1_000_000),
        |p, _| p.gait.cycles as i64,
        |p, _, v| p.gait.cycles = v as u32,
    ),
    choice(
        "gait.knee",
        "Knee branch of the closed-form IK",
        KNEE_CHOICES,
        |p| p.gait.knee as usize,
        |p, v| p.gait.knee = KneeBranch::ALL[v.min(KneeBranch::ALL.len() - 1)],
    ),
    choice(
        "gait.handover",
        "Whether the swing foot hands its load to the stance feet before it lifts (on: no torque jump at the liftoff; off: the paper's liftoff under load, with the jump of its Fig. 6)",
        HANDOVER_CHOICES,
        |p| p.gait.handover as usize,
        |p, v| p.gait.handover = Handover::ALL[v.min(Handover::ALL.len() - 1)],
    ),
];

/// The input stage: where the joint motion comes from.
const INPUT: &[Row] = &[
    choice(
        "input.source",
        "Source of the prescribed joint motion",
        SOURCE_CHOICES,
        |p| p.input.source as usize,
        |p, v| p.input.source = InputSource::ALL[v.min(InputSource::ALL.len() - 1)],
    ),
    real(
        "input.filter_frequency",
        "Hz",
        "Natural frequency of the critically damped 2nd-order filter on external targets",
        FIXED,
        Range::new(1e-3, 1e3, "1 mHz to 1 kHz"),
        |p, _| &mut p.input.filter_frequency,
    ),
];

/// The integrators.
const SOLVER: &[Row] = &[
    choice(
        "solver.method",
        "Integrator",
        METHOD_CHOICES,
        |p| p.solver.method as usize,
        |p, v| p.solver.method = Method::ALL[v.min(Method::ALL.len() - 1)],
    ),
    real(
        "solver.rtol",
        "1",
        "Relative tolerance of the adaptive integrators",
        FIXED,
        Range::new(1e-14, 0.1, "above the rounding of doubles and at most 10 %"),
        |p, _| &mut p.solver.rtol,
    ),
    real(
        "solver.atol",
        "1",
        "Absolute tolerance of the adaptive integrators: positions and angles (m, rad), and velocities unless solver.atol_velocity is set",
        FIXED,
        Range::new(1e-15, 0.1, "above the rounding of doubles and at most 0.1 (m, rad, m/s, rad/s)"),
        |p, _| &mut p.solver.atol,
    ),
    real(
        "solver.atol_velocity",
        "1",
        "Absolute tolerance of the platform's velocities (m/s, rad/s); 0: solver.atol. 1e-6 takes a third of the right-hand sides on the default ground (torque error 2e-4 N m) but lets the power balance drift to 3e-5 of the integral of |P|",
        FIXED,
        Range::new(0.0, 0.1, "0 (solver.atol) or above the rounding of doubles, at most 0.1 (m/s, rad/s)"),
        |p, _| &mut p.solver.atol_velocity,
    ),
    real(
        "solver.atol_force",
        "N",
        "Absolute tolerance of the platform's velocities in force units: unless solver.atol_velocity is set they are held to atol_force / c, c the larger of contact.c1 and contact.c2 (6.3e-7 m/s on the default ground); 0: solver.atol",
        FIXED,
        Range::new(0.0, 1e3, "0 (solver.atol) to 1 kN"),
        |p, _| &mut p.solver.atol_force,
    ),
    real(
        "solver.energy_tol",
        "W",
        "Rosenbrock methods (ROS34PW2, the triple): largest energy-balance defect of one step (kinetic + potential change minus the work of actuators and ground) per unit of its length; 0: not controlled",
        FIXED,
        Range::new(0.0, 1e3, "0 (off) to 1 kW"),
        |p, _| &mut p.solver.energy_tol,
    ),
    real(
        "solver.max_step",
        "s",
        "Largest internal step of the adaptive integrators",
        FIXED,
        Range::new(1e-7, 1.0, "0.1 us to 1 s"),
        |p, _| &mut p.solver.max_step,
    ),
    real(
        "solver.min_step",
        "s",
        "Smallest internal step before the adaptive integrators fail",
        FIXED,
        Range::new(1e-16, 1e-3, "1e-16 s to 1 ms, and below solver.max_step"),
        |p, _| &mut p.solver.min_step,
    ),
    real(
        "solver.switch_step",
        "s",
        "Longest step the Rosenbrock triple (also ROS34PW2's steps at grazing feet) accepts across a contact switch whatever its error estimate (0: never)",
        FIXED,
        Range::new(0.0, 1.0, "0 (never) to 1 s, and at most solver.max_step"),
        |p, _| &mut p.solver.switch_step,
    ),
    real(
        "solver.fixed_step",
        "s",
        "Step of the fixed-step RK4 integrator",
        FIXED,
        Range::new(
            FIXED_STEP_MIN,
            1e-2,
            "0.1 us (a 1 ms communication step is then 10^4 steps) to 10 ms (far beyond RK4's stability on the default ground)",
        ),
        |p, _| &mut p.solver.fixed_step,
    ),
    boolean(
        "solver.dense_output",
        "Step past output times and interpolate the outputs there (Rosenbrock with the built-in gait; false: land on every output time)",
        FIXED,
        |p| &mut p.solver.dense_output,
    ),
    boolean(
        "solver.sliding",
        "ROS34PW2: wheels resting on the ground slide on it (Filippov) instead of chattering across it; far cheaper on stiff ground",
        FIXED,
        |p| &mut p.solver.sliding,
    ),
    boolean("solver.settle", "Start from the static equilibrium on the ground", FIXED, |p| &mut p.solver.settle),
];
