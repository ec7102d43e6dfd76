"""The driving mode through the FMU (issue 32, docs/driving.md), under fmpy: a straight drive
reaches the planned speed with the wheels at v / r, the path length is the integral of the
speed column, the cost of transport is work / (m g path), and the main job's drive into a 1 m
circle turns at the planned yaw rate; a drive resumed from a saved FMU state goes on with the
same outputs (the travel log is in the state).
"""

from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parent.parent
MASS_G = None  # filled from the model description's masses


@pytest.fixture(scope="module")
def fmu(request):
    """The suite's freshly built FMU (conftest's `fmu_path`), or target/fmu/TriWheel.fmu."""
    try:
        return request.getfixturevalue("fmu_path")
    except pytest.FixtureLookupError:
        path = ROOT / "target" / "fmu" / "TriWheel.fmu"
        if not path.is_file():
            pytest.skip(f"{path} not built")
        return str(path)


def run(fmu, stop, dt, **start):
    r = simulate_fmu(fmu, stop_time=stop, output_interval=dt, start_values={"mode": 1, **start})
    return {name: np.asarray(r[name], dtype=float) for name in r.dtype.names}


def test_a_straight_drive_reaches_its_speed_and_integrates_its_path(fmu):
    r = run(fmu, 3.0, 1e-3)
    t, v = r["time"], r["body.speed"]
    assert abs(v[-1] - 0.3) < 1e-6, v[-1]
    # Both steered wheels roll at v / r (r = 30 mm), the rear one freely at the same rate.
    for i in (2, 3):
        assert abs(-r[f"leg[{i}].wheel.qd"][-1] * 0.03 - 0.3) < 1e-9
    assert abs(r["leg[1].wheel.qd"][-1] * 0.03 - v[-1]) < 1e-6
    # The path length is the integral of the speed column (trapezoid at 1 ms against the
    # integrator's steps).
    path = np.trapezoid(v, t)
    assert abs(r["travel.path_length"][-1] - path) < 1e-6 * path + 1e-9, (r["travel.path_length"][-1], path)
    md = read_model_description(fmu)
    masses = [float(x.start) for x in md.modelVariables if x.name.endswith(".mass") and not x.name.startswith("wheel")]
    weight = sum(masses) * 9.81
    cot = r["work.actuators"][-1] / (weight * r["travel.path_length"][-1])
    assert abs(r["travel.cost_of_transport"][-1] - cot) < 1e-12 + 1e-9 * abs(cot)
    # Nothing moves before the ramp starts at 0.2 s: the cost of transport is 0 there.
    assert r["travel.cost_of_transport"][t < 0.2].max() == 0.0


def test_the_main_jobs_drive_turns_at_the_planned_yaw_rate(fmu):
    import drive_demo

    r = simulate_fmu(fmu, stop_time=8.0, output_interval=1e-2, start_values=drive_demo.DRIVE)
    assert abs(r["plan.yaw_rate"][-1] - 0.5) < 1e-12
    assert abs(r["body.wz"][-1] - 0.5) < 0.005, r["body.wz"][-1]
    assert abs(r["body.speed"][-1] - 0.5) < 0.005


def test_a_drive_resumed_from_a_saved_state_goes_on_alike(fmu, tmp_path):
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    names = ["body.x", "body.y", "travel.path_length", "leg[1].wheel.q", "leg[2].wheel.q", "leg[3].joint[1].tau"]
    unzip = extract(fmu, unzipdir=str(tmp_path / "u"))

    def start():
        s = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzip,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="drive",
        )
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setInteger([vr["mode"]], [1])
        s.setReal([vr["driving.turn_radius"], vr["driving.turn_start"]], [1.0, 2.5])
        s.exitInitializationMode()
        return s

    a = start()
    t, h = 0.0, 0.05
    while t < 2.0 - 1e-12:
        a.doStep(t, h)
        t += h
    state = a.serializeFMUstate(a.getFMUstate())
    t_saved = t
    after = []
    for _ in range(40):
        a.doStep(t, h)
        t += h
        after.append(a.getReal([vr[n] for n in names]))
    b = start()
    b.setFMUstate(b.deSerializeFMUstate(state))
    t = t_saved
    for k in range(40):
        b.doStep(t, h)
        t += h
        assert b.getReal([vr[n] for n in names]) == after[k], k
    # The rear wheel rolled: its angle is the path over the radius (straight, then the circle's
    # rear track, which is shorter than the origin's).
    assert after[-1][3] > 0.5 * after[-1][2] / 0.03
    for s in (a, b):
        s.terminate()
        s.freeInstance()


