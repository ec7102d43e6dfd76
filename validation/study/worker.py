"""What runs on a Dask worker: one simulation of one point, never raising.

Each worker process keeps one extracted FMU and one instance per FMU content hash: the
extraction (2.6 MB zip) and the dlopen/instantiate cost more than a short run, and
`fmi2Reset` brings the instance back to its just-instantiated state (checked bit-for-bit by
the tests against a fresh `simulate_fmu`). After a failed run the instance is freed and
re-created instead of reset, since its state after an error is not worth trusting.
"""

from __future__ import annotations

import atexit
import math
import shutil
import tempfile
import time

from fmpy import extract, instantiate_fmu, read_model_description, simulate_fmu

from . import metrics

_CACHE = {}  # fmu sha -> _Slot


class _Slot:
    def __init__(self, fmu_path):
        self.dir = extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="triwheel-study-"))
        self.md = read_model_description(self.dir)
        self.log = []
        self.inst = None
        self.dirty = False
        # fmpy passes bytes through its varargs-formatting proxy; keep the reference alive
        # for as long as the instance (ctypes would otherwise free the callback).
        self._logger = self._on_log
        self.default_stop = (self.md.defaultExperiment.stopTime
                             if self.md.defaultExperiment and self.md.defaultExperiment.stopTime else None)

    def _on_log(self, env, instance, status, category, message):
        self.log.append(message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message))

    def instance(self):
        if self.inst is None:
            self.inst = instantiate_fmu(self.dir, self.md, "CoSimulation", logger=self._logger)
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


@atexit.register
def _cleanup():
    # a worker that exits normally leaves no extracted FMU behind in /tmp
    for s in _CACHE.values():
        s.close()
    _CACHE.clear()


def slot(fmu_path, sha):
    s = _CACHE.get(sha)
    if s is None:
        s = _CACHE[sha] = _Slot(fmu_path)
    return s


def simulate(fmu_path, sha, start_values, stop_time, output_interval, outputs):
    """One run on the cached instance; raises like simulate_fmu does."""
    s = slot(fmu_path, sha)
    inst = s.instance()
    s.dirty = True
    return simulate_fmu(s.dir, stop_time=stop_time if stop_time is not None else s.default_stop,
                        output_interval=output_interval, start_values=start_values, output=outputs,
                        model_description=s.md, fmu_instance=inst)


def run_point(task: dict) -> dict:
    """task: key, params, fixed, stop_time, output_interval, groups, fmu, sha -> one result row."""
    groups = task["groups"]
    start_values = {**task["fixed"], **task["params"]}
    row = {"key": task["key"], **task["params"]}
    s = slot(task["fmu"], task["sha"])
    s.log.clear()
    t0 = time.perf_counter()
    try:
        res = simulate(task["fmu"], task["sha"], start_values, task["stop_time"],
                       task["output_interval"], metrics.outputs(groups))
        m = metrics.compute(res, groups)
        row.update(status="ok", message="", t_end=float(res["time"][-1]))
    except Exception as e:
        s.discard()
        errors = [line for line in s.log if line.strip()]
        msg = f"{type(e).__name__}: {e}"
        if errors:
            msg += " | " + " | ".join(errors[-5:])
        m = {n: math.nan for n in metrics.names(groups)}
        if "fell" in m:
            m["fell"] = None
        row.update(status="failed", message=msg, t_end=math.nan)
    row["wall_time"] = time.perf_counter() - t0
    row.update(m)
    return row
