"""Builds the FMU and the CLI once per session, and runs the CLI's reference simulations.

The FMU is compared against the library's own command-line run (an independent path through
the same model), so both are built here from the same sources, never taken from a stale
`target/`.
"""

import csv
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from study_testing import spec as study_spec
from triwheel_study import run_study

ROOT = Path(__file__).resolve().parent.parent


def run(cmd):
    subprocess.run(cmd, cwd=ROOT, check=True)


@pytest.fixture(scope="session")
def fmu_path():
    run(["cargo", "build", "--release", "--bin", "triwheel"])
    run(["cargo", "run", "--quiet", "-p", "fmu-build", "--release"])
    path = ROOT / "target" / "fmu" / "TriWheel.fmu"
    assert path.is_file()
    return str(path)


@pytest.fixture(scope="module")
def fmu_copy(tmp_path_factory):
    """A private copy of the already built target/fmu/TriWheel.fmu, one per test module,
    neither built nor rebuilt here. For modules that compare runs of one copy with each other
    rather than the FMU's numbers (the study tests): the model may be changed in parallel,
    and the copy cannot change under them when the FMU is rebuilt meanwhile. Such a module
    overrides `fmu_path` with it, or takes `study_fmu` below."""
    src = ROOT / "target" / "fmu" / "TriWheel.fmu"
    if not src.is_file():
        pytest.skip(f"{src} not built")
    dst = tmp_path_factory.mktemp("fmu") / "TriWheel.fmu"
    shutil.copyfile(src, dst)
    return str(dst)


def read_csv(path):
    """CSV with a header row -> dict of column name -> float array (names kept verbatim;
    numpy's own readers would mangle `leg[1].joint[1].q`)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, k] for k, name in enumerate(header)}


@pytest.fixture(scope="session")
def cli_reference(fmu_path, tmp_path_factory):
    """The CLI's default run, 0 to 4.6 s every 1 ms (fmu_path makes sure it is built)."""
    out = tmp_path_factory.mktemp("cli") / "reference.csv"
    run([str(ROOT / "target" / "release" / "triwheel"), "simulate", "--stop", "4.6", "--dt", "1e-3", "--out", str(out)])
    return read_csv(out)


# ---- the study-runner tests (test_study.py, test_study_verdicts.py) ----


@pytest.fixture(scope="module")
def study_fmu(fmu_copy):
    """A private copy of the already built FMU (conftest's fmu_copy), not fmu_path, which
    rebuilds it: these tests compare runs of one copy with each other."""
    return fmu_copy


@pytest.fixture(scope="module")
def client():
    from distributed import Client

    from triwheel_study.runner import local_cluster

    # run_study's own LocalCluster: a worker death surfaces at once, the driver retries
    cluster = local_cluster(2)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def grid(study_fmu, client, tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "grid"
    return run_study(study_spec(study_fmu), scheduler=client, out=out, progress=False), out
