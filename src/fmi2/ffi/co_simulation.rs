//! The Co-Simulation functions of the C ABI (FMI 2.0 section 4.2): stepping, the status
//! queries, and the input and output derivatives this FMU does not offer.
//!
//! `unsafe` is allowed here by the parent module's attribute (`ffi.rs`), under its `# Safety`
//! contract.

use super::super::abi::*;
use super::{null_arg, with_instance};
use crate::fmu::logger::Status;
use crate::fmu::state_machine::Call;

// ---- capabilities this FMU does not have ----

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
