//! An FMU state as the instance hands it out (fmi2GetFMUstate) and takes it back: the instance's
//! fields and its simulation. Its own module below the instance, so that the serialized form
//! (`state_format.rs`) and the checks of a decoded state (`state_checks.rs`) use it without
//! importing the instance they are used by.

use crate::Simulation;
use crate::fmu::state_machine::Mode;
use crate::fmu::variables::N_INPUTS;
use crate::params::Params;

/// Everything the next step depends on: restoring it and stepping gives bit-identical
/// results (the simulation itself is a complete snapshot by construction).
#[derive(Clone)]
pub struct Snapshot {
    pub(super) mode: Mode,
    pub(super) params: Params,
    /// `terrain.file` as the host set it (its map's content hash is `params.terrain.map`).
    pub(super) terrain_file: String,
    pub(super) inputs: [f64; N_INPUTS],
    pub(super) mode_input: i64,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) sim: Option<Simulation>,
    pub(super) last_successful_time: f64,
    pub(super) terminated: bool,
}
