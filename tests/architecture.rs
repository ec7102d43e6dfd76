//! The layering that `docs/architecture.md` describes, counted on the source tree, so that a
//! change which breaks it fails here instead of being found by the next feature's author:
//! no import circle between modules, the FMI layer knows only the library facade, the robot's
//! model holds no parameters, the contact law is matched in one file, the dynamics' passes are
//! short, and no NaN stands for "not computed".
//!
//! The counts are read from the text of `src/` (comments and test modules left out), so they
//! need no dependency; each check prints what it found, and the figures are the ones in the
//! architecture page.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every `.rs` file under `src/`, as (module path, code without comments or test modules).
fn sources() -> BTreeMap<String, String> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).expect("src/ is readable") {
            let p = e.expect("a directory entry").path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    walk(&root, &mut files);
    let mut map = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(&root).unwrap().with_extension("");
        let mut parts: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
        if parts.last().is_some_and(|l| l == "mod") {
            parts.pop();
        }
        let module = parts.join("::");
        // Unit-test files and the binary are not part of the library's layering.
        if module.ends_with("tests") || module == "main" {
            continue;
        }
        let text = std::fs::read_to_string(&f).unwrap();
        map.insert(module, code_only(&text));
    }
    map
}

/// The code of a file without line comments, doc comments and its `#[cfg(test)]` module.
fn code_only(text: &str) -> String {
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]") {
            // An inline test module ends the file's code; a test-only item or module file
            // (`mod tests;`) is skipped by its line alone.
            match lines.peek().map(|l| l.trim()) {
                Some(next) if next.starts_with("mod ") && next.ends_with('{') => break,
                Some(next) if next.starts_with("mod ") => {
                    lines.next();
                    continue;
                }
                _ => continue,
            }
        }
        if t.starts_with("//") {
            continue;
        }
        let code = match line.find("//") {
            // A `//` inside a string (a URL) is rare in this tree; a cut there only shortens it.
            Some(i) => &line[..i],
            None => line,
        };
        out.push_str(code);
        out.push('\n');
    }
    out
}

/// The paths a path's text starts with, its `{..}` lists expanded: `a::{b, c::d}` gives
/// [a, b], [a, c, d] (each as far as it goes; a glob or `self` ends it).
fn paths(text: &str) -> Vec<Vec<String>> {
    let ident: String = text.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
    let rest = &text[ident.len()..];
    if ident.is_empty() {
        if let Some(list) = rest.strip_prefix('{') {
            // The list up to its matching brace, split at its top-level commas.
            let (mut depth, mut start, mut out) = (0, 0, Vec::new());
            for (k, c) in list.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        out.extend(paths(list[start..k].trim_start()));
                        return out;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        out.extend(paths(list[start..k].trim_start()));
                        start = k + 1;
                    }
                    _ => {}
                }
            }
            return out;
        }
        return vec![Vec::new()];
    }
    match rest.strip_prefix("::") {
        Some(tail) => paths(tail).into_iter().map(|t| std::iter::once(ident.clone()).chain(t).collect()).collect(),
        None => vec![vec![ident]],
    }
}

/// The modules a file refers to by path (`crate::a::b`, `super::b`, `use` lists), resolved to
/// the longest existing module; references to the module's own ancestors are left out (a child
/// uses its parent's types by design: the parent is its interface).
fn references(module: &str, code: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let parent: Vec<&str> = module.split("::").collect();
    let mut found = BTreeSet::new();
    let mut resolve = |path: Vec<String>| {
        for n in (1..=path.len()).rev() {
            let m = path[..n].join("::");
            if modules.contains(&m) {
                let ancestor = module.starts_with(&format!("{m}::"));
                if m != module && !ancestor {
                    found.insert(m);
                }
                return;
            }
        }
    };
    for (i, _) in code.match_indices("crate::") {
        for path in paths(&code[i + "crate::".len()..]) {
            resolve(path);
        }
    }
    for (i, _) in code.match_indices("super::") {
        // `super::` at the start of a path: the parent of this file's module.
        let before = code[..i].chars().last();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let up: Vec<String> = parent[..parent.len().saturating_sub(1)].iter().map(|s| s.to_string()).collect();
        for tail in paths(&code[i + "super::".len()..]) {
            resolve(up.iter().cloned().chain(tail).collect());
        }
    }
    found
}

