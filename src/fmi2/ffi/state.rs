//! The FMU-state functions of the C ABI (FMI 2.0 section 2.1.8): get, set and free a state,
//! and its serialization, over the pointer work both standards share
//! ([`c_abi::state`](crate::c_abi::state)).
//!
//! `unsafe` is allowed here by the parent module's attribute (`ffi.rs`), under its `# Safety`
//! contract.

use super::super::abi::*;
use super::with_instance;
use crate::c_abi::state;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi2GetFMUstate", |inst| state::get(inst, FMUstate)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi2SetFMUstate", |inst| state::set(inst, FMUstate)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi2FreeFMUstate", |inst| state::free(inst, FMUstate)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi2SerializedFMUstateSize", |inst| state::size(inst, FMUstate, size)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c` against the
    // live instances, and `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe {
        with_instance(c, "fmi2SerializeFMUstate", |inst| {
            state::serialize(inst, FMUstate, serializedState as *mut u8, size)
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
    // live instances, and `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe {
        with_instance(c, "fmi2DeSerializeFMUstate", |inst| {
            state::deserialize(inst, serializedState as *const u8, size, FMUstate)
        })
    }
}
