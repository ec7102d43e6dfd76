//! Typed errors. Every message names the culprit (parameter, leg, target, time) so that a
//! user who sees it in a host's log can fix the input without reading our code.

use thiserror::Error;

/// Everything the library can refuse or fail at.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A parameter value breaks a rule; `name` is the structured name (`contact.k`, ...).
    #[error("parameter `{name}` = {value}: {rule}")]
    InvalidParameter { name: String, value: String, rule: String },

    /// A structured name that no parameter has.
    #[error("unknown parameter `{0}`")]
    UnknownParameter(String),

    /// A foot target the leg cannot reach. Distances in metres, in the leg's mount frame; no
    /// distance for a target that is not finite.
    #[error(
        "leg {leg} cannot reach target ({x:.6}, {y:.6}, {z:.6}) m in the platform frame at t = {time:.6} s: \
         {reason} ({}reach {reach_min:.6}..{reach_max:.6} m)",
        .distance.map_or(String::new(), |d| format!("planar distance {d:.6} m, "))
    )]
    Unreachable {
        leg: usize,
        time: f64,
        x: f64,
        y: f64,
        z: f64,
        distance: Option<f64>,
        reach_min: f64,
        reach_max: f64,
        reason: &'static str,
    },

    /// The integrator could not continue (step below its minimum, non-finite state, ...).
    #[error("integration failed at t = {time:.9} s: {cause}")]
    Integration { time: f64, cause: String },

    /// An input value that is not finite or not allowed.
    #[error("input `{name}` = {value}: {rule}")]
    InvalidInput { name: String, value: f64, rule: String },

    /// Reading or writing a parameter file.
    #[error("parameter file: {0}")]
    ParamFile(String),

    /// A file the parameters name (the height map of `terrain.file`): the message names the
    /// file and, for a malformed one, the line.
    #[error("{0}")]
    DataFile(String),
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub(crate) fn param(name: impl Into<String>, value: impl std::fmt::Display, rule: impl Into<String>) -> Self {
        Error::InvalidParameter { name: name.into(), value: value.to_string(), rule: rule.into() }
    }
}

impl Error {
    /// The same error with its time moved by `dt`: the simulation reports the times it counts
    /// from its start ([`Simulation::origin`](crate::Simulation::origin)) as absolute ones.
    pub fn shifted(self, dt: f64) -> Error {
        match self {
            Error::Unreachable { leg, time, x, y, z, distance, reach_min, reach_max, reason } => {
                Error::Unreachable { leg, time: time + dt, x, y, z, distance, reach_min, reach_max, reason }
            }
            Error::Integration { time, cause } => Error::Integration { time: time + dt, cause },
            other => other,
        }
    }
}
