//! The C ABI: every FMI 2.0 common and Co-Simulation function, and the only `unsafe` code of
//! the crate.
//!
//! Each function turns its pointers into checked Rust values (NULL where the standard forbids
//! it is fmi2Error; `nvr = 0` with NULL arrays is legal) and calls the safe [`Instance`]
//! inside `catch_unwind`, because a panic unwinding out of `extern "C"` aborts the host.
//! `abi.rs` has the compile-time checks of every signature against the standard's headers.
//!
//! # Safety
//!
//! Every export has the same contract, the FMI 2.0 standard's: a non-NULL `fmi2Component` is
//! one this library returned from `fmi2Instantiate` and has not freed; array arguments hold at
//! least `nvr` elements; strings are NUL-terminated; an `fmi2FMUstate` is one this instance
//! returned. Nothing else can be checked from here, so the per-function `# Safety` sections
//! clippy asks for would repeat this paragraph 34 times.

#![allow(non_snake_case)]
// The one module where the workspace's `unsafe_code = "deny"` is lifted: C pointers in and out.
#![allow(unsafe_code)]
#![allow(clippy::missing_safety_doc)]

use super::abi::*;
use super::instance::{Instance, Snapshot};
use super::logger::{Logger, Sink, Status};
use super::state_machine::Call;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

fn status(s: Status) -> fmi2Status {
    match s {
        Status::Ok => fmi2OK,
        Status::Warning => fmi2Warning,
        Status::Discard => fmi2Discard,
        Status::Error => fmi2Error,
        Status::Fatal => fmi2Fatal,
    }
}

/// Addresses of the instances alive in this library: a call on a freed or foreign
/// `fmi2Component` is refused with fmi2Error instead of dereferenced, and a second
/// fmi2FreeInstance of the same pointer does nothing. A `Vec` (not a set) because it is empty
/// when no instance is alive, and then holds no allocation, so unloading the library leaks
/// nothing.
static LIVE: std::sync::Mutex<Vec<usize>> = std::sync::Mutex::new(Vec::new());

fn live() -> std::sync::MutexGuard<'static, Vec<usize>> {
    // A panic never happens while the lock is held (push, position, swap_remove), but a
    // poisoned lock must not make every later call fail.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

fn is_live(c: fmi2Component) -> bool {
    live().contains(&(c as usize))
}

fn register_instance(c: fmi2Component) {
    live().push(c as usize);
}

/// Removes `c` from the live instances; false if it was not there.
fn unregister_instance(c: fmi2Component) -> bool {
    let mut l = live();
    match l.iter().position(|&a| a == c as usize) {
        Some(i) => {
            l.swap_remove(i);
            if l.is_empty() {
                l.shrink_to_fit();
            }
            true
        }
        None => false,
    }
}

/// The instance behind `c`, or None for NULL and for any pointer that is not a live instance
/// of this library.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    // SAFETY: `c` is in LIVE, so it came from Box::into_raw in fmi2Instantiate and has not
    // been freed; the standard forbids concurrent calls on one instance, so the reference is
    // unique for the duration of the call.
    if c.is_null() || !is_live(c) { None } else { Some(unsafe { &mut *(c as *mut Instance) }) }
}

/// Runs `f` on the instance with panics caught; a panic poisons the instance (fmi2Fatal).
unsafe fn with_instance(c: fmi2Component, fname: &str, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: `instance` itself checks `c` (NULL, live); the caller is an export under the FMI contract.
    let Some(inst) = (unsafe { instance(c) }) else { return fmi2Error };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => status(s),
        Err(_) => {
            // SAFETY: as above; the reference from before the panic is no longer used.
            if let Some(inst) = unsafe { instance(c) } {
                let _ = catch_unwind(AssertUnwindSafe(|| inst.poison(fname)));
            }
            fmi2Fatal
        }
    }
}

/// A slice from a C array; `n = 0` needs no pointer, NULL with `n > 0` is None.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: p is not NULL and n elements fit in isize; that p holds n initialised elements
        // for the call's duration is the FMI contract (arrays of nvr elements).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: as for `slice`, and the host does not touch the array during the call.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn string<'a>(p: fmi2String) -> Option<&'a str> {
    // SAFETY: not NULL; FMI strings are NUL-terminated and live for the call.
    if p.is_null() { None } else { unsafe { CStr::from_ptr(p) }.to_str().ok() }
}

