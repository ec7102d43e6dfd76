"""Study descriptions: a TOML file becomes a checked list of parameter points plus a scenario.

TOML is the format because Python 3.11 reads it without a dependency and the CLI's own
parameter files are TOML too, so a researcher can copy `[contact]` values across. Example::

    name = "k_c1"
    fmu = "../../target/fmu/TriWheel.fmu"   # optional; relative to this file
    design = "grid"          # "grid" (cartesian product), "lhs", "sobol" or "morris"
    samples = 100            # lhs: points; sobol: base samples N (a power of 2, N*(d+2) runs);
                             # morris: trajectories r (r*(d+1) runs)
    seed = 1                 # lhs, sobol, morris
    levels = 4               # morris only: grid levels (even)
    second_order = false     # sobol only: also second-order indices (N*(2d+2) runs)
    metrics = ["torque", "power", "penetration", "slip", "tilt", "events", "reference"]
    record = ["body.x"]      # extra FMU outputs: columns NAME.min, NAME.max, NAME.final
    custom_metrics = ["my_metrics.py:final_x"]   # FILE:FUNCTION, relative to this file
    on_invalid = "error"     # a point the FMU rejects: "error" (exit 2) or "record" (a failed row)

    [verdict]                # thresholds of a run's verdict (metrics.py)
    tilt_deg = 30.0          # fell: hypot(roll, pitch) above this
    penetration = 0.01       # sank: a contact point deeper than this, m

    [scenario]
    stop_time = 1.2          # default: the FMU's default experiment (4.6 s)
    output_interval = 1e-3   # communication step, s
    timeout = 60.0           # wall-time limit per run, s (verdict "timeout"); not in the key
    [scenario.fixed]         # start values applied to every point
    "contact.c2" = 800.0

    [parameters."contact.k"]
    logspace = [1e4, 1e6, 3]      # start, stop, num (values, not exponents)
    [parameters."contact.c1"]
    linspace = [300.0, 1500.0, 3]
    [parameters."contact.no_adhesion"]
    values = [true, false]
    # lhs, sobol, morris: [parameters."contact.k"] min = 1e4, max = 1e6, scale = "log"

    [[points]]                    # explicit extra points, appended to the design
    "contact.k" = 2e5

Everything is checked before anything runs (`load` raises SpecError with one line per
problem): unknown keys at every level (with "did you mean"; a top-level key written after
a [table] header belongs to that table in TOML, and is reported so), parameter names
against the FMU's modelDescription (settable variables only), the type of every value
(Real, Integer, Boolean: one type per column), the FMU's declared min/max, empty designs,
duplicate points (grid, lhs and explicit points; sobol and morris samples repeat by
construction and are run once). `preflight` then asks the FMU itself about every point
(model.Preflight: its own parameter rules, at initialization, no step taken).

A point's key hashes its parameters *and* the scenario, so changing the stop time of a
study never silently reuses results of the old one, while reordering the TOML does.
"""

from __future__ import annotations

import hashlib
import importlib.util
import itertools
import json
import math
import os
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from . import mapfiles, metrics as metrics_mod
from .model import preflight  # noqa: F401 (re-exported: spec.preflight, as before)
from .spec_values import (  # noqa: F401 (re-exported: the names of spec)
    DESIGNS,
    GRID_KEYS,
    RANGE_KEYS,
    SAMPLED,
    SCENARIO_KEYS,
    TEST_PREFIX,
    TOP_KEYS,
    VERDICT_KEYS,
    _axis,
    _bounds,
    _is_int,
    _is_num,
    _keys,
    _lhs,
    _mean,
    _norm,
    _range_problem,
    _subtable,
    _triple,
    _var,
    _whole,
    coerce,
    show_point,
)

