//! `triwheel-xhost --fmi3 LIBRARY RESOURCES_DIR TOKEN REAL_VRS INT_VRS BOOL_VRS OUT_FILE`: the
//! core scenario through the FMI 3.0 functions of the same library (the binary of
//! TriWheel-fmi3.fmu): a wrong instantiation token refused with a message, instantiate with an
//! absolute resource path, initialise, the default cycle in 1 ms steps reading every output
//! (Float64, Int32, Boolean) into OUT_FILE in the FMI 2.0 scenario's row format, so that its
//! hash equals the FMI 2.0 run's on every platform; an FMU state at 2.3 s got, set, serialized
//! and deserialized into a fresh instance with the rest rerun; reset and the first 0.1 s
//! rerun; free.

use super::{Fnv, RESET_STEPS, STATE_AT, STEP, STEPS, STOP, vrs};
use fmi_sys::fmi3::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

static LOG3: Mutex<Vec<(usize, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn log_message(
    env: *mut c_void,
    _status: fmi3Status,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes a NUL-terminated message that lives for the call.
    let m = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    if let Ok(mut l) = LOG3.lock() {
        l.push((env as usize, m));
    }
}

fn messages(env: usize) -> Vec<String> {
    LOG3.lock().map(|l| l.iter().filter(|(e, _)| *e == env).map(|(_, m)| m.clone()).collect()).unwrap_or_default()
}

fn check(what: &str, st: fmi3Status) -> Result<(), String> {
    if st == fmi3Status_fmi3OK { Ok(()) } else { Err(format!("{what} returned status {st}")) }
}

struct Host {
    b: Fmi3Binding,
    token: CString,
    resources: CString,
    real: Vec<u32>,
    int: Vec<u32>,
    boolean: Vec<u32>,
}

impl Host {
    fn instantiate(&self, env: usize, token: &CString) -> fmi3Instance {
        let name = CString::new(format!("i{env}")).unwrap_or_default();
        // SAFETY: every pointer is valid for the call; the FMU copies what it keeps.
        unsafe {
            self.b.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                self.resources.as_ptr(),
                false,
                true,
                false,
                false,
                null(),
                0,
                env as *mut c_void,
                Some(log_message),
                None,
            )
        }
    }

    fn initialise(&self, c: fmi3Instance) -> Result<(), String> {
        // SAFETY: c is a live instance of this library.
        unsafe {
            check("fmi3EnterInitializationMode", self.b.fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, STOP))?;
            check("fmi3ExitInitializationMode", self.b.fmi3ExitInitializationMode(c))
        }
    }

    fn run(
        &self,
        c: fmi3Instance,
        from: usize,
        to: usize,
        h: &mut Fnv,
        mut out: Option<&mut Vec<u8>>,
    ) -> Result<(), String> {
        let mut r = vec![0.0; self.real.len()];
        let mut i = vec![0i32; self.int.len()];
        let mut bo = vec![false; self.boolean.len()];
        for n in from..to {
            let (t, next) = (n as f64 * STEP, (n + 1) as f64 * STEP);
            let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
            // SAFETY: c is a live instance; the buffers have the lengths passed.
            unsafe {
                check(
                    &format!("fmi3DoStep at step {n}"),
                    self.b.fmi3DoStep(c, t, next - t, true, &mut ev, &mut term, &mut early, &mut last),
                )?;
                check(
                    "fmi3GetFloat64",
                    self.b.fmi3GetFloat64(c, self.real.as_ptr(), r.len(), r.as_mut_ptr(), r.len()),
                )?;
                if !i.is_empty() {
                    check("fmi3GetInt32", self.b.fmi3GetInt32(c, self.int.as_ptr(), i.len(), i.as_mut_ptr(), i.len()))?;
                }
                if !bo.is_empty() {
                    check(
                        "fmi3GetBoolean",
                        self.b.fmi3GetBoolean(c, self.boolean.as_ptr(), bo.len(), bo.as_mut_ptr(), bo.len()),
                    )?;
                }
            }
            if ev || term || early || (last - next).abs() > 1e-9 {
                return Err(format!("fmi3DoStep at step {n}: flags {ev} {term} {early}, last time {last}"));
            }
            let mut row = Vec::with_capacity(8 * (r.len() + i.len() + bo.len()));
            for x in &r {
                row.extend_from_slice(&x.to_le_bytes());
            }
            for x in i.iter().map(|&x| x as f64).chain(bo.iter().map(|&b| b as u8 as f64)) {
                row.extend_from_slice(&x.to_le_bytes());
            }
            h.bytes(&row);
            if let Some(o) = out.as_deref_mut() {
                o.extend_from_slice(&row);
            }
        }
        Ok(())
    }
}

