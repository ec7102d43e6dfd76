"""The joints' drives in the FMU (issue 35 item 1, docs/drives.md), checked with fmpy against
numbers computed here from the torque columns of an independent run: a peak limit below the
default cycle's peak |tau| flags exactly the joints and the times where |tau| exceeds it, and
the flag is latched over the integrator's steps, not sampled at the output points.
"""

from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parent.parent
JOINTS = [(i, j) for i in (1, 2, 3) for j in (1, 2, 3)]
# Between the middle joints' peaks of the default cycle (4.75, 5.58, 5.33 N.m).
LIMIT = 5.0


@pytest.fixture(scope="module")
def fmu(request):
    """The suite's freshly built FMU (conftest's `fmu_path`), or target/fmu/TriWheel.fmu when
    run alone (`pytest --noconftest validation/test_drives.py` after `cargo run --release -p
    fmu-build -- --platform linux64`)."""
    try:
        return request.getfixturevalue("fmu_path")
    except pytest.FixtureLookupError:
        path = ROOT / "target" / "fmu" / "TriWheel.fmu"
        if not path.is_file():
            pytest.skip(f"{path} not built")
        return str(path)


def run(fmu, dt, **start):
    r = simulate_fmu(fmu, output_interval=dt, start_values=start)
    return {name: np.asarray(r[name], dtype=float) for name in r.dtype.names}


def col(r, i, j, what):
    return r[f"leg[{i}].joint[{j}].{what}"]


@pytest.fixture(scope="module")
def fine(fmu):
    """The default run's torques every 0.1 ms, with no drive set: the independent trace."""
    return run(fmu, 1e-4)


def test_a_peak_limit_flags_exactly_the_joints_and_times_over_it(fmu, fine):
    coarse = run(fmu, 1e-2, **{"drive.j2.peak_torque": LIMIT})
    flagged = []
    for i, j in JOINTS:
        tau = np.abs(col(fine, i, j, "tau"))
        over = np.nonzero(tau > LIMIT)[0] if j == 2 else []
        first = fine["time"][over[0]] if len(over) else None
        flag = col(coarse, i, j, "motor.over_limit")
        for t, f in zip(coarse["time"], flag, strict=True):
            if first is not None and abs(t - first) <= 1e-4:
                continue  # an accepted step may see the crossing first
            assert f == (1.0 if first is not None and first <= t else 0.0), (i, j, t, first)
        margin = col(coarse, i, j, "motor.margin_peak")
        want = LIMIT - np.abs(col(coarse, i, j, "tau")) if j == 2 else 0.0
        np.testing.assert_allclose(margin, want, rtol=0, atol=1e-12)
        if first is not None:
            flagged.append((i, j))
    assert flagged == [(2, 2), (3, 2)]


def test_the_flag_is_latched_over_the_steps_between_output_points(fmu, fine):
    peak = np.max(np.abs(col(fine, 2, 2, "tau")))
    coarse = run(fmu, 0.23, **{"drive.j2.peak_torque": 0.99 * peak})
    margin, flag = col(coarse, 2, 2, "motor.margin_peak"), col(coarse, 2, 2, "motor.over_limit")
    # No output point is over the limit, yet the flag is set after the peak and stays set.
    assert np.all(margin > 0)
    t_peak = fine["time"][np.argmax(np.abs(col(fine, 2, 2, "tau")))]
    assert np.all(flag[coarse["time"] >= t_peak] == 1.0)
    assert np.all(flag[coarse["time"] < t_peak - 0.23] == 0.0)


def test_drives_change_no_other_output(fmu):
    base = run(fmu, 0.05)
    driven = run(
        fmu,
        0.05,
        **{"drive.j1.gear_ratio": 40.0, "drive.j1.efficiency": 0.8, "drive.j3.peak_torque": 0.01},
    )
    for name, v in base.items():
        if ".motor." not in name:
            assert np.array_equal(v, driven[name]), name
    # The motor torque of joint 1 follows the law, computed here.
    for i in (1, 2, 3):
        tau, qd = col(base, i, 1, "tau"), col(base, i, 1, "qd")
        want = np.where(tau * qd >= 0, tau / (40.0 * 0.8), tau * 0.8 / 40.0)
        np.testing.assert_allclose(col(driven, i, 1, "motor.tau"), want, rtol=1e-12, atol=1e-15)
        assert np.all(col(driven, i, 3, "motor.over_limit")[-1] == 1.0)
