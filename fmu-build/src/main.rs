//! `cargo run -p fmu-build --release [-- --platform linux64,win64,aarch64-linux] [--test-hosts]`:
//! builds the triwheel cdylib in release mode for each platform (default all three: natively
//! for linux64, cross for win64 with mingw-w64 and for aarch64 Linux with Debian's cross gcc)
//! and packs `target/fmu/TriWheel.fmu` (modelDescription.xml, binaries/linux64/TriWheel.so,
//! binaries/win64/TriWheel.dll, binaries/aarch64-linux/TriWheel.so,
//! documentation/index.html, resources/, and the frozen default-experiment profile
//! validation/reference/default_experiment.csv as extra/org.fmi-standard.fmi-ls-ref/TriWheel_ref.csv,
//! the Reference FMUs' `<modelIdentifier>_ref.csv`, with its layered-standard manifest), and
//! `target/fmu/TriWheel-fmi3.fmu`, the FMI 3.0 archive with the same library under the FMI 3.0
//! platform folders (binaries/x86_64-linux, x86_64-windows, aarch64-linux) and its FMI 3.0
//! modelDescription.xml. Prints both paths, FMI 2.0's first.
//!
//! The XML and the documentation come from the same variable table the binary is compiled
//! from (this packager links the triwheel library), so they cannot disagree with it. The zip
//! has stored entries and fixed timestamps, so the FMU is reproducible byte for byte.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use triwheel::fmu::variables::{Role, Table};

mod archive;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
}

/// A platform the FMU can carry: its `binaries/` folder, the Rust target and what building for
/// it needs on the build machine besides cargo.
struct Platform {
    /// Folder under `binaries/` (FMI 2.0's names; aarch64 Linux as the FMI 3.0 platform tuple).
    dir: &'static str,
    /// Folder under `binaries/` in the FMI 3.0 archive (the standard's `<arch>-<sys>` tuple).
    dir3: &'static str,
    triple: &'static str,
    /// The library cargo writes and its name in the FMU.
    built: &'static str,
    packed: &'static str,
    /// The C compiler that links for it (and compiles fmi-sys's logger.c), with its apt package.
    cc: Option<(&'static str, &'static str)>,
    /// Files that must exist (a sysroot), with the apt package that provides them.
    files: &'static [(&'static str, &'static str)],
    /// The test host's executable name.
    exe: &'static str,
}

const PLATFORMS: [Platform; 3] = [
    Platform {
        dir: "linux64",
        dir3: "x86_64-linux",
        triple: "x86_64-unknown-linux-gnu",
        built: "libtriwheel.so",
        packed: "TriWheel.so",
        cc: None,
        files: &[],
        exe: "triwheel-xhost",
    },
    Platform {
        dir: "win64",
        dir3: "x86_64-windows",
        triple: "x86_64-pc-windows-gnu",
        built: "triwheel.dll",
        packed: "TriWheel.dll",
        cc: Some(("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")),
        files: &[],
        exe: "triwheel-xhost.exe",
    },
    // fmpy (0.3.22) and the FMI 3.0 platform tuples name aarch64 Linux `aarch64-linux`; FMI 2.0
    // itself has no name for it, and `linux64` is taken by the x86-64 binary.
    Platform {
        dir: "aarch64-linux",
        dir3: "aarch64-linux",
        triple: "aarch64-unknown-linux-gnu",
        built: "libtriwheel.so",
        packed: "TriWheel.so",
        cc: Some(("aarch64-linux-gnu-gcc", "gcc-aarch64-linux-gnu")),
        files: &[
            ("/usr/aarch64-linux-gnu/include/stdio.h", "libc6-dev-arm64-cross"),
            ("/usr/aarch64-linux-gnu/lib/libc.so.6", "libc6-arm64-cross"),
        ],
        exe: "triwheel-xhost",
    },
];

