//! Compile-time identity of our declarations with fmi-sys (bindgen of the standard headers):
//! the C types of `abi.rs` and the signatures of the exports. Under `ffi/` because it reads the
//! exports, and `abi.rs` sits below the functions that use its types.

use super::super::abi as ours;
use super::*;
use fmi_sys::fmi2 as sys;
use std::mem::{align_of, offset_of, size_of};

macro_rules! same_type {
    ($($ours:ty => $theirs:ty),* $(,)?) => {
        $( const _: fn($ours) -> $theirs = |x| x; )*
    };
}
same_type!(
    ours::fmi2Component => sys::fmi2Component,
    ours::fmi2FMUstate => sys::fmi2FMUstate,
    ours::fmi2ValueReference => sys::fmi2ValueReference,
    ours::fmi2Real => sys::fmi2Real,
    ours::fmi2Integer => sys::fmi2Integer,
    ours::fmi2Boolean => sys::fmi2Boolean,
    ours::fmi2String => sys::fmi2String,
    ours::fmi2Byte => sys::fmi2Byte,
    ours::fmi2Status => sys::fmi2Status,
    ours::fmi2Type => sys::fmi2Type,
    ours::fmi2StatusKind => sys::fmi2StatusKind,
    ours::fmi2CallbackLogger => sys::fmi2CallbackLogger,
    ours::fmi2CallbackAllocateMemory => sys::fmi2CallbackAllocateMemory,
    ours::fmi2CallbackFreeMemory => sys::fmi2CallbackFreeMemory,
    ours::fmi2StepFinished => sys::fmi2StepFinished,
);

const _: () = {
    assert!(ours::fmi2OK == sys::fmi2Status_fmi2OK);
    assert!(ours::fmi2Warning == sys::fmi2Status_fmi2Warning);
    assert!(ours::fmi2Discard == sys::fmi2Status_fmi2Discard);
    assert!(ours::fmi2Error == sys::fmi2Status_fmi2Error);
    assert!(ours::fmi2Fatal == sys::fmi2Status_fmi2Fatal);
    assert!(ours::fmi2CoSimulation == sys::fmi2Type_fmi2CoSimulation);
    assert!(ours::fmi2LastSuccessfulTime == sys::fmi2StatusKind_fmi2LastSuccessfulTime);
    assert!(ours::fmi2Terminated == sys::fmi2StatusKind_fmi2Terminated);
    type Ours = ours::fmi2CallbackFunctions;
    type Theirs = sys::fmi2CallbackFunctions;
    assert!(size_of::<Ours>() == size_of::<Theirs>());
    assert!(align_of::<Ours>() == align_of::<Theirs>());
    assert!(offset_of!(Ours, logger) == offset_of!(Theirs, logger));
    assert!(offset_of!(Ours, allocateMemory) == offset_of!(Theirs, allocateMemory));
    assert!(offset_of!(Ours, freeMemory) == offset_of!(Theirs, freeMemory));
    assert!(offset_of!(Ours, stepFinished) == offset_of!(Theirs, stepFinished));
    assert!(offset_of!(Ours, componentEnvironment) == offset_of!(Theirs, componentEnvironment));
};

// Every export against the standard's function type.
const _: sys::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
const _: sys::fmi2GetVersionTYPE = Some(fmi2GetVersion);
const _: sys::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
// fmi2Instantiate takes the callback struct, which is our own type (layout checked above).
const _: Option<
    unsafe extern "C" fn(
        sys::fmi2String,
        sys::fmi2Type,
        sys::fmi2String,
        sys::fmi2String,
        *const ours::fmi2CallbackFunctions,
        sys::fmi2Boolean,
        sys::fmi2Boolean,
    ) -> sys::fmi2Component,
> = Some(fmi2Instantiate);
const _: sys::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
const _: sys::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
const _: sys::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
const _: sys::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
const _: sys::fmi2TerminateTYPE = Some(fmi2Terminate);
const _: sys::fmi2ResetTYPE = Some(fmi2Reset);
const _: sys::fmi2GetRealTYPE = Some(fmi2GetReal);
const _: sys::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
const _: sys::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
const _: sys::fmi2GetStringTYPE = Some(fmi2GetString);
const _: sys::fmi2SetRealTYPE = Some(fmi2SetReal);
const _: sys::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
const _: sys::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
const _: sys::fmi2SetStringTYPE = Some(fmi2SetString);
const _: sys::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
const _: sys::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
const _: sys::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
const _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
const _: sys::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
const _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
const _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
const _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
const _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
const _: sys::fmi2DoStepTYPE = Some(fmi2DoStep);
const _: sys::fmi2CancelStepTYPE = Some(fmi2CancelStep);
const _: sys::fmi2GetStatusTYPE = Some(fmi2GetStatus);
const _: sys::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
const _: sys::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
const _: sys::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
const _: sys::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

/// So that `cargo test` reports that the checks above were compiled.
#[test]
fn signatures_match_the_standard_headers() {}
