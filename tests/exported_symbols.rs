//! The cdylib exports exactly the FMI 2.0 Co-Simulation functions and every FMI 3.0 function,
//! and no other `fmi*` symbol (issue 31, item 1): hosts resolve all of `fmi3Functions.h` when
//! they load an FMI 3.0 binary (a missing one fails the load; FMPy #552, #700), and the
//! standards reserve the `fmi2`/`fmi3` prefixes. The expected sets come from the standard's
//! headers as fmi-sys ships them, the exported ones from `nm -D --defined-only`.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The FMI 2.0 functions of Model Exchange only: a Co-Simulation FMU of FMI 2.0 need not
/// export them (its XML has no `<ModelExchange>`), and this one does not.
const FMI2_MODEL_EXCHANGE: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

fn library() -> PathBuf {
    // target/<profile>/deps/exported_symbols-<hash> -> target/<profile>/libtriwheel.so
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().and_then(Path::parent).unwrap().join("libtriwheel.so");
    assert!(so.is_file(), "{} missing: build the cdylib first (cargo build --release)", so.display());
    so
}

/// The directory of the fmi-sys crate this build uses (its headers are the standard's).
fn fmi_sys_dir() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--manifest-path"])
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
        .output()
        .expect("cargo metadata");
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).expect("cargo metadata JSON");
    let pkg =
        meta["packages"].as_array().unwrap().iter().find(|p| p["name"] == "fmi-sys").expect("fmi-sys in the build");
    Path::new(pkg["manifest_path"].as_str().unwrap()).parent().unwrap().to_path_buf()
}

/// The functions a header declares (`<prefix>XxxTYPE <name>;`).
fn declared(header: &Path, prefix: &str) -> BTreeSet<String> {
    let text = std::fs::read_to_string(header).unwrap_or_else(|e| panic!("{}: {e}", header.display()));
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        for w in words.windows(2) {
            if w[0].starts_with(prefix) && w[0].ends_with("TYPE") && w[1].starts_with(prefix) {
                out.insert(w[1].trim_end_matches(';').to_string());
            }
        }
    }
    out
}

#[test]
fn exactly_the_fmi2_co_simulation_and_all_fmi3_functions_are_exported() {
    let nm = Command::new("nm").args(["-D", "--defined-only"]).arg(library()).output().expect("nm (binutils)");
    assert!(nm.status.success(), "nm failed: {}", String::from_utf8_lossy(&nm.stderr));
    let exported: BTreeSet<String> = String::from_utf8_lossy(&nm.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .filter(|s| s.starts_with("fmi"))
        .map(String::from)
        .collect();
    let sys = fmi_sys_dir();
    let mut fmi2 = declared(&sys.join("fmi-standard2/headers/fmi2Functions.h"), "fmi2");
    assert_eq!(fmi2.len(), 44, "the FMI 2.0 header declares 44 functions");
    for f in FMI2_MODEL_EXCHANGE {
        assert!(fmi2.remove(f), "{f} is not an FMI 2.0 function");
    }
    let fmi3 = declared(&sys.join("fmi-standard3/headers/fmi3Functions.h"), "fmi3");
    assert_eq!(fmi3.len(), 75, "the FMI 3.0 header declares 75 functions");
    let expected: BTreeSet<String> = fmi2.union(&fmi3).cloned().collect();
    let missing: Vec<&String> = expected.difference(&exported).collect();
    let extra: Vec<&String> = exported.difference(&expected).collect();
    assert!(missing.is_empty() && extra.is_empty(), "missing: {missing:?}\nnot in the standards: {extra:?}");
}
