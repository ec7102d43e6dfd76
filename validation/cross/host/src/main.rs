//! `triwheel-xhost LIBRARY RESOURCES_DIR GUID REAL_VRS INT_VRS BOOL_VRS OUT_FILE`
//! (`--fmi3` first: the same scenario through the FMI 3.0 functions, `src/fmi3.rs`)
//!
//! The core scenario of the C-ABI host tests (tests/fmi2_host/), as one program that is
//! cross-built for each platform TriWheel.fmu carries and run where that binary runs (natively,
//! under wine, under qemu-aarch64), so the same checks reach every binary:
//! a wrong GUID refused with a logger message; instantiate, set up, initialise; the default
//! cycle (0 to 4.6 s) in 1 ms communication steps, reading every output (the VR lists come
//! from the FMU's modelDescription.xml) after each step into OUT_FILE as raw little-endian
//! f64 bits; get/set and serialize/deserialize an FMU state at 2.3 s and rerun the rest from
//! it; reset and rerun the first 0.1 s; free.
//!
//! stdout is one `key value` line per fact, the same text on every platform when the binaries
//! agree (hashes of the outputs, of the serialized state, the GUID this target computes);
//! validation/test_cross_platform.py compares it and OUT_FILE with linux64's. Exit code 0
//! only if every check inside passed.

// A host calls the library's C functions and reads its pointers by nature: unsafe code
// is allowed here by name, each call under the FMI contract the test itself sets up.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod fmi3;

use fmi_sys::fmi2::*;
use std::ffi::CString;
use std::ptr::null_mut;
use std::sync::Mutex;

static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;
impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        if let Ok(mut l) = LOG.lock() {
            l.push((r.target().to_string(), r.args().to_string()));
        }
    }
    fn flush(&self) {}
}
static CAPTURE: Capture = Capture;

fn messages(instance: &str) -> Vec<String> {
    LOG.lock().map(|l| l.iter().filter(|(t, _)| t == instance).map(|(_, m)| m.clone()).collect()).unwrap_or_default()
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const STEP: f64 = 1e-3;
const STEPS: usize = 4600;
const STOP: f64 = 4.6;
const STATE_AT: usize = 2300;
const RESET_STEPS: usize = 100;

/// FNV-1a 64 of the outputs' bits.
#[derive(Clone, Copy)]
struct Fnv(u64);
impl Fnv {
    fn new() -> Fnv {
        Fnv(0xcbf29ce484222325)
    }
    fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 = (self.0 ^ x as u64).wrapping_mul(0x100000001b3);
        }
    }
}

fn vrs(arg: &str) -> Result<Vec<fmi2ValueReference>, String> {
    if arg.is_empty() {
        return Ok(Vec::new());
    }
    arg.split(',').map(|s| s.parse().map_err(|e| format!("value reference {s:?}: {e}"))).collect()
}

struct Host {
    b: Fmi2Binding,
    guid: CString,
    uri: CString,
    real: Vec<fmi2ValueReference>,
    int: Vec<fmi2ValueReference>,
    boolean: Vec<fmi2ValueReference>,
}

fn check(what: &str, st: fmi2Status) -> Result<(), String> {
    if st == OK { Ok(()) } else { Err(format!("{what} returned status {st}")) }
}

