//! A Rust host of the FMI 3.0 C ABI (issue 31): the library loaded with libloading and driven
//! through fmi-sys's function types (the standard's headers), as a C host would. The life
//! cycle, the refusals (wrong instantiation token, event mode, wrong nValues, booleans that are
//! no booleans, a function of another interface), FMU states bit for bit and damaged ones
//! refused, a discarded step rolled back, and random call sequences against an independent
//! copy of the state table.

#![allow(unsafe_code)]

use fmi_sys::fmi3 as sys;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;
use triwheel::fmu::variables::{Table, Typed};

static LOG: Mutex<Vec<(usize, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn log(env: *mut c_void, _status: sys::fmi3Status, _cat: *const c_char, msg: *const c_char) {
    // SAFETY: the FMU passes NUL-terminated strings that live for the call.
    let m = unsafe { CStr::from_ptr(msg) }.to_string_lossy().into_owned();
    LOG.lock().unwrap_or_else(|e| e.into_inner()).push((env as usize, m));
}

fn logged(env: usize, needle: &str) -> bool {
    LOG.lock().unwrap().iter().any(|(e, m)| *e == env && m.contains(needle))
}

fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().and_then(Path::parent).unwrap().join("libtriwheel.so");
    assert!(so.is_file(), "{} missing: build the cdylib first (cargo build --release)", so.display());
    so
}

/// The functions this host calls, resolved once.
struct Fmu {
    _lib: libloading::Library,
    instantiate: sys::fmi3InstantiateCoSimulationTYPE,
    instantiate_me: sys::fmi3InstantiateModelExchangeTYPE,
    free: sys::fmi3FreeInstanceTYPE,
    enter_init: sys::fmi3EnterInitializationModeTYPE,
    exit_init: sys::fmi3ExitInitializationModeTYPE,
    do_step: sys::fmi3DoStepTYPE,
    terminate: sys::fmi3TerminateTYPE,
    reset: sys::fmi3ResetTYPE,
    get_f64: sys::fmi3GetFloat64TYPE,
    set_f64: sys::fmi3SetFloat64TYPE,
    get_i64: sys::fmi3GetInt64TYPE,
    set_i64: sys::fmi3SetInt64TYPE,
    get_f32: sys::fmi3GetFloat32TYPE,
    set_bool: sys::fmi3SetBooleanTYPE,
    get_state: sys::fmi3GetFMUStateTYPE,
    set_state: sys::fmi3SetFMUStateTYPE,
    free_state: sys::fmi3FreeFMUStateTYPE,
    state_size: sys::fmi3SerializedFMUStateSizeTYPE,
    serialize: sys::fmi3SerializeFMUStateTYPE,
    deserialize: sys::fmi3DeserializeFMUStateTYPE,
    enter_event_mode: sys::fmi3EnterEventModeTYPE,
    get_derivatives: sys::fmi3GetContinuousStateDerivativesTYPE,
}

macro_rules! sym {
    ($lib:expr, $name:literal) => {
        // SAFETY: the symbol is the standard's function, whose type fmi-sys gives (checked
        // against our declarations at compile time in src/fmi3/ffi/abi_checks.rs).
        unsafe { *$lib.get(concat!($name, "\0").as_bytes()).expect($name) }
    };
}

impl Fmu {
    fn load() -> Fmu {
        // SAFETY: our own library; loading runs no initialisers with preconditions.
        let lib = unsafe { libloading::Library::new(library()) }.unwrap();
        Fmu {
            instantiate: sym!(lib, "fmi3InstantiateCoSimulation"),
            instantiate_me: sym!(lib, "fmi3InstantiateModelExchange"),
            free: sym!(lib, "fmi3FreeInstance"),
            enter_init: sym!(lib, "fmi3EnterInitializationMode"),
            exit_init: sym!(lib, "fmi3ExitInitializationMode"),
            do_step: sym!(lib, "fmi3DoStep"),
            terminate: sym!(lib, "fmi3Terminate"),
            reset: sym!(lib, "fmi3Reset"),
            get_f64: sym!(lib, "fmi3GetFloat64"),
            set_f64: sym!(lib, "fmi3SetFloat64"),
            get_i64: sym!(lib, "fmi3GetInt64"),
            set_i64: sym!(lib, "fmi3SetInt64"),
            get_f32: sym!(lib, "fmi3GetFloat32"),
            set_bool: sym!(lib, "fmi3SetBoolean"),
            get_state: sym!(lib, "fmi3GetFMUState"),
            set_state: sym!(lib, "fmi3SetFMUState"),
            free_state: sym!(lib, "fmi3FreeFMUState"),
            state_size: sym!(lib, "fmi3SerializedFMUStateSize"),
            serialize: sym!(lib, "fmi3SerializeFMUState"),
            deserialize: sym!(lib, "fmi3DeserializeFMUState"),
            enter_event_mode: sym!(lib, "fmi3EnterEventMode"),
            get_derivatives: sym!(lib, "fmi3GetContinuousStateDerivatives"),
            _lib: lib,
        }
    }

