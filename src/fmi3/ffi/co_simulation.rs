//! fmi3DoStep and the Co-Simulation functions around it (FMI 3.0 section 4.2).
//!
//! `unsafe` is allowed here by the parent module's attribute (`ffi.rs`), under its `# Safety`
//! contract.

use super::super::abi::*;
use super::with_instance;
use crate::c_abi::null_arg;
use crate::fmu::logger::Status;
use crate::fmu::state_machine::Call;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`, and the
    // four output pointers are NULL-checked before anything is written.
    unsafe {
        with_instance(c, "fmi3DoStep", |inst| {
            for (p, what) in [
                (eventHandlingNeeded.is_null(), "eventHandlingNeeded"),
                (terminateSimulation.is_null(), "terminateSimulation"),
                (earlyReturn.is_null(), "earlyReturn"),
                (lastSuccessfulTime.is_null(), "lastSuccessfulTime"),
            ] {
                if p {
                    return null_arg(inst, "fmi3DoStep", what);
                }
            }
            let end = inst.do_step_rollback(currentCommunicationPoint, communicationStepSize);
            *eventHandlingNeeded = 0;
            *earlyReturn = 0;
            *terminateSimulation = end.terminate as u8;
            *lastSuccessfulTime = end.last_successful_time;
            end.status
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read.
    unsafe {
        with_instance(c, "fmi3GetOutputDerivatives", |inst| {
            inst.unsupported(Call::GetRealOutputDerivatives, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder > 0")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe { with_instance(c, "fmi3EnterStepMode", |inst| event_mode(inst, "fmi3EnterStepMode")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe { with_instance(c, "fmi3EnterEventMode", |inst| event_mode(inst, "fmi3EnterEventMode")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe { with_instance(c, "fmi3EvaluateDiscreteStates", |inst| event_mode(inst, "fmi3EvaluateDiscreteStates")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: fmi3Instance,
    _discreteStatesNeedUpdate: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
    _nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    _valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    _nextEventTimeDefined: *mut fmi3Boolean,
    _nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is touched.
    unsafe { with_instance(c, "fmi3UpdateDiscreteStates", |inst| event_mode(inst, "fmi3UpdateDiscreteStates")) }
}

/// The event-mode functions: an instance of this FMU is never in event mode.
fn event_mode(inst: &crate::fmu::Instance, fname: &str) -> Status {
    inst.not_offered(
        fname,
        "this FMU has no event mode (hasEventMode = false, and instances are made with eventModeUsed = false)",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe {
        with_instance(c, "fmi3EnterConfigurationMode", |inst| {
            if let Err(s) = inst.check(Call::EnterConfigurationMode, "fmi3EnterConfigurationMode") {
                return s;
            }
            inst.not_offered("fmi3EnterConfigurationMode", "the FMU has no structural parameters to configure")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`.
    unsafe {
        with_instance(c, "fmi3ExitConfigurationMode", |inst| {
            inst.not_offered("fmi3ExitConfigurationMode", "the FMU has no configuration mode to leave")
        })
    }
}
