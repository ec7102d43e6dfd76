//! What a deserialized FMU state must satisfy before it may replace anything.
//!
//! The checksum of a serialized state (FNV-1a 64) only detects accidental damage: anyone can
//! recompute it, so a state is untrusted input like any other. Every field is checked against
//! the values a state taken from a real instance can hold. Here the instance's part: the
//! state-machine mode among those a synchronous Co-Simulation FMU reaches and can be asked for
//! its state in, flags that agree with the mode, finite numbers, inputs in range, times that
//! agree with each other and with the start and stop times. The simulation's part (platform,
//! integrator step, filter, last step) is
//! [`Simulation::check_saved`](crate::Simulation::check_saved), which knows what a run can hold
//! (the parameters themselves pass [`crate::params::Params::validate`] before the simulation is
//! rebuilt). A refused state never reaches the instance.

use crate::fmu::snapshot::Snapshot;
use crate::fmu::state_machine::Mode;
use crate::fmu::variables::{Role, Table};
use crate::simulation::saved_checks::{self, Implausible};

/// Modes an instance can be in when fmi2GetFMUstate succeeds: StepInProgress and StepCanceled
/// never occur (fmi2DoStep is synchronous) and Fatal allows no call at all.
const MODES: [Mode; 6] =
    [Mode::Instantiated, Mode::InitializationMode, Mode::StepComplete, Mode::StepFailed, Mode::Terminated, Mode::Error];

fn err<T>(msg: impl Into<String>) -> Result<T, String> {
    Err(refused(Implausible(msg.into())))
}

fn refused(e: Implausible) -> String {
    format!("refused: {e}")
}

fn finite(what: &str, x: f64) -> Result<(), String> {
    saved_checks::finite(what, x).map_err(refused)
}

fn time_between(what: &str, x: f64, lo: (&str, f64), hi: (&str, f64)) -> Result<(), String> {
    saved_checks::time_between(what, x, lo, hi).map_err(refused)
}

/// The mode, flags and times of the instance around the simulation.
pub fn check_snapshot(s: &Snapshot, table: &Table) -> Result<(), String> {
    if !MODES.contains(&s.mode) {
        return err(format!("state-machine state {} is not one an FMU state can be taken in", s.mode.name()));
    }
    finite("the start time", s.start_time)?;
    if let Some(stop) = s.stop_time {
        finite("the stop time", stop)?;
        if stop < s.start_time {
            return err(format!("stop time {stop} s is before the start time {} s", s.start_time));
        }
    }
    finite("the last successful time", s.last_successful_time)?;
    for v in &table.vars {
        if let (Role::Input(k), Some(r)) = (v.role, v.range)
            && !(s.inputs[k].is_finite() && r.contains(s.inputs[k]))
        {
            return err(format!("input {} = {} is outside {r}", v.name, s.inputs[k]));
        }
    }
    let needs_sim = matches!(s.mode, Mode::StepComplete | Mode::StepFailed | Mode::Terminated);
    let no_sim = matches!(s.mode, Mode::Instantiated | Mode::InitializationMode);
    match (&s.sim, needs_sim, no_sim) {
        (None, true, _) => return err(format!("state {} has no simulation", s.mode.name())),
        (Some(_), _, true) => {
            return err(format!(
                "state {} carries a simulation (it is built at fmi2ExitInitializationMode)",
                s.mode.name()
            ));
        }
        _ => {}
    }
    // fmi2Discard sets the flag and StepFailed; fmi2Terminate keeps it; nothing else sets it.
    if s.terminated != (s.mode == Mode::StepFailed) && !(s.mode == Mode::Terminated) {
        return err(format!("the terminated flag is {} in state {}", s.terminated, s.mode.name()));
    }
    if let Some(sim) = &s.sim {
        let t = sim.time();
        let stop = s.stop_time.unwrap_or(f64::INFINITY);
        time_between("the simulation time", t, ("the start time", s.start_time), ("the stop time", stop))?;
        time_between(
            "the last successful time",
            s.last_successful_time,
            ("the simulation time", t),
            ("the simulation time", t),
        )?;
        sim.check_saved(s.start_time).map_err(refused)?;
    }
    Ok(())
}
