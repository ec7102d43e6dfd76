"""Actuator sizing from the joints' load torques and speeds (issue 35 item 2): for one run, or
across a study's points, what each of the nine drives must deliver.

The question a researcher sizes drives with is "over this range of ground and gait, which
peak and RMS torque, peak speed and power must each joint's drive deliver": peak torque and
peak speed bound the motor and gear, the RMS torque its heating (the continuous rating),
and the power splits into driving (tau * qd > 0: the drive does work on the leg) and
regenerative (tau * qd < 0: the leg drives the motor, which a drive must brake or feed back)
because a supply and a braking resistor are sized separately. `tau` is the torque the
joint's actuator must provide (the FMU's `leg[i].joint[j].tau`, eq. 6), `qd` the joint's
speed; the figures are on the joint side, before any gear (motor-side figures need the drive
parameters of issue 35 item 1).

- One run (`run_table`, `write_run`; the main job writes it for the default cycle): a row per
  joint with the peaks, the times they occur, the RMS and the mean powers, from the samples of
  the run (so a peak between two output points is not seen: sample finely enough).
- A study (`study_table`, `write_study`, `python -m triwheel_study sizing DIR`): the metric
  group "sizing" keeps per run and joint the same figures plus the two operating points that
  bound a drive (the torque and speed at the peak torque, at the peak speed); the tables give
  per joint and figure the largest value over the runs that ran to the end, the median, and
  the worst run with the parameters the study varied.
- Figures: a 3 x 3 grid (legs x joints) of four-quadrant torque-speed plots: quadrants I and
  III drive, II and IV regenerate.

Units are the FMU's (N.m, rad/s, W) in the machine-read tables (CSV, Parquet field metadata),
and for people (N·m) in the figures.
"""

from __future__ import annotations

import numpy as np

# (pandas, pyarrow and matplotlib are imported where used: the workers compute the metric
# group with numpy alone)

LEGS = {1: "rear", 2: "left", 3: "right"}
JOINT_NAMES = {1: "upper", 2: "middle", 3: "lower"}
JOINTS = [(i, j) for i in LEGS for j in JOINT_NAMES]

# figure -> (unit, words); the order of the tables' columns
FIGURES = {
    "tau_peak": ("N.m", "peak |tau|"),
    "tau_rms": ("N.m", "RMS of tau"),
    "speed_peak": ("rad/s", "peak |qd|"),
    "power_drive_peak": ("W", "peak driving power, max of tau*qd > 0"),
    "power_regen_peak": ("W", "peak regenerative power, max of -tau*qd > 0"),
    "power_drive_mean": ("W", "mean driving power, the time mean of max(tau*qd, 0)"),
    "power_regen_mean": ("W", "mean regenerative power, the time mean of max(-tau*qd, 0)"),
}
# the operating points kept per run in a study (signed), for the torque-speed plot
POINTS = {
    "at_tau_peak.qd": ("rad/s", "qd when |tau| peaks"),
    "at_tau_peak.tau": ("N.m", "tau (signed) when |tau| peaks"),
    "at_speed_peak.qd": ("rad/s", "qd (signed) when |qd| peaks"),
    "at_speed_peak.tau": ("N.m", "tau when |qd| peaks"),
}


def joint(i, j) -> str:
    return f"leg[{i}].joint[{j}]"


def figures(tau, qd) -> dict:
    """The sizing figures of one joint's samples (FIGURES and POINTS, plus the peaks' sample
    indices under `_k_tau`, `_k_speed`)."""
    tau, qd = np.asarray(tau, dtype=float), np.asarray(qd, dtype=float)
    p = tau * qd
    kt, ks = int(np.argmax(np.abs(tau))), int(np.argmax(np.abs(qd)))
    return {
        "tau_peak": float(abs(tau[kt])),
        "tau_rms": float(np.sqrt(np.mean(tau * tau))),
        "speed_peak": float(abs(qd[ks])),
        "power_drive_peak": float(max(p.max(), 0.0)),
        "power_regen_peak": float(max(-p.min(), 0.0)),
        "power_drive_mean": float(np.mean(np.maximum(p, 0.0))),
        "power_regen_mean": float(np.mean(np.maximum(-p, 0.0))),
        "at_tau_peak.qd": float(qd[kt]),
        "at_tau_peak.tau": float(tau[kt]),
        "at_speed_peak.qd": float(qd[ks]),
        "at_speed_peak.tau": float(tau[ks]),
        "_k_tau": kt,
        "_k_speed": ks,
    }


# ---- the study's metric group "sizing" (metrics.py calls these) ----


# per joint, the group's columns `leg[i].joint[j].sizing.NAME` (peak and RMS torque are the
# "torque" group's `tau.peak` and `tau.rms`)
GROUP = [f for f in FIGURES if f not in ("tau_peak", "tau_rms")] + list(POINTS)