#[test]
fn no_import_circle_between_modules() {
    let src = sources();
    let modules: BTreeSet<String> = src.keys().cloned().collect();
    let graph: BTreeMap<String, BTreeSet<String>> =
        src.iter().map(|(m, code)| (m.clone(), references(m, code, &modules))).collect();
    // A circle is a module that reaches itself along the references.
    let mut circles = Vec::new();
    for start in graph.keys() {
        let mut seen = BTreeSet::new();
        let mut stack: Vec<&String> = graph[start].iter().collect();
        while let Some(m) = stack.pop() {
            if m == start {
                circles.push(start.clone());
                break;
            }
            if seen.insert(m.clone())
                && let Some(next) = graph.get(m)
            {
                stack.extend(next.iter());
            }
        }
    }
    println!("modules: {}, references: {}", graph.len(), graph.values().map(|s| s.len()).sum::<usize>());
    assert!(circles.is_empty(), "modules in an import circle: {circles:?}");
}

#[test]
fn the_fmi_layer_imports_nothing_below_the_simulation() {
    let src = sources();
    let below = ["integrator", "gait", "leg_motion", "model", "dynamics", "ik", "input_stage"];
    let mut found = Vec::new();
    for (m, code) in src.iter().filter(|(m, _)| m.starts_with("fmi2")) {
        for b in below {
            let n = code.matches(&format!("crate::{b}::")).count() + code.matches(&format!("crate::{b};")).count();
            if n > 0 {
                found.push(format!("{m} -> {b} ({n})"));
            }
        }
    }
    println!("imports from fmi2/ into {below:?}: {}", found.len());
    assert!(found.is_empty(), "the FMI layer reaches past the simulation: {found:?}");
}

#[test]
fn the_model_holds_no_parameters_and_the_law_is_matched_in_one_file() {
    let src = sources();
    let model_params: Vec<&String> = src.iter().filter(|(_, c)| c.contains("model.params")).map(|(m, _)| m).collect();
    println!("files reading model.params: {}", model_params.len());
    assert!(model_params.is_empty(), "Model carries no Params, yet these read model.params: {model_params:?}");
    let law: Vec<&String> =
        src.iter().filter(|(m, c)| !m.starts_with("params") && c.contains("ContactLaw::")).map(|(m, _)| m).collect();
    println!("files matching the contact law (besides params/, which defines it): {law:?}");
    assert_eq!(law, ["ground"], "the contact law is matched in ground.rs only");
}

#[test]
fn no_nan_stands_for_not_computed() {
    let src = sources();
    let sentinels: Vec<String> = src
        .iter()
        .filter(|(_, c)| c.contains("f64::NAN"))
        .map(|(m, c)| format!("{m} ({})", c.matches("f64::NAN").count()))
        .collect();
    println!("NaN sentinels: {}", sentinels.len());
    assert!(sentinels.is_empty(), "a NaN where a value is missing: {sentinels:?}");
}

/// Length in lines of every function in a file, by indentation (rustfmt's layout: a function's
/// closing brace is alone on a line at the indentation of its `fn`).
fn function_lengths(code: &str) -> Vec<(String, usize)> {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let t = line.trim_start();
        let indent = line.len() - t.len();
        let is_fn = ["fn ", "pub fn ", "pub(super) fn ", "pub(crate) fn "].iter().any(|p| t.starts_with(p));
        if !is_fn || t.ends_with(';') {
            continue;
        }
        let name: String =
            t.split("fn ").nth(1).unwrap_or("").chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        let close = format!("{}}}", " ".repeat(indent));
        if let Some(end) = lines[i..].iter().position(|l| l.trim_end() == close) {
            out.push((name, end + 1));
        }
    }
    out
}

#[test]
fn no_pass_of_the_dynamics_over_80_lines() {
    let src = sources();
    let mut longest = ("", String::new(), 0);
    let mut over = Vec::new();
    for (m, code) in src.iter().filter(|(m, _)| m.as_str() == "dynamics" || m.starts_with("dynamics::")) {
        for (name, n) in function_lengths(code) {
            if n > longest.2 {
                longest = (m.as_str(), name.clone(), n);
            }
            if n > 80 {
                over.push(format!("{m}::{name}: {n} lines"));
            }
        }
    }
    println!("longest function of the dynamics: {}::{} ({} lines)", longest.0, longest.1, longest.2);
    assert!(over.is_empty(), "passes over 80 lines: {over:?}");
}

