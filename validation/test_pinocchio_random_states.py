"""Pointwise Pinocchio check of TriWheel.fmu at states the default gait never visits.

The FMU runs under fmpy with input.source = 2 (joint-angle targets through its critically damped
2nd-order filter). The nine targets input.leg[i].q[j] are drawn at random (numpy default_rng)
within +-TARGET_SPAN of their modelDescription start values, and the ground settings too
(contact.k log-uniform in K_RANGE, contact.c1 and contact.c2 uniform in C_RANGE), and one run per
contact law (contact.law 0, 1, 2; the bounded laws with contact.mu uniform in MU_RANGE). Each of the
N_RUNS runs lasts STOP_TIME at OUTPUT_INTERVAL outputs; the robot moves through poses, twists,
joint motions and contact states off the gait. Every sample is then checked exactly as
test_pinocchio_pointwise.py checks the default run (the same helpers and tolerances, pointwise.py), against a
Pinocchio model built with that run's contact settings. A target the FMU refuses is drawn again
with the same generator.
"""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from pinocchio_model import CONTACT_LAWS, LEGS, LINKS, TriWheelPinocchio, read_parameters
from pointwise import AXES, TOL_FOOT, TOL_FORCE, TOL_TAU, compare, reference_signals

SEED = 20261212
N_RUNS = 3
STOP_TIME = 1.0
OUTPUT_INTERVAL = 1e-3
TARGET_SPAN = 0.15  # rad around the inputs' start values
K_RANGE = (2e4, 5e5)  # N/m, log-uniform
C_RANGE = (200.0, 1500.0)  # N s/m, uniform
MU_RANGE = (0.05, 0.5)  # friction coefficient of the bounded laws, uniform
MEAN_FOOT_LOAD = 16.68  # N, m g / 3 of the default robot
MAX_DRAWS = 20
LEAVE_Q = 0.05  # rad: the joints must move this far from the gait's start
LEAVE_PENETRATION = 0.10  # relative change of a foot's penetration vs the default start


def target_names():
    return [f"input.leg[{i}].q[{j}]" for i in LEGS for j in LINKS]


@pytest.fixture(scope="session")
def random_runs(fmu_path):
    md = read_model_description(fmu_path)
    starts = {v.name: float(v.start) for v in md.modelVariables if v.name in target_names()}
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    rng = np.random.default_rng(SEED)
    runs, refused = [], []
    while len(runs) < N_RUNS:
        if len(runs) + len(refused) >= N_RUNS + MAX_DRAWS:
            pytest.fail(f"the FMU refused {len(refused)} random draws: {refused}")
        start_values = {"input.source": 2}
        for n in target_names():
            start_values[n] = starts[n] + rng.uniform(-TARGET_SPAN, TARGET_SPAN)
        start_values["contact.k"] = float(np.exp(rng.uniform(np.log(K_RANGE[0]), np.log(K_RANGE[1]))))
        start_values["contact.c1"] = float(rng.uniform(*C_RANGE))
        start_values["contact.c2"] = float(rng.uniform(*C_RANGE))
        # One run per contact law; the bounded laws with a friction coefficient drawn low
        # enough that the bound binds at some states.
        law = len(runs) % len(CONTACT_LAWS)
        if law:
            start_values["contact.law"] = law
            start_values["contact.mu"] = float(rng.uniform(*MU_RANGE))
        if CONTACT_LAWS[law] == "hunt_crossley":
            # k in N/m^1.5 with the paper's sinkage at the drawn k (docs/contact-laws.md).
            start_values["contact.k"] = start_values["contact.k"] ** 1.5 / np.sqrt(MEAN_FOOT_LOAD)
        try:
            res = simulate_fmu(
                fmu_path,
                stop_time=STOP_TIME,
                output_interval=OUTPUT_INTERVAL,
                start_values=start_values,
                output=outputs,
            )
        except Exception as exc:  # unreachable target: draw again with the same generator
            refused.append((start_values, repr(exc)[:200]))
            continue
        run = {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}
        params = read_parameters(fmu_path)
        params.update({k: v for k, v in start_values.items() if k.startswith("contact.")})
        runs.append((start_values, run, TriWheelPinocchio(params)))
    print(f"\n{len(refused)} draws refused by the FMU" + "".join(f"\n  {r[1]}" for r in refused))
    return runs


@pytest.fixture(scope="session")
def random_references(random_runs):
    return [reference_signals(model, run) for _, run, model in random_runs]


