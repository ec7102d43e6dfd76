"""TriWheel.fmu under fmpy (and libcosimpy where it installs): static validity, equality with
the library's CLI, odd communication step sizes and instance reuse."""

import numpy as np
import pytest
from fmpy import instantiate_fmu, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

STOP = 4.6


def columns(result):
    return {name: np.asarray(result[name], dtype=float) for name in result.dtype.names}


def output_names(fmu_path):
    md = read_model_description(fmu_path)
    return [v.name for v in md.modelVariables if v.causality == "output"]


def assert_close(a, b, rtol, what, scale=None):
    """|a - b| <= rtol * (1 + |b|) element-wise (or rtol * scale), worst offender named."""
    a, b = np.atleast_1d(np.asarray(a, dtype=float)), np.atleast_1d(np.asarray(b, dtype=float))
    err = np.abs(a - b) / (1.0 + np.abs(b) if scale is None else scale)
    k = int(np.argmax(err)) if err.size else 0
    assert err.size == 0 or err[k] <= rtol, (
        f"{what}: relative error {err[k]:.3e} at index {k} ({a.flat[k]!r} vs {b.flat[k]!r})"
    )


def test_validate_fmu_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description_basics(fmu_path):
    md = read_model_description(fmu_path)
    cs = md.coSimulation
    assert md.fmiVersion == "2.0" and md.variableNamingConvention == "structured"
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions and not cs.canBeInstantiatedOnlyOncePerProcess
    de = md.defaultExperiment
    assert float(de.startTime) == 0.0 and float(de.stopTime) == STOP and float(de.stepSize) == 1e-3
    assert all(v.description for v in md.modelVariables)


@pytest.fixture(scope="module")
def fmpy_1ms(fmu_path):
    return columns(simulate_fmu(fmu_path, output_interval=1e-3))


def test_default_experiment_equals_cli(fmpy_1ms, cli_reference, fmu_path):
    fmu, cli = fmpy_1ms, cli_reference
    assert len(fmu["time"]) == len(cli["time"]) == 4601
    assert_close(fmu["time"], cli["time"], 1e-15, "time")
    names = output_names(fmu_path)
    assert set(names) == set(cli) - {"time"}
    worst = 0.0
    for name in names:
        assert_close(fmu[name], cli[name], 1e-12, name)
        worst = max(worst, float(np.max(np.abs(fmu[name] - cli[name]))))
    print(f"largest absolute FMU-CLI difference over all outputs: {worst:.3e}")


def test_fmpy_default_output_interval_completes(fmu_path):
    # No output_interval: fmpy doubles the 1 ms step size until at most 1000 steps.
    r = columns(simulate_fmu(fmu_path))
    assert r["time"][-1] == pytest.approx(STOP)
    assert all(np.all(np.isfinite(v)) for v in r.values())


def sample(result, times):
    """Rows of `result` at `times` (matched to 1e-9 s)."""
    idx = [int(np.argmin(np.abs(result["time"] - t))) for t in times]
    assert np.allclose(result["time"][idx], times, atol=1e-9, rtol=0)
    return {k: v[idx] for k, v in result.items()}


# The communication grid decides where the adaptive integrator has to land, so runs on
# different grids agree to the integrator's accuracy (solver.rtol = 1e-6, amplified by the
# contact impacts), not bitwise. The bound is on |a - b| / (1 + max |b|) per output, for all
# but the accelerations, torques and contact quantities, which the stiff ground (k = 1e5 N/m)
# turns into spikes.
GRID_RTOL = 1e-3
# Platform velocities jump at every touchdown, so a touchdown resolved a few microseconds
# apart on two grids shows up as a larger difference at a sample right after it.
VELOCITY_RTOL = 5e-3
VELOCITIES = ("body.vx", "body.vy", "body.vz", "body.wx", "body.wy", "body.wz")
STIFF = (".qdd", ".tau", "contact.f", "power.", "penetration", "slip")


@pytest.mark.parametrize("h", [1.0 / 60.0, 7e-4])
def test_odd_step_sizes_agree(fmu_path, fmpy_1ms, h):
    r = columns(simulate_fmu(fmu_path, output_interval=h))
    assert r["time"][-1] == pytest.approx(STOP)
    shared = np.arange(0.05, STOP, 0.05) if h > 0.01 else np.arange(0.007, STOP, 0.007)
    a, b = sample(r, shared), sample(fmpy_1ms, shared)
    worst = 0.0
    for name in output_names(fmu_path):
        if not any(s in name for s in STIFF) and not name.endswith(".active"):
            scale = 1.0 + float(np.max(np.abs(fmpy_1ms[name])))
            rtol = VELOCITY_RTOL if name in VELOCITIES else GRID_RTOL
            assert_close(a[name], b[name], rtol, f"h = {h}: {name}", scale)
            worst = max(worst, float(np.max(np.abs(a[name] - b[name]))) / scale)
    print(f"h = {h}: largest difference to the 1 ms run relative to each output's range: {worst:.3e}")