impl Host {
    fn instantiate(&self, name: &str, guid: &CString, logging: bool) -> fmi2Component {
        let cb = fmi2CallbackFunctions {
            logger: Some(logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        let n = CString::new(name).unwrap_or_default();
        // SAFETY: every pointer is valid for the call; the FMU copies what it keeps.
        unsafe {
            self.b.fmi2Instantiate(
                n.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                self.uri.as_ptr(),
                &cb,
                0,
                logging as fmi2Boolean,
            )
        }
    }

    fn initialise(&self, c: fmi2Component) -> Result<(), String> {
        // SAFETY: c is a live instance of this library.
        unsafe {
            check("fmi2SetupExperiment", self.b.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, STOP))?;
            check("fmi2EnterInitializationMode", self.b.fmi2EnterInitializationMode(c))?;
            check("fmi2ExitInitializationMode", self.b.fmi2ExitInitializationMode(c))
        }
    }

    /// Steps `from..to` (indices of 1 ms steps), feeding every output into `h` and `out`.
    fn run(
        &self,
        c: fmi2Component,
        from: usize,
        to: usize,
        h: &mut Fnv,
        mut out: Option<&mut Vec<u8>>,
    ) -> Result<(), String> {
        let mut r = vec![0.0; self.real.len()];
        let mut i = vec![0; self.int.len()];
        let mut bo = vec![0; self.boolean.len()];
        for n in from..to {
            // SAFETY: c is a live instance; the buffers have the lengths passed.
            unsafe {
                // fmpy's grid: t_n = n * interval, h = t_(n+1) - t_n.
                let (t, next) = (n as f64 * STEP, (n + 1) as f64 * STEP);
                check(&format!("fmi2DoStep at step {n}"), self.b.fmi2DoStep(c, t, next - t, 1))?;
                check("fmi2GetReal", self.b.fmi2GetReal(c, self.real.as_ptr(), r.len(), r.as_mut_ptr()))?;
                if !i.is_empty() {
                    check("fmi2GetInteger", self.b.fmi2GetInteger(c, self.int.as_ptr(), i.len(), i.as_mut_ptr()))?;
                }
                if !bo.is_empty() {
                    check(
                        "fmi2GetBoolean",
                        self.b.fmi2GetBoolean(c, self.boolean.as_ptr(), bo.len(), bo.as_mut_ptr()),
                    )?;
                }
            }
            let mut row = Vec::with_capacity(8 * (r.len() + i.len() + bo.len()));
            for x in &r {
                row.extend_from_slice(&x.to_le_bytes());
            }
            for x in i.iter().chain(bo.iter()) {
                row.extend_from_slice(&(*x as f64).to_le_bytes());
            }
            h.bytes(&row);
            if let Some(o) = out.as_deref_mut() {
                o.extend_from_slice(&row);
            }
        }
        Ok(())
    }
}

fn scenario(args: &[String]) -> Result<Vec<String>, String> {
    let [lib, res, guid, real, int, boolean, out_file] = args else {
        return Err("usage: triwheel-xhost LIBRARY RESOURCES_DIR GUID REAL_VRS INT_VRS BOOL_VRS OUT_FILE".into());
    };
    let _ = log::set_logger(&CAPTURE);
    log::set_max_level(log::LevelFilter::Trace);
    let res = std::path::absolute(res).map_err(|e| format!("{res}: {e}"))?;
    // file:///C:/dir/resources on Windows (wine's Z: drive is the Unix root), file:///dir/resources elsewhere.
    let path = res.display().to_string().replace('\\', "/").replace(' ', "%20");
    let uri = if path.starts_with('/') { format!("file://{path}") } else { format!("file:///{path}") };
    // SAFETY: loading the library runs its initialisers; it is the FMU under test.
    let b = unsafe { Fmi2Binding::new(lib) }.map_err(|e| format!("loading {lib}: {e}"))?;
    let host = Host {
        b,
        guid: CString::new(guid.as_str()).map_err(|e| e.to_string())?,
        uri: CString::new(uri).map_err(|e| e.to_string())?,
        real: vrs(real)?,
        int: vrs(int)?,
        boolean: vrs(boolean)?,
    };
    let mut lines = Vec::new();
    // SAFETY (whole block): the pointers are static strings or instances of this library.
    unsafe {
        let types = std::ffi::CStr::from_ptr(host.b.fmi2GetTypesPlatform()).to_string_lossy().into_owned();
        let version = std::ffi::CStr::from_ptr(host.b.fmi2GetVersion()).to_string_lossy().into_owned();
        lines.push(format!("types_platform {types}"));
        lines.push(format!("version {version}"));
    }
    lines.push(format!("guid_computed {}", triwheel::fmu::variables::Table::new().guid));

    // A wrong GUID is refused, with a message through the logger.
    let wrong = CString::new(format!("{}x", host.guid.to_string_lossy())).map_err(|e| e.to_string())?;
    let c = host.instantiate("wrong_guid", &wrong, false);
    if !c.is_null() {
        return Err("an instance with a wrong GUID was created".into());
    }
    let m = messages("wrong_guid");
    if !m.iter().any(|s| s.contains("GUID")) {
        return Err(format!("no logger message naming the GUID for a wrong one: {m:?}"));
    }
    lines.push("wrong_guid refused_with_message".into());

    let c = host.instantiate("main", &host.guid, true);
    if c.is_null() {
        return Err(format!("fmi2Instantiate with the FMU's GUID failed: {:?}", messages("main")));
    }
    host.initialise(c)?;
    if messages("main").is_empty() {
        return Err("the logger was never called with logging on".into());
    }
    lines.push("logger called".into());

    let mut out = Vec::new();
    let mut head = Fnv::new();
    host.run(c, 0, RESET_STEPS, &mut head, Some(&mut out))?;
    let mut before = Fnv::new();
    host.run(c, RESET_STEPS, STATE_AT, &mut before, Some(&mut out))?;
    let mut state: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut bytes;
    // SAFETY: c is live; state and the buffer are owned here.
    unsafe {
        check("fmi2GetFMUstate", host.b.fmi2GetFMUstate(c, &mut state))?;
        check("fmi2SerializedFMUstateSize", host.b.fmi2SerializedFMUstateSize(c, state, &mut size))?;
        bytes = vec![0u8; size];
        check(
            "fmi2SerializeFMUstate",
            host.b.fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size),
        )?;
    }
    let mut ser = Fnv::new();
    ser.bytes(&bytes);
    lines.push(format!("serialized_state size {size} fnv {:016x}", ser.0));
    let mut tail = Fnv::new();
    host.run(c, STATE_AT, STEPS, &mut tail, Some(&mut out))?;
    let mut whole = Fnv::new();
    whole.bytes(&out);
    lines.push(format!(
        "cycle steps {STEPS} outputs {} fnv {:016x}",
        host.real.len() + host.int.len() + host.boolean.len(),
        whole.0
    ));
    std::fs::write(out_file, &out).map_err(|e| format!("{out_file}: {e}"))?;

