"""Parameter-study runner (study/, issue 5) on a real Dask LocalCluster over loopback.

A shortened scenario (1.2 s: the left leg's swing with liftoff and landing) keeps the whole
module within a few seconds of simulation; k stays <= 1e6 because stiffer ground costs
tens of times more steps.
"""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from study import load_results, metric, metrics, run_study, spec as spec_mod

GROUPS = list(spec_mod.DEFAULT_GROUPS)


def reference_profile(fmu_path):
    """The FMU's shipped reference profile, read straight from the zip (not by study code)."""
    import csv
    import io
    import zipfile
    with zipfile.ZipFile(fmu_path) as z:
        name = [n for n in z.namelist() if n.startswith("extra/org.fmi-standard.fmi-ls-ref/") and n.endswith(".csv")][0]
        rows = list(csv.reader(io.StringIO(z.read(name).decode())))
    data = np.array(rows[1:], dtype=float)
    return {h: data[:, k] for k, h in enumerate(rows[0])}


def compute(res, fmu_path, groups=GROUPS):
    return metrics.compute(res, groups, None, (), (), reference_profile(fmu_path))


def spec(fmu_path, name="grid"):
    return {
        "name": name, "fmu": fmu_path, "design": "grid", "on_invalid": "record",
        "scenario": {"stop_time": 1.2, "output_interval": 1e-3},
        "parameters": {"contact.k": {"logspace": [1e4, 1e6, 3]},
                       "contact.c1": {"linspace": [300.0, 1500.0, 3]}},
        # Within the modelDescription's ranges, refused by the FMU's own rule between
        # parameters (a wheel larger than the lower link), so it runs and fails.
        "points": [{"wheel.radius": 0.2}],
    }


@pytest.fixture(scope="module")
def fmu_path(fmu_copy):
    """A private copy of the already built FMU (conftest's fmu_copy), overriding conftest's
    fmu_path, which rebuilds it: these tests compare runs of one copy with each other."""
    return fmu_copy


@pytest.fixture(scope="module")
def client():
    import dask
    from distributed import Client, LocalCluster
    # as run_study's own LocalCluster: a worker death surfaces at once, the driver retries
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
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


def test_every_point_once_with_metrics(grid, fmu_path):
    df, out = grid
    assert len(df) == 10 and df["key"].is_unique
    s = spec_mod.from_dict(spec(fmu_path))
    assert list(df["key"]) == [s.key(p) for p in s.points]  # in the design's order
    ok = df[df["status"] == "ok"]
    assert len(ok) == 9
    assert sorted(set(ok["contact.k"])) == [1e4, 1e5, 1e6]
    assert sorted(set(ok["contact.c1"])) == [300.0, 900.0, 1500.0]
    for col in metrics.names(GROUPS) + list(metrics.VERDICT_COLUMNS):
        assert col in df
    # the left leg lifts off and lands within this scenario (paper: ~0.8 s / ~1.1 s)
    assert ok["leg[2].liftoff"].between(0.7, 0.95).all()
    assert ok["leg[2].landing"].between(1.0, 1.2).all()
    assert (ok["verdict"] == "ok").all() and ok["verdict_time"].isna().all()
    assert (ok["wall_time"] > 0).all()
    assert load_results(out / "results.parquet")["key"].is_unique


@pytest.mark.parametrize("k, c1", [(1e4, 1500.0), (1e6, 300.0)])
def test_metrics_bit_identical_to_fresh_fmpy_run(grid, fmu_path, k, c1):
    """The cluster's reused, reset instances reproduce a fresh in-process simulate_fmu."""
    df, _ = grid
    row = df[(df["contact.k"] == k) & (df["contact.c1"] == c1)].iloc[0]
    res = simulate_fmu(fmu_path, stop_time=1.2, output_interval=1e-3,
                       start_values={"contact.k": k, "contact.c1": c1}, output=metrics.outputs(GROUPS))
    expected = compute(res, fmu_path)
    diffs = {n: (row[n], v) for n, v in expected.items() if not same(type(v)(row[n]), v)}
    assert not diffs


