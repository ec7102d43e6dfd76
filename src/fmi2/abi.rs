//! The C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h` that the exports use.
//!
//! Declared here instead of taken from fmi-sys at run time because linking fmi-sys into the
//! cdylib also links its `#[no_mangle] callback_log`, an extra dynamic symbol a host could
//! trip over. The `cfg(test)` block below checks, at compile time, that these types and
//! every exported function's signature are exactly fmi-sys's (i.e. the standard headers').

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_uint;
pub type fmi2Type = c_uint;
pub type fmi2StatusKind = c_uint;

pub const fmi2OK: fmi2Status = 0;
pub const fmi2Warning: fmi2Status = 1;
pub const fmi2Discard: fmi2Status = 2;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;

pub const fmi2CoSimulation: fmi2Type = 1;

pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// The logger is variadic in C; calling it through a non-variadic type is undefined
/// behaviour on some ABIs.
pub type fmi2CallbackLogger =
    Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>;
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

#[cfg(test)]
mod checks {
    //! Compile-time identity of our declarations with fmi-sys (bindgen of the standard headers).
    use super::super::ffi::*;
    use fmi_sys::fmi2 as sys;
    use std::mem::{align_of, offset_of, size_of};

    macro_rules! same_type {
        ($($ours:ty => $theirs:ty),* $(,)?) => {
            $( const _: fn($ours) -> $theirs = |x| x; )*
        };
    }
    same_type!(
        super::fmi2Component => sys::fmi2Component,
        super::fmi2FMUstate => sys::fmi2FMUstate,
        super::fmi2ValueReference => sys::fmi2ValueReference,
        super::fmi2Real => sys::fmi2Real,
        super::fmi2Integer => sys::fmi2Integer,
        super::fmi2Boolean => sys::fmi2Boolean,
        super::fmi2String => sys::fmi2String,
        super::fmi2Byte => sys::fmi2Byte,
        super::fmi2Status => sys::fmi2Status,
        super::fmi2Type => sys::fmi2Type,
        super::fmi2StatusKind => sys::fmi2StatusKind,
        super::fmi2CallbackLogger => sys::fmi2CallbackLogger,
        super::fmi2CallbackAllocateMemory => sys::fmi2CallbackAllocateMemory,
        super::fmi2CallbackFreeMemory => sys::fmi2CallbackFreeMemory,
        super::fmi2StepFinished => sys::fmi2StepFinished,
    );

    const _: () = {
        assert!(super::fmi2OK == sys::fmi2Status_fmi2OK);
        assert!(super::fmi2Warning == sys::fmi2Status_fmi2Warning);
        assert!(super::fmi2Discard == sys::fmi2Status_fmi2Discard);
        assert!(super::fmi2Error == sys::fmi2Status_fmi2Error);
        assert!(super::fmi2Fatal == sys::fmi2Status_fmi2Fatal);
        assert!(super::fmi2CoSimulation == sys::fmi2Type_fmi2CoSimulation);
        assert!(super::fmi2LastSuccessfulTime == sys::fmi2StatusKind_fmi2LastSuccessfulTime);
        assert!(super::fmi2Terminated == sys::fmi2StatusKind_fmi2Terminated);
        type Ours = super::fmi2CallbackFunctions;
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
            *const super::fmi2CallbackFunctions,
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
}
