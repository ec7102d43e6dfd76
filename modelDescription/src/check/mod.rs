//! Structural rules of FMI 2.0 (sections 2.2.1–2.2.8) that the XSD cannot
//! express, in the spirit of fmpy's validator.
//!
//! Every rule appends a message instead of returning early, so one run tells
//! an FMU author everything that is wrong. Messages start with the thing they
//! are about (`variable "x"`, `unit "rad"`, `ModelStructure/Outputs: ...`).
//!
//! This file has the rules of section 2.2.7 and before (header, units, each variable, unique
//! names and value references); `model_structure.rs` has section 2.2.8's.

use std::cmp::Ordering;
use std::collections::{HashMap, HashSet};

use crate::{Causality, Initial, ModelDescription, ScalarVariable, Variability, VariableType};

mod model_structure;

use model_structure::model_structure;

pub(crate) fn problems(md: &ModelDescription) -> Vec<String> {
    let mut p = Vec::new();
    header(md, &mut p);
    units(md, &mut p);
    for v in &md.model_variables {
        variable(md, v, &mut p);
    }
    uniqueness(md, &mut p);
    model_structure(md, &mut p);
    p
}

// ---------------------------------------------------------------------------
// defaults of section 2.2.7

fn causality(v: &ScalarVariable) -> Causality {
    v.causality.unwrap_or(Causality::Local)
}

/// The XSD default applies to every base type, so an `Integer` without a
/// `variability` attribute *is* continuous and therefore invalid; writing
/// `discrete` explicitly keeps strict importers happy.
fn variability(v: &ScalarVariable) -> Variability {
    v.variability.unwrap_or(Variability::Continuous)
}

/// Which `initial` values a legal (causality, variability) pair admits; the
/// first named alternative is the default.
#[derive(Clone, Copy, PartialEq, Eq)]
enum InitialRule {
    /// Constants and parameters: the value is the start value.
    ExactOnly,
    /// Calculated parameters and fixed/tunable locals: computed by the FMU.
    CalculatedOrApprox,
    /// Discrete/continuous outputs and locals.
    CalculatedOrExactOrApprox,
    /// Inputs and the independent variable: no `initial` attribute at all.
    Forbidden,
}

/// The causality/variability table of section 2.2.7; `Err` carries the
/// standard's reason why the combination makes no sense.
fn initial_rule(c: Causality, v: Variability) -> Result<InitialRule, &'static str> {
    use Causality as C;
    use Variability as V;
    match (v, c) {
        (V::Constant, C::Output | C::Local) => Ok(InitialRule::ExactOnly),
        (V::Constant, C::Parameter | C::CalculatedParameter | C::Input) => {
            Err("parameters and inputs are set from outside, whereas a constant always has its value")
        }
        (V::Fixed | V::Tunable, C::Parameter) => Ok(InitialRule::ExactOnly),
        (V::Fixed | V::Tunable, C::CalculatedParameter | C::Local) => Ok(InitialRule::CalculatedOrApprox),
        (V::Fixed | V::Tunable, C::Input) => {
            Err("an input changes whenever the environment sets it, so it cannot be fixed or tunable")
        }
        (V::Fixed | V::Tunable, C::Output) => {
            Err("an output must be usable during simulation; a fixed or tunable result is a calculatedParameter")
        }
        (V::Discrete | V::Continuous, C::Parameter | C::CalculatedParameter) => {
            Err("parameters are constant between changes from outside, so they must be fixed or tunable")
        }
        (V::Discrete | V::Continuous, C::Input) => Ok(InitialRule::Forbidden),
        (V::Discrete | V::Continuous, C::Output | C::Local) => Ok(InitialRule::CalculatedOrExactOrApprox),
        (V::Continuous, C::Independent) => Ok(InitialRule::Forbidden),
        (_, C::Independent) => Err("the independent variable (time) must be continuous"),
    }
}

/// `initial` after applying the default; `None` for inputs, the independent
/// variable and illegal combinations.
fn effective_initial(v: &ScalarVariable) -> Option<Initial> {
    match initial_rule(causality(v), variability(v)) {
        Ok(InitialRule::Forbidden) | Err(_) => None,
        Ok(InitialRule::ExactOnly) => Some(v.initial.unwrap_or(Initial::Exact)),
        Ok(_) => Some(v.initial.unwrap_or(Initial::Calculated)),
    }
}

fn name_of(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

// ---------------------------------------------------------------------------
// header, capabilities, units, categories, default experiment

fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c == '_' || c.is_ascii_alphabetic())
        && chars.all(|c| c == '_' || c.is_ascii_alphanumeric())
}

