"""What the driver knows about the FMU before anything runs: its modelDescription and files.

Used by spec checking (names, types, causality, min/max), by the FMU pre-flight check of
every point (`preflight`: the FMU's own Params::validate through fmi2ExitInitializationMode,
so the Python side never re-implements the model's rules), and by units in plots,
reports and the Parquet metadata.

Only the driver imports this module.
"""

from __future__ import annotations

import difflib
import hashlib
import os
import threading
from dataclasses import dataclass
from pathlib import Path

from .spec_values import TEST_PREFIX, show_point


@dataclass(frozen=True)
class Var:
    name: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    causality: str
    variability: str
    unit: str  # "" when the variable has none
    min: float | None
    max: float | None
    start: object
    description: str

    @property
    def settable(self) -> bool:
        """Can be given as a start value of a run (parameter or input, not a constant)."""
        return self.causality in ("parameter", "input") and self.variability != "constant"


class Model:
    """The FMU file's modelDescription (variables by name, units), GUID and sha256."""

    def __init__(self, fmu_path):
        from fmpy import read_model_description

        self.path = str(fmu_path)
        md = read_model_description(self.path)
        self.md = md
        self.guid = md.guid
        self.generation_tool = md.generationTool or ""
        self.vars = {}
        for v in md.modelVariables:
            unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None) or ""
            self.vars[v.name] = Var(
                v.name, v.type, v.causality, v.variability, unit, _num(v.min), _num(v.max), v.start, v.description or ""
            )
        h = hashlib.sha256()
        with open(self.path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        self.sha256 = h.hexdigest()
        self.start_time = (
            float(md.defaultExperiment.startTime)
            if (md.defaultExperiment is not None and md.defaultExperiment.startTime is not None)
            else 0.0
        )

    def unit(self, name) -> str:
        v = self.vars.get(name)
        return v.unit if v is not None else ""

    def suggest(self, name, settable_only=True) -> str:
        """' (did you mean 'x'?)' for the closest variable name, or ''."""
        pool = [n for n, v in self.vars.items() if v.settable or not settable_only]
        close = difflib.get_close_matches(name, pool, n=1, cutoff=0.6)
        return f" (did you mean {close[0]!r}?)" if close else ""


def _num(x):
    try:
        return None if x is None else float(x)
    except (TypeError, ValueError):
        return None


_MODELS = {}


def model(fmu_path) -> Model:
    """Cached per (path, size, mtime), so a rebuilt FMU is read again."""
    p = Path(fmu_path)
    st = p.stat()
    key = (str(p.resolve()), st.st_size, st.st_mtime_ns)
    m = _MODELS.get(key)
    if m is None:
        m = _MODELS[key] = Model(p)
    return m


class Preflight:
    """Instantiates the FMU once in the driver and, per point, sets its start values and runs
    fmi2EnterInitializationMode / fmi2ExitInitializationMode, where the FMU applies its own
    parameter rules (Params::validate, the gait plan, the initial IK). No step is taken.

    -> None when the point is accepted, else the FMU's own one-line message.
    About 1.5-2.5 ms per point on the default FMU.
    """

    def __init__(self, fmu_path):
        from .worker import _Slot

        self.slot = _Slot(str(fmu_path))  # the workers' own extract/instantiate/reset/log

    def check(self, start_values, stop_time=None) -> str | None:
        return self.check_state(start_values, stop_time, keep=False)[0]

    def check_state(self, start_values, stop_time=None, keep=True):
        """-> (message or None, the FMU's serialized state just after initialization, or None).

        The state is what a worker would reach by initializing the same point itself (the
        gait plan included): `lean.Runner.run(state=...)` starts from it instead of planning
        the walk a second time."""
        from fmpy.simulation import apply_start_values, settable_in_initialization_mode, settable_in_instantiated

        from .lean import times

        s = self.slot
        s.log.clear()
        try:
            inst = s.instance()
            s.dirty = True
            start, stop, tol = times(s.md, stop_time)
            inst.setupExperiment(tolerance=tol, startTime=start, stopTime=stop)
            rest = apply_start_values(inst, s.md, dict(start_values), settable=settable_in_instantiated)
            inst.enterInitializationMode()
            rest = apply_start_values(inst, s.md, rest, settable=settable_in_initialization_mode)
            inst.exitInitializationMode()
            if rest:
                return "could not be set: " + ", ".join(rest), None
            state = None
            if keep:
                fs = inst.getFMUstate()
                try:
                    state = bytes(inst.serializeFMUstate(fs))
                finally:
                    inst.freeFMUstate(fs)
            inst.terminate()
            return None, state
        except Exception as e:
            s.discard()
            msgs = [m for m in s.log if m.strip()]
            # the FMU's log line is "fmi2Function: the rule"; it is the clearest part
            return (msgs[-1].split(": ", 1)[-1] if msgs else f"{type(e).__name__}: {e}"), None

    def close(self):
        self.slot.close()


def preflight(study, limit=20, keys=None, threads=None, states=None, max_states=None) -> list:
    """Asks the FMU about every point (model.Preflight), or those whose key is in `keys`
    -> one line per rejected point (numbered as in the design, in that order).

    threads: FMU instances asking in parallel (None: one per core). The check builds each
    point's initial gait plan (6-9 ms a point on the default cycle), and while it runs no point
    may; the FMU's calls release the GIL, so the threads share the cores as the workers would.
    Which points fail comes from the threads; their messages are asked for again one point at
    a time, because fmpy routes every instance's log through one process-wide proxy (the
    last instance's logger), so a message cannot be told apart by thread.
    states: a dict to fill with {point key: the FMU's serialized state after initialization}
    of the accepted points (lean.Runner.run(state=...)), or None; at most `max_states` of
    them (None: all), about 95 kB each on the default cycle.
    """
    from concurrent.futures import ThreadPoolExecutor

    todo = [(k, p) for k, p in enumerate(study.points) if keys is None or study.key(p) in keys]
    n_threads = max(1, min(threads or os.cpu_count() or 1, len(todo)))

    def start_values(p):
        return {**study.fixed, **{n: v for n, v in p.items() if not n.startswith(TEST_PREFIX)}}

    checkers = [Preflight(study.fmu) for _ in range(n_threads)] if todo else []
    kept = threading.Lock()
    try:

        def share(j):
            bad = []
            for k, p in todo[j::n_threads]:
                keep = states is not None and (max_states is None or len(states) < max_states)
                msg, state = checkers[j].check_state(start_values(p), study.stop_time, keep=keep)
                if msg is not None:
                    bad.append((k, p))
                elif state is not None:
                    with kept:  # the threads share the cap
                        if max_states is None or len(states) < max_states:
                            states[study.key(p)] = state  # one key per point (duplicates are refused)
            return bad

        if n_threads == 1:
            bad = share(0) if todo else []
        else:
            with ThreadPoolExecutor(n_threads, thread_name_prefix="triwheel-preflight") as ex:
                bad = [b for part in ex.map(share, range(n_threads)) for b in part]
        bad.sort(key=lambda b: b[0])
    finally:
        for c in checkers:
            c.close()
    # The FMU's answer is deterministic; asking again for the message costs only the rejected
    # points (at most `limit`), on an instance made last, so the log proxy's logger is its own.
    problems = []
    if bad:
        pf = Preflight(study.fmu)
        try:
            for k, p in bad[:limit]:
                msg = pf.check(start_values(p), study.stop_time)
                problems.append((k, p, msg or "rejected in the parallel check, accepted when asked again"))
        finally:
            pf.close()
    lines = [f"point {k + 1} {show_point(p)}: the FMU rejects it: {msg}" for k, p, msg in problems]
    if len(bad) > len(lines):
        lines.append(f"... and {len(bad) - len(lines)} more points the FMU rejects ({len(bad)} of {len(study.points)})")
    return lines
