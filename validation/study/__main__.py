"""`python -m study` (cwd validation/): run a study or plot its results; see __init__.py."""

import argparse
import sys
from pathlib import Path

from . import plot, spec as spec_mod, store
from .runner import default_out, run_study


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m study", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run (or resume) a study described by a TOML file")
    r.add_argument("spec")
    r.add_argument("--out", help="results directory (default results/studies/NAME)")
    r.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    r.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    r.add_argument("--chunk", type=int, help="points per Dask task (default: adaptive, ~--task-seconds each)")
    r.add_argument("--task-seconds", type=float, default=1.0, help="target work per task when adaptive (s)")
    r.add_argument("--retries", type=int, default=2, help="extra attempts for a point whose worker died")
    r.add_argument("--timeout", type=float, help="wall-time limit per run, s (default: scenario.timeout, 60)")
    r.add_argument("--no-progress", action="store_true")
    p = sub.add_parser("plot", help="PNG plots of a results directory")
    p.add_argument("results")
    p.add_argument("--heatmap", nargs=3, metavar=("METRIC", "X", "Y"))
    p.add_argument("--line", nargs=2, metavar=("METRIC", "X"))
    p.add_argument("--by", help="line plot: one line per value of this parameter")
    p.add_argument("--png", help="output file (default next to the results)")
    a = ap.parse_args(argv)
    if a.cmd == "run":
        study = spec_mod.load(a.spec)
        run_study(study, scheduler=a.scheduler, out=a.out or default_out(study),
                  n_workers=a.workers, progress=not a.no_progress, chunk=a.chunk,
                  task_seconds=a.task_seconds, retries=a.retries, timeout=a.timeout)
        return 0
    df = store.load(a.results)
    base = Path(a.results)
    base = base if base.is_dir() else base.parent
    if a.heatmap:
        m, x, y = a.heatmap
        png = a.png or base / f"heatmap_{m}_{x}_{y}.png"
        plot.heatmap(df, m, x, y, png)
        print(png)
    if a.line:
        m, x = a.line
        png = a.png or base / f"line_{m}_{x}.png"
        plot.line(df, m, x, png, by=a.by)
        print(png)
    if not (a.heatmap or a.line):
        ap.error("plot: give --heatmap and/or --line")
    return 0


if __name__ == "__main__":
    sys.exit(main())