def test_fmpy_drives_the_fmu_with_host_inputs(fmu):
    """input.source = 3 (drive_targets): fmpy feeds the wheels' spin rates and the steering
    angles as time-varying inputs. The wheels start at rest and get -10 rad/s at 0.5 s: on 30 mm
    wheels the platform then runs at 0.3 m/s, straight while the steering inputs hold their start
    values (q1 = -azimuth); steering both legs left from 3 s turns it left."""
    import math

    names = ["input.leg[2].wheel.rate", "input.leg[3].wheel.rate", "input.leg[2].steer", "input.leg[3].steer"]
    # Steps (a time repeated: fmpy interpolates inputs linearly between rows).
    rows = [
        (0.0, 0.0, 0.0, -math.pi / 3, math.pi / 3),
        (0.5, 0.0, 0.0, -math.pi / 3, math.pi / 3),
        (0.5, -10.0, -10.0, -math.pi / 3, math.pi / 3),
        (3.0, -10.0, -10.0, -math.pi / 3, math.pi / 3),
        (3.0, -10.0, -10.0, -math.pi / 3 + 0.3, math.pi / 3 + 0.25),
    ]
    signal = np.array(rows, dtype=[("time", float)] + [(n, float) for n in names])
    r = simulate_fmu(
        fmu,
        stop_time=5.0,
        output_interval=1e-2,
        input=signal,
        start_values={"mode": 1, "input.source": 3},
        output=["body.speed", "body.yaw", "body.wz", "leg[2].joint[1].q", "leg[2].wheel.qd", "travel.path_length"],
    )
    t = r["time"]
    # At rest until the wheels get their rate (the filter then moves them at 10 Hz).
    assert np.abs(r["body.speed"][t < 0.5 - 1e-9]).max() < 1e-9
    at3 = np.searchsorted(t, 2.99)
    assert abs(r["body.speed"][at3] - 0.3) < 1e-5, r["body.speed"][at3]
    assert abs(r["body.yaw"][at3]) < 1e-9
    assert abs(r["leg[2].joint[1].q"][at3] + math.pi / 3) < 1e-12
    assert abs(r["leg[2].wheel.qd"][at3] + 10.0) < 1e-6
    assert r["body.wz"][-1] > 0.05 and r["body.yaw"][-1] > 0.05, (r["body.wz"][-1], r["body.yaw"][-1])


def test_input_mode_from_fmpy_switches_a_drive_to_a_walk(fmu):
    """input.mode as an fmpy input signal: 0 (keep the parameter) until 1 s, then 1 (walk).
    The stages come in order (driving, braking for driving.stop_time, turning the legs,
    walking), the platform stops within the braking, and the walk after it lifts each leg
    once, as a walk from rest does."""
    signal = np.array([(0.0, 0), (1.0, 1)], dtype=[("time", np.float64), ("input.mode", np.int32)])
    r = simulate_fmu(
        fmu,
        stop_time=12.0,
        output_interval=1e-2,
        start_values={"mode": 1},
        input=signal,
        output=["mode.stage", "body.speed", "body.roll", "body.pitch", "leg[1].contact.active"],
    )
    t, stage = r["time"], np.asarray(r["mode.stage"], dtype=int)
    changes = [(float(t[k]), int(stage[k])) for k in range(len(t)) if k == 0 or stage[k] != stage[k - 1]]
    assert [s for _, s in changes] == [1, 2, 3, 0], changes
    assert abs(changes[1][0] - 1.0) < 0.015 and abs(changes[2][0] - 2.0) < 0.015, changes
    assert np.abs(r["body.speed"][(t > 2.05) & (t < changes[3][0])]).max() < 0.02
    tilt = np.maximum(np.abs(r["body.roll"]), np.abs(r["body.pitch"])).max()
    assert tilt < np.radians(1.5), np.degrees(tilt)
    # The rear foot (leg 1) lifts once during the walk and lands again.
    rear = np.asarray(r["leg[1].contact.active"], dtype=int)
    walk = t >= changes[3][0]
    lifts = np.count_nonzero(np.diff(rear[walk]) < 0)
    assert lifts == 1 and rear[-1] == 1, (lifts, rear[-1])