fn host_triple() -> Option<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Some("x86_64-unknown-linux-gnu"),
        ("linux", "aarch64") => Some("aarch64-unknown-linux-gnu"),
        _ => None,
    }
}

fn on_path(cmd: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(cmd).is_file()))
}

/// The include directory of libclang's own headers (stddef.h, mm_malloc.h), which bindgen's
/// clang does not find by itself for the mingw target.
fn clang_include_dir() -> Option<PathBuf> {
    let mut found: Vec<PathBuf> = Vec::new();
    for llvm in std::fs::read_dir("/usr/lib").ok()?.flatten() {
        if !llvm.file_name().to_string_lossy().starts_with("llvm-") {
            continue;
        }
        let Ok(versions) = std::fs::read_dir(llvm.path().join("lib/clang")) else { continue };
        for v in versions.flatten() {
            let inc = v.path().join("include");
            if inc.join("mm_malloc.h").is_file() {
                found.push(inc);
            }
        }
    }
    // The newest, as clang-sys loads the newest libclang.
    found.sort_by_key(|p| {
        p.components()
            .map(|c| c.as_os_str().to_string_lossy().split('.').map(|n| format!("{n:0>8}")).collect::<String>())
            .collect::<Vec<_>>()
    });
    found.pop()
}

/// Whether rustup (or the toolchain) has the standard library for `triple`.
fn has_rust_target(cargo: &str, triple: &str) -> bool {
    let rustc = Path::new(cargo).with_file_name("rustc");
    let rustc = if rustc.is_file() { rustc } else { PathBuf::from("rustc") };
    let Ok(o) = Command::new(rustc).args(["--print", "sysroot"]).output() else { return false };
    let sysroot = String::from_utf8_lossy(&o.stdout).trim().to_string();
    Path::new(&sysroot).join("lib/rustlib").join(triple).join("lib").is_dir()
}

/// The environment for cargo to build for `p`, or a message naming what is missing.
fn cross_env(cargo: &str, p: &Platform) -> Result<Vec<(String, String)>, String> {
    let mut missing = Vec::new();
    if Some(p.triple) != host_triple() && !has_rust_target(cargo, p.triple) {
        missing.push(format!("the Rust standard library for {} (`rustup target add {}`)", p.triple, p.triple));
    }
    if let Some((cc, pkg)) = p.cc
        && !on_path(cc)
    {
        missing.push(format!("{cc} (`apt-get install {pkg}`)"));
    }
    for (f, pkg) in p.files {
        if !Path::new(f).is_file() {
            missing.push(format!("{f} (`apt-get install {pkg}`)"));
        }
    }
    let mut env = Vec::new();
    if let Some((cc, _)) = p.cc {
        let up = p.triple.to_uppercase().replace('-', "_");
        let low = p.triple.replace('-', "_");
        env.push((format!("CARGO_TARGET_{up}_LINKER"), cc.to_string()));
        env.push((format!("CC_{low}"), cc.to_string()));
        if p.dir == "win64" {
            match clang_include_dir() {
                Some(inc) => {
                    env.push((format!("BINDGEN_EXTRA_CLANG_ARGS_{low}"), format!("-isystem {}", inc.display())))
                }
                None => missing.push(
                    "libclang's headers /usr/lib/llvm-*/lib/clang/*/include (`apt-get install libclang-dev`)".into(),
                ),
            }
        }
    }
    if missing.is_empty() {
        Ok(env)
    } else {
        Err(format!(
            "building for {} ({}) needs {}; `bash validation/setup.sh` installs them all, or build a subset with `--platform linux64`",
            p.dir,
            p.triple,
            missing.join(", ")
        ))
    }
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"))
}

