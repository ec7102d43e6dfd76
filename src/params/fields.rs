//! The parameter table's types, its entries' constructors and the lookups by name: each scalar
//! parameter's structured name, unit, description, kind and access. The command line, parameter
//! files and the FMU's variables all go through it. The entries themselves, by group, are in
//! `field_groups.rs`, the part that changes whenever a parameter is added.

use super::ranges::{Range, range_of};
use super::{Inertia, MassProps, Params};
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

pub(super) fn real(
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

pub(super) fn choice(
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

pub(super) fn boolean(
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

pub(super) fn int(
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
pub(super) fn mass_fields(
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

pub(super) const LEG_NAMES: [&str; 3] = ["rear", "left", "right"];
pub(super) const LINK_NAMES: [&str; 3] = ["upper", "middle", "lower"];

/// The one list of all scalar parameters, in a stable order (the FMU's value references
/// follow it).
pub fn fields() -> Vec<Field> {
    let mut f = Vec::with_capacity(160);
    super::field_groups::robot(&mut f);
    super::field_groups::contact(&mut f);
    super::field_groups::gait(&mut f);
    super::field_groups::input(&mut f);
    super::field_groups::solver(&mut f);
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
