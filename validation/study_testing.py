"""Helpers and fixtures shared by the study-runner tests (test_study.py,
test_study_verdicts.py), in a module of their own so that no test imports another: the FMU's
shipped reference profile read straight from its zip, the small grid spec. Their fixtures (the
private FMU copy `study_fmu`, the Dask `client`, the `grid` study) are in conftest.py.
"""

import numpy as np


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


def spec(fmu_path, name="grid"):
    return {
        "name": name,
        "fmu": fmu_path,
        "design": "grid",
        "on_invalid": "record",
        "scenario": {"stop_time": 1.2, "output_interval": 1e-3},
        "parameters": {"contact.k": {"logspace": [1e4, 1e6, 3]}, "contact.c1": {"linspace": [300.0, 1500.0, 3]}},
        # Within the modelDescription's ranges, refused by the FMU's own rule between
        # parameters (a wheel larger than the lower link), so it runs and fails.
        "points": [{"wheel.radius": 0.2}],
    }


def wait_for_parts(proc, out, n, seconds):
    """Until the study process `proc` has written n part files to `out` (or ended)."""
    import time

    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and proc.poll() is None:
        if len(list((out / "parts").glob("part-*.parquet"))) >= n:
            return
        time.sleep(0.02)


def study_run_cmd(toml, out, *extra):
    """The command line of a one-worker study run without a progress bar."""
    import sys

    return [sys.executable, "-m", "triwheel_study", "run", str(toml), "--out", str(out), "--workers", "1",
            "--no-progress", *extra]  # fmt: skip


def run_cli(args, cwd, timeout=120):
    """`python -m triwheel_study ARGS` in `cwd`, as a user runs it (no PYTHONPATH)."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    return subprocess.run(
        [sys.executable, "-m", "triwheel_study", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def small(fmu_path, name, points, stop=0.5):
    return {"name": name, "fmu": fmu_path, "scenario": {"stop_time": stop, "output_interval": 1e-3}, "points": points}
