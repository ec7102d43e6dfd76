//! What a deserialized FMU state must satisfy before it may replace anything.
//!
//! The checksum of a serialized state (FNV-1a 64) only detects accidental damage: anyone can
//! recompute it, so a state is untrusted input like any other. Every field is checked here
//! against the values a state taken from a real instance can hold: the state-machine mode
//! among those a synchronous Co-Simulation FMU reaches and can be asked for its state in,
//! flags that agree with the mode, finite numbers, times that agree with each other, with the
//! start and stop times and with the integrator's last step, and step sizes within the solver's
//! parameters (the parameters themselves pass [`crate::params::Params::validate`] before the
//! simulation is rebuilt). A refused state never reaches the instance.

use super::instance::{Snapshot, time_tol};
use super::state_machine::Mode;
use super::variables::{Role, Table};
use crate::Simulation;
use crate::integrator::AnyIntegrator;
use crate::params::Params;
use crate::state::{State, StateRate};

/// Modes an instance can be in when fmi2GetFMUstate succeeds: StepInProgress and StepCanceled
/// never occur (fmi2DoStep is synchronous) and Fatal allows no call at all.
const MODES: [Mode; 6] =
    [Mode::Instantiated, Mode::InitializationMode, Mode::StepComplete, Mode::StepFailed, Mode::Terminated, Mode::Error];

/// Largest distance of the platform from the world origin in a state, m: far beyond any walk
/// (a million cycles of the default gait is 180 km), near enough that positions keep their
/// resolution.
const POSITION_MAX: f64 = 1e7;

/// Largest platform speed, m/s, and angular speed, rad/s, in a state: a hundred times what
/// the fastest gait and the hardest landing give, far below what makes the dynamics overflow.
const SPEED_MAX: f64 = 1e3;
const ANGULAR_SPEED_MAX: f64 = 1e4;

/// How far a stored unit quaternion may be from norm 1 (the integrators renormalise).
const QUATERNION_TOL: f64 = 1e-9;

fn err<T>(msg: impl Into<String>) -> Result<T, String> {
    Err(format!("refused: {}", msg.into()))
}

fn finite(what: &str, x: f64) -> Result<(), String> {
    if x.is_finite() { Ok(()) } else { err(format!("{what} = {x} is not finite")) }
}

/// `lo <= x <= hi` within the time tolerance of the FMU's interface.
fn time_between(what: &str, x: f64, lo: (&str, f64), hi: (&str, f64)) -> Result<(), String> {
    finite(what, x)?;
    if x < lo.1 - time_tol(lo.1) {
        return err(format!("{what} = {x} s is before {} = {} s", lo.0, lo.1));
    }
    if x > hi.1 + time_tol(hi.1) {
        return err(format!("{what} = {x} s is after {} = {} s", hi.0, hi.1));
    }
    Ok(())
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
        check_simulation(sim, &s.params, s.start_time)?;
    }
    Ok(())
}

fn check_state(what: &str, st: &State) -> Result<(), String> {
    if !st.is_finite() || !st.work_actuators.is_finite() || !st.work_contact.is_finite() {
        return err(format!("{what} has a value that is not finite"));
    }
    let p = st.base.pos;
    if p.amax() > POSITION_MAX {
        return err(format!("{what}: platform position {p:?} m is over {POSITION_MAX:e} m from the origin"));
    }
    let (w, v) = (st.base.twist.w.norm(), st.base.twist.v.norm());
    if v > SPEED_MAX || w > ANGULAR_SPEED_MAX {
        return err(format!(
            "{what}: platform speed {v:e} m/s or angular speed {w:e} rad/s is over {SPEED_MAX:e} m/s or {ANGULAR_SPEED_MAX:e} rad/s"
        ));
    }
    let n = st.base.rot.quaternion().norm();
    if (n - 1.0).abs() > QUATERNION_TOL {
        return err(format!("{what}: orientation quaternion has norm {n}, not 1"));
    }
    Ok(())
}

fn check_rate(what: &str, k: &StateRate) -> Result<(), String> {
    if k.to_vec12().iter().all(|v| v.is_finite()) && k.power_actuators.is_finite() && k.power_contact.is_finite() {
        Ok(())
    } else {
        err(format!("{what} has a value that is not finite"))
    }
}

/// The simulation rebuilt from the state's parameters, with the stored state, integrator
/// memory, filter and last step put in.
fn check_simulation(sim: &Simulation, params: &Params, start_time: f64) -> Result<(), String> {
    let t = sim.time();
    check_state("the platform state", &sim.state)?;
    let sp = &params.solver;
    let h = sim.integrator.next_step();
    // The adaptive methods' first step is at most 1e-4 s, which may exceed a small max_step.
    let h_max = match sim.integrator {
        AnyIntegrator::Rk4(_) => sp.fixed_step,
        _ => sp.max_step.max(1e-4),
    };
    if !(h.is_finite() && h > 0.0 && h <= h_max) {
        return err(format!("the integrator's next step {h:e} s is not in (0, {h_max:e}] s"));
    }
    if let Some(f) = sim.input.filter() {
        time_between("the target filter's time", f.t0, ("the start time", start_time), ("the simulation time", t))?;
        if let Some(x) = f.x.iter().chain(&f.xd).chain(&f.u).find(|v| !v.is_finite()) {
            return err(format!("the target filter holds {x}"));
        }
    }
    if let Some(d) = &sim.dense {
        let dense_allowed =
            sp.dense_output && matches!(sim.integrator, AnyIntegrator::Rosenbrock(_)) && sim.input.filter().is_none();
        if !dense_allowed {
            return err("it holds a dense-output step, which these parameters do not use");
        }
        let st = &d.step;
        check_state("the last step's start", &st.y0)?;
        check_state("the last step's end", &st.y1)?;
        for (what, k) in [("k1", &st.k1), ("k2", &st.k2), ("k3", &st.k3)] {
            check_rate(&format!("the last step's {what}"), k)?;
        }
        if !(st.h.is_finite() && st.h > 0.0 && st.h <= sp.max_step) {
            return err(format!(
                "the last step's size {:e} s is not in (0, solver.max_step = {:e}] s",
                st.h, sp.max_step
            ));
        }
        time_between("the last step's start", st.y0.time, ("the start time", start_time), ("the simulation time", t))?;
        time_between(
            "the last step's end",
            st.y1.time,
            ("the simulation time", t),
            ("its start plus its size", st.y0.time + st.h),
        )?;
        time_between(
            "the last step's end",
            st.y1.time,
            ("its start plus its size", st.y0.time + st.h),
            ("its start plus its size", st.y0.time + st.h),
        )?;
    }
    Ok(())
}
