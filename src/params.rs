//! Every parameter of the model, with its unit, default and the reason for the default.
//!
//! The paper's geometry and masses come from an unpublished CAD model, so the defaults are
//! representative values for a ~5 kg robot (see docs/parameters.md). Parameters are plain
//! data (serde) and immutable once a [`crate::model::Model`] is built from them; the mutable
//! simulation state lives elsewhere, as in Pinocchio's Model/Data split.
//!
//! Each scalar has a structured name (`contact.k`, `leg[2].link[3].mass`, ...). The same names
//! are used by `--set` on the command line, by parameter files and by the FMU's variables;
//! [`fields`] is the one list of them.

use crate::error::{Error, Result};
use nalgebra::{Matrix3, SymmetricEigen};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// Standard Denavit–Hartenberg row: A = Rz(theta) Tz(d) Tx(a) Rx(alpha), theta = q + theta_offset.
/// Link j's frame sits at its distal end, as in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DhRow {
    /// rad; added to the joint angle q.
    pub theta_offset: f64,
    /// m
    pub d: f64,
    /// m
    pub a: f64,
    /// rad
    pub alpha: f64,
}

/// Symmetric inertia tensor about the centre of mass, kg m^2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertia {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    pub xy: f64,
    pub xz: f64,
    pub yz: f64,
}

impl Inertia {
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(self.xx, self.xy, self.xz, self.xy, self.yy, self.yz, self.xz, self.yz, self.zz)
    }
    pub fn from_matrix(m: &Matrix3<f64>) -> Self {
        Self { xx: m[(0, 0)], yy: m[(1, 1)], zz: m[(2, 2)], xy: m[(0, 1)], xz: m[(0, 2)], yz: m[(1, 2)] }
    }
    /// The six components as the parameters' values, for messages: `(xx, yy, zz, xy, xz, yz)`.
    pub fn listed(&self) -> String {
        format!("({:?}, {:?}, {:?}, {:?}, {:?}, {:?})", self.xx, self.yy, self.zz, self.xy, self.xz, self.yz)
    }
    /// Solid cylinder along x (a link), about its centre.
    fn rod_x(m: f64, length: f64, radius: f64) -> Matrix3<f64> {
        let t = m * (3.0 * radius * radius + length * length) / 12.0;
        Matrix3::from_diagonal(&nalgebra::Vector3::new(0.5 * m * radius * radius, t, t))
    }
}

