"""Parameter-study runner (study/, issue 5) on a real Dask LocalCluster over loopback.

A shortened scenario (1.2 s: the left leg's swing with liftoff and landing) keeps the whole
module within a few seconds of simulation; k stays <= 1e6 because stiffer ground costs
tens of times more steps.
"""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from study import load_results, run_study
from study import metrics, spec as spec_mod

GROUPS = list(spec_mod.METRIC_GROUPS)


def spec(fmu_path, name="grid"):
    return {
        "name": name, "fmu": fmu_path, "design": "grid",
        "scenario": {"stop_time": 1.2, "output_interval": 1e-3},
        "parameters": {"contact.k": {"logspace": [1e4, 1e6, 3]},
                       "contact.c1": {"linspace": [300.0, 1500.0, 3]}},
        "points": [{"contact.k": -1.0}],
    }


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def grid(fmu_path, client, tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "grid"
    return run_study(spec(fmu_path), scheduler=client, out=out, progress=False), out


def same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


def test_every_point_once_with_metrics(grid):
    df, out = grid
    assert len(df) == 10 and df["key"].is_unique
    ok = df[df["status"] == "ok"]
    assert len(ok) == 9
    assert sorted(set(ok["contact.k"])) == [1e4, 1e5, 1e6]
    assert sorted(set(ok["contact.c1"])) == [300.0, 900.0, 1500.0]
    for col in metrics.names(GROUPS):
        assert col in df
    # the left leg lifts off and lands within this scenario (paper: ~0.8 s / ~1.1 s)
    assert ok["leg[2].liftoff"].between(0.7, 0.95).all()
    assert ok["leg[2].landing"].between(1.0, 1.2).all()
    assert not ok["fell"].any()
    assert (ok["wall_time"] > 0).all()
    assert load_results(out / "results.parquet")["key"].is_unique


@pytest.mark.parametrize("k, c1", [(1e4, 1500.0), (1e6, 300.0)])
def test_metrics_bit_identical_to_fresh_fmpy_run(grid, fmu_path, k, c1):
    """The cluster's reused, reset instances reproduce a fresh in-process simulate_fmu."""
    df, _ = grid
    row = df[(df["contact.k"] == k) & (df["contact.c1"] == c1)].iloc[0]
    res = simulate_fmu(fmu_path, stop_time=1.2, output_interval=1e-3,
                       start_values={"contact.k": k, "contact.c1": c1}, output=metrics.outputs(GROUPS))
    expected = metrics.compute(res, GROUPS)
    diffs = {n: (row[n], v) for n, v in expected.items() if not same(type(v)(row[n]), v)}
    assert not diffs


def test_failing_point_recorded_with_fmu_message(grid):
    df, _ = grid
    bad = df[df["contact.k"] == -1.0]
    assert len(bad) == 1
    r = bad.iloc[0]
    assert r["status"] == "failed"
    assert "contact.k" in r["message"] and "must not be negative" in r["message"]
    assert np.isnan(r["leg[2].joint[3].tau.peak"])


class Stop(Exception):
    pass


def test_resume_after_interruption(fmu_path, client, tmp_path):
    out = tmp_path / "resume"
    s = spec(fmu_path, name="resume")
    seen = []

    def stop_after_three(row):
        seen.append(row["key"])
        if len(seen) >= 3:
            raise Stop

    with pytest.raises(Stop):
        run_study(s, scheduler=client, out=out, progress=False, on_result=stop_after_three)
    partial = load_results(out)  # readable right after the interruption
    assert 3 <= len(partial) < 10 and partial["key"].is_unique
    rerun = []
    df = run_study(s, scheduler=client, out=out, progress=False, on_result=lambda r: rerun.append(r["key"]))
    assert len(df) == 10 and df["key"].is_unique
    assert not set(rerun) & set(partial["key"])  # done points were skipped
    assert len(rerun) + len(partial) == 10
    again = []
    run_study(s, scheduler=client, out=out, progress=False, on_result=lambda r: again.append(r))
    assert again == []


def test_lhs_design_is_seeded_and_stratified():
    d = {"design": "lhs", "samples": 8, "seed": 3,
         "parameters": {"contact.k": {"min": 1e4, "max": 1e6, "scale": "log"},
                        "contact.c1": {"min": 300.0, "max": 1500.0}}}
    a, b = spec_mod.from_dict(d), spec_mod.from_dict(d)
    assert a.points == b.points and len(a.points) == 8
    u = np.log10([p["contact.k"] for p in a.points])
    assert sorted(np.floor((u - 4) / 2 * 8).astype(int)) == list(range(8))


def test_resume_after_sigkill_of_the_study(fmu_path, client, tmp_path):
    """Kill -9 the whole study (driver and its LocalCluster) mid-run: the results directory
    stays readable, and a rerun completes every point exactly once."""
    import os
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    toml = tmp_path / "kill.toml"
    toml.write_text(f'name = "kill"\nfmu = "{fmu_path}"\n[scenario]\nstop_time = 1.2\n'
                    '[parameters."contact.k"]\nlogspace = [1e4, 1e6, 3]\n'
                    '[parameters."contact.c1"]\nlinspace = [300.0, 1500.0, 3]\n')
    out = tmp_path / "kill-out"
    here = Path(__file__).resolve().parent
    proc = subprocess.Popen([sys.executable, "-m", "study", "run", str(toml), "--out", str(out),
                             "--workers", "1", "--no-progress"], cwd=here, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 40
        while time.monotonic() < deadline and proc.poll() is None:
            if len(list((out / "parts").glob("part-*.parquet"))) >= 2:
                break
            time.sleep(0.02)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    partial = load_results(out)
    assert 2 <= len(partial) <= 9 and partial["key"].is_unique
    rerun = []
    df = run_study(toml, scheduler=client, out=out, progress=False, on_result=lambda r: rerun.append(r["key"]))
    assert len(df) == 9 and df["key"].is_unique and (df["status"] == "ok").all()
    assert len(rerun) + len(partial) == 9 and not set(rerun) & set(partial["key"])
