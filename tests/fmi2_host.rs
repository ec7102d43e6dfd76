//! A Rust FMI 2.0 host (libloading + the fmi-sys bindings of the standard headers) that loads
//! the built shared library as `binaries/linux64/TriWheel.so` of an unpacked FMU and drives
//! it through the C ABI, comparing against the library called directly.
//!
//! Run with `cargo test --release --test fmi2_host`: building this test also builds the
//! cdylib (`target/release/libtriwheel.so`), which is what gets loaded.

// A host calls the library's C functions and reads its pointers by nature: unsafe code
// is allowed here by name, each call under the FMI contract the test itself sets up.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;
use triwheel::fmi2::variables::{Base, Table};
use triwheel::{Params, Simulation};

const OK: fmi2Status = fmi2Status_fmi2OK;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

// ---- log capture: fmi-sys's C logger formats the message and hands it to the `log` crate
// with the instance name as target; every test uses its own instance names. ----

static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;
impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        LOG.lock().unwrap().push((r.target().to_string(), r.args().to_string()));
    }
    fn flush(&self) {}
}
static CAPTURE: Capture = Capture;

fn init_log() {
    let _ = log::set_logger(&CAPTURE);
    log::set_max_level(log::LevelFilter::Trace);
}

fn messages(instance: &str) -> Vec<String> {
    LOG.lock().unwrap().iter().filter(|(t, _)| t == instance).map(|(_, m)| m.clone()).collect()
}

fn logged(instance: &str, needle: &str) -> bool {
    messages(instance).iter().any(|m| m.contains(needle))
}

// ---- the FMU on disk ----

fn built_library() -> PathBuf {
    // target/<profile>/deps/fmi2_host-<hash> -> target/<profile>/libtriwheel.so
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().and_then(Path::parent).unwrap();
    let so = dir.join("libtriwheel.so");
    assert!(
        so.is_file(),
        "{} missing: run `cargo test --release --test fmi2_host` (it builds the cdylib)",
        so.display()
    );
    so
}

/// A fresh unpacked-FMU directory with the binary and an empty resources folder.
fn unpacked_fmu(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("triwheel fmu {tag} {}", std::process::id()));
    let bin = dir.join("binaries").join("linux64");
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    let so = bin.join("TriWheel.so");
    if !so.exists() {
        std::fs::copy(built_library(), &so).unwrap();
    }
    dir
}

fn load(tag: &str) -> (Fmi2Binding, PathBuf) {
    init_log();
    let dir = unpacked_fmu(tag);
    let b = unsafe { Fmi2Binding::new(dir.join("binaries/linux64/TriWheel.so")) }.expect("load TriWheel.so");
    (b, dir)
}

fn guid() -> CString {
    CString::new(Table::new().guid.clone()).unwrap()
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

fn resource_uri(dir: &Path) -> CString {
    let p = dir.join("resources");
    CString::new(format!("file://{}", p.display().to_string().replace(' ', "%20"))).unwrap()
}

struct Inst<'a> {
    b: &'a Fmi2Binding,
    c: fmi2Component,
    name: String,
}

impl<'a> Inst<'a> {
    fn new(b: &'a Fmi2Binding, dir: &Path, name: &str) -> Inst<'a> {
        let cb = callbacks();
        let n = CString::new(name).unwrap();
        let c = unsafe {
            b.fmi2Instantiate(
                n.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid().as_ptr(),
                resource_uri(dir).as_ptr(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate {name}: {:?}", messages(name));
        Inst { b, c, name: name.into() }
    }
    fn setup(&self, stop: Option<f64>) -> fmi2Status {
        unsafe { self.b.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    fn enter(&self) -> fmi2Status {
        unsafe { self.b.fmi2EnterInitializationMode(self.c) }
    }
    fn exit(&self) -> fmi2Status {
        unsafe { self.b.fmi2ExitInitializationMode(self.c) }
    }
    fn init(&self) {
        assert_eq!(self.setup(None), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", messages(&self.name));
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { self.b.fmi2DoStep(self.c, t, h, 1) }
    }
    fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        let vr = vr_of(name, Base::Real);
        unsafe { self.b.fmi2SetReal(self.c, &vr, 1, &v) }
    }
    fn get_real(&self, name: &str) -> f64 {
        let vr = vr_of(name, Base::Real);
        let mut v = f64::NAN;
        assert_eq!(unsafe { self.b.fmi2GetReal(self.c, &vr, 1, &mut v) }, OK, "{:?}", messages(&self.name));
        v
    }
    fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = vr_of(name, Base::Integer);
        unsafe { self.b.fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let vr = vr_of(name, Base::Boolean);
        let v: fmi2Boolean = v as fmi2Boolean;
        unsafe { self.b.fmi2SetBoolean(self.c, &vr, 1, &v) }
    }
    /// All outputs in output_table order (integers and booleans as whole numbers).
    fn outputs(&self) -> Vec<f64> {
        let t = Table::new();
        let (mut rv, mut iv, mut bv) = (Vec::new(), Vec::new(), Vec::new());
        for v in t.outputs() {
            match v.base {
                Base::Real => rv.push(v.vr),
                Base::Integer => iv.push(v.vr),
                _ => bv.push(v.vr),
            }
        }
        let mut r = vec![0.0; rv.len()];
        let mut i = vec![0; iv.len()];
        let mut b = vec![0; bv.len()];
        assert_eq!(
            unsafe { self.b.fmi2GetReal(self.c, rv.as_ptr(), rv.len(), r.as_mut_ptr()) },
            OK,
            "{:?}",
            messages(&self.name)
        );
        assert_eq!(
            unsafe { self.b.fmi2GetInteger(self.c, iv.as_ptr(), iv.len(), i.as_mut_ptr()) },
            OK,
            "{:?}",
            messages(&self.name)
        );
        assert_eq!(unsafe { self.b.fmi2GetBoolean(self.c, bv.as_ptr(), bv.len(), b.as_mut_ptr()) }, OK);
        let (mut ri, mut ii, mut bi) = (r.into_iter(), i.into_iter(), b.into_iter());
        t.outputs()
            .map(|v| match v.base {
                Base::Real => ri.next().unwrap(),
                Base::Integer => ii.next().unwrap() as f64,
                _ => bi.next().unwrap() as f64,
            })
            .collect()
    }
    /// Steps of `dt` from `t0` for `n` steps, recording the outputs after each.
    fn run(&self, t0: f64, dt: f64, n: usize) -> Vec<Vec<f64>> {
        let mut t = t0;
        let mut rec = Vec::with_capacity(n);
        for _ in 0..n {
            assert_eq!(self.step(t, dt), OK, "{:?}", messages(&self.name));
            t += dt;
            rec.push(self.outputs());
        }
        rec
    }
    /// The bytes of FMU state `s` (fmi2SerializedFMUstateSize + fmi2SerializeFMUstate).
    fn serialize(&self, s: fmi2FMUstate) -> Vec<fmi2Byte> {
        let mut size = 0;
        assert_eq!(unsafe { self.b.fmi2SerializedFMUstateSize(self.c, s, &mut size) }, OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(unsafe { self.b.fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr(), size) }, OK);
        bytes
    }
    /// Deserializes `bytes` into a new FMU state of this instance and sets it; returns the state.
    fn restore(&self, bytes: &[fmi2Byte]) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(
            unsafe { self.b.fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut s) },
            OK,
            "{:?}",
            messages(&self.name)
        );
        assert_eq!(unsafe { self.b.fmi2SetFMUstate(self.c, s) }, OK);
        s
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { self.b.fmi2FreeInstance(self.c) };
    }
}

fn vr_of(name: &str, base: Base) -> fmi2ValueReference {
    let t = Table::new();
    let v = t.vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"));
    assert_eq!(v.base, base, "{name}");
    v.vr
}

/// The same run with the library called directly (the independent path).
fn direct_run(params: &Params, dt: f64, n: usize) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(params).unwrap();
    let mut t = 0.0;
    let mut out = Vec::new();
    let mut rec = Vec::new();
    for _ in 0..n {
        t += dt;
        sim.advance_to(t).unwrap();
        sim.outputs(&mut out).unwrap();
        rec.push(out.clone());
    }
    rec
}

fn assert_bitwise(a: &[Vec<f64>], b: &[Vec<f64>]) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        for (j, (p, q)) in x.iter().zip(y).enumerate() {
            assert!(p.to_bits() == q.to_bits(), "step {k}, output {j}: {p:e} vs {q:e}");
        }
    }
}

// ---- tests ----

#[test]
fn exports_exactly_the_fmi2_functions() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(built_library())
        .output()
        .expect("nm (binutils) is needed");
    assert!(out.status.success());
    let mut names: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
        .collect();
    names.sort();
    let mut want = vec![
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    want.sort();
    assert_eq!(names, want);
}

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

#[test]
fn lifecycle_matches_the_library_bit_for_bit() {
    let (b, dir) = load("lifecycle");
    let inst = Inst::new(&b, &dir, "lifecycle");
    inst.init();
    let dt = 1e-3;
    let n = 600;
    let fmu = inst.run(0.0, dt, n);
    let lib = direct_run(&Params::default(), dt, n);
    assert_bitwise(&fmu, &lib);
    let mut t = f64::NAN;
    assert_eq!(unsafe { b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) }, OK);
    assert_eq!(t, (0..n).fold(0.0, |t, _| t + dt));
    assert_eq!(inst.get_real("time"), t);
    assert_eq!(unsafe { b.fmi2Terminate(inst.c) }, OK);
    assert_eq!(inst.outputs(), *fmu.last().unwrap(), "final values readable after fmi2Terminate");
    // Reset brings back the start: the same run again.
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_bitwise(&inst.run(0.0, dt, 50), &lib[..50]);
}