/// The evaluation's public entry points: `dynamics::evaluate` (the one pipeline),
/// `System::rate` (the integrators' right-hand side), `Simulation::evaluate` and
/// `Simulation::outputs` (the state now). Options and output sets are typed arguments, not
/// more functions or bool flags. (The input stage's `evaluate` gives prescribed motion, not
/// dynamics, and is not counted.)
#[test]
fn at_most_four_public_evaluation_entry_points() {
    let src = sources();
    let mut found = Vec::new();
    for m in ["dynamics", "dynamics::sweep", "dynamics::sliding", "integrator", "simulation"] {
        for line in src[m].lines() {
            let t = line.trim_start();
            let Some(rest) = t.strip_prefix("pub fn ") else { continue };
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            if ["evaluate", "rate", "outputs", "resting"].iter().any(|p| name.starts_with(p)) {
                found.push(format!("{m}::{name}"));
            }
        }
    }
    println!("public evaluation entry points: {found:?}");
    assert!(found.len() <= 4, "{} public evaluation entry points: {found:?}", found.len());
    // No helper takes a bare bool to say what to evaluate.
    let evaluation_fn = |l: &str| {
        let name: String =
            l.split("fn ").nth(1).unwrap_or("").chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        ["evaluate", "rate", "outputs", "legs_motion", "solve_pose", "resting"].iter().any(|n| name.starts_with(n))
    };
    // A parameter `name: bool`; a `const NAME: bool` is a generic's compile-time switch.
    let runtime_bool = |l: &str| {
        l.match_indices(": bool").any(|(i, _)| {
            let before = &l[..i];
            let start = before.rfind(|c: char| !(c.is_alphanumeric() || c == '_')).map_or(0, |k| k + 1);
            !before[..start].trim_end().ends_with("const")
        })
    };
    let flags: Vec<String> = src
        .iter()
        .flat_map(|(m, c)| {
            c.lines()
                .filter(|l| l.contains("fn ") && runtime_bool(l) && evaluation_fn(l))
                .map(move |l| format!("{m}: {}", l.trim()))
        })
        .collect();
    assert!(flags.is_empty(), "evaluation helpers with bool flags: {flags:?}");
}

/// The branch of the contact law (`ground::Branch`) is named in at most five files: the
/// ground that defines it, the dynamics' sweep and sliding branch that hold feet on it, the
/// simulation's switch log and the walk's metrics that read it.
#[test]
fn the_branch_type_is_named_in_at_most_five_files() {
    let src = sources();
    let named: Vec<&String> = src
        .iter()
        .filter(|(_, c)| {
            // (`ContactMode` was its name before issue 30, in 11 files.)
            ["Branch", "ContactMode"].iter().any(|name| {
                c.match_indices(name).any(|(i, _)| {
                    let after = c[i + name.len()..].chars().next();
                    let before = c[..i].chars().last();
                    !after.is_some_and(|a| a.is_alphanumeric() || a == '_')
                        && !before.is_some_and(|b| b.is_alphanumeric() || b == '_')
                })
            })
        })
        .map(|(m, _)| m)
        .collect();
    println!("files naming ground::Branch: {named:?}");
    assert!(named.len() <= 5, "{} files name the branch type: {named:?}", named.len());
}

/// No source file over 600 lines (Rust and the Python suite): past that a file holds more than
/// one subject, and the next change lands in the wrong one.
#[test]
fn no_source_file_over_600_lines() {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let p = e.path();
            let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            if p.is_dir() && !name.starts_with('.') && name != "target" && !name.ends_with(".egg-info") {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs" || x == "py") {
                out.push(p);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for d in ["src", "tests", "benches", "examples", "fmu-build", "modelDescription", "validation"] {
        walk(&root.join(d), &mut files);
    }
    let long: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let n = std::fs::read_to_string(f).ok()?.lines().count();
            (n > 600).then(|| format!("{} ({n})", f.strip_prefix(root).unwrap().display()))
        })
        .collect();
    println!("source files: {}", files.len());
    assert!(files.len() > 100, "the walk found the tree");
    assert!(long.is_empty(), "files over 600 lines: {long:?}");
}
