//! The parameter table as the rest of the crate reads it: [`fields`] expands the table's rows
//! (`table.rs`, in the types of `rows.rs`) into one [`Field`] per scalar parameter, with its
//! name, unit, description, kind, range and access. The command line, parameter files, the
//! FMU's variables, the generated docs/variables.md and the range checks all go through it.

use super::Params;
use super::ranges::Range;
use super::rows::{Access, At, Entry, Row};
use super::table::TABLE;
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

/// One scalar parameter: structured name, unit, description, and access.
pub struct Field {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
    pub kind: FieldKind,
    /// A change between communication points makes physical sense (contact law, gravity).
    pub tunable: bool,
    /// The fixed range of a Real parameter, its table row's, checked when it is set.
    pub range: Option<Range>,
    access: Access,
    at: At,
}

impl Field {
    pub fn get(&self, p: &Params) -> Value {
        let mut copy = *p;
        match self.access {
            Access::Real { at, .. } => Value::Real(*at(&mut copy, self.at)),
            Access::Bool(at) => Value::Bool(*at(&mut copy)),
            Access::Int { get, .. } => Value::Int(get(p, self.at)),
            Access::Choice { get, .. } => Value::Int(get(p) as i64),
        }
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
        match (self.access, v) {
            (Access::Real { at, .. }, Value::Real(x)) => *at(p, self.at) = x,
            (Access::Bool(at), Value::Bool(b)) => *at(p) = b,
            (Access::Int { set, .. }, Value::Int(x)) => set(p, self.at, x),
            (Access::Choice { set, .. }, Value::Int(x)) => set(p, x as usize),
            // The kind check above matched the value to the access.
            _ => {}
        }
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

    fn new(row: &Row, at: At) -> Field {
        let (kind, range, description) = match row.access {
            Access::Real { range, .. } => (FieldKind::Real, Some(range), fill(row.description, at)),
            Access::Bool(_) => (FieldKind::Bool, None, fill(row.description, at)),
            Access::Int { min, max, .. } => (FieldKind::Int { min, max }, None, fill(row.description, at)),
            Access::Choice { names, .. } => {
                let listed = names.iter().enumerate().map(|(i, c)| format!("{i} = {c}")).collect::<Vec<_>>();
                (FieldKind::Choice(names), None, format!("{} ({})", fill(row.description, at), listed.join(", ")))
            }
        };
        Field {
            name: fill(row.name, at),
            unit: row.unit,
            description,
            kind,
            tunable: row.tunable,
            range,
            access: row.access,
            at,
        }
    }
}

const LEG_NAMES: [&str; 3] = ["rear", "left", "right"];
const LINK_NAMES: [&str; 3] = ["upper", "middle", "lower"];
const DRIVE_JOINT_NAMES: [&str; super::DRIVES] = ["upper (1)", "middle (2)", "lower (3)", "wheel (4)"];

/// A row's template with the indices of `at` written in (the placeholders: [`Row`]).
fn fill(template: &str, at: At) -> String {
    let mut s = template.to_string();
    let body = match (at.leg, at.link) {
        (Some(i), Some(j)) => [format!("leg[{}].link[{}]", i + 1, j + 1), "{link} link of the {leg} leg".to_string()],
        _ => ["platform".to_string(), "platform".to_string()],
    };
    for (mark, text) in [("{body}", &body[0]), ("{what}", &body[1])] {
        s = s.replace(mark, text);
    }
    if let Some(i) = at.leg {
        s = s.replace("{i}", &(i + 1).to_string()).replace("{leg}", LEG_NAMES[i]);
    }
    if let Some(j) = at.link {
        s = s.replace("{j}", &(j + 1).to_string()).replace("{link}", LINK_NAMES[j]);
    }
    if let Some(k) = at.swing {
        s = s.replace("{k}", &(k + 1).to_string());
    }
    if let Some(d) = at.drive {
        s = s.replace("{d}", &(d + 1).to_string()).replace("{joint}", DRIVE_JOINT_NAMES[d]);
    }
    s
}

/// Every row of `entries` in order, with where it is expanded.
fn walk(entries: &'static [Entry], at: At, f: &mut impl FnMut(&'static Row, At)) {
    for e in entries {
        match *e {
            Entry::Rows(rows) => rows.iter().for_each(|r| f(r, at)),
            Entry::EachLeg(inner) => (0..3).for_each(|i| walk(inner, At { leg: Some(i), ..at }, f)),
            Entry::EachLink(inner) => (0..3).for_each(|j| walk(inner, At { link: Some(j), ..at }, f)),
            Entry::EachSwing(inner) => (0..3).for_each(|k| walk(inner, At { swing: Some(k), ..at }, f)),
            Entry::EachDrive(inner) => (0..super::DRIVES).for_each(|d| walk(inner, At { drive: Some(d), ..at }, f)),
        }
    }
}

/// The one list of all scalar parameters, in a stable order (the FMU's value references
/// follow it).
pub fn fields() -> Vec<Field> {
    let mut f = Vec::with_capacity(216);
    walk(TABLE, At::default(), &mut |row, at| f.push(Field::new(row, at)));
    f
}

/// Every Real parameter of `p` finite and within its row's range, in the table's order; the
/// first that is not is named. Reads the rows without expanding the fields: the names, which
/// only a refusal needs, were most of the cost of a model build's validation (4 a run).
pub(super) fn check_ranges(p: &Params) -> Result<()> {
    let mut copy = *p;
    let mut first = Ok(());
    walk(TABLE, At::default(), &mut |row, at| {
        if let (Ok(()), Access::Real { range, at: place }) = (&first, row.access) {
            let x = *place(&mut copy, at);
            if !x.is_finite() {
                first = Err(Error::param(fill(row.name, at), x, "must be finite"));
            } else if !range.contains(x) {
                first = range.check(&fill(row.name, at), x);
            }
        }
    });
    first
}

/// The fixed range of the Real parameter `name`, from its row of the table.
pub fn range_of(name: &str) -> Option<Range> {
    fields().into_iter().find(|f| f.name == name).and_then(|f| f.range)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_template_is_filled_and_every_name_is_unique() {
        let f = fields();
        for x in &f {
            assert!(
                !(x.name.contains(['{', '}']) || x.description.contains(['{', '}'])),
                "{}: {}",
                x.name,
                x.description
            );
        }
        let mut names: Vec<&str> = f.iter().map(|x| x.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), f.len());
    }

    /// Each Real accessor names its own place: setting one field changes it and no other.
    #[test]
    fn each_real_field_reads_and_writes_its_own_place() {
        let d = Params::default();
        let f = fields();
        let before: Vec<Value> = f.iter().map(|x| x.get(&d)).collect();
        for (k, x) in f.iter().enumerate().filter(|(_, x)| x.kind == FieldKind::Real) {
            let mut p = d;
            let v = x.range.map_or(0.5, |r| r.lo + 0.25 * (r.hi - r.lo));
            x.set(&mut p, Value::Real(v)).unwrap();
            for (m, y) in f.iter().enumerate() {
                let want = if m == k { Value::Real(v) } else { before[m] };
                assert_eq!(y.get(&p), want, "{} after setting {}", y.name, x.name);
            }
        }
    }
}