    // Back to 2.3 s from the state, and the same rest of the cycle.
    let mut again = Fnv::new();
    // SAFETY: c and state are live.
    unsafe { check("fmi2SetFMUstate", host.b.fmi2SetFMUstate(c, state))? };
    host.run(c, STATE_AT, STEPS, &mut again, None)?;
    if again.0 != tail.0 {
        return Err("the rest of the cycle after fmi2SetFMUstate differs".into());
    }
    lines.push("set_state rerun identical".into());
    // SAFETY: c and state are live; state is not used after it is freed.
    unsafe { check("fmi2FreeFMUstate", host.b.fmi2FreeFMUstate(c, &mut state))? };

    // The serialized state in a fresh instance (instantiated only, as fmpy does).
    let d = host.instantiate("restored", &host.guid, false);
    if d.is_null() {
        return Err("second instance".into());
    }
    let mut restored: fmi2FMUstate = null_mut();
    // SAFETY: d is live; bytes has `size` bytes.
    unsafe {
        check(
            "fmi2DeSerializeFMUstate",
            host.b.fmi2DeSerializeFMUstate(d, bytes.as_ptr() as *const fmi2Byte, size, &mut restored),
        )?;
        check("fmi2SetFMUstate (deserialized)", host.b.fmi2SetFMUstate(d, restored))?;
        check("fmi2FreeFMUstate", host.b.fmi2FreeFMUstate(d, &mut restored))?;
    }
    let mut from_bytes = Fnv::new();
    host.run(d, STATE_AT, STEPS, &mut from_bytes, None)?;
    if from_bytes.0 != tail.0 {
        return Err("the rest of the cycle from the deserialized state differs".into());
    }
    lines.push("deserialized_state rerun identical".into());
    // SAFETY: d is live and not used after.
    unsafe { host.b.fmi2FreeInstance(d) };

    // Reset: the same start again.
    // SAFETY: c is live.
    unsafe { check("fmi2Reset", host.b.fmi2Reset(c))? };
    host.initialise(c)?;
    let mut head2 = Fnv::new();
    host.run(c, 0, RESET_STEPS, &mut head2, None)?;
    if head2.0 != head.0 {
        return Err("the first 0.1 s after fmi2Reset differ from the first run's".into());
    }
    lines.push("reset rerun identical".into());
    // SAFETY: c is live and not used after; the terminate status is checked.
    unsafe {
        check("fmi2Terminate", host.b.fmi2Terminate(c))?;
        host.b.fmi2FreeInstance(c);
    }
    lines.push("free ok".into());
    Ok(lines)
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("--fmi3") => fmi3::scenario(&args[1..]),
        _ => scenario(&args),
    };
    match result {
        Ok(lines) => {
            for l in lines {
                println!("{l}");
            }
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("triwheel-xhost: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