fn header(md: &ModelDescription, p: &mut Vec<String>) {
    if md.fmi_version != "2.0" {
        p.push(format!("fmiVersion is \"{}\", expected \"2.0\"", md.fmi_version));
    }
    if md.model_name.trim().is_empty() {
        p.push("modelName must not be empty".to_owned());
    }
    if md.guid.trim().is_empty() {
        p.push("guid must not be empty: importers use it to match binary and XML".to_owned());
    }
    if let Some(c) = &md.variable_naming_convention
        && c != "flat"
        && c != "structured"
    {
        p.push(format!("variableNamingConvention \"{c}\" is neither \"flat\" nor \"structured\""));
    }
    let cs = &md.co_simulation;
    if !is_c_identifier(&cs.model_identifier) {
        p.push(format!(
            "CoSimulation modelIdentifier \"{}\" is not a C identifier (it prefixes the exported functions and names the binary)",
            cs.model_identifier
        ));
    }
    if cs.can_serialize_fmu_state && !cs.can_get_and_set_fmu_state {
        p.push("CoSimulation canSerializeFMUstate=\"true\" requires canGetAndSetFMUstate=\"true\"".to_owned());
    }

    let mut seen = HashSet::new();
    for c in &md.log_categories {
        if c.name.is_empty() {
            p.push("LogCategories: category with empty name".to_owned());
        } else if !seen.insert(c.name.as_str()) {
            p.push(format!("LogCategories: category \"{}\" is defined more than once", c.name));
        }
    }

    if let Some(e) = &md.default_experiment {
        if let (Some(start), Some(stop)) = (e.start_time, e.stop_time)
            && !less(start, stop)
        {
            p.push(format!("DefaultExperiment: stopTime {stop} must be greater than startTime {start}"));
        }
        for (name, value) in [("tolerance", e.tolerance), ("stepSize", e.step_size)] {
            if let Some(x) = value
                && !positive_finite(x)
            {
                p.push(format!("DefaultExperiment: {name} {x} must be positive and finite"));
            }
        }
    }
}

fn units(md: &ModelDescription, p: &mut Vec<String>) {
    let mut seen = HashSet::new();
    for u in &md.unit_definitions {
        if u.name.is_empty() {
            p.push("UnitDefinitions: unit with empty name".to_owned());
        } else if !seen.insert(u.name.as_str()) {
            p.push(format!("unit \"{}\" is defined more than once", u.name));
        }
        let mut displays = HashSet::new();
        for d in &u.display_units {
            if !displays.insert(d.name.as_str()) {
                p.push(format!("unit \"{}\": displayUnit \"{}\" is defined more than once", u.name, d.name));
            }
            if d.factor == 0.0 || !d.factor.is_finite() {
                p.push(format!("unit \"{}\": displayUnit \"{}\" has unusable factor {}", u.name, d.name, d.factor));
            }
        }
    }
}

// ---------------------------------------------------------------------------
// per variable

fn variable(md: &ModelDescription, v: &ScalarVariable, p: &mut Vec<String>) {
    let who = format!("variable \"{}\"", v.name);
    if v.name.is_empty() {
        p.push(format!("variable with valueReference {} has an empty name", v.value_reference));
    }
    let (c, var) = (causality(v), variability(v));
    let is_real = matches!(v.kind, VariableType::Real { .. });

    if !is_real && var == Variability::Continuous {
        p.push(format!(
            "{who}: only Real variables can be continuous, but this {} is (write variability=\"discrete\" explicitly if it was left out)",
            v.kind.type_name()
        ));
    }
    if c == Causality::Independent && !is_real {
        p.push(format!("{who}: the independent variable must be Real"));
    }

    match initial_rule(c, var) {
        Err(reason) => p.push(format!(
            "{who}: causality=\"{}\" with variability=\"{}\" is not allowed: {reason}",
            name_of(c),
            variability_name(var)
        )),
        Ok(rule) => {
            let allowed: &[Initial] = match rule {
                InitialRule::ExactOnly => &[Initial::Exact],
                InitialRule::CalculatedOrApprox => &[Initial::Calculated, Initial::Approx],
                InitialRule::CalculatedOrExactOrApprox => &[Initial::Calculated, Initial::Exact, Initial::Approx],
                InitialRule::Forbidden => &[],
            };
            if let Some(i) = v.initial {
                if rule == InitialRule::Forbidden {
                    p.push(format!(
                        "{who}: causality=\"{}\" must not have an initial attribute (it has initial=\"{}\")",
                        name_of(c),
                        initial_name(i)
                    ));
                } else if !allowed.contains(&i) {
                    let names: Vec<&str> = allowed.iter().map(|&a| initial_name(a)).collect();
                    p.push(format!(
                        "{who}: initial=\"{}\" is not allowed for causality=\"{}\", variability=\"{}\" (allowed: {})",
                        initial_name(i),
                        name_of(c),
                        variability_name(var),
                        names.join(", ")
                    ));
                }
            }
        }
    }

    let initial = effective_initial(v);
    let has_start = v.kind.has_start();
    let needs_start = matches!(initial, Some(Initial::Exact | Initial::Approx)) || c == Causality::Input;
    if needs_start && !has_start {
        let why = match initial {
            Some(i) if c != Causality::Input => format!("initial=\"{}\"", initial_name(i)),
            _ => "causality=\"input\"".to_owned(),
        };
        p.push(format!("{who}: a start value is required because of {why}"));
    }
    if has_start && initial == Some(Initial::Calculated) {
        p.push(format!("{who}: must not have a start value because initial=\"calculated\""));
    }
    if has_start && c == Causality::Independent {
        p.push(format!("{who}: the independent variable must not have a start value"));
    }

    match &v.kind {
        VariableType::Real { declared_type, unit, display_unit, start, min, max, nominal } => {
            if let Some(t) = declared_type {
                p.push(format!(
                    "{who}: declaredType \"{t}\" cannot be resolved because TypeDefinitions are not written by this crate"
                ));
            }
            bounds(&who, *start, *min, *max, p);
            if let Some(n) = *nominal
                && !positive_finite(n)
            {
                p.push(format!("{who}: nominal {n} must be positive and finite"));
            }
            real_units(md, &who, unit.as_deref(), display_unit.as_deref(), p);
        }
        VariableType::Integer { start, min, max } => bounds(&who, *start, *min, *max, p),
        VariableType::Boolean { .. } | VariableType::String { .. } => {}
    }
}

