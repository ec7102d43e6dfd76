//! The FMU-state functions of the C ABI (FMI 2.0 section 2.1.8): get, set and free a state,
//! and its serialization. A state is a `Box<Snapshot>` handed to the host as an opaque
//! pointer and registered with its instance, so that a pointer that is not one of the
//! instance's own (foreign, freed, from another instance) is refused instead of dereferenced.
//!
//! `unsafe` is allowed here by the parent module's attribute (`ffi.rs`), under its `# Safety`
//! contract.

use super::super::abi::*;
use super::super::instance::Instance;
use super::super::logger::Status;
use super::super::snapshot::Snapshot;
use super::{null_arg, slice, slice_mut, with_instance};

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
