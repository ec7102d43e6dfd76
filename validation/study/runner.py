"""Drives a study: skip done points, fan the rest out to Dask, store rows as they finish.

The driver is the only writer of the results directory, so workers need no shared
filesystem for results (only the FMU path must be readable on them). Dask reschedules a
task whose worker dies, so a lost worker costs only its run in flight; a killed driver
costs the runs in flight, since every finished batch is already on disk.
"""

from __future__ import annotations

import hashlib
import os
import time
from pathlib import Path

import pandas as pd
from tqdm.auto import tqdm

from . import metrics, spec as spec_mod, store as store_mod
from .worker import run_point


def _sha(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()[:16]


def tasks(study) -> list:
    sha = _sha(study.fmu)
    groups = list(study.metrics)
    return [{"key": study.key(p), "params": p, "fixed": dict(study.fixed),
             "stop_time": study.stop_time, "output_interval": study.output_interval,
             "groups": groups, "fmu": study.fmu, "sha": sha} for p in study.points]


def _client(scheduler, n_workers):
    """-> (client, cluster or None). `scheduler` may be None, an address or a Client."""
    from distributed import Client, LocalCluster
    if scheduler is None:
        cluster = LocalCluster(n_workers=n_workers or os.cpu_count() or 1, threads_per_worker=1,
                               processes=True, host="127.0.0.1", dashboard_address=None)
        return Client(cluster), cluster
    if isinstance(scheduler, str):
        return Client(scheduler), None
    return scheduler, None  # a Client the caller owns


def default_out(study) -> Path:
    return Path("results") / "studies" / study.name


def run_study(spec_or_path, scheduler=None, out=None, n_workers=None, progress=True,
              on_result=None, summary=True) -> pd.DataFrame:
    """Runs every point not yet in `out` and returns all rows of the study's points.

    scheduler: None starts a LocalCluster on 127.0.0.1 (one single-threaded worker process
    per core, or `n_workers`); a "tcp://host:port" string connects to a running scheduler;
    a distributed.Client is used as is and left open. on_result(row) is called after each
    finished row is on disk (tests use it to interrupt a study).
    """
    study = spec_mod.load(spec_or_path)
    out = Path(out) if out is not None else default_out(study)
    st = store_mod.Store(out)
    done = st.load()
    done_keys = set(done["key"]) if len(done) else set()
    todo = [t for t in tasks(study) if t["key"] not in done_keys]
    t0 = time.perf_counter()
    n_ok = n_failed = 0
    if todo:
        client, cluster = _client(scheduler, n_workers)
        from distributed import as_completed
        bar = tqdm(total=len(todo), desc=study.name, unit="run", disable=not progress,
                   initial=0, smoothing=0.1)
        futures = []
        try:
            futures = client.map(run_point, todo, key=[f"triwheel-{t['key']}" for t in todo],
                                 pure=False)
            for batch in as_completed(futures, with_results=True).batches():
                rows = [r for _, r in batch]
                st.append(rows)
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
        finally:
            bar.close()
            for f in futures:
                f.release()
            if cluster is not None:
                client.close()
                cluster.close()
    st.compact()
    df = st.load()
    keys = {study.key(p) for p in study.points}
    if len(df):
        df = df[df["key"].isin(keys)].reset_index(drop=True)
    elapsed = time.perf_counter() - t0
    if summary:
        print(summarize(df, study, ran=len(todo), skipped=len(study.points) - len(todo),
                        elapsed=elapsed, out=out))
    return df


def summarize(df, study, ran, skipped, elapsed, out) -> str:
    n_f = int((df["status"] != "ok").sum()) if len(df) else 0
    lines = [f"study {study.name!r}: {len(study.points)} points, {ran} run now "
             f"({ran / elapsed if elapsed > 0 and ran else 0:.2f} runs/s, {elapsed:.1f} s), "
             f"{skipped} already done; {len(df) - n_f} ok, {n_f} failed -> {out}"]
    if n_f:
        for _, r in df[df["status"] != "ok"].head(5).iterrows():
            params = ", ".join(f"{k}={r[k]}" for k in study.points[0] if k in r) if study.points else ""
            lines.append(f"  failed {r['key']} ({params}): {r['message'][:200]}")
    ok = df[df["status"] == "ok"] if len(df) else df
    for col in ("leg[2].joint[3].tau.peak", "penetration.max", "tilt.max"):
        if len(ok) and col in ok:
            lines.append(f"  {col}: {ok[col].min():.6g} .. {ok[col].max():.6g}")
    if len(ok) and "fell" in ok:
        lines.append(f"  fell: {int(ok['fell'].sum())} of {len(ok)}")
    return "\n".join(lines)