fn null_arg(inst: &Instance, fname: &str, what: &str) -> Status {
    inst.refuse_pub(format!("{fname}: {what} is NULL"))
}

// ---- common functions ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SetDebugLogging", |inst| {
            let Some(ptrs) = slice(categories, nCategories) else {
                return null_arg(inst, "fmi2SetDebugLogging", "categories");
            };
            let mut names = Vec::with_capacity(ptrs.len());
            for &p in ptrs {
                match string(p) {
                    Some(s) => names.push(s),
                    None => return null_arg(inst, "fmi2SetDebugLogging", "a category name"),
                }
            }
            inst.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: not NULL (checked above), and the standard requires a valid callback struct.
        let f = unsafe { *functions };
        // Without a logger the standard's "log, then return NULL" is impossible, and every
        // later problem would be silent.
        let Some(cb) = f.logger else { return std::ptr::null_mut() };
        let env = f.componentEnvironment;
        let sink: Sink = Box::new(move |name: &CString, st: Status, cat: &CString, msg: &CString| {
            // The message is already printf-safe (escaped), so it is the format itself.
            // SAFETY: the host's logger, called with its own environment pointer and three
            // NUL-terminated strings that outlive the call; nothing variadic is passed.
            unsafe { cb(env, name.as_ptr(), status(st), cat.as_ptr(), msg.as_ptr()) };
        });
        // SAFETY: the standard's NUL-terminated strings (or NULL, which `string` maps to None).
        let name = unsafe { string(instanceName) };
        let logger = Logger::new(sink, name.unwrap_or("(null)"), loggingOn != 0);
        // SAFETY: as for the instance name.
        let guid = unsafe { string(fmuGUID) };
        // SAFETY: as for the instance name.
        let location = unsafe { string(fmuResourceLocation) };
        match Instance::instantiate(name, fmuType == fmi2CoSimulation, guid, location, logger) {
            Some(inst) => {
                let c = Box::into_raw(Box::new(inst)) as fmi2Component;
                register_instance(c);
                c
            }
            None => std::ptr::null_mut(),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // A freed, foreign or NULL pointer: nothing to free (and no logger to tell).
    if c.is_null() || !unregister_instance(c) {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` was live (just removed from LIVE), so it is the Box from
        // fmi2Instantiate, freed exactly once here.
        let mut inst = unsafe { Box::from_raw(c as *mut Instance) };
        let _ = catch_unwind(AssertUnwindSafe(|| inst.free_instance()));
        for addr in inst.take_states() {
            // SAFETY: the instance's registered states are Boxes from fmi2GetFMUstate or
            // fmi2DeSerializeFMUstate, taken out of its registry here and so freed once.
            drop(unsafe { Box::from_raw(addr as *mut Snapshot) });
        }
        drop(inst);
    }));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe { with_instance(c, "fmi2EnterInitializationMode", |inst| inst.enter_initialization_mode()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe { with_instance(c, "fmi2ExitInitializationMode", |inst| inst.exit_initialization_mode()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe { with_instance(c, "fmi2Terminate", |inst| inst.terminate()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe { with_instance(c, "fmi2Reset", |inst| inst.reset()) }
}

// ---- getting and setting values ----

macro_rules! getter {
    ($name:ident, $ty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
            // live instances, and each pointer argument is NULL-checked before it is read or written.
            unsafe {
                with_instance(c, stringify!($name), |inst| {
                    let Some(vrs) = slice(vr, nvr) else { return null_arg(inst, stringify!($name), "vr") };
                    let Some(out) = slice_mut(value, nvr) else { return null_arg(inst, stringify!($name), "value") };
                    inst.$method(vrs, out)
                })
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $ty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $ty,
        ) -> fmi2Status {
            // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
            // live instances, and each pointer argument is NULL-checked before it is read or written.
            unsafe {
                with_instance(c, stringify!($name), |inst| {
                    let Some(vrs) = slice(vr, nvr) else { return null_arg(inst, stringify!($name), "vr") };
                    let Some(vals) = slice(value, nvr) else { return null_arg(inst, stringify!($name), "value") };
                    inst.$method(vrs, vals)
                })
            }
        }
    };
}

getter!(fmi2GetReal, fmi2Real, get_real);
getter!(fmi2GetInteger, fmi2Integer, get_integer);
getter!(fmi2GetBoolean, fmi2Boolean, get_boolean);
setter!(fmi2SetReal, fmi2Real, set_real);
setter!(fmi2SetInteger, fmi2Integer, set_integer);
setter!(fmi2SetBoolean, fmi2Boolean, set_boolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetString", |inst| {
            let Some(vrs) = slice(vr, nvr) else { return null_arg(inst, "fmi2GetString", "vr") };
            if slice_mut(value, nvr).is_none() {
                return null_arg(inst, "fmi2GetString", "value");
            }
            inst.get_string(vrs)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SetString", |inst| {
            let Some(vrs) = slice(vr, nvr) else { return null_arg(inst, "fmi2SetString", "vr") };
            if slice(value, nvr).is_none() {
                return null_arg(inst, "fmi2SetString", "value");
            }
            inst.set_string(vrs)
        })
    }
}

// ---- FMU state ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetFMUstate", |inst| {
            if FMUstate.is_null() {
                return null_arg(inst, "fmi2GetFMUstate", "FMUstate");
            }
            let snap = match inst.snapshot() {
                Ok(s) => s,
                Err(s) => return s,
            };
            let existing = *FMUstate as usize;
            if existing != 0 {
                if !inst.owns_state(existing) {
                    return inst.refuse_pub("fmi2GetFMUstate: *FMUstate is not NULL and not a state of this instance");
                }
                // The standard asks to overwrite a state the host passes back in.
                *(existing as *mut Snapshot) = snap;
            } else {
                let p = Box::into_raw(Box::new(snap));
                inst.register_state(p as usize);
                *FMUstate = p as fmi2FMUstate;
            }
            Status::Ok
        })
    }
}

/// The snapshot behind a state pointer this instance handed out.
unsafe fn owned_state<'a>(inst: &Instance, fname: &str, s: fmi2FMUstate) -> Result<&'a Snapshot, Status> {
    if s.is_null() {
        return Err(null_arg(inst, fname, "FMUstate"));
    }
    if !inst.owns_state(s as usize) {
        return Err(inst.refuse_pub(format!("{fname}: FMUstate was not created by this instance or was freed")));
    }
    // SAFETY: this instance registered `s` (a live Box<Snapshot>) and has not freed it.
    Ok(unsafe { &*(s as *const Snapshot) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SetFMUstate", |inst| {
            if let Err(s) = inst.check_use_state("fmi2SetFMUstate") {
                return s;
            }
            match owned_state(inst, "fmi2SetFMUstate", FMUstate) {
                Ok(snap) => {
                    let snap = snap.clone();
                    inst.restore(&snap)
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2FreeFMUstate", |inst| {
            if let Err(s) = inst.check_use_state("fmi2FreeFMUstate") {
                return s;
            }
            if FMUstate.is_null() || (*FMUstate).is_null() {
                return Status::Ok;
            }
            let addr = *FMUstate as usize;
            if !inst.unregister_state(addr) {
                return inst
                    .refuse_pub("fmi2FreeFMUstate: FMUstate was not created by this instance or was freed already");
            }
            drop(Box::from_raw(addr as *mut Snapshot));
            *FMUstate = std::ptr::null_mut();
            Status::Ok
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SerializedFMUstateSize", |inst| {
            if let Err(s) = inst.check_use_state("fmi2SerializedFMUstateSize") {
                return s;
            }
            if size.is_null() {
                return null_arg(inst, "fmi2SerializedFMUstateSize", "size");
            }
            match owned_state(inst, "fmi2SerializedFMUstateSize", FMUstate) {
                Ok(snap) => {
                    *size = inst.serialize(snap).len();
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SerializeFMUstate", |inst| {
            if let Err(s) = inst.check_use_state("fmi2SerializeFMUstate") {
                return s;
            }
            let snap = match owned_state(inst, "fmi2SerializeFMUstate", FMUstate) {
                Ok(s) => s,
                Err(s) => return s,
            };
            let bytes = inst.serialize(snap);
            if size < bytes.len() {
                return inst.refuse_pub(format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes, {} needed (fmi2SerializedFMUstateSize)",
                    bytes.len()
                ));
            }
            let Some(out) = slice_mut(serializedState as *mut u8, bytes.len()) else {
                return null_arg(inst, "fmi2SerializeFMUstate", "serializedState");
            };
            out.copy_from_slice(&bytes);
            Status::Ok
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2DeSerializeFMUstate", |inst| {
            if let Err(s) = inst.check_use_state("fmi2DeSerializeFMUstate") {
                return s;
            }
            if FMUstate.is_null() {
                return null_arg(inst, "fmi2DeSerializeFMUstate", "FMUstate");
            }
            let Some(bytes) = slice(serializedState as *const u8, size) else {
                return null_arg(inst, "fmi2DeSerializeFMUstate", "serializedState");
            };
            let snap = match inst.deserialize(bytes) {
                Ok(s) => s,
                Err(e) => return inst.refuse_pub(format!("fmi2DeSerializeFMUstate: {e}")),
            };
            let existing = *FMUstate as usize;
            if existing != 0 && inst.owns_state(existing) {
                *(existing as *mut Snapshot) = snap;
            } else {
                let p = Box::into_raw(Box::new(snap));
                inst.register_state(p as usize);
                *FMUstate = p as fmi2FMUstate;
            }
            Status::Ok
        })
    }
}

// ---- capabilities this FMU does not have ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetDirectionalDerivative", |inst| {
            inst.unsupported(
                Call::GetDirectionalDerivative,
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2SetRealInputDerivatives", |inst| {
            inst.unsupported(Call::SetRealInputDerivatives, "fmi2SetRealInputDerivatives", "canInterpolateInputs")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetRealOutputDerivatives", |inst| {
            inst.unsupported(
                Call::GetRealOutputDerivatives,
                "fmi2GetRealOutputDerivatives",
                "maxOutputDerivativeOrder > 0",
            )
        })
    }
}

// ---- stepping and status ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe { with_instance(c, "fmi2DoStep", |inst| inst.do_step(currentCommunicationPoint, communicationStepSize)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe { with_instance(c, "fmi2CancelStep", |inst| inst.cancel_step()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetStatus", |inst| {
            if value.is_null() {
                return null_arg(inst, "fmi2GetStatus", "value");
            }
            inst.unsupported_status("fmi2GetStatus", s)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetRealStatus", |inst| {
            if value.is_null() {
                return null_arg(inst, "fmi2GetRealStatus", "value");
            }
            if s != fmi2LastSuccessfulTime {
                return inst.unsupported_status("fmi2GetRealStatus", s);
            }
            match inst.last_successful_time() {
                Ok(t) => {
                    *value = t;
                    Status::Ok
                }
                Err(st) => st,
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetIntegerStatus", |inst| {
            if value.is_null() {
                return null_arg(inst, "fmi2GetIntegerStatus", "value");
            }
            inst.unsupported_status("fmi2GetIntegerStatus", s)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetBooleanStatus", |inst| {
            if value.is_null() {
                return null_arg(inst, "fmi2GetBooleanStatus", "value");
            }
            if s != fmi2Terminated {
                return inst.unsupported_status("fmi2GetBooleanStatus", s);
            }
            match inst.terminated_flag() {
                Ok(t) => {
                    *value = t as fmi2Boolean;
                    Status::Ok
                }
                Err(st) => st,
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and each pointer argument is NULL-checked before it is read or written.
    unsafe {
        with_instance(c, "fmi2GetStringStatus", |inst| {
            if value.is_null() {
                return null_arg(inst, "fmi2GetStringStatus", "value");
            }
            inst.unsupported_status("fmi2GetStringStatus", s)
        })
    }
}