#[test]
fn wrong_states_are_refused_per_the_standard_table() {
    // Independent copy of the standard's table for the calls a host can make with valid
    // arguments: (call, states where allowed). I = instantiated, N = initialization mode,
    // C = step complete, F = step failed, T = terminated, E = error.
    type Call = fn(&Inst) -> fmi2Status;
    let calls: Vec<(&str, Call, &str)> = vec![
        ("SetDebugLogging", |i| unsafe { i.b.fmi2SetDebugLogging(i.c, 0, 0, null()) }, "INCFTE"),
        ("SetupExperiment", |i| i.setup(None), "I"),
        ("EnterInitializationMode", |i| i.enter(), "I"),
        ("ExitInitializationMode", |i| i.exit(), "N"),
        ("Terminate", |i| unsafe { i.b.fmi2Terminate(i.c) }, "CF"),
        ("Reset", |i| unsafe { i.b.fmi2Reset(i.c) }, "INCFTE"),
        (
            "GetReal(param)",
            |i| {
                let vr = vr_of("contact.k", Base::Real);
                let mut x = 0.0;
                unsafe { i.b.fmi2GetReal(i.c, &vr, 1, &mut x) }
            },
            "NCFTE",
        ),
        ("SetReal(input)", |i| i.set_real("input.body.x", 0.0), "INC"),
        (
            "GetFMUstate",
            |i| {
                let mut s = null_mut();
                let r = unsafe { i.b.fmi2GetFMUstate(i.c, &mut s) };
                unsafe { i.b.fmi2FreeFMUstate(i.c, &mut s) };
                r
            },
            "INCFTE",
        ),
        (
            "DoStep",
            |i| {
                let t = i.get_real_or("time", 0.0);
                i.step(t, 1e-3)
            },
            "C",
        ),
        ("CancelStep", |i| unsafe { i.b.fmi2CancelStep(i.c) }, ""),
        (
            "GetBooleanStatus",
            |i| {
                let mut x = 0;
                unsafe { i.b.fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2Terminated, &mut x) }
            },
            "CFT",
        ),
        (
            "GetRealStatus",
            |i| {
                let mut x = 0.0;
                unsafe { i.b.fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x) }
            },
            "CFT",
        ),
        (
            "GetDirectionalDerivative",
            |i| unsafe { i.b.fmi2GetDirectionalDerivative(i.c, null(), 0, null(), 0, null(), null_mut()) },
            "",
        ),
        ("SetRealInputDerivatives", |i| unsafe { i.b.fmi2SetRealInputDerivatives(i.c, null(), 0, null(), null()) }, ""),
        (
            "GetRealOutputDerivatives",
            |i| unsafe { i.b.fmi2GetRealOutputDerivatives(i.c, null(), 0, null(), null_mut()) },
            "",
        ),
    ];
    let (b, dir) = load("states");
    let mut n = 0;
    for state in ['I', 'N', 'C', 'F', 'T', 'E'] {
        for (name, call, allowed) in &calls {
            n += 1;
            let iname = format!("states-{n}");
            let inst = Inst::new(&b, &dir, &iname);
            drive_to(&inst, state);
            let s = call(&inst);
            if allowed.contains(state) {
                assert_ne!(s, ERROR, "{name} in state {state} must be allowed: {:?}", messages(&iname));
            } else {
                assert_eq!(s, ERROR, "{name} in state {state} must be refused");
                assert!(
                    messages(&iname).iter().any(|m| m.contains(&format!("fmi2{}", name.split('(').next().unwrap()))),
                    "{name}: message names the function: {:?}",
                    messages(&iname)
                );
            }
        }
    }
}

impl Inst<'_> {
    fn get_real_or(&self, name: &str, default: f64) -> f64 {
        let vr = vr_of(name, Base::Real);
        let mut v = default;
        unsafe { self.b.fmi2GetReal(self.c, &vr, 1, &mut v) };
        v
    }
}

/// Parameters with which the first step fails in the integrator: the adaptive method's
/// first trial step is already below its allowed minimum.
fn make_step_fail(inst: &Inst) {
    assert_eq!(inst.set_int("solver.method", 1), OK);
    assert_eq!(inst.set_real("solver.max_step", 1e-3), OK);
    assert_eq!(inst.set_real("solver.min_step", 9e-4), OK);
}

fn drive_to(inst: &Inst, state: char) {
    match state {
        'I' => {}
        'N' => {
            assert_eq!(inst.setup(None), OK);
            assert_eq!(inst.enter(), OK);
        }
        'C' => inst.init(),
        'F' => {
            make_step_fail(inst);
            inst.init();
            let mut t = 0.0;
            loop {
                match inst.step(t, 0.05) {
                    OK => t += 0.05,
                    DISCARD => break,
                    s => panic!("expected fmi2Discard, got {s}: {:?}", messages(&inst.name)),
                }
                assert!(t < 10.0, "the run did not fail");
            }
        }
        'T' => {
            inst.init();
            assert_eq!(inst.step(0.0, 1e-3), OK);
            assert_eq!(unsafe { inst.b.fmi2Terminate(inst.c) }, OK);
        }
        'E' => {
            // In its range, but not below the lower links' length: refused at initialisation.
            assert_eq!(inst.set_real("wheel.radius", 0.2), OK);
            assert_eq!(inst.setup(None), OK);
            assert_eq!(inst.enter(), OK);
            assert_eq!(inst.exit(), ERROR);
        }
        _ => unreachable!(),
    }
}

