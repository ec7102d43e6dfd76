"""A lean FMI 2.0 co-simulation loop that reproduces fmpy's `simulate_fmu` bit for bit.

Why not simply call `simulate_fmu(..., fmu_instance=inst)`: per run it re-inspects the
FMU's platforms, builds an `Input` and a `Recorder`, and per communication step creates
two ctypes arrays, a Python list and a tuple, and finally converts thousands of tuples into
a structured array. On the default cycle (4,600 steps) that is tens of ms per run, a
large share of a ~200 ms model run. Here the only Python work per step is one `fmi2DoStep`
and one `fmi2GetReal` straight into a preallocated float64 array.

What must match fmpy (0.3.x, fmpy/simulation.py: `simulate_fmu` -> `simulateCS`) so that
results are identical, not merely close:

- start and stop time: `defaultExperiment.startTime` (else 0) and the given stop time
  (else the default experiment's, else start + 1), both as float; tolerance from the
  default experiment, passed to `fmi2SetupExperiment` together with the stop time;
- start values: fmpy's own `apply_start_values` is called, twice, exactly as fmpy calls
  it (variables settable in the instantiated state before `fmi2EnterInitializationMode`,
  the rest inside initialization mode), so types, order and unit handling cannot drift;
  left-over names raise fmpy's "could not be set" exception after initialization;
- communication points: the n-th regular point is `start + n * interval` (not an
  accumulated sum), the step size `point - time`; a point beyond the stop time (and not
  `math.isclose` to it) becomes the stop time if the FMU can handle variable step sizes,
  otherwise the loop ends; the loop ends when time > stop or `isclose(time, stop)`.
  These points depend only on (start, stop, interval, capability), so they are computed
  once per scenario (`plan`) and reused;
- recorded rows: the initial row at the start time after initialization, then one row
  after every `fmi2DoStep`; on fmi2Discard fmpy asks `fmi2Terminated` and, if set, records
  one last row at `fmi2LastSuccessfulTime` and stops; if not set it records the unchanged
  time again and retries the same step (kept here, bounded only by the timeout);
- any other status worse than fmi2Warning raises fmpy's `FMICallException` (here its
  subclass `StepFailed`, which also carries the rows recorded before the failed step, so that
  a study can tell a run that sank or fell before the model gave up from one that failed);
- `fmi2Terminate` at the end.

The timeout (wall clock, checked between steps) is ours: fmpy's own timeout silently
returns a truncated result, which a study must not mistake for a finished run.

The fast path (every step succeeds) runs in native code when the helper library
`triwheel-lean-loop` (validation/lean-loop, built with the workspace) is found: the same
fmi2DoStep / fmi2GetReal calls with the same arguments, without two ctypes round trips and an
interpreter loop per communication point (about 9 ms of a default cycle's run). Without it
(not built, or a remote Dask worker that got only this package) Python runs the same loop;
the FMU cannot tell the two apart, so the results are the same bits (tested).
"""

from __future__ import annotations

import ctypes
import os
import sys
import time as _time
from math import isclose
from pathlib import Path

import numpy as np
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated, fmi2Warning
from fmpy.simulation import apply_start_values, settable_in_initialization_mode, settable_in_instantiated

# fmi2GetReal(component, const vr*, size_t n, fmi2Real* value) called with plain addresses,
# so a row of the result array can be written without building a ctypes object per step.
_GET_REAL = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p)


# Outcome codes of triwheel_lean_steps (validation/lean-loop/src/lib.rs).
_DONE, _STEP_FAILED, _GET_FAILED, _TIMED_OUT = 0, 1, 2, 3
_NATIVE_ENV = "TRIWHEEL_LEAN_LOOP"


NATIVE_NAME = {"win32": "triwheel_lean_loop.dll", "darwin": "libtriwheel_lean_loop.dylib"}.get(
    sys.platform, "libtriwheel_lean_loop.so"
)


