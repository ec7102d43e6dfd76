"""What is stored with a study's results: units, types, the spec, the FMU, tool versions.

`study_metadata(study)` is the JSON written into every Parquet file's schema metadata
(store.py) and read back as `df.attrs["study"]`; `label(name, meta)` is the axis label
"name [unit]" that plots and the report use.
"""

from __future__ import annotations

import platform
import sys
from importlib import metadata as _pkgmeta

from . import metrics

TOOLS = ("fmpy", "numpy", "pandas", "pyarrow", "dask", "distributed", "SALib", "matplotlib")


def _version(pkg):
    try:
        return _pkgmeta.version(pkg)
    except _pkgmeta.PackageNotFoundError:
        return None


def _dtype(var, values):
    if var is not None:
        return {"Real": "float", "Integer": "int", "Enumeration": "int", "Boolean": "bool"}.get(var.type, "str")
    # test-only hook columns (spec.TEST_PREFIX): whatever they hold
    if all(isinstance(v, bool) for v in values):
        return "bool"
    if all(isinstance(v, str) for v in values):
        return "str"
    return "float"


def study_metadata(study) -> dict:
    from .model import model

    m = model(study.fmu)
    params = sorted({n for p in study.points for n in p} | set(study.fixed))
    dtypes = {n: _dtype(m.vars.get(n), [p[n] for p in study.points if n in p]) for n in params}
    units = metrics.units(study.metrics, study.record, study.custom, m.unit)
    descriptions = {}
    for n in params:
        v = m.vars.get(n)
        if v is not None:
            units[n] = v.unit
            descriptions[n] = v.description
    for n in study.record:
        descriptions[n] = m.vars[n].description
    return {
        "name": study.name,
        "design": study.design,
        "spec": study.raw,
        "scenario": study.scenario(),
        "timeout": study.timeout,
        "verdict": {"tilt_deg": study.tilt_deg, "penetration": study.penetration},
        "swept": list(study.swept),
        "points": len(study.points),
        "metrics": list(study.metrics),
        "record": list(study.record),
        "custom_metrics": [f.metric_name for f in study.custom],
        "fmu": {"path": study.fmu, "guid": m.guid, "sha256": m.sha256, "generation_tool": m.generation_tool},
        "dtypes": dtypes,
        "units": units,
        "descriptions": descriptions,
        "tools": {"python": sys.version.split()[0], "platform": platform.platform(), **{t: _version(t) for t in TOOLS}},
    }


def slug(name) -> str:
    """A file-name-safe form of a column name (plots of `leg[2].joint[3].tau.peak`)."""
    import re

    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def unit(name, meta) -> str:
    """The unit as stored: the FMU's machine name (`N.m`), which the Parquet metadata, the CSV
    export's unit row and any program reading them keep."""
    return ((meta or {}).get("units") or {}).get(name, "") or ""


_SUPERSCRIPT = str.maketrans("23", "²³")


def people_unit(u: str) -> str:
    """A unit as people write it: `N.m` -> `N·m`, `rad/s2` -> `rad/s²`, `kg.m2` -> `kg·m²`
    (FMI units are ASCII, with `.` for a product and a trailing digit for a power)."""
    import re

    u = re.sub(r"(?<=[A-Za-z])\.(?=[A-Za-z])", "·", u)
    return re.sub(r"(?<=[A-Za-z])([23])\b", lambda m: m.group(1).translate(_SUPERSCRIPT), u)


def label(name, meta) -> str:
    """`name [unit]` for plots, tables and messages people read (people_unit)."""
    u = people_unit(unit(name, meta))
    return f"{name} [{u}]" if u else name
