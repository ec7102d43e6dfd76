//! The rules of FMI 2.0 section 2.2.8 for `<ModelStructure>`: which variables each list must
//! name (exactly, in ascending order) and what their `dependencies` may refer to. Separate from
//! the per-variable rules because they look at the whole variable list at once, through the
//! defaults of section 2.2.7 that the parent module applies.

use std::collections::HashSet;

use super::{causality, effective_initial, variability};
use crate::{Causality, DependencyKind, Initial, ModelDescription, ScalarVariable, Unknown, Variability, VariableType};

/// Which knowns an unknown of a given list may depend on.
#[derive(Clone, Copy, PartialEq, Eq)]
enum List {
    Outputs,
    Derivatives,
    InitialUnknowns,
}

impl List {
    fn label(self) -> &'static str {
        match self {
            List::Outputs => "ModelStructure/Outputs",
            List::Derivatives => "ModelStructure/Derivatives",
            List::InitialUnknowns => "ModelStructure/InitialUnknowns",
        }
    }
}

fn var_at(md: &ModelDescription, index: usize) -> Option<&ScalarVariable> {
    index.checked_sub(1).and_then(|i| md.model_variables.get(i))
}

fn describe(md: &ModelDescription, index: usize) -> String {
    match var_at(md, index) {
        Some(v) => format!("\"{}\" (index {index})", v.name),
        None => format!("index {index} (out of range 1..={})", md.model_variables.len()),
    }
}

/// A continuous-time state cannot be identified without the `derivative`
/// attribute (not modelled), so any continuous Real local/output counts as
/// a possible state — but only when `Derivatives` exist at all.
fn maybe_state(md: &ModelDescription, v: &ScalarVariable) -> bool {
    !md.model_structure.derivatives.is_empty()
        && matches!(v.kind, VariableType::Real { .. })
        && variability(v) == Variability::Continuous
        && matches!(causality(v), Causality::Local | Causality::Output)
}

fn is_known(md: &ModelDescription, list: List, v: &ScalarVariable) -> bool {
    match causality(v) {
        Causality::Input | Causality::Independent => true,
        _ => match list {
            List::Outputs | List::Derivatives => maybe_state(md, v),
            // Initialization knowns: everything whose value is fixed by its
            // start value (parameters, constants, exact states).
            List::InitialUnknowns => effective_initial(v) == Some(Initial::Exact),
        },
    }
}

pub(super) fn model_structure(md: &ModelDescription, p: &mut Vec<String>) {
    let ms = &md.model_structure;
    let indexed = || md.model_variables.iter().enumerate().map(|(i, v)| (i + 1, v));

    let outputs: Vec<usize> = indexed().filter(|(_, v)| causality(v) == Causality::Output).map(|(i, _)| i).collect();
    exact_list(md, List::Outputs, &ms.outputs, &outputs, |_| false, p);

    let derivative_set: HashSet<usize> = ms.derivatives.iter().map(|u| u.index).collect();
    let mut initial_expected: Vec<usize> = indexed()
        .filter(|&(i, v)| {
            let computed = matches!(effective_initial(v), Some(Initial::Approx | Initial::Calculated));
            causality(v) == Causality::CalculatedParameter
                || (causality(v) == Causality::Output && computed)
                || (derivative_set.contains(&i) && computed)
        })
        .map(|(i, _)| i)
        .collect();
    initial_expected.sort_unstable();
    let maybe_unlisted_state = |v: &ScalarVariable| {
        maybe_state(md, v) && matches!(effective_initial(v), Some(Initial::Approx | Initial::Calculated))
    };
    exact_list(md, List::InitialUnknowns, &ms.initial_unknowns, &initial_expected, maybe_unlisted_state, p);

    let mut seen = HashSet::new();
    for u in &ms.derivatives {
        let label = List::Derivatives.label();
        match var_at(md, u.index) {
            None => p.push(format!("{label}: Unknown {}", describe(md, u.index))),
            Some(v) => {
                if !matches!(v.kind, VariableType::Real { .. }) || variability(v) != Variability::Continuous {
                    p.push(format!(
                        "{label}: variable \"{}\" (index {}) must be a continuous Real to be a state derivative",
                        v.name, u.index
                    ));
                }
            }
        }
        if !seen.insert(u.index) {
            p.push(format!("{label}: {} is listed more than once", describe(md, u.index)));
        }
    }

    for (list, unknowns) in [
        (List::Outputs, &ms.outputs),
        (List::Derivatives, &ms.derivatives),
        (List::InitialUnknowns, &ms.initial_unknowns),
    ] {
        for u in unknowns {
            dependencies(md, list, u, p);
        }
    }
}