@pytest.fixture(scope="session")
def gait_start(fmu_path):
    """t = 0 of the default experiment (the gait's start): joint angles and feet."""
    md = read_model_description(fmu_path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(fmu_path, stop_time=0.01, output_interval=OUTPUT_INTERVAL, output=outputs)
    return {n: float(res[n][0]) for n in res.dtype.names}


def test_runs_leave_the_gait(random_runs, gait_start, fmu_path):
    ground = read_parameters(fmu_path)["contact.ground_height"]
    facts, q_far, contact_off = [], False, False
    for r, (sv, run, _) in enumerate(random_runs):
        n = len(run["time"])
        assert n >= int(round(STOP_TIME / OUTPUT_INTERVAL)), f"run {r}: only {n} samples"
        assert run["time"][-1] == pytest.approx(STOP_TIME)
        dq = max(
            float(np.max(np.abs(run[f"leg[{i}].joint[{j}].q"] - gait_start[f"leg[{i}].joint[{j}].q"])))
            for i in LEGS
            for j in LINKS
        )
        q_far |= dq > LEAVE_Q
        line = [
            f"run {r}: k {sv['contact.k']:.4g} N/m, c1 {sv['contact.c1']:.4g}, c2 {sv['contact.c2']:.4g}; "
            f"max |q - q_gait(0)| {dq:.3f} rad"
        ]
        for i in LEGS:
            free = int(np.sum(run[f"leg[{i}].contact.fz"] == 0))
            pen = ground - run[f"leg[{i}].foot.z"]
            pen0 = ground - gait_start[f"leg[{i}].foot.z"]
            rel = float(np.max(np.abs(pen - pen0)) / abs(pen0))
            contact_off |= free > 0 or rel > LEAVE_PENETRATION
            line.append(
                f"leg {i}: {free} samples out of contact, penetration {pen.min():.3e}..{pen.max():.3e} m "
                f"(gait start {pen0:.3e} m, max rel. change {rel:.2f})"
            )
        v = max(float(np.max(np.abs(run[f"body.v{a}"]))) for a in AXES)
        w = max(float(np.max(np.abs(run[f"body.w{a}"]))) for a in AXES)
        qdd = max(float(np.max(np.abs(run[f"leg[{i}].joint[{j}].qdd"]))) for i in LEGS for j in LINKS)
        line.append(f"max |v| {v:.3e} m/s, |w| {w:.3e} rad/s, |qdd| {qdd:.3e} rad/s2")
        facts.append("\n  ".join(line))
    print("\n" + "\n".join(facts))
    assert q_far, f"no run moves a joint more than {LEAVE_Q} rad from the gait's start"
    assert contact_off, f"no run lifts a foot or changes a penetration by more than {LEAVE_PENETRATION:.0%}"


def test_contact_points(random_runs, random_references):
    for (_, run, _), ref in zip(random_runs, random_references, strict=True):
        compare(run, ref, [f"leg[{i}].foot.{ax}" for i in LEGS for ax in AXES], TOL_FOOT, "m")


def test_contact_forces(random_runs, random_references):
    for (_, run, _), ref in zip(random_runs, random_references, strict=True):
        compare(run, ref, [f"leg[{i}].contact.f{ax}" for i in LEGS for ax in AXES], TOL_FORCE, "N")


def test_joint_torques(random_runs, random_references):
    for (_, run, _), ref in zip(random_runs, random_references, strict=True):
        compare(run, ref, [f"leg[{i}].joint[{j}].tau" for i in LEGS for j in LINKS], TOL_TAU, "N.m")


def test_bounded_laws_reach_their_friction_bound(random_runs):
    """The bounded laws' runs visit states where |Ft| = mu Fz with the foot loaded, so the
    pointwise checks above cover the bound's branch and not only the paper's force below it."""
    for start_values, run, _ in random_runs:
        if not start_values.get("contact.law"):
            continue
        mu, bound_hits = start_values["contact.mu"], 0
        for i in LEGS:
            fx, fy, fz = (run[f"leg[{i}].contact.f{ax}"] for ax in AXES)
            on_bound = (fz > 1e-3) & (np.hypot(fx, fy) >= mu * fz * (1 - 1e-9))
            assert np.all(np.hypot(fx, fy) <= mu * np.maximum(fz, 0.0) * (1 + 1e-12) + 1e-12), (
                f"law {start_values['contact.law']}, leg {i}: |Ft| above mu Fz"
            )
            bound_hits += int(on_bound.sum())
        assert bound_hits > 0, f"law {start_values['contact.law']} (mu {mu}): the bound never binds in the run"
