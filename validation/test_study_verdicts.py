"""Parameter-study runner (study/, issue 14), continued: verdicts (sank, fell), the lean loop
through discards, the reference deviation, custom metrics and recorded outputs, Sobol' and Morris
on a known answer, the report, and Ctrl-C to the process group, on a real Dask LocalCluster
over loopback (the shared helpers and fixtures are study_testing.py).
"""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from study_testing import reference_profile, small, study_run_cmd, wait_for_parts
from triwheel_study import load_results, metric, run_study, spec as spec_mod

# ---- issue 14: verdicts, custom metrics, reference deviation, sensitivity, report, Ctrl-C ----


def start_values(study_fmu):
    from fmpy import read_model_description

    md = read_model_description(study_fmu)
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}


def weight(study_fmu):
    """m g from the FMU's own parameter start values (platform and the nine links; wheel.mass
    is the part of each lower link's mass that spins, not a mass of its own)."""
    sv = start_values(study_fmu)
    return sum(v for n, v in sv.items() if n.endswith(".mass") and n != "wheel.mass") * sv["gravity"]


def test_sinking_run_is_sank_at_the_right_time(study_fmu, client, tmp_path):
    """The FMU starts from its ground law's static equilibrium, each foot m g / (3 k) deep
    (closed form). k = 1 N/m (16.7 m deep) is ground that cannot carry the robot: the FMU
    refuses it at initialization naming contact.k and the sinkage (issue 33), so the study's
    pre-flight refuses the point by name before anything runs. k = 1e3 N/m at critical
    damping with steps of 0.14 m: 17 mm deep at once, sank at t = 0; the gait then runs out of
    reach at the rear swing (4.40 s; with the default steps the walk adapts to the sinkage and
    completes, with 0.15 m steps the initial plan's own reach check refuses the point at the
    pre-flight) and the run fails, keeping the verdict "sank" at 0, the time it got to and its
    metrics up to there. k with m g / (3 k) = 8 mm: not sank at the start; when a leg lifts off, two feet
    carry the weight and sink past 1 cm; verdict_time is the first such sample of an
    independent fmpy run."""
    with pytest.raises(spec_mod.SpecError) as e:
        run_study(
            small(study_fmu, "sink0", [{"contact.k": 1.0}], stop=1.2),
            scheduler=client,
            out=tmp_path / "sink0",
            progress=False,
            summary=False,
        )
    assert "contact.k" in str(e.value) and "cannot carry the robot" in str(e.value), str(e.value)
    mg = weight(study_fmu)
    k_soft = mg / (3 * 0.008)
    soft = {"contact.k": 1e3, "contact.c1": 82.5, "contact.c2": 82.5, "gait.step_length": 0.14}
    pts = [soft, {"contact.k": k_soft}]
    df = run_study(
        small(study_fmu, "sink", pts, stop=4.6), scheduler=client, out=tmp_path / "sink", progress=False, summary=False
    )
    at_once = df[df["contact.k"] == 1e3].iloc[0]
    assert at_once["status"] == "failed" and "reach" in at_once["message"], at_once["message"]
    assert at_once["verdict"] == "sank" and at_once["verdict_time"] == 0.0 and 0 < at_once["t_end"] < 4.6
    # its metrics up to the failure are kept: those of an independent run to its last good time
    pens = [f"leg[{i}].contact.penetration" for i in (1, 2, 3)]
    upto = simulate_fmu(
        study_fmu,
        stop_time=at_once["t_end"],
        output_interval=1e-3,
        start_values=soft,
        output=pens + ["body.roll", "body.pitch"],
    )
    assert at_once["penetration.max"] == max(upto[p].max() for p in pens) > mg / 3e3
    assert at_once["tilt.max"] == np.hypot(upto["body.roll"], upto["body.pitch"]).max()
    later = df[df["contact.k"] == k_soft].iloc[0]
    res = simulate_fmu(study_fmu, stop_time=1.5, output_interval=1e-3, start_values={"contact.k": k_soft}, output=pens)
    deepest = np.max([res[p] for p in pens], axis=0)
    assert abs(deepest[0] - 0.008) < 1e-9  # the closed form of the start
    t_sank = res["time"][np.argmax(deepest > 0.01)]
    assert later["verdict"] == "sank" and 0 < later["verdict_time"] == t_sank == later["sank_time"]


