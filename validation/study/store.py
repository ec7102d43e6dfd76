"""Results on disk: a directory that is readable whatever moment the study is killed at.

Layout of OUT/::

    results.parquet      compacted rows (written at the end of a study)
    parts/part-*.parquet one file per batch of finished runs, written as they finish

A single growing Parquet file is unreadable until its footer is written, so each batch is a
complete small file, written to a temporary name and renamed (atomic on POSIX): a part is
either whole or absent. Compaction writes results.parquet the same way and only then
removes the parts it absorbed; a kill in between leaves duplicate rows, which `load`
drops by key (rows of one key are identical, the simulations being deterministic). The one
exception is a point that timed out and was run again by a later run of the study: its
newer row wins, and a row of any other status wins over a "timeout" row whatever the
order of the files (part names start with a nanosecond clock, so they also sort by age).
"""

from __future__ import annotations

import os
import time
import uuid
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

RESULTS = "results.parquet"
PARTS = "parts"


def _write_atomic(table: pa.Table, path: Path):
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex}.tmp")
    pq.write_table(table, tmp)
    with open(tmp, "rb") as f:
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _fix(df: pd.DataFrame) -> pd.DataFrame:
    # `fell` is null for failed runs; a nullable boolean keeps one Arrow type across parts.
    if "fell" in df:
        df["fell"] = df["fell"].astype("boolean")
    return df


def _table(rows: list) -> pa.Table:
    return pa.Table.from_pandas(_fix(pd.DataFrame(rows)), preserve_index=False)


class Store:
    def __init__(self, out):
        self.out = Path(out)
        (self.out / PARTS).mkdir(parents=True, exist_ok=True)
        self._n = 0

    def append(self, rows: list):
        if not rows:
            return
        self._n += 1
        name = f"part-{time.time_ns():020d}-{os.getpid()}-{uuid.uuid4().hex[:8]}-{self._n:06d}.parquet"
        _write_atomic(_table(rows), self.out / PARTS / name)

    def _files(self):
        files = sorted((self.out / PARTS).glob("part-*.parquet"))
        main = self.out / RESULTS
        return ([main] if main.exists() else []) + files

    def load(self) -> pd.DataFrame:
        return load(self.out)

    def compact(self):
        parts = sorted((self.out / PARTS).glob("part-*.parquet"))
        if not parts:
            return
        df = self.load()
        _write_atomic(pa.Table.from_pandas(df, preserve_index=False), self.out / RESULTS)
        for p in parts:
            p.unlink(missing_ok=True)


def load(out) -> pd.DataFrame:
    """All rows of a study directory (or a single Parquet file), one per key."""
    out = Path(out)
    if out.is_file():
        return pd.read_parquet(out)
    files = Store(out)._files()
    frames = [pd.read_parquet(f) for f in files]
    frames = [f for f in frames if len(f)]
    if not frames:
        return pd.DataFrame()
    df = _fix(pd.concat(frames, ignore_index=True))
    if "status" in df:
        final = (df["status"] != "timeout").astype(int)
        df = df.iloc[final.argsort(kind="stable")]  # timeout rows first, else file order
    return df.drop_duplicates("key", keep="last").sort_index().reset_index(drop=True)