def test_failing_point_recorded_with_fmu_message(grid):
    df, _ = grid
    bad = df[df["wheel.radius"] == 0.2]
    assert len(bad) == 1
    r = bad.iloc[0]
    assert r["status"] == "failed"
    assert "wheel.radius" in r["message"] and "must be below the lower link's length" in r["message"]
    assert np.isnan(r["leg[2].joint[3].tau.peak"]) and r["verdict"] == "failed"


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


def test_lhs_design_is_seeded_and_stratified(fmu_path):
    d = {"design": "lhs", "samples": 8, "seed": 3, "fmu": fmu_path,
         "parameters": {"contact.k": {"min": 1e4, "max": 1e6, "scale": "log"},
                        "contact.c1": {"min": 300.0, "max": 1500.0}}}
    a, b = spec_mod.from_dict(d), spec_mod.from_dict(d)
    assert a.points == b.points and len(a.points) == 8
    u = np.log10([p["contact.k"] for p in a.points])
    assert sorted(np.floor((u - 4) / 2 * 8).astype(int)) == list(range(8))


def wait_for_parts(proc, out, n, seconds):
    """Until the study process `proc` has written n part files to `out` (or ended)."""
    import time
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and proc.poll() is None:
        if len(list((out / "parts").glob("part-*.parquet"))) >= n:
            return
        time.sleep(0.02)


def test_resume_after_sigkill_of_the_study(fmu_path, client, tmp_path):
    """Kill -9 the whole study (driver and its LocalCluster) mid-run: the results directory
    stays readable, and a rerun completes every point exactly once."""
    import os
    import signal
    import subprocess
    import sys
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
        wait_for_parts(proc, out, 2, 40)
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


@pytest.fixture(scope="module")
def lean_slot(fmu_path):
    """The worker's cached slot, in this process (no Dask), for the lean loop's own tests."""
    from study import worker
    from study.ship import sha_file
    sha = sha_file(fmu_path)
    worker.register_fmu(sha, fmu_path)
    return sha


@pytest.mark.parametrize("start_values, stop", [
    ({"contact.k": 1e4, "contact.c1": 1500.0, "contact.no_adhesion": False}, 1.2),
    ({"contact.k": 1e6, "contact.c2": 300.0}, 0.5005),  # stop off the 1 ms grid: last step shorter
])
def test_lean_loop_bit_identical_to_simulate_fmu(lean_slot, fmu_path, start_values, stop):
    """Every recorded row (times included) equals fmpy's simulate_fmu on a fresh instance,
    on a reused, reset instance, after another run on that instance."""
    from study import worker
    names = metrics.outputs(GROUPS)
    worker.simulate(lean_slot, {"contact.k": 3e5}, 0.2, 1e-3, names)  # dirty the instance first
    res = worker.simulate(lean_slot, start_values, stop, 1e-3, names)
    got = {n: np.array(res[n]) for n in ["time"] + names}
    ref = simulate_fmu(fmu_path, stop_time=stop, output_interval=1e-3, start_values=start_values,
                       output=names)
    assert len(got["time"]) == len(ref) and got["time"][-1] == ref["time"][-1]
    bad = [n for n in ["time"] + names if not np.array_equal(got[n], ref[n])]
    assert not bad


def test_lean_loop_raises_like_simulate_fmu(lean_slot, fmu_path):
    from study import worker
    names = metrics.outputs(GROUPS)
    with pytest.raises(Exception) as ref:
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=1e-3, start_values={"contact.k": -1.0},
                     output=names)
    with pytest.raises(Exception) as got:
        worker.simulate(lean_slot, {"contact.k": -1.0}, 0.1, 1e-3, names)
    assert type(got.value) is type(ref.value) and str(got.value) == str(ref.value)
    worker.slot(lean_slot).discard()
    with pytest.raises(Exception, match="could not be set: no.such.variable"):
        worker.simulate(lean_slot, {"no.such.variable": 1.0}, 0.1, 1e-3, names)
    worker.slot(lean_slot).discard()