#[test]
fn integration_failure_is_a_clean_discard() {
    let (b, dir) = load("discard");
    let inst = Inst::new(&b, &dir, "discard");
    drive_to(&inst, 'F');
    let mut term = 0;
    let mut last = f64::NAN;
    unsafe {
        assert_eq!(b.fmi2GetBooleanStatus(inst.c, fmi2StatusKind_fmi2Terminated, &mut term), OK);
        assert_eq!(b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last), OK);
    }
    assert_eq!(term, 1);
    assert!(last.is_finite() && last >= 0.0);
    assert!(inst.outputs().iter().all(|v| v.is_finite()), "no NaN outputs after a failure");
    assert!(
        messages("discard").iter().any(|m| m.contains("fmi2DoStep") && m.contains("integration")),
        "{:?}",
        messages("discard")
    );
    assert_eq!(inst.step(last, 1e-3), ERROR, "no retry after the run ended");
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1e-3), OK);
}

#[test]
fn null_pointers_and_empty_calls() {
    let (b, dir) = load("null");
    unsafe {
        b.fmi2FreeInstance(null_mut());
        assert_eq!(b.fmi2DoStep(null_mut(), 0.0, 1e-3, 0), ERROR);
        assert_eq!(b.fmi2GetReal(null_mut(), null(), 0, null_mut()), ERROR);
        let cb = callbacks();
        let name = CString::new("null").unwrap();
        assert!(
            b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), null(), 0, 0)
                .is_null()
        );
        assert!(b.fmi2Instantiate(null(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), &cb, 0, 0).is_null());
        assert!(b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, null(), null(), &cb, 0, 0).is_null());
        let empty = CString::new("  ").unwrap();
        assert!(
            b.fmi2Instantiate(empty.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), &cb, 0, 0).is_null()
        );
        let me = CString::new("null-me").unwrap();
        assert!(
            b.fmi2Instantiate(me.as_ptr(), fmi2Type_fmi2ModelExchange, guid().as_ptr(), null(), &cb, 0, 0).is_null()
        );
        assert!(logged("null-me", "CoSimulation"));
        // NULL resource location is accepted.
        let c = b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), &cb, 0, 0);
        assert!(!c.is_null());
        b.fmi2FreeInstance(c);
    }
    let inst = Inst::new(&b, &dir, "null-inst");
    inst.init();
    unsafe {
        let vr = 1;
        let mut x = 0.0;
        assert_eq!(b.fmi2GetReal(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2SetReal(inst.c, null(), 0, null()), OK);
        assert_eq!(b.fmi2GetInteger(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2GetBoolean(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2GetString(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2SetString(inst.c, null(), 0, null()), OK);
        assert_eq!(b.fmi2GetReal(inst.c, null(), 1, &mut x), ERROR);
        assert_eq!(b.fmi2GetReal(inst.c, &vr, 1, null_mut()), ERROR);
        assert_eq!(b.fmi2SetReal(inst.c, &vr, 1, null()), ERROR);
        assert_eq!(b.fmi2GetFMUstate(inst.c, null_mut()), ERROR);
        assert_eq!(b.fmi2SetFMUstate(inst.c, null_mut()), ERROR);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(b.fmi2FreeFMUstate(inst.c, &mut s), OK);
        assert_eq!(b.fmi2SerializedFMUstateSize(inst.c, null_mut(), null_mut()), ERROR);
        assert_eq!(b.fmi2DeSerializeFMUstate(inst.c, null(), 10, &mut s), ERROR);
        assert_eq!(b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()), ERROR);
        assert_eq!(b.fmi2SetDebugLogging(inst.c, 1, 1, null()), ERROR);
    }
    assert!(logged("null-inst", "is NULL"));
    assert_eq!(inst.step(0.0, 1e-3), OK, "refused calls leave the instance usable");
}

#[test]
fn bad_value_references_nan_and_wrong_kinds_are_refused_and_not_taken() {
    let (b, dir) = load("badvr");
    let inst = Inst::new(&b, &dir, "badvr");
    inst.init();
    let k = inst.get_real("contact.k");
    unsafe {
        let bad = 100_000;
        let mut x = 0.0;
        assert_eq!(b.fmi2GetReal(inst.c, &bad, 1, &mut x), ERROR);
        assert_eq!(b.fmi2SetReal(inst.c, &bad, 1, &1.0), ERROR);
        let mut s = null();
        let vr0 = 0;
        assert_eq!(b.fmi2GetString(inst.c, &vr0, 1, &mut s), ERROR);
        // A batch with one bad entry takes nothing.
        let vrs = [vr_of("contact.k", Base::Real), bad];
        assert_eq!(b.fmi2SetReal(inst.c, vrs.as_ptr(), 2, [2e5, 1.0].as_ptr()), ERROR);
    }
    assert_eq!(inst.get_real("contact.k"), k);
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(inst.set_real("contact.k", v), ERROR);
        assert_eq!(inst.set_real("input.body.x", v), ERROR);
    }
    assert_eq!(inst.get_real("contact.k"), k);
    assert_eq!(inst.set_real("time", 1.0), ERROR);
    assert_eq!(inst.set_real("body.x", 1.0), ERROR);
    assert!(logged("badvr", "value reference 100000"));
    assert!(logged("badvr", "must be finite"));
    assert_eq!(inst.step(0.0, 1e-3), OK);
}

#[test]
fn parameter_rules() {
    let (b, dir) = load("params");
    // Out of its fixed range: refused at the set, naming the variable, the value and the range.
    let inst = Inst::new(&b, &dir, "params-invalid");
    assert_eq!(inst.set_real("leg[2].link[3].mass", -1.0), ERROR);
    assert!(
        logged("params-invalid", "leg[2].link[3].mass = -1.0: must be in [1e-3, 1e3]"),
        "{:?}",
        messages("params-invalid")
    );
    // In range, but breaking a rule between parameters: refused at fmi2ExitInitializationMode
    // by name.
    assert_eq!(inst.set_real("leg[2].link[3].dh.a", 0.02), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(
        logged(
            "params-invalid",
            "wheel.radius` = 0.03: must be below the lower link's length leg[2].link[3].dh.a = 0.02 m"
        ),
        "{:?}",
        messages("params-invalid")
    );
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    // Out-of-range integers are refused at the set.
    assert_eq!(inst.set_int("gait.leg_order[1]", 7), ERROR);
    drop(inst);

    let inst = Inst::new(&b, &dir, "params-run");
    inst.init();
    // Fixed after init: refused. Tunable: taken, and invalid tunable values refused.
    assert_eq!(inst.set_real("leg[1].link[1].mass", 1.0), ERROR);
    assert_eq!(inst.set_int("input.source", 1), ERROR);
    assert!(logged("params-run", "fixed parameter"));
    assert_eq!(inst.set_real("contact.k", -5.0), ERROR);
    assert!(logged("params-run", "contact.k"));
    let base = inst.run(0.0, 1e-3, 100);
    assert_eq!(inst.set_real("contact.k", 2e5), OK);
    assert_eq!(inst.get_real("contact.k"), 2e5);
    let after = inst.run(0.1, 1e-3, 100);
    let fmu: Vec<Vec<f64>> = base.into_iter().chain(after).collect();
    let mut out = Vec::new();
    // The direct library run with the same retune at the same time (the FMU's times are
    // 0.1 + k dt after the first 100 steps).
    let mut sim2 = Simulation::new(&Params::default()).unwrap();
    let mut lib2 = Vec::new();
    let mut t: f64 = 0.0;
    for k in 0..200 {
        if k == 100 {
            let mut p = *sim2.params();
            p.contact.k = 2e5;
            sim2.retune(&p).unwrap();
            t = 0.1;
        }
        t += 1e-3;
        sim2.advance_to(t.max(sim2.time())).unwrap();
        sim2.outputs(&mut out).unwrap();
        lib2.push(out.clone());
    }
    assert_bitwise(&fmu, &lib2);
}

#[test]
fn wrong_guid_is_refused_with_a_reason() {
    let (b, dir) = load("guid");
    let cb = callbacks();
    let name = CString::new("guid-wrong").unwrap();
    let g = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let c = unsafe {
        b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), resource_uri(&dir).as_ptr(), &cb, 0, 0)
    };
    assert!(c.is_null());
    assert!(logged("guid-wrong", "GUID"), "{:?}", messages("guid-wrong"));
}

