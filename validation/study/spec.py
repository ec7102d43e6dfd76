"""Study descriptions: a TOML file becomes a list of parameter points plus a scenario.

TOML is the format because Python 3.11 reads it without a dependency and the CLI's own
parameter files are TOML too, so a researcher can copy `[contact]` values across. Example::

    name = "k_c1"
    fmu = "../../target/fmu/TriWheel.fmu"   # optional; relative to this file
    design = "grid"                        # "grid" (cartesian product) or "lhs"
    samples = 100                          # lhs only
    seed = 1                               # lhs only
    metrics = ["torque", "power", "penetration", "slip", "tilt", "events", "fell"]

    [scenario]
    stop_time = 1.2          # default: the FMU's default experiment (4.6 s)
    output_interval = 1e-3   # communication step, s
    timeout = 60.0           # wall-time limit per run, s (status "timeout"); not in the key
    [scenario.fixed]         # start values applied to every point
    "contact.c2" = 800.0

    [parameters."contact.k"]
    logspace = [1e4, 1e6, 3]      # start, stop, num (values, not exponents)
    [parameters."contact.c1"]
    linspace = [300.0, 1500.0, 3]
    [parameters."contact.no_adhesion"]
    values = [true, false]
    # lhs: [parameters."contact.k"] min = 1e4, max = 1e6, scale = "log"

    [[points]]                    # explicit extra points, appended to the design
    "contact.k" = -1.0

A point's key hashes its parameters *and* the scenario, so changing the stop time of a
study never silently reuses results of the old one, while reordering the TOML does.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO / "target" / "fmu" / "TriWheel.fmu"
METRIC_GROUPS = ("torque", "power", "penetration", "slip", "tilt", "events", "fell")


@dataclass
class Study:
    name: str
    fmu: str
    points: list  # list of dict name -> value
    stop_time: float | None = None
    output_interval: float = 1e-3
    fixed: dict = field(default_factory=dict)
    metrics: tuple = METRIC_GROUPS
    swept: tuple = ()  # names of the varied parameters, in TOML order
    # Wall-time limit per run. Not part of the key: it does not change a finished run's
    # results, and timed-out points are re-run by the next run of the study anyway.
    timeout: float | None = 60.0

    def scenario(self) -> dict:
        return {"stop_time": self.stop_time, "output_interval": self.output_interval,
                "fixed": {k: _norm(v) for k, v in sorted(self.fixed.items())}}

    def key(self, point: dict) -> str:
        payload = {"params": {k: _norm(v) for k, v in sorted(point.items())},
                   "scenario": self.scenario()}
        text = json.dumps(payload, sort_keys=True, allow_nan=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def _norm(v):
    # 1e4 and 10000 must hash alike; bools stay bools (the FMU's Boolean variables).
    if isinstance(v, bool):
        return v
    if isinstance(v, (int, float, np.integer, np.floating)):
        return float(v)
    return v


def _axis(name: str, d: dict) -> list:
    if "values" in d:
        return [_norm(v) for v in d["values"]]
    if "linspace" in d:
        a, b, n = d["linspace"]
        return [float(x) for x in np.linspace(a, b, int(n))]
    if "logspace" in d:
        a, b, n = d["logspace"]
        if a <= 0 or b <= 0:
            raise ValueError(f"parameter {name!r}: logspace bounds must be positive")
        return [float(x) for x in np.geomspace(a, b, int(n))]
    raise ValueError(f"parameter {name!r}: give values, linspace or logspace (grid design)")


def _lhs(params: dict, samples: int, seed: int) -> list:
    """Latin hypercube: one sample per stratum per axis, strata paired by random permutation."""
    rng = np.random.default_rng(seed)
    cols = {}
    for name, d in params.items():
        lo, hi = float(d["min"]), float(d["max"])
        u = (rng.permutation(samples) + rng.random(samples)) / samples
        if d.get("scale", "linear") == "log":
            if lo <= 0 or hi <= 0:
                raise ValueError(f"parameter {name!r}: log scale needs positive bounds")
            cols[name] = np.exp(np.log(lo) + u * (np.log(hi) - np.log(lo)))
        else:
            cols[name] = lo + u * (hi - lo)
    return [{n: float(cols[n][i]) for n in params} for i in range(samples)]


def from_dict(d: dict, base: Path | None = None) -> Study:
    params = d.get("parameters", {})
    design = d.get("design", "grid")
    if design == "grid":
        names = list(params)
        axes = [_axis(n, params[n]) for n in names]
        points = [dict(zip(names, combo)) for combo in itertools.product(*axes)] if names else []
    elif design == "lhs":
        points = _lhs(params, int(d["samples"]), int(d.get("seed", 0)))
    else:
        raise ValueError(f"design must be 'grid' or 'lhs', not {design!r}")
    points += [{k: _norm(v) for k, v in p.items()} for p in d.get("points", [])]
    fmu = Path(d["fmu"]) if "fmu" in d else DEFAULT_FMU
    if not fmu.is_absolute():
        fmu = (base or Path.cwd()) / fmu
    sc = d.get("scenario", {})
    metrics = tuple(d.get("metrics", METRIC_GROUPS))
    unknown = set(metrics) - set(METRIC_GROUPS)
    if unknown:
        raise ValueError(f"unknown metric groups {sorted(unknown)}; known: {METRIC_GROUPS}")
    # Keys must be unique, otherwise "every point exactly once" is ambiguous.
    seen, uniq = set(), []
    study = Study(name=d.get("name", "study"), fmu=str(fmu.resolve()), points=[],
                  stop_time=sc.get("stop_time"), output_interval=float(sc.get("output_interval", 1e-3)),
                  fixed=dict(sc.get("fixed", {})), metrics=metrics, swept=tuple(params),
                  timeout=float(sc["timeout"]) if sc.get("timeout") is not None else 60.0)
    for p in points:
        k = study.key(p)
        if k not in seen:
            seen.add(k)
            uniq.append(p)
    study.points = uniq
    return study


def load(spec) -> Study:
    """Accepts a Study, a dict (as parsed TOML) or a path to a TOML file."""
    if isinstance(spec, Study):
        return spec
    if isinstance(spec, dict):
        return from_dict(spec)
    path = Path(spec)
    with open(path, "rb") as f:
        return from_dict(tomllib.load(f), base=path.resolve().parent)
