//! The Co-Simulation state machines as tables: FMI 2.0's (standard section 4.2.4) and FMI
//! 3.0's (sections 2.3 and 4.2, for an FMU without event mode, early return, clocks or
//! configuration: `hasEventMode = false`, no structural parameters).
//!
//! Tables rather than checks scattered over the functions, so that "which call is legal when"
//! can be read, tested and compared with the standard in one place. Entries the standard marks
//! as conditional (which variables may be set or read) are allowed here and narrowed per
//! variable by the instance. Both standards share the states: FMI 3.0's Step Mode is FMI 2.0's
//! StepComplete ([`Standard::mode_name`](super::Standard::mode_name) gives the names), and a
//! discarded FMI 3.0 step leaves the instance in Step Mode (it is rolled back), so
//! StepFailed, StepInProgress and StepCanceled occur in FMI 2.0 only.

/// The states of a Co-Simulation slave. `StepInProgress` and `StepCanceled` never occur
/// (`fmi2DoStep` is synchronous) but are kept so the table mirrors the standard's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl Mode {
    const fn bit(self) -> u16 {
        1 << self as u16
    }
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "Instantiated",
            Mode::InitializationMode => "InitializationMode",
            Mode::StepComplete => "StepComplete",
            Mode::StepInProgress => "StepInProgress",
            Mode::StepFailed => "StepFailed",
            Mode::StepCanceled => "StepCanceled",
            Mode::Terminated => "Terminated",
            Mode::Error => "Error",
            Mode::Fatal => "Fatal",
        }
    }
    pub fn to_u8(self) -> u8 {
        self as u8
    }
    pub fn from_u8(v: u8) -> Option<Mode> {
        ALL.get(v as usize).copied()
    }
}

const ALL: [Mode; 9] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::StepInProgress,
    Mode::StepFailed,
    Mode::StepCanceled,
    Mode::Terminated,
    Mode::Error,
    Mode::Fatal,
];

/// Rows of the table: functions with identical columns share a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// fmi2Get{Real,Integer,Boolean,String}
    GetVariables,
    /// fmi2Set{Real,Integer,Boolean,String}
    SetVariables,
    GetFmuState,
    /// fmi2SetFMUstate, fmi2FreeFMUstate, fmi2SerializedFMUstateSize, fmi2(De)SerializeFMUstate
    UseFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    /// fmi2Get{,Real,Integer,Boolean,String}Status
    GetStatus,
    /// fmi3EnterConfigurationMode (there are no structural parameters to configure).
    EnterConfigurationMode,
    /// fmi3ExitConfigurationMode.
    ExitConfigurationMode,
    /// fmi3EnterEventMode, fmi3EnterStepMode, fmi3UpdateDiscreteStates,
    /// fmi3EvaluateDiscreteStates: event mode, which an instance of this FMU never uses.
    EventMode,
    /// fmi3GetNumberOfVariableDependencies, fmi3GetVariableDependencies.
    GetVariableDependencies,
    /// The clock functions, Model Exchange's and Scheduled Execution's: never legal here.
    OtherInterface,
}

use super::Standard;
use Mode::*;

const fn mask(modes: &[Mode]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < modes.len() {
        m |= modes[i].bit();
        i += 1;
    }
    m
}

/// FMI 3.0 Co-Simulation without event mode. Fatal allows nothing; Error (after a model failure
/// returned fmi3Error) allows reading, FMU states, fmi3Reset and fmi3FreeInstance.
const TABLE3: &[(Call, u16)] = &[
    (Call::SetDebugLogging, mask(&[Instantiated, InitializationMode, StepComplete, Terminated, Error])),
    (Call::FreeInstance, mask(&[Instantiated, InitializationMode, StepComplete, Terminated, Error])),
    (Call::SetupExperiment, 0),
    (Call::EnterInitializationMode, mask(&[Instantiated])),
    (Call::ExitInitializationMode, mask(&[InitializationMode])),
    (Call::Terminate, mask(&[StepComplete])),
    (Call::Reset, mask(&[Instantiated, InitializationMode, StepComplete, Terminated, Error])),
    (Call::GetVariables, mask(&[InitializationMode, StepComplete, Terminated, Error])),
    (Call::SetVariables, mask(&[Instantiated, InitializationMode, StepComplete])),
    (Call::GetFmuState, mask(&[Instantiated, InitializationMode, StepComplete, Terminated, Error])),
    (Call::UseFmuState, mask(&[Instantiated, InitializationMode, StepComplete, Terminated, Error])),
    (Call::GetDirectionalDerivative, mask(&[InitializationMode, StepComplete, Terminated, Error])),
    (Call::SetRealInputDerivatives, 0),
    (Call::GetRealOutputDerivatives, mask(&[StepComplete, Terminated, Error])),
    (Call::DoStep, mask(&[StepComplete])),
    (Call::CancelStep, 0),
    (Call::GetStatus, 0),
    (Call::EnterConfigurationMode, mask(&[Instantiated, StepComplete])),
    (Call::ExitConfigurationMode, 0),
    (Call::EventMode, 0),
    (Call::GetVariableDependencies, mask(&[Instantiated, InitializationMode, StepComplete, Terminated, Error])),
    (Call::OtherInterface, 0),
];

