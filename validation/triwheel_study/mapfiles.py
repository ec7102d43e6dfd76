"""The files a study's parameters name (the height map, `terrain.file`), resolved and shipped.

A spec names a map relative to the spec file (or absolutely); `resolve` makes every such value
an absolute path on the driver, checked to exist, so that the FMU (which resolves a relative
name against its own resources directory, an extracted temporary folder on every worker) and
the preflight read the same file. A study may vary the map (a grid over several files): each
distinct file is shipped to every worker once, by content hash, as ship.py ships the FMU
(`ship`), and `localize` swaps the driver's path in a point's start values for the worker's
copy. A worker that shares the driver's disk (a LocalCluster) gets a copy all the same, so a
map edited while the study runs cannot change points already on their way.

The FMU state the preflight hands a worker names the driver's path; a worker whose file
differs (or is missing) has the state refused by the FMU, naming the file, and then
initializes from the start values as lean.Runner does for any state it cannot restore.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

FILE_PARAMS = ("terrain.file",)


def resolve(values: dict, base, where: str, problems: list) -> dict:
    """`values` with each file parameter's non-empty text made an absolute path (relative to
    `base`, the spec's directory, or the working directory); a missing file is a problem."""
    out = dict(values)
    for name in FILE_PARAMS:
        v = out.get(name)
        if not isinstance(v, str) or not v:
            continue
        p = Path(v)
        if not p.is_absolute():
            p = Path(base or Path.cwd()) / p
        if not p.is_file():
            problems.append(f"{where} {name!r} = {v!r}: no file {p}")
            continue
        out[name] = str(p.resolve())
    return out


def files_of(study) -> list:
    """The distinct files the study's fixed values and points name, sorted."""
    found = set()
    for values in [study.fixed, *study.points]:
        for name in FILE_PARAMS:
            v = values.get(name)
            if isinstance(v, str) and v:
                found.add(v)
    return sorted(found)


def ship(client, paths) -> dict:
    """Uploads each file to every worker (by content hash, ship._upload_by_sha) -> {the
    driver's path: the file's name in a worker's local directory}."""
    from .ship import _registered, _upload_by_sha

    if not paths:
        return {}
    have = _registered(client)
    tmp = tempfile.mkdtemp(prefix="triwheel-ship-maps-")
    try:
        out = {}
        for p in paths:
            suffix = Path(p).suffix
            _, fname = _upload_by_sha(client, p, tmp, have, "triwheel-map-{sha}", "triwheel_map_{sha}" + suffix)
            out[p] = fname
        return out
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _local_directory():
    try:
        from distributed import get_worker

        return get_worker().local_directory
    except (ImportError, ValueError):
        return None


def localize(values: dict, shipped: dict | None) -> dict:
    """`values` with each file parameter naming a shipped file turned to this worker's copy
    (outside a Dask worker, or for a file not shipped, unchanged)."""
    if not shipped:
        return values
    here = _local_directory()
    if here is None:
        return values
    out = dict(values)
    for name in FILE_PARAMS:
        v = out.get(name)
        if isinstance(v, str) and v in shipped:
            local = os.path.join(here, shipped[v])
            if not os.path.isfile(local):
                raise FileNotFoundError(f"{name} {v!r} was not shipped to this worker ({local} missing)")
            out[name] = local
    return out
