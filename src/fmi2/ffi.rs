//! The C ABI: the FMI 2.0 common functions (the instance's life cycle, getting and setting
//! values) and the pointer checks that every export shares. The FMU-state functions are in
//! [`state`] (`ffi/state.rs`), the Co-Simulation ones in [`co_simulation`]
//! (`ffi/co_simulation.rs`); the three files are the only `unsafe` code of the crate, the allow
//! below covering the two submodules too.
//!
//! Each function turns its pointers into checked Rust values (NULL where the standard forbids
//! it is fmi2Error; `nvr = 0` with NULL arrays is legal) and calls the safe [`Instance`]
//! inside `catch_unwind`, because a panic unwinding out of `extern "C"` aborts the host.
//! `ffi/abi_checks.rs` has the compile-time checks of every signature against the standard's headers.
//!
//! # Safety
//!
//! Every export has the same contract, the FMI 2.0 standard's: a non-NULL `fmi2Component` is
//! one this library returned from `fmi2Instantiate` and has not freed; array arguments hold at
//! least `nvr` elements; strings are NUL-terminated; an `fmi2FMUstate` is one this instance
//! returned. Nothing else can be checked from here, so the per-function `# Safety` sections
//! clippy asks for would repeat this paragraph 34 times.

#![allow(non_snake_case)]
// The one module (with its submodules) where the workspace's `unsafe_code = "deny"` is lifted:
// C pointers in and out.
#![allow(unsafe_code)]
#![allow(clippy::missing_safety_doc)]

#[cfg(test)]
mod abi_checks;
pub mod co_simulation;
pub mod state;
// Every export under `ffi::`, as `abi_checks.rs` checks them against the standard's function types.
pub use co_simulation::*;
pub use state::*;

use super::abi::*;
use super::resource_uri::parse_resource_location;
use crate::c_abi::{self, null_arg, slice, slice_mut, string};
use crate::fmu::Standard;
use crate::fmu::instance::Instance;
use crate::fmu::logger::{Logger, Sink, Status};
use crate::fmu::state_machine::Call;
use std::ffi::{CString, c_char};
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

/// Runs `f` on the FMI 2.0 instance behind `c` ([`c_abi::with_instance`]).
unsafe fn with_instance(c: fmi2Component, fname: &str, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: `c_abi::with_instance` checks `c` (NULL, live, an FMI 2.0 instance).
    status(unsafe { c_abi::with_instance(c, Standard::Fmi2, fname, f) })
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
        if fmuType != fmi2CoSimulation {
            logger.log_always(
                Status::Error,
                "fmi2Instantiate: fmuType is not fmi2CoSimulation; this FMU implements Co-Simulation only",
            );
            return std::ptr::null_mut();
        }
        let resources = location.map(parse_resource_location).transpose();
        match Instance::instantiate(Standard::Fmi2, name, guid, resources, logger) {
            Some(inst) => c_abi::register(inst),
            None => std::ptr::null_mut(),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: `c_abi::free_instance` checks `c` (NULL, live, an FMI 2.0 instance) before it
    // frees anything.
    unsafe { c_abi::free_instance(c, Standard::Fmi2) }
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
            let Some(out) = slice_mut(value, nvr) else { return null_arg(inst, "fmi2GetString", "value") };
            inst.get_string(vrs, out)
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
            let Some(vals) = slice(value, nvr) else { return null_arg(inst, "fmi2SetString", "value") };
            // SAFETY: each non-NULL fmi2String is NUL-terminated and lives for the call.
            let vals: Vec<Option<&str>> = vals.iter().map(|&p| string(p)).collect();
            inst.set_string(vrs, &vals)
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
