"""What runs on a Dask worker: chunks of points, each simulated by the lean loop, never raising.

Each worker process keeps one extracted FMU and one instance per FMU content hash: the
extraction (2.6 MB zip) and the dlopen/instantiate cost more than a short run, and
`fmi2Reset` brings the instance back to its just-instantiated state (checked bit-for-bit by
the tests against a fresh `simulate_fmu`). After a failed or timed-out run the instance is
freed and re-created instead of reset, since its state after an error (or in the middle of
a run) is not worth trusting.

Where the FMU comes from: the driver ships its bytes once per worker (ship.py) into the
worker's local directory as `<sha>.fmu`, so workers need no shared file system; a task only
names the sha. `register_fmu` maps a sha to a local path for in-process use (bench, tests).

This module imports only numpy/fmpy (and distributed when on a worker), so remote workers
do not need pandas, pyarrow or tqdm.
"""

from __future__ import annotations

import atexit
import math
import os
import shutil
import tempfile
import threading
import time

import numpy as np
from fmpy import extract, instantiate_fmu, read_model_description

from . import mapfiles, metrics
from .lean import Runner, Timeout

_CACHE = {}  # fmu sha -> _Slot
# fmpy's FMU constructor changes the *process's* working directory to the binaries folder while
# it loads the library, and back: two threads doing that at once leave the process in a
# folder that is deleted later (every os.getcwd() then fails), and a process spawned meanwhile
# (a LocalCluster's worker) starts there. Every instantiation here, and the driver's cluster
# start (runner._client), hold this lock.
INSTANTIATE_LOCK = threading.Lock()
_LOCAL = {}  # fmu sha -> path, for runs outside a Dask worker
# fmpy sends every instance's log messages through one C proxy that calls the logger of the
# instance instantiated last, in the whole process - including instances created later by
# fmpy's own simulate_fmu with its default callbacks. When that last instance is ours and is
# freed, its ctypes callback goes with it and the next message (a warning at
# fmi2ExitInitializationMode, say) calls freed memory: a notebook that ran a study and then
# simulate_fmu crashed with a segmentation fault. The callbacks of the instance made last are
# therefore kept alive here (the messages of such later instances end up in our closed slot's
# log instead of on the console, which is lost output, not a crash).
_LAST_CALLBACKS = [None]
TEST_PREFIX = "__test__."  # point parameters that drive test-only hooks, never sent to the FMU (spec.TEST_PREFIX)


def register_fmu(sha, path):
    """Lets `run_chunk` find the FMU `sha` at `path` in this process (no Dask worker)."""
    _LOCAL[sha] = str(path)


def fmu_file(sha) -> str:
    """The local FMU file of `sha`: shipped into this Dask worker's directory, or registered."""
    if sha in _LOCAL:
        return _LOCAL[sha]
    try:
        from distributed import get_worker

        w = get_worker()
    except (ImportError, ValueError):
        w = None
    if w is not None:
        path = os.path.join(w.local_directory, f"{sha}.fmu")
        if os.path.isfile(path):
            return path
        raise FileNotFoundError(f"FMU {sha} was not shipped to worker {w.address} ({path} missing)")
    raise FileNotFoundError(f"FMU {sha} unknown in this process (call register_fmu)")


_NATIVE = {"path": True}  # the lean loop's helper: True = lean.native_library(); a path


def use_native(fname):
    """Uses the helper library the driver shipped to this Dask worker as `fname` (ship.py),
    when it is there; outside a worker (or without it) lean.native_library() decides."""
    if not fname or os.environ.get("TRIWHEEL_LEAN_LOOP") is not None:
        return  # nothing shipped, or the environment decides (lean.native_library)
    try:
        from distributed import get_worker

        path = os.path.join(get_worker().local_directory, fname)
    except (ImportError, ValueError):
        return
    if os.path.isfile(path):
        _NATIVE["path"] = path


class _Slot:
    def __init__(self, fmu_path):
        self.dir = extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="triwheel-study-"))
        self.md = read_model_description(self.dir)
        self.runner = Runner(self.md, native=_NATIVE["path"])
        self.log = []
        self.inst = None
        self.dirty = False
        # fmpy passes bytes through its varargs-formatting proxy; keep the reference alive
        # for as long as the instance (ctypes would otherwise free the callback).
        self._logger = self._on_log

    def _on_log(self, env, instance, status, category, message):
        self.log.append(message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message))

    def instance(self):
        if self.inst is None:
            with INSTANTIATE_LOCK:
                self.inst = instantiate_fmu(self.dir, self.md, "CoSimulation", logger=self._logger)
                _LAST_CALLBACKS[0] = getattr(self.inst, "callbacks", None)
            self.runner.bind(self.inst)
            self.dirty = False
        elif self.dirty:
            self.inst.reset()
            self.dirty = False
        return self.inst

    def discard(self):
        if self.inst is not None:
            try:
                self.inst.freeInstance()
            except Exception:
                pass
        self.inst = None

    def close(self):
        self.discard()
        shutil.rmtree(self.dir, ignore_errors=True)

    def reference(self):
        """The FMU's shipped reference profile {column: array} (metrics.reference_deviation)."""
        if not hasattr(self, "_ref"):
            self._ref = None
            d = os.path.join(self.dir, "extra", "org.fmi-standard.fmi-ls-ref")
            files = sorted(f for f in os.listdir(d) if f.endswith(".csv")) if os.path.isdir(d) else []
            if files:
                import csv

                with open(os.path.join(d, files[0]), newline="") as f:
                    rows = list(csv.reader(f))
                data = np.array(rows[1:], dtype=float)
                self._ref = {h: data[:, k] for k, h in enumerate(rows[0])}
        return self._ref


