"""Study specs checked before anything runs, the merge, the package, Sobol' on a known answer
(issue 14). No Dask cluster here: these check what happens before and after a study runs.
"""

import math
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from study_testing import run_cli
from triwheel_study import SpecError, load_results, run_study, sensitivity, spec as spec_mod, store

HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def fmu_path(fmu_copy):
    """A private copy of the already built FMU (conftest's fmu_copy), not rebuilt, as in
    test_study.py."""
    return fmu_copy


def problems(d, fmu):
    with pytest.raises(SpecError) as e:
        spec_mod.from_dict({"fmu": fmu, **d})
    return e.value.problems


GOOD = {"parameters": {"contact.k": {"values": [1e5]}}}


@pytest.mark.parametrize(
    "d, expected",
    [
        ({"scenario": {"stop_tme": 1.0}, **GOOD}, ["[scenario]: unknown key 'stop_tme' (did you mean 'stop_time'?)"]),
        ({"desing": "lhs", **GOOD}, ["spec: unknown key 'desing' (did you mean 'design'?)"]),
        ({"metrcs": ["torque"], **GOOD}, ["spec: unknown key 'metrcs' (did you mean 'metrics'?)"]),
        ({"design": "lhx", **GOOD}, ["design = 'lhx': must be one of grid, lhs, sobol, morris (did you mean 'lhs'?)"]),
        (
            {"metrics": ["torqe"], **GOOD},
            [
                "metrics: unknown metric group 'torqe' (did you mean 'torque'?); known: "
                + ", ".join(spec_mod.METRIC_GROUPS)
            ],
        ),
        (
            {"parameters": {"contact.kk": {"values": [1.0]}}},
            ["[parameters.\"contact.kk\"]: unknown parameter 'contact.kk' (did you mean 'contact.k'?)"],
        ),
        (
            {"parameters": {"contact.k": {"linspase": [1e4, 1e6, 3]}}},
            ["[parameters.\"contact.k\"]: unknown key 'linspase' (did you mean 'linspace'?)"],
        ),
        (
            {"parameters": {"contact.k": {"values": ["stiff", 1e5]}}},
            ["[parameters.\"contact.k\"].values[0] = 'stiff': 'contact.k' is a Real, give a number"],
        ),
        (
            {"parameters": {"gait.leg_order[1]": {"values": [1.5, 4]}}},
            [
                '[parameters."gait.leg_order[1]"].values[0] = 1.5: '
                "'gait.leg_order[1]' is an Integer, give a whole number",
                '[parameters."gait.leg_order[1]"].values[1] = 4: '
                "'gait.leg_order[1]' must be in 1..3 (modelDescription)",
            ],
        ),
        (
            {"parameters": {"contact.no_adhesion": {"values": [1]}}},
            [
                '[parameters."contact.no_adhesion"].values[0] = 1: '
                "'contact.no_adhesion' is a Boolean, give true or false"
            ],
        ),
        (
            {"parameters": {"body.z": {"values": [0.1]}}},
            ["[parameters.\"body.z\"]: 'body.z' is an output of the FMU, not a parameter or input"],
        ),
        (
            {"parameters": {"contact.k": {"logspace": [0.0, 1e6, 3]}}},
            [
                '[parameters."contact.k"].logspace = [0.0, 1000000.0, 3]: '
                "bounds must be positive (values, not exponents)"
            ],
        ),
        ({}, ['the design has no points: give [parameters."NAME"] tables or [[points]]']),
        ({"parameters": {"contact.k": {"values": []}}}, ['[parameters."contact.k"].values: give a non-empty list']),
        (
            {"parameters": {"contact.k": {"values": [1e5, 100000]}}},
            ["point 2 {contact.k = 100000.0} is the same as point 1"],
        ),
        ({**GOOD, "points": [{"contact.k": 1e5}]}, ["point 2 {contact.k = 100000.0} is the same as point 1"]),
        (
            {
                "design": "sobol",
                "samples": 100,
                "parameters": {
                    "contact.k": {"min": 1e4, "max": 1e6, "scale": "log"},
                    "contact.c1": {"min": 900.0, "max": 300.0},
                },
            },
            [
                '[parameters."contact.c1"]: min = 900 must be below max = 300',
                "samples = 100: the sobol design wants a power of 2 (Sobol' sequence balance), e.g. 64 or 128",
            ],
        ),
        (
            {"design": "lhs", "parameters": {"contact.k": {"values": [1.0]}}},
            ["[parameters.\"contact.k\"]: unknown key 'values'", "design 'lhs': give samples (a whole number >= 1)"],
        ),
        ({"verdict": {"tilt": 30}, **GOOD}, ["[verdict]: unknown key 'tilt' (did you mean 'tilt_deg'?)"]),
        (
            {"scenario": {"fixed": {"contact.k": 2e5}}, **GOOD},
            ["[parameters.\"contact.k\"]: 'contact.k' is also in [scenario.fixed]; give it one place"],
        ),
        ({"record": ["body.zz"], **GOOD}, ["record: the FMU has no variable 'body.zz' (did you mean 'body.z'?)"]),
    ],
)
def test_each_bad_spec_has_its_own_message(fmu_path, d, expected):
    assert problems(d, fmu_path) == expected