REPO = Path(__file__).resolve().parents[2]
# Where a spec without `fmu` finds the FMU, in this order (default_fmu): the environment
# variable, a copy packaged in the wheel (docs/studies.md, "Installing from a wheel"), the
# checkout's build. An installed package has no checkout around it, so the last one alone
# would point into site-packages.
FMU_ENV = "TRIWHEEL_FMU"
PACKAGED_FMU = Path(__file__).resolve().parent / "fmu" / "TriWheel.fmu"
CHECKOUT_FMU = REPO / "target" / "fmu" / "TriWheel.fmu"
DEFAULT_FMU = CHECKOUT_FMU  # the name before issue 35 (bench_study.py)


def default_fmu() -> tuple[Path, str]:
    """The FMU of a spec without `fmu` -> (path, where it came from, for messages)."""
    env = os.environ.get(FMU_ENV)
    if env:
        return Path(env), f"${FMU_ENV}"
    if PACKAGED_FMU.is_file():
        return PACKAGED_FMU, "the copy packaged with triwheel_study"
    return CHECKOUT_FMU, "the checkout's build"


METRIC_GROUPS = metrics_mod.GROUPS
DEFAULT_GROUPS = metrics_mod.DEFAULT_GROUPS


class SpecError(ValueError):
    """A study description with problems; `problems` holds one line each."""

    def __init__(self, problems, source=None):
        self.problems = list(problems)
        self.source = source
        super().__init__("\n".join(self.problems))


