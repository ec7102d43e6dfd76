//! The functions of `fmi3Functions.h` for interfaces and features this FMU does not offer:
//! Model Exchange, Scheduled Execution, clocks, variable dependencies per element, and partial
//! derivatives. Hosts resolve every symbol when they load the library (a missing one fails the
//! load), so each is exported; each logs why and returns fmi3Error, and leaves the instance as
//! it was. Their instantiate functions log through the host's logger and return NULL.
//!
//! `unsafe` is allowed here by the parent module's attribute (`ffi.rs`), under its `# Safety`
//! contract.

use super::super::abi::*;
use super::with_instance;
use crate::fmu::state_machine::Call;
use std::ffi::CString;

/// Logs `why` through the host's callback, if it gave one, for an instantiate function that
/// returns NULL.
fn refuse_instantiation(log: fmi3LogMessageCallback, env: fmi3InstanceEnvironment, why: &str) -> fmi3Instance {
    if let Some(cb) = log {
        let cat = CString::new("logStatusError").unwrap_or_default();
        let msg = CString::new(why).unwrap_or_default();
        let _ = std::panic::catch_unwind(|| {
            // SAFETY: the host's callback with its own environment and two NUL-terminated
            // strings that outlive the call.
            unsafe { cb(env, fmi3Error, cat.as_ptr(), msg.as_ptr()) }
        });
    }
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_instantiation(
        logMessage,
        instanceEnvironment,
        "fmi3InstantiateModelExchange: this FMU implements Co-Simulation only (use fmi3InstantiateCoSimulation)",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_instantiation(
        logMessage,
        instanceEnvironment,
        "fmi3InstantiateScheduledExecution: this FMU implements Co-Simulation only (use fmi3InstantiateCoSimulation)",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetNumberOfVariableDependencies", |inst| {
            inst.unsupported(
                Call::GetVariableDependencies,
                "fmi3GetNumberOfVariableDependencies",
                "providesPerElementDependencies",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetVariableDependencies", |inst| {
            inst.unsupported(
                Call::GetVariableDependencies,
                "fmi3GetVariableDependencies",
                "providesPerElementDependencies",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetDirectionalDerivative", |inst| {
            inst.unsupported(
                Call::GetDirectionalDerivative,
                "fmi3GetDirectionalDerivative",
                "providesDirectionalDerivatives",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetAdjointDerivative", |inst| {
            inst.unsupported(Call::GetDirectionalDerivative, "fmi3GetAdjointDerivative", "providesAdjointDerivatives")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetClock", |inst| {
            inst.not_offered("fmi3GetClock", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetClock", |inst| {
            inst.not_offered("fmi3SetClock", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetIntervalDecimal", |inst| {
            inst.not_offered("fmi3GetIntervalDecimal", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetIntervalFraction", |inst| {
            inst.not_offered("fmi3GetIntervalFraction", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _shifts: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetShiftDecimal", |inst| {
            inst.not_offered("fmi3GetShiftDecimal", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetShiftFraction", |inst| {
            inst.not_offered("fmi3GetShiftFraction", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _intervals: *const fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetIntervalDecimal", |inst| {
            inst.not_offered("fmi3SetIntervalDecimal", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetIntervalFraction", |inst| {
            inst.not_offered("fmi3SetIntervalFraction", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _shifts: *const fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetShiftDecimal", |inst| {
            inst.not_offered("fmi3SetShiftDecimal", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetShiftFraction", |inst| {
            inst.not_offered("fmi3SetShiftFraction", "a clock function; this FMU has no clocks")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    c: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3ActivateModelPartition", |inst| {
            inst.not_offered(
                "fmi3ActivateModelPartition",
                "a Scheduled Execution function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3EnterContinuousTimeMode", |inst| {
            inst.not_offered(
                "fmi3EnterContinuousTimeMode",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    _enterEventMode: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3CompletedIntegratorStep", |inst| {
            inst.not_offered(
                "fmi3CompletedIntegratorStep",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, _time: fmi3Float64) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetTime", |inst| {
            inst.not_offered("fmi3SetTime", "a Model Exchange function; this FMU implements Co-Simulation only")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: fmi3Instance,
    _continuousStates: *const fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3SetContinuousStates", |inst| {
            inst.not_offered(
                "fmi3SetContinuousStates",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    c: fmi3Instance,
    _derivatives: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetContinuousStateDerivatives", |inst| {
            inst.not_offered(
                "fmi3GetContinuousStateDerivatives",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    _nEventIndicators: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetEventIndicators", |inst| {
            inst.not_offered(
                "fmi3GetEventIndicators",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    c: fmi3Instance,
    _continuousStates: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetContinuousStates", |inst| {
            inst.not_offered(
                "fmi3GetContinuousStates",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    c: fmi3Instance,
    _nominals: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetNominalsOfContinuousStates", |inst| {
            inst.not_offered(
                "fmi3GetNominalsOfContinuousStates",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, _nEventIndicators: *mut usize) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetNumberOfEventIndicators", |inst| {
            inst.not_offered(
                "fmi3GetNumberOfEventIndicators",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: fmi3Instance,
    _nContinuousStates: *mut usize,
) -> fmi3Status {
    // SAFETY: the contract of every export (module docs); `with_instance` checks `c`; no other
    // pointer is read or written.
    unsafe {
        with_instance(c, "fmi3GetNumberOfContinuousStates", |inst| {
            inst.not_offered(
                "fmi3GetNumberOfContinuousStates",
                "a Model Exchange function; this FMU implements Co-Simulation only",
            )
        })
    }
}
