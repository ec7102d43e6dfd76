"""The key and value checks of study specs (part of `spec`): unknown keys with "did you mean",
numbers and whole numbers, a value coerced to its FMU variable's type and range, the grid
axes (values, linspace, logspace) and the sampled designs' bounds, the Latin hypercube.
Each check appends one line per problem to `problems` and never raises, so that `spec.load`
can report every problem of a spec at once.
"""

from __future__ import annotations

import difflib
import math

import numpy as np

DESIGNS = ("grid", "lhs", "sobol", "morris")
SAMPLED = ("lhs", "sobol", "morris")
TOP_KEYS = (
    "name",
    "fmu",
    "design",
    "samples",
    "seed",
    "levels",
    "second_order",
    "metrics",
    "record",
    "custom_metrics",
    "on_invalid",
    "verdict",
    "scenario",
    "parameters",
    "points",
)
SCENARIO_KEYS = ("stop_time", "output_interval", "timeout", "fixed")
VERDICT_KEYS = ("tilt_deg", "penetration")
GRID_KEYS = ("values", "linspace", "logspace")
RANGE_KEYS = ("min", "max", "scale")
TEST_PREFIX = "__test__."  # test-only hooks (worker.py), never sent to the FMU


def _norm(v):
    # 1e4 and 10000 must hash alike; bools stay bools (the FMU's Boolean variables).
    if isinstance(v, bool):
        return v
    if isinstance(v, (int, float, np.integer, np.floating)):
        return float(v)
    return v


def _mean(k, choices):
    close = difflib.get_close_matches(k, choices, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _keys(table, allowed, where, problems, hint=None):
    for k in table:
        if k not in allowed:
            msg = f"{where}: unknown key {k!r}{_mean(k, allowed)}"
            if hint and k in hint[0]:
                msg += hint[1]
            problems.append(msg)


def _subtable(d, name, allowed, problems):
    t = d.get(name, {})
    if not isinstance(t, dict):
        problems.append(f"{name}: give a table [{name}]")
        return {}
    _keys(
        t,
        allowed,
        f"[{name}]",
        problems,
        hint=(
            TOP_KEYS,
            f" (a top-level key written after [{name}] belongs to [{name}] in TOML: move it above the first [table])",
        ),
    )
    return t


def _is_num(x):
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


def _is_int(x):
    return (isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))) or (
        _is_num(x) and math.isfinite(x) and float(x).is_integer()
    )


def coerce(var, value, where):
    """-> (value in the variable's type, None) or (None, problem)."""
    t = var.type
    if t == "Real":
        if _is_num(value):
            return float(value), None
        return None, f"{where} = {value!r}: {var.name!r} is a Real, give a number"
    if t in ("Integer", "Enumeration"):
        if _is_int(value):
            v = int(value)
            lo, hi = var.min, var.max
            if (lo is not None and v < lo) or (hi is not None and v > hi):
                return None, f"{where} = {v}: {var.name!r} must be in {lo:g}..{hi:g} (modelDescription)"
            return v, None
        return None, f"{where} = {value!r}: {var.name!r} is an Integer, give a whole number"
    if t == "Boolean":
        if isinstance(value, (bool, np.bool_)):
            return bool(value), None
        return None, f"{where} = {value!r}: {var.name!r} is a Boolean, give true or false"
    if isinstance(value, str):
        return value, None
    return None, f"{where} = {value!r}: {var.name!r} is a String, give text"


def _range_problem(var, v, where):
    if var.type == "Real" and isinstance(v, float):
        if var.min is not None and v < var.min:
            return f"{where} = {v:g}: below the modelDescription's min {var.min:g} of {var.name!r}"
        if var.max is not None and v > var.max:
            return f"{where} = {v:g}: above the modelDescription's max {var.max:g} of {var.name!r}"
    return None


def _var(model, name, where, problems):
    v = model.vars.get(name)
    if v is None:
        problems.append(f"{where}: unknown parameter {name!r}{model.suggest(name)}")
        return None
    if not v.settable:
        problems.append(
            f"{where}: {name!r} is {'an' if v.causality[0] in 'aeiou' else 'a'} "
            f"{v.causality} of the FMU, not a parameter or input"
        )
        return None
    return v