/// `a <= b`, with NaN never satisfying it (so a NaN bound is reported).
fn not_greater<T: PartialOrd>(a: T, b: T) -> bool {
    matches!(a.partial_cmp(&b), Some(Ordering::Less | Ordering::Equal))
}

fn less(a: f64, b: f64) -> bool {
    a.partial_cmp(&b) == Some(Ordering::Less)
}

fn positive_finite(x: f64) -> bool {
    x > 0.0 && x.is_finite()
}

fn bounds<T: PartialOrd + std::fmt::Display + Copy>(
    who: &str,
    start: Option<T>,
    min: Option<T>,
    max: Option<T>,
    p: &mut Vec<String>,
) {
    if let (Some(lo), Some(hi)) = (min, max)
        && !not_greater(lo, hi)
    {
        p.push(format!("{who}: min {lo} is greater than max {hi}"));
    }
    if let (Some(s), Some(lo)) = (start, min)
        && !not_greater(lo, s)
    {
        p.push(format!("{who}: start {s} is below min {lo}"));
    }
    if let (Some(s), Some(hi)) = (start, max)
        && !not_greater(s, hi)
    {
        p.push(format!("{who}: start {s} is above max {hi}"));
    }
}

fn real_units(md: &ModelDescription, who: &str, unit: Option<&str>, display_unit: Option<&str>, p: &mut Vec<String>) {
    let defined = unit.map(|u| (u, md.unit_definitions.iter().find(|d| d.name == u)));
    if let Some((u, None)) = defined {
        p.push(format!("{who}: unit \"{u}\" is not defined in UnitDefinitions"));
    }
    match (display_unit, defined) {
        (None, _) => {}
        (Some(d), None) => {
            p.push(format!("{who}: displayUnit \"{d}\" is given without a unit"));
        }
        (Some(d), Some((u, Some(def)))) => {
            if !def.display_units.iter().any(|x| x.name == d) {
                p.push(format!("{who}: displayUnit \"{d}\" is not defined in unit \"{u}\""));
            }
        }
        (Some(d), Some((u, None))) => {
            p.push(format!("{who}: displayUnit \"{d}\" cannot be checked because unit \"{u}\" is undefined"));
        }
    }
}

fn uniqueness(md: &ModelDescription, p: &mut Vec<String>) {
    let mut names = HashSet::new();
    let mut refs: HashMap<(&str, u32), &str> = HashMap::new();
    let mut independent: Option<&str> = None;
    for v in &md.model_variables {
        if !names.insert(v.name.as_str()) {
            p.push(format!("variable \"{}\": the name is used more than once", v.name));
        }
        let key = (v.kind.type_name(), v.value_reference);
        if let Some(first) = refs.insert(key, &v.name) {
            p.push(format!(
                "variable \"{}\": {} valueReference {} is already used by variable \"{first}\"",
                v.name, key.0, key.1
            ));
            refs.insert(key, first);
        }
        if causality(v) == Causality::Independent {
            if let Some(first) = independent {
                p.push(format!(
                    "variable \"{}\": there can be only one independent variable, \"{first}\" already is",
                    v.name
                ));
            } else {
                independent = Some(&v.name);
            }
        }
    }
}
