//! The FMI 2.0 Co-Simulation state machine as one table (standard section 4.2.4).
//!
//! A single table rather than checks scattered over the functions, so that "which call is
//! legal when" can be read, tested and compared with the standard in one place. Entries the
//! standard marks as conditional (which variables may be set or read) are allowed here and
//! narrowed per variable by the instance.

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
}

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
];

pub fn allowed(call: Call, mode: Mode) -> bool {
    TABLE.iter().find(|(c, _)| *c == call).is_some_and(|(_, m)| m & mode.bit() != 0)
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
        ];
        for c in calls {
            assert_eq!(TABLE.iter().filter(|(r, _)| *r == c).count(), 1, "{c:?}");
            assert!(!allowed(c, Fatal));
        }
        assert_eq!(TABLE.len(), calls.len());
    }

    #[test]
    fn spot_checks_against_the_standard() {
        assert!(allowed(Call::DoStep, StepComplete));
        assert!(!allowed(Call::DoStep, StepFailed));
        assert!(allowed(Call::Terminate, StepFailed));
        assert!(!allowed(Call::Terminate, Instantiated));
        assert!(allowed(Call::Reset, Error));
        assert!(!allowed(Call::SetVariables, Terminated));
        assert!(allowed(Call::GetStatus, StepFailed));
        for m in ALL {
            assert_eq!(Mode::from_u8(m.to_u8()), Some(m));
        }
    }
}
