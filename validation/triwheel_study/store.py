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

Types. Every column has one Arrow type in every file: parameter columns the FMU
variable's type (float64, int64, bool; spec.py refuses other values up front), text
columns (key, status, verdict, message) strings, metrics float64 (NaN for runs without
them); a column of another kind (the boolean `fell` of results written before issue 14)
keeps its kind. So parts of one study always merge; if a merge fails anyway (a full
disk), the parts stay as they are, `load` reads them, and the next run merges again.

Metadata. Every file's schema carries `triwheel.study` (JSON: the spec as given, the
scenario, the FMU's path, GUID and sha256, units and descriptions of the columns, tool
versions) and each field its `unit`; `load` returns it as `df.attrs["study"]`.
"""

from __future__ import annotations

import json
import os
import time
import uuid
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

RESULTS = "results.parquet"
PARTS = "parts"
META_KEY = b"triwheel.study"
TEXT = ("key", "status", "verdict", "message")
_ARROW = {"float": pa.float64(), "int": pa.int64(), "bool": pa.bool_(), "str": pa.string()}


class MergeError(RuntimeError):
    pass


def _write_atomic(table: pa.Table, path: Path):
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex}.tmp")
    try:
        pq.write_table(table, tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def _arrow_type(col, vals, dtypes):
    if col in TEXT:
        return pa.string()
    if col in dtypes:
        return _ARROW[dtypes[col]]
    # metrics are numbers (None/NaN for runs without them); a column of another kind, e.g.
    # the boolean `fell` of results written before issue 14, keeps its own kind
    present = [v for v in vals if v is not None and not (isinstance(v, float) and v != v)]
    if present and all(isinstance(v, (bool, np.bool_)) for v in present):
        return pa.bool_()
    if present and any(isinstance(v, str) for v in present):
        return pa.string()
    return pa.float64()


def _table(df: pd.DataFrame, meta: dict | None) -> pa.Table:
    dtypes = (meta or {}).get("dtypes", {})
    units = (meta or {}).get("units", {})
    arrays, fields = [], []
    for col in df.columns:
        vals = df[col].tolist()
        t = _arrow_type(col, vals, dtypes)
        if t == pa.float64():
            vals = [float("nan") if v is None else v for v in vals]
        elif t == pa.string():
            vals = [None if v is None or (isinstance(v, float) and v != v) else str(v) for v in vals]
        elif t == pa.bool_():
            vals = [None if v is None or (isinstance(v, float) and v != v) else bool(v) for v in vals]
        arrays.append(pa.array(vals, type=t, from_pandas=True))
        fields.append(pa.field(col, t, metadata={"unit": units[col]} if units.get(col) else None))
    schema = pa.schema(fields, metadata={META_KEY: json.dumps(meta, allow_nan=True)} if meta else None)
    return pa.Table.from_arrays(arrays, schema=schema)


class Store:
    def __init__(self, out, meta=None):
        self.out = Path(out)
        self.meta = meta
        (self.out / PARTS).mkdir(parents=True, exist_ok=True)
        self._n = 0

    def append(self, rows: list):
        if not rows:
            return
        self._n += 1
        name = f"part-{time.time_ns():020d}-{os.getpid()}-{uuid.uuid4().hex[:8]}-{self._n:06d}.parquet"
        _write_atomic(_table(pd.DataFrame(rows), self.meta), self.out / PARTS / name)

    def load(self) -> pd.DataFrame:
        return load(self.out)

    def compact(self):
        """Parts -> results.parquet; on failure the parts are kept (MergeError)."""
        parts = sorted((self.out / PARTS).glob("part-*.parquet"))
        if not parts:
            return
        try:
            df = self.load()
            meta = self.meta or df.attrs.get("study")
            _write_atomic(_table(df, meta), self.out / RESULTS)
        except Exception as e:
            raise MergeError(
                f"merging {len(parts)} part files into {self.out / RESULTS} failed "
                f"({type(e).__name__}: {e}); the parts are kept and readable, a rerun of "
                f"the study merges again"
            ) from e
        for p in parts:
            p.unlink(missing_ok=True)


def columns(study, meta) -> list:
    """The columns a study's results have, in the order of a row (worker.run_one)."""
    from . import metrics

    params = list(study.swept) + sorted({n for p in study.points for n in p} - set(study.swept))
    return (
        ["key"]
        + params
        + ["status", "message", "t_end", "wall_time", "cpu_time"]
        + study.metric_names()
        + list(metrics.VERDICT_COLUMNS)
    )


def to_csv(df, units=False) -> str:
    """The results as CSV text: a header of the column names (as in the Parquet files), with
    `units` a second row of their units (the FMU's names, e.g. N.m), numbers in the shortest
    form that reads back to the same float, NaN as an empty field."""
    meta = df.attrs.get("study") or {}
    head = pd.DataFrame([{c: (meta.get("units") or {}).get(c, "") for c in df.columns}]) if units else None
    body = df.to_csv(index=False, float_format=None, lineterminator="\n")
    if head is None:
        return body
    first, rest = body.split("\n", 1)
    return first + "\n" + head.to_csv(index=False, header=False, lineterminator="\n") + rest


def metadata(path) -> dict | None:
    """The `triwheel.study` metadata of a results file or directory (newest file's)."""
    path = Path(path)
    files = [path] if path.is_file() else _files_of(path)
    for f in reversed(files):
        md = pq.read_schema(f).metadata or {}
        if META_KEY in md:
            return json.loads(md[META_KEY])
    return None


def _files_of(out):
    files = sorted((out / PARTS).glob("part-*.parquet")) if (out / PARTS).is_dir() else []
    main = out / RESULTS
    return ([main] if main.exists() else []) + files


def load(out) -> pd.DataFrame:
    """All rows of a study directory (or a single Parquet file), one per key;
    df.attrs["study"] is the stored metadata (see the module docstring)."""
    out = Path(out)
    if out.is_file():
        df = pd.read_parquet(out)
        df.attrs["study"] = metadata(out)
        return df
    files = _files_of(out)
    frames = [pd.read_parquet(f) for f in files]
    frames = [f for f in frames if len(f)]
    if not frames:
        return pd.DataFrame()
    df = pd.concat(frames, ignore_index=True)
    if "status" in df:
        final = (df["status"] != "timeout").astype(int)
        df = df.iloc[final.argsort(kind="stable")]  # timeout rows first, else file order
    df = df.drop_duplicates("key", keep="last").sort_index().reset_index(drop=True)
    df.attrs["study"] = metadata(out)
    return df
