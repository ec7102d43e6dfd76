//! The pointer work both C ABIs share (`src/fmi2/ffi.rs` and `src/fmi3/ffi.rs` export the
//! functions; this module does what they have in common): the registry of live instances, the
//! call wrapper that catches panics, C arrays and strings as slices, and the FMU-state pointers
//! ([`state`]). With the two `ffi` modules, the only `unsafe` code of the crate; the allow below
//! covers [`state`] too.
//!
//! An instance pointer is a `Box<Instance>` handed to the host as `void*`. It is registered
//! here when made and removed when freed, so that a call with a freed or foreign pointer is
//! refused instead of dereferenced, and an instance is only used through the standard that made
//! it (an FMI 2.0 instance given to an FMI 3.0 function is refused).
//!
//! # Safety
//!
//! Every function here relies on the FMI contract of the export that calls it: a pointer that
//! is in the registry is a live instance with no other call running on it (the standards
//! forbid concurrent calls on one instance); array arguments hold the number of elements the
//! host says; strings are NUL-terminated.

#![allow(unsafe_code)]

pub mod state;

use crate::fmu::Standard;
use crate::fmu::instance::Instance;
use crate::fmu::logger::Status;
use crate::fmu::snapshot::Snapshot;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Addresses of the instances alive in this library: a call on a freed or foreign pointer is
/// refused instead of dereferenced, and a second free of the same pointer does nothing. A `Vec`
/// (not a set) because it is empty when no instance is alive, and then holds no allocation, so
/// unloading the library leaks nothing.
static LIVE: std::sync::Mutex<Vec<usize>> = std::sync::Mutex::new(Vec::new());

fn live() -> std::sync::MutexGuard<'static, Vec<usize>> {
    // A panic never happens while the lock is held (push, position, swap_remove), but a
    // poisoned lock must not make every later call fail.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Boxes the instance, registers it and returns the pointer for the host.
pub fn register(inst: Instance) -> *mut c_void {
    let c = Box::into_raw(Box::new(inst)) as *mut c_void;
    live().push(c as usize);
    c
}

/// Removes `c` from the live instances; false if it was not there.
fn unregister(c: *mut c_void) -> bool {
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

/// The instance behind `c`, or None for NULL, for any pointer that is not a live instance of
/// this library, and for an instance of the other standard.
unsafe fn instance<'a>(c: *mut c_void, standard: Standard) -> Option<&'a mut Instance> {
    if c.is_null() || !live().contains(&(c as usize)) {
        return None;
    }
    // SAFETY: `c` is in LIVE, so it came from Box::into_raw in `register` and has not been
    // freed; the standard forbids concurrent calls on one instance, so the reference is unique
    // for the duration of the call.
    let inst = unsafe { &mut *(c as *mut Instance) };
    (inst.standard() == standard).then_some(inst)
}

/// Runs `f` on the instance with panics caught; a panic poisons the instance (Fatal). A NULL,
/// dead or foreign pointer is Error (there is no logger to tell).
///
/// # Safety
/// `c` is NULL or any pointer (only a registered one is dereferenced); see the module docs.
pub unsafe fn with_instance(
    c: *mut c_void,
    standard: Standard,
    fname: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> Status {
    // SAFETY: `instance` itself checks `c` (NULL, live, standard).
    let Some(inst) = (unsafe { instance(c, standard) }) else { return Status::Error };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s,
        Err(_) => {
            // SAFETY: as above; the reference from before the panic is no longer used.
            if let Some(inst) = unsafe { instance(c, standard) } {
                let _ = catch_unwind(AssertUnwindSafe(|| inst.poison(fname)));
            }
            Status::Fatal
        }
    }
}

/// Frees an instance and the FMU states it still holds; a freed, foreign or NULL pointer (or
/// one of the other standard) does nothing.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn free_instance(c: *mut c_void, standard: Standard) {
    // SAFETY: checks `c` as `with_instance` does, before anything is freed.
    if unsafe { instance(c, standard) }.is_none() || !unregister(c) {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` was live (just removed from LIVE), so it is the Box from `register`, freed
        // exactly once here.
        let mut inst = unsafe { Box::from_raw(c as *mut Instance) };
        let _ = catch_unwind(AssertUnwindSafe(|| inst.free_instance()));
        for addr in inst.take_states() {
            // SAFETY: the instance's registered states are Boxes from a GetFMUState or a
            // DeserializeFMUState, taken out of its registry here and so freed once.
            drop(unsafe { Box::from_raw(addr as *mut Snapshot) });
        }
        drop(inst);
    }));
}

/// A slice from a C array; `n = 0` needs no pointer, NULL with `n > 0` is None.
///
/// # Safety
/// A non-NULL `p` points to `n` initialised elements that live for the call.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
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

/// As [`slice`], writable.
///
/// # Safety
/// As [`slice`], and the host does not touch the array during the call.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: as for `slice`, and the host does not touch the array during the call.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as UTF-8; NULL or invalid UTF-8 is None.
///
/// # Safety
/// A non-NULL `p` is NUL-terminated and lives for the call.
pub unsafe fn string<'a>(p: *const c_char) -> Option<&'a str> {
    // SAFETY: not NULL; FMI strings are NUL-terminated and live for the call.
    if p.is_null() { None } else { unsafe { CStr::from_ptr(p) }.to_str().ok() }
}

pub fn null_arg(inst: &Instance, fname: &str, what: &str) -> Status {
    inst.refuse_pub(format!("{fname}: {what} is NULL"))
}
