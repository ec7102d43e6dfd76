"""Main job: run the default walking cycle through TriWheel.fmu under fmpy, write the
results CSV, the paper-style figures and a short summary.

    python validation/main_job.py [--fmu target/fmu/TriWheel.fmu] [--out results]

Figures: joint angles q1..q3 of the rear, left and right legs (the paper's Fig. 5, continuous
instead of wrapped) and the load torques in the left leg's joints (Fig. 6), with the liftoff
and landing events of every leg marked; and the left leg's torques around its own liftoff, the
default against the paper's liftoff under load (gait.handover = off).
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
LEGS = {1: "rear", 2: "left", 3: "right"}


def contact_events(t: np.ndarray, fz: np.ndarray, min_air: float = 0.02) -> list[tuple[float, float]]:
    """(liftoff, landing) pairs from a contact-force trace: a liftoff is the first loss of
    contact, its landing the first touchdown at least `min_air` later (the damped wheel chatters
    for a few ms when it leaves the ground)."""
    on = fz > 0.0
    pairs, lift = [], None
    for k in range(1, len(t)):
        if lift is None and on[k - 1] and not on[k]:
            lift = t[k]
        elif lift is not None and not on[k - 1] and on[k] and t[k] >= lift + min_air:
            pairs.append((float(lift), float(t[k])))
            lift = None
    return pairs


def simulate(fmu: pathlib.Path, stop: float, dt: float, start_values: dict | None = None):
    """Every output of the FMU at each `dt` up to `stop`, with the parameters `start_values`."""
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(str(fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(str(fmu), stop_time=stop, output_interval=dt, output=outputs, start_values=start_values or {})
    return res, outputs


def write_csv(res, names: list[str], path: pathlib.Path) -> None:
    """The results as CSV: time, then `names`, every value as Python's repr (round-trips)."""
    cols = ["time"] + names
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for row in res:
            w.writerow([repr(float(row[c])) for c in cols])


def paper_liftoff_figure(fmu: pathlib.Path, res, events, out: pathlib.Path, plt) -> pathlib.Path:
    """The left leg's torques around its own liftoff, the default (gait.handover = on: the foot
    is unloaded before it lifts) against the paper's liftoff under load (off), which jumps in
    all three joints as the paper's Fig. 6 does (docs/model.md)."""
    if not events[2]:
        return out / "(no left-leg liftoff: no liftoff figure)"
    lift = events[2][0][0]
    stop = min(float(res["time"][-1]), lift + 0.05)
    paper, _ = simulate(fmu, stop, 1e-3, {"gait.handover": 1})
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, j in zip(axes, (1, 2, 3), strict=True):
        name = f"leg[2].joint[{j}].tau"
        for run, label, style in ((res, "handover on (default)", "-"), (paper, "handover off (the paper's)", "--")):
            near = np.abs(run["time"] - lift) <= 0.03
            ax.plot(run["time"][near], 1e3 * run[name][near], style, label=label)
        ax.axvline(lift, color="0.6", ls=":", lw=0.8)
        ax.set_ylabel(f"M{j} [mN m]")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time t [s]")
    fig.suptitle(f"Left leg's torques at its liftoff ({lift:.3f} s): the paper's jump with gait.handover = off")
    fig.tight_layout()
    path = out / "fig6_left_liftoff_handover.png"
    fig.savefig(path, dpi=120)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/TriWheel.fmu"))
    ap.add_argument("--out", default=str(ROOT / "results"))
    ap.add_argument("--stop", type=float, default=4.6)
    ap.add_argument("--dt", type=float, default=1e-3)
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    res, names = simulate(pathlib.Path(a.fmu), a.stop, a.dt)
    csv_path = out / "triwheel_default.csv"
    write_csv(res, names, csv_path)

    t = res["time"]
    events = {i: contact_events(t, res[f"leg[{i}].contact.fz"]) for i in LEGS}

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def mark(ax):
        for ev in events.values():
            for up, down in ev:
                ax.axvline(up, color="0.6", ls="--", lw=0.8)
                ax.axvline(down, color="0.6", ls=":", lw=0.8)

    fig5, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for ax, i in zip(axes, LEGS, strict=True):
        for j in (1, 2, 3):
            ax.plot(t, np.degrees(res[f"leg[{i}].joint[{j}].q"]), label=f"q{j}")
        mark(ax)
        ax.set_ylabel(f"{LEGS[i]} leg angle [deg]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time t [s]")
    fig5.suptitle("Joint angles (paper Fig. 5); dashed: liftoff, dotted: landing")
    fig5.tight_layout()
    fig5.savefig(out / "fig5_joint_angles.png", dpi=120)

    ref_path = ROOT / "validation/reference/default_experiment.csv"
    ref = None
    if ref_path.exists():
        ref = np.genfromtxt(ref_path, delimiter=",", names=True, deletechars="")
    fig6, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for ax, j in zip(axes, (1, 2, 3), strict=True):
        name = f"leg[2].joint[{j}].tau"
        ax.plot(t, res[name], label="TriWheel.fmu")
        if ref is not None and name in ref.dtype.names:
            ax.plot(ref["time"], ref[name], "k--", lw=0.8, label="frozen reference")
        mark(ax)
        ax.set_ylabel(f"M{j} (q{j}) [N m]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time t [s]")
    fig6.suptitle("Load torques in the left leg's joints (paper Fig. 6)")
    fig6.tight_layout()
    fig6.savefig(out / "fig6_left_leg_torques.png", dpi=120)
    liftoff_fig = paper_liftoff_figure(pathlib.Path(a.fmu), res, events, out, plt)

    # The drives' sizing figures of the cycle (peak and RMS torque, peak speed, power driving
    # and regenerative) per joint, as tables and a torque-speed figure (triwheel_study.sizing).
    from triwheel_study import sizing

    sized = sizing.write_run(res, out / "sizing", title="the default cycle")

    print(f"results: {csv_path}")
    print(f"figures: {out / 'fig5_joint_angles.png'}, {out / 'fig6_left_leg_torques.png'}, {liftoff_fig}")
    print(f"sizing: {', '.join(str(p) for p in sized)}")
    print(f"cycle time: {t[-1] - t[0]:.3f} s")
    for i, ev in events.items():
        txt = ", ".join(f"liftoff {u:.3f} s / landing {d:.3f} s" for u, d in ev) or "none"
        print(f"{LEGS[i]:>5} leg events: {txt}")
    print("joint           peak |tau|    RMS tau  peak |qd|  peak power: driving  regenerative")
    print("                     [N·m]      [N·m]    [rad/s]                  [W]           [W]")
    for _, r in sizing.run_table(res).iterrows():
        print(
            f"{r['joint']}  {r['tau_peak']:11.4g} {r['tau_rms']:10.4g} {r['speed_peak']:10.4g}"
            f" {r['power_drive_peak']:20.4g} {r['power_regen_peak']:13.4g}"
        )
    pen = max(float(np.max(res[f"leg[{i}].contact.penetration"])) for i in LEGS)
    slip = {}
    for i in LEGS:
        # Distance slid while in contact: integral of the contact point's horizontal speed.
        v = res[f"leg[{i}].contact.slip"] * (res[f"leg[{i}].contact.fz"] > 0)
        slip[i] = float(np.trapezoid(v, t))
    print(f"max penetration: {pen * 1e3:.4f} mm")
    print("max slip distance per foot: " + ", ".join(f"{LEGS[i]} {slip[i] * 1e3:.3f} mm" for i in LEGS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