def test_top_level_key_after_a_table_is_reported(fmu_path):
    text = (
        'name = "x"\n[scenario]\nstop_time = 1.0\nmetrics = ["torque"]\n'
        '[parameters."contact.k"]\nvalues = [1e5]\nseed = 3\n'
    )
    msgs = problems(tomllib.loads(text), fmu_path)
    assert msgs == [
        "[scenario]: unknown key 'metrics' (a top-level key written after [scenario] belongs to "
        "[scenario] in TOML: move it above the first [table])",
        "[parameters.\"contact.k\"]: unknown key 'seed' (a top-level key written after "
        '[parameters."contact.k"] belongs to that table in TOML: move it above the first [table])',
    ]


def test_one_type_per_column(fmu_path):
    s = spec_mod.from_dict(
        {"fmu": fmu_path, "parameters": {"contact.k": {"values": [10000, 2e5]}, "gait.leg_order[1]": {"values": [2.0]}}}
    )
    assert [type(p["contact.k"]) for p in s.points] == [float, float]
    assert [type(p["gait.leg_order[1]"]) for p in s.points] == [int, int]


def test_cli_bad_spec_exit_2_one_line_each_no_traceback(fmu_path, tmp_path):
    toml = tmp_path / "bad.toml"
    toml.write_text(
        f'fmu = "{fmu_path}"\ndesing = "lhs"\n[scenario]\nstop_tme = 1.0\n'
        '[parameters."contact.kk"]\nvalues = [1.0]\n'
        '[parameters."contact.c1"]\nlinspase = [300.0, 1500.0, 3]\n'
    )
    r = run_cli(["run", str(toml), "--out", str(tmp_path / "out")], cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.splitlines() == [
        "error: spec: unknown key 'desing' (did you mean 'design'?)",
        "error: [scenario]: unknown key 'stop_tme' (did you mean 'stop_time'?)",
        "error: [parameters.\"contact.kk\"]: unknown parameter 'contact.kk' (did you mean 'contact.k'?)",
        "error: [parameters.\"contact.c1\"]: unknown key 'linspase' (did you mean 'linspace'?)",
    ]
    assert not (tmp_path / "out").exists()  # nothing ran, nothing written


def test_cli_dry_run_prints_design_and_checks_with_the_fmu(fmu_path, tmp_path):
    """--dry-run from a directory outside validation/ (the installed package): the design
    with units, the number of runs; a point the FMU's own rules reject is exit 2 with its
    message, before anything runs."""
    toml = tmp_path / "dry.toml"
    toml.write_text(
        f'fmu = "{fmu_path}"\n[parameters."contact.k"]\nlogspace = [1e4, 1e6, 3]\n'
        '[parameters."contact.c1"]\nvalues = [300.0, 900.0]\n'
    )
    r = run_cli(["run", str(toml), "--out", str(tmp_path / "out"), "--dry-run"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0] == "#\tcontact.k [N/m]\tcontact.c1 [N·s/m]"  # units for people (N·s/m), not the FMU's N.s/m
    assert lines[1:7] == [
        f"{i + 1}\t{k!r}\t{c!r}" for i, (k, c) in enumerate((k, c) for k in (1e4, 1e5, 1e6) for c in (300.0, 900.0))
    ]
    assert lines[-1] == f"6 points; 6 runs to do, 0 already in {tmp_path / 'out'}"
    toml.write_text(toml.read_text() + '[[points]]\n"gait.swing_duration" = 10.0\n')
    r = run_cli(["run", str(toml), "--dry-run"], cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.splitlines() == [
        "error: point 7 {gait.swing_duration = 10.0}: the FMU rejects it: parameter `gait.swing_duration` "
        "= 10: a swing cannot be longer than the cycle (gait.cycle_period = 4.6)"
    ]


def test_rejected_point_stops_the_study_before_it_runs(fmu_path, tmp_path):
    # Within the modelDescription's range of wheel.radius; refused by the FMU's rule between
    # parameters (the wheel must be smaller than the lower link).
    d = {"fmu": fmu_path, "parameters": {"wheel.radius": {"values": [0.03, 0.2]}}}
    with pytest.raises(SpecError) as e:
        run_study(d, out=tmp_path / "out", progress=False, workers=1)  # its own LocalCluster starts meanwhile
    assert len(e.value.problems) == 1
    msg = e.value.problems[0]
    assert msg.startswith("point 2 {wheel.radius = 0.2}: the FMU rejects it: parameter `wheel.radius` = 0.2: ")
    assert "must be below the lower link's length" in msg
    assert not (tmp_path / "out").exists()


def test_package_imports_from_anywhere_one_workers_name(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    code = (
        "import inspect, triwheel_study; p = inspect.signature(triwheel_study.run_study).parameters; "
        "print(triwheel_study.__file__); print('workers' in p, 'n_workers' in p)"
    )
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == [str(HERE / "triwheel_study" / "__init__.py"), "True False"]
    assert "--workers" in run_cli(["run", "--help"], cwd=tmp_path).stdout


def test_old_import_name_is_the_same_package_with_a_warning(tmp_path):
    """`study` (the name before issue 35) still imports, for one release, and gives the very
    modules of triwheel_study (one SpecError class, not two), with a DeprecationWarning;
    `python -m study` is the same command."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    code = (
        "import warnings; warnings.simplefilter('error', DeprecationWarning)\n"
        "try:\n    import study\nexcept DeprecationWarning as w:\n    print('warned:', 'triwheel_study' in str(w))\n"
        "warnings.simplefilter('ignore')\n"
        "import study, study.spec, triwheel_study, triwheel_study.spec\n"
        "from study import SpecError\n"
        "print(study is triwheel_study, study.spec is triwheel_study.spec, SpecError is triwheel_study.SpecError)"
    )
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == ["warned: True", "True True True"]
    r = subprocess.run(
        [sys.executable, "-m", "study", "run", "--help"], cwd=tmp_path, env=env, capture_output=True, text=True
    )
    assert r.returncode == 0 and "--workers" in r.stdout, r.stderr


def test_merge_failure_keeps_parts_and_a_rerun_recovers(fmu_path, tmp_path, monkeypatch):
    from triwheel_study.meta import study_metadata

    s = spec_mod.from_dict({"fmu": fmu_path, "parameters": {"contact.k": {"values": [1e4, 2e4, 3e4]}}})
    st = store.Store(tmp_path, meta=study_metadata(s))
    rows = [
        {"key": s.key(p), **p, "status": "ok", "message": "", "verdict": "ok", "x": float(i)}
        for i, p in enumerate(s.points)
    ]
    st.append(rows[:2])
    st.append(rows[2:])
    real = store._write_atomic

    def full_disk(table, path):
        if path.name == store.RESULTS:
            raise OSError(28, "No space left on device")
        real(table, path)

    monkeypatch.setattr(store, "_write_atomic", full_disk)
    with pytest.raises(store.MergeError, match="the parts are kept"):
        st.compact()
    assert len(list((tmp_path / "parts").glob("part-*.parquet"))) == 2
    assert not (tmp_path / store.RESULTS).exists()
    assert sorted(load_results(tmp_path)["x"]) == [0.0, 1.0, 2.0]
    monkeypatch.setattr(store, "_write_atomic", real)
    st.compact()
    assert not list((tmp_path / "parts").glob("*"))
    df = load_results(tmp_path)
    assert sorted(df["x"]) == [0.0, 1.0, 2.0] and df["contact.k"].dtype == np.float64
    import pyarrow.parquet as pq

    field = pq.read_schema(tmp_path / store.RESULTS).field("contact.k")
    assert str(field.type) == "double" and field.metadata == {b"unit": b"N/m"}
    assert df.attrs["study"]["fmu"]["guid"].startswith("{")


def ishigami(x, a=7.0, b=0.1):
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def test_sobol_indices_of_ishigami_match_closed_form(fmu_path):
    """The design -> key -> value -> indices path on a function with known indices (Ishigami,
    a = 7, b = 0.1, x uniform on [-pi, pi]^3): V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
    V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V13 = b^2 pi^8 (1/18 - 1/50)."""
    names = ["input.body.x", "input.body.y", "input.body.z"]  # any three Real variables
    d = {
        "fmu": fmu_path,
        "design": "sobol",
        "samples": 1024,
        "seed": 5,
        "parameters": {n: {"min": -math.pi, "max": math.pi} for n in names},
    }
    s = spec_mod.from_dict(d)
    assert len(s.samples) == 1024 * 5
    x = np.array([[p[n] for n in names] for p in s.points])
    df = pd.DataFrame({"key": [s.key(p) for p in s.points], "y": ishigami(x)})
    t = sensitivity.analyze(s, df.sample(frac=1.0, random_state=1), "y").set_index("parameter")
    a, b, pi = 7.0, 0.1, math.pi
    v = a**2 / 8 + b * pi**4 / 5 + b**2 * pi**8 / 18 + 0.5
    v1, v2, v13 = (1 + b * pi**4 / 5) ** 2 / 2, a**2 / 8, b**2 * pi**8 * (1 / 18 - 1 / 50)
    s1 = [v1 / v, v2 / v, 0.0]
    st = [(v1 + v13) / v, v2 / v, v13 / v]
    assert np.allclose(t.loc[names, "S1"], s1, atol=0.05), t
    assert np.allclose(t.loc[names, "ST"], st, atol=0.05), t
    assert (t["ST_conf"] < 0.1).all()
    # a value missing (a failed run) is refused, not estimated around
    with pytest.raises(ValueError, match="1 of 5120 samples have no value"):
        sensitivity.analyze(s, df.iloc[1:], "y")


def test_shipped_study_files_pass_the_checks(fmu_path):
    """validation/studies/*.toml are what a new user copies: each must pass every check."""
    files = sorted((HERE / "studies").glob("*.toml"))
    assert len(files) >= 3
    for f in files:
        with open(f, "rb") as fh:
            d = tomllib.load(fh)
        s = spec_mod.from_dict({**d, "fmu": fmu_path}, base=f.parent)
        assert s.points, f
        if d.get("on_invalid") != "record":
            assert spec_mod.preflight(s, keys={s.key(p) for p in s.points[:20]}) == [], f


def test_unreachable_scheduler_is_one_line():
    from triwheel_study.runner import _client

    with pytest.raises(SpecError) as e:
        _client("tcp://127.0.0.1:1", None, connect_timeout="1s")
    assert e.value.problems[0].startswith("scheduler tcp://127.0.0.1:1: cannot connect (OSError: Timed out")


def test_results_written_before_issue_14_still_merge(tmp_path):
    """A part of the old layout (a nullable boolean `fell`, no verdict) next to new rows:
    the merge keeps every row and each column's kind."""
    old = pd.DataFrame(
        [
            {"key": "a", "contact.k": 1e5, "status": "ok", "message": "", "fell": False},
            {"key": "b", "contact.k": -1.0, "status": "failed", "message": "bad", "fell": None},
        ]
    )
    (tmp_path / "parts").mkdir()
    old.to_parquet(tmp_path / "parts" / "part-00000000000000000001-1-old-000001.parquet")
    st = store.Store(tmp_path, meta={"dtypes": {"contact.k": "float"}, "units": {"contact.k": "N/m"}})
    st.append([{"key": "c", "contact.k": 2e5, "status": "ok", "message": "", "verdict": "ok"}])
    st.compact()
    df = load_results(tmp_path)
    assert list(df["key"]) == ["a", "b", "c"] and list(df["verdict"].fillna("-")) == ["-", "-", "ok"]
    assert df["fell"].tolist()[:2] == [False, None]


def test_parallel_preflight_keeps_the_working_directory_and_its_messages(fmu_path):
    """The pre-flight on two instances at once: every rejected point re-instantiates the FMU,
    and fmpy changes the process's working directory while it loads the library, so without
    the instantiation lock the process ended in a deleted folder (os.getcwd() failing in every
    later test). The messages are each point's own, in design order."""
    radii = [0.03, 0.2] * 20  # 0.2 m: bigger than the lower link, refused by the FMU's rule
    s = spec_mod.from_dict(
        {
            "fmu": fmu_path,
            "parameters": {"wheel.radius": {"values": radii[:2]}},
            "points": [{"wheel.radius": r, "contact.c1": 500.0 + i} for i, r in enumerate(radii)],
        }
    )
    cwd = os.getcwd()
    states = {}
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # the threads switch between any two bytecodes: the race shows
    try:
        for _ in range(3):  # without the lock, about one run of this test in three failed here
            problems = spec_mod.preflight(s, threads=2, limit=5, states=states)
            try:
                now = os.getcwd()
            except FileNotFoundError:
                now = None
            assert now == cwd
    finally:
        sys.setswitchinterval(interval)
        os.chdir(cwd)  # the later tests must not inherit a deleted directory
    bad = [k for k, p in enumerate(s.points) if p["wheel.radius"] == 0.2]
    assert len(problems) == 6 and problems[-1].startswith(f"... and {len(bad) - 5} more points")
    for line, k in zip(problems[:5], bad[:5], strict=True):
        assert line.startswith(f"point {k + 1} {{") and "must be below the lower link's length" in line
    assert len(states) == len(s.points) - len(bad) and all(len(v) > 1000 for v in states.values())
    few = {}
    assert spec_mod.preflight(s, threads=2, limit=5, states=few, max_states=7) == problems
    assert len(few) == 7 and set(few) <= set(states)
