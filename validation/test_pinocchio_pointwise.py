"""Pointwise check of TriWheel.fmu against an independent Pinocchio reference
(validation/pinocchio_model.py, built from the FMU's own parameter start values).

The default experiment (0..4.6 s, 1 ms outputs) runs once under fmpy. At every output time the
state (platform pose and twist, joint q/qd/qdd) is read back from the outputs, the contact
points and forces are recomputed with the reference ground law, and the joint load torques with
rnea + crba (docs/dynamics.md §1.3). Outputs are doubles, so the state is reconstructed exactly and
the tolerances are at round-off level (the state reconstruction, the comparison and the
tolerances are in pointwise.py, shared with the other Pinocchio checks).
"""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from fmpy import read_model_description, simulate_fmu

from make_reference import load_profile
from pinocchio_model import LEGS, LINKS, TriWheelPinocchio, frozen_parameter_diffs, read_parameters
from pointwise import AXES, TOL_FOOT, TOL_FORCE, TOL_TAU, compare, reference_signals, state_at

STOP_TIME = 4.6
OUTPUT_INTERVAL = 1e-3


@pytest.fixture(scope="session")
def default_run(fmu_path):
    """All outputs of the default experiment under fmpy, as a dict name -> array."""
    md = read_model_description(fmu_path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(fmu_path, stop_time=STOP_TIME, output_interval=OUTPUT_INTERVAL, output=outputs)
    return {name: np.asarray(res[name], dtype=float) for name in res.dtype.names}


@pytest.fixture(scope="session")
def reference_model(fmu_path):
    return TriWheelPinocchio.from_fmu(fmu_path)


@pytest.fixture(scope="session")
def reference_values(default_run, reference_model):
    """Reference value of every compared signal at every output time (name -> array)."""
    return reference_signals(reference_model, default_run)


def test_enough_states_with_and_without_contact(default_run, reference_values):
    n = len(default_run["time"])
    assert n >= 1000, f"only {n} states from the default experiment"
    assert default_run["time"][-1] == pytest.approx(STOP_TIME)
    for i in LEGS:
        fz = reference_values[f"leg[{i}].contact.fz"]
        assert np.any(fz > 0) and np.any(fz == 0), f"leg {i}: the cycle must contain stance and swing"


def test_static_start_weight_carried_by_feet(default_run, reference_model):
    """t = 0 is the settled static equilibrium: the feet carry the whole weight."""
    weight = reference_model.total_mass() * reference_model.gravity
    total = sum(default_run[f"leg[{i}].contact.fz"][0] for i in LEGS)
    assert total == pytest.approx(weight, rel=1e-6), (
        f"sum of leg[i].contact.fz at t = 0: FMU {total!r} N, reference m g = {weight!r} N, tolerance 1e-6 relative"
    )


def test_contact_points(default_run, reference_values):
    names = [f"leg[{i}].foot.{ax}" for i in LEGS for ax in AXES]
    compare(default_run, reference_values, names, TOL_FOOT, "m")


def test_contact_forces(default_run, reference_values):
    names = [f"leg[{i}].contact.f{ax}" for i in LEGS for ax in AXES]
    compare(default_run, reference_values, names, TOL_FORCE, "N")


def test_joint_torques(default_run, reference_values):
    names = [f"leg[{i}].joint[{j}].tau" for i in LEGS for j in LINKS]
    compare(default_run, reference_values, names, TOL_TAU, "N.m")


def test_reference_round_trip_with_aba(default_run, reference_model):
    """Self-check of the reference: forward dynamics with the computed torques gives back the
    prescribed joint accelerations and zero generalized force on the free platform."""
    m, data = reference_model.model, reference_model.data
    t = default_run["time"]
    for k in range(0, len(t), 97):
        s = state_at(default_run, k)
        r = reference_model.evaluate(s)
        q, v = reference_model.configuration(s)
        pin.forwardKinematics(m, data, q, v)
        fext = [pin.Force.Zero() for _ in range(m.njoints)]
        for a, i in enumerate(LEGS):
            jid = reference_model.joint_ids[(i, 3)]
            f = r.force[a]
            fext[jid] = data.oMi[jid].actInv(pin.Force(f, np.cross(r.foot[a], f)))
        acc = pin.aba(m, data, q, v, np.concatenate([np.zeros(6), r.tau.reshape(9)]), fext)
        expected = np.concatenate([r.base_acceleration, s.qdd.reshape(9)])
        err = np.max(np.abs(acc - expected))
        assert err <= 1e-9 * max(1.0, np.max(np.abs(expected))), (
            f"aba round trip at t = {t[k]:.3f} s: max |err| = {err:.3e}, tolerance 1e-9 (relative)"
        )


# Frozen reference profile (validation/reference/, written by validation/make_reference.py).
REFERENCE_DIR = Path(__file__).resolve().parent / "reference"


@pytest.fixture(scope="session")
def frozen_profile():
    return load_profile("default_experiment", REFERENCE_DIR)


def test_frozen_profile_parameters_are_the_fmu_defaults(fmu_path, frozen_profile):
    sidecar, _ = frozen_profile
    current = read_parameters(fmu_path)
    diffs = frozen_parameter_diffs(current, sidecar["parameters"])
    assert not diffs, "the frozen profile was made with other parameters:\n" + "\n".join(diffs)


def test_default_run_matches_frozen_profile(default_run, frozen_profile):
    sidecar, ref = frozen_profile
    assert len(ref["time"]) == len(default_run["time"]), (
        f"frozen profile has {len(ref['time'])} rows, the run {len(default_run['time'])}"
    )
    assert np.array_equal(ref["time"], default_run["time"]), "output times differ from the frozen profile"
    tol = sidecar["tolerances"]
    torques = [c for c in ref if c.endswith(".tau")]
    forces = [c for c in ref if ".contact.f" in c]
    compare(default_run, ref, torques, tol["tau_abs_Nm"], "N.m", what="frozen profile")
    compare(default_run, ref, forces, tol["force_abs_N"], "N", what="frozen profile")
