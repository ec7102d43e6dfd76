"""Frozen reference profiles of the contact settings (validation/reference/contact_*.csv, made by
validation/make_reference.py) and the default profile shipped inside the FMU.

The default experiment (which is also the default contact setting, k = 1e5 N/m, c = 800 N.s/m)
is compared with its frozen profile in test_pinocchio_pointwise.py; here the soft
(k = 1e4 N/m, c1 = c2 = 261 N.s/m) and the stiff (k = 1e7 N/m, c1 = c2 = 8246 N.s/m) settings
settings and the other contact laws (paper_coulomb, hunt_crossley; make_reference.SETTINGS)
are run under fmpy with those start values and every frozen signal is compared, at every
output time, with the tolerances recorded in the profile's sidecar.
"""

import hashlib
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from make_reference import GATE, GATE_DEFAULT, LAW_SETTINGS, OUTPUT_INTERVAL, SETTINGS, STOP_TIME, load_profile
from pinocchio_model import LEGS, LINKS, TriWheelPinocchio, frozen_parameter_diffs, read_parameters
from pointwise import AXES, compare, reference_signals

REFERENCE_DIR = Path(__file__).resolve().parent / "reference"
CONTACT_SETTINGS = ["contact_soft", "contact_stiff", *LAW_SETTINGS]
SHIPPED_REFERENCE = "extra/org.fmi-standard.fmi-ls-ref/TriWheel_ref.csv"


@pytest.fixture(scope="module", params=CONTACT_SETTINGS)
def setting(request, fmu_path):
    """(name, start values, sidecar, frozen columns, fmpy run of the setting)."""
    name = request.param
    start_values, _ = SETTINGS[name]
    sidecar, ref = load_profile(name)
    md = read_model_description(fmu_path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(
        fmu_path, stop_time=STOP_TIME, output_interval=OUTPUT_INTERVAL, output=outputs, start_values=dict(start_values)
    )
    run = {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}
    return name, start_values, sidecar, ref, run


def test_profile_parameters_are_the_fmu_defaults_plus_the_setting(fmu_path, setting):
    name, start_values, sidecar, _, _ = setting
    assert sidecar["experiment"]["start_values"] == start_values, (
        f"{name}: sidecar start values {sidecar['experiment']['start_values']!r}, setting {start_values!r}"
    )
    current = read_parameters(fmu_path)
    current.update(start_values)
    diffs = frozen_parameter_diffs(current, sidecar["parameters"], "FMU start value (setting applied)")
    assert not diffs, f"{name} was frozen with other parameters:\n" + "\n".join(diffs)


def test_run_matches_frozen_profile(setting):
    name, _, sidecar, ref, run = setting
    assert len(ref["time"]) == len(run["time"]), (
        f"{name}: frozen profile has {len(ref['time'])} rows, the run {len(run['time'])}"
    )
    assert np.array_equal(ref["time"], run["time"]), f"{name}: output times differ from the frozen profile"
    tol = sidecar["tolerances"]
    torques = [c for c in ref if c.endswith(".tau")]
    forces = [c for c in ref if ".contact.f" in c]
    assert len(torques) == 9 and len(forces) == 9 and len(ref) == 19
    compare(run, ref, torques, tol["tau_abs_Nm"], "N.m", what=f"frozen profile {name}")
    compare(run, ref, forces, tol["force_abs_N"], "N", what=f"frozen profile {name}")


def test_run_matches_the_pinocchio_reference_pointwise(fmu_path, setting):
    """Each setting's run (every contact law among them) against the independent Pinocchio
    model with the same parameters, at every output time: contact points, forces and joint
    torques within make_reference's gate (1e-12 m, 1e-8 N, 1e-8 N.m; looser on the stiff ground,
    where k multiplies the contact points' round-off)."""
    name, start_values, _, _, run = setting
    params = read_parameters(fmu_path)
    params.update(start_values)
    ref = reference_signals(TriWheelPinocchio(params), run)
    gate = GATE.get(name, GATE_DEFAULT)
    compare(
        run, ref, [f"leg[{i}].foot.{ax}" for i in LEGS for ax in AXES], gate["foot_m"], "m", what=f"Pinocchio ({name})"
    )
    compare(
        run,
        ref,
        [f"leg[{i}].contact.f{ax}" for i in LEGS for ax in AXES],
        gate["force_N"],
        "N",
        what=f"Pinocchio ({name})",
    )
    compare(
        run,
        ref,
        [f"leg[{i}].joint[{j}].tau" for i in LEGS for j in LINKS],
        gate["tau_Nm"],
        "N.m",
        what=f"Pinocchio ({name})",
    )


def test_fmu_ships_the_default_profile(fmu_path):
    """The FMU carries the default experiment's frozen profile where the Reference FMUs keep
    theirs (extra/org.fmi-standard.fmi-ls-ref/<modelIdentifier>_ref.csv), byte for byte."""
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert SHIPPED_REFERENCE in names, f"{SHIPPED_REFERENCE} missing from the FMU: {names}"
        shipped = z.read(SHIPPED_REFERENCE)
    repo = (REFERENCE_DIR / "default_experiment.csv").read_bytes()
    assert shipped == repo, (
        f"{SHIPPED_REFERENCE} ({len(shipped)} bytes, sha256 {hashlib.sha256(shipped).hexdigest()}) differs from "
        f"validation/reference/default_experiment.csv ({len(repo)} bytes, sha256 {hashlib.sha256(repo).hexdigest()})"
    )
