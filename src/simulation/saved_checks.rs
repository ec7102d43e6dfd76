//! What a saved run must satisfy before it may replace a live one.
//!
//! A saved run comes back as bytes (an FMU state), and bytes are untrusted input: a checksum
//! only detects accidental damage, anyone can recompute it. So every part of the simulation a
//! saved run carries is checked against what a real run can hold: finite numbers, a platform
//! within bounds, an integrator step within the solver's limits, a filter and a last step whose
//! times agree with the run's. Here, next to [`Simulation`], because what a real run can hold
//! is the simulation's knowledge; the FMI layer checks only its own part (state machine, times
//! of the host) and calls [`Simulation::check_saved`] for the rest.

use super::Simulation;
use crate::integrator::AnyIntegrator;
use crate::state::{State, StateRate};
use std::fmt;

/// Why a saved run was refused: the first value found that no real run holds, named, with the
/// bound it breaks.
#[derive(Debug, Clone, PartialEq)]
pub struct Implausible(pub String);

impl fmt::Display for Implausible {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// How far apart two times that ought to be equal may lie, relative: hosts accumulate step
/// sizes and drift by a few ulps (fmpy at 60 Hz), which must not fail a step nor a restore,
/// while a real mismatch (a skipped or repeated step) is many orders larger.
pub fn time_tol(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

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

fn implausible<T>(msg: String) -> Result<T, Implausible> {
    Err(Implausible(msg))
}

/// `x` is a finite number.
pub fn finite(what: &str, x: f64) -> Result<(), Implausible> {
    if x.is_finite() { Ok(()) } else { implausible(format!("{what} = {x} is not finite")) }
}

/// `lo <= x <= hi` within [`time_tol`]; each bound comes with its name for the message.
pub fn time_between(what: &str, x: f64, lo: (&str, f64), hi: (&str, f64)) -> Result<(), Implausible> {
    finite(what, x)?;
    if x < lo.1 - time_tol(lo.1) {
        return implausible(format!("{what} = {x} s is before {} = {} s", lo.0, lo.1));
    }
    if x > hi.1 + time_tol(hi.1) {
        return implausible(format!("{what} = {x} s is after {} = {} s", hi.0, hi.1));
    }
    Ok(())
}

fn check_state(what: &str, st: &State) -> Result<(), Implausible> {
    if !st.is_finite() || !st.work_actuators.is_finite() || !st.work_contact.is_finite() {
        return implausible(format!("{what} has a value that is not finite"));
    }
    let p = st.base.pos;
    if p.amax() > POSITION_MAX {
        return implausible(format!("{what}: platform position {p:?} m is over {POSITION_MAX:e} m from the origin"));
    }
    let (w, v) = (st.base.twist.w.norm(), st.base.twist.v.norm());
    if v > SPEED_MAX || w > ANGULAR_SPEED_MAX {
        return implausible(format!(
            "{what}: platform speed {v:e} m/s or angular speed {w:e} rad/s is over {SPEED_MAX:e} m/s or {ANGULAR_SPEED_MAX:e} rad/s"
        ));
    }
    let n = st.base.rot.quaternion().norm();
    if (n - 1.0).abs() > QUATERNION_TOL {
        return implausible(format!("{what}: orientation quaternion has norm {n}, not 1"));
    }
    Ok(())
}

fn check_rate(what: &str, k: &StateRate) -> Result<(), Implausible> {
    if k.to_vec12().iter().all(|v| v.is_finite()) && k.power_actuators.is_finite() && k.power_contact.is_finite() {
        Ok(())
    } else {
        implausible(format!("{what} has a value that is not finite"))
    }
}

impl Simulation {
    /// Whether this simulation, rebuilt from a saved run's parameters with the saved state,
    /// integrator step, filter and last step put in ([`read_saved`](Self::read_saved)), is one
    /// a real run that started at `start_time` can be in. The gait plan is checked as it is
    /// read; the parameters must have passed [`Params::validate`](crate::Params::validate).
    pub fn check_saved(&self, start_time: f64) -> Result<(), Implausible> {
        // The saved times count from the start ([`Simulation::origin`]), which is `start_time`
        // for a simulation rebuilt for the saved run.
        let t = self.state.time;
        let start_time = start_time - self.origin;
        check_state("the platform state", &self.state)?;
        let sp = &self.params().solver;
        let h = self.integrator.next_step();
        // The adaptive methods' first step is at most 1e-4 s, which may exceed a small max_step.
        let h_max = match self.integrator {
            AnyIntegrator::Rk4(_) => sp.fixed_step,
            _ => sp.max_step.max(1e-4),
        };
        if !(h.is_finite() && h > 0.0 && h <= h_max) {
            return implausible(format!("the integrator's next step {h:e} s is not in (0, {h_max:e}] s"));
        }
        if let Some(f) = self.input.filter() {
            time_between("the target filter's time", f.t0, ("the start time", start_time), ("the simulation time", t))?;
            if let Some(x) = f.x.iter().chain(&f.xd).chain(&f.u).find(|v| !v.is_finite()) {
                return implausible(format!("the target filter holds {x}"));
            }
        }
        if let Some(d) = &self.dense {
            let dense_allowed = sp.dense_output
                && matches!(self.integrator, AnyIntegrator::Rosenbrock(_))
                && self.input.filter().is_none();
            if !dense_allowed {
                return implausible("it holds a dense-output step, which these parameters do not use".into());
            }
            let st = &d.step;
            check_state("the last step's start", &st.y0)?;
            check_state("the last step's end", &st.y1)?;
            for (what, k) in [("k1", &st.k1), ("k2", &st.k2), ("k3", &st.k3)] {
                check_rate(&format!("the last step's {what}"), k)?;
            }
            if !(st.h.is_finite() && st.h > 0.0 && st.h <= sp.max_step) {
                return implausible(format!(
                    "the last step's size {:e} s is not in (0, solver.max_step = {:e}] s",
                    st.h, sp.max_step
                ));
            }
            time_between(
                "the last step's start",
                st.y0.time,
                ("the start time", start_time),
                ("the simulation time", t),
            )?;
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
}
