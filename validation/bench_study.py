"""Throughput of the study runner on the default cycle (4.6 s at 1 ms), 1 and 2 workers,
and of a Sobol' study (--sobol N: N base samples of contact.k, c1, c2 -> 5 N runs).

Not a test (no timing assertions anywhere): prints
- the in-process cost of one run with the lean loop the workers use (cached instance, reset),
- the same run through fmpy's simulate_fmu (fresh: extract + instantiate + run; and on a
  cached instance), i.e. what the lean loop saves,
- runs/s of whole studies on a LocalCluster of 1 and 2 workers, the per-run overhead of that
  Dask path over the in-process lean run, and the projected time of a 1,000-point study.

The FMU is copied first, so a rebuild of target/fmu while this runs cannot mix two models.
Run:  .venv/bin/python validation/bench_study.py [N_POINTS] [--chunk N] [--workers 1 2] [--sobol 1024]
          [--set NAME=VALUE ...]   (start values of every point of the N-point study)
The time of a study includes the FMU's pre-flight check of every point (printed apart).
"""

import argparse
import shutil
import statistics
import tempfile
import time
from pathlib import Path

from fmpy import simulate_fmu

from triwheel_study import metrics, run_study, spec as spec_mod, worker
from triwheel_study.runner import local_cluster
from triwheel_study.ship import sha_file

GROUPS = list(spec_mod.DEFAULT_GROUPS)


def bench_spec(n, fmu, fixed=None):
    # default k (1e5) with damping varied: the FMU's typical cost per default cycle
    return {
        "name": "bench",
        "design": "lhs",
        "samples": n,
        "seed": 7,
        "fmu": fmu,
        "scenario": {"output_interval": 1e-3, **({"fixed": fixed} if fixed else {})},
        "parameters": {"contact.c1": {"min": 400.0, "max": 1200.0}, "contact.c2": {"min": 400.0, "max": 1200.0}},
    }


def sobol_spec(n, fmu):
    return {
        "name": "bench-sobol",
        "design": "sobol",
        "samples": n,
        "seed": 7,
        "fmu": fmu,
        "scenario": {"output_interval": 1e-3},
        "parameters": {
            "contact.k": {"min": 3e4, "max": 3e5, "scale": "log"},
            "contact.c1": {"min": 400.0, "max": 1200.0},
            "contact.c2": {"min": 400.0, "max": 1200.0},
        },
    }