def _triple(spec, key, where, problems):
    """[start, stop, num] of linspace/logspace."""
    if not isinstance(spec, list) or len(spec) != 3 or not all(_is_num(x) for x in spec):
        problems.append(f"{where}.{key} = {spec!r}: give [start, stop, num]")
        return None
    a, b, n = spec
    if not _is_int(n) or n < 1:
        problems.append(f"{where}.{key}: num = {n!r} must be a whole number >= 1")
        return None
    if key == "logspace" and (a <= 0 or b <= 0):
        problems.append(f"{where}.logspace = {spec!r}: bounds must be positive (values, not exponents)")
        return None
    return float(a), float(b), int(n)


def _axis(var, d, where, problems):
    given = [k for k in GRID_KEYS if k in d]
    if len(given) != 1:
        problems.append(
            f"{where}: give exactly one of values, linspace, logspace (grid design)"
            + (f", not {given}" if given else "")
        )
        return None
    kind = given[0]
    if kind == "values":
        vals = d["values"]
        if not isinstance(vals, list) or not vals:
            problems.append(f"{where}.values: give a non-empty list")
            return None
        raw = vals
    else:
        t = _triple(d[kind], kind, where, problems)
        if t is None:
            return None
        a, b, n = t
        raw = list(np.linspace(a, b, n) if kind == "linspace" else np.geomspace(a, b, n))
        raw = [float(x) for x in raw]
    out, bad = [], False
    for k, x in enumerate(raw):
        v, p = coerce(var, x, f"{where}.{kind}[{k}]")
        p = p or _range_problem(var, v, f"{where}.{kind}[{k}]")
        if p:
            problems.append(p)
            bad = True
        out.append(v)
    return None if bad else out


def _bounds(var, d, where, problems):
    """min, max, scale of a sampled parameter -> (lo, hi, scale) or None."""
    miss = [k for k in ("min", "max") if k not in d]
    if miss:
        extra = " (values/linspace/logspace are for the grid design)" if any(k in d for k in GRID_KEYS) else ""
        problems.append(f"{where}: give min and max{extra}")
        return None
    if var.type != "Real":
        problems.append(f"{where}: {var.name!r} is {var.type}; sampled designs vary Real parameters only")
        return None
    lo, hi = d["min"], d["max"]
    if not (_is_num(lo) and _is_num(hi)) or not (math.isfinite(lo) and math.isfinite(hi)):
        problems.append(f"{where}: min and max must be finite numbers, not {lo!r}, {hi!r}")
        return None
    if not lo < hi:
        problems.append(f"{where}: min = {lo:g} must be below max = {hi:g}")
        return None
    scale = d.get("scale", "linear")
    if scale not in ("linear", "log"):
        problems.append(f"{where}.scale = {scale!r}: 'linear' or 'log'{_mean(str(scale), ['linear', 'log'])}")
        return None
    if scale == "log" and lo <= 0:
        problems.append(f"{where}: log scale needs positive bounds, not min = {lo:g}")
        return None
    for x, k in ((float(lo), "min"), (float(hi), "max")):
        p = _range_problem(var, x, f"{where}.{k}")
        if p:
            problems.append(p)
            return None
    return float(lo), float(hi), scale


def _lhs(bounds: dict, samples: int, seed: int) -> list:
    """Latin hypercube: one sample per stratum per axis, strata paired by random permutation."""
    rng = np.random.default_rng(seed)
    cols = {}
    for name, (lo, hi, scale) in bounds.items():
        u = (rng.permutation(samples) + rng.random(samples)) / samples
        if scale == "log":
            cols[name] = np.exp(np.log(lo) + u * (np.log(hi) - np.log(lo)))
        else:
            cols[name] = lo + u * (hi - lo)
    return [{n: float(cols[n][i]) for n in bounds} for i in range(samples)]


def _whole(d, key, where, lo, problems, default=None):
    v = d.get(key, default)
    if v is None:
        problems.append(f"{where}: give {key} (a whole number >= {lo})")
        return None
    if not (_is_int(v) and not isinstance(v, float)) or v < lo:
        problems.append(f"{where}: {key} = {v!r} must be a whole number >= {lo}")
        return None
    return int(v)


def show_point(p):
    """A point as its messages show it, in the pre-flight's lines and the summary's alike."""
    return "{" + ", ".join(f"{k} = {v!r}" for k, v in p.items()) + "}"