#[test]
fn resource_location_forms() {
    let (b, dir) = load("resources");
    let res = dir.join("resources");
    let p = res.display().to_string();
    let enc = p.replace('%', "%25").replace(' ', "%20");
    let forms = [
        format!("file://{enc}"),
        format!("file://{enc}/"),
        format!("file:{enc}"),
        format!("file://localhost{enc}"),
        format!("file:///{}", enc.trim_start_matches('/')),
    ];
    let cb = callbacks();
    for (k, f) in forms.iter().enumerate() {
        let name = CString::new(format!("res-{k}")).unwrap();
        let uri = CString::new(f.as_str()).unwrap();
        let c = unsafe {
            b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), uri.as_ptr(), &cb, 0, 1)
        };
        assert!(!c.is_null(), "{f}");
        assert!(
            logged(&format!("res-{k}"), &format!("resource directory {p}")),
            "{f}: {:?}",
            messages(&format!("res-{k}"))
        );
        unsafe { b.fmi2FreeInstance(c) };
    }
}

#[test]
fn fmu_state_round_trips_are_bit_identical() {
    let (b, dir) = load("state");
    let inst = Inst::new(&b, &dir, "state");
    inst.init();
    let dt = 1e-3;
    inst.run(0.0, dt, 300);
    let t1 = inst.get_real("time");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let first = inst.run(t1, dt, 200);
    // In memory, same instance.
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_bitwise(&inst.run(t1, dt, 200), &first);
    // Serialized, into a fresh instance that never initialised, and after Terminate.
    let bytes = inst.serialize(s);
    let fresh = Inst::new(&b, &dir, "state-fresh");
    let mut s2 = fresh.restore(&bytes);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert!(s2.is_null());
    assert_bitwise(&fresh.run(t1, dt, 200), &first);
    assert_eq!(unsafe { b.fmi2Terminate(inst.c) }, OK);
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_bitwise(&inst.run(t1, dt, 50), &first[..50]);
    // GetFMUstate with a non-NULL state overwrites it.
    let keep = s;
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    assert_eq!(s, keep);

    // Damaged bytes: refused, and the instance carries on unchanged.
    let t2 = inst.get_real("time");
    let mut damaged = Vec::new();
    damaged.push(bytes[..bytes.len() / 2].to_vec());
    damaged.push(bytes[..bytes.len() - 1].to_vec());
    damaged.push(Vec::new());
    for pos in [0, 9, 20, bytes.len() / 2, bytes.len() - 1] {
        let mut d = bytes.clone();
        d[pos] ^= 0x10;
        damaged.push(d);
    }
    let mut longer = bytes.clone();
    longer.push(0);
    damaged.push(longer);
    for d in &damaged {
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(
            unsafe { b.fmi2DeSerializeFMUstate(inst.c, d.as_ptr(), d.len(), &mut s3) },
            ERROR,
            "{} bytes",
            d.len()
        );
        assert!(s3.is_null());
    }
    assert!(inst.get_real("time") == t2);
    let again = inst.run(t2, dt, 10);
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_bitwise(&inst.run(t2, dt, 10), &again);
    // A pointer that is not one of ours is refused, not dereferenced.
    let mut bogus = 0x1234usize as fmi2FMUstate;
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, bogus) }, ERROR);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut bogus) }, ERROR);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
}

/// ROS34PW2's dense step (its Hermite slopes) and its located contact switches survive a
/// serialized round trip: from 0.83 s, across the left leg's liftoff, the restored instance
/// continues bit for bit, and the run equals the library's.
#[test]
fn fmu_state_round_trip_with_ros34pw2() {
    let mut p = Params::default();
    p.solver.method = triwheel::params::Method::Ros34pw2;
    round_trip_after("state34", &p, |inst| assert_eq!(inst.set_int("solver.method", 3), OK), 830, 40);
}

/// The same with sliding wheels, serialized inside the left liftoff's sliding phase: the
/// sliding branch is a function of the state, so the restored instance rebuilds it and goes on
/// bit for bit.
#[test]
fn fmu_state_round_trip_while_a_wheel_slides() {
    let mut p = Params::default();
    p.solver.sliding = true;
    round_trip_after("state-slide", &p, |inst| assert_eq!(inst.set_bool("solver.sliding", true), OK), 842, 20);
}

/// Runs an instance set up by `setup` for `before` 1 ms steps (equal to the library with
/// `params`), serializes its state, runs `after` steps more, and checks that a fresh instance
/// restored from the bytes runs those steps bit for bit.
fn round_trip_after(name: &str, params: &Params, setup: impl Fn(&Inst), before: usize, after: usize) {
    let (b, dir) = load(name);
    let inst = Inst::new(&b, &dir, name);
    setup(&inst);
    inst.init();
    let dt = 1e-3;
    assert_bitwise(&inst.run(0.0, dt, before), &direct_run(params, dt, before));
    let t1 = inst.get_real("time");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let bytes = inst.serialize(s);
    let first = inst.run(t1, dt, after);
    let fresh_name = format!("{name}-fresh");
    let fresh = Inst::new(&b, &dir, &fresh_name);
    let mut s2 = fresh.restore(&bytes);
    assert_bitwise(&fresh.run(t1, dt, after), &first);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
}

#[test]
fn pose_target_inputs_match_the_library() {
    let (b, dir) = load("pose");
    let inst = Inst::new(&b, &dir, "pose");
    assert_eq!(inst.set_int("input.source", 1), OK);
    inst.init();
    let dt = 2e-3;
    let mut p = Params::default();
    p.input.source = triwheel::params::InputSource::PoseTargets;
    let mut sim = Simulation::new(&p).unwrap();
    let z0 = sim.input.filter().unwrap().u[2];
    assert_eq!(inst.get_real("input.body.z"), z0);
    let (mut t, mut out) = (0.0, Vec::new());
    for k in 0..150 {
        if k == 20 {
            assert_eq!(inst.set_real("input.body.z", z0 + 0.01), OK);
            assert_eq!(inst.set_real("input.body.roll", 0.05), OK);
            sim.input.set_target(2, z0 + 0.01, t).unwrap();
            sim.input.set_target(3, 0.05, t).unwrap();
        }
        assert_eq!(inst.step(t, dt), OK, "{:?}", messages("pose"));
        t += dt;
        sim.advance_to(t).unwrap();
        sim.outputs(&mut out).unwrap();
        assert_bitwise(&[inst.outputs()], &[out.clone()]);
    }
    // Joint-angle inputs have no effect in this source (and are still settable).
    assert_eq!(inst.set_real("input.leg[1].q[2]", 0.3), OK);
    assert_eq!(inst.step(t, dt), OK);
    t += dt;
    sim.advance_to(t).unwrap();
    sim.outputs(&mut out).unwrap();
    assert_bitwise(&[inst.outputs()], &[out]);
}

#[test]
fn stop_time_and_drifting_communication_points() {
    let (b, dir) = load("stop");
    let inst = Inst::new(&b, &dir, "stop");
    assert_eq!(inst.setup(Some(0.05)), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), OK);
    // 1/60-style drift: the host's idea of t is a few ulps off ours.
    let h = 1.0 / 60.0 / 10.0;
    let mut t_host = 0.0;
    for k in 0..3 {
        let tc = if k == 0 { 0.0 } else { t_host * (1.0 + 4.0 * f64::EPSILON) };
        assert_eq!(inst.step(tc, h), OK, "{:?}", messages("stop"));
        t_host += h;
    }
    let t = inst.get_real("time");
    assert_eq!(inst.step(t + 1e-3, 1e-3), ERROR, "a skipped interval is refused");
    assert!(logged("stop", "expected currentCommunicationPoint"));
    assert_eq!(inst.step(t, 0.0), ERROR);
    assert_eq!(inst.step(t, -1e-3), ERROR);
    assert_eq!(inst.step(t, 1.0), ERROR, "past the stop time");
    assert!(logged("stop", "stop time"));
    assert_eq!(inst.step(t, 0.05 - t + 1e-13), OK, "within tolerance of the stop time");
    assert_eq!(inst.get_real("time"), 0.05);
}

