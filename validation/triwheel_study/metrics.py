"""Summary metrics and the verdict of one run, computed from the run's time series.

The same function serves the workers and the tests, so "bit-identical to a single fmpy run"
means the simulation itself is reproduced, not that two metric codes happen to agree.

Conventions (units of every column: `units`; they are stored in the Parquet metadata too):
- contact of leg i means `leg[i].contact.fz > 0` at an output sample;
- slip distance integrates `leg[i].contact.slip` (m/s) by the trapezoid rule over output
  intervals whose both ends are in contact; `max_distance` is the largest single stance
  episode, `total` the sum over the run;
- liftoff is the first sample out of contact after one in contact; landing the first sample
  back in contact at least 20 ms after that liftoff (so contact chatter at liftoff is not a
  landing); NaN when it does not happen within the run;
- tilt is hypot(roll, pitch) in rad;
- `tau.ref_deviation` (group "reference") is the largest |tau - tau_ref| over the nine joints
  and the samples of the run within the FMU's shipped reference profile
  (`extra/org.fmi-standard.fmi-ls-ref/`, the default experiment at 1 ms), the reference
  interpolated linearly where the run's time grid differs; `tau.ref_deviation_time` is when.

Verdict (every run, not a metric group): `fell` when the tilt first exceeds the study's
`verdict.tilt_deg` (default 30 deg), `sank` when a contact point is first deeper than
`verdict.penetration` (default 1 cm); the earlier of the two wins (`sank` on a tie, since a
platform that sinks also tilts), `verdict_time` is that first output sample, `fell_time`
and `sank_time` are kept apart (NaN when it never happens). The FMU starts from the static
equilibrium of its ground law, so on soft ground a run can be `sank` at t = 0: at
k = 1 N/m each foot starts m g / (3 k) deep. `failed` and `timeout` come from the run
itself (worker.py).

Custom metrics: a function of the run's time series, e.g.::

    from triwheel_study import metric

    @metric("body.x.final", unit="m", outputs=["body.x"])
    def final_x(res):
        return res["body.x"][-1]     # res["time"], res[NAME] for the outputs asked for;
                                     # res.params: the point's start values

given to `run_study(..., custom_metrics=[final_x])` or named in the TOML as
`custom_metrics = ["my_metrics.py:final_x"]`. It returns one number (a float column). One
that raises costs only its own column: NaN there, the run keeps its status, verdict and other
metrics, and its `message` names the metric and the exception (a bug in an analysis is not a
failed simulation). The functions are
sent to the workers by value (cloudpickle), so remote workers need not see the file.
`record = ["body.x"]` in the spec records NAME.min, NAME.max and NAME.final of extra outputs.
"""

from __future__ import annotations

import math

import numpy as np

from . import sizing

LEGS = (1, 2, 3)
JOINTS = (1, 2, 3)
LANDING_GAP = 0.02
FALL_TILT_DEG = 30.0
FALL_TILT = math.radians(FALL_TILT_DEG)  # rad
SINK_PENETRATION = 0.01
GROUPS = ("torque", "power", "sizing", "penetration", "slip", "tilt", "events", "reference")
DEFAULT_GROUPS = GROUPS
VERDICTS = ("ok", "fell", "sank", "failed", "timeout")
VERDICT_COLUMNS = ("verdict", "verdict_time", "fell_time", "sank_time")


def metric(name=None, unit="", outputs=()):
    """Decorator: a custom metric's column name, unit and the FMU outputs it reads."""

    def deco(f):
        f.metric_name = name or f.__name__
        f.metric_unit = unit
        f.metric_outputs = tuple(outputs)
        return f

    return deco


def as_metric(f):
    if not hasattr(f, "metric_name"):
        metric()(f)
    return f


def _taus():
    return [f"leg[{i}].joint[{j}].tau" for i in LEGS for j in JOINTS]


def _pens():
    return [f"leg[{i}].contact.penetration" for i in LEGS]


def outputs(groups, record=(), custom=()) -> list:
    names = {"body.roll", "body.pitch", *_pens()}  # the verdict's
    for i in LEGS:
        for j in JOINTS:
            if {"torque", "power", "sizing", "reference"} & set(groups):
                names.add(f"leg[{i}].joint[{j}].tau")
            if {"power", "sizing"} & set(groups):
                names.add(f"leg[{i}].joint[{j}].qd")
        if {"slip", "events"} & set(groups):
            names.add(f"leg[{i}].contact.fz")
        if "slip" in groups:
            names.add(f"leg[{i}].contact.slip")
    names |= set(record)
    for f in custom:
        names |= set(f.metric_outputs)
    return sorted(names)