    /// A new instance whose log messages are tagged `env`.
    fn new_instance(&self, env: usize, token: &str, event_mode: bool, resources: Option<&str>) -> sys::fmi3Instance {
        let name = CString::new(format!("host{env}")).unwrap();
        let token = CString::new(token).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        // SAFETY: valid strings and callback, as the standard requires.
        unsafe {
            self.instantiate.unwrap()(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ref().map_or(null(), |r| r.as_ptr()),
                false,
                false,
                event_mode,
                false,
                null(),
                0,
                env as *mut c_void,
                Some(log),
                None,
            )
        }
    }

    fn init(&self, c: sys::fmi3Instance, t0: f64, stop: Option<f64>) -> (u32, u32) {
        // SAFETY: a live instance of this library.
        unsafe {
            let a = self.enter_init.unwrap()(c, false, 0.0, t0, stop.is_some(), stop.unwrap_or(0.0));
            let b = if a == 0 { self.exit_init.unwrap()(c) } else { a };
            (a, b)
        }
    }

    /// fmi3DoStep: status, terminateSimulation, lastSuccessfulTime.
    fn step(&self, c: sys::fmi3Instance, t: f64, h: f64) -> (u32, bool, f64) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: a live instance; the four outputs are valid.
        let s = unsafe { self.do_step.unwrap()(c, t, h, false, &mut ev, &mut term, &mut early, &mut last) };
        assert!(!ev && !early, "no event handling, no early return");
        (s, term, last)
    }

    fn get(&self, c: sys::fmi3Instance, vrs: &[u32]) -> (u32, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the given lengths.
        let s = unsafe { self.get_f64.unwrap()(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
        (s, out)
    }
}

fn token() -> String {
    Table::new().guid
}

fn vr(name: &str) -> u32 {
    Table::new().vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).vr
}

fn real_outputs() -> Vec<u32> {
    Table::new().outputs().filter(|v| v.typed() == Typed::Float64).map(|v| v.vr).collect()
}

const OK: u32 = 0;
const DISCARD: u32 = 2;
const ERROR: u32 = 3;

