"""Parameter-study runner (study/, issue 5) on a real Dask LocalCluster over loopback.

A shortened scenario (1.2 s: the left leg's swing with liftoff and landing) keeps the whole
module within a few seconds of simulation; k stays <= 1e6 because stiffer ground costs
tens of times more steps.
"""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from study_testing import reference_profile, small, spec, study_run_cmd, wait_for_parts
from triwheel_study import load_results, metrics, run_study, spec as spec_mod

GROUPS = list(spec_mod.DEFAULT_GROUPS)


def compute(res, study_fmu, groups=GROUPS):
    return metrics.compute(res, groups, None, (), (), reference_profile(study_fmu))


def same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


def test_every_point_once_with_metrics(grid, study_fmu):
    df, out = grid
    assert len(df) == 10 and df["key"].is_unique
    s = spec_mod.from_dict(spec(study_fmu))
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
def test_metrics_bit_identical_to_fresh_fmpy_run(grid, study_fmu, k, c1):
    """The cluster's reused, reset instances reproduce a fresh in-process simulate_fmu."""
    df, _ = grid
    row = df[(df["contact.k"] == k) & (df["contact.c1"] == c1)].iloc[0]
    res = simulate_fmu(
        study_fmu,
        stop_time=1.2,
        output_interval=1e-3,
        start_values={"contact.k": k, "contact.c1": c1},
        output=metrics.outputs(GROUPS),
    )
    expected = compute(res, study_fmu)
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


def test_resume_after_interruption(study_fmu, client, tmp_path):
    out = tmp_path / "resume"
    s = spec(study_fmu, name="resume")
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


def test_lhs_design_is_seeded_and_stratified(study_fmu):
    d = {
        "design": "lhs",
        "samples": 8,
        "seed": 3,
        "fmu": study_fmu,
        "parameters": {
            "contact.k": {"min": 1e4, "max": 1e6, "scale": "log"},
            "contact.c1": {"min": 300.0, "max": 1500.0},
        },
    }
    a, b = spec_mod.from_dict(d), spec_mod.from_dict(d)
    assert a.points == b.points and len(a.points) == 8
    u = np.log10([p["contact.k"] for p in a.points])
    assert sorted(np.floor((u - 4) / 2 * 8).astype(int)) == list(range(8))


