//! Files rendered from the one variable table and committed, so that a change of a name, unit,
//! start value, description or the GUID shows in review as a diff of the file a user reads:
//! `modelDescription/golden/modelDescription.xml` (what TriWheel.fmu carries) and
//! `docs/variables.md` (every parameter, input and output with unit and default).
//! A test fails when a committed file is stale; `UPDATE_GOLDEN=1 cargo test --release --test
//! golden_files` rewrites them.

use std::path::Path;
use triwheel::fmu::variables::{Role, Table, Variable};

fn check(rel: &str, rendered: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, rendered).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != rendered {
        let line = committed.lines().zip(rendered.lines()).position(|(a, b)| a != b);
        panic!(
            "{rel} is stale (first difference at line {}): rerun with UPDATE_GOLDEN=1 and commit the result",
            line.map_or_else(|| "end".to_string(), |l| (l + 1).to_string())
        );
    }
}

/// The committed value references with the variables it does not have yet appended at their
/// next free numbers: the file only ever grows at its end.
#[test]
fn committed_value_references_list_every_variable() {
    let t = Table::new();
    let mut text = triwheel::fmu::value_references::LIST.to_string();
    for (vr, name) in &t.unlisted {
        text.push_str(&format!("{vr} {name}\n"));
    }
    check("src/fmu/value_references.txt", &text);
}

#[test]
fn committed_model_description_is_the_rendered_one() {
    check("modelDescription/golden/modelDescription.xml", &triwheel::fmi2::model_description_xml().unwrap());
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn row(v: &Variable, with_start: bool) -> String {
    let ty = v.base.type_name();
    let start = if with_start {
        format!(" `{}` | {} |", triwheel::fmu::instance::start_text(v), format!("{:?}", v.variability).to_lowercase())
    } else {
        String::new()
    };
    format!("| `{}` | {ty} | {} |{start} {} |\n", v.name, cell(v.unit.unwrap_or("")), cell(&v.description))
}

fn variables_markdown(t: &Table) -> String {
    let mut md = String::from(
        "# Variables of TriWheel.fmu\n\nGenerated from the variable table (`src/fmu/variables.rs`) by \
         `tests/golden_files.rs`; do not edit by hand (`UPDATE_GOLDEN=1 cargo test --release --test golden_files`). \
         Parameters are also the CLI's `--set` names. Overview and meaning: [parameters.md](parameters.md).\n\n",
    );
    md.push_str(&format!("GUID `{}`\n", t.guid));
    type Section<'a> = (&'a str, &'a dyn Fn(Role) -> bool, bool);
    let sections: [Section; 3] = [
        ("Parameters", &|r| matches!(r, Role::Param(_) | Role::TerrainFile), true),
        ("Inputs", &|r| matches!(r, Role::Input(_)), true),
        ("Outputs", &|r| matches!(r, Role::Output(_) | Role::Time), false),
    ];
    for (title, keep, with_start) in sections {
        let vars: Vec<&Variable> = t.vars.iter().filter(|v| keep(v.role)).collect();
        md.push_str(&format!("\n## {title} ({})\n\n", vars.len()));
        md.push_str(if with_start {
            "| name | type | unit | default | variability | description |\n|---|---|---|---|---|---|\n"
        } else {
            "| name | type | unit | description |\n|---|---|---|---|\n"
        });
        for v in vars {
            md.push_str(&row(v, with_start));
        }
    }
    md
}

#[test]
fn committed_variable_reference_is_the_rendered_one() {
    check("docs/variables.md", &variables_markdown(&Table::new()));
}
