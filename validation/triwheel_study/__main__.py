"""`python -m triwheel_study` (or `triwheel-study`): run a study, check it, plot, analyse, report.

Exit status: 0 done, 2 a bad spec, option or results path (one line per problem, no
traceback), 130 interrupted (Ctrl-C; the finished points are kept, a rerun resumes),
141 the reader of standard output went away (`| head`), 1 anything else.
"""

import argparse
import sys
from pathlib import Path

from . import spec as spec_mod


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own exit status is 2 as well; one line, no usage dump
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        sys.exit(2)


def _parser():
    ap = _Parser(
        prog="python -m triwheel_study", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = ap.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    r = sub.add_parser("run", help="run (or resume) a study described by a TOML file")
    r.add_argument("spec")
    r.add_argument("--out", help="results directory (default results/studies/NAME)")
    r.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    r.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    r.add_argument("--chunk", type=int, help="points per Dask task (default: adaptive, ~--task-seconds each)")
    r.add_argument("--task-seconds", type=float, default=1.0, help="target work per task when adaptive (s)")
    r.add_argument("--retries", type=int, default=2, help="extra attempts for a point whose worker died")
    r.add_argument("--timeout", type=float, help="wall-time limit per run, s (default: scenario.timeout, 60)")
    r.add_argument(
        "--dry-run",
        action="store_true",
        help="check the spec and every point with the FMU, print the design and the number of runs",
    )
    r.add_argument("--no-check", action="store_true", help="skip the FMU's check of every point")
    r.add_argument("--no-progress", action="store_true")
    p = sub.add_parser("plot", help="PNG plots of a results directory")
    p.add_argument("results")
    p.add_argument("--heatmap", nargs=3, metavar=("METRIC", "X", "Y"))
    p.add_argument("--line", nargs=2, metavar=("METRIC", "X"))
    p.add_argument("--by", help="line plot: one line per value of this parameter")
    p.add_argument("--png", help="output file (default next to the results)")
    s = sub.add_parser("sensitivity", help="Sobol' or Morris indices of a metric (sobol/morris studies)")
    s.add_argument("results")
    s.add_argument("--metric", required=True)
    s.add_argument("--png", help="bar plot of the indices (default next to the results)")
    rep = sub.add_parser(
        "report", help="one HTML page: design, verdicts, metrics vs parameters, sensitivity, worst and best runs"
    )
    rep.add_argument("results")
    rep.add_argument(
        "--metric", action="append", help="metric(s) to show (default: a few torque, penetration and tilt columns)"
    )
    rep.add_argument("--out", help="report directory (default RESULTS/report)")
    c = sub.add_parser("columns", help="the metric and other column names of a spec or results, with units")
    c.add_argument("source", help="a study TOML file or a results directory")
    e = sub.add_parser("export", help="the results as CSV, one row per run")
    e.add_argument("results")
    e.add_argument("--csv", help="output file, - for standard output (default RESULTS/results.csv)")
    e.add_argument("--units", action="store_true", help="a second header row with each column's unit")
    z = sub.add_parser(
        "sizing", help="per joint: peak and RMS torque, peak speed, power; the study's worst points (CSV, Parquet, PNG)"
    )
    z.add_argument("results")
    z.add_argument("--out", help="sizing directory (default RESULTS/sizing)")
    return ap


def _results(path):
    from . import store

    p = Path(path)
    if not p.exists():
        raise spec_mod.SpecError([f"{p}: no such results directory or file"])
    try:
        df = store.load(p)
    except Exception as e:  # not Parquet, or not ours
        raise spec_mod.SpecError([f"{p}: not a study's results ({type(e).__name__}: {e})"]) from None
    if not len(df):
        raise spec_mod.SpecError([f"{p}: no results in it"])
    return df, (p if p.is_dir() else p.parent)


def _columns(df, *names):
    bad = [n for n in names if n is not None and n not in df]
    if bad:
        import difflib

        msgs = []
        for n in bad:
            close = difflib.get_close_matches(n, list(df.columns), n=1, cutoff=0.6)
            msgs.append(f"no column {n!r} in the results" + (f" (did you mean {close[0]!r}?)" if close else ""))
        raise spec_mod.SpecError(msgs)


def _run(a):
    from .runner import StudyInterrupted, check_options, check_out, default_out, run_study

    check_options(workers=a.workers, chunk=a.chunk, retries=a.retries, task_seconds=a.task_seconds, timeout=a.timeout)
    study = spec_mod.load(a.spec)
    out = Path(a.out) if a.out else default_out(study)
    check_out(out)
    if a.dry_run:
        return _dry_run(study, out, check=not a.no_check)
    try:
        run_study(
            study,
            scheduler=a.scheduler,
            out=out,
            workers=a.workers,
            progress=not a.no_progress,
            chunk=a.chunk,
            task_seconds=a.task_seconds,
            retries=a.retries,
            timeout=a.timeout,
            check=not a.no_check,
        )
    except StudyInterrupted as e:
        print(str(e), file=sys.stderr)
        return 130
    return 0


def _dry_run(study, out, check):
    from . import store
    from .meta import label, study_metadata

    if check and study.on_invalid == "error":
        problems = spec_mod.preflight(study)
        if problems:
            raise spec_mod.SpecError(problems)
    meta = study_metadata(study)
    names = list(study.swept) + sorted({n for p in study.points for n in p} - set(study.swept))
    print("#\t" + "\t".join(label(n, meta) for n in names))
    for k, p in enumerate(study.points):
        print(f"{k + 1}\t" + "\t".join(f"{p[n]!r}" if n in p else "-" for n in names))
    done = store.load(out) if out.exists() else None
    keys = {study.key(p) for p in study.points}
    n_done = len(keys & set(done.loc[done["status"] != "timeout", "key"])) if done is not None and len(done) else 0
    extra = f" (design {study.design}: {len(study.samples)} samples)" if len(study.samples) != len(study.points) else ""
    print(f"{len(study.points)} points{extra}; {len(study.points) - n_done} runs to do, {n_done} already in {out}")
    return 0


def _plot(a):
    from . import plot
    from .meta import slug

    df, base = _results(a.results)
    if not (a.heatmap or a.line):
        raise spec_mod.SpecError(["plot: give --heatmap and/or --line"])
    if a.heatmap:
        m, x, y = a.heatmap
        _columns(df, m, x, y)
        png = a.png or base / f"heatmap_{slug(m)}_{slug(x)}_{slug(y)}.png"
        plot.heatmap(df, m, x, y, png)
        print(png)
    if a.line:
        m, x = a.line
        _columns(df, m, x, a.by)
        png = a.png or base / f"line_{slug(m)}_{slug(x)}.png"
        plot.line(df, m, x, png, by=a.by)
        print(png)
    return 0


def _sensitivity(a):
    from . import plot, sensitivity
    from .meta import label, slug

    df, base = _results(a.results)
    _columns(df, a.metric)
    study = spec_mod.from_metadata(df.attrs.get("study"))
    try:
        table = sensitivity.analyze(study, df, a.metric)
    except ValueError as e:
        raise spec_mod.SpecError([str(e)]) from None
    print(
        f"{study.design} indices of {label(a.metric, df.attrs.get('study'))} "
        f"({len(study.samples)} samples, {len(df)} runs):"
    )
    print(sensitivity.format_table(table))
    for w in sensitivity.too_wide(study, table):
        print(f"warning: {w}", file=sys.stderr)
    png = a.png or base / f"sensitivity_{slug(a.metric)}.png"
    plot.indices(table, a.metric, df.attrs.get("study"), png)
    print(png)
    return 0


def _report(a):
    from . import report

    df, base = _results(a.results)
    if a.metric:
        _columns(df, *a.metric)
    path = report.write(df, Path(a.out) if a.out else base / "report", metrics=a.metric)
    print(path)
    return 0


def _columns_cmd(a):
    from . import metrics, store
    from .meta import people_unit, study_metadata

    src = Path(a.source)
    if src.is_dir() or src.suffix == ".parquet":
        df, _ = _results(src)
        meta = df.attrs.get("study") or {}
        names = list(df.columns)
    else:
        study = spec_mod.load(src)
        meta = study_metadata(study)
        names = store.columns(study, meta)
    units, desc = meta.get("units") or {}, meta.get("descriptions") or {}
    print("column\tunit\tdescription")
    for n in names:
        print(f"{n}\t{people_unit(units.get(n, '')) or '-'}\t{desc.get(n) or metrics.describe(n)}")
    return 0


def _export(a):
    from . import store

    df, base = _results(a.results)
    dest = a.csv or str(base / "results.csv")
    try:
        text = store.to_csv(df, units=a.units)
        if dest == "-":
            sys.stdout.write(text)
        else:
            Path(dest).write_text(text)
            print(dest)
    except BrokenPipeError:
        raise
    except OSError as e:
        raise spec_mod.SpecError([f"--csv {dest}: {e.strerror or e}"]) from None
    return 0


def _sizing(a):
    from . import sizing

    df, base = _results(a.results)
    out = Path(a.out) if a.out else base / "sizing"
    from .runner import check_out

    check_out(out)
    for path in sizing.write_study(df, out):
        print(path)
    return 0


def main(argv=None):
    a = _parser().parse_args(argv)
    commands = {
        "run": _run,
        "plot": _plot,
        "sensitivity": _sensitivity,
        "report": _report,
        "columns": _columns_cmd,
        "export": _export,
        "sizing": _sizing,
    }
    try:
        return commands[a.cmd](a)
    except spec_mod.SpecError as e:
        for line in e.problems:
            print(f"error: {line}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader went away (`columns DIR | head -3`): stop quietly, with the status a shell
        # shows for a tool SIGPIPE ended, as the Rust CLI does; stdout goes to /dev/null so
        # the interpreter's own flush at exit does not raise again
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    sys.exit(main())