@dataclass
class Study:
    name: str
    fmu: str
    points: list  # unique points, dict name -> value, in design order
    stop_time: float | None = None
    output_interval: float = 1e-3
    fixed: dict = field(default_factory=dict)
    metrics: tuple = DEFAULT_GROUPS
    swept: tuple = ()  # names of the varied parameters, in TOML order
    # Wall-time limit per run. Not part of the key: it does not change a finished run's
    # results, and timed-out points are re-run by the next run of the study anyway.
    timeout: float | None = 60.0
    design: str = "grid"
    tilt_deg: float = metrics_mod.FALL_TILT_DEG
    penetration: float = metrics_mod.SINK_PENETRATION
    record: tuple = ()
    custom: tuple = ()  # metric functions (metrics.metric)
    on_invalid: str = "error"
    samples: list = field(default_factory=list)  # every design sample in order, repeats kept
    n_design: int = 0  # samples[:n_design] are the design's, the rest explicit [[points]]
    problem: dict | None = None  # sobol/morris: names, bounds (in sampling space), scales
    seed: int = 0
    second_order: bool = False
    raw: dict = field(default_factory=dict)  # the spec as given (stored with the results)

    def scenario(self) -> dict:
        return {
            "stop_time": self.stop_time,
            "output_interval": self.output_interval,
            "fixed": {k: _norm(v) for k, v in sorted(self.fixed.items())},
        }

    def key(self, point: dict) -> str:
        payload = {"params": {k: _norm(v) for k, v in sorted(point.items())}, "scenario": self.scenario()}
        text = json.dumps(payload, sort_keys=True, allow_nan=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def verdict(self) -> dict:
        return {"tilt": math.radians(self.tilt_deg), "penetration": self.penetration}

    def metric_names(self) -> list:
        return metrics_mod.names(self.metrics, self.record, self.custom)


def _load_custom(entries, base, problems):
    """custom_metrics = ["file.py:function", ...] -> functions (relative to the spec file)."""
    funcs = []
    if not isinstance(entries, list):
        problems.append(f"custom_metrics = {entries!r}: give a list of 'FILE.py:FUNCTION'")
        return funcs
    for e in entries:
        if not isinstance(e, str) or ":" not in e:
            problems.append(f"custom_metrics: {e!r} is not 'FILE.py:FUNCTION'")
            continue
        file, fn = e.rsplit(":", 1)
        path = Path(file)
        if not path.is_absolute():
            path = (base or Path.cwd()) / path
        if not path.is_file():
            problems.append(f"custom_metrics: {e!r}: no file {path}")
            continue
        modname = "triwheel_custom_" + hashlib.sha256(str(path.resolve()).encode()).hexdigest()[:8]
        try:
            s = importlib.util.spec_from_file_location(modname, path)
            mod = importlib.util.module_from_spec(s)
            sys.modules[modname] = mod
            s.loader.exec_module(mod)
        except Exception as ex:  # the user's file: report, do not crash
            problems.append(f"custom_metrics: {e!r}: importing {path} failed: {type(ex).__name__}: {ex}")
            continue
        f = getattr(mod, fn, None)
        if not callable(f):
            names = [n for n in dir(mod) if callable(getattr(mod, n)) and not n.startswith("_")]
            problems.append(f"custom_metrics: {e!r}: {path.name} has no function {fn!r}{_mean(fn, names)}")
            continue
        funcs.append(f)
    return funcs


def _outputs_problems(model, names, where, problems):
    for n in names:
        v = model.vars.get(n)
        if v is None:
            problems.append(f"{where}: the FMU has no variable {n!r}{model.suggest(n, settable_only=False)}")
        elif v.type != "Real":
            problems.append(f"{where}: {n!r} is {v.type}; only Real variables can be recorded")


def _fmu(d, base, problems):
    """-> (resolved path, model.Model or None)."""
    from .model import model as load_model

    if "fmu" in d:
        fmu, origin = Path(d["fmu"]), None
        if not fmu.is_absolute():
            fmu = (base or Path.cwd()) / fmu
    else:
        fmu, origin = default_fmu()
    if not fmu.is_file():
        if origin is None:
            hint = ""
        elif origin.startswith("$"):
            hint = f" (from {origin})"
        else:
            hint = (
                f" (no `fmu` in the spec, no ${FMU_ENV}, none packaged: name one, or build it in the checkout: "
                "cargo run --release -q -p fmu-build)"
            )
        problems.append(f"fmu: no such file {fmu}{hint}")
        return fmu, None
    try:
        return fmu, load_model(fmu)
    except Exception as e:
        problems.append(f"fmu: {fmu} is not a readable FMU: {type(e).__name__}: {e}")
        return fmu, None


def _design(d, problems):
    design = d.get("design", "grid")
    if design not in DESIGNS:
        problems.append(f"design = {design!r}: must be one of {', '.join(DESIGNS)}{_mean(str(design), DESIGNS)}")
        return None
    if design == "grid":
        for k in ("samples", "seed", "levels", "second_order"):
            if k in d:
                problems.append(f"{k}: not used by the grid design (lhs, sobol, morris)")
    if design in ("lhs", "sobol") and "levels" in d:
        problems.append("levels: for the morris design only")
    if design in ("lhs", "morris") and "second_order" in d:
        problems.append("second_order: for the sobol design only")
    return design


def _metric_settings(d, base, custom_metrics, model, problems):
    """-> (metric groups, recorded outputs, custom metric functions)."""
    groups = d.get("metrics", list(DEFAULT_GROUPS))
    if not isinstance(groups, list) or not all(isinstance(g, str) for g in groups):
        problems.append(f"metrics = {groups!r}: give a list of metric groups ({', '.join(METRIC_GROUPS)})")
        groups = []
    for g in groups:
        if g not in METRIC_GROUPS:
            hint = (
                " (a run's fall and sinking are its verdict now, always recorded)"
                if g == "fell"
                else _mean(g, METRIC_GROUPS)
            )
            problems.append(f"metrics: unknown metric group {g!r}{hint}; known: {', '.join(METRIC_GROUPS)}")
    record = d.get("record", [])
    if not isinstance(record, list) or not all(isinstance(x, str) for x in record):
        problems.append(f"record = {record!r}: give a list of FMU output names")
        record = []
    custom = list(custom_metrics) + _load_custom(d.get("custom_metrics", []), base, problems)
    for f in custom:
        if not callable(f):
            problems.append(f"custom metric {f!r} is not a function")
    custom = [metrics_mod.as_metric(f) for f in custom if callable(f)]
    builtin, seen = set(metrics_mod.names(groups, record, ())), set()
    for f in custom:
        if f.metric_name in seen:
            problems.append(f"custom metric name {f.metric_name!r} is used twice")
        if f.metric_name in builtin:
            problems.append(f"custom metric name {f.metric_name!r} is a built-in column")
        seen.add(f.metric_name)
    if model is not None:
        _outputs_problems(model, record, "record", problems)
        for f in custom:
            _outputs_problems(model, f.metric_outputs, f"custom metric {f.metric_name!r} outputs", problems)
    return groups, record, custom


def _verdict_limits(vd, problems):
    tilt_deg = vd.get("tilt_deg", metrics_mod.FALL_TILT_DEG)
    if not _is_num(tilt_deg) or not 0 < tilt_deg <= 180:
        problems.append(f"verdict.tilt_deg = {tilt_deg!r}: give degrees in (0, 180]")
        tilt_deg = metrics_mod.FALL_TILT_DEG
    pen = vd.get("penetration", metrics_mod.SINK_PENETRATION)
    if not _is_num(pen) or not pen > 0:
        problems.append(f"verdict.penetration = {pen!r}: give a depth > 0 in m")
        pen = metrics_mod.SINK_PENETRATION
    return float(tilt_deg), float(pen)


def _times(sc, model, problems):
    """-> (stop_time or None, output interval, timeout or None) of [scenario]."""
    stop_time = sc.get("stop_time")
    start = model.start_time if model is not None else 0.0
    if stop_time is not None and (not _is_num(stop_time) or not math.isfinite(stop_time) or stop_time <= start):
        problems.append(f"scenario.stop_time = {stop_time!r}: give a time in s after the start ({start:g} s)")
        stop_time = None
    interval = sc.get("output_interval", 1e-3)
    if not _is_num(interval) or not interval > 0 or not math.isfinite(interval):
        problems.append(f"scenario.output_interval = {interval!r}: give a step > 0 in s")
        interval = 1e-3
    timeout = sc.get("timeout", 60.0)
    if timeout is not None and (not _is_num(timeout) or not timeout > 0):
        problems.append(f"scenario.timeout = {timeout!r}: give a wall-time limit > 0 in s")
        timeout = 60.0
    return (
        None if stop_time is None else float(stop_time),
        float(interval),
        None if timeout is None else float(timeout),
    )


class _Names:
    """Checks variable names and values against the model, collecting problems."""

    def __init__(self, model, problems):
        self.model, self.problems = model, problems

    def var(self, name, where):
        if name.startswith(TEST_PREFIX) or self.model is None:
            return None
        return _var(self.model, name, where, self.problems)

    def values(self, table, where_of) -> dict:
        """{name: value} -> the same with values in their variables' types (test hooks kept)."""
        out = {}
        for name, value in table.items():
            if name.startswith(TEST_PREFIX):
                out[name] = value
                continue
            where = where_of(name)
            v = self.var(name, where)
            if v is not None:
                val, p = coerce(v, value, where)
                p = p or _range_problem(v, val, where)
                if p:
                    self.problems.append(p)
                out[name] = val
        return out


def _parameters(params, fixed_names, design, names, problems):
    """[parameters."NAME"] tables -> (grid axes, sampling bounds)."""
    axes, bounds = {}, {}
    allowed = GRID_KEYS if design == "grid" else RANGE_KEYS if design in SAMPLED else GRID_KEYS + RANGE_KEYS
    for name, entry in params.items():
        where = f"[parameters.{json.dumps(name)}]"
        v = names.var(name, where)
        if name in fixed_names:
            problems.append(f"{where}: {name!r} is also in [scenario.fixed]; give it one place")
        if not isinstance(entry, dict):
            problems.append(f"{where}: give a table (values/linspace/logspace or min/max), not {entry!r}")
            continue
        _keys(
            entry,
            allowed,
            where,
            problems,
            hint=(
                TOP_KEYS,
                f" (a top-level key written after {where} belongs to that table in "
                "TOML: move it above the first [table])",
            ),
        )
        if v is None or design is None or any(k not in allowed for k in entry):
            continue
        if design == "grid":
            ax = _axis(v, entry, where, problems)
            if ax is not None:
                axes[name] = ax
        else:
            b = _bounds(v, entry, where, problems)
            if b is not None:
                bounds[name] = b
    return axes, bounds


def _sampling(d, design, n_params, have_model, problems) -> dict:
    """seed, samples, second_order, levels of a sampled design."""
    out = {"seed": 0, "samples": None, "second_order": False, "levels": None}
    if design not in SAMPLED:
        return out
    where = f"design {design!r}"
    seed = d.get("seed", 0)
    if not _is_int(seed) or isinstance(seed, float) or seed < 0:
        problems.append(f"seed = {seed!r}: a whole number >= 0")
    else:
        out["seed"] = int(seed)
    samples = out["samples"] = _whole(d, "samples", where, {"lhs": 1, "sobol": 2, "morris": 2}[design], problems)
    if design == "sobol" and samples is not None and samples & (samples - 1):
        problems.append(
            f"samples = {samples}: the sobol design wants a power of 2 (Sobol' sequence "
            f"balance), e.g. {1 << (samples.bit_length() - 1)} or {1 << samples.bit_length()}"
        )
    if design in ("sobol", "morris") and n_params < 2 and have_model:
        problems.append(f"{where}: a sensitivity design needs at least 2 parameters, not {n_params}")
    if design == "sobol":
        so = d.get("second_order", False)
        if not isinstance(so, bool):
            problems.append(f"second_order = {so!r}: true or false")
        else:
            out["second_order"] = so
    if design == "morris":
        levels = out["levels"] = _whole(d, "levels", where, 2, problems, default=4)
        if levels is not None and levels % 2:
            problems.append(f"levels = {levels}: the morris design wants an even number of levels")
    return out


def from_dict(d: dict, base: Path | None = None, custom_metrics=(), source=None) -> Study:
    """Checks a parsed spec against the FMU and expands its design; raises SpecError."""
    problems = []
    if not isinstance(d, dict):
        raise SpecError([f"a study spec is a table (dict), not {type(d).__name__}"], source)
    _keys(d, TOP_KEYS, "spec", problems)
    sc = _subtable(d, "scenario", SCENARIO_KEYS, problems)
    vd = _subtable(d, "verdict", VERDICT_KEYS, problems)
    fmu, model = _fmu(d, base, problems)
    design = _design(d, problems)
    groups, record, custom = _metric_settings(d, base, custom_metrics, model, problems)
    on_invalid = d.get("on_invalid", "error")
    if on_invalid not in ("error", "record"):
        problems.append(f"on_invalid = {on_invalid!r}: 'error' or 'record'")
    tilt_deg, pen = _verdict_limits(vd, problems)
    stop_time, interval, timeout = _times(sc, model, problems)
    names = _Names(model, problems)
    fx = sc.get("fixed", {})
    if not isinstance(fx, dict):
        problems.append("scenario.fixed: give a table [scenario.fixed]")
        fx = {}
    fixed = names.values(fx, lambda n: f"scenario.fixed.{n!r}")
    # files (a height map) named relative to the spec: absolute from here on (mapfiles.py)
    fixed = mapfiles.resolve(fixed, base, "scenario.fixed", problems)
    params = d.get("parameters", {})
    if not isinstance(params, dict):
        problems.append('parameters: give tables [parameters."NAME"]')
        params = {}
    axes, bounds = _parameters(params, fx, design, names, problems)
    extra = d.get("points", [])
    if not isinstance(extra, list) or not all(isinstance(p, dict) for p in extra):
        problems.append("points: give [[points]] tables of NAME = value")
        extra = []
    explicit = [names.values(p, lambda n, k=k: f"[[points]] #{k + 1} {n!r}") for k, p in enumerate(extra)]
    sm = _sampling(d, design, len(params), model is not None, problems)
    if problems:
        raise SpecError(problems, source)

    problem = None
    if design == "grid":
        combos = itertools.product(*axes.values()) if axes else ()
        design_pts = [dict(zip(axes, combo, strict=True)) for combo in combos]
    elif design == "lhs":
        design_pts = _lhs(bounds, sm["samples"], sm["seed"])
    else:
        from . import sensitivity

        design_pts, problem = sensitivity.design(
            design, bounds, sm["samples"], sm["seed"], second_order=sm["second_order"], levels=sm["levels"]
        )
    all_pts = [mapfiles.resolve(p, base, f"point {k + 1}", problems) for k, p in enumerate(design_pts + explicit)]
    if problems:
        raise SpecError(problems, source)
    if not all_pts:
        raise SpecError(['the design has no points: give [parameters."NAME"] tables or [[points]]'], source)
    study = Study(
        name=str(d.get("name", "study")),
        fmu=str(fmu.resolve()),
        points=[],
        stop_time=stop_time,
        output_interval=interval,
        fixed=fixed,
        metrics=tuple(groups),
        swept=tuple(params),
        timeout=timeout,
        design=design,
        tilt_deg=tilt_deg,
        penetration=pen,
        record=tuple(record),
        custom=tuple(custom),
        on_invalid=on_invalid,
        problem=problem,
        seed=sm["seed"],
        second_order=sm["second_order"],
        raw=_jsonable(d),
    )
    seen, uniq = {}, []
    for k, p in enumerate(all_pts):
        key = study.key(p)
        if key in seen:
            # sobol/morris samples repeat by construction; elsewhere a repeat is a mistake
            if design in ("sobol", "morris") and k < len(design_pts):
                continue
            problems.append(f"point {k + 1} {_show(p)} is the same as point {seen[key] + 1}")
            continue
        seen[key] = k
        uniq.append(p)
    if problems:
        more = len(problems) - 20
        raise SpecError(problems[:20] + ([f"... and {more} more repeated points"] if more > 0 else []), source)
    study.points, study.samples, study.n_design = uniq, all_pts, len(design_pts)
    return study


_show = show_point


def _jsonable(x):
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (str, bool, int, float)) or x is None:
        return x
    return str(x)


