"""Drives a study: skip done points, fan the rest out to Dask in chunks, store rows as they finish.

The driver is the only writer of the results directory, so workers need no shared file
system for results; the FMU and this package are shipped to them (ship.py).

Chunks. One Dask task runs a chunk of points (worker.run_chunk), so Dask's per-task cost
(scheduling, messages, result transfer, a Parquet part per finished task) is paid per
chunk, not per run. By default the size adapts: the first tasks are single points (their
wall time is the first estimate of a run's cost), later ones hold about `task_seconds` of
work, and near the end chunks shrink so that no worker is left with a long tail. Only
about two chunks per worker thread are in flight at any time (one running, one queued so
a thread never waits for the driver), so a study of any size keeps its memory flat and
the driver can react to results (chunk size, retries).

What a kill loses. Rows are stored when their chunk finishes; killing the study loses the
chunks in flight (at most ~2 per worker thread, each ~task_seconds of work), killing a
worker loses its chunk in flight, which is then re-run.

Retries. A worker that dies (segfault, os._exit, OOM kill) surfaces as KilledWorker. A
chunk that killed its worker is split into single points, so the innocent points of the
chunk finish and only the culprit keeps dying; a point is tried at most 1 + `retries`
times and then recorded as failed ("worker died ..."). Dask blames a worker's death on
every task assigned to it, queued ones included, so once a worker has died only one task
per thread is kept in flight, and an innocent point is not blamed twice. On our own
LocalCluster the
scheduler's `allowed-failures` is 0 so that this bookkeeping is ours alone; an external
scheduler re-runs a task up to its own allowed-failures (default 3) before we hear of it.
`retries` is also given to Dask for exceptions a task raises (run_one never raises for a
point's own failure, so those are infrastructure errors: an FMU not shipped, a broken
worker); if they persist, the study stops with that error instead of recording every
point as failed.

Timeouts. A run longer than the study's `timeout` (wall clock, checked between steps) is
recorded with status "timeout"; a rerun of the study runs such points again (unlike
failed points, which are deterministic), e.g. after raising the timeout.
"""

from __future__ import annotations

import logging
import math
import os
import signal
import time
import uuid
import warnings
from collections import deque
from pathlib import Path

import pandas as pd
from tqdm.auto import tqdm

from . import mapfiles, metrics, spec as spec_mod, store as store_mod
from .ship import ship as ship_files, ship_native
from .task import run_chunk
from .worker import _nan_metrics

RERUN_STATUSES = ("timeout",)
# At most this many of a study's points get the pre-flight's FMU states (run_study; ~190 MB).
STATES_UP_TO = 2000
IN_FLIGHT_PER_THREAD = 2


# Dask's background timers, on the cluster run_study starts itself. Their defaults suit a
# long-lived cluster with a dashboard; on a study's own cluster they only take CPU from the runs:
# idle, each of the driver and two workers spent 1.0-1.1 s of CPU per 20 s (5 % of a core),
# 0.1-0.2 s with these (measured with psutil on a 2-core AMD EPYC host). The worker's
# statistical profiler (a sampling thread, every 10 ms) is most of the workers' share; the
# event-loop tick (every 20 ms) and the system and memory monitors the rest. Work stealing
# stays on. An external scheduler keeps its own configuration.
QUIET_CLUSTER = {
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
    "distributed.worker.profile.enabled": False,
}


def local_cluster(n_workers=None):
    """The LocalCluster run_study starts when given no scheduler: one single-threaded worker
    process per core (or n_workers) on 127.0.0.1, no dashboard, Dask's retries off (the driver
    counts a worker's death itself, see the module docstring) and QUIET_CLUSTER's timers."""
    import dask
    from distributed import LocalCluster

    with dask.config.set({"distributed.scheduler.allowed-failures": 0, **QUIET_CLUSTER}), warnings.catch_warnings():
        # the scheduler's HTTP server (health routes) moves on if 8787 is taken
        warnings.filterwarnings("ignore", message="Port .* is already in use")
        return LocalCluster(
            n_workers=n_workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        )


