"""The actuator sizing report (issue 35 item 2), checked against numbers computed here from
the raw time series, not by the report's code: the main job's CSV for one run, independent
fmpy runs for a study.
"""

import csv
import math

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
from fmpy import simulate_fmu

from study_testing import small
from triwheel_study import run_study, sizing

JOINTS = [f"leg[{i}].joint[{j}]" for i in (1, 2, 3) for j in (1, 2, 3)]


def read_columns(path):
    """The main job's CSV as column -> list of floats (the csv module, not the report's code)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_main_job_sizing_peaks_are_the_csv_maxima(study_fmu, tmp_path):
    """The main job's sizing table against its own results CSV: each peak is the largest
    |tau| (|qd|, tau*qd) of the CSV's column, the RMS its root mean square; the driving minus
    the regenerative mean power of the nine joints is the mean of the FMU's own
    power.actuators (sum of tau*qd), the Parquet table the same as the CSV."""
    import main_job

    assert main_job.main(["--fmu", study_fmu, "--out", str(tmp_path)]) == 0
    res = read_columns(tmp_path / "triwheel_default.csv")
    rows = {r["joint"]: r for r in read_rows(tmp_path / "sizing" / "joints.csv")}
    assert list(rows) == JOINTS
    net = 0.0
    for jn in JOINTS:
        tau, qd, r = res[f"{jn}.tau"], res[f"{jn}.qd"], rows[jn]
        p = [a * b for a, b in zip(tau, qd, strict=True)]
        assert float(r["tau_peak"]) == max(abs(x) for x in tau) > 0.5
        k = max(range(len(tau)), key=lambda n: abs(tau[n]))
        assert float(r["tau_peak_time"]) == res["time"][k] and float(r["at_tau_peak.tau"]) == tau[k]
        assert math.isclose(float(r["tau_rms"]), math.sqrt(math.fsum(x * x for x in tau) / len(tau)), rel_tol=1e-12)
        assert float(r["speed_peak"]) == max(abs(x) for x in qd)
        assert float(r["power_drive_peak"]) == max(max(p), 0.0)
        assert float(r["power_regen_peak"]) == max(-min(p), 0.0) > 0  # the legs brake somewhere
        drive = math.fsum(max(x, 0.0) for x in p) / len(p)
        regen = math.fsum(max(-x, 0.0) for x in p) / len(p)
        assert math.isclose(float(r["power_drive_mean"]), drive, rel_tol=1e-12)
        assert math.isclose(float(r["power_regen_mean"]), regen, rel_tol=1e-12)
        net += float(r["power_drive_mean"]) - float(r["power_regen_mean"])
    assert math.isclose(net, math.fsum(res["power.actuators"]) / len(res["time"]), rel_tol=1e-9, abs_tol=1e-12)
    table = pq.read_table(tmp_path / "sizing" / "joints.parquet")
    assert table.schema.field("tau_peak").metadata == {b"unit": b"N.m"}
    back = table.to_pandas()
    assert list(back["tau_peak"]) == [float(rows[j]["tau_peak"]) for j in JOINTS]
    assert (tmp_path / "sizing" / "torque_speed.png").stat().st_size > 10_000


def test_study_sizing_worst_points_of_independent_runs(study_fmu, client, tmp_path):
    """Three ground stiffnesses: for each joint the study's worst peak torque and peak speed
    are the largest of three independent fmpy runs, and the worst run's parameters are the
    stiffness of that run."""
    ks = [1e4, 1e5, 1e6]
    df = run_study(
        small(study_fmu, "sizing", [{"contact.k": k} for k in ks], stop=0.5),
        scheduler=client,
        out=tmp_path / "study",
        progress=False,
        summary=False,
    )
    assert (df["status"] == "ok").all()
    outs = [f"{jn}.{v}" for jn in JOINTS for v in ("tau", "qd")]
    fresh = {k: simulate_fmu(study_fmu, stop_time=0.5, start_values={"contact.k": k}, output=outs) for k in ks}
    paths = sizing.write_study(df, tmp_path / "sizing")
    assert [p.name for p in paths] == ["worst.csv", "worst.parquet", "torque_speed.png"]
    rows = {(r["joint"], r["figure"]): r for r in read_rows(tmp_path / "sizing" / "worst.csv")}
    for jn in JOINTS:
        for figure, var in (("tau_peak", "tau"), ("speed_peak", "qd")):
            peaks = {k: float(np.max(np.abs(fresh[k][f"{jn}.{var}"]))) for k in ks}
            worst_k = max(peaks, key=peaks.get)
            r = rows[(jn, figure)]
            assert float(r["max"]) == peaks[worst_k], (jn, figure)
            assert float(r["worst.contact.k"]) == worst_k and int(r["runs"]) == 3
            assert float(r["min"]) == min(peaks.values())
        p = fresh[1e5][f"{jn}.tau"] * fresh[1e5][f"{jn}.qd"]
        row = df[df["contact.k"] == 1e5].iloc[0]
        assert row[f"{jn}.sizing.power_regen_peak"] == max(-p.min(), 0.0)
        assert row[f"{jn}.sizing.power_drive_mean"] == np.mean(np.maximum(p, 0.0))
    assert pd.read_parquet(tmp_path / "sizing" / "worst.parquet")["max"].tolist() == [
        float(r["max"]) for r in rows.values()
    ]
