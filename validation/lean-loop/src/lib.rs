//! The fast path of `validation/study/lean.py`'s co-simulation loop, in one C call.
//!
//! Why: from Python every communication point costs two ctypes calls (`fmi2DoStep`, then
//! `fmi2GetReal` into the result row), about 1.5 µs each on an AMD EPYC host, plus the
//! interpreter's loop. Here the same calls, with the same arguments in the same order, run in a
//! native loop, about 9 ms less per default cycle (4,600 points); the FMU cannot tell the two
//! apart and the results are bit-identical (a test checks that).
//!
//! Only the fast path lives here: it stops at the first step that returns worse than
//! fmi2Warning, at a failed fmi2GetReal or when the wall-time budget is spent, and reports
//! where; Python then goes on exactly as fmpy does (the discard and retry rules stay there, in
//! one place). Without this library (not built, or a remote Dask worker) Python runs the same
//! loop itself.
//!
//! # Safety
//!
//! The caller (lean.py) passes the FMU's own exports as function pointers, a component that
//! FMU instantiated, and arrays of the stated lengths: `times` and `steps` of `n` doubles,
//! `vrs` of `nvr` value references, `rows` of `n` rows of `stride` doubles. That is the whole
//! contract; nothing of it can be checked from here.

#![allow(unsafe_code)]

use fmi_sys::fmi2::{fmi2Component, fmi2DoStepTYPE, fmi2GetRealTYPE, fmi2Status_fmi2Warning, fmi2ValueReference};
use std::time::{Duration, Instant};

/// Every step was taken and every row written.
pub const DONE: i32 = 0;
/// `fmi2DoStep` of step `k` (the returned count) returned `status` > fmi2Warning.
pub const STEP_FAILED: i32 = 1;
/// `fmi2GetReal` after step `k` returned `status` > fmi2Warning.
pub const GET_FAILED: i32 = 2;
/// The wall-time budget was spent before step `k` started.
pub const TIMED_OUT: i32 = 3;
/// A function pointer or an array was NULL: nothing was called.
pub const BAD_ARGUMENTS: i32 = 4;

/// Steps `k = 0 .. n`: `fmi2DoStep(c, times[k], steps[k], fmi2True)`, then
/// `fmi2GetReal(c, vrs, nvr, rows + k * stride)`, the budget checked before each step as
/// lean.py checks its deadline. Returns the number of steps whose row was written; `*outcome`
/// gets one of the codes above and `*status` the failing call's fmi2Status (0 otherwise).
/// `budget_s` is the wall time left for the run, in seconds (infinite: no limit).
///
/// # Safety
///
/// The module's contract: the FMU's own exports, its component, arrays of the stated lengths.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn triwheel_lean_steps(
    do_step: fmi2DoStepTYPE,
    get_real: fmi2GetRealTYPE,
    c: fmi2Component,
    times: *const f64,
    steps: *const f64,
    n: usize,
    vrs: *const fmi2ValueReference,
    nvr: usize,
    rows: *mut f64,
    stride: usize,
    budget_s: f64,
    outcome: *mut i32,
    status: *mut i32,
) -> usize {
    let (Some(do_step), Some(get_real)) = (do_step, get_real) else {
        return report(outcome, status, BAD_ARGUMENTS, 0, 0);
    };
    if times.is_null() || steps.is_null() || rows.is_null() || (nvr > 0 && vrs.is_null()) {
        return report(outcome, status, BAD_ARGUMENTS, 0, 0);
    }
    // An infinite or huge budget is no limit; a NaN one is spent at once, as in Python.
    let deadline = if budget_s.is_nan() {
        Some(Instant::now())
    } else {
        Duration::try_from_secs_f64(budget_s.max(0.0)).ok().and_then(|d| Instant::now().checked_add(d))
    };
    for k in 0..n {
        if deadline.is_some_and(|d| Instant::now() > d) {
            return report(outcome, status, TIMED_OUT, 0, k);
        }
        // SAFETY: k < n, so both reads are inside the caller's arrays of n doubles; the call is
        // the FMU's own export on its own component (the module's contract).
        let st = unsafe { do_step(c, *times.add(k), *steps.add(k), 1) };
        if st > fmi2Status_fmi2Warning {
            return report(outcome, status, STEP_FAILED, st as i32, k);
        }
        // SAFETY: row k of n rows of `stride` doubles is inside `rows`; vrs holds nvr references.
        let st = unsafe { get_real(c, vrs, nvr, rows.add(k * stride)) };
        if st > fmi2Status_fmi2Warning {
            return report(outcome, status, GET_FAILED, st as i32, k);
        }
    }
    report(outcome, status, DONE, 0, n)
}

fn report(outcome: *mut i32, status: *mut i32, code: i32, st: i32, k: usize) -> usize {
    // SAFETY: both are the caller's out-parameters (NULL is skipped).
    unsafe {
        if !outcome.is_null() {
            *outcome = code;
        }
        if !status.is_null() {
            *status = st;
        }
    }
    k
}