#[test]
fn logging_categories_and_escaping() {
    let (b, dir) = load("logging");
    let inst = Inst::new(&b, &dir, "logging");
    // Errors are reported with logging off; fmi2SetDebugLogging(false) silences them.
    assert_eq!(inst.set_real("contact.k", f64::NAN), ERROR);
    let n = messages("logging").len();
    assert!(n > 0);
    assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 0, 0, null()) }, OK);
    assert_eq!(inst.set_real("contact.k", f64::NAN), ERROR);
    assert_eq!(messages("logging").len(), n);
    let cat = CString::new("logEvents").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 1, 1, cats.as_ptr()) }, OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert!(logged("logging", "fmi2EnterInitializationMode"));
    let bad = CString::new("noSuchCategory").unwrap();
    let cats = [bad.as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 1, 1, cats.as_ptr()) }, ERROR);
    // A message with % and # reaches the host intact (the C logger ran printf on it).
    let name = CString::new("log 100% #1").unwrap();
    let cb = callbacks();
    let g = CString::new("{wrong}").unwrap();
    let c = unsafe { b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(messages("log 100% #1").iter().any(|m| m.contains("\"{wrong}\"")), "{:?}", messages("log 100% #1"));
    let _ = dir;
}

#[test]
fn two_instances_in_two_threads_equal_one() {
    let (b, dir) = load("threads");
    let dt = 1e-3;
    let n = 300;
    let single = {
        let inst = Inst::new(&b, &dir, "threads-single");
        inst.init();
        inst.run(0.0, dt, n)
    };
    let b = std::sync::Arc::new(b);
    let handles: Vec<_> = (0..2)
        .map(|k| {
            let b = b.clone();
            let dir = dir.clone();
            std::thread::spawn(move || {
                let inst = Inst::new(&b, &dir, &format!("threads-{k}"));
                inst.init();
                inst.run(0.0, dt, n)
            })
        })
        .collect();
    for h in handles {
        assert_bitwise(&h.join().unwrap(), &single);
    }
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
        .args(["--exact", "load_unload_child", "--ignored", "--nocapture", "--test-threads=1"])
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

// ---- a hostile host (issue 17): crafted states, bounded work, calls on freed instances ----

/// Where the pieces of a serialized FMU state are, from its documented layout (magic 8,
/// version 4, GUID length 4, GUID, payload length 8, payload, FNV-1a 64 of everything before),
/// found here independently of the FMU's reader.
struct Layout {
    payload: usize,
    n_fields: usize,
}

impl Layout {
    fn of(bytes: &[u8]) -> Layout {
        let glen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        Layout { payload: 16 + glen + 8, n_fields: Table::new().fields.len() }
    }
    fn mode(&self) -> usize {
        self.payload
    }
    fn terminated(&self) -> usize {
        self.payload + 1 + 8 + 1 + 8 + 8
    }
    /// The 9-byte (tag, value) entry of parameter `k` of the table's fields.
    fn param(&self, k: usize) -> usize {
        self.terminated() + 1 + 8 * triwheel::fmi2::variables::N_INPUTS + 9 * k
    }
    /// The simulation's 16 doubles (time first), after its presence flag.
    fn sim_state(&self) -> usize {
        self.param(self.n_fields) + 1
    }
    /// With the built-in gait: no filter, then the dense step's flag, y0 and y1.
    fn dense_y1(&self) -> usize {
        self.sim_state() + 16 * 8 + 8 + 1 + 1 + 16 * 8
    }
}

/// FNV-1a 64 written out from its definition (offset basis 0xcbf29ce484222325, prime
/// 0x100000001b3), to recompute a crafted state's checksum as an attacker would.
fn fnv1a_64(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf29ce484222325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x100000001b3))
}

fn reseal(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let sum = fnv1a_64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
}

fn put_f64(bytes: &mut [u8], at: usize, x: f64) {
    bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
}

fn get_f64(bytes: &[u8], at: usize) -> f64 {
    f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap())
}

fn field_index(name: &str) -> usize {
    Table::new().fields.iter().position(|f| f.name == name).unwrap()
}

impl Inst<'_> {
    fn state_bytes(&self) -> Vec<u8> {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { self.b.fmi2GetFMUstate(self.c, &mut s) }, OK);
        let bytes = self.serialize(s).iter().map(|&b| b as u8).collect();
        assert_eq!(unsafe { self.b.fmi2FreeFMUstate(self.c, &mut s) }, OK);
        bytes
    }
    /// fmi2DeSerializeFMUstate + fmi2SetFMUstate; the status of the first that is not OK.
    fn try_restore(&self, bytes: &[u8]) -> fmi2Status {
        let mut s: fmi2FMUstate = null_mut();
        let r =
            unsafe { self.b.fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
        if r != OK {
            assert!(s.is_null());
            return r;
        }
        let r = unsafe { self.b.fmi2SetFMUstate(self.c, s) };
        assert_eq!(unsafe { self.b.fmi2FreeFMUstate(self.c, &mut s) }, OK);
        r
    }
}

/// Defects 1 and 2: states with a recomputed checksum that no real instance can be in (mode
/// StepInProgress or Fatal, the integrator's time far behind, a Boolean 2, ...) are refused
/// with a reason, and the instance goes on exactly as before; the untouched state, resealed,
/// and a crafted but possible one are accepted (so the offsets here are right).
#[test]
fn crafted_states_with_a_recomputed_checksum_are_refused() {
    let (b, dir) = load("crafted");
    let inst = Inst::new(&b, &dir, "crafted");
    inst.init();
    inst.run(0.0, 1e-3, 1);
    let good = inst.state_bytes();
    let l = Layout::of(&good);
    assert_eq!(good[l.mode()], 2, "StepComplete");
    let t = inst.get_real("time");
    assert_eq!(get_f64(&good, l.sim_state()), t);
    let k_at = l.param(field_index("contact.k")) + 1;
    assert_eq!(get_f64(&good, k_at), 1e5);
    let y1 = get_f64(&good, l.dense_y1());
    assert!(y1 >= t && y1 < t + 5e-3, "dense step end {y1} at t = {t}");

    let craft = |f: &dyn Fn(&mut Vec<u8>)| {
        let mut c = good.clone();
        f(&mut c);
        reseal(&mut c);
        c
    };
    let refused: Vec<(&str, Vec<u8>, &str)> = vec![
        ("mode StepInProgress", craft(&|c| c[l.mode()] = 3), "StepInProgress"),
        ("mode StepCanceled", craft(&|c| c[l.mode()] = 5), "StepCanceled"),
        ("mode Fatal", craft(&|c| c[l.mode()] = 8), "Fatal"),
        ("mode 200", craft(&|c| c[l.mode()] = 200), "state-machine"),
        ("terminated = 2", craft(&|c| c[l.terminated()] = 2), "terminated flag"),
        ("terminated in StepComplete", craft(&|c| c[l.terminated()] = 1), "terminated flag"),
        ("time -65627 s", craft(&|c| put_f64(c, l.sim_state(), -65627.0)), "simulation time"),
        ("dense step ending at -65627 s", craft(&|c| put_f64(c, l.dense_y1(), -65627.0)), "last step's end"),
        ("dense step ending 1000 s ahead", craft(&|c| put_f64(c, l.dense_y1(), t + 1000.0)), "last step's end"),
        ("position 1e300 m", craft(&|c| put_f64(c, l.sim_state() + 8, 1e300)), "platform position"),
        ("speed 1e6 m/s", craft(&|c| put_f64(c, l.sim_state() + 8 * 11, 1e6)), "speed"),
        ("quaternion of norm 2", craft(&|c| put_f64(c, l.sim_state() + 8 * 4, 2.0)), "quaternion"),
        ("NaN work", craft(&|c| put_f64(c, l.sim_state() + 8 * 15, f64::NAN)), "not finite"),
        ("contact.k = 1e12", craft(&|c| put_f64(c, k_at, 1e12)), "contact.k"),
        (
            "Boolean parameter 2",
            craft(&|c| c[l.param(field_index("contact.no_adhesion")) + 1] = 2),
            "contact.no_adhesion",
        ),
    ];
    let reference = {
        let s = inst.state_bytes();
        let r = inst.run(t, 1e-3, 5);
        assert_eq!(inst.try_restore(&s), OK);
        r
    };
    for (what, bytes, needle) in &refused {
        let before = messages("crafted").len();
        assert_eq!(inst.try_restore(bytes), ERROR, "{what} accepted: {:?}", &messages("crafted")[before..]);
        let new = &messages("crafted")[before..];
        assert!(new.iter().any(|m| m.contains(needle)), "{what}: {new:?}");
        assert_eq!(inst.get_real("time"), t, "{what}");
    }
    // The instance is unchanged: it steps as it did, Reset and FreeInstance work.
    assert_bitwise(&inst.run(t, 1e-3, 5), &reference);
    // Accepted: the same bytes resealed, and a different but possible ground stiffness.
    let mut same = good.clone();
    reseal(&mut same);
    assert_eq!(same, good);
    assert_eq!(inst.try_restore(&same), OK);
    assert_eq!(inst.try_restore(&craft(&|c| put_f64(c, k_at, 2e5))), OK, "{:?}", messages("crafted"));
    assert_eq!(inst.get_real("contact.k"), 2e5);
    assert_eq!(inst.step(t, 1e-3), OK);
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
}

