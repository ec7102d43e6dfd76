"""Helpers shared by the pointwise Pinocchio checks and the reference-profile generator:
rebuilding the model state from an FMU run's outputs, and comparing FMU signals with reference
values (test_pinocchio_pointwise.py, test_pinocchio_random_states.py,
test_reference_profiles.py, make_reference.py).

Outputs are doubles, so the state is reconstructed exactly and the tolerances are at round-off
level.
"""

from collections.abc import Iterable, Mapping

import numpy as np

from pinocchio_model import LEGS, LINKS, State, TriWheelPinocchio

TOL_FOOT = 1e-9  # m
TOL_FORCE = 1e-8  # N
TOL_TAU = 1e-8  # N.m
AXES = ("x", "y", "z")


def state_at(run: Mapping[str, np.ndarray], k: int) -> State:
    """The state at output sample k of a run (output name -> array): platform pose and twist,
    joint q/qd/qdd."""

    def g(name: str) -> float:
        return run[name][k]

    def per_joint(what: str) -> np.ndarray:
        return np.array([[g(f"leg[{i}].joint[{j}].{what}") for j in LINKS] for i in LEGS])

    return State(
        position=np.array([g("body.x"), g("body.y"), g("body.z")]),
        euler=np.array([g("body.roll"), g("body.pitch"), g("body.yaw")]),
        velocity=np.array([g("body.vx"), g("body.vy"), g("body.vz")]),
        omega=np.array([g("body.wx"), g("body.wy"), g("body.wz")]),
        q=per_joint("q"),
        qd=per_joint("qd"),
        qdd=per_joint("qdd"),
    )


def compare(
    run: Mapping[str, np.ndarray],
    ref: Mapping[str, np.ndarray],
    names: Iterable[str],
    tol: float,
    unit: str,
    what: str = "Pinocchio reference",
) -> None:
    """Max error per signal; fails naming, for each bad signal, the worst time, the FMU value,
    the reference and the tolerance."""
    t = run["time"]
    failures, report = [], []
    for name in names:
        err = np.abs(run[name] - ref[name])
        k = int(np.argmax(err))
        report.append(f"{name}: max |err| = {err[k]:.3e} {unit} at t = {t[k]:.3f} s")
        if not err[k] <= tol:  # also catches NaN
            failures.append(
                f"{name} at t = {t[k]:.6f} s: FMU {float(run[name][k])!r} {unit}, {what} "
                f"{float(ref[name][k])!r} {unit}, |err| = {err[k]:.3e} > tolerance {tol:g} {unit} "
                f"({int(np.sum(~(err <= tol)))} of {len(t)} samples out of tolerance)"
            )
    print("\n" + "\n".join(report))
    assert not failures, "\n".join(failures)


def reference_signals(model: TriWheelPinocchio, run: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The model's value of every compared signal (contact points, contact forces, joint
    torques) at every output time of an FMU run, evaluated on the run's own states."""
    n = len(run["time"])
    ref: dict[str, np.ndarray] = {}
    for k in range(n):
        r = model.evaluate(state_at(run, k))
        for a, i in enumerate(LEGS):
            for c, ax in enumerate(AXES):
                ref.setdefault(f"leg[{i}].foot.{ax}", np.empty(n))[k] = r.foot[a, c]
                ref.setdefault(f"leg[{i}].contact.f{ax}", np.empty(n))[k] = r.force[a, c]
            for b, j in enumerate(LINKS):
                ref.setdefault(f"leg[{i}].joint[{j}].tau", np.empty(n))[k] = r.tau[a, b]
    return ref
