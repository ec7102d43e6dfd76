//! The host harness shared by every module: the log capture, the unpacked FMU on disk and its
//! loading, an instance wrapper (`Inst`) over the C calls, the direct library run to compare
//! against, driving an instance into each state of the standard's table, and running an
//! ignored test of this binary in a child process. Kept apart so that each test module reads
//! as the checks it makes, on one shared and independently written host.

use fmi_sys::fmi2::*;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::ptr::null_mut;
use std::sync::Mutex;
use triwheel::fmu::variables::{Base, Table};
use triwheel::{Params, Simulation};

pub(crate) const OK: fmi2Status = fmi2Status_fmi2OK;
pub(crate) const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub(crate) const ERROR: fmi2Status = fmi2Status_fmi2Error;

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

pub(crate) fn messages(instance: &str) -> Vec<String> {
    LOG.lock().unwrap().iter().filter(|(t, _)| t == instance).map(|(_, m)| m.clone()).collect()
}

pub(crate) fn logged(instance: &str, needle: &str) -> bool {
    messages(instance).iter().any(|m| m.contains(needle))
}

// ---- the FMU on disk ----

pub(crate) fn built_library() -> PathBuf {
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
pub(crate) fn unpacked_fmu(tag: &str) -> PathBuf {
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

pub(crate) fn load(tag: &str) -> (Fmi2Binding, PathBuf) {
    init_log();
    let dir = unpacked_fmu(tag);
    let b = unsafe { Fmi2Binding::new(dir.join("binaries/linux64/TriWheel.so")) }.expect("load TriWheel.so");
    (b, dir)
}

pub(crate) fn guid() -> CString {
    CString::new(Table::new().guid.clone()).unwrap()
}

pub(crate) fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

pub(crate) fn resource_uri(dir: &Path) -> CString {
    let p = dir.join("resources");
    CString::new(format!("file://{}", p.display().to_string().replace(' ', "%20"))).unwrap()
}

pub(crate) struct Inst<'a> {
    pub(crate) b: &'a Fmi2Binding,
    pub(crate) c: fmi2Component,
    pub(crate) name: String,
}

impl<'a> Inst<'a> {
    pub(crate) fn new(b: &'a Fmi2Binding, dir: &Path, name: &str) -> Inst<'a> {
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
    pub(crate) fn setup(&self, stop: Option<f64>) -> fmi2Status {
        unsafe { self.b.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    pub(crate) fn enter(&self) -> fmi2Status {
        unsafe { self.b.fmi2EnterInitializationMode(self.c) }
    }
    pub(crate) fn exit(&self) -> fmi2Status {
        unsafe { self.b.fmi2ExitInitializationMode(self.c) }
    }
    pub(crate) fn init(&self) {
        assert_eq!(self.setup(None), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", messages(&self.name));
    }
    pub(crate) fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { self.b.fmi2DoStep(self.c, t, h, 1) }
    }
    pub(crate) fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        let vr = vr_of(name, Base::Real);
        unsafe { self.b.fmi2SetReal(self.c, &vr, 1, &v) }
    }
    pub(crate) fn get_real(&self, name: &str) -> f64 {
        let vr = vr_of(name, Base::Real);
        let mut v = f64::NAN;
        assert_eq!(unsafe { self.b.fmi2GetReal(self.c, &vr, 1, &mut v) }, OK, "{:?}", messages(&self.name));
        v
    }
    pub(crate) fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = vr_of(name, Base::Integer);
        unsafe { self.b.fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    pub(crate) fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let vr = vr_of(name, Base::Boolean);
        let v: fmi2Boolean = v as fmi2Boolean;
        unsafe { self.b.fmi2SetBoolean(self.c, &vr, 1, &v) }
    }
    /// All outputs in output_table order (integers and booleans as whole numbers).
    pub(crate) fn outputs(&self) -> Vec<f64> {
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
    pub(crate) fn run(&self, t0: f64, dt: f64, n: usize) -> Vec<Vec<f64>> {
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
    pub(crate) fn serialize(&self, s: fmi2FMUstate) -> Vec<fmi2Byte> {
        let mut size = 0;
        assert_eq!(unsafe { self.b.fmi2SerializedFMUstateSize(self.c, s, &mut size) }, OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(unsafe { self.b.fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr(), size) }, OK);
        bytes
    }
    /// Deserializes `bytes` into a new FMU state of this instance and sets it; returns the state.
    pub(crate) fn restore(&self, bytes: &[fmi2Byte]) -> fmi2FMUstate {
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

pub(crate) fn vr_of(name: &str, base: Base) -> fmi2ValueReference {
    let t = Table::new();
    let v = t.vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"));
    assert_eq!(v.base, base, "{name}");
    v.vr
}

/// The same run with the library called directly (the independent path).
pub(crate) fn direct_run(params: &Params, dt: f64, n: usize) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(params).unwrap();
    let mut t = 0.0;
    let mut rec = Vec::new();
    for _ in 0..n {
        t += dt;
        sim.advance_to(t).unwrap();
        rec.push(all_outputs(&sim));
    }
    rec
}

pub(crate) fn assert_bitwise(a: &[Vec<f64>], b: &[Vec<f64>]) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        for (j, (p, q)) in x.iter().zip(y).enumerate() {
            assert!(p.to_bits() == q.to_bits(), "step {k}, output {j}: {p:e} vs {q:e}");
        }
    }
}

impl Inst<'_> {
    pub(crate) fn get_real_or(&self, name: &str, default: f64) -> f64 {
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

pub(crate) fn drive_to(inst: &Inst, state: char) {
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

impl Inst<'_> {
    pub(crate) fn state_bytes(&self) -> Vec<u8> {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { self.b.fmi2GetFMUstate(self.c, &mut s) }, OK);
        let bytes = self.serialize(s).iter().map(|&b| b as u8).collect();
        assert_eq!(unsafe { self.b.fmi2FreeFMUstate(self.c, &mut s) }, OK);
        bytes
    }
    /// fmi2DeSerializeFMUstate + fmi2SetFMUstate; the status of the first that is not OK.
    pub(crate) fn try_restore(&self, bytes: &[u8]) -> fmi2Status {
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

/// Runs the ignored test `child` of this binary in a child process (with `env` set), so that a
/// crash or an abort is this test's failure and not the end of the run, and returns its stdout.
/// A child that does not finish within `watchdog` is killed and fails the test (it hangs).
pub(crate) fn run_child(child: &str, env: (&str, &str), watchdog: std::time::Duration) -> String {
    let mut proc = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", child, "--ignored", "--nocapture", "--test-threads=1"])
        .env(env.0, env.1)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The pipes are drained while the child runs: a child that writes more than a pipe holds
    // (a panic's message with the instance's log) would otherwise block on the write, and the
    // watchdog would report a hang instead of the failure.
    let drain = |r: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            let mut text = Vec::new();
            if let Some(mut r) = r {
                let _ = r.read_to_end(&mut text);
            }
            String::from_utf8_lossy(&text).to_string()
        })
    };
    let stdout = drain(proc.stdout.take().map(|p| Box::new(p) as Box<dyn std::io::Read + Send>));
    let stderr = drain(proc.stderr.take().map(|p| Box::new(p) as Box<dyn std::io::Read + Send>));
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
    let (stdout, stderr) = (stdout.join().unwrap(), stderr.join().unwrap());
    assert!(status.success(), "{child} failed ({status:?}):\n{stdout}\n{stderr}");
    stdout
}

/// Every output of the library's own simulation at its current time, as the FMU gives them.
pub(crate) fn all_outputs(sim: &triwheel::Simulation) -> Vec<f64> {
    let mut out = Vec::new();
    sim.outputs(triwheel::outputs::OutputSet::All, &mut out).unwrap();
    out.into_iter().map(|v| v.expect("every output with OutputSet::All")).collect()
}