/// Mass properties of one rigid body. COM and inertia in the body's own frame (for a link:
/// its DH frame at the distal end, as eq. (2) uses p_Ci and J_Ci).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassProps {
    /// kg
    pub mass: f64,
    /// m, [x, y, z]
    pub com: [f64; 3],
    pub inertia: Inertia,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkParams {
    pub dh: DhRow,
    #[serde(flatten)]
    pub body: MassProps,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegParams {
    /// O_i0 in the platform frame, m.
    pub mount: [f64; 3],
    pub link: [LinkParams; 3],
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactParams {
    /// Ground stiffness k, N/m (paper's law: Fz = -c1 zdot - k z).
    pub k: f64,
    /// Damping c1 on x and z, N s/m.
    pub c1: f64,
    /// Damping c2 on y, N s/m.
    pub c2: f64,
    /// Clamp Fz >= 0 (no adhesion). Off reproduces the paper's literal law, which lets the
    /// ground pull a foot that lifts off fast.
    pub no_adhesion: bool,
    /// Height of the ground plane, m.
    pub ground_height: f64,
}

/// Which knee solution the closed-form leg IK takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KneeBranch {
    /// Knee above the hip-to-foot line (spider posture), q3 < 0 with the default DH table.
    Up,
    Down,
}

/// Where the prescribed joint motion comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InputSource {
    /// The paper's walking algorithm, built in.
    Gait,
    /// Body pose and foot positions from outside, through a second-order filter and the IK.
    PoseTargets,
    /// Joint angles from outside, through a second-order filter.
    JointAngles,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitParams {
    /// s
    pub cycle_period: f64,
    /// Duration of one leg's swing (liftoff to landing), s.
    pub swing_duration: f64,
    /// Time in the cycle at which the k-th swing of `leg_order` starts, s.
    pub swing_start: [f64; 3],
    /// Forward (+x) advance of every foot per swing, m.
    pub step_length: f64,
    /// Apex height of the swinging foot, m.
    pub step_height: f64,
    /// Height of the platform origin above the ground, m.
    pub body_height: f64,
    /// Horizontal distance of each foot from the platform centre in the initial stance, m.
    pub stance_radius: f64,
    /// Order of the swings (legs 1 rear, 2 left, 3 right).
    pub leg_order: [usize; 3],
    /// Fraction of the way from the feet's centroid to the midpoint of the two stance feet to
    /// which the body shifts before a swing (1 = the platform centre over the stance line).
    pub body_shift: f64,
    /// Number of walking cycles; afterwards the robot stands still.
    pub cycles: u32,
    pub knee: KneeBranch,
    /// Upward speed of the swing foot, relative to the platform, at the end of its push-off
    /// ramp (the first 10 ms of the swing): the rim leaves the ground with about this speed
    /// and crosses z = 0 once, m/s.
    #[serde(default = "default_liftoff_speed")]
    pub liftoff_speed: f64,
    /// Downward speed of the swing foot's rim point over the ground at the planned touchdown,
    /// m/s (its horizontal speed there is zero); the leg then takes up the load by
    /// decelerating to rest over `gait.load_time`.
    #[serde(default = "default_landing_speed")]
    pub landing_speed: f64,
    /// Time over which a landed leg takes up its load, s.
    #[serde(default = "default_load_time")]
    pub load_time: f64,
}

fn default_liftoff_speed() -> f64 {
    0.05
}
fn default_landing_speed() -> f64 {
    0.02
}
fn default_load_time() -> f64 {
    0.05
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputParams {
    pub source: InputSource,
    /// Natural frequency of the critically damped second-order filter on external targets, Hz.
    pub filter_frequency: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Adaptive modified Rosenbrock triple (ode23s formula) with the contact Jacobian on the
    /// 6 platform DOF (the default until ROS34PW2 took over).
    Rosenbrock,
    /// Adaptive Dormand–Prince 5(4), the accuracy reference.
    Dopri5,
    /// Classical Runge–Kutta 4 with fixed step `solver.fixed_step`.
    Rk4,
    /// Default. Adaptive ROS34PW2 (Rang & Angermann: order 3, L-stable, a W-method) with the
    /// same contact Jacobian and df/dt, located contact switches, and the triple's steps while
    /// a foot grazes a switching surface.
    Ros34pw2,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverParams {
    pub method: Method,
    /// Relative tolerance of the adaptive methods.
    pub rtol: f64,
    /// Absolute tolerance (m, rad, m/s, rad/s alike).
    pub atol: f64,
    /// Largest step of the adaptive methods, s.
    pub max_step: f64,
    /// Smallest step before the adaptive methods give up, s.
    pub min_step: f64,
    /// Longest step of the triple that is accepted across a contact switch whatever its error
    /// estimate, s (0: never); ROS34PW2 locates switches instead, but hands grazing feet to the
    /// triple, whose steps this applies to. See `integrator::Rosenbrock`.
    #[serde(default = "default_switch_step")]
    pub switch_step: f64,
    /// Step past output times and interpolate there (Rosenbrock with the built-in gait only;
    /// external inputs may change at every communication point, so those land on it).
    #[serde(default = "default_dense_output")]
    pub dense_output: bool,
    /// ROS34PW2 only: a wheel resting on the ground (within 10 nm, too slow to leave that band)
    /// slides on it with Filippov's share of the tangential law instead of chattering across
    /// z = 0 (see `contact::ContactMode::Sliding`). Off by default: far cheaper on stiff ground,
    /// but it smooths out the chatter's micro-bounces, which the raw law's solution keeps.
    #[serde(default)]
    pub sliding: bool,
    /// Step of RK4, s.
    pub fixed_step: f64,
    /// Start from the static equilibrium on the ground (platform height, roll and pitch solved).
    pub settle: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Magnitude of gravity along -z, m/s^2.
    pub gravity: f64,
    pub platform: MassProps,
    /// Legs 1 rear, 2 left, 3 right.
    pub leg: [LegParams; 3],
    /// Wheel radius, m (0 = point foot).
    pub wheel_radius: f64,
    pub contact: ContactParams,
    pub gait: GaitParams,
    pub input: InputParams,
    pub solver: SolverParams,
}

/// Mount azimuths of legs 1 rear, 2 left, 3 right (rad).
pub const MOUNT_AZIMUTH: [f64; 3] = [std::f64::consts::PI, std::f64::consts::PI / 3.0, -std::f64::consts::PI / 3.0];

impl Params {
    /// Whether two parameter sets give the same gait plan and inverse kinematics: they may
    /// differ only in the solver and the no-adhesion clamp, which the plan does not read. (The
    /// plan does read gravity and the masses, through the body shift; the ground height; and
    /// k, c1, c2, through the planned penetration and creep of the stance feet.)
    /// Conservative: a NaN anywhere makes it false.
    pub fn same_gait_plan(&self, other: &Params) -> bool {
        let plan_part = |p: &Params| {
            let mut q = *p;
            q.contact.no_adhesion = Params::default().contact.no_adhesion;
            q.solver = Params::default().solver;
            q
        };
        plan_part(self) == plan_part(other)
    }
}

impl Default for Params {
    fn default() -> Self {
        let mount_radius = 0.15;
        let link_radius = 0.01;
        let lengths = [0.05, 0.12, 0.15];
        let masses = [0.15, 0.25, 0.30];
        let wheel_radius = 0.03;
        let leg = |i: usize| -> LegParams {
            let az = MOUNT_AZIMUTH[i];
            let link = |j: usize| -> LinkParams {
                let (len, m) = (lengths[j], masses[j]);
                let alpha = if j == 0 { FRAC_PI_2 } else { 0.0 };
                let theta_offset = if j == 0 { az } else { 0.0 };
                // Links are rods from the proximal joint (x = -a in the distal frame) to the
                // distal frame. The lower link carries the braked wheel (0.1 kg disc at its
                // distal end, axis z3), so its COM sits nearer the foot.
                let (com, inertia) = if j < 2 {
                    ([-0.5 * len, 0.0, 0.0], Inertia::rod_x(m, len, link_radius))
                } else {
                    let (m_rod, m_wheel) = (m - 0.1, 0.1);
                    let c_rod = -0.5 * len;
                    let c = (m_rod * c_rod) / m; // wheel at x = 0
                    let mut i_rod = Inertia::rod_x(m_rod, len, link_radius);
                    i_rod[(1, 1)] += m_rod * (c_rod - c).powi(2);
                    i_rod[(2, 2)] += m_rod * (c_rod - c).powi(2);
                    let r2 = wheel_radius * wheel_radius;
                    let mut i_wheel = Matrix3::from_diagonal(&nalgebra::Vector3::new(
                        0.25 * m_wheel * r2,
                        0.25 * m_wheel * r2,
                        0.5 * m_wheel * r2,
                    ));
                    i_wheel[(1, 1)] += m_wheel * c * c;
                    i_wheel[(2, 2)] += m_wheel * c * c;
                    ([c, 0.0, 0.0], i_rod + i_wheel)
                };
                LinkParams {
                    dh: DhRow { theta_offset, d: 0.0, a: len, alpha },
                    body: MassProps { mass: m, com, inertia: Inertia::from_matrix(&inertia) },
                }
            };
            LegParams {
                mount: [mount_radius * crate::math::cos(az), mount_radius * crate::math::sin(az), 0.0],
                link: [link(0), link(1), link(2)],
            }
        };
        // Equilateral triangular plate with its vertices at the mounts: side s = r sqrt(3),
        // Izz = m s^2 / 12, Ixx = Iyy = m s^2 / 24 (+ thickness 20 mm).
        let (m_pl, s, t) = (3.0, mount_radius * 3f64.sqrt(), 0.02);
        let platform = MassProps {
            mass: m_pl,
            com: [0.0; 3],
            inertia: Inertia {
                xx: m_pl * s * s / 24.0 + m_pl * t * t / 12.0,
                yy: m_pl * s * s / 24.0 + m_pl * t * t / 12.0,
                zz: m_pl * s * s / 12.0,
                xy: 0.0,
                xz: 0.0,
                yz: 0.0,
            },
        };
        Params {
            gravity: 9.81,
            platform,
            leg: [leg(0), leg(1), leg(2)],
            wheel_radius,
            contact: ContactParams { k: 1e5, c1: 800.0, c2: 800.0, no_adhesion: true, ground_height: 0.0 },
            gait: GaitParams {
                cycle_period: 4.6,
                swing_duration: 0.19,
                swing_start: [0.85, 2.204, 4.403],
                step_length: 0.06,
                step_height: 0.03,
                body_height: 0.10,
                stance_radius: 0.22,
                leg_order: [2, 3, 1],
                body_shift: 0.9,
                cycles: 1,
                knee: KneeBranch::Up,
                liftoff_speed: default_liftoff_speed(),
                landing_speed: default_landing_speed(),
                load_time: default_load_time(),
            },
            input: InputParams { source: InputSource::Gait, filter_frequency: 10.0 },
            solver: SolverParams {
                method: Method::Ros34pw2,
                rtol: 1e-6,
                atol: 1e-8,
                max_step: 5e-3,
                min_step: 1e-13,
                switch_step: default_switch_step(),
                dense_output: default_dense_output(),
                sliding: false,
                fixed_step: 1e-4,
                settle: true,
            },
        }
    }
}

/// The value of one scalar parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Int(i64),
    Bool(bool),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v:?}"),
            Value::Int(v) => write!(f, "{v}"),
            Value::Bool(v) => write!(f, "{v}"),
        }
    }
}

