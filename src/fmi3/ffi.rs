//! The C ABI of FMI 3.0: the common functions (life cycle, getting and setting values) here,
//! the FMU-state functions in [`state`], stepping in [`co_simulation`], and the functions of
//! interfaces and features this FMU does not offer in [`not_offered`]. Every function of
//! `fmi3Functions.h` is exported, since hosts resolve all of them when they load the library.
//!
//! Each export turns its pointers into checked Rust values (NULL where the standard forbids it
//! is fmi3Error; `nValueReferences = 0` with NULL arrays is legal; `nValues` must match) and
//! calls the common [`Instance`] through [`c_abi::with_instance`], which catches panics.
//!
//! # Safety
//!
//! Every export has the FMI 3.0 standard's contract: a non-NULL `fmi3Instance` is one this
//! library returned from fmi3InstantiateCoSimulation and has not freed; arrays hold the number
//! of elements given; strings are NUL-terminated; an `fmi3FMUState` is one this instance
//! returned.

#![allow(non_snake_case)]
// The FFI module of FMI 3.0 (with its submodules), where the workspace's `unsafe_code =
// "deny"` is lifted: C pointers in and out.
#![allow(unsafe_code)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

#[cfg(test)]
mod abi_checks;
pub mod co_simulation;
pub mod not_offered;
pub mod state;
pub use co_simulation::*;
pub use not_offered::*;
pub use state::*;

use super::abi::*;
use crate::c_abi::{self, null_arg, slice, slice_mut, string};
use crate::fmu::Standard;
use crate::fmu::instance::Instance;
use crate::fmu::logger::{Logger, Sink, Status};
use crate::fmu::state_machine::Call;
use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

fn status(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3OK,
        Status::Warning => fmi3Warning,
        Status::Discard => fmi3Discard,
        Status::Error => fmi3Error,
        Status::Fatal => fmi3Fatal,
    }
}

/// Runs `f` on the FMI 3.0 instance behind `c` ([`c_abi::with_instance`]).
unsafe fn with_instance(c: fmi3Instance, fname: &str, f: impl FnOnce(&mut Instance) -> Status) -> fmi3Status {
    // SAFETY: `c_abi::with_instance` checks `c` (NULL, live, an FMI 3.0 instance).
    status(unsafe { c_abi::with_instance(c, Standard::Fmi3, fname, f) })
}

/// The resource path FMI 3.0 gives: an absolute directory path with a trailing separator, or
/// NULL when the FMU has no resources folder. Anything else is a reason the instance notes
/// (the model reads no resources, so it is not refused for it).
pub fn resource_directory(path: Option<&str>) -> Result<Option<PathBuf>, String> {
    let Some(p) = path else { return Ok(None) };
    let dir = PathBuf::from(p);
    if !dir.is_absolute() {
        return Err(format!("resourcePath \"{p}\" is not an absolute path"));
    }
    if !(p.ends_with('/') || p.ends_with(std::path::MAIN_SEPARATOR)) {
        return Err(format!("resourcePath \"{p}\" does not end with a separator"));
    }
    if !dir.is_dir() {
        return Err(format!("resourcePath \"{p}\" is not a directory"));
    }
    Ok(Some(dir))
}

