//! The FMU-state functions both standards have (get, set, free, serialized size, serialize,
//! deserialize), behind the exports of each. A state is a `Box<Snapshot>` handed to the host as
//! an opaque pointer and registered with its instance, so that a pointer that is not one of the
//! instance's own (foreign, freed, from another instance) is refused instead of dereferenced.
//!
//! Each function runs inside [`with_instance`](super::with_instance) on the instance the host
//! named, and takes the export's pointer arguments unchanged. `unsafe` is allowed here by the
//! parent module's attribute, under its `# Safety` contract.

use super::{null_arg, slice, slice_mut};
use crate::fmu::instance::Instance;
use crate::fmu::logger::Status;
use crate::fmu::snapshot::Snapshot;
use std::ffi::c_void;

/// GetFMUState: a new state, or the host's own overwritten when it passes one back in.
///
/// # Safety
/// `out` is NULL or points to a state pointer (NULL or one this instance made).
pub unsafe fn get(inst: &mut Instance, out: *mut *mut c_void) -> Status {
    let fname = inst.fname("fmi2GetFMUstate");
    if out.is_null() {
        return null_arg(inst, &fname, "FMUState");
    }
    let snap = match inst.snapshot() {
        Ok(s) => s,
        Err(s) => return s,
    };
    // SAFETY: not NULL (checked above); the host's pointer variable.
    let existing = unsafe { *out } as usize;
    if existing != 0 {
        if !inst.owns_state(existing) {
            return inst.refuse_pub(format!("{fname}: *FMUState is not NULL and not a state of this instance"));
        }
        // The standard asks to overwrite a state the host passes back in.
        // SAFETY: registered by this instance, so a live Box<Snapshot>.
        unsafe { *(existing as *mut Snapshot) = snap };
    } else {
        let p = Box::into_raw(Box::new(snap));
        inst.register_state(p as usize);
        // SAFETY: not NULL (checked above).
        unsafe { *out = p as *mut c_void };
    }
    Status::Ok
}

/// The snapshot behind a state pointer this instance handed out.
///
/// # Safety
/// None beyond the module's: the pointer is only dereferenced if this instance registered it.
unsafe fn owned<'a>(inst: &Instance, fname: &str, s: *mut c_void) -> Result<&'a Snapshot, Status> {
    if s.is_null() {
        return Err(null_arg(inst, fname, "FMUState"));
    }
    if !inst.owns_state(s as usize) {
        return Err(inst.refuse_pub(format!("{fname}: FMUState was not created by this instance or was freed")));
    }
    // SAFETY: this instance registered `s` (a live Box<Snapshot>) and has not freed it.
    Ok(unsafe { &*(s as *const Snapshot) })
}

/// SetFMUState.
///
/// # Safety
/// As [`owned`].
pub unsafe fn set(inst: &mut Instance, state: *mut c_void) -> Status {
    let fname = inst.fname("fmi2SetFMUstate");
    if let Err(s) = inst.check_use_state(&fname) {
        return s;
    }
    // SAFETY: `owned` dereferences only a state this instance registered.
    match unsafe { owned(inst, &fname, state) } {
        Ok(snap) => {
            let snap = snap.clone();
            inst.restore(&snap)
        }
        Err(s) => s,
    }
}

/// FreeFMUState: NULL (or a pointer to NULL) is nothing to free.
///
/// # Safety
/// `state` is NULL or points to a state pointer.
pub unsafe fn free(inst: &mut Instance, state: *mut *mut c_void) -> Status {
    let fname = inst.fname("fmi2FreeFMUstate");
    if let Err(s) = inst.check_use_state(&fname) {
        return s;
    }
    // SAFETY: `state` is not NULL when it is read.
    if state.is_null() || unsafe { *state }.is_null() {
        return Status::Ok;
    }
    // SAFETY: not NULL (checked above).
    let addr = unsafe { *state } as usize;
    if !inst.unregister_state(addr) {
        return inst.refuse_pub(format!("{fname}: FMUState was not created by this instance or was freed already"));
    }
    // SAFETY: it was registered (just removed), so a live Box<Snapshot>, freed once here.
    drop(unsafe { Box::from_raw(addr as *mut Snapshot) });
    // SAFETY: not NULL (checked above).
    unsafe { *state = std::ptr::null_mut() };
    Status::Ok
}

/// SerializedFMUStateSize.
///
/// # Safety
/// `size` is NULL or writable.
pub unsafe fn size(inst: &mut Instance, state: *mut c_void, size: *mut usize) -> Status {
    let fname = inst.fname("fmi2SerializedFMUstateSize");
    if let Err(s) = inst.check_use_state(&fname) {
        return s;
    }
    if size.is_null() {
        return null_arg(inst, &fname, "size");
    }
    // SAFETY: `owned` dereferences only a state this instance registered.
    match unsafe { owned(inst, &fname, state) } {
        Ok(snap) => {
            // SAFETY: not NULL (checked above).
            unsafe { *size = inst.serialize(snap).len() };
            Status::Ok
        }
        Err(s) => s,
    }
}

/// SerializeFMUState into the host's buffer of `size` bytes.
///
/// # Safety
/// `buffer` is NULL or holds `size` writable bytes.
pub unsafe fn serialize(inst: &mut Instance, state: *mut c_void, buffer: *mut u8, size: usize) -> Status {
    let fname = inst.fname("fmi2SerializeFMUstate");
    if let Err(s) = inst.check_use_state(&fname) {
        return s;
    }
    // SAFETY: `owned` dereferences only a state this instance registered.
    let snap = match unsafe { owned(inst, &fname, state) } {
        Ok(s) => s,
        Err(s) => return s,
    };
    let bytes = inst.serialize(snap);
    if size < bytes.len() {
        let size_fn = inst.fname("fmi2SerializedFMUstateSize");
        return inst.refuse_pub(format!("{fname}: buffer of {size} bytes, {} needed ({size_fn})", bytes.len()));
    }
    // SAFETY: the host's buffer of at least `size` >= bytes.len() bytes.
    let Some(out) = (unsafe { slice_mut(buffer, bytes.len()) }) else {
        return null_arg(inst, &fname, "serializedState");
    };
    out.copy_from_slice(&bytes);
    Status::Ok
}

/// DeserializeFMUState: a new state, or the host's own overwritten when it passes one in.
///
/// # Safety
/// `bytes` is NULL or holds `size` bytes; `out` is NULL or points to a state pointer.
pub unsafe fn deserialize(inst: &mut Instance, bytes: *const u8, size: usize, out: *mut *mut c_void) -> Status {
    let fname = inst.fname("fmi2DeSerializeFMUstate");
    if let Err(s) = inst.check_use_state(&fname) {
        return s;
    }
    if out.is_null() {
        return null_arg(inst, &fname, "FMUState");
    }
    // SAFETY: the host's buffer of `size` bytes.
    let Some(bytes) = (unsafe { slice(bytes, size) }) else {
        return null_arg(inst, &fname, "serializedState");
    };
    let snap = match inst.deserialize(bytes) {
        Ok(s) => s,
        Err(e) => return inst.refuse_pub(format!("{fname}: {e}")),
    };
    // SAFETY: not NULL (checked above).
    let existing = unsafe { *out } as usize;
    if existing != 0 && inst.owns_state(existing) {
        // SAFETY: registered by this instance, so a live Box<Snapshot>.
        unsafe { *(existing as *mut Snapshot) = snap };
    } else {
        let p = Box::into_raw(Box::new(snap));
        inst.register_state(p as usize);
        // SAFETY: not NULL (checked above).
        unsafe { *out = p as *mut c_void };
    }
    Status::Ok
}
