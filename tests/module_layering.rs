//! The import structure of the FMI layer (src/fmi2, src/fmi3, the common src/fmu and src/c_abi),
//! read from the sources (issue 30, item 5; issue 31): the FMI glue
//! knows only `Simulation` (it is to be shared with an FMI 3.0 sibling, which must not have to
//! learn integrator, gait or robot internals), not even in a comment or a test, and its modules
//! import only downwards (ffi -> instance -> the rest), which the crate-wide circle count of
//! `tests/architecture.rs` does not see (a one-way arrow up is no circle). A refactor that adds
//! such an import fails here, naming the file and the path.

use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`, recursively, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let p = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// The module path of a source file relative to `src/` (`fmi2/instance/values.rs` ->
/// `[fmi2, instance, values]`, `fmi2/mod.rs` -> `[fmi2]`).
fn module_of(rel: &Path) -> Vec<String> {
    let mut m: Vec<String> = rel.iter().map(|c| c.to_string_lossy().into_owned()).collect();
    let last = m.pop().unwrap_or_default();
    let stem = last.trim_end_matches(".rs");
    if stem != "mod" && stem != "lib" {
        m.push(stem.to_string());
    }
    m
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Every path that starts with `crate`, `super` or `self` in `text`, resolved against the module
/// `here` to absolute module paths (a `{...}` group gives one path per member, by its first
/// segment). Comments are read too: the counts the issue asks for are of the text.
fn paths(text: &str, here: &[String]) -> Vec<Vec<String>> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts = (i == 0 || !is_ident(chars[i - 1]))
            && ["crate::", "super::", "self::"].iter().any(|k| chars[i..].starts_with(&k.chars().collect::<Vec<_>>()));
        if !starts {
            i += 1;
            continue;
        }
        let mut segs = Vec::new();
        loop {
            let s = i;
            while i < chars.len() && is_ident(chars[i]) {
                i += 1;
            }
            segs.push(chars[s..i].iter().collect::<String>());
            if chars[i..].starts_with(&[':', ':']) {
                i += 2;
            } else {
                break;
            }
            if chars.get(i) == Some(&'{') {
                // Members of a group: the first segment of each at depth 1.
                let mut depth = 0;
                let mut member = String::new();
                let mut at_start = true;
                while i < chars.len() {
                    let c = chars[i];
                    if !is_ident(c) && !member.is_empty() {
                        let mut p = segs.clone();
                        p.push(std::mem::take(&mut member));
                        out.push(p);
                        at_start = false;
                    }
                    match c {
                        '{' => {
                            depth += 1;
                            at_start = true;
                        }
                        '}' => depth -= 1,
                        ',' if depth == 1 => at_start = true,
                        c if depth == 1 && at_start && is_ident(c) => member.push(c),
                        _ => {}
                    }
                    i += 1;
                    if depth == 0 {
                        break;
                    }
                }
                segs.clear();
                break;
            }
        }
        if !segs.is_empty() {
            out.push(segs);
        }
    }
    out.into_iter().filter_map(|p| resolve(&p, here)).collect()
}

/// The text of a file cut where inline modules (`mod tests {`, `mod ros34pw2 {`) begin and end,
/// each piece with the module it is in: a module's end is the `}` at its `mod` line's
/// indentation, as rustfmt writes it.
fn pieces(text: &str, file_module: &[String]) -> Vec<(Vec<String>, String)> {
    let mut out: Vec<(Vec<String>, String)> = Vec::new();
    let mut open: Vec<(usize, String)> = Vec::new();
    for line in text.lines() {
        let indent = line.len() - line.trim_start().len();
        let t = line.trim();
        let here = |open: &[(usize, String)]| {
            let mut m = file_module.to_vec();
            m.extend(open.iter().map(|(_, n)| n.clone()));
            m
        };
        let mut cur = here(&open);
        if let Some(name) = t
            .strip_suffix(" {")
            .and_then(|h| h.rsplit_once("mod ").filter(|(vis, _)| vis.is_empty() || vis.starts_with("pub")))
            .map(|(_, n)| n.to_string())
            .filter(|n| n.chars().all(is_ident))
        {
            open.push((indent, name));
            cur = here(&open);
        } else if t == "}" && open.last().is_some_and(|(i, _)| *i == indent) {
            open.pop();
        }
        match out.last_mut() {
            Some((m, s)) if *m == cur => {
                s.push_str(line);
                s.push('\n');
            }
            _ => out.push((cur, format!("{line}\n"))),
        }
    }
    out
}

/// Every path of a file, resolved against the module each piece of it is in.
fn file_paths(text: &str, file_module: &[String]) -> Vec<Vec<String>> {
    pieces(text, file_module).iter().flat_map(|(m, t)| paths(t, m)).collect()
}

/// `p` (starting with crate, super or self) as a path from the crate root.
fn resolve(p: &[String], here: &[String]) -> Option<Vec<String>> {
    let mut base: Vec<String> = match p.first()?.as_str() {
        "crate" => Vec::new(),
        "super" | "self" => here.to_vec(),
        _ => return None,
    };
    let mut rest = if p[0] == "crate" { &p[1..] } else { p };
    while let Some(first) = rest.first() {
        match first.as_str() {
            "super" => {
                base.pop()?;
            }
            "self" => {}
            _ => break,
        }
        rest = &rest[1..];
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

/// For the module `dir` (a directory under src/): each file's top-level child module of `dir`,
/// and the child modules of `dir` its paths point to, with the path as written for messages.
fn child_imports(dir: &str) -> Vec<(String, PathBuf, String, String)> {
    let root = src().join(dir);
    let children: Vec<String> = rust_files(&root)
        .iter()
        .map(|f| module_of(f.strip_prefix(&root).unwrap()))
        .filter_map(|m| m.first().cloned())
        .collect();
    let mut out = Vec::new();
    for f in rust_files(&root) {
        let rel = f.strip_prefix(src()).unwrap().to_path_buf();
        let here = module_of(&rel);
        let Some(own) = here.get(1).cloned() else { continue };
        let text = std::fs::read_to_string(&f).unwrap();
        for p in file_paths(&text, &here) {
            if p.first().map(String::as_str) == Some(dir)
                && let Some(to) = p.get(1)
                && *to != own
                && children.contains(to)
            {
                out.push((own.clone(), rel.clone(), to.clone(), p.join("::")));
            }
        }
    }
    out
}

#[test]
fn the_fmi_layer_imports_nothing_of_the_integrator_gait_leg_motion_or_model() {
    let mut found = Vec::new();
    let layer = ["fmi2", "fmi3", "fmu", "c_abi"].iter().flat_map(|d| {
        let mut files = rust_files(&src().join(d));
        files.push(src().join(format!("{d}.rs")));
        files.into_iter().filter(|f| f.is_file())
    });
    for f in layer {
        let rel = f.strip_prefix(src()).unwrap().to_path_buf();
        let text = std::fs::read_to_string(&f).unwrap();
        for p in file_paths(&text, &module_of(&rel)) {
            if matches!(p.first().map(String::as_str), Some("integrator" | "gait" | "leg_motion" | "model")) {
                found.push(format!("{}: {}", rel.display(), p.join("::")));
            }
        }
    }
    assert!(found.is_empty(), "the FMI layer should reach the model through Simulation only:\n{}", found.join("\n"));
}

#[test]
fn the_fmi_layers_modules_import_only_downwards() {
    // ffi over instance over the rest; within the rest, tests/architecture.rs counts circles.
    let rank = |m: &str| match m {
        "ffi" => 2,
        "instance" => 1,
        _ => 0,
    };
    let up: Vec<String> = ["fmi2", "fmi3"]
        .iter()
        .flat_map(|d| child_imports(d))
        .filter(|(from, _, to, _)| rank(to) > rank(from))
        .map(|(_, file, _, path)| format!("{}: {path}", file.display()))
        .collect();
    assert!(up.is_empty(), "imports back up the FMI layer:\n{}", up.join("\n"));
}

/// The reader above on text whose answer is known, so that a blind spot in it cannot pass the
/// tests above vacuously.
#[test]
fn the_path_reader_finds_grouped_nested_and_relative_imports() {
    let here: Vec<String> = ["fmi2", "instance", "values"].iter().map(|s| s.to_string()).collect();
    let text = "use super::super::logger::Status;\nuse crate::{Simulation, gait::Gait};\n\
                use super::{Instance, time_tol};\nlet g = crate::model::Model::new(&p);\n\
                use crate::fmi2::{state_format, variables::{Base, Role}};";
    let got: Vec<String> = paths(text, &here).into_iter().map(|p| p.join("::")).collect();
    // An inline test module's `super` is the file's module.
    let text = "use super::ros34pw2::A;\n#[cfg(test)]\nmod tests {\n    use super::ros34pw2::B;\n}\nuse self::c::D;";
    let module: Vec<String> = ["integrator", "tableaus"].iter().map(|s| s.to_string()).collect();
    let inline: Vec<String> = file_paths(text, &module).into_iter().map(|p| p.join("::")).collect();
    assert_eq!(inline, ["integrator::ros34pw2::A", "integrator::tableaus::ros34pw2::B", "integrator::tableaus::c::D"]);
    assert_eq!(
        got,
        [
            "fmi2::logger::Status",
            "Simulation",
            "gait",
            "fmi2::instance::Instance",
            "fmi2::instance::time_tol",
            "model::Model::new",
            "fmi2::state_format",
            "fmi2::variables",
        ]
    );
}