def _client(scheduler, n_workers, connect_timeout="30s"):
    """-> (client, cluster or None, whether we own the client). `scheduler` may be None,
    an address or a Client (used as is and left open)."""
    from distributed import Client

    if scheduler is None:
        # Retries after a worker death are counted by the driver (see module docstring).
        # The worker processes start with SIGINT ignored (inherited through fork/exec), so
        # Ctrl-C reaches the driver alone, which then shuts the cluster down in order.
        old = signal.signal(signal.SIGINT, signal.SIG_IGN) if _main_thread() else None
        try:
            from .worker import INSTANTIATE_LOCK  # the pre-flight thread may be loading the FMU

            with INSTANTIATE_LOCK:
                cluster = local_cluster(n_workers)
        finally:
            if old is not None:
                signal.signal(signal.SIGINT, old)
        return Client(cluster), cluster, True
    if isinstance(scheduler, str):
        try:
            return Client(scheduler, timeout=connect_timeout), None, True
        except (OSError, TimeoutError) as e:
            raise spec_mod.SpecError([f"scheduler {scheduler}: cannot connect ({type(e).__name__}: {e})"]) from None
    return scheduler, None, False


def _main_thread():
    import threading

    return threading.current_thread() is threading.main_thread()


class StudyInterrupted(KeyboardInterrupt):
    """Ctrl-C during a study: `done` of `total` points are on disk; a rerun resumes."""

    def __init__(self, done, total, out):
        super().__init__(f"interrupted: {done} of {total} done; rerun to resume ({out})")
        self.done, self.total, self.out = done, total, out


