"""Issue 4: the default walking cycle simulated independently, under each contact law (issue 15)
(validation/trajectory_reference.py:
Pinocchio floating-base dynamics integrated by scipy DOP853, rtol 1e-9, atol 1e-11, contact
switches located by events), driven by the FMU's own joint motion (quintic Hermite between the
samples of a 0.25 ms run), compared with the FMU's joint load torques and gait events (1 ms).

The whole cycle is integrated, COMPARE_STOP = STOP_TIME = 4.6 s, so the left (0.83 s), right
(2.2 s) and rear (4.4-4.54 s) legs' swings are all covered (about 50 s on a 2-core machine); the
torque errors of the rear swing part (t >= REAR_SWING_FROM) are reported separately.

Tolerances: TOL_TAU = 1e-3 N m outside +-WINDOW = 5 ms of every contact switch (the FMU's
default integrator (ROS34PW2) at rtol 1e-6 agrees with its own DoPri5 at rtol 1e-10 to 2.4e-4 N m,
so 1e-3 is the natural bound for its solver error); events on the 1 ms grid within EVENT_TOL = 1 ms.
"""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from make_reference import LAW_SETTINGS, SETTINGS
from pinocchio_model import LEGS, LINKS, read_parameters
from trajectory_reference import (
    TrajectoryReference,
    TriWheelPinocchio,
    exact_events,
    grid_events,
    initial_base_state,
    joint_columns,
    joint_motion,
)

STOP_TIME = 4.6
COMPARE_STOP = 4.6
DT = 1e-3
TOL_TAU = 1e-3  # N m
WINDOW = 0.005  # s either side of a switch
EVENT_TOL = 1e-3  # s
TOL_INTERP_Q = 1e-9  # rad, quintic Hermite vs the FMU between its samples
# The joint motion's samples: a quintic Hermite between 1 ms samples is off by up to 8.4e-8 rad
# (the swing knee's jerk reaches 6.6e4 rad/s^3 where a foot slows into its landing glide);
# between 0.25 ms samples the error is 2^6 smaller in theory, measured below.
MOTION_DT = DT / 4
JOINT_OUTPUTS = [f"leg[{i}].joint[{j}].{w}" for i in LEGS for j in LINKS for w in ("q", "qd", "qdd")]
REAR_SWING_FROM = 4.3  # s: start of the reported rear-swing part


@pytest.fixture(scope="session", params=["default_experiment", *LAW_SETTINGS])
def law_setting(request):
    """The default cycle under each contact law: (name, start values on top of the defaults)."""
    return request.param, dict(SETTINGS[request.param][0])