/// `cargo build --release -p <package> [--target T]`; returns the release directory it writes to.
fn cargo_build(root: &Path, p: &Platform, what: &[&str]) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let env = cross_env(&cargo, p)?;
    let native = Some(p.triple) == host_triple();
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root).args(["build", "--release"]).args(what);
    if !native {
        cmd.args(["--target", p.triple]);
    }
    cmd.envs(env);
    let st = cmd.status().map_err(|e| format!("running {cargo}: {e}"))?;
    let line = format!(
        "cargo build --release {}{}",
        what.join(" "),
        if native { String::new() } else { format!(" --target {}", p.triple) }
    );
    if !st.success() {
        return Err(format!("{line} failed ({st})"));
    }
    let t = target_dir(root);
    Ok(if native { t.join("release") } else { t.join(p.triple).join("release") })
}

fn build_library(root: &Path, p: &Platform) -> Result<PathBuf, String> {
    let lib = cargo_build(root, p, &["--lib", "-p", "triwheel"])?.join(p.built);
    if !lib.is_file() {
        return Err(format!("{} was not produced", lib.display()));
    }
    Ok(lib)
}

/// The test host for `p` (validation/cross/host) into target/fmu/test-hosts/<dir>/, and for
/// win64 the test-only bcryptprimitives.dll shim that wine 8 lacks.
fn build_test_host(root: &Path, p: &Platform, out: &Path) -> Result<(), String> {
    let exe = cargo_build(root, p, &["-p", "triwheel-xhost"])?.join(p.exe);
    let dir = out.join(p.dir);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    std::fs::copy(&exe, dir.join(p.exe)).map_err(|e| format!("{}: {e}", exe.display()))?;
    if p.dir == "win64" {
        let src = root.join("validation/cross/shim/bcryptprimitives.c");
        let def = root.join("validation/cross/shim/bcryptprimitives.def");
        let dll = dir.join("bcryptprimitives.dll");
        let cc = p.cc.map(|c| c.0).unwrap_or("cc");
        let st = Command::new(cc)
            .args(["-shared", "-O2", "-o"])
            .arg(&dll)
            .arg(&src)
            .arg(&def)
            .arg("-ladvapi32")
            .status()
            .map_err(|e| format!("running {cc}: {e}"))?;
        if !st.success() {
            return Err(format!("{cc} {} failed ({st})", src.display()));
        }
    }
    Ok(())
}

struct Options {
    platforms: Vec<&'static Platform>,
    test_hosts: bool,
}

const USAGE: &str = "usage: fmu-build [--platform P[,P...]]... [--test-hosts]\n  \
    P: linux64, win64, aarch64-linux (default: all three)\n  \
    --test-hosts: also cross-build validation/cross/host for each platform into target/fmu/test-hosts/";

