//! What differs between FMI 2.0 and FMI 3.0 for the common instance: the functions' names in
//! messages, the states' names, which state allows which call ([`state_machine`](super::state_machine)
//! has both tables), and which variable types a typed getter or setter takes.

use super::state_machine::Mode;
use super::variables::{Typed, Variable};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// The typed accessors of the instance, named for what they move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// fmi2Get/SetReal, fmi3Get/SetFloat64.
    Real,
    /// fmi2Get/SetInteger (Integer and enumeration variables), fmi3Get/SetInt32 (Int32 only).
    Integer,
    /// fmi3Get/SetInt64: the enumerations (FMI 3.0 gives them 64 bits).
    Enumeration,
    /// fmi2Get/SetBoolean, fmi3Get/SetBoolean.
    Boolean,
    /// fmi2Get/SetString, fmi3Get/SetString.
    String,
}

impl Standard {
    /// The name of the function `fmi2_name` (an FMI 2.0 name, as the instance's code writes
    /// them) in this standard.
    pub fn name(self, fmi2_name: &'static str) -> std::borrow::Cow<'static, str> {
        if self == Standard::Fmi2 {
            return fmi2_name.into();
        }
        let renamed = match fmi2_name {
            "fmi2Instantiate" => "fmi3InstantiateCoSimulation",
            "fmi2SetupExperiment" => "fmi3EnterInitializationMode",
            "fmi2GetReal" => "fmi3GetFloat64",
            "fmi2SetReal" => "fmi3SetFloat64",
            "fmi2GetInteger" => "fmi3GetInt32",
            "fmi2SetInteger" => "fmi3SetInt32",
            "fmi2GetFMUstate" => "fmi3GetFMUState",
            "fmi2SetFMUstate" => "fmi3SetFMUState",
            "fmi2FreeFMUstate" => "fmi3FreeFMUState",
            "fmi2SerializedFMUstateSize" => "fmi3SerializedFMUStateSize",
            "fmi2SerializeFMUstate" => "fmi3SerializeFMUState",
            "fmi2DeSerializeFMUstate" => "fmi3DeserializeFMUState",
            other => return other.replacen("fmi2", "fmi3", 1).into(),
        };
        renamed.into()
    }

    /// The standard's name of a state.
    pub fn mode_name(self, m: Mode) -> &'static str {
        match (self, m) {
            (Standard::Fmi3, Mode::StepComplete) => "StepMode",
            (Standard::Fmi3, Mode::Error) => "Error (after fmi3Error; fmi3Reset or fmi3FreeInstance)",
            (_, m) => m.name(),
        }
    }

    /// Whether the accessor takes `var`, and the standard's type names for a refusal.
    pub fn accepts(self, access: Access, var: &Variable) -> bool {
        let t = var.typed();
        match (self, access) {
            (_, Access::Real) => t == Typed::Float64,
            (Standard::Fmi2, Access::Integer) => matches!(t, Typed::Int32 | Typed::Enumeration),
            (Standard::Fmi3, Access::Integer) => t == Typed::Int32,
            (Standard::Fmi2, Access::Enumeration) => false,
            (Standard::Fmi3, Access::Enumeration) => t == Typed::Enumeration,
            (_, Access::Boolean) => t == Typed::Boolean,
            (_, Access::String) => t == Typed::String,
        }
    }

    /// The type a variable has in this standard, as its modelDescription writes it.
    pub fn type_name(self, t: Typed) -> &'static str {
        match (self, t) {
            (Standard::Fmi2, Typed::Float64) => "Real",
            (Standard::Fmi2, Typed::Int32 | Typed::Enumeration) => "Integer",
            (_, Typed::Boolean) => "Boolean",
            (_, Typed::String) => "String",
            (Standard::Fmi3, Typed::Float64) => "Float64",
            (Standard::Fmi3, Typed::Int32) => "Int32",
            (Standard::Fmi3, Typed::Enumeration) => "Enumeration",
        }
    }

    /// What an accessor takes, for messages.
    pub fn access_name(self, access: Access) -> &'static str {
        match (self, access) {
            (Standard::Fmi2, Access::Real) => "Real",
            (Standard::Fmi2, Access::Integer | Access::Enumeration) => "Integer",
            (_, Access::Boolean) => "Boolean",
            (_, Access::String) => "String",
            (Standard::Fmi3, Access::Real) => "Float64",
            (Standard::Fmi3, Access::Integer) => "Int32",
            (Standard::Fmi3, Access::Enumeration) => "Enumeration (Int64)",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmi3_names_follow_the_standard() {
        assert_eq!(Standard::Fmi3.name("fmi2DoStep"), "fmi3DoStep");
        assert_eq!(Standard::Fmi3.name("fmi2DeSerializeFMUstate"), "fmi3DeserializeFMUState");
        assert_eq!(Standard::Fmi3.name("fmi2GetReal"), "fmi3GetFloat64");
        assert_eq!(Standard::Fmi2.name("fmi2GetReal"), "fmi2GetReal");
    }
}