def timed(f, n):
    out = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return statistics.median(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("n", nargs="?", type=int, default=60)
    ap.add_argument("--chunk", type=int, help="fixed chunk size (default adaptive)")
    ap.add_argument(
        "--workers", type=int, nargs="*", default=[1, 2], help="worker counts of the N-point study (none: skip it)"
    )
    ap.add_argument("--sobol", type=int, help="also a Sobol' study of N base samples on 2 workers")
    ap.add_argument("--skip-inprocess", action="store_true")
    ap.add_argument(
        "--dask-defaults",
        action="store_true",
        help="the studies' cluster with Dask's default timers, not runner.QUIET_CLUSTER",
    )
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a start value for every point of the N-point study, e.g. solver.atol_velocity=1e-6",
    )
    a = ap.parse_args()
    import os

    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"load average before (1, 5, 15 min): {load} on {os.cpu_count()} cores")
    tmp = Path(tempfile.mkdtemp(prefix="triwheel-bench-"))
    try:
        fmu = tmp / "TriWheel.fmu"
        shutil.copyfile(spec_mod.DEFAULT_FMU, fmu)
        fixed = {k: float(v) for k, v in (x.split("=", 1) for x in a.set)}
        study = spec_mod.from_dict(bench_spec(a.n, str(fmu), fixed))
        out = metrics.outputs(GROUPS)
        pts = [{**study.fixed, **p} for p in study.points[:5]]
        sha = sha_file(fmu)
        worker.register_fmu(sha, fmu)

        it = iter(range(10**9))

        ref = worker.slot(sha).reference()

        def lean():
            sv = pts[next(it) % len(pts)]
            metrics.compute(worker.simulate(sha, sv, None, 1e-3, out), GROUPS, None, (), (), ref)

        s = worker.slot(sha)

        def cached():
            inst = s.instance()
            s.dirty = True
            res = simulate_fmu(
                s.dir,
                stop_time=4.6,
                output_interval=1e-3,
                start_values=pts[0],
                output=out,
                model_description=s.md,
                fmu_instance=inst,
            )
            metrics.compute(res, GROUPS, None, (), (), ref)

        def fresh():
            res = simulate_fmu(str(fmu), stop_time=4.6, output_interval=1e-3, start_values=pts[0], output=out)
            metrics.compute(res, GROUPS, None, (), (), ref)

        t = time.perf_counter()
        n_bad = len(spec_mod.preflight(study))
        pre = time.perf_counter() - t
        print(
            f"pre-flight (the FMU's check of every point, in the driver): {len(study.points)} points in "
            f"{pre:.2f} s = {pre / len(study.points) * 1e3:.2f} ms/point ({n_bad} rejected)"
        )
        if a.skip_inprocess:
            return studies(a, study, fmu)
        lean()  # extract + instantiate once, as a worker does
        # Interleaved rounds, so that a change in machine load hits both loops alike; the
        # minimum is the least disturbed run, CPU time is the thread's own (the FMU is
        # single-threaded), less sensitive to other processes than wall time.
        walls, cpus = {"lean": [], "cached": []}, {"lean": [], "cached": []}
        for _ in range(6):
            for name, f in (("lean", lean), ("cached", cached)):
                w, c = time.perf_counter(), time.thread_time()
                f()
                walls[name].append(time.perf_counter() - w)
                cpus[name].append(time.thread_time() - c)
        fresh_s = timed(fresh, 3)

        def ms(xs):
            return f"{statistics.median(xs) * 1e3:.0f} (min {min(xs) * 1e3:.0f})"

        print("in-process, one default cycle (4.6 s at 1 ms) incl. metrics, median (min) of 6 interleaved:")
        print(f"  lean loop     {ms(walls['lean'])} ms/run wall, {ms(cpus['lean'])} ms/run CPU")
        print(
            f"  simulate_fmu  {ms(walls['cached'])} ms/run wall, {ms(cpus['cached'])} ms/run CPU "
            f"(cached instance); fresh (extract + instantiate) {fresh_s * 1e3:.0f} ms/run wall"
        )
        saved = statistics.median(cpus["cached"]) - statistics.median(cpus["lean"])
        print(f"  lean loop saves {saved * 1e3:.0f} ms CPU per run over simulate_fmu on a cached instance")

        studies(a, study, fmu)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def studies(a, study, fmu):
    import os

    import dask
    from distributed import Client, LocalCluster

    runs = [(w, study) for w in a.workers]
    if a.sobol:
        runs.append((2, spec_mod.from_dict(sobol_spec(a.sobol, str(fmu)))))
    for workers, study in runs:
        t = time.perf_counter()
        if a.dask_defaults:  # for a side-by-side figure of what QUIET_CLUSTER saves
            with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
                cluster = LocalCluster(
                    n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
                )
        else:
            cluster = local_cluster(workers)  # run_study's own cluster, as a user gets it
        client = Client(cluster)
        start = time.perf_counter() - t
        try:
            with tempfile.TemporaryDirectory() as d:
                t = time.perf_counter()
                df = run_study(study, scheduler=client, out=d, progress=False, summary=False, chunk=a.chunk)
                total = time.perf_counter() - t
        finally:
            client.close()
            cluster.close()
        ok = int((df["status"] == "ok").sum())
        rate = len(df) / total
        per_run = total * workers / len(df)
        print(
            f"{study.name}, {workers} worker(s): {len(df)} runs ({ok} ok) in {total:.1f} s = {rate:.2f} runs/s "
            f"(cluster start {start:.1f} s, once per study); per run per worker {per_run * 1e3:.0f} ms, "
            f"worker-side run {df['wall_time'].mean() * 1e3:.0f} ms wall, {df['cpu_time'].mean() * 1e3:.0f} ms CPU; "
            f"Dask + driver beyond the worker-side run {(per_run - df['wall_time'].mean()) * 1e3:+.0f} ms/run; "
            f"1000 points -> {start + 1000 / rate:.0f} s"
        )
    print("load average after: " + " ".join(f"{x:.2f}" for x in os.getloadavg()))


if __name__ == "__main__":
    main()
