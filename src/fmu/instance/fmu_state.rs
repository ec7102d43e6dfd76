//! fmi2GetFMUstate / fmi2SetFMUstate on [`Snapshot`]s, the registry of the states this
//! instance handed out, and the entry points of the serialized form ([`state_format`](crate::fmu::state_format)
//! has the layout). Separate from `instance.rs` so that the instance file keeps the life cycle
//! alone; a child module, so it works on the instance's private fields.

use super::Instance;
use crate::Simulation;
use crate::fmu::logger::Status;
use crate::fmu::snapshot::Snapshot;
use crate::fmu::state_format;
use crate::fmu::state_machine::{Call, Mode};

impl Instance {
    pub fn snapshot(&self) -> Result<Snapshot, Status> {
        self.check(Call::GetFmuState, &self.fname("fmi2GetFMUstate"))?;
        Ok(Snapshot {
            mode: self.mode,
            params: self.params,
            terrain_file: self.terrain_file.clone(),
            inputs: self.inputs,
            mode_input: self.mode_input,
            start_time: self.start_time,
            stop_time: self.stop_time,
            sim: if matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
                None
            } else {
                self.sim.clone()
            },
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
        })
    }

    pub fn restore(&mut self, s: &Snapshot) -> Status {
        if let Err(st) = self.check(Call::UseFmuState, &self.fname("fmi2SetFMUstate")) {
            return st;
        }
        self.mode = s.mode;
        self.params = s.params;
        self.terrain_file = s.terrain_file.clone();
        self.inputs = s.inputs;
        self.mode_input = s.mode_input;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.sim = s.sim.clone();
        self.last_successful_time = s.last_successful_time;
        self.terminated = s.terminated;
        self.outputs_valid = false;
        self.logger.log(
            Status::Ok,
            &format!(
                "{}: state {} at t = {}",
                self.fname("fmi2SetFMUstate"),
                self.standard.mode_name(s.mode),
                self.current_time()
            ),
        );
        Status::Ok
    }

    pub fn register_state(&mut self, addr: usize) {
        self.states.push(addr);
    }
    pub fn owns_state(&self, addr: usize) -> bool {
        self.states.contains(&addr)
    }
    pub fn unregister_state(&mut self, addr: usize) -> bool {
        match self.states.iter().position(|&a| a == addr) {
            Some(i) => {
                self.states.swap_remove(i);
                true
            }
            None => false,
        }
    }
    /// States still alive when the instance is freed (the host forgot them).
    pub fn take_states(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.states)
    }

    pub fn check_use_state(&self, fname: &str) -> Result<(), Status> {
        self.check(Call::UseFmuState, fname)
    }

    /// The FMU state as bytes ([`state_format`] has the layout).
    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        state_format::serialize(&self.table, s)
    }

    /// Inverse of [`serialize`](Self::serialize); any damage gives a message, never a
    /// half-built state.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        // The saved plan replaces the initial one, so none is made (Simulation::for_saved_run).
        let map = |name: &str| super::strings::load_map(self.resources.as_ref(), name);
        state_format::deserialize(&self.table, bytes, map, Simulation::for_saved_run)
    }
}