/// Defect 1's other half and defect 9's freed instance: fmi2FreeInstance is accepted in every
/// state without complaint, and a call on a freed instance is refused instead of running.
#[test]
fn free_instance_in_every_state_and_nothing_after_it() {
    let (b, dir) = load("free");
    for (k, state) in ['I', 'N', 'C', 'F', 'T', 'E'].into_iter().enumerate() {
        let name = format!("free-{k}");
        let inst = Inst::new(&b, &dir, &name);
        drive_to(&inst, state);
        assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 1, 0, null()) }, OK);
        let c = inst.c;
        std::mem::forget(inst);
        unsafe { b.fmi2FreeInstance(c) };
        assert!(!messages(&name).iter().any(|m| m.contains("not allowed")), "{state}: {:?}", messages(&name));
        assert!(logged(&name, "fmi2FreeInstance (state"), "{state}: {:?}", messages(&name));
        // Freed: refused (fmi2Error, nothing logged: there is no logger any more), and a second
        // free is harmless.
        let before = messages(&name).len();
        assert_eq!(unsafe { b.fmi2DoStep(c, 0.0, 1e-3, 1) }, ERROR);
        assert_eq!(unsafe { b.fmi2Reset(c) }, ERROR);
        unsafe { b.fmi2FreeInstance(c) };
        assert_eq!(messages(&name).len(), before);
    }
}

/// Defect 4 and the cap on work per fmi2DoStep: a fixed step below 1e-7 s is refused when set;
/// RK4 steps that would exceed the cap end in fmi2Discard before any work, naming
/// solver.fixed_step; an adaptive method that would take more than the cap stops there with
/// fmi2Discard naming the cap; both leave an instance that can be reset and run again.
#[test]
fn fixed_step_bound_and_the_cap_on_work_per_step() {
    let (b, dir) = load("cap");
    let inst = Inst::new(&b, &dir, "cap-rk4");
    assert_eq!(inst.set_real("solver.fixed_step", 1e-9), ERROR);
    assert!(logged("cap-rk4", "solver.fixed_step = 1e-9: must be in [1e-7"), "{:?}", messages("cap-rk4"));
    assert_eq!(inst.set_int("solver.method", 2), OK);
    assert_eq!(inst.set_real("solver.fixed_step", 1e-7), OK);
    inst.init();
    // 1 s of 1e-7 s steps is 1e7 RK4 steps, 4e7 evaluations: over the cap of 2e6.
    assert_eq!(inst.step(0.0, 1.0), DISCARD);
    assert!(
        logged("cap-rk4", "needs 1e7 RK4 steps of solver.fixed_step = 1e-7 s, over the cap of 2000000"),
        "{:?}",
        messages("cap-rk4")
    );
    let mut terminated = 0;
    assert_eq!(unsafe { b.fmi2GetBooleanStatus(inst.c, fmi2StatusKind_fmi2Terminated, &mut terminated) }, OK);
    assert_eq!(terminated, 1);
    assert_eq!(inst.get_real("time"), 0.0);
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1e-3), OK);

    // Dormand-Prince held to 1e-7 s steps: 1 s would be 1e7 steps of 6 evaluations.
    let inst = Inst::new(&b, &dir, "cap-dopri");
    assert_eq!(inst.set_int("solver.method", 1), OK);
    assert_eq!(inst.set_real("solver.max_step", 1e-7), OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1.0), DISCARD, "{:?}", messages("cap-dopri"));
    assert!(
        logged("cap-dopri", "over the cap of 2000000 evaluations of the dynamics per fmi2DoStep"),
        "{:?}",
        messages("cap-dopri")
    );
    assert!(logged("cap-dopri", "solver.max_step = 1e-7"), "{:?}", messages("cap-dopri"));
    let t = inst.get_real("time");
    assert_eq!(t, 0.0, "the state stays at the start of the refused step");
    let outs = inst.outputs();
    assert!(outs.iter().all(|v| v.is_finite()));
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
}

/// Defect 6's Booleans and inputs: an fmi2Boolean other than 0 or 1, and inputs far out of
/// range, are refused at the set, naming the variable and the rule; a cross-parameter rule
/// fails fmi2ExitInitializationMode naming the parameter.
#[test]
fn booleans_inputs_and_init_failures_name_the_culprit() {
    let (b, dir) = load("culprit");
    let inst = Inst::new(&b, &dir, "culprit");
    let vr = vr_of("solver.settle", Base::Boolean);
    for v in [2, -1] {
        assert_eq!(unsafe { b.fmi2SetBoolean(inst.c, &vr, 1, &v) }, ERROR);
    }
    assert!(logged("culprit", "solver.settle = 2: an fmi2Boolean must be 0"), "{:?}", messages("culprit"));
    assert_eq!(inst.set_real("input.body.x", 1e5), ERROR);
    assert_eq!(inst.set_real("input.leg[1].q[2]", 1e30), ERROR);
    assert!(logged("culprit", "input.leg[1].q[2] = 1e30: must be in"), "{:?}", messages("culprit"));
    assert_eq!(inst.set_real("contact.k", 0.0), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), fmi2Status_fmi2Warning);
    assert!(logged("culprit", "contact.k` = 0: there is no ground force"), "{:?}", messages("culprit"));
    // A gait the legs cannot reach: the failure names the parameters it comes from.
    let inst = Inst::new(&b, &dir, "culprit-reach");
    assert_eq!(inst.set_real("gait.stance_radius", 0.9), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(logged("culprit-reach", "gait.stance_radius"), "{:?}", messages("culprit-reach"));
    // A pose target in range but out of the legs' reach: the step that fails names the inputs.
    let inst = Inst::new(&b, &dir, "culprit-input");
    assert_eq!(inst.set_int("input.source", 1), OK);
    assert_eq!(inst.set_real("input.body.z", 50.0), OK);
    inst.init();
    let mut t = 0.0;
    let status = loop {
        let s = inst.step(t, 1e-2);
        if s != OK || t > 5.0 {
            break s;
        }
        t += 1e-2;
    };
    assert_eq!(status, ERROR, "{:?}", messages("culprit-input"));
    assert!(
        logged("culprit-input", "cannot reach target") && logged("culprit-input", "input.body.{x,y,z,roll,pitch,yaw}"),
        "{:?}",
        messages("culprit-input")
    );
}