/// What kind of value a field holds; `Choice` fields are integers with named values
/// (index into `choices`, 0-based), which is how the FMU exposes them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FieldKind {
    Real,
    Int { min: i64, max: i64 },
    Bool,
    Choice(&'static [&'static str]),
}

type Getter = Box<dyn Fn(&Params) -> Value + Send + Sync>;
type Setter = Box<dyn Fn(&mut Params, Value) + Send + Sync>;

/// One scalar parameter: structured name, unit, description, and access.
pub struct Field {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
    pub kind: FieldKind,
    /// A change between communication points makes physical sense (contact law, gravity).
    pub tunable: bool,
    /// The fixed range of a Real parameter ([`range_of`]), checked when it is set.
    pub range: Option<Range>,
    get: Getter,
    set: Setter,
}

impl Field {
    pub fn get(&self, p: &Params) -> Value {
        (self.get)(p)
    }
    /// Stores the value after checking its kind; the parameter set as a whole is checked by
    /// [`Params::validate`].
    pub fn set(&self, p: &mut Params, v: Value) -> Result<()> {
        let v = match (self.kind, v) {
            (FieldKind::Real, Value::Real(x)) if x.is_finite() => {
                self.check_range(x)?;
                Value::Real(x)
            }
            (FieldKind::Real, Value::Int(x)) => {
                self.check_range(x as f64)?;
                Value::Real(x as f64)
            }
            (FieldKind::Real, Value::Real(x)) => return Err(Error::param(&self.name, x, "must be finite")),
            (FieldKind::Int { min, max }, Value::Int(x)) if (min..=max).contains(&x) => v,
            (FieldKind::Int { min, max }, Value::Int(x)) => {
                return Err(Error::param(&self.name, x, format!("must be an integer in {min}..={max}")));
            }
            (FieldKind::Choice(c), Value::Int(x)) if x >= 0 && (x as usize) < c.len() => v,
            (FieldKind::Choice(c), Value::Int(x)) => {
                return Err(Error::param(
                    &self.name,
                    x,
                    format!("must be one of 0..{} ({})", c.len() - 1, c.join(", ")),
                ));
            }
            (FieldKind::Bool, Value::Bool(_)) => v,
            (kind, v) => {
                return Err(Error::param(&self.name, v, format!("wrong kind of value for a {kind:?} parameter")));
            }
        };
        (self.set)(p, v);
        Ok(())
    }
    /// The fixed range rule of a Real parameter, if it has one.
    pub fn check_range(&self, x: f64) -> Result<()> {
        match self.range {
            Some(r) => r.check(&self.name, x),
            None => Ok(()),
        }
    }
    /// Parses text as given on the command line (`--set contact.k=1e6`, `solver.method=dopri5`).
    pub fn parse(&self, text: &str) -> Result<Value> {
        let t = text.trim();
        let bad = |rule: &str| Error::param(&self.name, t, rule);
        match self.kind {
            FieldKind::Real => t.parse::<f64>().map(Value::Real).map_err(|_| bad("not a number")),
            FieldKind::Int { .. } => t.parse::<i64>().map(Value::Int).map_err(|_| bad("not an integer")),
            FieldKind::Bool => match t {
                "true" | "1" | "on" => Ok(Value::Bool(true)),
                "false" | "0" | "off" => Ok(Value::Bool(false)),
                _ => Err(bad("not a boolean (true/false)")),
            },
            FieldKind::Choice(c) => c
                .iter()
                .position(|n| *n == t)
                .map(|i| Value::Int(i as i64))
                .or_else(|| t.parse::<i64>().ok().map(Value::Int))
                .ok_or_else(|| bad(&format!("must be one of {}", c.join(", ")))),
        }
    }
}