def names(groups, record=(), custom=()) -> list:
    """Metric column names in a fixed order, so failed rows get the same (NaN) columns."""
    cols = []
    for i in LEGS:
        for j in JOINTS:
            if "torque" in groups:
                cols += [f"leg[{i}].joint[{j}].tau.peak", f"leg[{i}].joint[{j}].tau.rms"]
            if "power" in groups:
                cols.append(f"leg[{i}].joint[{j}].power.peak")
            if "sizing" in groups:
                cols += sizing.metric_names(i, j)
    if "penetration" in groups:
        cols += ["penetration.max"] + [f"leg[{i}].penetration.max" for i in LEGS]
    if "slip" in groups:
        for i in LEGS:
            cols += [f"leg[{i}].slip.max_distance", f"leg[{i}].slip.total"]
    if "tilt" in groups:
        cols.append("tilt.max")
    if "events" in groups:
        for i in LEGS:
            cols += [f"leg[{i}].liftoff", f"leg[{i}].landing"]
    if "reference" in groups:
        cols += ["tau.ref_deviation", "tau.ref_deviation_time"]
    for n in record:
        cols += [f"{n}.min", f"{n}.max", f"{n}.final"]
    cols += [f.metric_name for f in custom]
    return cols


def units(groups, record=(), custom=(), unit_of=lambda name: "") -> dict:
    """Column -> unit; `unit_of(variable)` gives the FMU's unit of an output variable."""
    tau, pen = unit_of("leg[1].joint[1].tau") or "N.m", unit_of("leg[1].contact.penetration") or "m"
    ang = unit_of("body.roll") or "rad"
    u = {"verdict_time": "s", "fell_time": "s", "sank_time": "s", "t_end": "s", "wall_time": "s", "cpu_time": "s"}
    sized = sizing.metric_units()
    for c in names(groups, record, ()):
        if c in sized:
            u[c] = tau if sized[c] == "N.m" else sized[c]
        elif c.endswith((".tau.peak", ".tau.rms", "tau.ref_deviation")):
            u[c] = tau
        elif c.endswith(".power.peak"):
            u[c] = "W"
        elif "penetration" in c:
            u[c] = pen
        elif ".slip." in c:
            u[c] = "m"
        elif c == "tilt.max":
            u[c] = ang
        elif c.endswith((".liftoff", ".landing", "_time")):
            u[c] = "s"
    for n in record:
        for s in (".min", ".max", ".final"):
            u[n + s] = unit_of(n)
    for f in custom:
        u[f.metric_name] = f.metric_unit
    return u


def verdict_rule(tilt_deg=FALL_TILT_DEG, penetration=SINK_PENETRATION) -> str:
    """The verdict's thresholds in the units of the metrics they are compared with (tilt.max
    is in rad), and the degrees the spec gives them in."""
    tilt_deg = FALL_TILT_DEG if tilt_deg is None else tilt_deg
    penetration = SINK_PENETRATION if penetration is None else penetration
    return (
        f"fell: tilt.max > {math.radians(tilt_deg):.4g} rad ({tilt_deg:g}°), sank: penetration.max > {penetration:g} m"
    )


RUN_COLUMNS = {
    "key": "the point's key: a hash of its parameters and the scenario",
    "status": "ok, failed or timeout: whether the run got to its stop time",
    "message": "why it failed, or which custom metric raised",
    "t_end": "the last time the run reached",
    "wall_time": "wall-clock time of the run",
    "cpu_time": "CPU time of the run's thread",
    "verdict": "ok, fell, sank, failed or timeout",
    "verdict_time": "the first output sample where the verdict happened",
    "fell_time": "the first sample with the tilt above verdict.tilt_deg",
    "sank_time": "the first sample with a contact point deeper than verdict.penetration",
}
_PATTERNS = (
    (".tau.peak", "peak |tau| of the joint's load torque"),
    (".tau.rms", "RMS of the joint's load torque"),
    (".power.peak", "peak |tau * qd|"),
    ("leg[", ".penetration.max", "deepest contact of the leg's foot"),
    ("penetration.max", "deepest contact over the feet"),
    (".slip.max_distance", "longest slide of one stance"),
    (".slip.total", "distance slid in contact over the run"),
    ("tilt.max", "largest hypot(roll, pitch) of the platform (the verdict compares it)"),
    (".liftoff", "first liftoff of the leg"),
    (".landing", "the landing after that liftoff"),
    ("tau.ref_deviation_time", "when the largest deviation from the reference is"),
    ("tau.ref_deviation", "largest |tau - tau_ref| over the joints against the FMU's reference profile"),
    (".min", "smallest value of the recorded output"),
    (".max", "largest value of the recorded output"),
    (".final", "last value of the recorded output"),
)


def describe(column) -> str:
    """Words for a result column that is not a parameter (the `columns` command), or ''."""
    if column in RUN_COLUMNS:
        return RUN_COLUMNS[column]
    words = sizing.describe(column)
    if words:
        return words
    for pat in _PATTERNS:
        *parts, words = pat
        if all(p in column for p in parts[:-1]) and column.endswith(parts[-1]):
            return words
    return ""


def _events(t, c):
    lift = land = math.nan
    down = np.flatnonzero(c[:-1] & ~c[1:]) + 1
    if down.size:
        lift = float(t[down[0]])
        up = np.flatnonzero(~c[:-1] & c[1:]) + 1
        up = up[t[up] >= lift + LANDING_GAP - 1e-12]
        if up.size:
            land = float(t[up[0]])
    return lift, land