/// Runs the ignored test `child` of this binary in a child process (with `env` set), so that a
/// crash or an abort is this test's failure and not the end of the run, and returns its stdout.
/// A child that does not finish within `watchdog` is killed and fails the test (it hangs).
fn run_child(child: &str, env: (&str, &str), watchdog: std::time::Duration) -> String {
    let mut proc = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", child, "--ignored", "--nocapture", "--test-threads=1"])
        .env(env.0, env.1)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(s) = proc.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > watchdog {
            let _ = proc.kill();
            panic!("{child}: no answer within {watchdog:?}: a call hangs");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    let out = proc.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(status.success(), "{child} failed ({status:?}):\n{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    stdout
}

/// The instance as the host's model sees it: the state of the standard's table and what the
/// host has done that decides the next results.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Expected {
    /// I, N, C, F, T or E as in `wrong_states_are_refused_per_the_standard_table`.
    mode: char,
    time: f64,
    terminated: bool,
    /// RK4 with 1e-7 s steps: a 1 s step is over the cap (fmi2Discard before any work).
    rk4: bool,
    /// wheel.radius = 0.2: fmi2ExitInitializationMode fails (rule between parameters).
    bad: bool,
}

impl Expected {
    fn fresh() -> Expected {
        Expected { mode: 'I', time: 0.0, terminated: false, rk4: false, bad: false }
    }
}

/// The standard's table (section 4.2.4) for the calls the random host makes, written out
/// independently of the FMU's: the states each may be called in.
fn legal_in(call: &str) -> &'static str {
    match call {
        "SetupExperiment" | "EnterInitializationMode" => "I",
        "ExitInitializationMode" => "N",
        "DoStep" => "C",
        "Terminate" => "CF",
        "Reset"
        | "SetDebugLogging"
        | "GetFMUstate"
        | "SetFMUstate"
        | "FreeFMUstate"
        | "SerializeFMUstate"
        | "DeSerializeFMUstate" => "INCFTE",
        "GetReal" | "GetDirectionalDerivative" => "NCFTE",
        "SetReal(input or tunable)" => "INC",
        "SetReal(fixed)" | "SetInteger(fixed)" => "IN",
        "GetStatus" => "CFT",
        "CancelStep" => "",
        _ => panic!("{call}"),
    }
}