def native_library():
    """The helper library's path, or None: $TRIWHEEL_LEAN_LOOP (a path, or "python" for none),
    else a copy packaged in the wheel (triwheel_study/native/), else the workspace's release
    build next to this package (validation/triwheel_study -> target/release)."""
    env = os.environ.get(_NATIVE_ENV)
    if env is not None:
        return None if env in ("", "python") else env
    here = Path(__file__).resolve().parent
    for path in (here / "native" / NATIVE_NAME, here.parent.parent / "target" / "release" / NATIVE_NAME):
        if path.is_file():
            return str(path)
    return None


_REPORTED = []


def report_python_loop(file=None):
    """Says once per process that the runs go through the Python loop because no helper was
    found: same results, but slower, and an installed package that silently lost its fast path
    would look like a slow machine. Quiet when $TRIWHEEL_LEAN_LOOP asked for Python."""
    if _REPORTED or os.environ.get(_NATIVE_ENV) is not None:
        return
    _REPORTED.append(True)
    print(
        f"note: the study loop's native helper ({NATIVE_NAME}) is neither packaged nor built here; "
        "the runs use the Python loop (the same results, about 9 ms more per 4.6 s cycle). "
        f"Build it (cargo build --release -p triwheel-lean-loop), or {_NATIVE_ENV}=PATH names one, "
        f"{_NATIVE_ENV}=python chooses the Python loop without this note",
        file=file or sys.stderr,
    )


_NATIVE = {}


def _native_steps(path):
    """triwheel_lean_steps of the library at `path` (loaded once per process), or None."""
    if path is None:
        return None
    if path not in _NATIVE:
        try:
            f = ctypes.CDLL(path).triwheel_lean_steps
        except (OSError, AttributeError):
            f = None  # a stale or foreign file: the Python loop, as without one
        else:
            vp, sz = ctypes.c_void_p, ctypes.c_size_t
            f.argtypes = [vp, vp, vp, vp, vp, sz, vp, sz, vp, sz, ctypes.c_double, vp, vp]
            f.restype = sz
        _NATIVE[path] = f
    return _NATIVE[path]


class StepFailed(FMICallException):
    """fmi2DoStep failed (fmpy's exception); `partial` is the Result up to the last good step."""

    def __init__(self, status, partial):
        super().__init__(function="fmi2DoStep", status=status)
        self.partial = partial


class Timeout(Exception):
    """A run exceeded its wall-time budget; `t` is the last communication point reached."""

    def __init__(self, seconds, t):
        super().__init__(f"timeout after {seconds:g} s at t = {t:.6g} s")
        self.seconds, self.t = seconds, t


def times(md, stop_time):
    """(start, stop, tolerance) exactly as simulate_fmu derives them."""
    ex = md.defaultExperiment
    start = float(ex.startTime) if ex is not None and ex.startTime is not None else 0.0
    if stop_time is None:
        stop_time = ex.stopTime if ex is not None and ex.stopTime is not None else start + 1.0
    tol = ex.tolerance if ex is not None else None
    return start, float(stop_time), tol


def plan(start, stop, interval, can_vary):
    """Communication points of fmpy's co-simulation loop, assuming every step succeeds.

    -> (t, h, n_regular_steps_after) as three lists: step k goes from t[k] by h[k] to
    t[k] + h[k] == next point (computed as fmpy does, start + n * interval, not t + h).
    """
    ts, hs, nxt = [], [], []
    t, n = start, 0
    while True:
        if t > stop or isclose(t, stop):
            break
        regular = start + (n + 1) * interval
        point = regular
        # fmpy also compares with the next input event; without input signals it is +inf.
        if point > stop and not isclose(point, stop):
            if can_vary:
                point = stop
            else:
                break
        ts.append(t)
        hs.append(point - t)
        nxt.append(point)
        t = point
        if isclose(t, regular):
            n += 1
    return ts, hs, nxt


class Outputs:
    """Value references of the recorded variables, in the order of the result columns."""

    def __init__(self, md, names):
        by_name = {v.name: v for v in md.modelVariables}
        missing = [n for n in names if n not in by_name]
        if missing:
            raise KeyError(f"variables not in the FMU: {missing}")
        bad = [n for n in names if by_name[n].type != "Real" or by_name[n].shape]
        if bad:
            raise TypeError(f"the lean loop records scalar Real variables only, not {bad}")
        self.names = list(names)
        self.vr = (ctypes.c_uint * len(names))(*[by_name[n].valueReference for n in names])


