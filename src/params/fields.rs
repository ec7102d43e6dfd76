//! The one table of scalar parameters: each one's structured name, unit, description, kind and
//! access, and the lookups by name. The command line, parameter files and the FMU's variables all
//! go through it. Separate from the types because it is long (one entry per scalar) and is the
//! part that changes whenever a parameter is added.

use super::ranges::{Range, range_of};
use super::{ContactLaw, LAW_CHOICES, METHOD_CHOICES, SOURCE_CHOICES};
use super::{
    DhRow, GaitParams, Inertia, InputSource, KNEE_CHOICES, KneeBranch, MassProps, Method, Params, SolverParams,
};
use crate::error::{Error, Result};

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
    f
}

impl Params {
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
}