@atexit.register
def _cleanup():
    # a worker that exits normally leaves no extracted FMU behind in /tmp
    for s in _CACHE.values():
        s.close()
    _CACHE.clear()


def slot(sha) -> _Slot:
    s = _CACHE.get(sha)
    if s is None:
        s = _CACHE[sha] = _Slot(fmu_file(sha))
    return s


def simulate(sha, start_values, stop_time, output_interval, outputs, timeout=None, state=None):
    """One lean run on the cached (reset) instance; raises like simulate_fmu, or Timeout.

    state: the FMU's serialized state just after initializing these start values (the
    driver's pre-flight, model.Preflight.check_state), to start from instead of initializing.
    The returned columns are views into a buffer reused by the next run.
    """
    s = slot(sha)
    s.instance()
    s.dirty = True
    return s.runner.run(start_values, stop_time, output_interval, outputs, timeout, state=state)


def _test_hooks(params):
    """Test-only: make this worker process die, to exercise the retry path."""
    if params.get(TEST_PREFIX + "exit_worker"):
        os._exit(70)
    flag = params.get(TEST_PREFIX + "exit_once")
    if flag and not os.path.exists(flag):
        open(flag, "w").close()
        os._exit(70)


def _nan_metrics(names):
    m = {n: math.nan for n in names}
    m.update(verdict=None, verdict_time=math.nan, fell_time=math.nan, sank_time=math.nan)
    return m


_CUSTOM = {}  # sha of the pickled custom metrics -> functions


def custom_metrics(blob):
    """The chunk's custom metric functions, unpickled once per worker (cloudpickle bytes)."""
    if not blob:
        return ()
    import hashlib
    import pickle

    h = hashlib.sha256(blob).hexdigest()
    f = _CUSTOM.get(h)
    if f is None:
        f = _CUSTOM[h] = tuple(pickle.loads(blob))
    return f


_INIT_CALLS = ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2SetupExperiment")


def failure_message(e, log, partial=None) -> str:
    """One line for a run that failed, worded as the driver's pre-flight words a point it
    refuses (spec.preflight), so a point reads the same with `on_invalid = "record"` and
    without: the FMU's own rule (the text after "fmi2Function: " of its last log line)."""
    errors = [line for line in log if line.strip()]
    rule = errors[-1].split(": ", 1)[-1] if errors else f"{type(e).__name__}: {e}"
    if getattr(e, "function", None) in _INIT_CALLS or "could not be set" in str(e):
        return f"the FMU rejects it: {rule}"
    if partial is not None and len(partial["time"]):
        return f"the run failed after t = {float(partial['time'][-1]):.6g} s: {rule}"
    return f"the run failed: {rule}"


def run_one(sha, key, params, chunk) -> dict:
    """One point -> one result row (status and verdict ok / ... / failed / timeout), never raising.

    chunk: fixed, stop_time, output_interval, groups, record, custom (pickled functions),
    verdict ({tilt: rad, penetration: m}), timeout.
    """
    groups, record = chunk["groups"], chunk.get("record", ())
    custom = custom_metrics(chunk.get("custom"))

    def ref():
        return s.reference() if "reference" in groups else None

    start_values = {**chunk["fixed"], **{k: v for k, v in params.items() if not k.startswith(TEST_PREFIX)}}
    row = {"key": key, **params}
    t0, c0 = time.perf_counter(), time.thread_time()
    s = slot(sha)
    s.log.clear()
    _test_hooks(params)
    try:
        res = simulate(
            sha,
            mapfiles.localize(start_values, chunk.get("maps")),
            chunk["stop_time"],
            chunk["output_interval"],
            metrics.outputs(groups, record, custom),
            chunk.get("timeout"),
            state=chunk.get("states", {}).get(key),
        )
        res.params = start_values
        errors = []
        m = metrics.compute(res, groups, chunk.get("verdict"), record, custom, ref(), errors)
        row.update(status="ok", message="; ".join(errors), t_end=float(res["time"][-1]))
    except Timeout as e:
        s.discard()
        m = _nan_metrics(metrics.names(groups, record, custom))
        m["verdict"] = "timeout"
        row.update(status="timeout", message=str(e), t_end=e.t)
    except Exception as e:
        s.discard()
        partial = getattr(e, "partial", None)
        m = _nan_metrics(metrics.names(groups, record, custom))
        m["verdict"] = "failed"
        row.update(status="failed", message=failure_message(e, s.log, partial), t_end=math.nan)
        if partial is not None and len(partial["time"]):
            # The metrics up to the failure are kept: the tilt behind a fall, the depth of a
            # foot that sank, the peaks reached before the model gave up. A run that sank or
            # fell before that has that verdict, with its time: it is the physical answer, the
            # failure its consequence.
            partial.params = start_values
            try:
                kept = metrics.compute(partial, groups, chunk.get("verdict"), record, custom, ref(), [])
            except Exception:  # too short for a metric (one row): the NaNs stay
                kept = {"verdict": "failed"}
            if kept.get("verdict") == "ok":
                kept.update(verdict="failed", verdict_time=math.nan)
            m.update(kept)
            row["t_end"] = float(partial["time"][-1])
    row["wall_time"] = time.perf_counter() - t0
    # CPU time of this thread (the FMU is single-threaded): wall_time well above it means
    # the worker was starved by other processes on its host, not that the run was slow.
    row["cpu_time"] = time.thread_time() - c0
    row.update(m)
    return row


def run_chunk(chunk: dict) -> list:
    """chunk: sha, points=[(key, params)] and run_one's settings.

    One Dask task runs several points so the per-task overhead (scheduling, transfer,
    result handling) is paid once per chunk; rows come back together when the chunk ends.
    """
    use_native(chunk.get("native"))
    return [run_one(chunk["sha"], key, params, chunk) for key, params in chunk["points"]]