TILT_DEG = 0.02


def test_fell_verdict_uses_the_spec_threshold(study_fmu, client, tmp_path):
    """tilt_deg = 0.02 in [verdict]: the default gait tilts more than that (0.055 deg in its
    first swing), so the run "fell", at the first sample of an independent fmpy run with
    hypot(roll, pitch) > 0.02 deg."""
    s = small(study_fmu, "fell", [{"contact.k": 1e5}], stop=1.2)
    s["verdict"] = {"tilt_deg": TILT_DEG, "penetration": 1.0}
    row = run_study(s, scheduler=client, out=tmp_path / "fell", progress=False, summary=False).iloc[0]
    res = simulate_fmu(
        study_fmu,
        stop_time=1.2,
        output_interval=1e-3,
        start_values={"contact.k": 1e5},
        output=["body.roll", "body.pitch"],
    )
    tilt = np.hypot(res["body.roll"], res["body.pitch"])
    assert (tilt > math.radians(TILT_DEG)).any()
    assert row["verdict"] == "fell" and row["verdict_time"] == res["time"][np.argmax(tilt > math.radians(TILT_DEG))]
    assert math.isnan(row["sank_time"])


def test_reference_deviation_against_the_shipped_profile(grid, study_fmu):
    """tau.ref_deviation = max |tau - tau_ref| over the nine joints and the run's samples,
    recomputed here from an fmpy run and the CSV read from the FMU zip."""
    df, _ = grid
    ref = reference_profile(study_fmu)
    taus = [f"leg[{i}].joint[{j}].tau" for i in (1, 2, 3) for j in (1, 2, 3)]
    for k, c1 in [(1e5, 900.0), (1e4, 300.0)]:
        row = df[(df["contact.k"] == k) & (df["contact.c1"] == c1)].iloc[0]
        res = simulate_fmu(
            study_fmu, stop_time=1.2, output_interval=1e-3, start_values={"contact.k": k, "contact.c1": c1}, output=taus
        )
        n = len(res)
        assert np.allclose(ref["time"][:n], res["time"], atol=1e-12)
        dev = np.max([np.abs(res[t] - ref[t][:n]) for t in taus], axis=0)
        assert row["tau.ref_deviation"] == dev.max() and row["tau.ref_deviation_time"] == res["time"][np.argmax(dev)]


@metric("body.x.final_api", unit="m", outputs=["body.x"])
def final_x(res):
    return res["body.x"][-1]


@metric("k_pen", unit="N")
def k_times_penetration(res):
    """The start value given to the FMU times the deepest contact: uses res.params."""
    return res.params["contact.k"] * max(res[f"leg[{i}].contact.penetration"].max() for i in (1, 2, 3))


