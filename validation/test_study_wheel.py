"""The study package installed from a wheel, outside the checkout (issue 35 item 4): built in a
scratch venv (setuptools from PyPI, as pip builds any sdist), installed there, and run from a
directory that is not in the checkout, with the FMU packaged in the wheel. Its dependencies
come from the project's venv on PYTHONPATH, which adds directories and nothing else (the
editable install's finder is a .pth that only a site directory runs), so `triwheel_study`
can only come from the wheel.
"""

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


@pytest.mark.wheel
def test_wheel_runs_a_study_outside_the_checkout(study_fmu, tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    shutil.copy(HERE / "pyproject.toml", src)
    for pkg in ("triwheel_study", "study"):
        shutil.copytree(HERE / pkg, src / pkg, ignore=shutil.ignore_patterns("__pycache__", "fmu", "native"))
    (src / "triwheel_study" / "fmu").mkdir()
    shutil.copy(study_fmu, src / "triwheel_study" / "fmu" / "TriWheel.fmu")  # the packaged copy

    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    clean = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "TRIWHEEL_FMU", "TRIWHEEL_LEAN_LOOP")}

    def pip(*args):
        r = subprocess.run(
            [str(py), "-m", "pip", "-q", "--disable-pip-version-check", *args],
            env=clean,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert r.returncode == 0, r.stderr

    pip("wheel", "--no-deps", "-w", str(tmp_path / "dist"), str(src))
    (wheel,) = (tmp_path / "dist").glob("triwheel_study-*.whl")
    pip("install", "--no-deps", str(wheel))

    work = tmp_path / "elsewhere"  # not the checkout, no FMU, no target/
    work.mkdir()
    (work / "four.toml").write_text(
        'name = "four"\n[scenario]\nstop_time = 0.05\n[parameters."contact.k"]\nvalues = [1e5, 2e5, 3e5, 4e5]\n'
    )
    env = {**clean, "PYTHONPATH": sysconfig.get_paths()["purelib"]}  # the dependencies, nothing else

    def cli(*args, **extra):
        return subprocess.run(
            [str(py), "-m", "triwheel_study", *args],
            cwd=work,
            env={**env, **extra},
            capture_output=True,
            text=True,
            timeout=120,
        )

    def python(code):
        r = subprocess.run([str(py), "-c", code], cwd=work, env=env, capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        return r.stdout.strip()

    assert python("import triwheel_study, study.spec; print(triwheel_study.__file__)").startswith(str(venv))

    # the environment variable comes before the packaged copy
    r = cli("run", "four.toml", "--dry-run", TRIWHEEL_FMU=str(tmp_path / "none.fmu"))
    assert r.returncode == 2 and r.stderr.splitlines() == [
        f"error: fmu: no such file {tmp_path / 'none.fmu'} (from $TRIWHEEL_FMU)"
    ]

    r = cli("run", "four.toml", "--out", "res", "--workers", "1", "--no-progress")
    assert r.returncode == 0, r.stderr
    assert "4 points, 4 run now" in r.stdout and "4 ran to the end" in r.stdout, r.stdout
    # the wheel has no native loop helper: said once, not silently slower
    assert r.stderr.count("native helper") == 1, r.stderr
    r = cli("columns", "res")
    assert r.returncode == 0 and "leg[2].joint[3].tau.peak\tN·m" in r.stdout
    meta_path = python("import triwheel_study as s; print(s.load_results('res').attrs['study']['fmu']['path'])")
    assert meta_path.startswith(str(venv)) and meta_path.endswith("triwheel_study/fmu/TriWheel.fmu")
