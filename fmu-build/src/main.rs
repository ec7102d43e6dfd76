//! `cargo run -p fmu-build --release`: builds the triwheel cdylib in release mode and packs
//! `target/fmu/TriWheel.fmu` (modelDescription.xml, binaries/linux64/TriWheel.so,
//! documentation/index.html, resources/, and the frozen default-experiment profile
//! validation/reference/default_experiment.csv as extra/org.fmi-standard.fmi-ls-ref/TriWheel_ref.csv,
//! the Reference FMUs' `<modelIdentifier>_ref.csv`, with its layered-standard manifest).
//!
//! The XML and the documentation come from the same variable table the binary is compiled
//! from (this packager links the triwheel library), so they cannot disagree with it. The zip
//! is written here (stored entries, fixed timestamps) so the FMU is reproducible byte for
//! byte and the packager needs no compression crate.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use triwheel::fmi2::variables::{Base, Role, Table};

mod zip;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
}

fn platform_dir() -> Result<&'static str, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        // FMI 2.0 has no aarch64 folder; tools (fmpy included) look in linux64 there too.
        ("linux", "x86_64" | "aarch64") => Ok("linux64"),
        (os, arch) => Err(format!("packaging for {os}/{arch} is not supported (only Linux 64-bit)")),
    }
}

fn build_library(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let st = Command::new(&cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "triwheel"])
        .status()
        .map_err(|e| format!("running {cargo}: {e}"))?;
    if !st.success() {
        return Err(format!("cargo build --release --lib -p triwheel failed ({st})"));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let so = target.join("release").join("libtriwheel.so");
    if !so.is_file() {
        return Err(format!("{} was not produced", so.display()));
    }
    Ok(so)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// documentation/index.html: what the model is and every variable with unit and default.
fn documentation(table: &Table) -> String {
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>TriWheel FMU</title>\n");
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:auto}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}code{white-space:nowrap}</style></head><body>\n");
    h.push_str("<h1>TriWheel</h1>\n<p>Walking-mode dynamics of a three-point wheel-legged robot (Antonov &amp; Vorotnikov, 2017), as an FMI 2.0 Co-Simulation FMU. \
        A platform carries three legs (1 rear, 2 left, 3 right) of three revolute joints each, ending in a braked wheel. The joint motion is prescribed \
        by the source selected with <code>input.source</code>: the built-in walking gait (0), body-pose and foot targets through a critically damped \
        second-order filter and the closed-form inverse kinematics (1), or joint-angle targets through the same filter (2). The platform's six degrees \
        of freedom follow from floating-base Newton&ndash;Euler dynamics with penalty ground contact (Fz = -c1 zdot - k z), integrated by the method in \
        <code>solver.method</code> with internal sub-steps, exactly to every communication point. Outputs are the joint angles, rates, accelerations and \
        load torques, the platform pose and velocity, contact points and forces, centre of mass, energies and powers.</p>\n");
    h.push_str("<p>Inputs are held constant between communication points (zero-order hold). Only the inputs of the selected source have an effect. \
        Fixed parameters can be set until fmi2ExitInitializationMode; tunable ones (gravity and the contact law) and inputs at every communication point.</p>\n");
    h.push_str(&format!("<p>GUID <code>{}</code>. Capabilities: variable communication step size, get/set and serialize FMU state; no input \
        interpolation, no output derivatives, no directional derivatives. Default experiment 0 to 4.6 s, step 1e-3 s.</p>\n", html_escape(&table.guid)));
    let section = |h: &mut String, title: &str, filter: &dyn Fn(Role) -> bool, with_start: bool| {
        h.push_str(&format!("<h2>{title}</h2>\n<table><tr><th>Name</th><th>Type</th><th>Unit</th>{}<th>Description</th></tr>\n", if with_start { "<th>Default</th><th>Variability</th>" } else { "" }));
        for v in table.vars.iter().filter(|v| filter(v.role)) {
            let ty = match v.base {
                Base::Real => "Real",
                Base::Integer => "Integer",
                Base::Boolean => "Boolean",
                Base::String => "String",
            };
            let start = if with_start { format!("<td>{}</td><td>{:?}</td>", triwheel::fmi2::instance::start_text(v), v.variability).to_lowercase() } else { String::new() };
            h.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{ty}</td><td>{}</td>{start}<td>{}</td></tr>\n",
                html_escape(&v.name),
                html_escape(v.unit.unwrap_or("")),
                html_escape(&v.description)
            ));
        }
        h.push_str("</table>\n");
    };
    section(&mut h, "Parameters", &|r| matches!(r, Role::Param(_)), true);
    section(&mut h, "Inputs", &|r| matches!(r, Role::Input(_)), true);
    section(&mut h, "Outputs", &|r| matches!(r, Role::Output(_) | Role::Time), false);
    h.push_str("</body></html>\n");
    h
}

/// Layered-standard folder of the shipped reference result.
const REF_DIR: &str = "extra/org.fmi-standard.fmi-ls-ref";
const REF_MANIFEST: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
<fmiLayeredStandardManifest xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\" \
fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\" fmi-ls:fmi-ls-version=\"1.0.0\" \
fmi-ls:fmi-ls-description=\"Reference result of the default experiment (0 to 4.6 s, 1 ms outputs) under fmpy: \
joint load torques and contact forces, frozen in validation/reference/default_experiment.csv\"/>\n";

fn run() -> Result<PathBuf, String> {
    let root = root();
    let platform = platform_dir()?;
    let so = build_library(&root)?;
    let xml = triwheel::fmi2::model_description_xml()?;
    let table = Table::new();
    let binary = std::fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
    let id = triwheel::fmi2::MODEL_IDENTIFIER;
    let ref_csv = root.join("validation/reference/default_experiment.csv");
    let reference_csv = std::fs::read(&ref_csv).map_err(|e| format!("{}: {e}", ref_csv.display()))?;
    let entries: Vec<(String, Option<Vec<u8>>)> = vec![
        ("modelDescription.xml".into(), Some(xml.into_bytes())),
        ("binaries/".into(), None),
        (format!("binaries/{platform}/"), None),
        (format!("binaries/{platform}/{id}.so"), Some(binary)),
        ("documentation/".into(), None),
        ("documentation/index.html".into(), Some(documentation(&table).into_bytes())),
        ("resources/".into(), None),
        ("extra/".into(), None),
        (format!("{REF_DIR}/"), None),
        (format!("{REF_DIR}/fmi-ls-manifest.xml"), Some(REF_MANIFEST.as_bytes().to_vec())),
        (format!("{REF_DIR}/{id}_ref.csv"), Some(reference_csv)),
    ];
    let bytes = zip::stored(&entries);
    let out_dir = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target")).join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let out = out_dir.join(format!("{id}.fmu"));
    // Write then rename, so a concurrently running test never sees half an FMU.
    let tmp = out_dir.join(format!(".{id}.fmu.{}", std::process::id()));
    std::fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &out).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(out)
}

fn main() -> ExitCode {
    match run() {
        Ok(p) => {
            println!("{}", p.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