/// Checks that `got` lists exactly `expected` (ascending indices), naming
/// every missing, unexpected, duplicated or misplaced variable. `tolerated`
/// admits extra entries the crate cannot rule out (possible states).
fn exact_list(
    md: &ModelDescription,
    list: List,
    got: &[Unknown],
    expected: &[usize],
    tolerated: impl Fn(&ScalarVariable) -> bool,
    p: &mut Vec<String>,
) {
    let label = list.label();
    let expected_set: HashSet<usize> = expected.iter().copied().collect();
    let mut seen = HashSet::new();
    let mut previous: Option<usize> = None;
    for u in got {
        match var_at(md, u.index) {
            None => p.push(format!("{label}: Unknown {}", describe(md, u.index))),
            Some(v) if !expected_set.contains(&u.index) && !tolerated(v) => {
                let why = match list {
                    List::Outputs => "it does not have causality=\"output\"".to_owned(),
                    _ => "it is neither an output with initial approx/calculated, a calculatedParameter nor a state derivative with initial approx/calculated".to_owned(),
                };
                p.push(format!("{label}: variable \"{}\" (index {}) must not be listed: {why}", v.name, u.index));
            }
            Some(_) => {}
        }
        if !seen.insert(u.index) {
            p.push(format!("{label}: {} is listed more than once", describe(md, u.index)));
        } else if previous.is_some_and(|prev| u.index < prev) {
            p.push(format!("{label}: {} is out of order (Unknowns must be sorted by index)", describe(md, u.index)));
        }
        previous = Some(u.index);
    }
    for &i in expected {
        if !seen.contains(&i) {
            let v = &md.model_variables[i - 1];
            p.push(format!("{label}: variable \"{}\" (index {i}) is missing", v.name));
        }
    }
}

fn dependencies(md: &ModelDescription, list: List, u: &Unknown, p: &mut Vec<String>) {
    let who = format!("{}: Unknown {}", list.label(), describe(md, u.index));
    let deps = match (&u.dependencies, &u.dependencies_kind) {
        (None, None) => return,
        (None, Some(_)) => {
            p.push(format!("{who}: dependenciesKind is given without dependencies"));
            return;
        }
        (Some(d), None) => d,
        (Some(d), Some(k)) => {
            if d.len() != k.len() {
                p.push(format!("{who}: dependencies has {} entries but dependenciesKind has {}", d.len(), k.len()));
            }
            // Initialization has no "fixed/tunable/discrete" phases to
            // distinguish, so the standard only admits these two there.
            if list == List::InitialUnknowns
                && let Some(bad) = k.iter().find(|k| !matches!(k, DependencyKind::Dependent | DependencyKind::Constant))
            {
                p.push(format!(
                    "{who}: dependenciesKind \"{}\" is not allowed in InitialUnknowns (only dependent, constant)",
                    crate::xml::kind_name(*bad)
                ));
            }
            d
        }
    };
    let mut seen = HashSet::new();
    for &d in deps {
        if !seen.insert(d) {
            p.push(format!("{who}: dependency {} is listed more than once", describe(md, d)));
        }
        if d == u.index {
            p.push(format!("{who}: depends on itself"));
            continue;
        }
        match var_at(md, d) {
            None => p.push(format!("{who}: dependency {}", describe(md, d))),
            Some(v) if !is_known(md, list, v) => {
                let knowns = match list {
                    List::InitialUnknowns => "an input, the independent variable or a variable with initial=\"exact\"",
                    _ => "an input, the independent variable or a continuous-time state",
                };
                p.push(format!("{who}: dependency \"{}\" (index {d}) is not a known: it must be {knowns}", v.name));
            }
            Some(_) => {}
        }
    }
}