class Result:
    """Columns of one run: `res["time"]`, `res[name]` (views into a reused buffer, valid
    until the next run on the same Runner; copy them to keep them)."""

    def __init__(self, buf, names, n_rows):
        self.array = buf[:n_rows]
        self._col = {"time": 0, **{n: k + 1 for k, n in enumerate(names)}}

    def __getitem__(self, name):
        return self.array[:, self._col[name]]

    def __contains__(self, name):
        return name in self._col

    def keys(self):
        return self._col.keys()


class Runner:
    """Runs the lean loop on one fmpy FMU2Slave; caches plans and buffers per scenario.

    The caller owns the instance lifecycle (instantiate / reset / free); a Runner must be
    re-bound (`bind`) after the instance was re-created, since the ctypes function
    pointers belong to the loaded library.
    """

    def __init__(self, md, native=True):
        """native: use the helper library for the fast path when it is found (False: the
        Python loop always; a path: that library)."""
        self.md = md
        path = native_library() if native is True else (native or None)
        self._native = _native_steps(path)
        self.can_vary = bool(md.coSimulation.canHandleVariableCommunicationStepSize)
        self._plans = {}
        self._outputs = {}
        self._buf = None
        self.fmu = None

    def bind(self, fmu):
        self.fmu = fmu
        self._do_step = fmu.dll.fmi2DoStep  # argtypes/restype set by fmpy
        self._get_real = _GET_REAL(ctypes.cast(fmu.dll.fmi2GetReal, ctypes.c_void_p).value)
        self._do_step_ptr = ctypes.cast(fmu.dll.fmi2DoStep, ctypes.c_void_p).value
        self._get_real_ptr = ctypes.cast(fmu.dll.fmi2GetReal, ctypes.c_void_p).value

    @property
    def native(self) -> bool:
        """Whether the fast path runs in the helper library."""
        return self._native is not None

    def outputs(self, names) -> Outputs:
        key = tuple(names)
        o = self._outputs.get(key)
        if o is None:
            o = self._outputs[key] = Outputs(self.md, names)
        return o

    def _plan(self, start, stop, interval):
        key = (start, stop, interval)
        p = self._plans.get(key)
        if p is None:
            if len(self._plans) > 8:
                self._plans.clear()
            ts, hs, nxt = plan(start, stop, interval, self.can_vary)
            p = self._plans[key] = (
                ts,
                hs,
                nxt,
                np.array(nxt, dtype=np.float64),
                np.array(ts, dtype=np.float64),
                np.array(hs, dtype=np.float64),
            )
        return p

    def _buffer(self, rows, cols):
        b = self._buf
        if b is None or b.shape[0] < rows or b.shape[1] != cols:
            b = self._buf = np.empty((rows, cols), dtype=np.float64)
        return b

    def run(self, start_values, stop_time, output_interval, names, timeout=None, state=None) -> Result:
        """One initialized-to-terminated run on the bound (fresh or reset) instance.

        state: the FMU's serialized state right after fmi2ExitInitializationMode of these very
        start values and stop time (model.Preflight.check_state); the run restores it
        (fmi2DeSerializeFMUstate, fmi2SetFMUstate) instead of initializing, and goes on as
        fmpy would from there: the FMU restores everything it computed at initialization,
        so the rows are the same bits (tested), without planning the walk a second time.
        """
        fmu, md = self.fmu, self.md
        t_wall = _time.perf_counter()
        start, stop, tol = times(md, stop_time)
        out = self.outputs(names)
        ts, hs, nxt, nxt_arr, ts_arr, hs_arr = self._plan(start, stop, output_interval)
        rest = None
        if state is not None:
            try:
                fs = fmu.deSerializeFMUstate(state)
                try:
                    fmu.setFMUstate(fs)
                finally:
                    fmu.freeFMUstate(fs)
            except FMICallException:
                # not a state this build can restore (the FMU said why in its log): initialize
                fmu.reset()
                state = None
        if state is None:
            fmu.setupExperiment(tolerance=tol, startTime=start, stopTime=stop)
            rest = apply_start_values(fmu, md, start_values, settable=settable_in_instantiated)
            fmu.enterInitializationMode()
            rest = apply_start_values(fmu, md, rest, settable=settable_in_initialization_mode)
            fmu.exitInitializationMode()
        if rest:
            raise Exception("The start values for the following variables could not be set: " + ", ".join(rest.keys()))
        n_vr = len(out.names)
        cols = n_vr + 1
        buf = self._buffer(len(ts) + 2, cols)
        comp, vr = fmu.component, ctypes.addressof(out.vr)
        do_step, get_real = self._do_step, self._get_real
        row_bytes = cols * 8

        base = buf.ctypes.data

        def sample(row, t):
            nonlocal buf, base
            if row >= buf.shape[0]:  # only after non-terminating discards (retried steps)
                grown = np.empty((2 * buf.shape[0], cols))
                grown[:row] = buf[:row]
                buf = self._buf = grown
                base = buf.ctypes.data
            buf[row, 0] = t
            st = get_real(comp, vr, n_vr, base + row * row_bytes + 8)
            if st > fmi2Warning:
                raise FMICallException(function="fmi2GetReal", status=st)

        sample(0, start)
        k, n = 0, len(ts)
        deadline = t_wall + timeout if timeout is not None else float("inf")
        perf = _time.perf_counter
        # Fast path while every step succeeds: row k+1 is the state at nxt[k], so the time
        # column is filled from the plan afterwards instead of per step.
        addr = base + row_bytes + 8
        st = 0
        if self._native is not None and n:
            # The same loop in the helper library (module docstring); it stops where this
            # one would and says why.
            outcome, status = ctypes.c_int(0), ctypes.c_int(0)
            k = self._native(
                self._do_step_ptr,
                self._get_real_ptr,
                comp,
                ts_arr.ctypes.data,
                hs_arr.ctypes.data,
                n,
                vr,
                n_vr,
                addr,
                cols,
                deadline - perf(),
                ctypes.byref(outcome),
                ctypes.byref(status),
            )
            if outcome.value == _TIMED_OUT:
                buf[1 : k + 1, 0] = nxt_arr[:k]
                raise Timeout(timeout, nxt[k - 1] if k else start)
            if outcome.value == _GET_FAILED:
                raise FMICallException(function="fmi2GetReal", status=status.value)
            if outcome.value == _STEP_FAILED:
                st = status.value
            elif outcome.value != _DONE:
                raise RuntimeError(f"triwheel_lean_steps: outcome {outcome.value}")
        else:
            while k < n:
                if perf() > deadline:
                    buf[1 : k + 1, 0] = nxt_arr[:k]
                    raise Timeout(timeout, nxt[k - 1] if k else start)
                st = do_step(comp, ts[k], hs[k], 1)
                if st > fmi2Warning:
                    break
                st = get_real(comp, vr, n_vr, addr)
                if st > fmi2Warning:
                    raise FMICallException(function="fmi2GetReal", status=st)
                addr += row_bytes
                k += 1
        buf[1 : k + 1, 0] = nxt_arr[:k]
        row = k + 1
        t = nxt[k - 1] if k else start
        # Slow path after a step that did not succeed, exactly as fmpy goes on.
        while k < n:
            if st <= fmi2Warning:  # a retried step (below) came back fine
                t = nxt[k]
                k += 1
            elif st != fmi2Discard:
                raise StepFailed(st, Result(buf, out.names, row))
            elif fmu.getBooleanStatus(fmi2Terminated):
                t = fmu.getRealStatus(fmi2LastSuccessfulTime)
                sample(row, t)
                row += 1
                break
            # (not terminated: fmpy records the unchanged time and retries the same step)
            sample(row, t)
            row += 1
            if k >= n:
                break
            if perf() > deadline:
                raise Timeout(timeout, t)
            st = do_step(comp, ts[k], hs[k], 1)
        fmu.terminate()
        return Result(buf, out.names, row)
