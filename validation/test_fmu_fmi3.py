"""TriWheel-fmi3.fmu, the FMI 3.0 Co-Simulation archive, under fmpy (0.3.32 carries the FMI 3.0
schemas): static validity against the XSD, the same variables and value references as the FMI
2.0 archive, and the same bits as the FMI 2.0 archive on every output of the default cycle at
two communication steps (both archives hold one library, so any difference is in the FMI
layer)."""

from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

STOP = 4.6


@pytest.fixture(scope="module")
def fmi3_path(fmu_path):
    path = Path(fmu_path).with_name("TriWheel-fmi3.fmu")
    assert path.is_file(), f"{path} not built by fmu-build"
    return str(path)


def bits(a):
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def test_validate_fmu_reports_no_problem(fmi3_path):
    assert validate_fmu(fmi3_path) == []


def test_same_variables_and_value_references_as_fmi2(fmu_path, fmi3_path):
    md2, md3 = read_model_description(fmu_path), read_model_description(fmi3_path)
    assert (md2.fmiVersion, md3.fmiVersion) == ("2.0", "3.0")
    assert md3.instantiationToken == md2.guid
    v2 = {v.name: v.valueReference for v in md2.modelVariables}
    v3 = {v.name: v.valueReference for v in md3.modelVariables}
    assert v2 == v3
    assert len(set(v3.values())) == len(v3), "value references must be unique across types"
    types = {v.name: v.type for v in md3.modelVariables}
    assert types["input.source"] == "Enumeration" and types["gait.swing_leg"] == "Int32"
    assert types["leg[1].joint[1].tau"] == "Float64"
    assert md3.coSimulation.canGetAndSetFMUstate and md3.coSimulation.canSerializeFMUstate


@pytest.mark.parametrize("h", [1e-3, 7e-3])
def test_default_cycle_has_the_fmi2_archives_bits(fmu_path, fmi3_path, h):
    r2 = simulate_fmu(fmu_path, stop_time=STOP, output_interval=h)
    r3 = simulate_fmu(fmi3_path, stop_time=STOP, output_interval=h)
    assert r2.dtype.names == r3.dtype.names and len(r2) == len(r3) > STOP / h
    differ = [n for n in r2.dtype.names if not np.array_equal(bits(r2[n]), bits(r3[n]))]
    assert differ == [], f"outputs differing from the FMI 2.0 archive: {differ[:8]}"


def test_fmu_state_continuation_under_fmpy(fmi3_path):
    """fmi3GetFMUState / fmi3SerializeFMUState through fmpy's FMI 3.0 classes: a run stopped at
    0.2 s, serialized, and continued in a new instance has the bits of the run that never
    stopped (same communication grid: 1 ms steps from 0)."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(fmi3_path)
    vr = [v.valueReference for v in md.modelVariables if v.name in ("body.z", "leg[3].joint[2].tau")]
    unzipdir = extract(fmi3_path)

    def slave(name):
        s = FMU3Slave(
            guid=md.instantiationToken,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate()
        return s

    whole, first = slave("whole"), slave("first")
    try:
        for s in (whole, first):
            s.enterInitializationMode(startTime=0.0)
            s.exitInitializationMode()
        expect = []
        for k in range(400):
            whole.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            expect.append(whole.getFloat64(vr))
        for k in range(200):
            first.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        blob = first.serializeFMUState(first.getFMUState())
        second = slave("second")
        try:
            second.setFMUState(second.deserializeFMUState(blob))
            got = []
            for k in range(200, 400):
                second.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
                got.append(second.getFloat64(vr))
        finally:
            second.freeInstance()
        assert np.array_equal(bits(got), bits(expect[200:]))
    finally:
        whole.freeInstance()
        first.freeInstance()


H = 2.0**-10  # a power-of-two communication step: t0 + k h is exact for every t0 below


@pytest.fixture(scope="module")
def from_zero(fmu_path):
    return simulate_fmu(fmu_path, start_time=0.0, stop_time=1.5, output_interval=H)


@pytest.mark.parametrize("t0", [1.0, 4.6, 1024.0, -1.0])
@pytest.mark.parametrize("archive", ["fmi2", "fmi3"])
def test_a_run_started_at_t0_is_the_run_from_zero_shifted(fmu_path, fmi3_path, from_zero, t0, archive):
    """A host may start an FMU at any time (issue 31, item 5): the walk counts from the start
    time, so every output equals the t0 = 0 run's at the same time since the start, to 1e-9 in
    its unit (time itself rounds at large t0: 4.6 + k h is not exact)."""
    path = fmu_path if archive == "fmi2" else fmi3_path
    r = simulate_fmu(path, start_time=t0, stop_time=t0 + 1.5, output_interval=H)
    assert len(r) == len(from_zero)
    assert np.max(np.abs((r["time"] - t0) - from_zero["time"])) <= 1e-9
    worst = max(
        (float(np.max(np.abs(np.asarray(r[n], float) - np.asarray(from_zero[n], float)))), n)
        for n in from_zero.dtype.names
        if n != "time"
    )
    assert worst[0] <= 1e-9, f"t0 = {t0}: {worst[1]} differs by {worst[0]:.3e}"