def test_resume_after_sigkill_of_the_study(study_fmu, client, tmp_path):
    """Kill -9 the whole study (driver and its LocalCluster) mid-run: the results directory
    stays readable, and a rerun completes every point exactly once."""
    import os
    import signal
    import subprocess
    from pathlib import Path

    toml = tmp_path / "kill.toml"
    toml.write_text(
        f'name = "kill"\nfmu = "{study_fmu}"\n[scenario]\nstop_time = 1.2\n'
        '[parameters."contact.k"]\nlogspace = [1e4, 1e6, 3]\n'
        '[parameters."contact.c1"]\nlinspace = [300.0, 1500.0, 3]\n'
    )
    out = tmp_path / "kill-out"
    here = Path(__file__).resolve().parent
    proc = subprocess.Popen(
        study_run_cmd(toml, out),
        cwd=here,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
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
def lean_slot(study_fmu):
    """The worker's cached slot, in this process (no Dask), for the lean loop's own tests."""
    from triwheel_study import worker
    from triwheel_study.ship import sha_file

    sha = sha_file(study_fmu)
    worker.register_fmu(sha, study_fmu)
    return sha


@pytest.mark.parametrize(
    "start_values, stop",
    [
        # Soft, adhesive ground damped past critical (261 N.s/m). With c1 = 600 N.s/m and more
        # the adhesive ground holds the feet back until the left leg runs out of reach at about
        # 1.3 s (before issue 33's soft-ground plan too, there at 1.26 s; with 1500, at 2.14 s).
        ({"contact.k": 1e4, "contact.c1": 300.0, "contact.no_adhesion": False}, 1.2),
        ({"contact.k": 1e6, "contact.c2": 300.0}, 0.5005),  # stop off the 1 ms grid: last step shorter
    ],
)
def test_lean_loop_bit_identical_to_simulate_fmu(lean_slot, study_fmu, start_values, stop):
    """Every recorded row (times included) equals fmpy's simulate_fmu on a fresh instance,
    on a reused, reset instance, after another run on that instance."""
    from triwheel_study import worker

    names = metrics.outputs(GROUPS)
    worker.simulate(lean_slot, {"contact.k": 3e5}, 0.2, 1e-3, names)  # dirty the instance first
    res = worker.simulate(lean_slot, start_values, stop, 1e-3, names)
    got = {n: np.array(res[n]) for n in ["time"] + names}
    ref = simulate_fmu(study_fmu, stop_time=stop, output_interval=1e-3, start_values=start_values, output=names)
    assert len(got["time"]) == len(ref) and got["time"][-1] == ref["time"][-1]
    bad = [n for n in ["time"] + names if not np.array_equal(got[n], ref[n])]
    assert not bad


def test_lean_loop_raises_like_simulate_fmu(lean_slot, study_fmu):
    from triwheel_study import worker

    names = metrics.outputs(GROUPS)
    with pytest.raises(Exception) as ref:
        simulate_fmu(study_fmu, stop_time=0.1, output_interval=1e-3, start_values={"contact.k": -1.0}, output=names)
    with pytest.raises(Exception) as got:
        worker.simulate(lean_slot, {"contact.k": -1.0}, 0.1, 1e-3, names)
    assert type(got.value) is type(ref.value) and str(got.value) == str(ref.value)
    worker.slot(lean_slot).discard()
    with pytest.raises(Exception, match="could not be set: no.such.variable"):
        worker.simulate(lean_slot, {"no.such.variable": 1.0}, 0.1, 1e-3, names)
    worker.slot(lean_slot).discard()


def fresh_metrics(study_fmu, params, stop):
    res = simulate_fmu(
        study_fmu, stop_time=stop, output_interval=1e-3, start_values=params, output=metrics.outputs(GROUPS)
    )
    return compute(res, study_fmu)


def assert_same_metrics(row, expected):
    diffs = {n: (row[n], v) for n, v in expected.items() if not same(type(v)(row[n]), v)}
    assert not diffs


def test_timeout_recorded_then_rerun(study_fmu, client, tmp_path):
    """A run over its wall-time limit is recorded as "timeout" with where it stopped; the
    instance is re-created (the next run is bit-identical to a fresh simulate_fmu), and a
    rerun of the study with a sane limit runs the timed-out points again."""
    pts = [{"contact.k": 1e5, "contact.c1": 700.0}, {"contact.k": 2e5, "contact.c1": 900.0}]
    s = small(study_fmu, "timeout", pts, stop=1.2)
    out = tmp_path / "timeout"
    df = run_study(s, scheduler=client, out=out, progress=False, summary=False, timeout=0.01, chunk=2)
    assert (df["status"] == "timeout").all() and (df["verdict"] == "timeout").all()
    assert df["message"].str.match(r"timeout after 0\.01 s at t = [0-9.e-]+ s$").all()
    assert (df["t_end"] < 1.2).all() and df["leg[2].joint[3].tau.peak"].isna().all()
    df = run_study(s, scheduler=client, out=out, progress=False, summary=False, chunk=2)
    assert len(df) == 2 and (df["status"] == "ok").all()
    row = df[df["contact.k"] == 2e5].iloc[0]
    assert_same_metrics(row, fresh_metrics(study_fmu, pts[1], 1.2))


def test_own_cluster_workers_run_with_the_quiet_timers(client):
    """run_study's own cluster (the fixture's) hands runner.QUIET_CLUSTER to the worker
    processes, which read Dask's configuration at their start: the statistical profiler (a
    sampling thread on every worker) is off and the ticks and monitors are slow."""
    import dask

    from triwheel_study.runner import QUIET_CLUSTER

    for key, want in QUIET_CLUSTER.items():
        got = client.run(dask.config.get, key)
        assert len(got) == 2 and set(got.values()) == {want}, (key, got)
    assert set(client.run(dask.config.get, "distributed.scheduler.allowed-failures").values()) == {0}


def test_worker_death_retried_then_recorded(study_fmu, client, tmp_path):
    """One chunk holds a point that kills its worker once and one that always does: the
    chunk is split, the innocent points and the once-killer finish (bit-identical), the
    always-killer is recorded as failed after 1 + retries attempts; the study goes on."""
    flag = tmp_path / "died-once"
    pts = [
        {"contact.k": 2e5, "__test__.exit_once": str(flag)},
        {"contact.k": 3e5, "__test__.exit_worker": True},
        {"contact.k": 4e5},
        {"contact.k": 5e5},
    ]
    df = run_study(
        small(study_fmu, "deaths", pts),
        scheduler=client,
        out=tmp_path / "deaths",
        progress=False,
        summary=False,
        chunk=4,
        retries=1,
    )
    assert len(df) == 4 and df["key"].is_unique and flag.exists()
    killer = df[df["contact.k"] == 3e5].iloc[0]
    assert killer["status"] == "failed" and killer["verdict"] == "failed"
    assert killer["message"].startswith("worker died while running this point, 2 times: KilledWorker")
    ok = df[df["contact.k"] != 3e5]
    assert (ok["status"] == "ok").all()
    assert_same_metrics(ok[ok["contact.k"] == 2e5].iloc[0], fresh_metrics(study_fmu, {"contact.k": 2e5}, 0.5))


@pytest.fixture
def remote_cluster(tmp_path):
    """A scheduler and a worker as separate processes, the worker started in another
    directory: it cannot import `triwheel_study` nor find the FMU by itself. The venv has the package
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
        "                 if 'triwheel_study' not in getattr(f, '__module__', '')]\n"
    )
    env = {**{k: v for k, v in os.environ.items() if k != "PYTHONPATH"}, "PYTHONPATH": str(hide)}
    wd = tmp_path / "worker-cwd"
    wd.mkdir()
    sched_file = tmp_path / "scheduler.json"
    procs = [
        subprocess.Popen(
            [
                dask_bin,
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(sched_file),
            ],
            cwd=wd,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    try:
        deadline = time.monotonic() + 30
        while not sched_file.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        procs.append(
            subprocess.Popen(
                [
                    dask_bin,
                    "worker",
                    "--scheduler-file",
                    str(sched_file),
                    "--nthreads",
                    "1",
                    "--nworkers",
                    "1",
                    "--no-dashboard",
                    "--local-directory",
                    str(tmp_path / "worker-local"),
                ],
                cwd=wd,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )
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


def test_remote_worker_gets_package_and_fmu_shipped(study_fmu, remote_cluster, tmp_path):
    import importlib.util
    import os

    from distributed import Client

    with Client(remote_cluster) as c:
        assert all(v is None for v in c.run(lambda: importlib.util.find_spec("triwheel_study")).values())
    pts = [{"contact.k": 1e4, "contact.c1": 1500.0}, {"contact.k": 1e6, "contact.c1": 300.0}]
    df = run_study(
        small(study_fmu, "remote", pts),
        scheduler=remote_cluster,
        out=tmp_path / "remote",
        progress=False,
        summary=False,
    )
    assert len(df) == 2 and (df["status"] == "ok").all()
    for p in pts:
        row = df[df["contact.k"] == p["contact.k"]].iloc[0]
        assert_same_metrics(row, fresh_metrics(study_fmu, p, 0.5))
    with Client(remote_cluster) as c:
        files = list(c.run(lambda dask_worker: sorted(os.listdir(dask_worker.local_directory))).values())[0]
    from triwheel_study.ship import sha_file

    assert f"{sha_file(study_fmu)}.fmu" in files and any(f.startswith("triwheel_study_") for f in files)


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
            if self.calls in self.get_fails:
                return 3  # fmi2Error
            for i in range(n):
                value[i] = self.t * (vr[i] + 1) + 1e-3 * self.calls
            return 0

        self.terminating = set()
        self.get_fails = set()  # doStep call numbers after which fmi2GetReal fails
        cd = ctypes.c_double
        self._do = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, cd, cd, ctypes.c_int)(do_step)
        self._get = ctypes.CFUNCTYPE(
            ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t, ctypes.POINTER(cd)
        )(get_real)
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


@pytest.mark.parametrize("native", [True, False], ids=["native", "python"])
def test_lean_loop_follows_fmpy_through_discards(study_fmu, native):
    """fmi2Discard without fmi2Terminated: fmpy records the unchanged time and retries the
    step; with it: one last row at fmi2LastSuccessfulTime. Same rows from both loops, with the
    fast path in the native helper (it hands the first discarded step to Python) or in Python."""
    from fmpy import read_model_description
    from fmpy.simulation import simulateCS

    from triwheel_study.lean import Runner

    md = read_model_description(study_fmu)
    names = ["body.z", "leg[2].joint[3].tau"]

    def scripted():
        f = _FakeSlave({5: 2, 6: 2, 40: 2})
        f.terminating = {40}
        return f

    ref = simulateCS(
        md,
        scripted(),
        0.0,
        0.1,
        None,
        {},
        False,
        None,
        names,
        1e-3,
        None,
        None,
        False,
        False,
        False,
        True,
        True,
        True,
        True,
    )
    r = Runner(md, native=native)
    assert r.native is native
    r.bind(scripted())
    got = r.run({}, 0.1, 1e-3, names)
    # initial row, 4 good steps, 2 discarded retries (time repeated), 33 good steps, last good time
    assert len(ref) == len(got["time"]) == 41 and got["time"][-1] == got["time"][-2]
    for n in ["time"] + names:
        assert np.array_equal(ref[n], got[n]), n


def test_native_and_python_lean_loops_give_the_same_bits(lean_slot, study_fmu):
    """The helper library (validation/lean-loop, built with the workspace by the test command)
    is found, and its fast path records the very rows of the Python loop on the real FMU."""
    from triwheel_study import worker
    from triwheel_study.lean import Runner

    s = worker.slot(lean_slot)
    assert Runner(s.md).native, "libtriwheel_lean_loop not built (cargo build --release --workspace)"
    names = metrics.outputs(GROUPS)
    sv = {"contact.k": 3e5, "contact.c1": 700.0}
    runs = {}
    keep = s.runner._native
    try:
        for native in (True, False):
            s.runner._native = keep if native else None
            runs[native] = worker.simulate(lean_slot, sv, 0.7005, 1e-3, names).array.copy()
    finally:
        s.runner._native = keep
    assert runs[True].shape == runs[False].shape == (702, len(names) + 1)
    assert np.array_equal(runs[True], runs[False])


@pytest.mark.parametrize("native", [True, False], ids=["native", "python"])
def test_lean_loop_failed_get_real_raises(study_fmu, native):
    from fmpy import read_model_description
    from fmpy.fmi1 import FMICallException

    from triwheel_study.lean import Runner

    md = read_model_description(study_fmu)
    f = _FakeSlave({})
    f.get_fails = {7}
    r = Runner(md, native=native)
    r.bind(f)
    with pytest.raises(FMICallException, match="fmi2GetReal"):
        r.run({}, 0.1, 1e-3, ["body.z"])
    assert f.calls == 7  # no step after the failed read


def test_run_from_the_preflight_state_gives_the_same_bits(lean_slot, study_fmu):
    """A worker that starts from the FMU state the driver's pre-flight reached (instead of
    initializing and planning the walk itself) records the rows of a fresh simulate_fmu; a
    state this FMU cannot restore falls back to initializing."""
    from triwheel_study import worker
    from triwheel_study.model import Preflight

    names = metrics.outputs(GROUPS)
    sv = {"contact.k": 2e5, "contact.c1": 900.0, "contact.c2": 500.0}
    pf = Preflight(study_fmu)
    try:
        msg, state = pf.check_state(sv, 0.6)
    finally:
        pf.close()
    assert msg is None and len(state) > 1000
    worker.simulate(lean_slot, {"contact.k": 3e5}, 0.2, 1e-3, names)  # another run first
    got = worker.simulate(lean_slot, sv, 0.6, 1e-3, names, state=state).array.copy()
    ref = simulate_fmu(study_fmu, stop_time=0.6, output_interval=1e-3, start_values=sv, output=names)
    assert got.shape == (len(ref), len(names) + 1)
    for j, n in enumerate(["time"] + names):
        assert np.array_equal(got[:, j], ref[n]), n
    broken = worker.simulate(lean_slot, sv, 0.6, 1e-3, names, state=b"not a state").array
    assert np.array_equal(broken, got)