def test_one_single_step(fmu_path, fmpy_1ms):
    r = columns(simulate_fmu(fmu_path, output_interval=STOP))
    assert len(r["time"]) == 2 and r["time"][-1] == pytest.approx(STOP)
    names = [
        "body.x",
        "body.y",
        "body.z",
        "body.roll",
        "body.pitch",
        "body.yaw",
        "leg[1].joint[2].q",
        "com.x",
        "work.actuators",
    ]
    for name in names:
        scale = 1.0 + float(np.max(np.abs(fmpy_1ms[name])))
        assert_close(r[name][-1], fmpy_1ms[name][-1], GRID_RTOL, f"single step: {name}", scale)


def test_reset_loop_reuses_one_instance(fmu_path):
    md = read_model_description(fmu_path)
    unzipdir = None
    from fmpy import extract

    unzipdir = extract(fmu_path)
    fmu = instantiate_fmu(unzipdir, md, fmi_type="CoSimulation")
    try:
        runs = []
        for k in [0, 1, 0, 1]:
            fmu.reset()
            start = {"contact.k": 2e5} if k else {}
            runs.append(
                columns(
                    simulate_fmu(
                        unzipdir,
                        model_description=md,
                        fmu_instance=fmu,
                        stop_time=0.3,
                        output_interval=1e-3,
                        start_values=start,
                    )
                )
            )
        for name in ["body.z", "leg[2].joint[3].tau", "leg[1].contact.fz"]:
            assert np.array_equal(runs[0][name], runs[2][name]), name
            assert np.array_equal(runs[1][name], runs[3][name]), name
            assert not np.array_equal(runs[0][name], runs[1][name]), f"contact.k had no effect on {name}"
    finally:
        fmu.freeInstance()


def test_fmu_state_serialization_under_fmpy(fmu_path):
    """Stop half-way, serialize, continue in a fresh instance: the continuation equals the
    uninterrupted run (fmpy's own fmu_state path). The first run sets no stop time because
    the stop time is part of the FMU state, and the continuation goes past it."""
    md = read_model_description(fmu_path)
    from fmpy import extract

    unzipdir = extract(fmu_path)
    whole = columns(simulate_fmu(unzipdir, stop_time=0.4, output_interval=1e-3))
    fmu = instantiate_fmu(unzipdir, md, fmi_type="CoSimulation")
    try:
        first = simulate_fmu(
            unzipdir,
            model_description=md,
            fmu_instance=fmu,
            stop_time=0.2,
            output_interval=1e-3,
            terminate=False,
            set_stop_time=False,
        )
        state = fmu.serializeFMUstate(fmu.getFMUstate())
    finally:
        fmu.freeInstance()
    second = columns(simulate_fmu(unzipdir, start_time=0.2, stop_time=0.4, output_interval=1e-3, fmu_state=state))
    assert columns(first)["body.z"][-1] == second["body.z"][0]
    k = int(np.argmin(np.abs(whole["time"] - 0.2)))
    # Bitwise continuation is proven by tests/fmi2_host/; here the second run's grid
    # 0.2 + n * 1 ms differs from n * 1 ms by ulps, which the adaptive steps see.
    for name in ["body.z", "body.x", "leg[3].joint[2].tau"]:
        assert_close(second[name], whole[name][k:], 1e-6, name, 1.0 + float(np.max(np.abs(whole[name]))))


def fmpy_on_nanosecond_grid(fmu_path, names, every):
    """The FMU driven by fmpy's low-level API on libcosim's time grid: communication points
    are integer nanoseconds converted as ns / 1e9 and each step is the difference of two such
    points, which is how libcosim computes them (it reproduces libcosim bit for bit)."""
    import shutil

    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu_path)
    fmu = FMU2Slave(
        guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="grid"
    )
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        out = {}
        for k in range(4600):
            t = (k * 1_000_000) / 1e9
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=((k + 1) * 1_000_000) / 1e9 - t)
            if (k + 1) % every == 0 or k + 1 == 4600:
                out[k + 1] = dict(zip(names, fmu.getReal([vr[n] for n in names]), strict=True))
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return out


def test_libcosimpy_gives_the_same_outputs(fmu_path):
    cosim = pytest.importorskip("libcosimpy.CosimExecution")
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    execution = cosim.CosimExecution.from_step_size(step_size=1_000_000)  # 1 ms in ns
    slave = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="triwheel"))
    assert slave >= 0, "libcosim could not load the FMU"
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    variables = {v.name.decode(): v for v in execution.slave_variables(slave)}
    reals = [n for n in output_names(fmu_path) if variables[n].type == CosimVariableType.REAL.value]
    vrs = [variables[n].reference for n in reals]
    # libcosim's communication points are integer nanoseconds, which differ from the CLI's
    # k * 1e-3 by an ulp now and then, and the adaptive integrator lands on each point. The
    # host-independent claim is: the same FMU on the same time grid gives the same outputs,
    # so the reference is fmpy driving the FMU on libcosim's grid.
    reference = fmpy_on_nanosecond_grid(fmu_path, reals, 250)
    compared = 0
    for k in range(1, 4601):
        assert execution.step(), f"libcosim step {k} failed"
        if k in reference:
            values = observer.last_real_values(slave, vrs)
            for name, v in zip(reals, values, strict=True):
                assert_close(v, reference[k][name], 1e-12, f"libcosim t = {k} ms: {name}")
            compared += 1
    assert compared == 19
