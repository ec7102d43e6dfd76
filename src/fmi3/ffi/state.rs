//! The FMU-state functions of FMI 3.0 (section 2.2.7), over the pointer work both standards
//! share ([`c_abi::state`](crate::c_abi::state)).
//!
//! `unsafe` is allowed here by the parent module's attribute (`ffi.rs`), under its `# Safety`
//! contract.

use super::super::abi::*;
use super::with_instance;
use crate::c_abi::state;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and
    // `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi3GetFMUState", |inst| state::get(inst, FMUState)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and
    // `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi3SetFMUState", |inst| state::set(inst, FMUState)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and
    // `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi3FreeFMUState", |inst| state::free(inst, FMUState)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and
    // `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi3SerializedFMUStateSize", |inst| state::size(inst, FMUState, size)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and
    // `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe { with_instance(c, "fmi3SerializeFMUState", |inst| state::serialize(inst, FMUState, serializedState, size)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and
    // `c_abi::state` NULL-checks each pointer before it is read or written.
    unsafe {
        with_instance(c, "fmi3DeserializeFMUState", |inst| state::deserialize(inst, serializedState, size, FMUState))
    }
}
