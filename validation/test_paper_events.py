"""The paper's gait events and its Fig. 6 claim, on the default experiment under fmpy.

Events, from the contact forces on the 1 ms output grid: liftoff = first sample with
leg[i].contact.fz == 0 (first loss of contact), landing = first sample with fz > 0 at least
20 ms after the liftoff (so the few-ms chatter right after the left leg's liftoff is not taken
for its landing). The paper: left leg 0.8 s / 1.1 s, right leg 2.3 s / 2.3 s, rear leg 4.5 s /
4.5 s; each within +-0.1 s.

Fig. 6 claim: the left leg's three joint torques change abruptly at all six events (its own and
the other legs'). Measured on this model (1 ms grid, windows of +-5 ms, ratios to the median
over the cycle):

* at the three landings the torques themselves jump: max |d tau/dt| / median |d tau/dt| is
  43..791 for every left-leg joint; asserted > K_RATE = 5;
* at the liftoffs the gait pushes off (a 10 ms ramp to gait.liftoff_speed), and the left leg's
  torques jump there too (ratios 23..536), except one: its own hip joint[1] at its own liftoff
  (0.5). The default gait (gait.handover = on) hands that foot's share of the horizontal ground
  force to the stance feet in the 0.12 s before it lifts (a viscous rim that still pushes
  sideways would be dragged) and carries it forward only once the rim is clear, so the hip,
  whose axis is vertical, has no load to drop: a deliberate difference from the paper, asserted
  below (ratio < K_RATE) so that it cannot change unnoticed. The paper's liftoff
  (gait.handover = off: push-off, then liftoff under the foot's horizontal load, carried
  forward at once) jumps in all three joints at every liftoff: the left hip's ratio at its own
  liftoff is 114 (joints 2 and 3: 79, 61), asserted > K_RATE on that variant, whose walk is as
  clean (one liftoff and one touchdown per swing, the same event times within 1 ms).
  The torque rate changes abruptly (a kink) at every event:
  max |d2 tau/dt2| / median |d2 tau/dt2| is >= 57 at all six events for all three joints;
  asserted > K_KINK = 20 at every event.

Joint angles are continuous: no step above 0.05 rad between samples (so no wrap at +-180 deg).
"""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

STOP_TIME = 4.6
DT = 1e-3
LEGS = {1: "rear", 2: "left", 3: "right"}
PAPER = {1: (4.5, 4.5), 2: (0.8, 1.1), 3: (2.3, 2.3)}  # (liftoff, landing), s
EVENT_TOL = 0.1  # s
MIN_SWING = 0.020  # s between liftoff and the landing
WINDOW = 0.005  # s either side of an event
K_RATE = 5.0  # landings: max |d tau/dt| near the event > K_RATE * median
K_KINK = 20.0  # every event: max |d2 tau/dt2| near the event > K_KINK * median
MAX_ANGLE_STEP = 0.05  # rad between 1 ms samples