#[test]
fn refusals_at_instantiation_name_the_cause() {
    let f = Fmu::load();
    assert!(f.new_instance(101, "{not-the-token}", false, None).is_null());
    assert!(logged(101, "instantiationToken"));
    assert!(f.new_instance(102, &token(), true, None).is_null());
    assert!(logged(102, "eventModeUsed"));
    // A relative resource path is noted, not refused (the model reads no resources).
    let c = f.new_instance(103, &token(), false, Some("relative/dir/"));
    assert!(!c.is_null() && logged(103, "not an absolute path"));
    // SAFETY: live instance, freed once.
    unsafe { f.free.unwrap()(c) };
    let dir = std::env::temp_dir().join(format!("fmi3 host {}/", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let c = f.new_instance(104, &token(), false, Some(&format!("{}/", dir.display())));
    assert!(!c.is_null() && !logged(104, "resourcePath"), "an absolute directory is taken without a warning");
    // SAFETY: live instance, freed once.
    unsafe { f.free.unwrap()(c) };
    let name = CString::new("me").unwrap();
    let tok = CString::new(token()).unwrap();
    // SAFETY: valid arguments; the function returns NULL.
    let me = unsafe {
        f.instantiate_me.unwrap()(name.as_ptr(), tok.as_ptr(), null(), false, false, 105 as *mut c_void, Some(log))
    };
    assert!(me.is_null() && logged(105, "Co-Simulation only"));
}

#[test]
fn life_cycle_typed_access_and_refusals_leave_the_instance_usable() {
    let f = Fmu::load();
    let c = f.new_instance(201, &token(), false, None);
    assert!(!c.is_null());
    let z = vr("body.z");
    // SAFETY: (whole block) `c` is a live instance of this library; arrays have the lengths given.
    unsafe {
        // Not yet: outputs before initialisation, a step before initialisation.
        assert_eq!(f.get(c, &[z]).0, ERROR);
        assert_eq!(f.step(c, 0.0, 1e-3).0, ERROR);
        assert!(logged(201, "fmi3DoStep: not allowed in state Instantiated"));
        // An enumeration through Int64, range-checked and named.
        let src = vr("input.source");
        let mut e = [7i64];
        assert_eq!(f.set_i64.unwrap()(c, &src, 1, e.as_ptr(), 1), ERROR);
        assert!(logged(201, "input.source = 7: must be one of 0 = "));
        assert_eq!(f.get_i64.unwrap()(c, &src, 1, e.as_mut_ptr(), 1), ERROR, "no reading before initialisation");
        // A Float64 asked for as Float32, nValues that do not match, a boolean byte of 2.
        let mut x = [0f32];
        assert_eq!(f.get_f32.unwrap()(c, &z, 1, x.as_mut_ptr(), 1), ERROR);
        let settle = vr("solver.settle");
        // The host's bytes through fmi-sys's bool-typed signature: reinterpret a 2 as the
        // byte a careless C host could send (here built without making a Rust bool of it).
        let two: [u8; 1] = [2];
        let set_bool_bytes: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const u8, usize) -> u32 =
            std::mem::transmute(f.set_bool.unwrap());
        assert_eq!(set_bool_bytes(c, &settle, 1, two.as_ptr(), 1), ERROR);
        assert!(logged(201, "an fmi3Boolean must be 0 (false) or 1 (true)"));
        let (s, _) = (f.init(c, 0.0, Some(0.05)), ());
        assert_eq!(s, (OK, OK));
        let mut two_values = [0.0; 2];
        assert_eq!(f.get_f64.unwrap()(c, &z, 1, two_values.as_mut_ptr(), 2), ERROR);
        assert!(logged(201, "nValues = 2 but 1 value references"));
        assert_eq!(f.enter_event_mode.unwrap()(c), ERROR);
        let mut d = [0.0];
        assert_eq!(f.get_derivatives.unwrap()(c, d.as_mut_ptr(), 1), ERROR);
        assert!(logged(201, "Model Exchange function"));
        // Still usable: steps to the stop time, and one past it is refused.
        let mut t = 0.0;
        for _ in 0..50 {
            let (s, term, last) = f.step(c, t, 1e-3);
            assert_eq!((s, term), (OK, false));
            assert!((last - (t + 1e-3)).abs() < 1e-12, "{last} after a step from {t}");
            t = last;
        }
        assert_eq!(f.step(c, t, 1e-3).0, ERROR);
        let (s, v) = f.get(c, &real_outputs());
        assert_eq!(s, OK);
        assert!(v.iter().all(|x| x.is_finite()));
        assert_eq!(f.terminate.unwrap()(c), OK);
        assert_eq!(f.reset.unwrap()(c), OK);
        assert_eq!(f.init(c, 0.0, None), (OK, OK));
        f.free.unwrap()(c);
    }
}

/// FMU states: taken, serialized, deserialized into another instance and continued, the
/// same bits as the run that was never interrupted; a damaged blob is refused.
#[test]
fn fmu_states_round_trip_bit_for_bit_and_damage_is_refused() {
    let f = Fmu::load();
    let outs = real_outputs();
    let (a, b) = (f.new_instance(301, &token(), false, None), f.new_instance(302, &token(), false, None));
    // SAFETY: (whole block) live instances of this library; states made by them; buffers of
    // the sizes given.
    unsafe {
        assert_eq!(f.init(a, 0.0, None), (OK, OK));
        assert_eq!(f.init(b, 0.0, None), (OK, OK));
        let h = 2.0f64.powi(-10);
        for k in 0..200 {
            assert_eq!(f.step(a, k as f64 * h, h).0, OK);
        }
        let mut st: sys::fmi3FMUState = null_mut();
        assert_eq!(f.get_state.unwrap()(a, &mut st), OK);
        let mut n = 0usize;
        assert_eq!(f.state_size.unwrap()(a, st, &mut n), OK);
        let mut blob = vec![0u8; n];
        assert_eq!(f.serialize.unwrap()(a, st, blob.as_mut_ptr(), n), OK);
        let mut into_b: sys::fmi3FMUState = null_mut();
        assert_eq!(f.deserialize.unwrap()(b, blob.as_ptr(), n, &mut into_b), OK);
        assert_eq!(f.set_state.unwrap()(b, into_b), OK);
        for k in 200..400 {
            assert_eq!(f.step(a, k as f64 * h, h).0, OK);
            assert_eq!(f.step(b, k as f64 * h, h).0, OK);
            let (va, vb) = (f.get(a, &outs).1, f.get(b, &outs).1);
            assert_eq!(
                va.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                vb.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
        }
        for i in [0, n / 3, n / 2, n - 1] {
            let mut bad = blob.clone();
            bad[i] ^= 0x5a;
            let mut s: sys::fmi3FMUState = null_mut();
            assert_eq!(f.deserialize.unwrap()(b, bad.as_ptr(), n, &mut s), ERROR, "byte {i} flipped");
            assert!(s.is_null());
        }
        assert_eq!(f.free_state.unwrap()(a, &mut st), OK);
        assert_eq!(f.free_state.unwrap()(b, &mut into_b), OK);
        f.free.unwrap()(a);
        f.free.unwrap()(b);
    }
}

/// fmi3Discard means "the same state as before the call": a step over the evaluation cap is
/// discarded, the instance stays at its time with its outputs, and a shorter step succeeds.
#[test]
fn a_discarded_step_is_rolled_back() {
    let f = Fmu::load();
    let c = f.new_instance(401, &token(), false, None);
    let outs = real_outputs();
    // SAFETY: (whole block) a live instance; arrays of the lengths given.
    unsafe {
        // RK4 at 1e-7 s: a 1 s step needs over the cap of evaluations per step.
        let (m, fs) = (vr("solver.method"), vr("solver.fixed_step"));
        let rk4 = Table::new()
            .vars
            .iter()
            .find(|v| v.name == "solver.method")
            .unwrap()
            .items
            .unwrap()
            .iter()
            .position(|&i| i == "rk4")
            .unwrap() as i64;
        assert_eq!(f.set_i64.unwrap()(c, &m, 1, &rk4, 1), OK);
        assert_eq!(f.set_f64.unwrap()(c, &fs, 1, &1e-6, 1), OK);
        assert_eq!(f.init(c, 0.0, None), (OK, OK));
        let h = 2.0f64.powi(-10);
        for k in 0..10 {
            assert_eq!(f.step(c, k as f64 * h, h).0, OK);
        }
        let t = 10.0 * h;
        let before = f.get(c, &outs).1;
        let (s, term, last) = f.step(c, t, 5.0);
        assert_eq!((s, term), (DISCARD, false), "over the cap: a shorter step can succeed");
        assert_eq!(last, t);
        assert!(logged(401, &format!("rolled back to t = {t}")));
        let after = f.get(c, &outs).1;
        assert_eq!(
            before.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            after.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!(f.step(c, t, h).0, OK);
        f.free.unwrap()(c);
    }
}

mod hostile;

/// `terrain.file` through fmi3SetString / fmi3GetString, relative to resourcePath: a malformed
/// map is refused at the call naming the file and the line, a good one reads back by name and
/// the instance initialises and steps on it.
#[test]
fn a_height_map_is_named_by_fmi3_set_string() {
    let f = Fmu::load();
    let dir = std::env::temp_dir().join(format!("fmi3 host map {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let row = "0, 0, 0, 0, 0\n";
    std::fs::write(dir.join("level.csv"), format!("-1, -1, 0.5\n{}", row.repeat(5))).unwrap();
    std::fs::write(dir.join("bad.csv"), "0, 0, 0.1\n0, 0\n0, x\n").unwrap();
    let c = f.new_instance(401, &token(), false, Some(&format!("{}/", dir.display())));
    assert!(!c.is_null());
    let set_s: sys::fmi3SetStringTYPE = sym!(f._lib, "fmi3SetString");
    let get_s: sys::fmi3GetStringTYPE = sym!(f._lib, "fmi3GetString");
    let (file, kind) = (vr("terrain.file"), vr("terrain.kind"));
    let (bad, good) = (CString::new("bad.csv").unwrap(), CString::new("level.csv").unwrap());
    let mut p: *const c_char = null();
    // SAFETY: a live instance and arrays of one element each.
    unsafe {
        assert_eq!(set_s.unwrap()(c, &file, 1, &bad.as_ptr(), 1), ERROR);
        assert_eq!(set_s.unwrap()(c, &file, 1, &good.as_ptr(), 1), OK);
        assert_eq!(f.set_i64.unwrap()(c, &kind, 1, &4i64, 1), OK);
    }
    assert!(logged(401, "bad.csv, line 3: column 2: `x` is not a number"));
    assert_eq!(f.init(c, 0.0, None), (OK, OK));
    // SAFETY: as above.
    unsafe {
        assert_eq!(get_s.unwrap()(c, &file, 1, &mut p, 1), OK);
        assert_eq!(CStr::from_ptr(p).to_str().unwrap(), "level.csv");
    }
    assert_eq!(f.step(c, 0.0, 1e-3).0, OK);
    // SAFETY: live instance, freed once.
    unsafe { f.free.unwrap()(c) };
}