pub const SOURCE_CHOICES: &[&str] = &["gait", "pose_targets", "joint_angles"];
pub const METHOD_CHOICES: &[&str] = &["rosenbrock", "dopri5", "rk4", "ros34pw2"];
pub const KNEE_CHOICES: &[&str] = &["up", "down"];

fn real(
    name: String,
    unit: &'static str,
    desc: String,
    tunable: bool,
    get: impl Fn(&Params) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut Params, f64) + Send + Sync + 'static,
) -> Field {
    Field {
        range: range_of(&name),
        name,
        unit,
        description: desc,
        kind: FieldKind::Real,
        tunable,
        get: Box::new(move |p| Value::Real(get(p))),
        set: Box::new(move |p, v| {
            if let Value::Real(x) = v {
                set(p, x)
            }
        }),
    }
}

fn choice(
    name: &str,
    desc: &str,
    choices: &'static [&'static str],
    get: impl Fn(&Params) -> usize + Send + Sync + 'static,
    set: impl Fn(&mut Params, usize) + Send + Sync + 'static,
) -> Field {
    Field {
        name: name.into(),
        unit: "",
        description: format!(
            "{desc} ({})",
            choices.iter().enumerate().map(|(i, c)| format!("{i} = {c}")).collect::<Vec<_>>().join(", ")
        ),
        kind: FieldKind::Choice(choices),
        tunable: false,
        range: None,
        get: Box::new(move |p| Value::Int(get(p) as i64)),
        set: Box::new(move |p, v| {
            if let Value::Int(x) = v {
                set(p, x as usize)
            }
        }),
    }
}

fn boolean(
    name: &str,
    desc: &str,
    tunable: bool,
    get: impl Fn(&Params) -> bool + Send + Sync + 'static,
    set: impl Fn(&mut Params, bool) + Send + Sync + 'static,
) -> Field {
    Field {
        name: name.into(),
        unit: "",
        description: desc.into(),
        kind: FieldKind::Bool,
        tunable,
        range: None,
        get: Box::new(move |p| Value::Bool(get(p))),
        set: Box::new(move |p, v| {
            if let Value::Bool(x) = v {
                set(p, x)
            }
        }),
    }
}

fn int(
    name: &str,
    desc: &str,
    min: i64,
    max: i64,
    get: impl Fn(&Params) -> i64 + Send + Sync + 'static,
    set: impl Fn(&mut Params, i64) + Send + Sync + 'static,
) -> Field {
    Field {
        name: name.into(),
        unit: "",
        description: desc.into(),
        kind: FieldKind::Int { min, max },
        tunable: false,
        range: None,
        get: Box::new(move |p| Value::Int(get(p))),
        set: Box::new(move |p, v| {
            if let Value::Int(x) = v {
                set(p, x)
            }
        }),
    }
}

/// Pushes the mass, COM and inertia fields of one body found by `body`.
fn mass_fields(
    out: &mut Vec<Field>,
    prefix: &str,
    what: &str,
    body: fn(&mut Params, usize, usize) -> &mut MassProps,
    i: usize,
    j: usize,
) {
    let read = move |p: &Params| -> MassProps { *body(&mut p.clone(), i, j) };
    out.push(real(
        format!("{prefix}.mass"),
        "kg",
        format!("Mass of the {what}"),
        false,
        move |p| read(p).mass,
        move |p, v| body(p, i, j).mass = v,
    ));
    for (k, axis) in ["x", "y", "z"].into_iter().enumerate() {
        out.push(real(
            format!("{prefix}.com.{axis}"),
            "m",
            format!("Centre of mass of the {what}, {axis} in its own frame"),
            false,
            move |p| read(p).com[k],
            move |p, v| body(p, i, j).com[k] = v,
        ));
    }
    type Acc = fn(&mut Inertia) -> &mut f64;
    let comps: [(&str, Acc); 6] = [
        ("xx", |m| &mut m.xx),
        ("yy", |m| &mut m.yy),
        ("zz", |m| &mut m.zz),
        ("xy", |m| &mut m.xy),
        ("xz", |m| &mut m.xz),
        ("yz", |m| &mut m.yz),
    ];
    for (c, acc) in comps {
        out.push(real(
            format!("{prefix}.inertia.{c}"),
            "kg.m2",
            format!("Inertia tensor of the {what} about its centre of mass, {c} in its own frame"),
            false,
            move |p| *acc(&mut read(p).inertia),
            move |p, v| *acc(&mut body(p, i, j).inertia) = v,
        ));
    }
}

/// A closed interval a Real parameter must lie in, with the reason in words.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    pub why: &'static str,
}

impl Range {
    pub fn contains(&self, x: f64) -> bool {
        x >= self.lo && x <= self.hi
    }
    fn check(&self, name: &str, x: f64) -> Result<()> {
        if self.contains(x) { Ok(()) } else { Err(Error::param(name, x, format!("must be in {self} ({})", self.why))) }
    }
}

