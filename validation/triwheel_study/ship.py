"""Ships what a worker needs (the FMU, this package) to Dask workers without a shared disk.

Both go out as distributed's own `UploadFile` worker plugins, named by content hash:

- a plugin is stored by the scheduler and set up on every current worker *and on every
  worker that joins later* - including the one a nanny restarts after a worker died, which
  a one-off `scatter` would miss (scattered data is lost with the last worker holding it);
- distributed's own class can be unpickled on a worker that cannot import `triwheel_study` yet (a
  plugin class of ours could not: the package it would ship is the one it lives in);
- the name carries the sha, so a second study with the same FMU or code sends nothing
  (checked against the scheduler's registered plugins), and a new FMU build or edited
  code gets a new name instead of being confused with an old one.

The native helper of the lean loop (lean.native_library, when built) goes out the same way,
as `<local_directory>/triwheel_lean_loop_<sha><suffix>`; a worker that cannot load it (another
platform) runs the loop in Python, with the same results.

The FMU lands as `<local_directory>/<sha>.fmu` on each worker (worker.fmu_file finds it),
the package as `<local_directory>/triwheel_study_<sha>.zip`, put first on sys.path and
imported by the plugin; triwheel_study/__init__ drops stale submodules of an older copy. The
scheduler gets the package as well (SchedulerUploadFile): recent distributed versions
unpickle task graphs there, and tasks name triwheel_study.task.run_chunk, which imports nothing.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import zipfile
from pathlib import Path

PKG_DIR = Path(__file__).resolve().parent


def sha_file(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()[:16]


def _package_files():
    return sorted(p for p in PKG_DIR.glob("*.py"))


def package_sha() -> str:
    h = hashlib.sha256()
    for p in _package_files():
        h.update(p.name.encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def package_zip(dest_dir) -> Path:
    """validation/triwheel_study/*.py as `triwheel_study/...` in a zip named by the content hash.

    Fixed timestamps make the zip itself deterministic; only .py files go in (no caches).
    """
    path = Path(dest_dir) / f"triwheel_study_{package_sha()}.zip"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for p in _package_files():
            info = zipfile.ZipInfo(f"{PKG_DIR.name}/{p.name}", date_time=(2020, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, p.read_bytes())
    return path


def _registered(client) -> set:
    """Names of the worker and scheduler plugins the scheduler already has."""
    try:
        return set(
            client.run_on_scheduler(
                lambda dask_scheduler: list(dask_scheduler.worker_plugins) + list(dask_scheduler.plugins)
            )
        )
    except Exception:
        return set()


def ship(client, fmu_path, package=None) -> str:
    """Makes the FMU (and this package) available on all workers -> the FMU's sha.

    package: None ships the package to the scheduler and workers unless they run in this
    very process (a LocalCluster's scheduler does; re-importing the package there would swap
    the driver's own modules under it); True/False force it on/off for other processes.
    The sha is taken of a private copy, and that copy is what is sent, so an FMU rebuilt
    while a study starts cannot be shipped under another build's hash.
    """
    from distributed.diagnostics.plugin import SchedulerUploadFile, UploadFile

    have = _registered(client)
    tmp = tempfile.mkdtemp(prefix="triwheel-ship-")
    try:
        if package is None or package:
            name = f"triwheel-study-{package_sha()}"
            me = os.getpid()
            zpath = None
            if name + "-scheduler" not in have and client.run_on_scheduler(os.getpid) != me:
                # the scheduler unpickles task graphs, so it must import triwheel_study.task too
                zpath = zpath or str(package_zip(tmp))
                client.register_plugin(SchedulerUploadFile(zpath, load=True), name=name + "-scheduler")
            if name not in have and me not in client.run(os.getpid).values():
                zpath = zpath or str(package_zip(tmp))
                client.register_plugin(UploadFile(zpath, load=True), name=name)
        sha, _ = _upload_by_sha(client, fmu_path, tmp, have, "triwheel-fmu-{sha}", "{sha}.fmu")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return sha


def _upload_by_sha(client, path, tmp, have, plugin, fname):
    """Uploads `path` to every worker (distributed's UploadFile) as `fname` under the plugin
    name `plugin`, both formatted with the sha of a private copy in `tmp`, which is what is
    sent (a file rebuilt meanwhile cannot go out under another build's hash); nothing is sent
    when the scheduler already has that plugin. -> (sha, the file name on the workers)."""
    from distributed.diagnostics.plugin import UploadFile

    copy = os.path.join(tmp, "copy")
    shutil.copyfile(path, copy)
    sha = sha_file(copy)
    fname = fname.format(sha=sha)
    if plugin.format(sha=sha) not in have:
        # UploadFile keeps the base name; naming the copy by sha makes the sha the key
        named = os.path.join(tmp, fname)
        os.replace(copy, named)
        client.register_plugin(UploadFile(named, load=False), name=plugin.format(sha=sha))
    return sha, fname


def ship_native(client):
    """Uploads the lean loop's native helper (if this checkout built one) to every worker
    -> its file name there, or None (the workers then run the loop in Python)."""
    from .lean import native_library

    path = native_library()
    if path is None:
        from .lean import report_python_loop

        report_python_loop()
        return None
    suffix = os.path.splitext(path)[1]
    tmp = tempfile.mkdtemp(prefix="triwheel-ship-")
    try:
        return _upload_by_sha(
            client, path, tmp, _registered(client), "triwheel-lean-loop-{sha}", "triwheel_lean_loop_{sha}" + suffix
        )[1]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