def test_custom_metrics_and_recorded_outputs(study_fmu, client, tmp_path):
    """A metric from the API (defined in this test module, shipped by value), one from a
    file named in the TOML, one that raises (only its column is lost: the run stays ok with its
    other metrics, and its message names the metric), and `record`."""
    (tmp_path / "my_metrics.py").write_text(
        "from triwheel_study import metric\n\n"
        "@metric('body.z.min_file', unit='m', outputs=['body.z'])\n"
        "def lowest(res):\n    return res['body.z'].min()\n\n"
        "def broken(res):\n    return 1 / 0\n"
    )
    toml = tmp_path / "custom.toml"
    toml.write_text(
        f'name = "custom"\nfmu = "{study_fmu}"\nrecord = ["body.x"]\n'
        'custom_metrics = ["my_metrics.py:lowest"]\n'
        '[scenario]\nstop_time = 0.3\n[parameters."contact.k"]\nvalues = [1e5, 3e5]\n'
    )
    df = run_study(
        toml,
        scheduler=client,
        out=tmp_path / "custom",
        progress=False,
        summary=False,
        custom_metrics=[final_x, k_times_penetration],
    )
    assert (df["status"] == "ok").all()
    for _, row in df.iterrows():
        res = simulate_fmu(
            study_fmu,
            stop_time=0.3,
            output_interval=1e-3,
            start_values={"contact.k": row["contact.k"]},
            output=["body.x", "body.z"],
        )
        assert row["body.x.final_api"] == res["body.x"][-1] == row["body.x.final"]
        assert row["body.x.min"] == res["body.x"].min() and row["body.x.max"] == res["body.x"].max()
        assert row["body.z.min_file"] == res["body.z"].min()
        assert row["k_pen"] == row["contact.k"] * row["penetration.max"]
    meta = load_results(tmp_path / "custom").attrs["study"]
    units = meta["units"]
    assert units["body.x.final_api"] == "m" and units["k_pen"] == "N" and units["body.x.final"] == "m"
    # the spec, scenario, FMU identity and tool versions travel with the results
    import hashlib
    from importlib.metadata import version

    from fmpy import read_model_description

    with open(study_fmu, "rb") as f:
        assert meta["fmu"]["sha256"] == hashlib.sha256(f.read()).hexdigest()
    assert meta["fmu"]["guid"] == read_model_description(study_fmu).guid
    assert meta["spec"]["record"] == ["body.x"] and meta["spec"]["custom_metrics"] == ["my_metrics.py:lowest"]
    assert meta["scenario"] == {"stop_time": 0.3, "output_interval": 1e-3, "fixed": {}}
    assert meta["tools"]["fmpy"] == version("fmpy") and meta["tools"]["SALib"] == version("SALib")
    toml.write_text(toml.read_text().replace('"my_metrics.py:lowest"', '"my_metrics.py:broken"'))
    bad = run_study(toml, scheduler=client, out=tmp_path / "broken", progress=False, summary=False)
    assert (bad["status"] == "ok").all() and (bad["verdict"] == "ok").all()
    assert (bad["message"] == "custom metric 'broken': ZeroDivisionError: division by zero").all()
    assert bad["broken"].isna().all()
    # the other metrics are those of the run without the broken one
    for col in ("body.x.final", "penetration.max", "tilt.max", "leg[2].joint[3].tau.peak"):
        assert list(bad[col]) == list(df[col]), col


@metric("z0", unit="m", outputs=["body.z"])
def z0(res):
    return res["body.z"][0]


@pytest.fixture(scope="module")
def sensitivity_runs(study_fmu, client, tmp_path_factory):
    """Sobol' and Morris studies of (gait.body_height, contact.c1, contact.c2) on the
    platform's start height, which is body_height - m g / (3 k) (the static equilibrium):
    it depends on body_height alone, with slope 1, and not at all on the dampings."""
    out = tmp_path_factory.mktemp("sens")
    bounds = {
        "gait.body_height": {"min": 0.09, "max": 0.11},
        "contact.c1": {"min": 400.0, "max": 1200.0},
        "contact.c2": {"min": 400.0, "max": 1200.0, "scale": "log"},
    }
    runs = {}
    for design, extra in (("sobol", {"samples": 64}), ("morris", {"samples": 8, "levels": 4})):
        d = {
            "name": design,
            "fmu": study_fmu,
            "design": design,
            "seed": 3,
            "metrics": ["torque"],
            "scenario": {"stop_time": 0.002},
            "parameters": bounds,
            **extra,
        }
        df = run_study(d, scheduler=client, out=out / design, progress=False, summary=False, custom_metrics=[z0])
        runs[design] = (spec_mod.from_dict(d, custom_metrics=[z0]), df, out / design)
    return runs


def test_sobol_and_morris_known_answer_on_the_fmu(sensitivity_runs, study_fmu):
    from triwheel_study import analyze

    s, df, _ = sensitivity_runs["sobol"]
    assert len(s.samples) == 64 * 5 and len(df) == len(s.points) and (df["status"] == "ok").all()
    mg_3k = weight(study_fmu) / (3 * start_values(study_fmu)["contact.k"])
    assert np.allclose(df["z0"], df["gait.body_height"] - mg_3k, rtol=0, atol=1e-12)
    t = analyze(s, df, "z0").set_index("parameter")
    assert 0.95 < t.loc["gait.body_height", "ST"] < 1.05 and 0.95 < t.loc["gait.body_height", "S1"] < 1.05
    assert np.all(np.abs(t.loc[["contact.c1", "contact.c2"], ["S1", "ST"]].to_numpy()) < 1e-9)
    s, df, _ = sensitivity_runs["morris"]
    t = analyze(s, df, "z0").set_index("parameter")
    # SALib's elementary effects are per unit of the parameter's range: z0 = h - m g / (3 k)
    # moves by exactly (0.11 - 0.09) m over body_height's range, by 0 over the dampings'
    assert abs(t.loc["gait.body_height", "mu_star"] - 0.02) < 1e-9 and t.loc["gait.body_height", "sigma"] < 1e-9
    assert np.all(t.loc[["contact.c1", "contact.c2"], "mu_star"].to_numpy() < 1e-9)