/// `[lo, hi]`, each bound in the shorter of its plain and exponent forms (0, 0.1, 1e8).
impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let short = |x: f64| {
            let (plain, exp) = (format!("{x}"), format!("{x:e}"));
            if exp.len() < plain.len() { exp } else { plain }
        };
        write!(f, "[{}, {}]", short(self.lo), short(self.hi))
    }
}

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// The fixed ranges of the Real parameters, in one place: they go into the modelDescription as
/// `min`/`max` and are checked when a value is set. A pattern is matched against the name with
/// its indices removed (`leg[2].link[3].mass` -> `leg.link.mass`), as the whole name or as its
/// last dot-separated parts. Rules that relate two parameters (a link's centre of mass near the
/// link, the wheel smaller than the lower link) are in [`Params::validate`]. The ranges are wide
/// (a robot of grams to a tonne) and exclude only values no robot of this kind has.
const RANGES: &[(&str, f64, f64, &str)] = &[
    ("gravity", 0.0, 100.0, "0 (no gravity) to ten times the Earth's"),
    ("mass", 1e-3, 1e3, "a body of 1 g to 1 t"),
    ("com.x", -1.0, 1.0, "within 1 m of the body's frame"),
    ("com.y", -1.0, 1.0, "within 1 m of the body's frame"),
    ("com.z", -1.0, 1.0, "within 1 m of the body's frame"),
    ("inertia.xx", 0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m"),
    ("inertia.yy", 0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m"),
    ("inertia.zz", 0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m"),
    ("inertia.xy", -1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m"),
    ("inertia.xz", -1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m"),
    ("inertia.yz", -1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m"),
    ("mount.x", -1.0, 1.0, "a mount within 1 m of the platform origin"),
    ("mount.y", -1.0, 1.0, "a mount within 1 m of the platform origin"),
    ("mount.z", -1.0, 1.0, "a mount within 1 m of the platform origin"),
    ("dh.theta_offset", -TWO_PI, TWO_PI, "an angle of at most one turn"),
    ("dh.d", -1.0, 1.0, "a link offset of at most 1 m"),
    ("dh.a", 0.0, 1.0, "a link length of at most 1 m"),
    ("dh.alpha", -TWO_PI, TWO_PI, "an angle of at most one turn"),
    ("wheel.radius", 0.0, 0.5, "0 (point foot) to 0.5 m, and below the lower links' length"),
    (
        "contact.k",
        0.0,
        1e8,
        "0 (no ground: warned at initialisation) up to 1e8 N/m, the stiffest ground the integrators are built for",
    ),
    ("contact.c1", 0.0, 1e5, "0 to 1e5 N.s/m, several times the critical damping of the stiffest ground"),
    ("contact.c2", 0.0, 1e5, "0 to 1e5 N.s/m, several times the critical damping of the stiffest ground"),
    ("contact.ground_height", -100.0, 100.0, "within 100 m of the world origin"),
    ("gait.cycle_period", 0.1, 1e3, "0.1 s to 1000 s"),
    ("gait.swing_duration", 0.01, 1e3, "0.01 s to 1000 s, and at most gait.cycle_period"),
    ("gait.swing_start", 0.0, 1e3, "a time in the cycle, 0 to 1000 s"),
    ("gait.step_length", -0.5, 0.5, "at most 0.5 m per swing"),
    ("gait.step_height", 0.0, 0.5, "0 to 0.5 m"),
    ("gait.body_height", 1e-3, 1.0, "1 mm to 1 m"),
    ("gait.stance_radius", 1e-3, 1.0, "1 mm to 1 m"),
    ("gait.body_shift", 0.0, 1.0, "a fraction, 0 to 1 (1 = centre of mass over the stance line)"),
    ("gait.liftoff_speed", 0.0, 0.5, "0 to 0.5 m/s"),
    ("gait.landing_speed", 0.0, 0.5, "0 to 0.5 m/s"),
    ("gait.load_time", 0.005, 0.5, "5 ms to 0.5 s"),
    ("input.filter_frequency", 1e-3, 1e3, "1 mHz to 1 kHz"),
    ("solver.rtol", 1e-14, 0.1, "above the rounding of doubles and at most 10 %"),
    ("solver.atol", 1e-15, 0.1, "above the rounding of doubles and at most 0.1 (m, rad, m/s, rad/s)"),
    ("solver.max_step", 1e-7, 1.0, "0.1 us to 1 s"),
    ("solver.min_step", 1e-16, 1e-3, "1e-16 s to 1 ms, and below solver.max_step"),
    ("solver.switch_step", 0.0, 1.0, "0 (never) to 1 s, and at most solver.max_step"),
    (
        "solver.fixed_step",
        FIXED_STEP_MIN,
        1e-2,
        "0.1 us (a 1 ms communication step is then 10^4 steps) to 10 ms (far beyond RK4's stability on the default ground)",
    ),
];

/// The fixed range of the Real parameter `name` ([`RANGES`]).
pub fn range_of(name: &str) -> Option<Range> {
    let mut plain = String::with_capacity(name.len());
    let mut depth = 0;
    for c in name.chars() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            c if depth == 0 => plain.push(c),
            _ => {}
        }
    }
    RANGES
        .iter()
        .find(|(pat, ..)| plain == *pat || plain.strip_suffix(pat).is_some_and(|head| head.ends_with('.')))
        .map(|&(_, lo, hi, why)| Range { lo, hi, why })
}

/// Smallest step of RK4, s: below it a 1 ms communication step would be over 10^4 steps.
pub const FIXED_STEP_MIN: f64 = 1e-7;

/// Largest distance of a link's centre of mass from the link (the segment from its proximal
/// joint to its distal frame), m: a rod, a motor or a wheel hangs on the link, not beside it.
pub const COM_DISTANCE_MAX: f64 = 0.1;

const LEG_NAMES: [&str; 3] = ["rear", "left", "right"];
const LINK_NAMES: [&str; 3] = ["upper", "middle", "lower"];

/// The one list of all scalar parameters, in a stable order (the FMU's value references
/// follow it).
pub fn fields() -> Vec<Field> {
    let mut f = Vec::with_capacity(160);
    f.push(real(
        "gravity".into(),
        "m/s2",
        "Gravitational acceleration along -z".into(),
        true,
        |p| p.gravity,
        |p, v| p.gravity = v,
    ));
    mass_fields(&mut f, "platform", "platform", |p, _, _| &mut p.platform, 0, 0);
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
            mass_fields(&mut f, &prefix, &what, |p, i, j| &mut p.leg[i].link[j].body, i, j);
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
    f.push(real(
        "contact.k".into(),
        "N/m",
        "Ground stiffness k per foot (Fz = -c1 zdot - k z)".into(),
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
        |p, v| p.gait.knee = if v == 0 { KneeBranch::Up } else { KneeBranch::Down },
    ));
    f.push(choice(
        "input.source",
        "Source of the prescribed joint motion",
        SOURCE_CHOICES,
        |p| p.input.source as usize,
        |p, v| p.input.source = [InputSource::Gait, InputSource::PoseTargets, InputSource::JointAngles][v.min(2)],
    ));
    f.push(real(
        "input.filter_frequency".into(),
        "Hz",
        "Natural frequency of the critically damped 2nd-order filter on external targets".into(),
        false,
        |p| p.input.filter_frequency,
        |p, v| p.input.filter_frequency = v,
    ));
    f.push(choice(
        "solver.method",
        "Integrator",
        METHOD_CHOICES,
        |p| p.solver.method as usize,
        |p, v| p.solver.method = [Method::Rosenbrock, Method::Dopri5, Method::Rk4, Method::Ros34pw2][v.min(3)],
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
        "Absolute tolerance of the adaptive integrators (m, rad, m/s, rad/s)",
        |s| s.atol,
        |s, v| s.atol = v,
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
    f
}

fn default_dense_output() -> bool {
    true
}

fn default_switch_step() -> f64 {
    0.0
}

fn check_positive(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 { Ok(()) } else { Err(Error::param(name, v, "must be positive")) }
}

fn check_nonneg(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 { Ok(()) } else { Err(Error::param(name, v, "must not be negative")) }
}

/// Distance of a link's centre of mass (in its distal DH frame) from the link: the segment
/// from the distal frame's origin to the proximal joint, at Rx(-alpha) (-a, 0, -d).
fn com_distance_from_link(dh: &DhRow, com: &[f64; 3]) -> f64 {
    let (s, c) = crate::math::sin_cos(dh.alpha);
    let p = nalgebra::Vector3::new(-dh.a, -dh.d * s, -dh.d * c);
    let x = nalgebra::Vector3::from(*com);
    let len2 = p.norm_squared();
    let u = if len2 > 0.0 { (x.dot(&p) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (x - p * u).norm()
}

fn check_body(prefix: &str, b: &MassProps) -> Result<()> {
    check_positive(&format!("{prefix}.mass"), b.mass)?;
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        if !b.com[k].is_finite() {
            return Err(Error::param(format!("{prefix}.com.{axis}"), b.com[k], "must be finite"));
        }
    }
    let m = b.inertia.matrix();
    if m.iter().any(|v| !v.is_finite()) {
        return Err(Error::param(
            format!("{prefix}.inertia.{{xx,yy,zz,xy,xz,yz}}"),
            b.inertia.listed(),
            "must be finite",
        ));
    }
    let eig = SymmetricEigen::new(m).eigenvalues;
    let (mut e0, mut e1, mut e2) = (eig[0], eig[1], eig[2]);
    if e0 > e1 {
        std::mem::swap(&mut e0, &mut e1)
    }
    if e1 > e2 {
        std::mem::swap(&mut e1, &mut e2)
    }
    if e0 > e1 {
        std::mem::swap(&mut e0, &mut e1)
    }
    if e0 <= 0.0 {
        return Err(Error::param(
            format!("{prefix}.inertia.{{xx,yy,zz,xy,xz,yz}}"),
            b.inertia.listed(),
            format!("must be positive definite (smallest principal moment {e0:e})"),
        ));
    }
    if e0 + e1 < e2 * (1.0 - 1e-9) {
        return Err(Error::param(
            format!("{prefix}.inertia.{{xx,yy,zz,xy,xz,yz}}"),
            b.inertia.listed(),
            format!("principal moments {e0:e}, {e1:e}, {e2:e} break the triangle inequality I1 + I2 >= I3"),
        ));
    }
    Ok(())
}

impl Params {
    /// What is legal but probably not meant, for the host's log at initialisation.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        if self.contact.k == 0.0 {
            w.push("parameter `contact.k` = 0: there is no ground force, the robot falls freely".to_string());
        } else if self.contact.k < 1e3 {
            w.push(format!("parameter `contact.k` = {:?}: below 1e3 N/m the feet sink by centimetres", self.contact.k));
        }
        w
    }

    /// Checks every rule the model relies on. The message names the parameter, the value and
    /// the rule. Reachability of the whole gait is checked when the gait is built.
    pub fn validate(&self) -> Result<()> {
        // The fixed ranges first (a parameter file or an FMU state does not pass Field::set's
        // check), then the rules between parameters.
        for f in fields() {
            if let (Some(r), Value::Real(x)) = (f.range, f.get(self)) {
                if !x.is_finite() {
                    return Err(Error::param(&f.name, x, "must be finite"));
                }
                r.check(&f.name, x)?;
            }
        }
        check_positive("gravity", self.gravity).or_else(|e| if self.gravity == 0.0 { Ok(()) } else { Err(e) })?;
        check_body("platform", &self.platform)?;
        for (i, leg) in self.leg.iter().enumerate() {
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                if !leg.mount[k].is_finite() {
                    return Err(Error::param(format!("leg[{}].mount.{axis}", i + 1), leg.mount[k], "must be finite"));
                }
            }
            for (j, link) in leg.link.iter().enumerate() {
                let p = format!("leg[{}].link[{}]", i + 1, j + 1);
                for (n, v) in [("theta_offset", link.dh.theta_offset), ("d", link.dh.d), ("alpha", link.dh.alpha)] {
                    if !v.is_finite() {
                        return Err(Error::param(format!("{p}.dh.{n}"), v, "must be finite"));
                    }
                }
                if j > 0 {
                    check_positive(&format!("{p}.dh.a"), link.dh.a)?;
                } else {
                    check_nonneg(&format!("{p}.dh.a"), link.dh.a)?;
                }
                // The closed-form IK needs the paper's structure: joint 1 about the platform
                // vertical, joints 2 and 3 parallel and horizontal.
                let want = if j == 0 { FRAC_PI_2 } else { 0.0 };
                if (link.dh.alpha - want).abs() > 1e-12 {
                    return Err(Error::param(
                        format!("{p}.dh.alpha"),
                        link.dh.alpha,
                        format!("the closed-form leg IK needs alpha = {want} rad for this link"),
                    ));
                }
                check_body(&p, &link.body)?;
                let dist = com_distance_from_link(&link.dh, &link.body.com);
                if dist > COM_DISTANCE_MAX {
                    return Err(Error::param(
                        format!("{p}.com"),
                        format!("{:?}", link.body.com),
                        format!(
                            "is {dist:.3} m from the link (the segment from its proximal joint to its distal frame); at most {COM_DISTANCE_MAX} m"
                        ),
                    ));
                }
            }
            let a3 = leg.link[2].dh.a;
            if self.wheel_radius >= a3 {
                return Err(Error::param(
                    "wheel.radius",
                    self.wheel_radius,
                    format!("must be below the lower link's length leg[{}].link[3].dh.a = {a3} m", i + 1),
                ));
            }
        }
        check_nonneg("wheel.radius", self.wheel_radius)?;
        check_nonneg("contact.k", self.contact.k)?;
        check_nonneg("contact.c1", self.contact.c1)?;
        check_nonneg("contact.c2", self.contact.c2)?;
        if !self.contact.ground_height.is_finite() {
            return Err(Error::param("contact.ground_height", self.contact.ground_height, "must be finite"));
        }
        let g = &self.gait;
        check_positive("gait.cycle_period", g.cycle_period)?;
        check_positive("gait.swing_duration", g.swing_duration)?;
        if g.swing_duration > g.cycle_period {
            return Err(Error::param(
                "gait.swing_duration",
                g.swing_duration,
                format!("a swing cannot be longer than the cycle (gait.cycle_period = {})", g.cycle_period),
            ));
        }
        let mut prev_end = 0.0;
        for k in 0..3 {
            let s = g.swing_start[k];
            let name = format!("gait.swing_start[{}]", k + 1);
            if !s.is_finite() || s < prev_end {
                return Err(Error::param(
                    name,
                    s,
                    format!("swings must not overlap and must start in order (previous swing ends at {prev_end} s)"),
                ));
            }
            prev_end = s + g.swing_duration;
            if prev_end > g.cycle_period * (1.0 + 1e-12) {
                return Err(Error::param(
                    name,
                    s,
                    format!(
                        "swing ends at {prev_end} s, after the end of the cycle (gait.cycle_period = {})",
                        g.cycle_period
                    ),
                ));
            }
        }
        let mut seen = [false; 3];
        for (k, &l) in g.leg_order.iter().enumerate() {
            if !(1..=3).contains(&l) || seen[l - 1] {
                return Err(Error::param(format!("gait.leg_order[{}]", k + 1), l, "must be a permutation of 1, 2, 3"));
            }
            seen[l - 1] = true;
        }
        check_nonneg("gait.step_length", g.step_length.abs())?;
        check_nonneg("gait.step_height", g.step_height)?;
        check_positive("gait.body_height", g.body_height)?;
        if !(g.liftoff_speed >= 0.0 && g.liftoff_speed <= 0.5) {
            return Err(Error::param("gait.liftoff_speed", g.liftoff_speed, "must be in 0..=0.5 m/s"));
        }
        if !(g.landing_speed >= 0.0 && g.landing_speed <= 0.5) {
            return Err(Error::param("gait.landing_speed", g.landing_speed, "must be in 0..=0.5 m/s"));
        }
        if !(g.load_time >= 0.005 && g.load_time <= 0.5) {
            return Err(Error::param("gait.load_time", g.load_time, "must be in 0.005..=0.5 s"));
        }
        check_positive("gait.stance_radius", g.stance_radius)?;
        if !g.body_shift.is_finite() || !(0.0..=1.0).contains(&g.body_shift) {
            return Err(Error::param(
                "gait.body_shift",
                g.body_shift,
                "must be in 0..=1 (1 = centre of mass over the stance line)",
            ));
        }
        check_positive("input.filter_frequency", self.input.filter_frequency)?;
        let s = &self.solver;
        check_positive("solver.rtol", s.rtol)?;
        check_positive("solver.atol", s.atol)?;
        check_positive("solver.max_step", s.max_step)?;
        check_positive("solver.min_step", s.min_step)?;
        check_positive("solver.fixed_step", s.fixed_step)?;
        if s.fixed_step < FIXED_STEP_MIN {
            return Err(Error::param(
                "solver.fixed_step",
                s.fixed_step,
                format!("must be at least {FIXED_STEP_MIN:e} s"),
            ));
        }
        check_nonneg("solver.switch_step", s.switch_step)?;
        if s.switch_step > s.max_step {
            return Err(Error::param(
                "solver.switch_step",
                s.switch_step,
                format!("must not exceed solver.max_step = {}", s.max_step),
            ));
        }
        if s.min_step >= s.max_step {
            return Err(Error::param(
                "solver.min_step",
                s.min_step,
                format!("must be below solver.max_step = {}", s.max_step),
            ));
        }
        Ok(())
    }

    /// Sets one parameter by its structured name from text (`--set NAME=VALUE`).
    pub fn set_by_name(&mut self, name: &str, text: &str) -> Result<()> {
        let fields = fields();
        let f = fields.iter().find(|f| f.name == name).ok_or_else(|| Error::UnknownParameter(name.into()))?;
        let v = f.parse(text)?;
        f.set(self, v)
    }

    pub fn get_by_name(&self, name: &str) -> Result<Value> {
        fields()
            .iter()
            .find(|f| f.name == name)
            .map(|f| f.get(self))
            .ok_or_else(|| Error::UnknownParameter(name.into()))
    }

    /// Reads TOML (`.toml`) or JSON (anything else) and validates.
    pub fn load(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::ParamFile(format!("{}: {e}", path.display())))?;
        let p: Params = if path.extension().is_some_and(|e| e == "json") {
            serde_json::from_str(&text).map_err(|e| Error::ParamFile(format!("{}: {e}", path.display())))?
        } else {
            toml::from_str(&text).map_err(|e| Error::ParamFile(format!("{}: {e}", path.display())))?
        };
        p.validate()?;
        Ok(p)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("parameters always serialise")
    }

    pub fn total_mass(&self) -> f64 {
        self.platform.mass + self.leg.iter().flat_map(|l| l.link.iter()).map(|l| l.body.mass).sum::<f64>()
    }
}

impl SolverParams {
    /// Whether resting wheels slide (Filippov) rather than chatter: `sliding` with ROS34PW2.
    pub fn slides(&self) -> bool {
        self.sliding && self.method == Method::Ros34pw2
    }
}

#[cfg(test)]
mod range_tests {
    use super::*;

    #[test]
    fn every_real_parameter_has_a_range_that_holds_its_default() {
        let d = Params::default();
        for f in fields() {
            if let Value::Real(x) = f.get(&d) {
                let r = f.range.unwrap_or_else(|| panic!("{} has no range in RANGES", f.name));
                assert!(r.contains(x), "{} = {x} outside [{}, {}]", f.name, r.lo, r.hi);
            } else {
                assert!(f.range.is_none(), "{}", f.name);
            }
        }
        assert!(d.validate().is_ok());
    }

    #[test]
    fn range_patterns_match_whole_name_parts_only() {
        assert_eq!(range_of("leg[2].link[3].mass").map(|r| r.lo), Some(1e-3));
        assert_eq!(range_of("gait.swing_start[2]").map(|r| r.hi), Some(1e3));
        assert!(range_of("leg[1].link[1].dh.a").is_some());
        assert!(range_of("nomass").is_none());
        assert!(range_of("solver.atol").is_some_and(|r| r.hi == 0.1));
    }

    fn refusal(p: &Params) -> String {
        match p.validate() {
            Err(Error::InvalidParameter { name, .. }) => name,
            other => panic!("expected a refusal naming a parameter, got {other:?}"),
        }
    }

    #[test]
    fn absurd_values_are_refused_naming_the_parameter() {
        let mut p = Params::default();
        for (name, v) in [
            ("platform.mass", 1e-30),
            ("leg[2].link[1].mass", 1e30),
            ("contact.k", 1e12),
            ("platform.com.z", 1e30),
            ("leg[1].link[1].dh.theta_offset", 1e30),
            ("solver.rtol", 1.0),
            ("solver.max_step", 1e30),
            ("input.filter_frequency", 1e30),
            ("solver.fixed_step", 1e-9),
        ] {
            let f = fields().into_iter().find(|f| f.name == name).unwrap();
            let e = f.set(&mut p, Value::Real(v)).unwrap_err();
            assert!(matches!(&e, Error::InvalidParameter { name: n, .. } if n == name), "{e}");
        }
        // Rules between parameters: at validation.
        let q = Params { wheel_radius: 0.2, ..Params::default() };
        assert_eq!(refusal(&q), "wheel.radius");
        let mut q = Params::default();
        q.leg[1].link[0].body.com = [0.0, 0.5, 0.0];
        assert_eq!(refusal(&q), "leg[2].link[1].com");
        // The distance rule by an independent value: 0.05 m beyond the middle link's proximal
        // end (x = -a) is 0.05 m off, accepted; 0.15 m beyond is refused.
        let mut q = Params::default();
        let a = q.leg[0].link[1].dh.a;
        q.leg[0].link[1].body.com = [-a - 0.05, 0.0, 0.0];
        assert!(q.validate().is_ok());
        q.leg[0].link[1].body.com = [-a - 0.15, 0.0, 0.0];
        assert_eq!(refusal(&q), "leg[1].link[2].com");
    }
}