def _quiet_logs():
    for name in ("distributed", "tornado", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def _quiet_shutdown(client, own_cluster):
    # After Ctrl-C the closing cluster cancels the tasks in flight and its comms, and
    # distributed logs CancelledError / CommClosedError lines that say nothing about the
    # study: silence them here and, on our own LocalCluster, on its workers.
    _quiet_logs()
    if own_cluster:
        try:
            client.run(_quiet_logs, wait=True)
        except Exception:
            pass


def _pickled_metrics(funcs) -> bytes | None:
    """Custom metric functions by value (cloudpickle), so workers need not import their module."""
    if not funcs:
        return None
    import sys

    import cloudpickle

    mods = {f.__module__ for f in funcs} - {"__main__"}
    mods = {m for m in mods if m in sys.modules and not m.split(".")[0] == __name__.split(".")[0]}
    for m in mods:
        cloudpickle.register_pickle_by_value(sys.modules[m])
    try:
        return cloudpickle.dumps(list(funcs))
    finally:
        for m in mods:
            cloudpickle.unregister_pickle_by_value(sys.modules[m])


class _Preflight:
    """spec.preflight in a thread (the FMU's calls release the GIL); result() raises SpecError."""

    def __init__(self, study, keys, states=None):
        from concurrent.futures import ThreadPoolExecutor

        self._ex = ThreadPoolExecutor(1, thread_name_prefix="triwheel-preflight")
        self._fut = self._ex.submit(spec_mod.preflight, study, keys=keys, states=states, max_states=STATES_UP_TO)

    def result(self):
        problems = self._fut.result()
        if problems:
            raise spec_mod.SpecError(problems)

    def close(self):
        self._ex.shutdown(wait=True)


def default_out(study) -> Path:
    return Path("results") / "studies" / study.name


# option -> (smallest value, whole number?); the CLI's flags and run_study's arguments alike
_OPTIONS = {
    "workers": (1, True),
    "chunk": (1, True),
    "retries": (0, True),
    "task_seconds": (None, False),
    "timeout": (None, False),
}


def check_options(**given):
    """SpecError naming each bad option: a LocalCluster of -3 workers never starts and waits
    for ever, and 0 workers would silently mean one per core."""
    problems = []
    for name, v in given.items():
        if v is None:
            continue
        least, whole = _OPTIONS[name]
        flag = "--" + name.replace("_", "-")
        if whole and (isinstance(v, bool) or not isinstance(v, int)):
            problems.append(f"{flag} {v!r}: give a whole number")
        elif not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
            problems.append(f"{flag} {v!r}: give a number")
        elif least is not None and v < least:
            problems.append(f"{flag} {v!r}: give at least {least}")
        elif least is None and v <= 0:
            problems.append(f"{flag} {v!r}: give a positive number of seconds")
    if problems:
        raise spec_mod.SpecError(problems)


def check_out(out):
    """SpecError when `out` cannot be a results directory, before anything runs or is written
    (an existing file, a parent that is a file, no permission)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise spec_mod.SpecError([f"--out {out}: is a file, not a results directory"])
    if out.is_dir():
        if not os.access(out, os.W_OK | os.X_OK):
            raise spec_mod.SpecError([f"--out {out}: not writable"])
        return
    parent = out.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise spec_mod.SpecError([f"--out {out}: {parent} is a file, not a directory"])
    if not os.access(parent, os.W_OK | os.X_OK):
        raise spec_mod.SpecError([f"--out {out}: cannot create it, {parent} is not writable"])


class _Chunker:
    """Chooses chunk sizes: fixed `chunk`, or adaptive from the measured cost of a run."""

    def __init__(self, chunk, task_seconds):
        self.chunk, self.task_seconds = chunk, task_seconds
        self.est = None  # s per run, smoothed

    def observe(self, rows):
        w = [r["wall_time"] for r in rows if r["status"] == "ok"]
        if w:
            m = sum(w) / len(w)
            self.est = m if self.est is None else 0.7 * self.est + 0.3 * m

    def size(self, n_pending, slots):
        if self.chunk:
            return int(self.chunk)
        if self.est is None:
            return 1
        by_time = max(1, round(self.task_seconds / max(self.est, 1e-6)))
        tail = max(1, math.ceil(n_pending / slots))  # leave work for every slot to the end
        return min(by_time, tail)


def run_study(
    spec_or_path,
    scheduler=None,
    out=None,
    workers=None,
    progress=True,
    on_result=None,
    summary=True,
    chunk=None,
    task_seconds=1.0,
    retries=2,
    timeout=None,
    ship=None,
    custom_metrics=(),
    check=True,
) -> pd.DataFrame:
    """Runs every point not yet in `out` and returns all rows of the study's points.

    spec_or_path: a TOML path, a dict as parsed TOML, or a spec.Study. The spec is checked
    first (spec.SpecError, one line per problem), then every point by the FMU itself
    (`check=False` skips that pre-flight; spec `on_invalid = "record"` records rejected
    points as failed runs instead).
    scheduler: None starts a LocalCluster on 127.0.0.1 (one single-threaded worker process
    per core, or `workers`, the CLI's --workers); a "tcp://host:port" string connects to a running scheduler;
    a distributed.Client is used as is and left open. on_result(row) is called after each
    finished row is on disk (tests use it to interrupt a study).
    chunk: points per Dask task (None: adaptive, ~task_seconds of work per task).
    retries: extra attempts for a point whose worker died (and for task exceptions).
    timeout: wall-time limit per run in s (None: the study's scenario.timeout, 60 s).
    ship: send this package to the scheduler and workers (None: to those not running in
    this process, see ship.py; False: never); the FMU is always shipped, once per worker.
    custom_metrics: functions (metrics.metric) added to the spec's own.
    Ctrl-C raises StudyInterrupted (a KeyboardInterrupt) after a clean shutdown.

    On a LocalCluster, call it under `if __name__ == "__main__":` in a script: the worker
    processes are spawned and import the script's main module again.
    """
    check_options(workers=workers, chunk=chunk, retries=retries, task_seconds=task_seconds, timeout=timeout)
    study = spec_mod.load(spec_or_path, custom_metrics=custom_metrics)
    out = Path(out) if out is not None else default_out(study)
    check_out(out)
    done = store_mod.load(out) if out.exists() else pd.DataFrame()
    done_keys = set(done.loc[~done["status"].isin(RERUN_STATUSES), "key"]) if len(done) else set()
    todo = [(study.key(p), p) for p in study.points if study.key(p) not in done_keys]
    t0 = time.perf_counter()
    n_ok = n_failed = 0
    from .meta import study_metadata

    meta = study_metadata(study)
    if todo:
        # The FMU checks the points still to run before any of them runs, one instance per
        # core (6-9 ms a point: it builds each point's initial plan). On our own LocalCluster
        # that check overlaps with the cluster's start.
        checking = check and study.on_invalid == "error"
        # The check initializes every point, gait plan included; the workers start from the
        # FMU states it reached instead of planning each walk again (about 95 kB a point, so
        # for STATES_UP_TO points at most; the others initialize on the workers as before).
        states = {} if checking else None
        pre = _Preflight(study, {k for k, _ in todo}, states) if checking else None
        try:
            if pre is not None and scheduler is not None:
                pre.result()
            client, cluster, own = _client(scheduler, workers)
            if pre is not None:
                try:
                    pre.result()
                except spec_mod.SpecError:
                    if own:
                        client.close()
                    if cluster is not None:
                        cluster.close()
                    raise
        finally:
            if pre is not None:
                pre.close()
    st = store_mod.Store(out, meta=meta)
    if todo:
        from distributed import as_completed
        from distributed.scheduler import KilledWorker

        bar = tqdm(total=len(todo), desc=study.name, unit="run", disable=not progress, initial=0, smoothing=0.1)
        live = {}  # future -> [(key, params)]
        interrupted = False
        try:
            sha = ship_files(client, study.fmu, package=ship)
            base = {
                "sha": sha,
                "native": ship_native(client),
                "stop_time": study.stop_time,
                "output_interval": study.output_interval,
                "groups": list(study.metrics),
                "fixed": dict(study.fixed),
                "maps": mapfiles.ship(client, mapfiles.files_of(study)),
                "record": list(study.record),
                "custom": _pickled_metrics(study.custom),
                "verdict": study.verdict(),
                "timeout": study.timeout if timeout is None else timeout,
            }
            names = study.metric_names()
            pending, singles = deque(todo), deque()
            deaths = {}  # key -> times a worker died running it
            chunker = _Chunker(chunk, task_seconds)
            ac = as_completed()

            def submit(points):
                name = f"triwheel-{points[0][0]}-n{len(points)}-{uuid.uuid4().hex[:8]}"
                chunk = {**base, "points": points}
                if states:
                    chunk["states"] = {k: states[k] for k, _ in points if k in states}
                fut = client.submit(run_chunk, chunk, key=name, pure=False, retries=retries)
                live[fut] = points
                ac.add(fut)

            def fill():
                # After a worker death, no task waits queued behind another on a worker:
                # Dask blames every task assigned to a dying worker, running or not.
                per = 1 if deaths else IN_FLIGHT_PER_THREAD
                slots = per * max(1, sum(client.nthreads().values()))
                while singles and len(live) < slots:
                    submit([singles.popleft()])
                while pending and len(live) < slots:
                    n = min(chunker.size(len(pending), slots), len(pending))
                    submit([pending.popleft() for _ in range(n)])

            def died(points, exc):
                rows = []
                for key, params in points:
                    deaths[key] = deaths.get(key, 0) + 1
                    if len(points) == 1 and deaths[key] > retries:
                        rows.append(
                            {
                                "key": key,
                                **params,
                                "status": "failed",
                                "message": f"worker died while running this point, "
                                f"{deaths[key]} times: {type(exc).__name__}: {exc}",
                                "t_end": math.nan,
                                "wall_time": math.nan,
                                "cpu_time": math.nan,
                                **_nan_metrics(names),
                                "verdict": "failed",
                            }
                        )
                    else:
                        singles.append((key, params))
                return rows

            fill()
            for batch in ac.batches():
                rows = []
                for fut in batch:
                    points = live.pop(fut)
                    if fut.status == "finished":
                        got = fut.result()
                        chunker.observe(got)
                        rows += got
                    else:
                        exc = fut.exception()
                        if not isinstance(exc, KilledWorker):
                            raise RuntimeError(
                                f"study task {fut.key} ({len(points)} points) failed "
                                f"after {retries} retries: {type(exc).__name__}: {exc}"
                            ) from exc
                        rows += died(points, exc)
                    fut.release()
                fill()
                if not rows:
                    continue
                st.append(rows)
                if states:
                    for r in rows:
                        states.pop(r["key"], None)  # on disk: a rerun of it initializes afresh
                for r in rows:
                    if r["status"] == "ok":
                        n_ok += 1
                    else:
                        n_failed += 1
                bar.update(len(rows))
                bar.set_postfix(ok=n_ok, failed=n_failed, refresh=False)
                if on_result is not None:
                    for r in rows:
                        on_result(r)
        except KeyboardInterrupt:
            interrupted = True
            _quiet_shutdown(client, cluster is not None)
            raise
        finally:
            bar.close()
            try:
                if live and not interrupted:  # after Ctrl-C the workers just go (no cancel noise)
                    client.cancel(list(live))
                for f in live:
                    f.release()
                if own:
                    client.close()
                if cluster is not None:
                    cluster.close()
            except (KeyboardInterrupt, Exception):
                if not interrupted:
                    raise
            if interrupted:
                # counted on disk: a Ctrl-C may land between a part's rename and our counters
                on_disk = store_mod.load(out)
                keys = {study.key(p) for p in study.points}
                n_done = (
                    len(keys & set(on_disk.loc[~on_disk["status"].isin(RERUN_STATUSES), "key"])) if len(on_disk) else 0
                )
                raise StudyInterrupted(n_done, len(study.points), out) from None
    st.compact()
    df = st.load()
    order = {study.key(p): k for k, p in enumerate(study.points)}
    if len(df):
        # this study's rows, in the design's order (they finish in any order)
        df = df[df["key"].isin(order)]
        df = df.iloc[df["key"].map(order).argsort(kind="stable")].reset_index(drop=True)
    elapsed = time.perf_counter() - t0
    if summary:
        print(summarize(df, study, ran=len(todo), skipped=len(study.points) - len(todo), elapsed=elapsed, out=out))
    return df


MESSAGE_CHARS = 200


def cut(msg, n=MESSAGE_CHARS) -> str:
    """`msg` on one line, at most n characters, with an ellipsis where it was cut."""
    msg = " ".join(msg.split())
    return msg if len(msg) <= n else msg[: n - 1].rstrip() + "…"


def summarize(df, study, ran, skipped, elapsed, out, meta=None) -> str:
    """The end-of-study text: counts, verdicts, then a table of the main columns with units."""
    from .meta import label, study_metadata

    meta = meta or study_metadata(study)
    n_bad = int((df["status"] != "ok").sum()) if len(df) else 0
    lines = [
        f"study {study.name!r}: {len(study.points)} points, {ran} run now "
        f"({ran / elapsed if elapsed > 0 and ran else 0:.2f} runs/s, {elapsed:.1f} s), "
        f"{skipped} already done; {len(df) - n_bad} ran to the end, {n_bad} failed or timed out -> {out}"
    ]
    if len(df) and "verdict" in df:
        counts = df["verdict"].value_counts()
        lines.append(
            "  verdicts: "
            + ", ".join(f"{v} {int(counts.get(v, 0))}" for v in metrics.VERDICTS)
            + f"  ({metrics.verdict_rule(study.tilt_deg, study.penetration)})"
        )
    if n_bad:
        number = {study.key(p): (k, p) for k, p in enumerate(study.points)}
        bad = df[df["status"] != "ok"]
        for _, r in bad.head(5).iterrows():
            k, p = number.get(r["key"], (None, None))
            where = f"point {k + 1} {spec_mod.show_point(p)}" if p is not None else f"key {r['key']}"
            lines.append(f"  {r['status']} {where}: {cut(str(r['message']))}")
        if len(bad) > 5:
            lines.append(f"  ... and {len(bad) - 5} more (report: python -m triwheel_study report {out})")
    metric_errors = df[(df["status"] == "ok") & (df["message"].fillna("") != "")] if len(df) else df
    if len(metric_errors):
        r = metric_errors.iloc[0]
        lines.append(f"  {len(metric_errors)} runs lost a custom metric, e.g. {cut(str(r['message']))}")
    cols = [
        c
        for c in list(study.swept)
        + ["leg[2].joint[3].tau.peak", "penetration.max", "tilt.max", "tau.ref_deviation", "verdict_time"]
        + [f.metric_name for f in study.custom]
        if c in df
    ]
    ok = df[df["status"] == "ok"] if len(df) else df
    cols = [c for c in cols if len(ok) and pd.to_numeric(ok[c], errors="coerce").notna().any()]
    if len(ok) and cols:
        w = max(len(label(c, meta)) for c in cols)
        lines.append(f"  {'column [unit]':<{w}}  {'min':>12} {'median':>12} {'max':>12}")
        for c in cols:
            x = pd.to_numeric(ok[c], errors="coerce")
            lines.append(f"  {label(c, meta):<{w}}  {x.min():>12.6g} {x.median():>12.6g} {x.max():>12.6g}")
    return "\n".join(lines)