def _slip(t, s, c):
    both = c[:-1] & c[1:]
    seg = np.where(both, 0.5 * (s[:-1] + s[1:]) * np.diff(t), 0.0)
    if not both.any():
        return 0.0, 0.0
    episode = np.cumsum(~both)  # constant along a run of in-contact intervals
    per = np.bincount(episode[both], weights=seg[both])
    return float(per.max()), float(seg.sum())


def _first(t, bad):
    return float(t[np.argmax(bad)]) if bad.any() else math.nan


def verdict(res, tilt_max=FALL_TILT, penetration_max=SINK_PENETRATION) -> dict:
    t = res["time"]
    tilt = np.hypot(res["body.roll"], res["body.pitch"])
    pen = np.max([res[n] for n in _pens()], axis=0)
    fell, sank = _first(t, tilt > tilt_max), _first(t, pen > penetration_max)
    v, when = "ok", math.nan
    if not math.isnan(sank) and not (fell < sank):
        v, when = "sank", sank
    elif not math.isnan(fell):
        v, when = "fell", fell
    return {"verdict": v, "verdict_time": when, "fell_time": fell, "sank_time": sank}


def reference_deviation(res, ref) -> tuple:
    """(largest |tau - tau_ref| over the joints and the run's samples within the
    reference, time of it); NaNs without a reference or without overlap."""
    if not ref or "time" not in ref:
        return math.nan, math.nan
    t, tr = res["time"], np.asarray(ref["time"])
    inside = (t >= tr[0] - 1e-12) & (t <= tr[-1] + 1e-12)
    if not inside.any():
        return math.nan, math.nan
    ti = t[inside]
    same = len(ti) <= len(tr) and np.allclose(ti, tr[: len(ti)], rtol=0, atol=1e-9)
    worst = np.zeros(len(ti))
    for n in _taus():
        if n not in ref:
            continue
        r = np.asarray(ref[n])
        r = r[: len(ti)] if same else np.interp(ti, tr, r)
        worst = np.maximum(worst, np.abs(res[n][inside] - r))
    k = int(np.argmax(worst))
    return float(worst[k]), float(ti[k])


def compute(res, groups, verdict_limits=None, record=(), custom=(), ref=None, errors=None) -> dict:
    """The metrics and verdict of one run. A custom metric that raises: with `errors` (a list)
    its column is NaN and its message goes into `errors`; without, MetricError is raised."""
    t = res["time"]
    m = {}
    for i in LEGS:
        for j in JOINTS:
            if "torque" in groups or "power" in groups:
                tau = res[f"leg[{i}].joint[{j}].tau"]
            if "torque" in groups:
                m[f"leg[{i}].joint[{j}].tau.peak"] = float(np.max(np.abs(tau)))
                m[f"leg[{i}].joint[{j}].tau.rms"] = float(np.sqrt(np.mean(tau * tau)))
            if "power" in groups:
                qd = res[f"leg[{i}].joint[{j}].qd"]
                m[f"leg[{i}].joint[{j}].power.peak"] = float(np.max(np.abs(tau * qd)))
            if "sizing" in groups:
                m.update(sizing.metrics_of(res, i, j))
    if "penetration" in groups:
        per = [float(np.max(res[f"leg[{i}].contact.penetration"])) for i in LEGS]
        m["penetration.max"] = max(per)
        for i, p in zip(LEGS, per, strict=True):
            m[f"leg[{i}].penetration.max"] = p
    if "slip" in groups:
        for i in LEGS:
            c = res[f"leg[{i}].contact.fz"] > 0
            m[f"leg[{i}].slip.max_distance"], m[f"leg[{i}].slip.total"] = _slip(t, res[f"leg[{i}].contact.slip"], c)
    if "tilt" in groups:
        m["tilt.max"] = float(np.max(np.hypot(res["body.roll"], res["body.pitch"])))
    if "events" in groups:
        for i in LEGS:
            m[f"leg[{i}].liftoff"], m[f"leg[{i}].landing"] = _events(t, res[f"leg[{i}].contact.fz"] > 0)
    if "reference" in groups:
        m["tau.ref_deviation"], m["tau.ref_deviation_time"] = reference_deviation(res, ref)
    for n in record:
        x = res[n]
        m[f"{n}.min"], m[f"{n}.max"], m[f"{n}.final"] = float(x.min()), float(x.max()), float(x[-1])
    for f in custom:
        try:
            m[f.metric_name] = float(f(res))
        except Exception as e:
            msg = f"custom metric {f.metric_name!r}: {type(e).__name__}: {e}"
            if errors is None:
                raise MetricError(msg) from e
            m[f.metric_name] = math.nan
            errors.append(msg)
    lim = verdict_limits or {}
    m.update(verdict(res, lim.get("tilt", math.radians(FALL_TILT_DEG)), lim.get("penetration", SINK_PENETRATION)))
    return m


class MetricError(Exception):
    """A custom metric raised (compute without an `errors` list)."""