def simulate(fmu_path, start_values=None):
    md = read_model_description(fmu_path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(
        fmu_path, stop_time=STOP_TIME, output_interval=DT, output=outputs, start_values=start_values or {}
    )
    return {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}


def find_events(run):
    """leg -> (liftoff time, landing time)."""
    t = run["time"]
    out = {}
    for i in LEGS:
        contact = run[f"leg[{i}].contact.fz"] > 0
        assert contact[0], f"leg {i} ({LEGS[i]}) not in contact at t = 0"
        off = np.flatnonzero(~contact)
        assert off.size, f"leg {i} ({LEGS[i]}) never loses contact"
        lift = t[off[0]]
        on = np.flatnonzero(contact & (t >= lift + MIN_SWING - 1e-9))
        assert on.size, f"leg {i} ({LEGS[i]}) lifts off at {lift:.3f} s and never lands"
        out[i] = (float(lift), float(t[on[0]]))
    return out


@pytest.fixture(scope="module")
def run(fmu_path):
    return simulate(fmu_path)


@pytest.fixture(scope="module")
def events(run):
    return find_events(run)


@pytest.fixture(scope="module")
def paper_run(fmu_path):
    """The paper's liftoff: gait.handover = off (choice 1)."""
    return simulate(fmu_path, {"gait.handover": 1})


def all_events(events):
    return [(f"{LEGS[i]} {kind}", events[i][n]) for i in LEGS for n, kind in enumerate(("liftoff", "landing"))]


def test_event_times_match_the_paper(events):
    lines, bad = [], []
    for i in LEGS:
        for n, kind in enumerate(("liftoff", "landing")):
            got, want = events[i][n], PAPER[i][n]
            line = f"{LEGS[i]} leg {kind}: {got:.3f} s (paper {want} s, |diff| {abs(got - want):.3f} s)"
            lines.append(line)
            if not abs(got - want) <= EVENT_TOL:
                bad.append(line)
    print("\n" + "\n".join(lines))
    assert not bad, f"events off by more than {EVENT_TOL} s:\n" + "\n".join(bad) + "\nall:\n" + "\n".join(lines)


def ratios(run, order, when):
    """Per left-leg joint: max |d^order tau/dt^order| within +-WINDOW of `when` over its median."""
    t = run["time"]
    out = {}
    for j in (1, 2, 3):
        d = np.abs(np.diff(run[f"leg[2].joint[{j}].tau"], order)) / DT**order
        tm = t[:-1] + DT / 2 if order == 1 else t[1:-1]
        near = np.abs(tm - when) <= WINDOW + 1e-9
        out[j] = float(np.max(d[near]) / np.median(d))
    return out


def check(run, events_list, order, k, what):
    table, bad = [], []
    for label, when in events_list:
        r = ratios(run, order, when)
        table.append(f"{label} at {when:.3f} s: " + ", ".join(f"joint[{j}] {r[j]:.1f}" for j in r))
        bad += [
            f"{label} at {when:.3f} s, leg[2].joint[{j}].tau: ratio {r[j]:.2f} <= K = {k}" for j in r if not r[j] > k
        ]
    print(f"\n{what} ratios (max near event / median):\n" + "\n".join(table))
    assert not bad, f"{what}: no abrupt change\n" + "\n".join(bad) + "\nmeasured:\n" + "\n".join(table)


def test_left_leg_torques_jump_at_every_landing(run, events):
    landings = [(label, when) for label, when in all_events(events) if label.endswith("landing")]
    check(run, landings, 1, K_RATE, "|d tau/dt|")


def test_left_leg_torque_rates_kink_at_every_event(run, events):
    check(run, all_events(events), 2, K_KINK, "|d2 tau/dt2|")


def liftoffs(events):
    return [(label, when) for label, when in all_events(events) if label.endswith("liftoff")]


def test_default_left_hip_does_not_jump_at_its_own_liftoff(run, events):
    """The deliberate difference from the paper (gait.handover = on), measured ratio 0.5."""
    when = events[2][0]
    r = ratios(run, 1, when)[1]
    print(f"\nleft hip joint[1] |d tau/dt| ratio at its own liftoff ({when:.3f} s): {r:.2f}")
    assert r < K_RATE, f"the default's left hip jumps at its own liftoff: ratio {r:.2f} >= {K_RATE} (docs/model.md)"


def test_papers_liftoff_jumps_in_all_three_joints_at_every_liftoff(paper_run):
    check(paper_run, liftoffs(find_events(paper_run)), 1, K_RATE, "gait.handover = off, |d tau/dt|")


def test_papers_liftoff_walks_as_cleanly(run, events, paper_run):
    """One liftoff and one touchdown per leg in the cycle, at the default's event times."""
    paper_events = find_events(paper_run)
    bad = []
    for i in LEGS:
        contact = paper_run[f"leg[{i}].contact.fz"] > 0
        switches = int(np.count_nonzero(contact[1:] != contact[:-1]))
        if switches != 2:
            bad.append(f"leg {i} ({LEGS[i]}): {switches} contact switches in the cycle, want 2 (liftoff, touchdown)")
        for n, kind in enumerate(("liftoff", "landing")):
            d = abs(paper_events[i][n] - events[i][n])
            if not d <= 0.005:
                bad.append(f"leg {i} {kind}: {paper_events[i][n]:.3f} s against the default's {events[i][n]:.3f} s")
    assert not bad, "\n".join(bad)


def test_joint_angles_continuous(run):
    t, bad, worst = run["time"], [], 0.0
    for i in LEGS:
        for j in (1, 2, 3):
            q = run[f"leg[{i}].joint[{j}].q"]
            step = np.abs(np.diff(q))
            k = int(np.argmax(step))
            worst = max(worst, float(step[k]))
            if not step[k] <= MAX_ANGLE_STEP:
                bad.append(
                    f"leg[{i}].joint[{j}].q steps {step[k]:.4f} rad between {t[k]:.3f} s and {t[k + 1]:.3f} s "
                    f"({q[k]!r} -> {q[k + 1]!r}), limit {MAX_ANGLE_STEP} rad"
                )
    assert not bad, "\n".join(bad)
    print(f"\nlargest joint-angle step: {worst:.4f} rad")