def small(fmu_path, name, points, stop=0.5):
    return {"name": name, "fmu": fmu_path, "scenario": {"stop_time": stop, "output_interval": 1e-3},
            "points": points}


def fresh_metrics(fmu_path, params, stop):
    res = simulate_fmu(fmu_path, stop_time=stop, output_interval=1e-3, start_values=params,
                       output=metrics.outputs(GROUPS))
    return compute(res, fmu_path)


def assert_same_metrics(row, expected):
    diffs = {n: (row[n], v) for n, v in expected.items() if not same(type(v)(row[n]), v)}
    assert not diffs


def test_timeout_recorded_then_rerun(fmu_path, client, tmp_path):
    """A run over its wall-time limit is recorded as "timeout" with where it stopped; the
    instance is re-created (the next run is bit-identical to a fresh simulate_fmu), and a
    rerun of the study with a sane limit runs the timed-out points again."""
    pts = [{"contact.k": 1e5, "contact.c1": 700.0}, {"contact.k": 2e5, "contact.c1": 900.0}]
    s = small(fmu_path, "timeout", pts, stop=1.2)
    out = tmp_path / "timeout"
    df = run_study(s, scheduler=client, out=out, progress=False, summary=False, timeout=0.01, chunk=2)
    assert (df["status"] == "timeout").all() and (df["verdict"] == "timeout").all()
    assert df["message"].str.match(r"timeout after 0\.01 s at t = [0-9.e-]+ s$").all()
    assert (df["t_end"] < 1.2).all() and df["leg[2].joint[3].tau.peak"].isna().all()
    df = run_study(s, scheduler=client, out=out, progress=False, summary=False, chunk=2)
    assert len(df) == 2 and (df["status"] == "ok").all()
    row = df[df["contact.k"] == 2e5].iloc[0]
    assert_same_metrics(row, fresh_metrics(fmu_path, pts[1], 1.2))


def test_worker_death_retried_then_recorded(fmu_path, client, tmp_path):
    """One chunk holds a point that kills its worker once and one that always does: the
    chunk is split, the innocent points and the once-killer finish (bit-identical), the
    always-killer is recorded as failed after 1 + retries attempts; the study goes on."""
    flag = tmp_path / "died-once"
    pts = [{"contact.k": 2e5, "__test__.exit_once": str(flag)},
           {"contact.k": 3e5, "__test__.exit_worker": True},
           {"contact.k": 4e5}, {"contact.k": 5e5}]
    df = run_study(small(fmu_path, "deaths", pts), scheduler=client, out=tmp_path / "deaths",
                   progress=False, summary=False, chunk=4, retries=1)
    assert len(df) == 4 and df["key"].is_unique and flag.exists()
    killer = df[df["contact.k"] == 3e5].iloc[0]
    assert killer["status"] == "failed" and killer["verdict"] == "failed"
    assert killer["message"].startswith("worker died while running this point, 2 times: KilledWorker")
    ok = df[df["contact.k"] != 3e5]
    assert (ok["status"] == "ok").all()
    assert_same_metrics(ok[ok["contact.k"] == 2e5].iloc[0], fresh_metrics(fmu_path, {"contact.k": 2e5}, 0.5))