fn options() -> Result<Options, String> {
    let mut chosen: Vec<&'static Platform> = Vec::new();
    let mut test_hosts = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let list = if a == "--platform" {
            args.next().ok_or_else(|| format!("--platform needs a value\n{USAGE}"))?
        } else if let Some(v) = a.strip_prefix("--platform=") {
            v.to_string()
        } else if a == "--test-hosts" {
            test_hosts = true;
            continue;
        } else if a == "--help" || a == "-h" {
            return Err(USAGE.into());
        } else {
            return Err(format!("unknown argument {a:?}\n{USAGE}"));
        };
        for name in list.split(',').filter(|s| !s.is_empty()) {
            let p = PLATFORMS
                .iter()
                .find(|p| p.dir == name)
                .ok_or_else(|| format!("unknown platform {name:?}\n{USAGE}"))?;
            if !chosen.iter().any(|c| c.dir == p.dir) {
                chosen.push(p);
            }
        }
    }
    if chosen.is_empty() {
        chosen = PLATFORMS.iter().collect();
    }
    if host_triple().is_none() {
        return Err(format!(
            "packaging on {}/{} is not supported (build on Linux x86-64 or aarch64)",
            std::env::consts::OS,
            std::env::consts::ARCH
        ));
    }
    Ok(Options { platforms: chosen, test_hosts })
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
        h.push_str(&format!(
            "<h2>{title}</h2>\n<table><tr><th>Name</th><th>Type</th><th>Unit</th>{}<th>Description</th></tr>\n",
            if with_start { "<th>Default</th><th>Variability</th>" } else { "" }
        ));
        for v in table.vars.iter().filter(|v| filter(v.role)) {
            let ty = v.base.type_name();
            let start = if with_start {
                format!("<td>{}</td><td>{:?}</td>", triwheel::fmu::instance::start_text(v), v.variability)
                    .to_lowercase()
            } else {
                String::new()
            };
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

/// Builds the libraries and writes both archives; their paths, FMI 2.0's first.
fn run() -> Result<Vec<PathBuf>, String> {
    let opts = options()?;
    let root = root();
    // Check every platform's tools before the first (long) build.
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let problems: Vec<String> = opts.platforms.iter().filter_map(|p| cross_env(&cargo, p).err()).collect();
    if !problems.is_empty() {
        return Err(problems.join("\nfmu-build: "));
    }
    let mut binaries = Vec::new();
    for p in &opts.platforms {
        let lib = build_library(&root, p)?;
        binaries.push((p, std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?));
    }
    if opts.test_hosts {
        let out = target_dir(&root).join("fmu").join("test-hosts");
        for p in &opts.platforms {
            build_test_host(&root, p, &out)?;
        }
    }
    let table = Table::new();
    let ref_csv = root.join("validation/reference/default_experiment.csv");
    let reference_csv = std::fs::read(&ref_csv).map_err(|e| format!("{}: {e}", ref_csv.display()))?;
    let documentation = documentation(&table).into_bytes();
    let id = triwheel::fmi2::MODEL_IDENTIFIER;
    // One cdylib exports both symbol sets; each archive carries it under its standard's
    // platform folders, with its own modelDescription.xml from the same table.
    let fmi2 = [(triwheel::fmi2::model_description_xml()?, format!("{id}.fmu"))];
    let fmi3 = [(triwheel::fmi3::model_description_xml()?, format!("{id}-fmi3.fmu"))];
    let mut written = Vec::new();
    for ((xml, file), fmi3) in fmi2.into_iter().map(|x| (x, false)).chain(fmi3.into_iter().map(|x| (x, true))) {
        let mut entries: Vec<(String, Option<Vec<u8>>)> =
            vec![("modelDescription.xml".into(), Some(xml.into_bytes())), ("binaries/".into(), None)];
        for (p, bytes) in &binaries {
            let dir = if fmi3 { p.dir3 } else { p.dir };
            entries.push((format!("binaries/{dir}/"), None));
            entries.push((format!("binaries/{dir}/{}", p.packed), Some(bytes.clone())));
        }
        entries.extend([
            ("documentation/".into(), None),
            ("documentation/index.html".into(), Some(documentation.clone())),
            ("resources/".into(), None),
            ("extra/".into(), None),
            (format!("{REF_DIR}/"), None),
            (format!("{REF_DIR}/fmi-ls-manifest.xml"), Some(REF_MANIFEST.as_bytes().to_vec())),
            (format!("{REF_DIR}/{id}_ref.csv"), Some(reference_csv.clone())),
        ]);
        written.push(write_archive(&root, &file, &entries)?);
    }
    Ok(written)
}

/// Writes one archive into target/fmu.
fn write_archive(root: &Path, file: &str, entries: &[(String, Option<Vec<u8>>)]) -> Result<PathBuf, String> {
    let bytes = archive::stored(entries)?;
    let out_dir = target_dir(root).join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let out = out_dir.join(file);
    // Write then rename, so a concurrently running test never sees half an FMU.
    let tmp = out_dir.join(format!(".{file}.{}", std::process::id()));
    std::fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &out).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(out)
}

fn main() -> ExitCode {
    match run() {
        Ok(paths) => {
            for p in paths {
                println!("{}", p.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
