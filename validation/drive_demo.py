"""The main job's short drive: TriWheel.fmu in `mode = drive` under fmpy, straight at 0.5 m/s and
then into a 1 m circle, with its CSV, a top view of the path and the wheel tracks, and the drive
and steering torques.

    python validation/drive_demo.py [--fmu target/fmu/TriWheel.fmu] [--out results/drive]
"""

from __future__ import annotations

import argparse
import pathlib
import sys

from main_job import simulate, write_csv

ROOT = pathlib.Path(__file__).resolve().parent.parent
LEGS = {1: "rear", 2: "left", 3: "right"}

# The demo's drive plan: speed up to 0.5 m/s from 0.2 s, straight, then from 3 s steer into a
# circle of 1 m (the platform origin's) to the left.
DRIVE = {
    "mode": 1,
    "driving.speed": 0.5,
    "driving.turn_radius": 1.0,
    "driving.turn_start": 3.0,
}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/TriWheel.fmu"))
    ap.add_argument("--out", default=str(ROOT / "results/drive"))
    ap.add_argument("--stop", type=float, default=10.0)
    ap.add_argument("--dt", type=float, default=1e-2)
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    res, names = simulate(pathlib.Path(a.fmu), a.stop, a.dt, DRIVE)
    csv_path = out / "triwheel_drive.csv"
    write_csv(res, names, csv_path)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res["time"]
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    ax.plot(res["body.x"], res["body.y"], "k-", lw=1.5, label="platform origin")
    for i, c in zip(LEGS, ["tab:blue", "tab:orange", "tab:green"], strict=True):
        ax.plot(res[f"leg[{i}].foot.x"], res[f"leg[{i}].foot.y"], "-", color=c, lw=0.8, label=f"{LEGS[i]} wheel track")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Drive: straight at 0.5 m/s, then a 1 m circle (top view)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path_fig = out / "fig_drive_path.png"
    fig.savefig(path_fig, dpi=120)

    fig2, axs = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True)
    for i in (2, 3):
        axs[0].plot(t, res[f"leg[{i}].wheel.tau"], label=f"{LEGS[i]} wheel tau4")
        axs[1].plot(t, res[f"leg[{i}].joint[1].tau"], label=f"{LEGS[i]} steering tau1")
    axs[2].plot(t, res["body.speed"], label="platform speed [m/s]")
    axs[2].plot(t, res["body.wz"], label="yaw rate [rad/s]")
    axs[2].plot(t, res["plan.yaw_rate"], "--", label="planned yaw rate (rolling)")
    axs[0].set_ylabel("N·m")
    axs[1].set_ylabel("N·m")
    axs[2].set_xlabel("time [s]")
    for ax in axs:
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axs[0].set_title("Drive torques of the steered legs' wheels and joints 1")
    fig2.tight_layout()
    torque_fig = out / "fig_drive_torques.png"
    fig2.savefig(torque_fig, dpi=120)

    print(f"drive results: {csv_path}")
    print(f"drive figures: {path_fig}, {torque_fig}")
    print(
        f"drive at {t[-1]:.2f} s: speed {res['body.speed'][-1]:.4f} m/s, yaw rate {res['body.wz'][-1]:.4f} rad/s"
        f" (planned {res['plan.yaw_rate'][-1]:.4f}), path {res['travel.path_length'][-1]:.3f} m,"
        f" cost of transport {res['travel.cost_of_transport'][-1]:.4g}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