def metric_names(i, j) -> list:
    return [f"{joint(i, j)}.sizing.{f}" for f in GROUP]


def metric_units() -> dict:
    both = {**FIGURES, **POINTS}
    return {f"{joint(i, j)}.sizing.{f}": both[f][0] for i, j in JOINTS for f in GROUP}


def metrics_of(res, i, j) -> dict:
    f = figures(res[f"{joint(i, j)}.tau"], res[f"{joint(i, j)}.qd"])
    return {f"{joint(i, j)}.sizing.{name}": f[name] for name in GROUP}


def describe(column) -> str:
    """Words for a study column of the group (`columns` command), or ''."""
    for f in GROUP:
        if column.endswith(".sizing." + f):
            return {**FIGURES, **POINTS}[f][1]
    return ""


# ---- one run ----


def run_table(res):
    """One row per joint (a DataFrame): the FIGURES, the times of the peaks and the operating
    points."""
    import pandas as pd

    t = np.asarray(res["time"], dtype=float)
    rows = []
    for i, j in JOINTS:
        f = figures(res[f"{joint(i, j)}.tau"], res[f"{joint(i, j)}.qd"])
        rows.append(
            {
                "joint": joint(i, j),
                "leg": LEGS[i],
                **{k: f[k] for k in FIGURES},
                "tau_peak_time": float(t[f["_k_tau"]]),
                "speed_peak_time": float(t[f["_k_speed"]]),
                **{k: f[k] for k in POINTS},
            }
        )
    return pd.DataFrame(rows)


def run_units() -> dict:
    return {
        **{k: u for k, (u, _) in FIGURES.items()},
        **{k: u for k, (u, _) in POINTS.items()},
        "tau_peak_time": "s",
        "speed_peak_time": "s",
    }


def write_run(res, out, title="one run") -> list:
    """joints.csv, joints.parquet and torque_speed.png of one run in `out` -> their paths."""
    from pathlib import Path

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = run_table(res)
    paths = _tables(table, out / "joints", run_units())
    traces = {(i, j): (np.asarray(res[f"{joint(i, j)}.qd"]), np.asarray(res[f"{joint(i, j)}.tau"])) for i, j in JOINTS}
    png = out / "torque_speed.png"
    _figure(traces, table.set_index("joint"), png, f"Joint torque against speed, {title}", trace=True)
    return paths + [png]


# ---- a study ----


def study_table(df, meta=None):
    """Per joint and figure (a DataFrame): the largest value over the runs that ran to the
    end, the median and the smallest, and the worst run (its key and the parameters the study
    varied)."""
    import pandas as pd

    meta = meta if meta is not None else (df.attrs.get("study") or {})
    swept = _varied(df, meta)
    ok = df[df["status"] == "ok"] if "status" in df else df
    rows = []
    for i, j in JOINTS:
        for f, (u, _) in FIGURES.items():
            col = _study_column(i, j, f)
            if col not in ok or not ok[col].notna().any():
                continue
            x = pd.to_numeric(ok[col], errors="coerce")
            w = ok.loc[x.idxmax()]
            rows.append(
                {
                    "joint": joint(i, j),
                    "figure": f,
                    "unit": u,
                    "max": float(x.max()),
                    "median": float(x.median()),
                    "min": float(x.min()),
                    "runs": int(x.notna().sum()),
                    "worst_key": w["key"],
                    **{f"worst.{p}": w[p] for p in swept},
                }
            )
    return pd.DataFrame(rows)


def _varied(df, meta):
    """The study's parameter columns (swept tables and explicit points), not the fixed ones."""
    fixed = (meta.get("scenario") or {}).get("fixed") or {}
    names = list(meta.get("swept", [])) + sorted(set(meta.get("dtypes") or {}) - set(meta.get("swept", [])))
    return [n for n in names if n in df and n not in fixed]


def _study_column(i, j, f):
    if f == "tau_peak":
        return f"{joint(i, j)}.tau.peak"
    if f == "tau_rms":
        return f"{joint(i, j)}.tau.rms"
    return f"{joint(i, j)}.sizing.{f}"