pub fn scenario(args: &[String]) -> Result<Vec<String>, String> {
    let [lib, res, token, real, int, boolean, out_file] = args else {
        return Err(
            "usage: triwheel-xhost --fmi3 LIBRARY RESOURCES_DIR TOKEN REAL_VRS INT_VRS BOOL_VRS OUT_FILE".into()
        );
    };
    let res = std::path::absolute(res).map_err(|e| format!("{res}: {e}"))?;
    let mut resources = res.display().to_string();
    resources.push(std::path::MAIN_SEPARATOR);
    // SAFETY: loading the library runs its initialisers; it is the FMU under test.
    let b = unsafe { Fmi3Binding::new(lib) }.map_err(|e| format!("loading {lib}: {e}"))?;
    let host = Host {
        b,
        token: CString::new(token.as_str()).map_err(|e| e.to_string())?,
        resources: CString::new(resources).map_err(|e| e.to_string())?,
        real: vrs(real)?,
        int: vrs(int)?,
        boolean: vrs(boolean)?,
    };
    let mut lines = Vec::new();
    // SAFETY: a static string of the library.
    let version = unsafe { CStr::from_ptr(host.b.fmi3GetVersion()) }.to_string_lossy().into_owned();
    lines.push(format!("version {version}"));
    lines.push(format!("token_computed {}", triwheel::fmu::variables::Table::new().guid));

    let wrong = CString::new(format!("{}x", host.token.to_string_lossy())).map_err(|e| e.to_string())?;
    if !host.instantiate(1, &wrong).is_null() {
        return Err("an instance with a wrong instantiation token was created".into());
    }
    if !messages(1).iter().any(|m| m.contains("instantiationToken")) {
        return Err(format!("no message naming the token: {:?}", messages(1)));
    }
    lines.push("wrong_token refused_with_message".into());

    let c = host.instantiate(2, &host.token);
    if c.is_null() {
        return Err(format!("fmi3InstantiateCoSimulation failed: {:?}", messages(2)));
    }
    if !messages(2).iter().any(|m| m.contains("resource directory")) {
        return Err(format!("the resource path was not taken: {:?}", messages(2)));
    }
    host.initialise(c)?;
    lines.push("resource path taken, logger called".into());

    let mut out = Vec::new();
    let mut head = Fnv::new();
    host.run(c, 0, RESET_STEPS, &mut head, Some(&mut out))?;
    let mut before = Fnv::new();
    host.run(c, RESET_STEPS, STATE_AT, &mut before, Some(&mut out))?;
    let mut state: fmi3FMUState = null_mut();
    let mut size = 0usize;
    let mut bytes;
    // SAFETY: c is live; state and the buffer are owned here.
    unsafe {
        check("fmi3GetFMUState", host.b.fmi3GetFMUState(c, &mut state))?;
        check("fmi3SerializedFMUStateSize", host.b.fmi3SerializedFMUStateSize(c, state, &mut size))?;
        bytes = vec![0u8; size];
        check("fmi3SerializeFMUState", host.b.fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size))?;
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

    let mut again = Fnv::new();
    // SAFETY: c and state are live.
    unsafe { check("fmi3SetFMUState", host.b.fmi3SetFMUState(c, state))? };
    host.run(c, STATE_AT, STEPS, &mut again, None)?;
    if again.0 != tail.0 {
        return Err("the rest of the cycle after fmi3SetFMUState differs".into());
    }
    lines.push("set_state rerun identical".into());
    // SAFETY: c and state are live; state is not used after it is freed.
    unsafe { check("fmi3FreeFMUState", host.b.fmi3FreeFMUState(c, &mut state))? };

    let d = host.instantiate(3, &host.token);
    if d.is_null() {
        return Err("second instance".into());
    }
    let mut restored: fmi3FMUState = null_mut();
    // SAFETY: d is live; bytes has `size` bytes.
    unsafe {
        check("fmi3DeserializeFMUState", host.b.fmi3DeserializeFMUState(d, bytes.as_ptr(), size, &mut restored))?;
        check("fmi3SetFMUState (deserialized)", host.b.fmi3SetFMUState(d, restored))?;
        check("fmi3FreeFMUState", host.b.fmi3FreeFMUState(d, &mut restored))?;
    }
    let mut from_bytes = Fnv::new();
    host.run(d, STATE_AT, STEPS, &mut from_bytes, None)?;
    if from_bytes.0 != tail.0 {
        return Err("the rest of the cycle from the deserialized state differs".into());
    }
    lines.push("deserialized_state rerun identical".into());
    // SAFETY: d is live and not used after.
    unsafe { host.b.fmi3FreeInstance(d) };

    // SAFETY: c is live.
    unsafe { check("fmi3Reset", host.b.fmi3Reset(c))? };
    host.initialise(c)?;
    let mut head2 = Fnv::new();
    host.run(c, 0, RESET_STEPS, &mut head2, None)?;
    if head2.0 != head.0 {
        return Err("the first 0.1 s after fmi3Reset differ from the first run's".into());
    }
    lines.push("reset rerun identical".into());
    // SAFETY: c is live and not used after.
    unsafe {
        check("fmi3Terminate", host.b.fmi3Terminate(c))?;
        host.b.fmi3FreeInstance(c);
    }
    lines.push("free ok".into());
    Ok(lines)
}
