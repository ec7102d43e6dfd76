//! The shared library as a binary: it exports exactly the FMI 2.0 Co-Simulation functions,
//! reports its platform and version, carries a modelDescription that is valid, matches its GUID
//! and start values and declares the ranges it enforces, and survives 2000 load/unload cycles
//! with flat resident memory (in a child process, so the cycles are this test's alone).

use crate::host::*;
use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString};
use std::ptr::null;
use triwheel::fmu::variables::{Base, Table};

// Which symbols the library exports (exactly FMI 2.0 Co-Simulation and all of FMI 3.0) is
// `tests/exported_symbols.rs`, from the standards' headers.

#[test]
fn platform_and_version() {
    let (b, _) = load("version");
    unsafe {
        assert_eq!(CStr::from_ptr(b.fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(CStr::from_ptr(b.fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn model_description_is_valid_and_matches_the_binary() {
    let xml = triwheel::fmi2::model_description_xml().unwrap();
    let md = model_description::ModelDescription::from_xml(&xml).unwrap();
    assert_eq!(md.check(), Ok(()));
    assert_eq!(md.guid, Table::new().guid);
    // Every start value in the XML is what a fresh instance reports in initialisation mode.
    let (b, dir) = load("starts");
    let inst = Inst::new(&b, &dir, "starts");
    assert_eq!(inst.enter(), OK);
    for v in &md.model_variables {
        unsafe {
            match &v.kind {
                model_description::VariableType::Real { start: Some(s), .. } => {
                    let mut x = 0.0;
                    assert_eq!(b.fmi2GetReal(inst.c, &v.value_reference, 1, &mut x), OK);
                    assert_eq!(x.to_bits(), s.to_bits(), "{}", v.name);
                }
                model_description::VariableType::Integer { start: Some(s), .. } => {
                    let mut x = 0;
                    assert_eq!(b.fmi2GetInteger(inst.c, &v.value_reference, 1, &mut x), OK);
                    assert_eq!(x, *s, "{}", v.name);
                }
                model_description::VariableType::Boolean { start: Some(s) } => {
                    let mut x = 0;
                    assert_eq!(b.fmi2GetBoolean(inst.c, &v.value_reference, 1, &mut x), OK);
                    assert_eq!(x != 0, *s, "{}", v.name);
                }
                _ => {}
            }
        }
    }
}

/// Defects 6 and 8 in the modelDescription: every Real parameter and input declares its fixed
/// range as min/max, each start value lies in it, the binary refuses a value just outside and
/// takes the bound itself; gait.swing_leg is a discrete Integer read with fmi2GetInteger.
#[test]
fn ranges_in_the_model_description_are_the_ones_enforced() {
    use model_description::{Causality, Variability, VariableType};
    let xml = triwheel::fmi2::model_description_xml().unwrap();
    let md = model_description::ModelDescription::from_xml(&xml).unwrap();
    let (b, dir) = load("ranges");
    let inst = Inst::new(&b, &dir, "ranges");
    let mut checked = 0;
    for v in &md.model_variables {
        let VariableType::Real { start, min, max, .. } = &v.kind else { continue };
        if !matches!(v.causality, Some(Causality::Parameter) | Some(Causality::Input)) {
            continue;
        }
        let (Some(lo), Some(hi), Some(s)) = (*min, *max, *start) else { panic!("{} has no min/max", v.name) };
        assert!(lo <= s && s <= hi, "{}: start {s} outside [{lo}, {hi}]", v.name);
        let vr = v.value_reference;
        for (x, want) in [
            (hi, OK),
            (lo, OK),
            (hi + hi.abs().max(1e-300) * 1e-6 + f64::MIN_POSITIVE, ERROR),
            (lo - lo.abs().max(1e-300) * 1e-6 - f64::MIN_POSITIVE, ERROR),
        ] {
            assert_eq!(unsafe { b.fmi2SetReal(inst.c, &vr, 1, &x) }, want, "{} = {x:e}", v.name);
        }
        assert_eq!(unsafe { b.fmi2SetReal(inst.c, &vr, 1, &s) }, OK);
        checked += 1;
    }
    assert!(checked > 150, "{checked}");
    let sl = md.model_variables.iter().find(|v| v.name == "gait.swing_leg").unwrap();
    assert!(matches!(sl.kind, VariableType::Integer { .. }) && sl.variability == Some(Variability::Discrete), "{sl:?}");
    inst.init();
    assert_eq!(inst.step(0.0, 1.0), OK);
    let mut leg = -1;
    assert_eq!(unsafe { b.fmi2GetInteger(inst.c, &vr_of("gait.swing_leg", Base::Integer), 1, &mut leg) }, OK);
    // At t = 1 s the first swing of the default plan (leg 2, 0.85..1.05 s) is under way.
    assert_eq!(leg, 2);
}

/// Resident set size of this process, kB (Linux /proc).
fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines()
        .find(|l| l.starts_with("VmRSS:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap()
}

/// The child side of `load_unload_cycles`: only does work when spawned by it.
#[test]
#[ignore = "spawned by load_unload_cycles"]
fn load_unload_child() {
    let Ok(n) = std::env::var("TRIWHEEL_FMI2_CYCLES") else { return };
    let n: usize = n.parse().unwrap();
    let dir = unpacked_fmu("cycles");
    let so = dir.join("binaries/linux64/TriWheel.so");
    let g = guid();
    let cb = callbacks();
    let name = CString::new("cycle").unwrap();
    let mut rss_warm = 0;
    for k in 0..n {
        if k == n / 10 {
            rss_warm = rss_kib();
        }
        let b = unsafe { Fmi2Binding::new(&so) }.unwrap_or_else(|e| panic!("cycle {k}: {e}"));
        unsafe {
            let c = b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0);
            assert!(!c.is_null());
            if k % 100 == 0 {
                assert_eq!(b.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(b.fmi2EnterInitializationMode(c), OK);
                assert_eq!(b.fmi2ExitInitializationMode(c), OK);
                assert_eq!(b.fmi2DoStep(c, 0.0, 1e-3, 1), OK);
            }
            b.fmi2FreeInstance(c);
        }
        drop(b);
    }
    println!("CYCLES DONE {n} RSS {rss_warm} {}", rss_kib());
}

#[test]
fn load_unload_cycles() {
    let n = 2000;
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "binary::load_unload_child", "--ignored", "--nocapture", "--test-threads=1"])
        .env("TRIWHEEL_FMI2_CYCLES", n.to_string())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains(&format!("CYCLES DONE {n}")),
        "child failed: {:?}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    // Resident memory after the first tenth of the cycles and at the end: flat (a leak of one
    // instance, 1 kB, per cycle would be 1.8 MB here).
    let at = stdout.find("RSS").unwrap();
    let rss: Vec<u64> =
        stdout[at..].lines().next().unwrap().split_whitespace().filter_map(|w| w.parse().ok()).collect();
    assert!(
        rss[1] < rss[0] + 1024,
        "RSS grew from {} kB to {} kB over {} load/unload cycles",
        rss[0],
        rss[1],
        n - n / 10
    );
}