def write_study(df, out) -> list:
    """worst.csv, worst.parquet and torque_speed.png of a study's results in `out` -> paths."""
    from pathlib import Path

    from .spec import SpecError

    meta = df.attrs.get("study") or {}
    missing = [c for c in (_study_column(1, 1, "speed_peak"), _study_column(1, 1, "tau_peak")) if c not in df]
    if missing:
        raise SpecError(
            [f"no column {missing[0]!r} in the results: the sizing needs the metric groups torque and sizing"]
        )
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = study_table(df, meta)
    paths = _tables(table, out / "worst", {"max": "", "median": "", "min": ""})
    ok = df[df["status"] == "ok"]
    points = {}
    for i, j in JOINTS:
        c = f"{joint(i, j)}.sizing."
        qd = np.concatenate([ok[c + "at_tau_peak.qd"], ok[c + "at_speed_peak.qd"]])
        tau = np.concatenate([ok[c + "at_tau_peak.tau"], ok[c + "at_speed_peak.tau"]])
        points[(i, j)] = (qd, tau)
    worst = table[table["figure"].isin(["tau_peak", "speed_peak"])].pivot(index="joint", columns="figure", values="max")
    swept = _varied(df, meta)
    notes, marks = {}, {}
    by_key = ok.set_index("key")
    for jn, g in table[table["figure"] == "tau_peak"].set_index("joint").iterrows():
        notes[jn] = ", ".join(f"{p} = {g[f'worst.{p}']:.4g}" for p in swept if g[f"worst.{p}"] == g[f"worst.{p}"])
        w = by_key.loc[g["worst_key"]]
        marks[jn] = (w[f"{jn}.sizing.at_tau_peak.qd"], w[f"{jn}.sizing.at_tau_peak.tau"])
    png = out / "torque_speed.png"
    title = (
        f"Joint operating points of study {meta.get('name', '?')} ({len(ok)} runs: at peak torque, at peak speed; "
        "star: the worst run's)"
    )
    _figure(points, worst, png, title, trace=False, notes=notes, marks=marks)
    return paths + [png]


# ---- output ----


def _tables(table, stem, units) -> list:
    """stem.csv (shortest round-trip numbers) and stem.parquet (each field's unit)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    csv = stem.with_suffix(".csv")
    table.to_csv(csv, index=False)
    t = pa.Table.from_pandas(table, preserve_index=False)
    fields = [f.with_metadata({"unit": units[f.name]}) if units.get(f.name) else f for f in t.schema]
    pq.write_table(t.cast(pa.schema(fields, metadata=t.schema.metadata)), stem.with_suffix(".parquet"))
    return [csv, stem.with_suffix(".parquet")]


def _figure(data, peaks, png, title, trace, notes=None, marks=None):
    """3 x 3 four-quadrant plots; `data[(i, j)]` = (qd, tau) arrays, a line (trace) or points;
    `peaks.loc[joint]` has tau_peak and speed_peak for the panel's title."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .meta import people_unit

    fig, axes = plt.subplots(3, 3, figsize=(11, 9.5))
    for (i, j), ax in zip(JOINTS, axes.flat, strict=True):
        qd, tau = data[(i, j)]
        if trace:
            ax.plot(qd, tau, lw=0.7, color="tab:blue")
        else:
            ax.plot(qd, tau, "o", ms=3, alpha=0.6, color="tab:blue")
        if marks and joint(i, j) in marks:
            ax.plot(*marks[joint(i, j)], "*", ms=11, color="tab:red", zorder=5)
        tp, sp = float(peaks.loc[joint(i, j), "tau_peak"]), float(peaks.loc[joint(i, j), "speed_peak"])
        # the drive's box: |tau| <= peak torque, |qd| <= peak speed, symmetric about 0
        ax.plot([-sp, sp, sp, -sp, -sp], [-tp, -tp, tp, tp, -tp], color="tab:red", lw=0.8, ls="--")
        ax.axhline(0, color="k", lw=0.5)
        ax.axvline(0, color="k", lw=0.5)
        lim_q, lim_t = 1.15 * sp or 1.0, 1.15 * tp or 1.0
        ax.set_xlim(-lim_q, lim_q)
        ax.set_ylim(-lim_t, lim_t)
        for x, y, q in ((0.97, 0.97, "I drive"), (0.03, 0.97, "II regen"), (0.03, 0.03, "III drive"),
                        (0.97, 0.03, "IV regen")):  # fmt: skip
            ax.text(x, y, q, transform=ax.transAxes, fontsize=6.5, color="0.45",
                    ha="right" if x > 0.5 else "left", va="top" if y > 0.5 else "bottom")  # fmt: skip
        head = f"{LEGS[i]} leg, {JOINT_NAMES[j]} joint: {tp:.3g} {people_unit('N.m')}, {sp:.3g} rad/s"
        note = (notes or {}).get(joint(i, j))
        ax.set_title(head + (f"\nworst: {note}" if note else ""), fontsize=7.5)
        if i == 3:
            ax.set_xlabel("joint speed qd [rad/s]", fontsize=8)
        if j == 1:
            ax.set_ylabel(f"load torque tau [{people_unit('N.m')}]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.xaxis.set_major_locator(plt.MaxNLocator(5))
        ax.grid(True, alpha=0.3)
    fig.suptitle(title + "\ndashed: peak torque and peak speed (the drive's box)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