// ---- common functions ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and each
    // pointer argument is NULL-checked before it is read.
    unsafe {
        with_instance(c, "fmi3SetDebugLogging", |inst| {
            let Some(ptrs) = slice(categories, nCategories) else {
                return null_arg(inst, "fmi3SetDebugLogging", "categories");
            };
            let mut names = Vec::with_capacity(ptrs.len());
            for &p in ptrs {
                match string(p) {
                    Some(s) => names.push(s),
                    None => return null_arg(inst, "fmi3SetDebugLogging", "a category name"),
                }
            }
            inst.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

/// The host's logMessage as the instance's sink (the instance name is not part of FMI 3.0's
/// message: the environment pointer says which instance it is).
fn sink(
    cb: unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String),
    env: fmi3InstanceEnvironment,
) -> Sink {
    Box::new(move |_name: &CString, st: Status, cat: &CString, msg: &CString| {
        // SAFETY: the host's callback with its own environment pointer and two NUL-terminated
        // strings that outlive the call.
        unsafe { cb(env, status(st), cat.as_ptr(), msg.as_ptr()) };
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // Without a logger the standard's "log, then return NULL" is impossible, and every
        // later problem would be silent.
        let Some(cb) = logMessage else { return std::ptr::null_mut() };
        // SAFETY: the standard's NUL-terminated strings (or NULL, which `string` maps to None).
        let name = unsafe { string(instanceName) };
        let logger = Logger::plain(sink(cb, instanceEnvironment), name.unwrap_or("(null)"), loggingOn != 0);
        if eventModeUsed != 0 {
            logger.log_always(
                Status::Error,
                "fmi3InstantiateCoSimulation: eventModeUsed = true, but this FMU has no event mode (hasEventMode = false: contact switches are located inside fmi3DoStep)",
            );
            return std::ptr::null_mut();
        }
        if nRequiredIntermediateVariables > 0 {
            logger.log(
                Status::Warning,
                "fmi3InstantiateCoSimulation: requiredIntermediateVariables ignored (providesIntermediateUpdate = false)",
            );
        }
        // SAFETY: as for the instance name.
        let token = unsafe { string(instantiationToken) };
        // SAFETY: as for the instance name.
        let resources = resource_directory(unsafe { string(resourcePath) });
        match Instance::instantiate(Standard::Fmi3, name, token, resources, logger) {
            Some(inst) => c_abi::register(inst),
            None => std::ptr::null_mut(),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // SAFETY: `c_abi::free_instance` checks `c` (NULL, live, an FMI 3.0 instance) before it
    // frees anything.
    unsafe { c_abi::free_instance(c, Standard::Fmi3) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe {
        with_instance(c, "fmi3EnterInitializationMode", |inst| {
            inst.enter_initialization_mode_with(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe { with_instance(c, "fmi3ExitInitializationMode", |inst| inst.exit_initialization_mode()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe { with_instance(c, "fmi3Terminate", |inst| inst.terminate()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe { with_instance(c, "fmi3Reset", |inst| inst.reset()) }
}

// ---- getting and setting values ----

/// The arrays of a typed getter, checked: value references, values, and nValues equal to
/// their number (every variable is a scalar).
unsafe fn get_arrays<'a, T>(
    inst: &Instance,
    fname: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Result<(&'a [u32], &'a mut [T]), Status> {
    // SAFETY: the host's arrays of nvr and nValues elements (the FMI contract).
    let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null_arg(inst, fname, "valueReferences"))?;
    inst.check_n_values(fname, nvr, n_values)?;
    // SAFETY: as above.
    let out = unsafe { slice_mut(values, n_values) }.ok_or_else(|| null_arg(inst, fname, "values"))?;
    Ok((vrs, out))
}

/// As [`get_arrays`], for a setter.
unsafe fn set_arrays<'a, T>(
    inst: &Instance,
    fname: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> Result<(&'a [u32], &'a [T]), Status> {
    // SAFETY: the host's arrays of nvr and nValues elements (the FMI contract).
    let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null_arg(inst, fname, "valueReferences"))?;
    inst.check_n_values(fname, nvr, n_values)?;
    // SAFETY: as above.
    let vals = unsafe { slice(values, n_values) }.ok_or_else(|| null_arg(inst, fname, "values"))?;
    Ok((vrs, vals))
}

/// A getter and a setter of a type the instance has variables of; `$get`/`$set` take the
/// checked slices.
macro_rules! accessors {
    ($getter:ident, $setter:ident, $ty:ty, $get:expr, $set:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $getter(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $ty,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the contract of every export (module docs); `with_instance` checks `c`,
            // `get_arrays` the arrays.
            unsafe {
                with_instance(c, stringify!($getter), |inst| {
                    match get_arrays(inst, stringify!($getter), vr, nvr, values, nValues) {
                        Ok((vrs, out)) => $get(inst, vrs, out),
                        Err(s) => s,
                    }
                })
            }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $setter(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $ty,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the contract of every export (module docs); `with_instance` checks `c`,
            // `set_arrays` the arrays.
            unsafe {
                with_instance(c, stringify!($setter), |inst| {
                    match set_arrays(inst, stringify!($setter), vr, nvr, values, nValues) {
                        Ok((vrs, vals)) => $set(inst, vrs, vals),
                        Err(s) => s,
                    }
                })
            }
        }
    };
}

accessors!(fmi3GetFloat64, fmi3SetFloat64, fmi3Float64, Instance::get_real, Instance::set_real);
accessors!(fmi3GetInt32, fmi3SetInt32, fmi3Int32, Instance::get_integer, Instance::set_integer);
accessors!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, Instance::get_enumeration, Instance::set_enumeration);
accessors!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    fmi3Boolean,
    |inst: &mut Instance, vrs: &[u32], out: &mut [u8]| {
        let mut ints = vec![0i32; out.len()];
        let s = inst.get_boolean(vrs, &mut ints);
        for (o, i) in out.iter_mut().zip(ints) {
            *o = i as u8;
        }
        s
    },
    |inst: &mut Instance, vrs: &[u32], vals: &[u8]| {
        let ints: Vec<i32> = vals.iter().map(|&b| b as i32).collect();
        inst.set_boolean(vrs, &ints)
    }
);

accessors!(
    fmi3GetString,
    fmi3SetString,
    fmi3String,
    |inst: &mut Instance, vrs: &[u32], out: &mut [fmi3String]| inst.get_string(vrs, out),
    |inst: &mut Instance, vrs: &[u32], vals: &[fmi3String]| {
        // SAFETY: each non-NULL fmi3String is NUL-terminated and lives for the call.
        let vals: Vec<Option<&str>> = vals.iter().map(|&p| string(p)).collect();
        inst.set_string(vrs, &vals)
    }
);

/// A getter and a setter of a type the instance has no variable of: only the empty request
/// succeeds, and a value reference is refused naming the variable it is.
macro_rules! no_variables {
    ($getter:ident, $setter:ident, $ty:ty, $name:literal) => {
        accessors!(
            $getter,
            $setter,
            $ty,
            |inst: &mut Instance, vrs: &[u32], _: &mut [$ty]| {
                inst.no_variables_of_type(Call::GetVariables, stringify!($getter), $name, vrs)
            },
            |inst: &mut Instance, vrs: &[u32], _: &[$ty]| {
                inst.no_variables_of_type(Call::SetVariables, stringify!($setter), $name, vrs)
            }
        );
    };
}

no_variables!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
no_variables!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
no_variables!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
no_variables!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
no_variables!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
no_variables!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
no_variables!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64");

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`,
    // `get_arrays` the arrays.
    unsafe {
        with_instance(c, "fmi3GetBinary", |inst| match get_arrays(inst, "fmi3GetBinary", vr, nvr, values, nValues) {
            Ok((vrs, _)) => inst.no_variables_of_type(Call::GetVariables, "fmi3GetBinary", "Binary", vrs),
            Err(s) => s,
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`,
    // `set_arrays` the arrays.
    unsafe {
        with_instance(c, "fmi3SetBinary", |inst| match set_arrays(inst, "fmi3SetBinary", vr, nvr, values, nValues) {
            Ok((vrs, _)) => inst.no_variables_of_type(Call::SetVariables, "fmi3SetBinary", "Binary", vrs),
            Err(s) => s,
        })
    }
}
