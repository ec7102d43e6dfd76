"""Throughput of the study runner on the default cycle (4.6 s at 1 ms), 1 and 2 workers.

Not a test: prints runs/s, the per-run overhead of the Dask path against a single
in-process simulate_fmu (fresh, i.e. extract + instantiate + run, and with the cached
instance the workers use), and the projected time of a 1,000-point study.
Run from validation/:  ../.venv/bin/python bench_study.py [N_POINTS]
"""

import statistics
import sys
import tempfile
import time

from fmpy import simulate_fmu

from study import metrics, run_study, spec as spec_mod
from study.runner import _sha
from study.worker import simulate

GROUPS = list(spec_mod.METRIC_GROUPS)


def bench_spec(n):
    # default k (1e5) with damping varied: the FMU's typical cost per default cycle
    return {"name": "bench", "design": "lhs", "samples": n, "seed": 7,
            "scenario": {"output_interval": 1e-3},
            "parameters": {"contact.c1": {"min": 400.0, "max": 1200.0},
                           "contact.c2": {"min": 400.0, "max": 1200.0}}}


def main(n=40):
    study = spec_mod.from_dict(bench_spec(n))
    out = metrics.outputs(GROUPS)
    sv = dict(study.points[0])
    fresh = []
    for _ in range(3):
        t = time.perf_counter()
        res = simulate_fmu(study.fmu, stop_time=4.6, output_interval=1e-3, start_values=sv, output=out)
        metrics.compute(res, GROUPS)
        fresh.append(time.perf_counter() - t)
    sha = _sha(study.fmu)
    cached = []
    for _ in range(4):
        t = time.perf_counter()
        res = simulate(study.fmu, sha, sv, 4.6, 1e-3, out)
        metrics.compute(res, GROUPS)
        cached.append(time.perf_counter() - t)
    f, c = statistics.median(fresh), statistics.median(cached[1:])
    print(f"in-process, one run of the default cycle: fresh simulate_fmu {f * 1e3:.0f} ms, "
          f"cached instance + reset {c * 1e3:.0f} ms")
    from distributed import Client, LocalCluster
    for workers in (1, 2):
        t = time.perf_counter()
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
        start = time.perf_counter() - t
        try:
            with tempfile.TemporaryDirectory() as d:
                t = time.perf_counter()
                df = run_study(study, scheduler=client, out=d, progress=False, summary=False)
                total = time.perf_counter() - t
        finally:
            client.close()
            cluster.close()
        ok = int((df["status"] == "ok").sum())
        rate = len(df) / total
        per_run = total * workers / len(df)
        print(f"{workers} worker(s): {len(df)} runs ({ok} ok) in {total:.1f} s = {rate:.2f} runs/s "
              f"(cluster start {start:.1f} s, once per study); per run per worker {per_run * 1e3:.0f} ms, "
              f"worker-side simulation {df['wall_time'].mean() * 1e3:.0f} ms; overhead vs fresh "
              f"in-process {(per_run - f) * 1e3:+.0f} ms, vs cached {(per_run - c) * 1e3:+.0f} ms; "
              f"1000 points -> {start + 1000 / rate:.0f} s")

if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 40)