def load(spec, custom_metrics=()) -> Study:
    """Accepts a Study, a dict (as parsed TOML) or a path to a TOML file; raises SpecError."""
    if isinstance(spec, Study):
        if custom_metrics:
            raise SpecError(
                [
                    "custom_metrics: give them where the Study is made "
                    "(load_spec(path, custom_metrics=...)), not with a ready Study"
                ]
            )
        return spec
    if isinstance(spec, dict):
        return from_dict(spec, custom_metrics=custom_metrics)
    path = Path(spec)
    try:
        with open(path, "rb") as f:
            d = tomllib.load(f)
    except FileNotFoundError:
        raise SpecError([f"{path}: no such study file"], str(path)) from None
    except tomllib.TOMLDecodeError as e:
        raise SpecError([f"{path}: not valid TOML: {e}"], str(path)) from None
    return from_dict(d, base=path.resolve().parent, custom_metrics=custom_metrics, source=str(path))


def from_metadata(meta) -> Study:
    """The Study of stored results (store.metadata / df.attrs["study"]): the same points,
    samples and keys; custom metric files are not loaded again (they do not enter keys)."""
    if not meta or "spec" not in meta:
        raise SpecError(["these results carry no study metadata (written before issue 14?)"])
    d = dict(meta["spec"])
    d.pop("custom_metrics", None)
    fmu = Path(meta.get("fmu", {}).get("path", ""))
    d["fmu"] = str(fmu if fmu.is_file() else default_fmu()[0])
    return from_dict(d, base=Path(d["fmu"]).parent)