@pytest.fixture(scope="session")
def traj_run(fmu_path, law_setting):
    md = read_model_description(fmu_path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(fmu_path, stop_time=STOP_TIME, output_interval=DT, output=outputs, start_values=law_setting[1])
    return {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}


@pytest.fixture(scope="session")
def motion_run(fmu_path, law_setting):
    """The joint motion's samples (q, qd, qdd of the nine joints) every MOTION_DT."""
    res = simulate_fmu(
        fmu_path, stop_time=STOP_TIME, output_interval=MOTION_DT, output=JOINT_OUTPUTS, start_values=law_setting[1]
    )
    return {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}


@pytest.fixture(scope="session")
def trajectory(fmu_path, traj_run, motion_run, law_setting):
    params = read_parameters(fmu_path)
    params.update(law_setting[1])
    model = TriWheelPinocchio(params)
    ref = TrajectoryReference(model, joint_motion(motion_run))
    sel = traj_run["time"] <= COMPARE_STOP + 1e-9
    sub = {k: v[sel] for k, v in traj_run.items()}
    traj = ref.simulate(sub["time"], initial_base_state(traj_run), rtol=1e-9, atol=1e-11, method="DOP853")
    return sub, traj, ref.outputs(sub, traj)


def test_interpolated_joint_motion_matches_finer_fmu_run(fmu_path, motion_run, law_setting):
    fine = simulate_fmu(
        fmu_path, stop_time=STOP_TIME, output_interval=MOTION_DT / 4, output=JOINT_OUTPUTS, start_values=law_setting[1]
    )
    motion = joint_motion(motion_run)
    t = np.asarray(fine["time"], float)
    worst = {"q": 0.0, "qd": 0.0, "qdd": 0.0}
    cols = {w: joint_columns({n: np.asarray(fine[n], float) for n in fine.dtype.names}, w) for w in worst}
    for k in range(1, len(t) - 1, 7):
        vals = motion(t[k])
        for w, v in zip(worst, vals, strict=True):
            worst[w] = max(worst[w], float(np.max(np.abs(v - cols[w][k]))))
    print(
        f"\nquintic Hermite between {MOTION_DT * 1e3:g} ms samples vs FMU at {MOTION_DT / 4 * 1e3:g} ms: "
        f"max |err| q {worst['q']:.2e} rad, qd {worst['qd']:.2e} rad/s, "
        f"qdd {worst['qdd']:.2e} rad/s2"
    )
    assert worst["q"] <= TOL_INTERP_Q, f"interpolated q: max |err| {worst['q']:.3e} rad > tolerance {TOL_INTERP_Q} rad"


def test_torques_match_fmu(trajectory):
    run, traj, ref = trajectory
    t = run["time"]
    switch_times = [s[0] for s in traj.switches] + [a for span in traj.chatter for a in span]
    for i in LEGS:  # the FMU's own switches on the grid as well
        c = run[f"leg[{i}].contact.fz"] > 0
        switch_times += list(t[1:][c[1:] != c[:-1]])
    far = np.ones(len(t), bool)
    for s in switch_times:
        far &= np.abs(t - s) > WINDOW
    assert far.sum() > 0.8 * len(t), f"only {far.sum()} of {len(t)} samples outside the switch windows"
    failures, report = [], []
    for i in LEGS:
        for j in LINKS:
            name = f"leg[{i}].joint[{j}].tau"
            err = np.where(far, np.abs(run[name] - ref[name]), 0.0)
            k = int(np.argmax(err))
            near = float(np.max(np.abs(run[name] - ref[name])[~far])) if (~far).any() else 0.0
            rear = t >= REAR_SWING_FROM - 1e-9
            kr = int(np.flatnonzero(rear)[np.argmax(err[rear])]) if rear.any() else k
            report.append(
                f"{name}: max |err| {err[k]:.3e} N.m at {t[k]:.3f} s outside windows, {near:.3e} inside; "
                f"rear swing part (t >= {REAR_SWING_FROM} s): {err[kr]:.3e} N.m at {t[kr]:.3f} s"
            )
            if not err[k] <= TOL_TAU or np.isnan(ref[name][far]).any():
                failures.append(
                    f"{name} at t = {t[k]:.3f} s: FMU {run[name][k]!r} N.m, trajectory reference "
                    f"{ref[name][k]!r} N.m, |err| {err[k]:.3e} > tolerance {TOL_TAU} N.m"
                )
    print("\n" + "\n".join(report) + f"\nnfev {traj.nfev}, segments {traj.segments}, chatter spans {len(traj.chatter)}")
    assert not failures, "\n".join(failures)


def test_liftoff_and_landing_times_match_fmu(trajectory):
    run, traj, ref = trajectory
    t = run["time"]
    failures, report = [], []
    for i in LEGS:
        fmu = grid_events(t, run[f"leg[{i}].contact.fz"])
        grid = grid_events(t, ref[f"leg[{i}].contact.fz"])
        exact = exact_events(traj.switches, i)
        report.append(f"leg {i}: FMU {fmu}, reference grid {grid}, reference located {exact}")
        for n, kind in enumerate(("liftoff", "landing")):
            if fmu[n] is None and grid[n] is None:
                continue
            for label, val in (("grid", grid[n]), ("located", exact[n])):
                if val is None or fmu[n] is None or not abs(val - fmu[n]) <= EVENT_TOL:
                    failures.append(
                        f"leg[{i}] {kind}: FMU {fmu[n]} s, reference ({label}) {val} s, tolerance {EVENT_TOL} s"
                    )
    print("\n" + "\n".join(report))
    assert not failures, "\n".join(failures)