def test_report_renders_with_units(sensitivity_runs, tmp_path):
    from triwheel_study import plot, sensitivity as sens, write_report

    s, _, out = sensitivity_runs["sobol"]
    df = load_results(out)
    page = write_report(df, tmp_path / "report", metrics=["z0", "leg[2].joint[3].tau.peak"])
    text = page.read_text()
    for must in (
        "gait.body_height",
        "[m]",
        "z0 [m]",
        "leg[2].joint[3].tau.peak [N·m]",  # for people; the stored unit stays N.m
        "Sensitivity",
        "Worst runs",
        "Best runs",
        "ok",
        df.attrs["study"]["fmu"]["sha256"],
    ):
        assert must in text, must
    pngs = sorted(p.name for p in (tmp_path / "report").glob("*.png"))
    assert pngs == [
        "multiples_leg_2_.joint_3_.tau.peak.png",
        "multiples_z0.png",
        "sensitivity_leg_2_.joint_3_.tau.peak.png",
        "sensitivity_z0.png",
    ]
    labels = plot.small_multiples(df, "z0", ["gait.body_height", "contact.c1"], tmp_path / "m.png")
    from fmpy import read_model_description

    desc = {v.name: v.description for v in read_model_description(df.attrs["study"]["fmu"]["path"]).modelVariables}
    assert labels == [
        "z0 [m]",
        desc["gait.body_height"],
        "gait.body_height [m]",
        "z0 [m]",
        desc["contact.c1"],
        "contact.c1 [N·s/m]",
        "z0 [m]",
    ]
    labels = plot.indices(sens.analyze(s, df, "z0"), "z0", df.attrs["study"], tmp_path / "i.png")
    assert labels == ["Sobol' sensitivity of z0 [m]", "Sobol' index [-] (share of the variance)"]
    labels = plot.heatmap(sensitivity_runs["sobol"][1], "z0", "gait.body_height", "contact.c1", tmp_path / "h.png")
    assert labels[1:] == ["gait.body_height [m]", "contact.c1 [N·s/m]", "z0 [m]"]


def test_ctrl_c_to_the_process_group_then_resume(study_fmu, client, tmp_path):
    """SIGINT to the whole process group (as Ctrl-C in a terminal): exit 130 with one line
    "interrupted: N of M done; rerun to resume", no traceback; N rows are on disk; a rerun
    runs exactly the others."""
    import os
    import signal
    import subprocess

    toml = tmp_path / "int.toml"
    toml.write_text(
        f'name = "int"\nfmu = "{study_fmu}"\n[scenario]\nstop_time = 1.2\n'
        '[parameters."contact.k"]\nlogspace = [1e4, 1e6, 3]\n'
        '[parameters."contact.c1"]\nlinspace = [300.0, 1500.0, 3]\n'
    )
    out = tmp_path / "int-out"
    # A terminal's Ctrl-C presupposes SIGINT's default disposition; a suite started in the
    # background (nohup, `&` in a script) hands its children SIGINT ignored, which exec keeps.
    proc = subprocess.Popen(
        study_run_cmd(toml, out, "--chunk", "1"),
        cwd=tmp_path,
        start_new_session=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        wait_for_parts(proc, out, 2, 60)
        os.killpg(proc.pid, signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    partial = load_results(out)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and "CancelledError" not in stderr, stderr
    assert stderr.strip().splitlines()[-1] == f"interrupted: {len(partial)} of 9 done; rerun to resume ({out})"
    assert 2 <= len(partial) < 9
    rerun = []
    df = run_study(
        toml, scheduler=client, out=out, progress=False, summary=False, on_result=lambda r: rerun.append(r["key"])
    )
    assert len(df) == 9 and (df["status"] == "ok").all()
    assert len(rerun) + len(partial) == 9 and not set(rerun) & set(partial["key"])
