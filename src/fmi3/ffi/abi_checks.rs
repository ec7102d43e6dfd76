//! Compile-time identity of our declarations with fmi-sys (bindgen of the FMI 3.0 headers):
//! the C types of `abi.rs` and the signatures of the exports. The functions with a boolean
//! argument differ on purpose (`abi.rs`: we read a C `bool` as its byte); for them the
//! boolean's size and alignment are checked, and the rest of each signature is exercised by
//! the C-ABI host test. The list of all 75 functions is `tests/exported_symbols.rs`'s.

use super::super::abi as ours;
use super::*;
use fmi_sys::fmi3 as sys;
use std::mem::{align_of, size_of};

macro_rules! same_type {
    ($($ours:ty => $theirs:ty),* $(,)?) => {
        $( const _: fn($ours) -> $theirs = |x| x; )*
    };
}
same_type!(
    ours::fmi3Instance => sys::fmi3Instance,
    ours::fmi3InstanceEnvironment => sys::fmi3InstanceEnvironment,
    ours::fmi3FMUState => sys::fmi3FMUState,
    ours::fmi3ValueReference => sys::fmi3ValueReference,
    ours::fmi3Float32 => sys::fmi3Float32,
    ours::fmi3Float64 => sys::fmi3Float64,
    ours::fmi3Int8 => sys::fmi3Int8,
    ours::fmi3UInt8 => sys::fmi3UInt8,
    ours::fmi3Int16 => sys::fmi3Int16,
    ours::fmi3UInt16 => sys::fmi3UInt16,
    ours::fmi3Int32 => sys::fmi3Int32,
    ours::fmi3UInt32 => sys::fmi3UInt32,
    ours::fmi3Int64 => sys::fmi3Int64,
    ours::fmi3UInt64 => sys::fmi3UInt64,
    ours::fmi3String => sys::fmi3String,
    ours::fmi3Byte => sys::fmi3Byte,
    ours::fmi3Binary => sys::fmi3Binary,
    ours::fmi3Status => sys::fmi3Status,
    ours::fmi3DependencyKind => sys::fmi3DependencyKind,
    ours::fmi3IntervalQualifier => sys::fmi3IntervalQualifier,
    ours::fmi3LogMessageCallback => sys::fmi3LogMessageCallback,
    ours::fmi3ClockUpdateCallback => sys::fmi3ClockUpdateCallback,
    ours::fmi3LockPreemptionCallback => sys::fmi3LockPreemptionCallback,
    ours::fmi3UnlockPreemptionCallback => sys::fmi3UnlockPreemptionCallback,
);

const _: () = {
    assert!(ours::fmi3OK == sys::fmi3Status_fmi3OK);
    assert!(ours::fmi3Warning == sys::fmi3Status_fmi3Warning);
    assert!(ours::fmi3Discard == sys::fmi3Status_fmi3Discard);
    assert!(ours::fmi3Error == sys::fmi3Status_fmi3Error);
    assert!(ours::fmi3Fatal == sys::fmi3Status_fmi3Fatal);
    assert!(size_of::<ours::fmi3Boolean>() == size_of::<sys::fmi3Boolean>());
    assert!(align_of::<ours::fmi3Boolean>() == align_of::<sys::fmi3Boolean>());
    assert!(size_of::<ours::fmi3Clock>() == size_of::<sys::fmi3Clock>());
    assert!(size_of::<ours::fmi3IntermediateUpdateCallback>() == size_of::<sys::fmi3IntermediateUpdateCallback>());
};

// Every export without a boolean argument against the standard's function type.
const _: sys::fmi3GetVersionTYPE = Some(fmi3GetVersion);
const _: sys::fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
const _: sys::fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
const _: sys::fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
const _: sys::fmi3TerminateTYPE = Some(fmi3Terminate);
const _: sys::fmi3ResetTYPE = Some(fmi3Reset);
const _: sys::fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
const _: sys::fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
const _: sys::fmi3GetInt8TYPE = Some(fmi3GetInt8);
const _: sys::fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
const _: sys::fmi3GetInt16TYPE = Some(fmi3GetInt16);
const _: sys::fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
const _: sys::fmi3GetInt32TYPE = Some(fmi3GetInt32);
const _: sys::fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
const _: sys::fmi3GetInt64TYPE = Some(fmi3GetInt64);
const _: sys::fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
const _: sys::fmi3GetStringTYPE = Some(fmi3GetString);
const _: sys::fmi3GetBinaryTYPE = Some(fmi3GetBinary);
const _: sys::fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
const _: sys::fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
const _: sys::fmi3SetInt8TYPE = Some(fmi3SetInt8);
const _: sys::fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
const _: sys::fmi3SetInt16TYPE = Some(fmi3SetInt16);
const _: sys::fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
const _: sys::fmi3SetInt32TYPE = Some(fmi3SetInt32);
const _: sys::fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
const _: sys::fmi3SetInt64TYPE = Some(fmi3SetInt64);
const _: sys::fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
const _: sys::fmi3SetStringTYPE = Some(fmi3SetString);
const _: sys::fmi3SetBinaryTYPE = Some(fmi3SetBinary);
const _: sys::fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
const _: sys::fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
const _: sys::fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
const _: sys::fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
const _: sys::fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
const _: sys::fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
const _: sys::fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
const _: sys::fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
const _: sys::fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
const _: sys::fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
const _: sys::fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
const _: sys::fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
const _: sys::fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
const _: sys::fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
const _: sys::fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
const _: sys::fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
const _: sys::fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
const _: sys::fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
const _: sys::fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
const _: sys::fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
const _: sys::fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
const _: sys::fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
const _: sys::fmi3SetTimeTYPE = Some(fmi3SetTime);
const _: sys::fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
const _: sys::fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
const _: sys::fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
const _: sys::fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
const _: sys::fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
const _: sys::fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
const _: sys::fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
const _: sys::fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
const _: sys::fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
const _: sys::fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