@pytest.fixture
def remote_cluster(tmp_path):
    """A scheduler and a worker as separate processes, the worker started in another
    directory: it cannot import `study` nor find the FMU by itself. The venv has the package
    installed (editable), so the only PYTHONPATH entry is a sitecustomize that takes the
    editable install's finder out again, as on a machine without the package."""
    import os
    import subprocess
    import sys
    import time
    dask_bin = os.path.join(os.path.dirname(sys.executable), "dask")
    hide = tmp_path / "hide-study"
    hide.mkdir()
    (hide / "sitecustomize.py").write_text(
        "import sys\nsys.meta_path[:] = [f for f in sys.meta_path\n"
        "                 if 'triwheel_study' not in getattr(f, '__module__', '')]\n")
    env = {**{k: v for k, v in os.environ.items() if k != "PYTHONPATH"}, "PYTHONPATH": str(hide)}
    wd = tmp_path / "worker-cwd"
    wd.mkdir()
    sched_file = tmp_path / "scheduler.json"
    procs = [subprocess.Popen([dask_bin, "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(sched_file)],
                              cwd=wd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 30
        while not sched_file.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        procs.append(subprocess.Popen([dask_bin, "worker", "--scheduler-file", str(sched_file),
                                       "--nthreads", "1", "--nworkers", "1", "--no-dashboard",
                                       "--local-directory", str(tmp_path / "worker-local")],
                                      cwd=wd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        import json

        from distributed import Client
        address = json.loads(sched_file.read_text())["address"]
        with Client(address) as c:
            c.wait_for_workers(1, timeout=30)
        yield address
        with Client(address) as c:
            c.shutdown()  # scheduler and worker close at once (SIGTERM waits for timeouts)
    finally:
        for p in procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_remote_worker_gets_package_and_fmu_shipped(fmu_path, remote_cluster, tmp_path):
    import importlib.util
    import os

    from distributed import Client
    with Client(remote_cluster) as c:
        assert all(v is None for v in c.run(lambda: importlib.util.find_spec("study")).values())
    pts = [{"contact.k": 1e4, "contact.c1": 1500.0}, {"contact.k": 1e6, "contact.c1": 300.0}]
    df = run_study(small(fmu_path, "remote", pts), scheduler=remote_cluster, out=tmp_path / "remote",
                   progress=False, summary=False)
    assert len(df) == 2 and (df["status"] == "ok").all()
    for p in pts:
        row = df[df["contact.k"] == p["contact.k"]].iloc[0]
        assert_same_metrics(row, fresh_metrics(fmu_path, p, 0.5))
    with Client(remote_cluster) as c:
        files = list(c.run(lambda dask_worker: sorted(os.listdir(dask_worker.local_directory))).values())[0]
    from study.ship import sha_file
    assert f"{sha_file(fmu_path)}.fmu" in files and any(f.startswith("triwheel_study_") for f in files)


class _FakeSlave:
    """A scripted stand-in for fmpy's FMU2Slave, to drive fmpy's own co-simulation loop and
    the lean loop through fmi2Discard (retried, then terminating), which the real FMU does
    not produce on demand. Outputs are a function of the model time and the call count."""

    def __init__(self, script):
        import ctypes
        self.script = dict(script)  # doStep call number -> status (default fmi2OK)
        self.component = None
        self.t = 0.0
        self.calls = 0
        self.last_ok = 0.0
        self.terminated = False

        def do_step(comp, t, h, flag):
            self.calls += 1
            st = self.script.get(self.calls, 0)
            if st == 0:
                self.t = self.last_ok = t + h
            elif st == 2 and self.calls in self.terminating:
                self.terminated = True
            return st

        def get_real(comp, vr, n, value):
            for i in range(n):
                value[i] = self.t * (vr[i] + 1) + 1e-3 * self.calls
            return 0

        self.terminating = set()
        cd = ctypes.c_double
        self._do = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, cd, cd, ctypes.c_int)(do_step)
        self._get = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint),
                                     ctypes.c_size_t, ctypes.POINTER(cd))(get_real)
        self.dll = type("Dll", (), {"fmi2DoStep": self._do, "fmi2GetReal": self._get})()

    # what fmpy's simulateCS calls (its wrappers raise on status > fmi2Warning)
    def setupExperiment(self, tolerance=None, startTime=0.0, stopTime=None):
        self.t = startTime

    def enterInitializationMode(self):
        pass

    def exitInitializationMode(self):
        pass

    def doStep(self, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint=1):
        from fmpy.fmi1 import FMICallException
        st = self._do(None, currentCommunicationPoint, communicationStepSize, 1)
        if st > 1:
            raise FMICallException(function="fmi2DoStep", status=st)

    def getReal(self, vr):
        import ctypes
        out = (ctypes.c_double * len(vr))()
        self._get(None, (ctypes.c_uint * len(vr))(*vr), len(vr), out)
        return list(out)

    def getBooleanStatus(self, kind):
        return self.terminated

    def getRealStatus(self, kind):
        return self.last_ok

    def terminate(self):
        pass


def test_lean_loop_follows_fmpy_through_discards(fmu_path):
    """fmi2Discard without fmi2Terminated: fmpy records the unchanged time and retries the
    step; with it: one last row at fmi2LastSuccessfulTime. Same rows from both loops."""
    from fmpy import read_model_description
    from fmpy.simulation import simulateCS

    from study.lean import Runner
    md = read_model_description(fmu_path)
    names = ["body.z", "leg[2].joint[3].tau"]

    def scripted():
        f = _FakeSlave({5: 2, 6: 2, 40: 2})
        f.terminating = {40}
        return f

    ref = simulateCS(md, scripted(), 0.0, 0.1, None, {}, False, None, names, 1e-3, None, None,
                     False, False, False, True, True, True, True)
    r = Runner(md)
    r.bind(scripted())
    got = r.run({}, 0.1, 1e-3, names)
    # initial row, 4 good steps, 2 discarded retries (time repeated), 33 good steps, last good time
    assert len(ref) == len(got["time"]) == 41 and got["time"][-1] == got["time"][-2]
    for n in ["time"] + names:
        assert np.array_equal(ref[n], got[n]), n


# ---- issue 14: verdicts, custom metrics, reference deviation, sensitivity, report, Ctrl-C ----

def start_values(fmu_path):
    from fmpy import read_model_description
    md = read_model_description(fmu_path)
    return {v.name: float(v.start) for v in md.modelVariables
            if v.causality == "parameter" and v.type == "Real"}


def weight(fmu_path):
    """m g from the FMU's own parameter start values (platform and the nine links)."""
    sv = start_values(fmu_path)
    return sum(v for n, v in sv.items() if n.endswith(".mass")) * sv["gravity"]


def test_sinking_run_is_sank_at_the_right_time(fmu_path, client, tmp_path):
    """The FMU starts from its ground law's static equilibrium, each foot m g / (3 k) deep
    (closed form). k = 1 N/m: 16.7 m deep at once, sank at t = 0 (it was "ok" and "fell at
    0" before); the gait then replans from feet 16.7 m under the ground it plans footholds
    on, finds them out of reach and the run fails, keeping the verdict "sank" at 0 and the
    time it got to. k with m g / (3 k) = 8 mm: not sank at the start; when a leg lifts off,
    two feet carry the weight and sink past 1 cm; verdict_time is the first such sample of an
    independent fmpy run."""
    mg = weight(fmu_path)
    k_soft = mg / (3 * 0.008)
    pts = [{"contact.k": 1.0}, {"contact.k": k_soft}]
    df = run_study(small(fmu_path, "sink", pts, stop=1.2), scheduler=client, out=tmp_path / "sink",
                   progress=False, summary=False)
    at_once = df[df["contact.k"] == 1.0].iloc[0]
    assert at_once["status"] == "failed" and "reach" in at_once["message"], at_once["message"]
    assert at_once["verdict"] == "sank" and at_once["verdict_time"] == 0.0 and 0 < at_once["t_end"] < 1.2
    later = df[df["contact.k"] == k_soft].iloc[0]
    pens = [f"leg[{i}].contact.penetration" for i in (1, 2, 3)]
    res = simulate_fmu(fmu_path, stop_time=1.2, output_interval=1e-3, start_values={"contact.k": k_soft},
                       output=pens)
    deepest = np.max([res[p] for p in pens], axis=0)
    assert abs(deepest[0] - 0.008) < 1e-9  # the closed form of the start
    t_sank = res["time"][np.argmax(deepest > 0.01)]
    assert later["verdict"] == "sank" and 0 < later["verdict_time"] == t_sank == later["sank_time"]


TILT_DEG = 0.02


def test_fell_verdict_uses_the_spec_threshold(fmu_path, client, tmp_path):
    """tilt_deg = 0.02 in [verdict]: the default gait tilts more than that (0.055 deg in its
    first swing), so the run "fell", at the first sample of an independent fmpy run with
    hypot(roll, pitch) > 0.02 deg."""
    s = small(fmu_path, "fell", [{"contact.k": 1e5}], stop=1.2)
    s["verdict"] = {"tilt_deg": TILT_DEG, "penetration": 1.0}
    row = run_study(s, scheduler=client, out=tmp_path / "fell", progress=False, summary=False).iloc[0]
    res = simulate_fmu(fmu_path, stop_time=1.2, output_interval=1e-3, start_values={"contact.k": 1e5},
                       output=["body.roll", "body.pitch"])
    tilt = np.hypot(res["body.roll"], res["body.pitch"])
    assert (tilt > math.radians(TILT_DEG)).any()
    assert row["verdict"] == "fell" and row["verdict_time"] == res["time"][np.argmax(tilt > math.radians(TILT_DEG))]
    assert math.isnan(row["sank_time"])


def test_reference_deviation_against_the_shipped_profile(grid, fmu_path):
    """tau.ref_deviation = max |tau - tau_ref| over the nine joints and the run's samples,
    recomputed here from an fmpy run and the CSV read from the FMU zip."""
    df, _ = grid
    ref = reference_profile(fmu_path)
    taus = [f"leg[{i}].joint[{j}].tau" for i in (1, 2, 3) for j in (1, 2, 3)]
    for k, c1 in [(1e5, 900.0), (1e4, 300.0)]:
        row = df[(df["contact.k"] == k) & (df["contact.c1"] == c1)].iloc[0]
        res = simulate_fmu(fmu_path, stop_time=1.2, output_interval=1e-3,
                           start_values={"contact.k": k, "contact.c1": c1}, output=taus)
        n = len(res)
        assert np.allclose(ref["time"][:n], res["time"], atol=1e-12)
        dev = np.max([np.abs(res[t] - ref[t][:n]) for t in taus], axis=0)
        assert row["tau.ref_deviation"] == dev.max() and row["tau.ref_deviation_time"] == res["time"][np.argmax(dev)]


@metric("body.x.final_api", unit="m", outputs=["body.x"])
def final_x(res):
    return res["body.x"][-1]


@metric("k_pen", unit="N")
def k_times_penetration(res):
    """The start value given to the FMU times the deepest contact: uses res.params."""
    return res.params["contact.k"] * max(res[f"leg[{i}].contact.penetration"].max() for i in (1, 2, 3))


def test_custom_metrics_and_recorded_outputs(fmu_path, client, tmp_path):
    """A metric from the API (defined in this test module, shipped by value), one from a
    file named in the TOML, one that raises (the run is failed, naming it), and `record`."""
    (tmp_path / "my_metrics.py").write_text(
        "from study import metric\n\n"
        "@metric('body.z.min_file', unit='m', outputs=['body.z'])\n"
        "def lowest(res):\n    return res['body.z'].min()\n\n"
        "def broken(res):\n    return 1 / 0\n")
    toml = tmp_path / "custom.toml"
    toml.write_text(f'name = "custom"\nfmu = "{fmu_path}"\nrecord = ["body.x"]\n'
                    'custom_metrics = ["my_metrics.py:lowest"]\n'
                    '[scenario]\nstop_time = 0.3\n[parameters."contact.k"]\nvalues = [1e5, 3e5]\n')
    df = run_study(toml, scheduler=client, out=tmp_path / "custom", progress=False, summary=False,
                   custom_metrics=[final_x, k_times_penetration])
    assert (df["status"] == "ok").all()
    for _, row in df.iterrows():
        res = simulate_fmu(fmu_path, stop_time=0.3, output_interval=1e-3, start_values={"contact.k": row["contact.k"]},
                           output=["body.x", "body.z"])
        assert row["body.x.final_api"] == res["body.x"][-1] == row["body.x.final"]
        assert row["body.x.min"] == res["body.x"].min() and row["body.x.max"] == res["body.x"].max()
        assert row["body.z.min_file"] == res["body.z"].min()
        assert row["k_pen"] == row["contact.k"] * row["penetration.max"]
    meta = load_results(tmp_path / "custom").attrs["study"]
    units = meta["units"]
    assert units["body.x.final_api"] == "m" and units["k_pen"] == "N" and units["body.x.final"] == "m"
    # the spec, scenario, FMU identity and tool versions travel with the results
    import hashlib
    from importlib.metadata import version

    from fmpy import read_model_description
    with open(fmu_path, "rb") as f:
        assert meta["fmu"]["sha256"] == hashlib.sha256(f.read()).hexdigest()
    assert meta["fmu"]["guid"] == read_model_description(fmu_path).guid
    assert meta["spec"]["record"] == ["body.x"] and meta["spec"]["custom_metrics"] == ["my_metrics.py:lowest"]
    assert meta["scenario"] == {"stop_time": 0.3, "output_interval": 1e-3, "fixed": {}}
    assert meta["tools"]["fmpy"] == version("fmpy") and meta["tools"]["SALib"] == version("SALib")
    toml.write_text(toml.read_text().replace('"my_metrics.py:lowest"', '"my_metrics.py:broken"'))
    bad = run_study(toml, scheduler=client, out=tmp_path / "broken", progress=False, summary=False)
    assert (bad["status"] == "failed").all() and (bad["verdict"] == "failed").all()
    assert bad["message"].str.startswith("custom metric 'broken': ZeroDivisionError").all()


@metric("z0", unit="m", outputs=["body.z"])
def z0(res):
    return res["body.z"][0]


@pytest.fixture(scope="module")
def sensitivity_runs(fmu_path, client, tmp_path_factory):
    """Sobol' and Morris studies of (gait.body_height, contact.c1, contact.c2) on the
    platform's start height, which is body_height - m g / (3 k) (the static equilibrium):
    it depends on body_height alone, with slope 1, and not at all on the dampings."""
    out = tmp_path_factory.mktemp("sens")
    bounds = {"gait.body_height": {"min": 0.09, "max": 0.11}, "contact.c1": {"min": 400.0, "max": 1200.0},
              "contact.c2": {"min": 400.0, "max": 1200.0, "scale": "log"}}
    runs = {}
    for design, extra in (("sobol", {"samples": 64}), ("morris", {"samples": 8, "levels": 4})):
        d = {"name": design, "fmu": fmu_path, "design": design, "seed": 3, "metrics": ["torque"],
             "scenario": {"stop_time": 0.002}, "parameters": bounds, **extra}
        df = run_study(d, scheduler=client, out=out / design, progress=False, summary=False, custom_metrics=[z0])
        runs[design] = (spec_mod.from_dict(d, custom_metrics=[z0]), df, out / design)
    return runs


def test_sobol_and_morris_known_answer_on_the_fmu(sensitivity_runs, fmu_path):
    from study import analyze
    s, df, _ = sensitivity_runs["sobol"]
    assert len(s.samples) == 64 * 5 and len(df) == len(s.points) and (df["status"] == "ok").all()
    mg_3k = weight(fmu_path) / (3 * start_values(fmu_path)["contact.k"])
    assert np.allclose(df["z0"], df["gait.body_height"] - mg_3k, rtol=0, atol=1e-12)
    t = analyze(s, df, "z0").set_index("parameter")
    assert 0.95 < t.loc["gait.body_height", "ST"] < 1.05 and 0.95 < t.loc["gait.body_height", "S1"] < 1.05
    assert np.all(np.abs(t.loc[["contact.c1", "contact.c2"], ["S1", "ST"]].to_numpy()) < 1e-9)
    s, df, _ = sensitivity_runs["morris"]
    t = analyze(s, df, "z0").set_index("parameter")
    # SALib's elementary effects are per unit of the parameter's range: z0 = h - m g / (3 k)
    # moves by exactly (0.11 - 0.09) m over body_height's range, by 0 over the dampings'
    assert abs(t.loc["gait.body_height", "mu_star"] - 0.02) < 1e-9 and t.loc["gait.body_height", "sigma"] < 1e-9
    assert np.all(t.loc[["contact.c1", "contact.c2"], "mu_star"].to_numpy() < 1e-9)


def test_report_renders_with_units(sensitivity_runs, tmp_path):
    from study import plot, sensitivity as sens, write_report
    s, _, out = sensitivity_runs["sobol"]
    df = load_results(out)
    page = write_report(df, tmp_path / "report", metrics=["z0", "leg[2].joint[3].tau.peak"])
    text = page.read_text()
    for must in ("gait.body_height", "[m]", "z0 [m]", "leg[2].joint[3].tau.peak [N.m]", "Sensitivity",
                 "Worst runs", "Best runs", "ok", df.attrs["study"]["fmu"]["sha256"]):
        assert must in text, must
    pngs = sorted(p.name for p in (tmp_path / "report").glob("*.png"))
    assert pngs == ["multiples_leg_2_.joint_3_.tau.peak.png", "multiples_z0.png",
                    "sensitivity_leg_2_.joint_3_.tau.peak.png", "sensitivity_z0.png"]
    labels = plot.small_multiples(df, "z0", ["gait.body_height", "contact.c1"], tmp_path / "m.png")
    from fmpy import read_model_description
    desc = {v.name: v.description for v in read_model_description(df.attrs["study"]["fmu"]["path"]).modelVariables}
    assert labels == ["z0 [m]", desc["gait.body_height"], "gait.body_height [m]", "z0 [m]",
                      desc["contact.c1"], "contact.c1 [N.s/m]", "z0 [m]"]
    labels = plot.indices(sens.analyze(s, df, "z0"), "z0", df.attrs["study"], tmp_path / "i.png")
    assert labels == ["Sobol' sensitivity of z0 [m]", "Sobol' index [-] (share of the variance)"]
    labels = plot.heatmap(sensitivity_runs["sobol"][1], "z0", "gait.body_height", "contact.c1", tmp_path / "h.png")
    assert labels[1:] == ["gait.body_height [m]", "contact.c1 [N.s/m]", "z0 [m]"]


def test_ctrl_c_to_the_process_group_then_resume(fmu_path, client, tmp_path):
    """SIGINT to the whole process group (as Ctrl-C in a terminal): exit 130 with one line
    "interrupted: N of M done; rerun to resume", no traceback; N rows are on disk; a rerun
    runs exactly the others."""
    import os
    import signal
    import subprocess
    import sys
    toml = tmp_path / "int.toml"
    toml.write_text(f'name = "int"\nfmu = "{fmu_path}"\n[scenario]\nstop_time = 1.2\n'
                    '[parameters."contact.k"]\nlogspace = [1e4, 1e6, 3]\n'
                    '[parameters."contact.c1"]\nlinspace = [300.0, 1500.0, 3]\n')
    out = tmp_path / "int-out"
    # A terminal's Ctrl-C presupposes SIGINT's default disposition; a suite started in the
    # background (nohup, `&` in a script) hands its children SIGINT ignored, which exec keeps.
    proc = subprocess.Popen([sys.executable, "-m", "study", "run", str(toml), "--out", str(out),
                             "--workers", "1", "--no-progress", "--chunk", "1"], cwd=tmp_path,
                            start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        wait_for_parts(proc, out, 2, 60)
        os.killpg(proc.pid, signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    partial = load_results(out)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and "CancelledError" not in stderr, stderr
    assert stderr.strip().splitlines()[-1] == f"interrupted: {len(partial)} of 9 done; rerun to resume ({out})"
    assert 2 <= len(partial) < 9
    rerun = []
    df = run_study(toml, scheduler=client, out=out, progress=False, summary=False,
                   on_result=lambda r: rerun.append(r["key"]))
    assert len(df) == 9 and (df["status"] == "ok").all()
    assert len(rerun) + len(partial) == 9 and not set(rerun) & set(partial["key"])