/// Random legal and illegal FMI calls on a few instances, each result compared with the
/// standard's table and the host's model of the instance (`Expected`): an illegal call is
/// fmi2Error and changes nothing; a legal one does what the standard says; no output is NaN
/// after an OK; FMU states restore the model they were taken in.
#[test]
#[ignore = "spawned by hostile_host_random_call_sequences"]
fn hostile_random_sequences_child() {
    use rand::{Rng, SeedableRng};
    let Ok(n) = std::env::var("TRIWHEEL_HOSTILE_CALLS") else { return };
    let n: usize = n.parse().unwrap();
    let (b, dir) = load("hostile");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    let (calls, refused, mut instances) = (std::cell::Cell::new(0usize), std::cell::Cell::new(0usize), 0usize);
    let out_vrs: Vec<u32> = Table::new().outputs().filter(|v| v.base == Base::Real).map(|v| v.vr).collect();
    while calls.get() < n {
        instances += 1;
        let name = format!("hostile-{instances}");
        let inst = Inst::new(&b, &dir, &name);
        let mut e = Expected::fresh();
        let mut saved: Vec<(fmi2FMUstate, Expected)> = Vec::new();
        for _ in 0..rng.random_range(50..400) {
            let action = rng.random_range(0..20);
            let call = |name: &str, status: fmi2Status, want_if_legal: fmi2Status, e: &Expected| -> bool {
                calls.set(calls.get() + 1);
                let legal = legal_in(name).contains(e.mode);
                if !legal {
                    refused.set(refused.get() + 1);
                }
                let want = if legal { want_if_legal } else { ERROR };
                assert_eq!(status, want, "call {}: {name} in {e:?}: {:?}", calls.get(), messages(&inst.name).last());
                legal
            };
            match action {
                0 => {
                    if call("SetupExperiment", inst.setup(None), OK, &e) {
                        e.time = 0.0;
                    }
                }
                1 => {
                    if call("EnterInitializationMode", inst.enter(), OK, &e) {
                        e.mode = 'N';
                    }
                }
                2 => {
                    let want = if e.bad { ERROR } else { OK };
                    if call("ExitInitializationMode", inst.exit(), want, &e) {
                        e.mode = if e.bad { 'E' } else { 'C' };
                    }
                }
                3..=5 => {
                    let h = if e.rk4 { 1.0 } else { 1e-3 };
                    let want = if e.rk4 { DISCARD } else { OK };
                    if call("DoStep", inst.step(e.time, h), want, &e) {
                        if e.rk4 {
                            e.mode = 'F';
                            e.terminated = true;
                        } else {
                            e.time += h;
                        }
                    }
                }
                6 => {
                    // A communication point that is not the current time: refused in any state.
                    calls.set(calls.get() + 1);
                    assert_eq!(inst.step(e.time + 0.5, 1e-3), ERROR);
                }
                7 => {
                    if call("Terminate", unsafe { b.fmi2Terminate(inst.c) }, OK, &e) {
                        e.mode = 'T';
                    }
                }
                8 => {
                    if call("Reset", unsafe { b.fmi2Reset(inst.c) }, OK, &e) {
                        e = Expected::fresh();
                    }
                }
                9 => {
                    // Outputs: computable once the parameters are valid, and then finite.
                    let mut v = vec![f64::NAN; out_vrs.len()];
                    let st = unsafe { b.fmi2GetReal(inst.c, out_vrs.as_ptr(), out_vrs.len(), v.as_mut_ptr()) };
                    let want = if e.bad { ERROR } else { OK };
                    if call("GetReal", st, want, &e) && st == OK {
                        assert!(v.iter().all(|x| x.is_finite()), "call {}: NaN after OK in {e:?}", calls.get());
                        if "CFT".contains(e.mode) {
                            assert_eq!(inst.get_real("time"), e.time, "{e:?}");
                        }
                    }
                }
                10 => {
                    let k = [1.2e5, 0.8e5][rng.random_range(0..2)];
                    call("SetReal(input or tunable)", inst.set_real("contact.k", k), OK, &e);
                    calls.set(calls.get() + 1);
                    assert_eq!(inst.set_real("contact.k", 1e13), ERROR, "out of range in {e:?}");
                }
                11 => {
                    call("SetReal(fixed)", inst.set_real("platform.mass", 3.1), OK, &e);
                }
                12 => {
                    if rng.random_range(0..4) == 0 {
                        if call("SetReal(fixed)", inst.set_real("wheel.radius", 0.2), OK, &e) {
                            e.bad = true;
                        }
                    } else if call("SetInteger(fixed)", inst.set_int("solver.method", 2), OK, &e) {
                        call("SetReal(fixed)", inst.set_real("solver.fixed_step", 1e-7), OK, &e);
                        e.rk4 = true;
                    }
                }
                13 => {
                    let mut s: fmi2FMUstate = null_mut();
                    if call("GetFMUstate", unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK, &e) {
                        saved.push((s, e));
                    }
                    if saved.len() > 4 {
                        let (mut s, _) = saved.remove(0);
                        call("FreeFMUstate", unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK, &e);
                    }
                }
                14 | 15 if !saved.is_empty() => {
                    let k = rng.random_range(0..saved.len());
                    let (s, se) = saved[k];
                    if action == 15 {
                        // Through bytes, into a new state of this instance.
                        let bytes = inst.serialize(s);
                        calls.set(calls.get() + 2);
                        let mut s2: fmi2FMUstate = null_mut();
                        call(
                            "DeSerializeFMUstate",
                            unsafe { b.fmi2DeSerializeFMUstate(inst.c, bytes.as_ptr(), bytes.len(), &mut s2) },
                            OK,
                            &e,
                        );
                        saved.push((s2, se));
                    }
                    if call("SetFMUstate", unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK, &e) {
                        e = se;
                    }
                }
                16 => {
                    call("CancelStep", unsafe { b.fmi2CancelStep(inst.c) }, ERROR, &e);
                }
                17 => {
                    let mut x = -1;
                    if call(
                        "GetStatus",
                        unsafe { b.fmi2GetBooleanStatus(inst.c, fmi2StatusKind_fmi2Terminated, &mut x) },
                        OK,
                        &e,
                    ) {
                        assert_eq!(x, e.terminated as i32, "{e:?}");
                    }
                    let mut t = f64::NAN;
                    if call(
                        "GetStatus",
                        unsafe { b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
                        OK,
                        &e,
                    ) {
                        assert_eq!(t, e.time, "{e:?}");
                    }
                }
                18 => {
                    call(
                        "SetDebugLogging",
                        unsafe { b.fmi2SetDebugLogging(inst.c, rng.random_range(0..2), 0, null()) },
                        OK,
                        &e,
                    );
                }
                _ => {
                    call(
                        "GetDirectionalDerivative",
                        unsafe { b.fmi2GetDirectionalDerivative(inst.c, null(), 0, null(), 0, null(), null_mut()) },
                        ERROR,
                        &e,
                    );
                }
            }
        }
        // Freed in whatever state it is in, with its states still alive (freed with it).
        drop(inst);
    }
    println!("HOSTILE CALLS {} REFUSED {} INSTANCES {instances}", calls.get(), refused.get());
}

#[test]
fn hostile_host_random_call_sequences() {
    let out = run_child(
        "hostile_random_sequences_child",
        ("TRIWHEEL_HOSTILE_CALLS", "20000"),
        std::time::Duration::from_secs(900),
    );
    let at = out.find("HOSTILE CALLS").unwrap_or_else(|| panic!("{out}"));
    let line = out[at..].lines().next().unwrap();
    let nums: Vec<usize> = line.split_whitespace().filter_map(|w| w.parse().ok()).collect();
    assert!(nums[0] >= 10_000 && nums[1] >= 1000, "{line}");
}

/// States from instances in every state a state can be taken in (instantiated, initialising,
/// walking, mid-swing with RK4 and with external joint targets, failed, terminated, error),
/// damaged at random: a changed byte without a new checksum must be refused; one with a
/// recomputed checksum may be accepted only as a state the instance can go on from (its next
/// step returns, an OK step has finite outputs, Reset works), and a refused one changes nothing.
#[test]
#[ignore = "spawned by hostile_host_corrupted_and_crafted_states"]
fn hostile_states_child() {
    use rand::{Rng, SeedableRng};
    let Ok(n) = std::env::var("TRIWHEEL_HOSTILE_STATES") else { return };
    let n: usize = n.parse().unwrap();
    let (b, dir) = load("hostile-states");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1017);
    // Sources: (set-up, steps of 1 ms to take).
    type Source = (char, usize, fn(&Inst));
    let sources: Vec<Source> = vec![
        ('I', 0, |_| {}),
        ('N', 0, |_| {}),
        ('C', 1, |_| {}),
        ('C', 900, |_| {}),
        ('C', 3, |i| {
            assert_eq!(i.set_int("solver.method", 2), OK);
        }),
        ('C', 3, |i| {
            assert_eq!(i.set_int("input.source", 2), OK);
            assert_eq!(i.set_real("input.leg[1].q[2]", 0.1), OK);
        }),
        ('F', 0, |_| {}),
        ('T', 0, |_| {}),
        ('E', 0, |_| {}),
    ];
    let mut states = Vec::new();
    for (k, (mode, steps, setup)) in sources.iter().enumerate() {
        let inst = Inst::new(&b, &dir, &format!("source-{k}"));
        setup(&inst);
        drive_to(&inst, *mode);
        for j in 0..*steps {
            assert_eq!(inst.step(j as f64 * 1e-3, 1e-3), OK);
        }
        states.push(inst.state_bytes());
    }
    let target = Inst::new(&b, &dir, "target");
    target.init();
    let probe = |inst: &Inst| -> Vec<f64> { inst.outputs() };
    let reference = probe(&target);
    let (mut accepted, mut refused_sealed, mut refused_unsealed) = (0, 0, 0);
    for it in 0..n {
        let src = &states[it % states.len()];
        let mut bytes = src.clone();
        let l = Layout::of(&bytes);
        let sealed = it % 2 == 1;
        // Mostly the payload (where a crafted state does its damage), sometimes the header.
        let pos = if rng.random_range(0..8) == 0 {
            rng.random_range(0..bytes.len() - 8)
        } else {
            rng.random_range(l.payload..bytes.len() - 8)
        };
        let old = bytes[pos];
        let mut new = rng.random::<u8>();
        if new == old {
            new ^= 1 << rng.random_range(0..8);
        }
        bytes[pos] = new;
        if sealed {
            reseal(&mut bytes);
        }
        let st = target.try_restore(&bytes);
        if !sealed {
            assert_eq!(st, ERROR, "iteration {it}: a changed byte at {pos} without a new checksum was accepted");
            refused_unsealed += 1;
        } else if st == OK {
            accepted += 1;
            // Whatever it is, the instance goes on: its next step returns with a status, an OK
            // step has finite outputs, and Reset brings it back.
            let mut t = f64::NAN;
            let has_time =
                unsafe { b.fmi2GetRealStatus(target.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) } == OK;
            if has_time {
                let s = target.step(t, 1e-3);
                assert!([OK, DISCARD, ERROR].contains(&s), "iteration {it}: status {s}");
                if s == OK {
                    assert!(target.outputs().iter().all(|v| v.is_finite()), "iteration {it}: NaN after an OK step");
                }
            }
            assert_eq!(unsafe { b.fmi2Reset(target.c) }, OK, "iteration {it}");
            target.init();
        } else {
            assert_eq!(st, ERROR);
            refused_sealed += 1;
            // Unchanged: the same outputs as before.
            assert_bitwise(&[probe(&target)], std::slice::from_ref(&reference));
        }
    }
    println!("HOSTILE STATES {n} ACCEPTED {accepted} REFUSED {refused_sealed} UNSEALED {refused_unsealed}");
}

#[test]
fn hostile_host_corrupted_and_crafted_states() {
    let out =
        run_child("hostile_states_child", ("TRIWHEEL_HOSTILE_STATES", "10000"), std::time::Duration::from_secs(900));
    let at = out.find("HOSTILE STATES").unwrap_or_else(|| panic!("{out}"));
    let line = out[at..].lines().next().unwrap();
    let nums: Vec<usize> = line.split_whitespace().filter_map(|w| w.parse().ok()).collect();
    // Both outcomes of a sealed change occur (else the damage missed what matters), and every
    // unsealed one was counted.
    assert!(nums[0] == 10_000 && nums[1] > 0 && nums[2] > 0 && nums[3] == 5000, "{line}");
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