/// The standard's table, column by column (Fatal allows nothing at all).
const TABLE: &[(Call, u16)] = &[
    (
        Call::SetDebugLogging,
        mask(&[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ]),
    ),
    (
        Call::FreeInstance,
        mask(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Call::SetupExperiment, mask(&[Instantiated])),
    (Call::EnterInitializationMode, mask(&[Instantiated])),
    (Call::ExitInitializationMode, mask(&[InitializationMode])),
    (Call::Terminate, mask(&[StepComplete, StepFailed])),
    (Call::Reset, mask(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error])),
    (Call::GetVariables, mask(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error])),
    (Call::SetVariables, mask(&[Instantiated, InitializationMode, StepComplete])),
    (
        Call::GetFmuState,
        mask(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (
        Call::UseFmuState,
        mask(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (
        Call::GetDirectionalDerivative,
        mask(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Call::SetRealInputDerivatives, mask(&[Instantiated, InitializationMode, StepComplete])),
    (Call::GetRealOutputDerivatives, mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])),
    (Call::DoStep, mask(&[StepComplete])),
    (Call::CancelStep, mask(&[StepInProgress])),
    (Call::GetStatus, mask(&[StepComplete, StepInProgress, StepFailed, Terminated])),
    (Call::EnterConfigurationMode, 0),
    (Call::ExitConfigurationMode, 0),
    (Call::EventMode, 0),
    (Call::GetVariableDependencies, 0),
    (Call::OtherInterface, 0),
];

pub fn allowed(standard: Standard, call: Call, mode: Mode) -> bool {
    let table = match standard {
        Standard::Fmi2 => TABLE,
        Standard::Fmi3 => TABLE3,
    };
    table.iter().find(|(c, _)| *c == call).is_some_and(|(_, m)| m & mode.bit() != 0)
}

/// Whether the standard has the call at all (a row that allows no state is a function of the
/// other standard, or of an interface or feature this FMU does not offer).
pub fn exists(standard: Standard, call: Call) -> bool {
    ALL.iter().any(|&m| allowed(standard, call, m))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_has_exactly_one_row() {
        let calls = [
            Call::SetDebugLogging,
            Call::FreeInstance,
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::GetVariables,
            Call::SetVariables,
            Call::GetFmuState,
            Call::UseFmuState,
            Call::GetDirectionalDerivative,
            Call::SetRealInputDerivatives,
            Call::GetRealOutputDerivatives,
            Call::DoStep,
            Call::CancelStep,
            Call::GetStatus,
            Call::EnterConfigurationMode,
            Call::ExitConfigurationMode,
            Call::EventMode,
            Call::GetVariableDependencies,
            Call::OtherInterface,
        ];
        for table in [TABLE, TABLE3] {
            for c in calls {
                assert_eq!(table.iter().filter(|(r, _)| *r == c).count(), 1, "{c:?}");
            }
            assert_eq!(table.len(), calls.len());
        }
        for st in [Standard::Fmi2, Standard::Fmi3] {
            for c in calls {
                assert!(!allowed(st, c, Fatal));
            }
        }
        // FMI 3.0 never enters the FMI 2.0-only states.
        for m in [StepInProgress, StepFailed, StepCanceled] {
            assert!(calls.iter().all(|&c| !allowed(Standard::Fmi3, c, m)), "{m:?}");
        }
    }

    #[test]
    fn spot_checks_against_the_standard() {
        let f2 = Standard::Fmi2;
        assert!(allowed(f2, Call::DoStep, StepComplete));
        assert!(!allowed(f2, Call::DoStep, StepFailed));
        assert!(allowed(f2, Call::Terminate, StepFailed));
        assert!(!allowed(f2, Call::Terminate, Instantiated));
        assert!(allowed(f2, Call::Reset, Error));
        assert!(!allowed(f2, Call::SetVariables, Terminated));
        assert!(allowed(f2, Call::GetStatus, StepFailed));
        let f3 = Standard::Fmi3;
        assert!(allowed(f3, Call::DoStep, StepComplete));
        assert!(allowed(f3, Call::EnterInitializationMode, Instantiated));
        assert!(!exists(f3, Call::SetupExperiment) && !exists(f3, Call::GetStatus) && !exists(f3, Call::EventMode));
        assert!(!exists(f2, Call::EnterConfigurationMode));
        assert!(allowed(f3, Call::Reset, Error) && !allowed(f3, Call::DoStep, Error));
        for m in ALL {
            assert_eq!(Mode::from_u8(m.to_u8()), Some(m));
        }
    }
}
